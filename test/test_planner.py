"""planner + disk_sim over real topics: goals reached within 5 mm / 0.01 rad.

Every way a user starts them: no flags (simulator first), the shipped config files
(planner first, the goal sent before the simulator runs), use_sim_time:=true on
both, real_time_factor 0.2, 1 and 5. One pair of processes serves most of the
module (the simulator is moved with ``initial_state`` + ``~/reset``); the config
and use_sim_time pairs run in their own tests. The planner acts on odometry
stamps, never on its clock: these tests also hold with a lockstep simulator, which
the last test plays with the probe (one answer per stamp, bitwise repeatable).
"""

import math
import time

import numpy as np
import pytest
from scipy.optimize import minimize_scalar
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry, Path
from std_srvs.srv import Empty

from nh_sim.control.steering import unicycle_flow
from nh_sim.nodes import msgs
from nh_sim.nodes.goal_answers import stamp_text
from rosutil import NodeProcess, answer_to, goal_msg, stamp_seconds, started, stop_all

NS = '/test_planner'
TOLERANCE = (0.005, 0.01)
ORIGIN = [0.0] * 6
QUICK_HORIZON = 2.0  # s, for the tests of robustness
DONE = ('arrived', 'failed', 'refused', 'abandoned')


@pytest.fixture(scope='module')
def loop():
    """disk_sim, then planner, both with no flags."""
    sim = started('disk_sim', NS)
    planner = started('planner', NS)
    yield sim, planner
    stop_clean(sim, planner)


def stop_clean(*processes):
    """Stop every started process, then check they exited cleanly."""
    running = [p for p in processes if p is not None]
    codes = dict(zip(running, stop_all(running)))
    failures = [p.output() for p, code in codes.items() if code]
    assert not failures, '\n'.join(out[out.find('Traceback'):][-3000:] for out in failures)


def pose_of(odom):
    p, q = odom.pose.pose.position, odom.pose.pose.orientation
    return p.x, p.y, 2 * math.atan2(q.z, q.w)


def status_of(diagnostics, ns, since=0):
    """Key/values of the newest planner status of the planner in ``ns`` (exact name)."""
    for array in reversed(diagnostics[since:]):
        for status in array.status:
            if status.name == f'{ns}/planner: planner':
                return {kv.key: kv.value for kv in status.values} | {'_stamp': array.header.stamp}
    return None


class Topics:
    """The probe's view of one planner + simulator pair under ``ns``."""

    def __init__(self, probe, ns, planner=None):
        self.probe, self.ns, self.planner = probe, ns, planner
        self.odom = probe.listen(Odometry, f'{ns}/odom')
        self.commands = probe.listen(Twist, f'{ns}/cmd_vel')
        self.plans = probe.listen(Path, f'{ns}/plan')
        self.diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
        self.goal_pub = probe.publisher(PoseStamped, f'{ns}/goal_pose')
        self.first_odom = len(self.odom)  # where the current goal's odometry starts

    def status(self):
        return status_of(self.diagnostics, self.ns)

    def wait_ready(self):
        self.probe.wait_for(lambda: self.status() is not None, 15.0, 'the planner')
        self.probe.wait_for(lambda: self.odom, 15.0, 'odometry')

    def move_simulator(self, state, **parameters):
        """Set the simulator's initial_state (and ``parameters``), reset, wait for its odom."""
        results = self.probe.set_parameters(f'{self.ns}/disk_sim', initial_state=state,
                                            **parameters)
        assert all(r.successful for r in results), results
        self.probe.call(Empty, f'{self.ns}/disk_sim/reset', Empty.Request())
        self.probe.wait_for(lambda: pose_of(self.odom[-1]) == pytest.approx(
            (state[0], state[1], state[2]), abs=1e-12), 5.0, 'the reset pose')

    def answer(self, msg):
        """The planner's newest status that answers the goal_pose ``msg`` (or None)."""
        return answer_to(self.diagnostics, f'{self.ns}/planner: planner', msg)

    def finished(self, msg, timeout, what):
        """Wait for the final state of the planner's answer to ``msg``; that status."""
        self.probe.wait_for(lambda: (self.answer(msg) or {}).get('state') in DONE, timeout,
                            what)
        return self.answer(msg)

    def drive_to(self, goal, timeout, msg=None):
        """Send ``goal``; wait for the final state of its own answer (a status naming its
        stamp: the previous goal's ``arrived``, still published, is not it). Returns
        (status, commands since the goal)."""
        first_command = len(self.commands)
        self.first_plan, self.first_odom = len(self.plans), len(self.odom)
        msg = msg or goal_msg(*goal)
        self.goal_pub.publish(msg)
        final = self.finished(msg, timeout, f'the planner to finish {goal}')
        assert final['callback_exceptions'] == '0', self.planner and self.planner.output()
        return final, self.commands[first_command:]

    def assert_arrived(self, goal, status):
        assert status['state'] == 'arrived', (status, self.planner and
                                              self.planner.output()[-2000:])
        # the pose after the arrival's stamp, the final zero in force (the probe's own
        # odometry may lag the planner's on a busy machine: its newest message at this
        # moment can be one from before the arrival)
        arrival = status['_stamp'].sec * 1_000_000_000 + status['_stamp'].nanosec
        final = self.probe.wait_stamp(f'{self.ns}/odom', arrival, start=self.first_odom)
        x, y, yaw = pose_of(final)
        error = (math.hypot(x - goal[0], y - goal[1]), abs(math.remainder(yaw - goal[2],
                                                                         2 * math.pi)))
        assert error[0] < TOLERANCE[0] and error[1] < TOLERANCE[1], error
        return error

    def assert_quiet(self, seconds=0.5):
        """After arrival: the last command was zero and no more come."""
        self.probe.spin_for(seconds)  # what was sent before arrival may still be on its way
        count = len(self.commands)
        self.probe.spin_for(seconds)
        assert len(self.commands) == count
        assert (self.commands[-1].linear.x, self.commands[-1].angular.z) == (0.0, 0.0)


