"""Effort plans (issue 21, item 4): efforts stamped for the instants to come, each applied
by the simulator at its instant (:mod:`nh_sim.effort_plan`), over ``effort_plan``.

The oracle is the plan itself: a paused simulator stepped one publish period at a time
publishes, at each stamp, the effort of the plan's point due then (``joint_states``
effort is the effort acting from that instant), whenever the plan arrived; the motion
under a plan equals an in-process Simulation under the same efforts.
"""

import copy

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray
from trajectory_msgs.msg import JointTrajectory

from nh_sim.control.closed_loop import feedback, held_feedback, predict_plan
from nh_sim.control.gait import GaitSettings, GaitSteering
from nh_sim.effort_plan import EffortPlan
from nh_sim.models import CartPendulum, RollerRacer
from nh_sim.nodes import msgs
from nh_sim.nodes.lateness import Lateness
from nh_sim.nodes.stabiliser_node import SPECS, make_law
from nh_sim.simulation import Simulation
from rosutil import NodeProcess, diagnostics_of, goal_msg, stamp_ns

NS = '/test_effort_plans'
NODE = f'{NS}/cart_pendulum_sim'
PERIOD_NS = 20_000_000  # publish_rate 50 Hz
JOINTS = CartPendulum.input_names


def test_the_point_in_force_is_the_last_one_due():
    plan = EffortPlan(1000, (0, 10, 30), np.array([[1.0], [2.0], [3.0]]))
    assert [plan.at(t)[0] for t in (0, 999, 1000, 1008, 1010, 1028, 1030, 10**9)] \
        == [1.0, 1.0, 1.0, 1.0, 2.0, 2.0, 3.0, 3.0]
    assert plan.at(1009)[0] == 2.0  # within TOLERANCE_NS (stamps are rounded)
    assert plan.end_ns == 1030


def test_a_plan_message_round_trips_and_its_joints_may_come_in_any_order():
    msg = msgs.plan_msg(['b', 'a'], 3 * 10**9 + 5, [0, 20_000_000], [[1.0, 2.0], [3.0, 4.0]])
    plan, reason = msgs.plan_to_input(msg, ['a', 'b'])
    assert reason is None
    assert plan.start_ns == 3 * 10**9 + 5 and plan.offsets_ns == (0, 20_000_000)
    assert plan.efforts.tolist() == [[2.0, 1.0], [4.0, 3.0]]


