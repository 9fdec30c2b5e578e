"""gait_planner + roller_racer_sim over real topics, as users start them.

The shipped pair (config/gait_planner.yaml, config/roller_racer_gait.yaml) in lock-step at
real_time_factor 20, in either start order: from rest the racer reaches the issue's goal
(1.0, 0.3) within 0.05 m by 60 s of simulation time and stops oscillating, every stamp
answered once (counted by the simulator). A planner on its own, started with no flags (wheel_damping 0: goals refused
with the reason), is then attacked with bad goals, measurements and parameters and keeps
serving.
"""

import math

import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray

from nh_sim.nodes import msgs
from nh_sim.nodes.goal_answers import stamp_text
from rosutil import (NodeProcess, answer_to, diagnostics_of, goal_msg, recent_diagnostics,
                     run_to_exit, wait_answer,
                     shipped_parameters, stamp_seconds, started)

GOAL = (1.0, 0.3)
DONE = ('arrived', 'failed', 'refused')
FAST = ('-p', 'lockstep:=true', '-p', 'real_time_factor:=20.0')


PUBLISH_RATE = shipped_parameters('roller_racer_sim', 'roller_racer_gait')['publish_rate']


def settled_report(diagnostics, name, odom, joints):
    """The simulator's newest report once it and the one before show one sim_time, that
    of the newest odom and joint_states received; else None."""
    reports = recent_diagnostics(diagnostics, name, 2)
    if len(reports) < 2 or reports[0]['sim_time'] != reports[1]['sim_time'] or not joints:
        return None
    now = float(reports[0]['sim_time'])
    newest = (stamp_seconds(odom[-1]), stamp_seconds(joints[-1]))
    return reports[0] if all(abs(t - now) < 1e-6 for t in newest) else None


def start_pair(planner_first: bool, ns: str):
    planner = lambda: NodeProcess('gait_planner', '-r', f'__ns:={ns}',  # noqa: E731
                                  '--params-file', 'config/gait_planner.yaml')
    sim = lambda: NodeProcess('roller_racer_sim', '-r', f'__ns:={ns}',  # noqa: E731
                              '--params-file', 'config/roller_racer_gait.yaml', *FAST)
    return (planner(), sim()) if planner_first else (sim(), planner())[::-1]


@pytest.mark.parametrize('planner_first', [True, False], ids=['planner first', 'sim first'])
def test_shipped_pair_reaches_the_goal_and_stops(module_probe, planner_first):
    ns = f'/test_gait_{"planner" if planner_first else "sim"}_first'
    odom = module_probe.listen(Odometry, f'{ns}/odom')
    joints = module_probe.listen(JointState, f'{ns}/joint_states')
    diagnostics = module_probe.listen(DiagnosticArray, '/diagnostics')
    planner, sim = start_pair(planner_first, ns)
    try:
        # the goal once the planner has the simulator's plant (on a loaded machine the
        # simulator's parameter services can be found later than its odometry)
        module_probe.wait_for(lambda: odom and (diagnostics_of(
            diagnostics, f'{ns}/gait_planner') or {}).get('plant_source')
            == f'from {ns}/roller_racer_sim', 30.0, 'the planner with the plant of the simulator')
        goal = goal_msg(*GOAL)
        module_probe.publisher(PoseStamped, f'{ns}/goal_pose').publish(goal)
        report = wait_answer(module_probe, diagnostics, f'{ns}/gait_planner', goal, DONE, 30.0,
                             'the racer to arrive', progress=lambda: len(odom))
        # settled: two simulator reports in a row at one time (a lock-step simulator nobody
        # commands waits), and its newest measurements have come
        settled = module_probe.wait_for(
            lambda: settled_report(diagnostics, f'{ns}/roller_racer_sim', odom, joints), 30.0,
            'the racer to settle')
        last = odom[-1]
        position = last.pose.pose.position
        miss = math.hypot(position.x - GOAL[0], position.y - GOAL[1])
        assert report['state'] == 'arrived' and stamp_seconds(last) < 60.0, report
        assert miss < 0.05, miss
        assert abs(joints[-1].velocity[0]) < 1e-3 and abs(last.twist.twist.linear.x) < 2e-3
        # each stamp answered once, counted where nothing is lost: in lock-step every
        # release of a publish period took one command, and the simulator counts them all
        releases = round(float(settled['sim_time']) * PUBLISH_RATE)
        assert releases <= int(settled['accepted_commands']) <= releases + 1, settled
    finally:
        codes = [planner.stop(), sim.stop()]
    assert codes == [0, 0], planner.output()[-3000:]