def sinusoid_residual(values, t):
    """Relative RMS residual of the best fit A cos(kt) + B sin(kt) + C over k."""
    def residual(k):
        basis = np.column_stack([np.cos(k * t), np.sin(k * t), np.ones_like(t)])
        coef, *_ = np.linalg.lstsq(basis, values, rcond=None)
        return np.sqrt(np.mean((basis @ coef - values)**2))
    grid = np.linspace(0.01, 6.0, 600)
    best = grid[np.argmin([residual(k) for k in grid])]
    k = minimize_scalar(residual, bracket=(best - 0.01, best, best + 0.01)).x
    return residual(k) / (np.ptp(values) / 2)


# --- pure checks of the node's input validation ------------------------------------

def quaternion(x=0.0, y=0.0, z=0.0, w=0.0):
    return goal_msg(0.0, 0.0, quaternion=(x, y, z, w)).pose.orientation


def test_yaw_of_normalises_huge_and_non_unit_quaternions_and_names_bad_ones():
    from nh_sim.nodes.goal_checks import yaw_of
    assert yaw_of(quaternion(z=1e200)) == pytest.approx(math.pi)  # OverflowError before
    assert yaw_of(quaternion(z=1e308, w=1e308)) == pytest.approx(math.pi / 2)
    assert yaw_of(quaternion(z=2.0, w=2.0)) == pytest.approx(math.pi / 2)
    assert yaw_of(quaternion(z=-3e-300, w=3e-300)) == pytest.approx(-math.pi / 2)
    assert yaw_of(quaternion()) == 'zero orientation quaternion'
    assert yaw_of(quaternion(z=math.nan, w=1.0)) == 'non-finite orientation'
    assert yaw_of(quaternion(z=math.inf)) == 'non-finite orientation'


def test_positions_are_bounded():
    from nh_sim.nodes.goal_checks import POSITION_BOUND, pose_problem
    assert pose_problem(POSITION_BOUND, -POSITION_BOUND, 0.0) is None
    assert 'beyond' in pose_problem(1e200, 0.0, 0.0)  # killed the plan before
    assert 'beyond' in pose_problem(0.0, -2e6, 0.0)
    assert pose_problem(math.nan, 0.0, 0.0) == 'non-finite position'


# --- over topics -------------------------------------------------------------------

