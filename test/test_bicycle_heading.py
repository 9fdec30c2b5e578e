"""The stabiliser's bicycle over topics: balanced from a 0.1 rad roll at 2 and 8 m/s
(both outside the self-stable band), then following a commanded heading on
``heading_cmd``, each bicycle_sim in lock-step with its stabiliser.

Oracles: before the command the roll decays below 1e-3 rad (the balance law alone); a
0.5 rad heading change is reached (the odom's yaw within 0.01 rad of it) with the roll
bounded by the turn's lean (MAX_LATERAL / g ≈ 0.15 rad, with the transient) and upright
again once the turn is done; the first move is a countersteer (the yaw goes the wrong
way first: the bicycle must lean into the turn before it turns). In-process, the
cascade (nh_sim.control.bicycle) against the nonlinear model at the same speeds.
"""

import math

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64

from nh_sim.control.bicycle import MAX_LATERAL
from nh_sim.control.closed_loop import run_closed_loop
from nh_sim.models.bicycle import WhippleBicycle, yaw_of
from nh_sim.nodes.stabiliser_node import SPECS, make_law
from rosutil import REPO, NodeProcess, diagnostics_of, stamp_seconds

HEADING = 0.5  # rad: the commanded change, REP-103 (to the left)
COMMAND_AT = 8.0  # s of stamp: the roll has settled by then
SETTLED = 14.0  # s after the command: reached by then
RUNS = {2.0: '/test_heading_slow', 8.0: '/test_heading_fast'}  # outside the self-stable band
HELD = 3  # joint_states in a row at one stamp: the paused simulator holds


def upright(speed, roll=0.0):
    x = np.zeros(11)
    x[3], x[10] = roll, speed / WhippleBicycle().rear_wheel_radius
    return x


def rep_yaw(x):
    """The odom's yaw (REP-103) of a state: the paper's yaw negated."""
    return -x[2]


@pytest.mark.parametrize('speed', [2.0, 8.0])
def test_the_cascade_turns_the_nonlinear_bicycle_in_process(speed):
    """From upright at speed, the heading commanded 0.5 rad to the left: reached within
    0.01 rad by 14 s, at most 15 % overshoot, the roll within the turn's lean, the first
    yaw the wrong way (countersteer)."""
    model = WhippleBicycle()
    values = {s.name: s.default for s in SPECS} | model.parameter_values | {'law': 'lqr'}
    law = make_law(model, values).steering_to(-HEADING)  # the paper's yaw: clockwise
    times, states, efforts = run_closed_loop(model, law, upright(speed), SETTLED, dt=0.02,
                                             period=0.02, max_effort=50.0, every=1)
    yaw = -states[:, 2]
    roll = states[:, 3]
    late = times > SETTLED - 1.0
    print(f'{speed} m/s: yaw {yaw[-1]:.5f} rad at {times[-1]:.0f} s, overshoot '
          f'{np.max(yaw) - HEADING:.3f}, |roll| up to {np.max(np.abs(roll)):.3f} rad, '
          f'first yaw {np.min(yaw):.3f} rad')
    assert np.max(np.abs(yaw[late] - HEADING)) < 0.01
    assert np.max(yaw) < 1.15 * HEADING
    assert np.min(yaw) < -1e-3  # countersteer: the bicycle leans into the turn first
    assert np.max(np.abs(roll)) < 1.2 * math.atan(MAX_LATERAL / 9.81)
    assert np.all(efforts[:, [0, 2]] == 0.0)


@pytest.fixture(scope='module')
def stabilisers():
    """A stabiliser from config/stabiliser_bicycle.yaml in each namespace (started first,
    so that it answers the first stamp)."""
    processes = {ns: NodeProcess('stabiliser', '--params-file',
                                 str(REPO / 'config/stabiliser_bicycle.yaml'), '-r',
                                 f'__ns:={ns}') for ns in RUNS.values()}
    yield processes
    codes = {ns: p.stop() for ns, p in processes.items()}
    assert all(code == 0 for code in codes.values()), \
        {ns: p.output()[-2000:] for ns, p in processes.items()}