@pytest.fixture(scope='module')
def lone_planner():
    planner = started('gait_planner', '/test_gait_lone')
    yield planner
    assert planner.stop() == 0, planner.output()[-3000:]


def measurement(stamp, x=0.0, v=0.0, phi=0.0, phi_dot=0.0, names=('handlebar',)):
    o = Odometry()
    o.header.stamp = msgs.time_msg(stamp)
    o.header.frame_id = 'odom'
    o.pose.pose.position.x = x
    o.pose.pose.orientation.w = 1.0
    o.twist.twist.linear.x = v
    j = JointState()
    j.header.stamp = o.header.stamp
    j.name = list(names)
    j.position = [phi] * len(names)
    j.velocity = [phi_dot] * len(names)
    return o, j


def test_no_flags_refuses_goals_then_hostile_inputs_leave_it_serving(module_probe,
                                                                     lone_planner):
    ns = '/test_gait_lone'
    diagnostics = module_probe.listen(DiagnosticArray, '/diagnostics')
    efforts = module_probe.listen(Float64MultiArray, f'{ns}/effort_cmd')
    module_probe.wait_for(lambda: diagnostics_of(diagnostics, f'{ns}/gait_planner'), 30.0,
                          'the lone planner')
    goals = module_probe.publisher(PoseStamped, f'{ns}/goal_pose')
    odom_pub = module_probe.publisher(Odometry, f'{ns}/odom')
    joint_pub = module_probe.publisher(JointState, f'{ns}/joint_states')

    def report():
        return diagnostics_of(diagnostics, f'{ns}/gait_planner')

    first = goal_msg(*GOAL)
    goals.publish(first)  # wheel_damping 0 (the simulator's default): refused
    wait_answer(module_probe, diagnostics, f'{ns}/gait_planner', first, ('refused',), 10.0,
                'a refusal')
    assert 'wheel_damping' in report()['reason'] and report()['rejected_goals'] == '1'
    results = module_probe.set_parameters(f'{ns}/gait_planner', wheel_damping=-1.0)
    assert not results[0].successful
    results = module_probe.set_parameters(f'{ns}/gait_planner', max_gait_frequency=1.0)
    assert not results[0].successful and 'max_gait_frequency' in results[0].reason
    results = module_probe.set_parameters(f'{ns}/gait_planner', phi_limit=3.0)
    assert not results[0].successful and 'jack-knife' in results[0].reason
    assert module_probe.set_parameters(f'{ns}/gait_planner', wheel_damping=0.1)[0].successful
    bad_goals = (goal_msg(math.nan, 0.0), goal_msg(1e9, 0.0), goal_msg(1.0, 0.0, frame='map'))
    for bad in bad_goals:
        goals.publish(bad)
    module_probe.wait_for(lambda: report()['rejected_goals'] == '4', 10.0, 'rejections')
    for bad, reason in zip(bad_goals, ('non-finite', 'beyond', "frame 'map'")):
        refusal = answer_to(diagnostics, f'{ns}/gait_planner', bad)  # each names its goal
        assert reason in refusal['refused_goal_reason'], refusal
        assert refusal['goal_stamp'] == stamp_text(first.header.stamp), refusal
    taken = goal_msg(*GOAL)
    goals.publish(taken)
    wait_answer(module_probe, diagnostics, f'{ns}/gait_planner', taken, ('steering',), 10.0,
                'steering')
    assert report()['goal_sequence'] == '5', report()
    hostile = [measurement(1.0, x=math.nan), measurement(1.02, v=1e300),
               measurement(1.04, phi_dot=math.inf), measurement(1.06, names=('wheel',)),
               measurement(1.08, names=())]
    for count, (o, j) in enumerate(hostile, start=1):  # one at a time: only the newest waits
        odom_pub.publish(o)
        joint_pub.publish(j)
        module_probe.wait_for(lambda: report()['ignored_measurements'] == str(count), 10.0,
                              f'hostile measurement {count} ignored')
    for k in range(5):
        before = len(efforts)
        o, j = measurement(1.1 + 0.02 * k)
        odom_pub.publish(o)
        joint_pub.publish(j)
        module_probe.wait_for(lambda: len(efforts) > before, 10.0, f'answer {k}')
    assert all(math.isfinite(m.data[0]) for m in efforts)
    assert report()['callback_exceptions'] == '0' and lone_planner.running()


def test_inconsistent_plant_or_gait_at_start_up_exits_2_naming_the_parameter():
    code, output = run_to_exit('gait_planner', '-p', 'max_gait_frequency:=1.0')
    assert code == 2 and "invalid parameter 'max_gait_frequency'" in output, output