def test_no_flags_goal_reached_answering_each_odometry_once(loop, probe):
    topics = Topics(probe, NS, loop[1])
    topics.wait_ready()
    goal = (1.0, 0.5, 0.6)
    status, commands = topics.drive_to(goal, 12.0)
    error = topics.assert_arrived(goal, status)
    topics.assert_quiet()
    plan = topics.plans[topics.first_plan]  # the goal's first plan: its stamp starts it
    assert plan.header.frame_id == 'odom' and len(plan.poses) > 10
    stamp = status['_stamp']
    first, last = stamp_seconds(plan), stamp.sec + 1e-9 * stamp.nanosec
    answered = {round(stamp_seconds(m), 9) for m in topics.odom
                if first - 1e-9 <= stamp_seconds(m) <= last + 1e-9}
    # about one command per odometry stamp: exactly one per stamp received is tested in
    # test_steering; here a loaded machine drops some (the planner keeps only the newest)
    assert 0.6 * len(answered) <= len(commands) <= 1.02 * len(answered)
    # the optimum of (1.8.6)-(1.8.8) is sinusoidal (a circle, 1.8.19): so is the heading x1
    times = np.array([stamp_seconds(p) for p in plan.poses]) - first
    # (unwrapped: a disk that turned before starts from a heading of 2π, say, and a
    # quaternion and its negative are one attitude)
    heading = np.unwrap([2 * math.atan2(p.pose.orientation.z, p.pose.orientation.w)
                         for p in plan.poses])
    assert sinusoid_residual(heading, times) < 1e-6
    print(f'no flags, rtf 1: error {error[0]:.3e} m {error[1]:.3e} rad, corrections '
          f"{status['corrections']}")


@pytest.mark.parametrize('real_time_factor, horizon', [(5.0, 5.0), (0.5, 2.0)])
def test_goal_reached_at_real_time_factor(loop, probe, real_time_factor, horizon):
    topics = Topics(probe, NS, loop[1])
    topics.wait_ready()
    topics.move_simulator(ORIGIN, real_time_factor=real_time_factor)
    assert all(r.successful for r in probe.set_parameters(f'{NS}/planner', horizon=horizon))
    try:
        goal = (1.0, 0.5, 0.6)
        status, _ = topics.drive_to(goal, horizon / real_time_factor + 15.0)
        error = topics.assert_arrived(goal, status)
        topics.assert_quiet()
        print(f'rtf {real_time_factor}: error {error[0]:.3e} m {error[1]:.3e} rad, '
              f"corrections {status['corrections']}")
    finally:
        probe.set_parameters(f'{NS}/disk_sim', real_time_factor=1.0)
        probe.set_parameters(f'{NS}/planner', horizon=5.0)


