"""Simulators and controllers together, started as users start them (issue 9).

The shipped config files name their nodes in the root namespace, so these runs use
it, one pair of processes at a time, each pair stopped by its process groups before
the next starts. Every run is judged on the measurements' own stamps.
"""

import math

import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState

from nh_sim.control.closed_loop import run_closed_loop
from nh_sim.models import CartPendulum
from nh_sim.nodes.stabiliser_node import SPECS, make_law
from rosutil import (NodeProcess, diagnostics_of, goal_msg, stamp_seconds, started, stop_all,
                     wait_answer)

JUDGED_AT = 4.0  # s of simulation time: the full law has |phi| ~ 3e-3 rad, |s| ~ 4e-3 m by then
CART_CONFIG = ('--params-file', 'config/cart_pendulum_sim.yaml')
STABILISER_CONFIG = ('--params-file', 'config/stabiliser.yaml')
LAW = make_law(CartPendulum(), {s.name: s.default for s in SPECS} | {'system': 'cart_pendulum'})
DOMAIN = LAW.max_angle
# lock-step is deterministic: the loop over topics is the sampled-data loop without ROS
# (100 Hz, zero-order hold, the shipped max_effort), from phi0 = 0.5 at t = 0
LOCKSTEP_TIMES, LOCKSTEP_STATES, _ = run_closed_loop(CartPendulum(), LAW, [0.0, 0.5, 0.0, 0.0],
                                                    JUDGED_AT + 0.01, max_effort=50.0)



def stop(*processes):
    codes = stop_all(processes)
    assert all(code == 0 for code in codes), [(code, p.output()[-2000:])
                                              for code, p in zip(codes, processes)]


def cart_run(probe, sim_args, stabiliser_args, stabiliser_first, wall_timeout,
             unpause=False):
    joints = probe.record(JointState, '/joint_states')
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    first = ('stabiliser', *stabiliser_args) if stabiliser_first else \
        ('cart_pendulum_sim', *sim_args)
    second = ('cart_pendulum_sim', *sim_args) if stabiliser_first else \
        ('stabiliser', *stabiliser_args)
    processes = [NodeProcess(first[0], *first[1:])]
    try:
        # the second one really comes later: once the first is at work
        if stabiliser_first:
            probe.wait_for(lambda: probe.node.count_subscribers('/joint_states') > 1, 30.0,
                           'the stabiliser listening')
        else:
            probe.wait_for(lambda: joints, 30.0, 'the simulator publishing')
        processes.append(NodeProcess(second[0], *second[1:]))
        if unpause:  # once the simulator holds the stabiliser's answer and the probe hears
            probe.wait_for(lambda: joints and int((diagnostics_of(
                diagnostics, '/cart_pendulum_sim') or {}).get('accepted_commands', 0)) > 0,
                30.0, 'the paused simulator to hold an answer of the stabiliser')
            assert probe.set_parameters('/cart_pendulum_sim', paused=False)[0].successful
        probe.wait_for(lambda: joints and stamp_seconds(joints[-1]) >= JUDGED_AT,
                       wall_timeout, f'{JUDGED_AT} s of simulation', progress=lambda: len(joints))
    finally:
        stop(*processes)
    run = [j for j in joints if stamp_seconds(j) <= JUDGED_AT]
    worst = max(abs(math.remainder(j.position[1], 2 * math.pi)) for j in run)
    s, phi = run[-1].position
    return worst, s, phi, run


@pytest.mark.parametrize('stabiliser_first, real_time_factor', [
    (True, 1.0), (False, 1.0), (False, 5.0), (True, 0.5)])
def test_shipped_configs_catch_the_pendulum_in_either_order(probe, stabiliser_first,
                                                            real_time_factor):
    """Today the pendulum fell before the stabiliser was connected and was caught only
    after a full swing round. The shipped cart config runs in lock-step: it waits."""
    worst, s, phi, run = cart_run(
        probe, (*CART_CONFIG, '-p', f'real_time_factor:={real_time_factor}'),
        STABILISER_CONFIG, stabiliser_first, wall_timeout=JUDGED_AT / real_time_factor + 30)
    # whenever the probe began to hear it, the run is the lock-step loop from phi0 = 0.5
    # at t = 0, whose whole path is known: never outside the domain, caught
    for j in run:
        x = LOCKSTEP_STATES[round(stamp_seconds(j) / 0.01)]
        assert [*j.position, *j.velocity] == pytest.approx(x, abs=1e-9), stamp_seconds(j)
    assert abs(LOCKSTEP_TIMES[round(stamp_seconds(run[0]) / 0.01)]
               - stamp_seconds(run[0])) < 1e-12
    assert worst < DOMAIN and max(abs(LOCKSTEP_STATES[:, 1])) < DOMAIN
    assert abs(phi) < 0.01 and abs(s) < 0.02, (s, phi)