def test_the_stabiliser_balances_then_follows_a_commanded_heading_in_lock_step(
        stabilisers, probe):
    """Lock-step over topics (each measurement answered before the next step) from a
    0.1 rad roll: |roll| < 1e-3 rad from 6 s to the command (sent on heading_cmd once a
    stamp ≥ 8 s is seen, the simulator paused until the stabiliser has it); the odom's yaw
    within 0.01 rad of 0.5 rad and |roll| < 0.01 rad 14 s after it; |roll| bounded by the
    turn's lean all along."""
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    commands, joints, odoms, sims = {}, {}, {}, []
    for speed, ns in RUNS.items():
        probe.wait_for(lambda: probe.node.count_subscribers(f'{ns}/joint_states') > 0, 90.0,
                       f'the stabiliser of {ns}')  # a loaded machine starts nodes slowly
        commands[ns] = probe.publisher(Float64, f'{ns}/heading_cmd')
        joints[ns] = probe.record(JointState, f'{ns}/joint_states')
        odoms[ns] = probe.record(Odometry, f'{ns}/odom')
        sims.append(NodeProcess('bicycle_sim', '--params-file',
                                str(REPO / 'config/bicycle_sim.yaml'), '-r', f'__ns:={ns}',
                                '-p', 'lockstep:=true', '-p', 'real_time_factor:=0.0',
                                '-p', 'paused:=true',
                                '-p', f'initial_state:={upright(speed, 0.1).tolist()}'))
    try:
        # unpaused once the probe hears both topics: a lock-step pair runs seconds of stamp
        # time in a wall second, and what it published before the probe's readers matched is
        # not theirs (a run with four workers had no joint_states between 6 and 8 s)
        for ns in RUNS.values():
            probe.wait_for(lambda: joints[ns] and odoms[ns], 90.0, f'the paused {ns} heard')
            assert probe.set_parameters(f'{ns}/bicycle_sim', paused=False)[0].successful
        sent = {}
        for ns in RUNS.values():
            probe.wait_for(lambda: joints[ns] and stamp_seconds(joints[ns][-1]) >= COMMAND_AT,
                           120.0, f'{COMMAND_AT} s of {ns}', progress=lambda: len(joints[ns]))
            # the command taken at a known stamp: the simulator paused (it runs on at rtf 0
            # while a message travels: a loaded machine delayed one by seconds of its time)
            assert probe.set_parameters(f'{ns}/bicycle_sim', paused=True)[0].successful
            probe.wait_for(lambda: len(joints[ns]) >= HELD and len(
                {stamp_seconds(j) for j in joints[ns][-HELD:]}) == 1, 30.0, f'{ns} held')
            commands[ns].publish(Float64(data=HEADING))
            sent[ns] = stamp_seconds(joints[ns][-1])
            probe.wait_for(lambda: (diagnostics_of(diagnostics, f'{ns}/stabiliser') or {})
                           .get('heading_cmd') == f'{HEADING:.9g}', 60.0,
                           f'the heading taken by {ns}')
            assert probe.set_parameters(f'{ns}/bicycle_sim', paused=False)[0].successful
        for speed, ns in RUNS.items():
            end = sent[ns] + SETTLED + 1.0
            probe.wait_for(lambda: odoms[ns] and stamp_seconds(odoms[ns][-1]) >= end, 120.0,
                           f'{end:.0f} s of {ns}', progress=lambda: len(odoms[ns]))
            times = np.array([stamp_seconds(j) for j in joints[ns]])
            roll = np.array([j.position[3] for j in joints[ns]])
            yaw_times = np.array([stamp_seconds(o) for o in odoms[ns]])
            yaw = np.array([-yaw_of((o.pose.pose.orientation.w, o.pose.pose.orientation.x,
                                     o.pose.pose.orientation.y, o.pose.pose.orientation.z))
                            for o in odoms[ns]])
            before = (times > 6.0) & (times <= sent[ns])
            assert np.any(before), f'no joint_states of {ns} between 6 s and the command'
            after = yaw_times >= sent[ns] + SETTLED
            print(f'{ns} ({speed} m/s): |roll| before the command below '
                  f'{np.max(np.abs(roll[before])):.1e} rad; heading command at '
                  f'{sent[ns]:.2f} s, yaw {yaw[after][-1]:.5f} rad after {SETTLED:.0f} s, '
                  f'|roll| up to {np.max(np.abs(roll)):.3f} rad')
            assert np.max(np.abs(roll[before])) < 1e-3
            assert np.max(np.abs(yaw[after] - HEADING)) < 0.01
            assert np.max(np.abs(roll[times >= sent[ns] + SETTLED])) < 0.01
            assert np.max(np.abs(roll[times > 1.0])) < 1.2 * math.atan(MAX_LATERAL / 9.81)
    finally:
        codes = [p.stop() for p in sims]
        assert all(code == 0 for code in codes), [p.output()[-2000:] for p in sims]