def test_sideways_goal_from_100_0_0(loop, probe):
    """Regression: 10.5 m/s peak and an 8.3 m excursion when planning in absolute coordinates."""
    topics = Topics(probe, NS, loop[1])
    topics.wait_ready()
    topics.move_simulator([100.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    try:
        first_odom = len(topics.odom)
        goal = (100.0, 0.5, 0.0)
        status, commands = topics.drive_to(goal, 15.0)
        topics.assert_arrived(goal, status)
        assert max(abs(c.linear.x) for c in commands) < 0.6
        path = np.array([pose_of(m)[:2] for m in topics.odom[first_odom:]])
        assert np.max(np.hypot(path[:, 0] - 100.0, path[:, 1])) < 1.0
    finally:
        topics.move_simulator(ORIGIN)


@pytest.fixture
def quick(loop, probe):
    """The module's pair with a short horizon (rtf 1: robust on a loaded machine)."""
    topics = Topics(probe, NS, loop[1])
    topics.wait_ready()
    assert all(r.successful for r in probe.set_parameters(f'{NS}/planner',
                                                          horizon=QUICK_HORIZON))
    yield topics
    probe.set_parameters(f'{NS}/planner', horizon=5.0)
    topics.move_simulator(ORIGIN)


def test_sideways_move_and_preemption(quick, probe):
    """A pure sideways move (the hardest), pre-empting a goal in progress."""
    quick.move_simulator([0.2, -0.3, 2.0, 0.0, 0.0, 0.0])
    x, y, yaw = pose_of(quick.odom[-1])
    commands = len(quick.commands)
    quick.goal_pub.publish(goal_msg(x + 2.0, y, yaw))
    probe.wait_for(lambda: len(quick.commands) > commands + 5, 15.0, 'the first goal under way')
    sideways = (x - 0.5 * math.sin(yaw), y + 0.5 * math.cos(yaw), yaw)
    status, _ = quick.drive_to(sideways, 15.0)
    quick.assert_arrived(sideways, status)


def test_each_answer_names_its_own_goal(quick, probe):
    """Issue 32's race: the planner republishes its answer to the goal before (once a
    second) after a new goal is sent, so a client that takes the first ``arrived`` after
    sending read the old goal's arrival as the new one's (CI failed so: 'arrived' 4.6e-5 m,
    the disk at the start pose). The probe lets the planner's statuses about goal A queue
    unread for two of its diagnostics periods, then sends B: the first final state it reads
    after sending is A's ``arrived``; the answer naming B's stamp is B's own, one sequence
    number later, and the disk is at B. Then two goals back to back (C pre-empted by D at
    once): each status names the goal it answers, in order, and the last answer is D's."""
    x, y, yaw = pose_of(quick.odom[-1])

    def ahead(distance, turn=0.0):
        return x + distance * math.cos(yaw), y + distance * math.sin(yaw), yaw + turn
    goal_a = goal_msg(*ahead(0.2))
    quick.goal_pub.publish(goal_a)
    answer_a = quick.finished(goal_a, 15.0, 'goal A')
    assert answer_a['state'] == 'arrived', answer_a
    time.sleep(2.5)  # not a wait for a condition: unread statuses about A pile up meanwhile
    since = len(quick.diagnostics)
    goal_b = ahead(0.5, 0.3)
    answer_b, _ = quick.drive_to(goal_b, 15.0)
    quick.assert_arrived(goal_b, answer_b)
    assert int(answer_b['goal_sequence']) == int(answer_a['goal_sequence']) + 1, answer_b
    later = [{kv.key: kv.value for kv in status.values}
             for array in quick.diagnostics[since:] for status in array.status
             if status.name == f'{NS}/planner: planner']
    first_final = next(v for v in later if v['state'] in DONE)
    print(f"first final state read after sending B: {first_final['state']} naming goal "
          f"{first_final['goal_sequence']} (B is {answer_b['goal_sequence']})")
    sequences = [int(v['goal_sequence']) for v in later]
    assert sequences == sorted(sequences), sequences
    goal_c, goal_d = goal_msg(*ahead(0.8, 0.6)), goal_msg(*ahead(0.4, -0.2))
    since = len(quick.diagnostics)
    quick.goal_pub.publish(goal_c)
    quick.goal_pub.publish(goal_d)
    answer_d = quick.finished(goal_d, 15.0, 'goal D')
    quick.assert_arrived(ahead(0.4, -0.2), answer_d)
    named = [(v['goal_sequence'], v['goal_stamp']) for v in
             ({kv.key: kv.value for kv in status.values}
              for array in quick.diagnostics[since:] for status in array.status
              if status.name == f'{NS}/planner: planner')]
    stamps = {str(int(answer_b['goal_sequence']) + 1): stamp_text(goal_c.header.stamp),
              str(int(answer_b['goal_sequence']) + 2): stamp_text(goal_d.header.stamp),
              answer_b['goal_sequence']: answer_b['goal_stamp']}
    assert all(stamps[sequence] == stamp for sequence, stamp in named), named
    assert named[-1] == (answer_d['goal_sequence'], stamp_text(goal_d.header.stamp))


def test_speed_limits_lengthen_the_horizon_or_refuse(quick, loop, probe):
    assert all(r.successful for r in probe.set_parameters(f'{NS}/planner', max_speed=0.1))
    try:
        x, y, yaw = pose_of(quick.odom[-1])  # wherever an earlier test left the disk
        # 0.3 m straight ahead: 0.15 m/s over 2 s, 0.1 m/s over 3 s
        goal = (x + 0.3 * math.cos(yaw), y + 0.3 * math.sin(yaw), yaw)
        status, commands = quick.drive_to(goal, 15.0)
        quick.assert_arrived(goal, status)
        assert status['speed_limits'] == 'horizon lengthened to 3 s'
        assert max(abs(c.linear.x) for c in commands) <= 0.1 * 1.001
        before = len(quick.commands)
        status, _ = quick.drive_to((9e5, 0.0, 0.0), 5.0)
        assert status['state'] == 'refused' and status['speed_limits'].startswith('goal refused')
        # the refusal's one zero command, on cmd_vel: it may come after the status (a
        # run with a core kept busy read the status first)
        quick.probe.wait_for(lambda: len(quick.commands) > before, 10.0,
                             'the zero command of the refused goal')
        quick.assert_quiet()
        commands = quick.commands[before:]
        assert len(commands) == 1 and commands[0].linear.x == 0.0
        assert 'refused' in loop[1].output()
    finally:
        probe.set_parameters(f'{NS}/planner', max_speed=2.0)


def test_bad_goals_are_rejected_and_huge_quaternions_normalised(quick, loop, probe):
    """Regression: orientation z = 1e200 or position x = 1e200 killed the planner."""
    before = int(quick.status()['rejected_goals'])
    count = len(quick.commands)
    for msg in [goal_msg(1e200, 0.0, 0.0), goal_msg(math.nan, 0.0, 0.0),
                goal_msg(0.0, 2e6, 0.0), goal_msg(1.0, 0.0, 0.0, frame='map'),
                goal_msg(1.0, 0.0, quaternion=(0.0, 0.0, 0.0, 0.0)),
                goal_msg(1.0, 0.0, quaternion=(0.0, 0.0, math.inf, 1.0))]:
        quick.goal_pub.publish(msg)
    probe.wait_for(lambda: int(quick.status()['rejected_goals']) == before + 6, 5.0,
                   'six rejections')
    assert len(quick.commands) == count and loop[1].running()
    output = loop[1].output()
    for reason in ('beyond |x|, |y| <= 1e+06 m', 'non-finite position', "frame 'map'",
                   'zero orientation quaternion', 'non-finite orientation'):
        assert reason in output, reason
    goal = (0.3, 0.1, math.pi)  # orientation (0, 0, 1e200, 0): yaw π
    status, _ = quick.drive_to(goal, 15.0, goal_msg(0.3, 0.1, quaternion=(0.0, 0.0, 1e200, 0.0)))
    quick.assert_arrived(goal, status)


def bad_odometry(stamp):
    messages = []
    for change in ['x', 'huge', 'quaternion', 'orientation', 'twist']:
        msg = Odometry()
        msg.header.frame_id, msg.header.stamp = 'odom', stamp
        msg.pose.pose.orientation.w = 1.0
        if change == 'x':
            msg.pose.pose.position.x = math.nan
        elif change == 'huge':
            msg.pose.pose.position.y = 1e200
        elif change == 'quaternion':
            msg.pose.pose.orientation.w = 0.0
        elif change == 'orientation':
            msg.pose.pose.orientation.z = -math.inf
        else:
            msg.twist.twist.angular.z = math.nan
        messages.append(msg)
    return messages


def test_bad_odometry_is_ignored_and_the_planner_keeps_serving(quick, loop, probe):
    before = int(quick.status()['ignored_odom'])
    odom_pub = probe.publisher(Odometry, f'{NS}/odom')
    for count, msg in enumerate(bad_odometry(quick.odom[-1].header.stamp), start=1):
        # one at a time: the planner keeps only the newest odometry message
        probe.wait_for(lambda: odom_pub.publish(msg) or probe.spin_for(0.2) or int(
            quick.status()['ignored_odom']) >= before + count, 5.0, f'ignored odometry {count}')
    assert 'ignored odom' in loop[1].output()
    goal = (0.5, -0.2, -0.4)
    status, _ = quick.drive_to(goal, 15.0)
    quick.assert_arrived(goal, status)
    assert status['callback_exceptions'] == '0'


def test_shipped_configs_planner_first_goal_before_the_simulator(probe):
    """Both --params-file config/*.yaml (root namespace, as the files name the nodes)."""
    planner = NodeProcess('planner', '--params-file', 'config/planner.yaml')
    sim = None
    try:
        topics = Topics(probe, '', planner)
        probe.wait_for(lambda: topics.status() is not None, 15.0, 'the planner')
        goal = (1.0, 0.5, 0.6)
        msg = goal_msg(*goal)
        topics.goal_pub.publish(msg)
        probe.wait_for(lambda: (topics.answer(msg) or {}).get('state') == 'waiting_for_odom',
                       5.0, 'a planner waiting for odometry')
        sim = NodeProcess('disk_sim', '--params-file', 'config/disk_sim.yaml')
        status = topics.finished(msg, 25.0, 'arrival')
        error = topics.assert_arrived(goal, status)
        print(f'config files, planner first: error {error[0]:.3e} m {error[1]:.3e} rad, '
              f"corrections {status['corrections']}")
    finally:
        stop_clean(planner, sim)


@pytest.mark.parametrize('simulator', [{'use_sim_time': True}, {'publish_clock': True}],
                         ids=['simulator use_sim_time', 'simulator publish_clock'])
def test_planner_on_sim_time_started_first(probe, simulator):
    """use_sim_time:=true on the planner, and on the simulator or /clock from it."""
    ns = '/test_planner_sim_time'
    planner = started('planner', ns, use_sim_time=True)
    sim = None
    try:
        topics = Topics(probe, ns, planner)
        probe.wait_for(lambda: topics.status() is not None, 15.0, 'the planner')
        sim = started('disk_sim', ns, **simulator)
        probe.wait_for(lambda: len({stamp_seconds(m) for m in topics.odom}) >= 3, 10.0,
                       'advancing odometry')
        goal = (1.0, 0.5, 0.6)
        status, _ = topics.drive_to(goal, 15.0)
        error = topics.assert_arrived(goal, status)
        topics.assert_quiet()
        print(f'planner use_sim_time, simulator {simulator}: error {error[0]:.3e} m '
              f"{error[1]:.3e} rad, corrections {status['corrections']}")
    finally:
        stop_clean(planner, sim)


def lockstep_run(probe, ns, goal, period=0.02, timeout=60.0):
    """The probe as a lockstep unicycle: publish odom, wait for one cmd_vel (republishing
    the same stamp meanwhile), advance one period with it. Until the planner goes quiet.

    Returns [(stamp, (V, ω))] and the final pose."""
    odom_pub = probe.publisher(Odometry, f'{ns}/odom')
    answers = probe.listen(Twist, f'{ns}/cmd_vel')
    goal_pub = probe.publisher(PoseStamped, f'{ns}/goal_pose')
    pose, stamp, in_force, log = np.zeros(3), 0.0, (0.0, 0.0), []

    def publish():
        msg = Odometry()
        msg.header.frame_id, msg.header.stamp = 'odom', msgs.time_msg(stamp)
        msg.pose.pose.position.x, msg.pose.pose.position.y = pose[0], pose[1]
        msg.pose.pose.orientation.z = math.sin(pose[2] / 2)
        msg.pose.pose.orientation.w = math.cos(pose[2] / 2)
        msg.twist.twist.linear.x, msg.twist.twist.angular.z = in_force
        odom_pub.publish(msg)
    publish()
    probe.spin_for(0.3)
    answers.clear()
    goal_pub.publish(goal_msg(*goal))
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            probe.wait_for(lambda: answers or publish(), 1.0, 'an answer')
        except AssertionError:
            return log, pose  # quiet
        # a second answer to a stamp (published twice or more) would be here by the next one
        assert len(answers) == 1, f'{len(answers)} answers around stamp {stamp}'
        command = answers.pop()
        in_force = (command.linear.x, command.angular.z)
        log.append((stamp, in_force))
        pose = unicycle_flow(pose, *in_force, period)
        stamp = round(stamp + period, 9)
        publish()
    raise AssertionError(f'the planner did not go quiet within {timeout} s')


def test_lockstep_one_answer_per_stamp_and_two_runs_bitwise_identical(probe):
    """What a lockstep simulator needs: each stamp answered once, the same stamp republished
    while waiting never; a second run (stamps from 0 again: a new time base) repeats the
    first bit for bit."""
    ns = '/test_planner_lockstep'
    planner = started('planner', ns)
    try:
        goal = (1.0, 0.5, 0.6)
        runs = [lockstep_run(probe, ns, goal) for _ in range(2)]
        (first, pose), (second, _) = runs
        assert first == second
        assert [s for s, _ in first] == pytest.approx(np.arange(len(first)) * 0.02, abs=1e-9)
        assert first[-1][1] == (0.0, 0.0)
        assert math.hypot(pose[0] - goal[0], pose[1] - goal[1]) < 1e-5
        assert abs(pose[2] - goal[2]) < 1e-9
    finally:
        stop_clean(planner)
