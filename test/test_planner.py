"""planner + disk_sim over real topics: goals reached within 5 mm / 0.01 rad in time.

The simulator publishes /clock and the planner runs on it (use_sim_time), as the
README prescribes. One pair of processes serves the whole module.
"""

import math
import time

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry, Path

from rosutil import diagnostics_of, started

NS = '/test_planner'
HORIZON = 5.0


@pytest.fixture(scope='module')
def loop():
    sim = started('disk_sim', NS, publish_clock='true')
    planner = started('planner', NS, use_sim_time='true', horizon=HORIZON)
    yield sim, planner
    assert sim.stop() == 0 and planner.stop() == 0


def goal_msg(x, y, yaw, frame='odom'):
    msg = PoseStamped()
    msg.header.frame_id = frame
    msg.pose.position.x, msg.pose.position.y = x, y
    msg.pose.orientation.z, msg.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    return msg


def pose_of(odom):
    p, q = odom.pose.pose.position, odom.pose.pose.orientation
    return p.x, p.y, 2 * math.atan2(q.z, q.w)


def planner_state(diagnostics):
    return (diagnostics_of(diagnostics, f'{NS}/planner') or {}).get('state')


def drive_to(probe, goal, timeout):
    """Send ``goal``; wait for 'arrived'; return (seconds taken, cmd_vel received)."""
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    commands = probe.listen(Twist, f'{NS}/cmd_vel')
    pub = probe.publisher(PoseStamped, f'{NS}/goal_pose')
    probe.wait_for(lambda: planner_state(diagnostics) is not None, 10.0, 'the planner')
    first = len(commands)
    start = time.monotonic()
    pub.publish(goal_msg(*goal))
    probe.wait_for(lambda: planner_state(diagnostics) == 'steering', 5.0, 'steering')
    probe.wait_for(lambda: planner_state(diagnostics) in ('arrived', 'failed'), timeout,
                   'arrival')
    return time.monotonic() - start, commands[first:]


def assert_at(odom, goal):
    x, y, yaw = pose_of(odom[-1])
    assert math.hypot(x - goal[0], y - goal[1]) < 0.005, (x, y)
    assert abs(math.remainder(yaw - goal[2], 2 * math.pi)) < 0.01, yaw


def sinusoid_residual(values, period):
    """Relative RMS residual of the best fit A cos(kt) + B sin(kt) + C over k."""
    t = np.arange(len(values)) * period
    best = math.inf
    for k in np.linspace(0.2, 6.0, 300):
        basis = np.column_stack([np.cos(k * t), np.sin(k * t), np.ones_like(t)])
        coef, *_ = np.linalg.lstsq(basis, values, rcond=None)
        best = min(best, np.sqrt(np.mean((basis @ coef - values)**2)))
    return best / (np.ptp(values) / 2)


@pytest.mark.parametrize('goal', [(1.0, 0.5, 0.6), (1.0, 1.0, 0.6)])
def test_goal_reached_within_tolerance_and_time(loop, probe, goal):
    odom = probe.listen(Odometry, f'{NS}/odom')
    plans = probe.listen(Path, f'{NS}/plan')
    seconds, commands = drive_to(probe, goal, HORIZON + 4.0)
    assert seconds < HORIZON + 2.0
    probe.wait_messages(f'{NS}/odom', 3)
    assert_at(odom, goal)
    assert plans and plans[-1].header.frame_id == 'odom' and len(plans[-1].poses) > 10
    turn = np.array([c.angular.z for c in commands if c.angular.z != 0.0])
    assert len(turn) > 100 and sinusoid_residual(turn, 0.02) < 0.05


def test_sideways_move_and_preemption(loop, probe):
    """A pure sideways move (the hardest), pre-empting a goal in progress."""
    odom = probe.listen(Odometry, f'{NS}/odom')
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    pub = probe.publisher(PoseStamped, f'{NS}/goal_pose')
    x, y, yaw = pose_of(odom[-1]) if odom else pose_of(probe.wait_messages(f'{NS}/odom', 1)[0])
    pub.publish(goal_msg(x + 2.0, y, yaw))
    probe.spin_for(1.0)
    sideways = (x - 0.5 * math.sin(yaw), y + 0.5 * math.cos(yaw), yaw)
    seconds, _ = drive_to(probe, sideways, HORIZON + 4.0)
    assert seconds < HORIZON + 2.0
    probe.wait_messages(f'{NS}/odom', 3)
    assert_at(odom, sideways)
    assert diagnostics_of(diagnostics, f'{NS}/planner')['corrections'] in ('0', '1', '2', '3')


def test_bad_goals_are_rejected_and_change_nothing(loop, probe):
    odom = probe.listen(Odometry, f'{NS}/odom')
    commands = probe.listen(Twist, f'{NS}/cmd_vel')
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    pub = probe.publisher(PoseStamped, f'{NS}/goal_pose')
    probe.wait_for(lambda: planner_state(diagnostics) == 'arrived', 10.0, 'an arrived planner')
    before = pose_of(probe.wait_messages(f'{NS}/odom', 1)[0])
    pub.publish(goal_msg(math.nan, 0.0, 0.0))
    pub.publish(goal_msg(1.0, 0.0, 0.0, frame='map'))
    probe.spin_for(1.5)
    assert planner_state(diagnostics) == 'arrived' and not commands
    assert pose_of(odom[-1]) == pytest.approx(before, abs=1e-12)
    output = loop[1].output()
    assert 'rejected goal_pose: non-finite' in output and "frame 'map'" in output