def late_loop(delays, horizon, duration=20.0, period_ns=10_000_000):
    """The shipped cart start under the shipped stabiliser (its law, hold and saturation)
    on a free-running simulator, without ROS: the answer to stamp s comes into force
    ``delays[a]`` publish periods after s (answer a; the next stamp answered is the one
    after that), as an effort plan of ``horizon`` s built as the node builds it, or (0) as
    an effort held until the next answer. The largest |φ| over the last 10 s: the
    pendulum caught (< 1e-3), or swinging or fallen."""
    model, values = CartPendulum(), {spec.name: spec.default for spec in SPECS}
    law, max_effort = make_law(model, values), values['max_effort']
    hold_ns = round(1e9 / values['control_rate'])
    sim = Simulation(model, 'dynamic', 0.001, [0.0, 0.5, 0.0, 0.0])
    lateness, hold, sent, in_force = Lateness(values['max_lateness']), None, None, None
    states, stamp, answers, phi = [sim.state.copy()], 0, 0, []
    for k in range(round(duration * 1e9 / period_ns)):
        if k == stamp:  # the controller answers the newest measurement, stamp k
            lateness.seen(k * period_ns)
            points = lateness.plan_points(horizon)
            held = hold  # the hold before this stamp, for the prediction (as the node)
            hold = held_feedback(law, hold, k * period_ns, states[k], hold_ns, max_effort)[2]

            def answer(at, x):
                nonlocal held
                effort, _, held = held_feedback(law, held, at, x, hold_ns, max_effort)
                return effort
            efforts = predict_plan(model, answer, states[k], k * period_ns, period_ns, points,
                                   sent, lateness.in_flight)
            sent = (k * period_ns, efforts) if points > 1 else None
            lateness.answered(k * period_ns, (points - 1) * period_ns * 1e-9)
            arrival = k + delays[answers % len(delays)]
            answers += 1
            pending = (k, efforts)
        if k == arrival:
            in_force, stamp = pending, k + 1
        sim.command = in_force[1][min(k - in_force[0], len(in_force[1]) - 1)]
        for _ in range(period_ns // 1_000_000):
            sim.step()
        states.append(sim.state.copy())
        phi.append(abs(sim.state[1]))
    return max(phi[len(phi) // 2:])


HORIZON = 0.5  # s: plan_horizon
DELAYS = {  # publish periods of 10 ms; the first answers in time, then late
    'late 0.2 s': [0] * 5 + [1] * 3 + [20],
    'late 0.4 s': [0] * 5 + [1] * 3 + [40],
    'stalls of 0.4 s': [0] * 5 + [2] * 30 + [40],
    'random up to 0.3 s': [0] * 5 + list(np.random.default_rng(7).choice(
        [0, 1, 2, 3, 5, 8, 15, 30], 400, p=[0.3, 0.2, 0.2, 0.1, 0.1, 0.05, 0.03, 0.02])),
}


@pytest.mark.parametrize('case', sorted(DELAYS))
def test_late_answers_as_plans_catch_the_pendulum_that_late_efforts_let_fall(case):
    assert late_loop(DELAYS[case], HORIZON) < 1e-3
    assert late_loop(DELAYS[case], 0.0) > 0.1


def test_answers_in_time_are_efforts_and_equal_without_plans():
    assert late_loop([0], HORIZON) == late_loop([0], 0.0) < 1e-3


def test_a_late_answer_after_a_plan_is_late_only_by_what_the_plan_did_not_cover():
    period = 10_000_000
    lateness = Lateness(0.02)
    lateness.seen(0)
    lateness.answered(0)
    lateness.seen(period)                      # in time: the period
    lateness.answered(period, 0.1)             # a plan of 0.1 s
    lateness.seen(6 * period)                  # 0.04 s late, after an effort: uncovered
    assert lateness.last == pytest.approx(0.04) and lateness.uncovered == pytest.approx(0.02)
    lateness.answered(6 * period, 0.1)
    lateness.seen(12 * period)                 # 0.05 s late after 0.04 s, within 0.1 s
    assert lateness.last == pytest.approx(0.05)
    assert lateness.uncovered == pytest.approx((0.0 + 0.04 + 0.0) / 3)
    lateness.answered(12 * period, 0.05)
    lateness.seen(19 * period)                 # 0.06 s after 0.05 s: 0.01 beyond the 0.1 s
    assert lateness.uncovered == pytest.approx((0.0 + 0.04 + 0.0 + 0.01) / 4)
    assert lateness.late_answers == 1 and lateness.keeping_up
    lateness.answered(19 * period)
    lateness.seen(26 * period)                 # 0.06 s after 0.06 s: 0.07 beyond the 0.05 s
    assert lateness.uncovered == pytest.approx((0.0 + 0.04 + 0.0 + 0.01 + 0.07) / 5)
    assert lateness.late_answers == 2 and not lateness.keeping_up
    assert lateness.plan_points(0.1) == 11 and lateness.in_flight == 6


def _bad(change):
    msg = msgs.plan_msg(['u'], 10**9, [0, 10, 20], [[1.0], [2.0], [3.0]])
    change(msg)
    plan, reason = msgs.plan_to_input(msg, ['u'])
    assert plan is None
    return reason


@pytest.mark.parametrize('change, why', [
    (lambda m: setattr(m, 'joint_names', ['v']), 'joint_names'),
    (lambda m: setattr(m, 'joint_names', ['u', 'u']), 'joint_names'),
    (lambda m: setattr(m, 'joint_names', []), 'joint_names'),
    (lambda m: setattr(m, 'points', []), 'points'),
    (lambda m: setattr(m.header.stamp, 'sec', -1), 'stamp'),
    (lambda m: setattr(m.points[1], 'effort', [1.0, 2.0]), 'effort'),
    (lambda m: setattr(m.points[2], 'effort', [float('nan')]), 'non-finite'),
    (lambda m: setattr(m.points[0], 'effort', [float('inf')]), 'non-finite'),
    (lambda m: setattr(m.points[1], 'positions', [0.0]), 'positions'),
    (lambda m: setattr(m.points[2].time_from_start, 'nanosec', 10), 'increasing'),
    (lambda m: setattr(m.points[0].time_from_start, 'sec', -1), 'non-negative'),
])
def test_a_bad_plan_is_refused_with_its_reason(change, why):
    assert why in _bad(change)


def test_an_overlong_plan_is_refused():
    n = msgs.MAX_PLAN_POINTS + 1
    msg = msgs.plan_msg(['u'], 0, range(n), np.zeros((n, 1)))
    assert 'points' in msgs.plan_to_input(msg, ['u'])[1]


@pytest.fixture(scope='module')
def paused_cart():
    sim = NodeProcess('cart_pendulum_sim', '-r', f'__ns:={NS}', '-p', 'paused:=true',
                      '-p', 'initial_state:=[0.0, 0.3, 0.0, 0.0]', '-p', 'cmd_vel_timeout:=0.25')
    yield sim
    assert sim.stop() == 0, sim.output()


def state_of(joint_state):
    return [joint_state.position[0], joint_state.position[1], joint_state.velocity[0],
            joint_state.velocity[1]]


def test_each_point_acts_at_its_instant_also_when_the_plan_comes_late(paused_cart, module_probe):
    probe = module_probe
    joints = probe.listen(JointState, f'{NS}/joint_states')
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    plans = probe.publisher(JointTrajectory, f'{NS}/effort_plan', 30)
    probe.settled(f'{NS}/joint_states')
    for _ in range(4):  # so that a plan may start three periods before now
        now = stamp_ns(probe.step(NODE, [f'{NS}/joint_states'])[f'{NS}/joint_states'])
    start = len(joints)
    # a plan made two periods ago comes now: its third point is the one in force
    efforts = [[0.5], [-1.0], [2.0], [-3.0], [4.0], [1.5]]
    offsets = [k * PERIOD_NS for k in range(len(efforts))]
    plans.publish(msgs.plan_msg(JOINTS, now - 2 * PERIOD_NS, offsets, efforts))
    probe.wait_for(lambda: any(j.effort[0] == 2.0 for j in joints[start:]), 10,
                   'the point due now in force')
    # an older plan than the one followed is refused, and changes nothing
    plans.publish(msgs.plan_msg(JOINTS, now - 3 * PERIOD_NS, [0], [[9.0]]))
    probe.wait_for(lambda: (diagnostics_of(diagnostics, NODE) or {})
                   .get('rejected_effort_plan') == '1', 10, 'the older plan refused')
    stepped = [joints[-1]]
    for _ in range(5):
        stepped.append(probe.step(NODE, [f'{NS}/joint_states'])[f'{NS}/joint_states'])
    assert [stamp_ns(j) - now for j in stepped] == [k * PERIOD_NS for k in range(6)]
    assert [j.effort[0] for j in stepped] == [2.0, -3.0, 4.0, 1.5, 1.5, 1.5]
    # the motion is the Simulation's (the simulator's rk4, dt 1 ms) under those efforts
    sim = Simulation(CartPendulum(), 'dynamic', 0.001, state_of(stepped[0]))
    for before, measured in zip(stepped, stepped[1:]):
        sim.command = np.array([before.effort[0]])
        for _ in range(PERIOD_NS // 1_000_000):
            sim.step()
        assert state_of(measured) == pytest.approx(list(sim.state), abs=1e-9)
    # cmd_vel_timeout (0.25 s) counts from the plan's last point (now + 0.06 s): the last
    # effort holds to now + 0.30 s, zero from the instant after
    for _ in range(12):
        stepped.append(probe.step(NODE, [f'{NS}/joint_states'])[f'{NS}/joint_states'])
    held = [(stamp_ns(j) - now) * 1e-9 for j in stepped if j.effort[0] == 1.5]
    assert max(held) == pytest.approx(0.30, abs=1e-9)
    assert [j.effort[0] for j in stepped[-2:]] == [0.0, 0.0]
    assert paused_cart.running()


@pytest.fixture(scope='module')
def driven_stabiliser():
    stabiliser = NodeProcess('stabiliser', '-r', f'__ns:={NS}/driven', '-p', 'plant_source:=own',
                             '-p', f'plan_horizon:={HORIZON}')
    yield stabiliser
    assert stabiliser.stop() == 0, stabiliser.output()


def test_the_stabiliser_answers_late_stamps_with_plans_that_keep_what_is_in_flight(
        driven_stabiliser, module_probe):
    """Driven by the probe (a simulator that subscribes effort_plan): stamps one period
    apart are answered with efforts; after a gap of three periods (the answer to 2T was
    late by 2T) the answers are plans of plan_horizon, the law's answers predicted over
    the plant from the measured state; the next plan keeps the two instants (the recent
    peak lateness) the plan before it covers, and predicts from there."""
    probe, ns, period = module_probe, f'{NS}/driven', 10_000_000
    efforts = probe.listen(Float64MultiArray, f'{ns}/effort_cmd')
    plans = probe.listen(JointTrajectory, f'{ns}/effort_plan')
    measurements = probe.publisher(JointState, f'{ns}/joint_states', 30)
    model, values = CartPendulum(), {spec.name: spec.default for spec in SPECS}
    law = make_law(model, values)

    def measure(k, state):
        """Publish the measurement of stamp kT (again until answered); the answer."""
        msg = JointState(name=['cart', 'pendulum'], position=list(state[:2]),
                         velocity=list(state[2:]))
        msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(k * period, 10**9)
        counts = len(efforts), len(plans)
        for _ in range(60):
            measurements.publish(msg)
            try:
                probe.wait_for(lambda: (len(efforts), len(plans)) != counts, 0.5, 'an answer')
                break
            except AssertionError:
                continue
        assert len(efforts) + len(plans) == sum(counts) + 1, 'one answer per stamp'
        return plans[-1] if len(plans) > counts[1] else efforts[-1]

    def expected(k, state, sent=None, in_flight=0):
        def answer(at, x):
            return feedback(law, x, values['max_effort'])[0]
        points = 1 + round(HORIZON * 1e9 / period)
        return predict_plan(model, answer, np.array(state), k * period, period, points, sent,
                            in_flight)
    for k in range(3):
        answer = measure(k, [0.0, 0.3 - 0.01 * k, 0.0, 0.0])
        assert isinstance(answer, Float64MultiArray)
    state = [0.01, 0.25, 0.1, -0.2]
    first = measure(5, state)
    assert isinstance(first, JointTrajectory)
    plan, reason = msgs.plan_to_input(first, JOINTS)
    assert reason is None and plan.start_ns == 5 * period
    assert plan.offsets_ns == tuple(k * period for k in range(len(plan.offsets_ns)))
    assert plan.efforts == pytest.approx(expected(5, state), abs=1e-12)
    state = [0.012, 0.24, 0.11, -0.21]
    second, _ = msgs.plan_to_input(measure(6, state), JOINTS)
    kept = expected(6, state, (plan.start_ns, plan.efforts), 2)
    assert second.efforts[:2] == pytest.approx(plan.efforts[1:3], abs=0)
    assert second.efforts == pytest.approx(kept, abs=1e-12)
    assert driven_stabiliser.running()


def test_the_gait_planner_answers_a_late_stamp_with_the_torques_its_steering_will_answer(
        module_probe, processes):
    """Driven by the probe with a goal on its own plant (drag 0.1): stamps one period
    (20 ms) apart are answered with efforts; after a gap (the answer to 0.04 s was late by
    0.04 s) the answer to 0.10 s is a plan whose points are the torques the steering answers
    at 0.10, 0.12, … on the racer predicted from the measurement (the same steering run
    in-process on the same measurements)."""
    ns = f'{NS}/gait'
    processes.append(NodeProcess('gait_planner', '-r', f'__ns:={ns}', '-p', 'plant_source:=own',
                                 '-p', 'wheel_damping:=0.1', '-p', f'plan_horizon:={HORIZON}'))
    probe = module_probe
    efforts = probe.listen(Float64MultiArray, f'{ns}/effort_cmd')
    plans = probe.listen(JointTrajectory, f'{ns}/effort_plan')
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    odom_pub = probe.publisher(Odometry, f'{ns}/odom', 30)
    joint_pub = probe.publisher(JointState, f'{ns}/joint_states', 30)
    probe.wait_for(lambda: diagnostics_of(diagnostics, f'{ns}/gait_planner'), 30, 'the planner')
    probe.publisher(PoseStamped, f'{ns}/goal_pose', 30).publish(goal_msg(1.0, 0.3))
    probe.wait_for(lambda: (diagnostics_of(diagnostics, f'{ns}/gait_planner') or {})
                   .get('state') == 'steering', 10, 'steering')
    steering = GaitSteering(RollerRacer(wheel_damping=0.1), GaitSettings())
    assert steering.set_goal((1.0, 0.3)) is None
    period, state = 20_000_000, [0.0, 0.0, 0.0, 0.1, 0.05, -0.2]

    def measure(stamp_ns):
        odom, joints = Odometry(), JointState(name=['handlebar'], position=[state[3]],
                                              velocity=[state[5]])
        odom.header.stamp = joints.header.stamp = msgs.time_msg(stamp_ns * 1e-9)
        odom.header.frame_id = 'odom'
        odom.pose.pose.orientation.w = 1.0
        odom.twist.twist.linear.x = state[4]
        counts = len(efforts), len(plans)
        odom_pub.publish(odom)
        joint_pub.publish(joints)
        probe.wait_for(lambda: (len(efforts), len(plans)) != counts, 10, 'an answer')
        return plans[-1] if len(plans) > counts[1] else efforts[-1]
    for k in range(3):
        answer = measure(k * period)
        assert answer.data[0] == steering.on_measurement(k * period * 1e-9, state)
    before = copy.copy(steering)
    plan, reason = msgs.plan_to_input(measure(5 * period), RollerRacer.input_names)
    assert reason is None and plan.start_ns == 5 * period
    assert len(plan.offsets_ns) == 1 + round(HORIZON * 1e9 / period)

    def answer(at, x):
        return before.on_measurement(at * 1e-9, x)
    expected = predict_plan(steering.model, answer, np.array(state), 5 * period, period,
                            len(plan.offsets_ns))
    assert plan.efforts[0, 0] == steering.on_measurement(5 * period * 1e-9, state)
    assert plan.efforts == pytest.approx(expected, abs=1e-12)
    assert len(set(plan.efforts[:, 0])) > 10  # the gait's torques, not one held value
