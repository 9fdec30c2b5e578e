"""fleet_sim: each vehicle's topics as a single disk_sim under its namespace would have them."""

import math

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from std_srvs.srv import Empty

from nh_sim.fleet import FleetSimulation
from nh_sim.models import ChaplyginSleigh, VerticalDisk
from nh_sim.simulation import Simulation
from rosutil import diagnostics_of, started

NS = '/test_fleet'


@pytest.mark.parametrize('model, mode', [
    (VerticalDisk(), 'kinematic'), (VerticalDisk(), 'dynamic'),
    (ChaplyginSleigh(), 'dynamic'), (ChaplyginSleigh(), 'kinematic')])
def test_batched_fleet_equals_separate_simulations(model, mode):
    rng = np.random.default_rng(0)
    starts, commands = rng.normal(size=(4, len(model.state_names))), rng.normal(size=(4, 2))
    fleet = FleetSimulation(model, mode, 1e-3, starts)
    fleet.commands = commands.T.copy()
    for _ in range(500):
        fleet.step()
    for i in range(4):
        single = Simulation(model, mode, 1e-3, starts[i])
        single.command = commands[i]
        single.run(0.5)
        np.testing.assert_allclose(single.state, fleet.state(i), rtol=0, atol=1e-12)


@pytest.fixture(scope='module')
def fleet():
    process = started('fleet_sim', NS, vehicles='[a, b, c]',
                      **{'b.initial_state': '[1.0, 2.0, 0.0, 0.0, 0.0, 0.0]'})
    yield process
    assert process.stop() == 0, process.output()


def test_each_vehicle_has_its_own_topics_state_and_commands(fleet, probe):
    odom = {name: probe.listen(Odometry, f'{NS}/{name}/odom') for name in 'abc'}
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    pub = probe.publisher(Twist, f'{NS}/b/cmd_vel')
    bad = probe.publisher(Twist, f'{NS}/c/cmd_vel')
    command = Twist()
    command.linear.x, command.angular.z = 0.4, 0.8
    probe.wait_for(lambda: pub.publish(command) or probe.spin_for(0.05) or (
        odom['b'] and odom['b'][-1].twist.twist.linear.x == 0.4), 10.0, 'b moving')
    moving = lambda: [m for m in odom['b'] if m.twist.twist.linear.x == 0.4]  # noqa: E731
    probe.wait_for(lambda: pub.publish(command) or probe.spin_for(0.05) or len(moving()) > 25,
                   30.0, '25 periods of b under the command', progress=lambda: len(odom['b']))
    nan = Twist()
    nan.linear.x = math.nan
    bad.publish(nan)
    moving = moving()
    centres = np.array([[m.pose.pose.position.x - 0.5 * math.sin(2 * math.atan2(
        m.pose.pose.orientation.z, m.pose.pose.orientation.w)),
        m.pose.pose.position.y + 0.5 * math.cos(2 * math.atan2(
            m.pose.pose.orientation.z, m.pose.pose.orientation.w))] for m in moving])
    assert len(moving) > 20 and np.ptp(centres, axis=0).max() < 1e-9
    assert centres[0] == pytest.approx([1.0, 2.5])  # b started at (1, 2), heading 0
    a_pose = odom['a'][-1].pose.pose.position
    assert (a_pose.x, a_pose.y) == (0.0, 0.0) and odom['a'][-1].twist.twist.linear.x == 0.0
    probe.wait_for(lambda: (diagnostics_of(diagnostics, f'{NS}/fleet_sim') or {}).get(
        'rejected_cmd_vel') == '1', 5.0, 'the rejection counted')
    assert diagnostics_of(diagnostics, f'{NS}/fleet_sim')['vehicles'] == '3'
    probe.call(Empty, f'{NS}/fleet_sim/reset', Empty.Request())
    since = len(odom['b'])  # messages in flight may still carry the pose before the reset
    probe.wait_for(lambda: any(math.hypot(m.pose.pose.position.x - 1.0, m.pose.pose.position.y
                                          - 2.0) < 0.05 for m in odom['b'][since:]),
                   10.0, 'b back at its initial state')


def test_a_vehicle_turning_non_finite_is_frozen_and_the_others_go_on():
    fleet = FleetSimulation(VerticalDisk(), 'dynamic', 1e-3, np.zeros((3, 6)))
    fleet.commands[:, 1] = [math.inf, 0.0]
    fleet.commands[:, 2] = [0.0, 0.01]
    fleet.step()
    frozen = fleet.state(1).copy()
    for _ in range(10):
        fleet.step()
    assert fleet.faults[1] is not None and fleet.faults[0] is None and fleet.faults[2] is None
    assert np.array_equal(fleet.state(1), frozen) and fleet.state(2)[5] > 0
    fleet.reset(1, np.zeros(6))
    assert fleet.faults[1] is None
    fleet.commands[:, 1] = [0.0, 0.01]
    fleet.step()
    assert fleet.state(1)[5] > 0