def test_use_sim_time_on_both_catches_the_pendulum(probe):
    worst, s, phi, run = cart_run(probe, (*CART_CONFIG, '-p', 'use_sim_time:=true'),
                                (*STABILISER_CONFIG, '-p', 'use_sim_time:=true'),
                                stabiliser_first=False, wall_timeout=JUDGED_AT + 30)
    assert worst < DOMAIN and abs(phi) < 0.01 and abs(s) < 0.02, (worst, s, phi)
    assert run[-1].position == pytest.approx(LOCKSTEP_STATES[-1, :2], abs=1e-9)


def test_paused_start_then_the_stabiliser_then_unpause(probe):
    """The simulator starts paused at phi0 = 0.5, the stabiliser is started after it, and
    the run begins when the user unpauses; in lock-step (free-running, a 100 Hz loop on a
    machine loaded by other work loses the pendulum: seen at load 20 on 2 cores)."""
    worst, s, phi, run = cart_run(
        probe, ('-p', 'paused:=true', '-p', 'initial_state:=[0.0, 0.5, 0.0, 0.0]',
                '-p', 'publish_rate:=100.0', '-p', 'lockstep:=true'),
        (), stabiliser_first=False, wall_timeout=JUDGED_AT + 30, unpause=True)
    assert run[0].position[1] == pytest.approx(0.5)
    assert worst < DOMAIN and abs(phi) < 0.01 and abs(s) < 0.02, (worst, s, phi)


def test_no_flags_the_upright_pendulum_stays(probe):
    joints = probe.record(JointState, '/joint_states')
    processes = [NodeProcess('cart_pendulum_sim'), NodeProcess('stabiliser')]
    try:
        probe.wait_for(lambda: joints and stamp_seconds(joints[-1]) >= 2.0, 30.0,
                       '2 s of simulation', progress=lambda: len(joints))
    finally:
        stop(*processes)
    assert max(abs(j.position[1]) for j in joints) == 0.0


def planner_run(probe, ns, goal, **sim_parameters):
    """disk_sim + planner (no flags but ``sim_parameters``) to ``goal``: the final odom."""
    odom = probe.record(Odometry, f'{ns}/odom')
    probe.listen(Odometry, f'{ns}/odom')  # for settled()
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    processes = [started('disk_sim', ns, **sim_parameters), started('planner', ns)]
    try:
        pub = probe.publisher(PoseStamped, f'{ns}/goal_pose', timeout=20.0)
        probe.wait_for(lambda: odom and probe.node.count_publishers(f'{ns}/cmd_vel') > 0,
                       20.0, 'odometry and the planner')
        msg = goal_msg(*goal)
        pub.publish(msg)
        status = wait_answer(probe, diagnostics, f'{ns}/planner', msg, ('arrived', 'failed'),
                             60.0, 'the planner to finish')
        # the last odometry: the planner's final zero command in force, and a lock-step
        # simulator then holding still (waiting for a command that does not come)
        probe.wait_for(lambda: (odom[-1].twist.twist.linear.x, odom[-1].twist.twist.angular.z)
                       == (0.0, 0.0), 20.0, 'the final zero command in force')
        if sim_parameters.get('lockstep'):
            probe.settled(f'{ns}/odom')
    finally:
        stop(*processes)
    assert status['state'] == 'arrived', status
    pose = odom[-1].pose.pose
    return (pose.position.x, pose.position.y, pose.orientation.z, pose.orientation.w,
            stamp_seconds(odom[-1]))


def test_lockstep_planner_runs_are_bitwise_identical_and_agree_with_real_time(probe):
    goal = (1.0, 0.5, 0.6)
    first, second = (planner_run(probe, f'/test_lockstep_plan_{k}', goal, lockstep=True,
                                 real_time_factor=0.0) for k in (1, 2))
    assert first == second  # every digit, the final stamp too
    real_time = planner_run(probe, '/test_real_time_plan', goal)
    for final in (first, real_time):
        x, y, qz, qw, _ = final
        assert math.hypot(x - goal[0], y - goal[1]) < 0.005
        assert abs(math.remainder(2 * math.atan2(qz, qw) - goal[2], 2 * math.pi)) < 0.01
    assert math.hypot(first[0] - real_time[0], first[1] - real_time[1]) < 0.005
