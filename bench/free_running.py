"""The controllers free-running (no lock-step) at a real-time factor, over topics: how late
their answers are in simulation time and whether they still arrive / hold.

Cases (the issue's item 4): ``gait`` the shipped gait pair (config/roller_racer_gait.yaml +
config/gait_planner.yaml) from rest to (1.0, 0.3); ``cart`` the shipped cart start
(config/cart_pendulum_sim.yaml, lock-step off) under config/stabiliser.yaml; ``unicycle``
the unicycle with rotor from 0.1 rad at half the critical wheel rate under
config/stabiliser_unicycle.yaml; ``bicycle`` bicycle_sim from 0.1 rad of roll at 2 and
at 8 m/s under config/stabiliser_bicycle.yaml (with the delay margin it reports);
``planner`` disk_sim (Heisenberg steering) to a goal.
For each: the final error or tilt, the controller's lateness from its /diagnostics (mean,
peak, late answers, keeping_up), and the largest gap between the odometry stamps the probe
received (a stall of the machine seen from outside), with the load average.

    ./dev bench free_running [--rtf 4] [--cases gait cart unicycle planner] [--runs 1]
                             [--plan-horizon S]
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time
from pathlib import Path

import numpy as np
import rclpy

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / 'test'))
from diagnostic_msgs.msg import DiagnosticArray  # noqa: E402
from geometry_msgs.msg import PoseStamped  # noqa: E402
from nav_msgs.msg import Odometry  # noqa: E402
from sensor_msgs.msg import JointState  # noqa: E402

from nh_sim.models import UnicycleRotor  # noqa: E402
from rosutil import NodeProcess, Probe, diagnostics_of, goal_msg, stamp_seconds  # noqa: E402


PLANS = []  # the controllers' plan_horizon, when given


def _gaps(messages) -> float:
    stamps = np.array([stamp_seconds(m) for m in messages])
    return float(np.max(np.diff(stamps))) if len(stamps) > 1 else math.nan


def _late(report) -> str:
    return (f"lateness mean {report['mean_lateness']} peak {report['peak_lateness']} s, "
            f"late answers {report['late_answers']}, keeping_up {report['keeping_up']}")


def gait(probe, ns, rtf):
    odom = probe.listen(Odometry, f'{ns}/odom')
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    procs = [NodeProcess('gait_planner', '-r', f'__ns:={ns}', '--params-file',
                         'config/gait_planner.yaml', *PLANS),
             NodeProcess('roller_racer_sim', '-r', f'__ns:={ns}', '--params-file',
                         'config/roller_racer_gait.yaml', '-p', f'real_time_factor:={rtf}')]
    try:
        name = f'{ns}/gait_planner'
        probe.wait_for(lambda: (r := diagnostics_of(diagnostics, name))
                       and r['plant_source'].startswith('from'), 120, 'the plant')
        probe.publisher(PoseStamped, f'{ns}/goal_pose', 30).publish(goal_msg(1.0, 0.3))
        start = stamp_seconds(odom[-1]) if odom else 0.0
        try:
            done = probe.wait_for(lambda: (r := diagnostics_of(diagnostics, name))
                                  and r['state'] in ('arrived', 'failed', 'refused') and r,
                                  200 / rtf + 60, 'arrival')
        except AssertionError:
            done = diagnostics_of(diagnostics, name)
        p = odom[-1].pose.pose.position
        return (f"gait: {done['state']} after {stamp_seconds(odom[-1]) - start:.1f} s, "
                f"{math.hypot(p.x - 1.0, p.y - 0.3):.4f} m from (1.0, 0.3); {_late(done)}; "
                f"largest odom gap {_gaps(odom):.3f} s")
    finally:
        for proc in procs:
            proc.stop()


def _stabilised(probe, ns, sim_args, config, joint, horizon, rtf, extra=()):
    joints = probe.listen(JointState, f'{ns}/joint_states')
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    settings = ('--params-file', config) if config.endswith('.yaml') else ('-p', config)
    procs = [NodeProcess('stabiliser', '-r', f'__ns:={ns}', *settings, *extra, *PLANS),
             NodeProcess(*sim_args, '-r', f'__ns:={ns}', '-p', 'lockstep:=false',
                         '-p', f'real_time_factor:={rtf}', '-p', 'paused:=true')]
    try:  # started paused, run once the stabiliser has the plant: the loop, not the start-up
        name = f'{ns}/stabiliser'
        probe.wait_for(lambda: (r := diagnostics_of(diagnostics, name))
                       and r['plant_source'].startswith('from'), 120, 'the plant')
        assert probe.set_parameters(f'{ns}/{sim_args[0]}', paused=False)[0].successful
        probe.wait_for(lambda: joints and stamp_seconds(joints[-1]) >= horizon,
                       horizon / rtf + 120, f'{horizon} s of simulation')
        seen = len(diagnostics)  # a report of the run's end
        report = probe.wait_for(lambda: diagnostics_of(diagnostics[seen:], name), 30,
                                'a report')
        angle = np.array([j.position[joint] for j in joints])
        return (f'max |angle| {np.max(np.abs(angle)):.3f}, at {horizon} s '
                f'{angle[-1]:+.4f} rad; {_late(report)}, delay margin '
                f'{report["delay_margin"]} s; largest joint_states gap {_gaps(joints):.3f} s')
    finally:
        for proc in procs:
            proc.stop()


def cart(probe, ns, rtf):
    return 'cart: ' + _stabilised(probe, ns, ('cart_pendulum_sim', '--params-file',
                                              'config/cart_pendulum_sim.yaml'),
                                  'config/stabiliser.yaml', 1, 20.0, rtf)


def cart_no_flags(probe, ns, rtf):
    """Issue 32's start: no params files, only the state and the law (the pendulum fell so
    once on a loaded machine)."""
    return 'cart (no flags): ' + _stabilised(
        probe, ns, ('cart_pendulum_sim', '-p', 'initial_state:=[0.0, 0.5, 0.0, 0.0]'),
        'law:=full', 1, 20.0, rtf)


def unicycle(probe, ns, rtf):
    x0 = [0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5 * UnicycleRotor().critical_wheel_rate, 0.0]
    return 'unicycle: ' + _stabilised(
        probe, ns, ('unicycle_rotor_sim', '--params-file', 'config/unicycle_rotor_sim.yaml',
                    '-p', 'mode:=dynamic', '-p', f'initial_state:={x0}'),
        'config/stabiliser_unicycle.yaml', 2, 20.0, rtf)


def bicycle(probe, ns, rtf):
    lines = []
    for speed in (2.0, 8.0):
        x0 = [0.0] * 11
        x0[3], x0[10] = 0.1, speed / 0.3
        lines.append(f'{speed:g} m/s: ' + _stabilised(
            probe, f'{ns}_{speed:g}', ('bicycle_sim', '--params-file', 'config/bicycle_sim.yaml',
                                       '-p', f'initial_state:={x0}'),
            'config/stabiliser_bicycle.yaml', 3, 10.0, rtf, ('-p', f'bicycle_speed:={speed}')))
    return 'bicycle: ' + '; '.join(lines)


def planner(probe, ns, rtf):
    odom = probe.listen(Odometry, f'{ns}/odom')
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    procs = [NodeProcess('planner', '-r', f'__ns:={ns}', '--params-file', 'config/planner.yaml'),
             NodeProcess('disk_sim', '-r', f'__ns:={ns}', '--params-file', 'config/disk_sim.yaml',
                         '-p', f'real_time_factor:={rtf}')]
    try:
        name = f'{ns}/planner'
        probe.wait_for(lambda: odom and diagnostics_of(diagnostics, name), 120, 'the planner')
        probe.publisher(PoseStamped, f'{ns}/goal_pose', 30).publish(goal_msg(1.0, 0.5, 0.5))
        done = probe.wait_for(lambda: (r := diagnostics_of(diagnostics, name)) and r['state']
                              in ('arrived', 'failed', 'refused', 'abandoned') and r, 120,
                              'arrival')
        return (f"planner: {done['state']}, error {done['final_position_error']} m "
                f"{done['final_heading_error']} rad; {_late(done)}; largest odom gap "
                f"{_gaps(odom):.3f} s")
    finally:
        for proc in procs:
            proc.stop()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--rtf', type=float, default=4.0)
    parser.add_argument('--runs', type=int, default=1)
    parser.add_argument('--cases', nargs='+', default=['gait', 'cart', 'unicycle', 'planner'])
    parser.add_argument('--plan-horizon', type=float, default=None,
                        help="the controllers' plan_horizon (default: the shipped one)")
    args = parser.parse_args()
    if args.plan_horizon is not None:
        PLANS.extend(['-p', f'plan_horizon:={args.plan_horizon}'])
    rclpy.init()
    probe = Probe(rclpy.get_default_context())
    cases = {'gait': gait, 'cart': cart, 'cart_no_flags': cart_no_flags, 'unicycle': unicycle,
             'bicycle': bicycle, 'planner': planner}
    try:
        for run in range(args.runs):
            for case in args.cases:
                load = os.getloadavg()[0]
                began = time.monotonic()
                line = cases[case](probe, f'/bench_{case}_{run}', args.rtf)
                print(f'rtf {args.rtf:g}, load {load:.1f}: {line} '
                      f'({time.monotonic() - began:.0f} s wall)', flush=True)
    finally:
        probe.close()
        rclpy.shutdown()


if __name__ == '__main__':
    main()
