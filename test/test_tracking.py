"""Effort-driven vehicles to a goal (issue 13): the Heisenberg plan as the reference,
computed torque on its (v, ω) as the means, for the vertical disk (§1.4) and the
Chaplygin sleigh (§1.7) in dynamic mode; ROS-free, then over topics in lockstep."""

import math

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from std_msgs.msg import Float64MultiArray

from nh_sim.control.tracking import PLANTS, computed_torque, drive_to_goal, measured
from rosutil import goal_msg, stamp_seconds, started, stop_all, wait_answer

GOAL = (1.0, 0.5, 0.6)
TOLERANCE = (0.01, 0.02)  # m, rad: the issue's; the planner's default tolerance is tighter
SIMULATORS = {'disk': 'disk_sim', 'sleigh': 'sleigh_sim'}  # the Heisenberg plant: test_heisenberg
LOOPS = {plant: drive_to_goal(PLANTS[plant](), GOAL) for plant in SIMULATORS}


def velocity_rates(model, state, efforts):
    """(v', ω') of the generated equations of motion (1.4.4)–(1.4.5) / (1.7.3), (x'', y'')
    of (1.8.3)."""
    rates = model.rates(state, efforts)
    if plant_of(model) == 'heisenberg':
        return rates[3], rates[4]
    if plant_of(model) == 'disk':
        return model.radius * rates[5], rates[4]
    return rates[3], rates[4]


def plant_of(model):
    return next(name for name, cls in PLANTS.items() if isinstance(model, cls))


@pytest.mark.parametrize('plant', PLANTS)
def test_computed_torque_gives_the_asked_accelerations(plant):
    """The law inverts the generated dynamics at any state, other parameters too."""
    rng = np.random.default_rng(7)
    cls = PLANTS[plant]
    for model in (cls(), cls(**{p.name: p.default * 1.7 for p in cls.parameters})):
        for _ in range(20):
            state = rng.uniform(-2, 2, len(model.state_names))
            if plant == 'heisenberg':
                state = model.constrain('dynamic', 0.0, state, None)  # z' on (1.8.1)
            pose, velocity = measured(model, state)
            asked = rng.uniform(-3, 3, 2)
            efforts = computed_torque(model, pose, velocity, asked)
            assert velocity_rates(model, state, efforts) == pytest.approx(asked, abs=1e-9)


@pytest.mark.parametrize('plant', SIMULATORS)
def test_effort_loop_reaches_the_goal_and_stops_then_one_zero(plant):
    tracking, times, states, efforts = LOOPS[plant]
    model = PLANTS[plant]()
    assert tracking.steering.state == 'arrived'
    pose, velocity = measured(model, states[-1])
    assert math.hypot(pose[0] - GOAL[0], pose[1] - GOAL[1]) < TOLERANCE[0]
    assert abs(math.remainder(pose[2] - GOAL[2], 2 * math.pi)) < TOLERANCE[1]
    assert max(abs(v) for v in velocity) < 1e-9  # stopped
    assert list(efforts[-1]) == [0.0, 0.0] and np.any(efforts[-2] != 0.0)
    # the reference is followed closely all the way, and the plan needed no correction
    position_error, heading_error = tracking.peak_tracking_error
    assert position_error < 0.005 and heading_error < 0.01, tracking.peak_tracking_error
    # each answer acts for one period (20 ms); after the zero the planner is quiet
    assert times[-1] < 30.0 and np.diff(times) == pytest.approx(0.02, abs=1e-9)
    assert tracking.effort_integral == pytest.approx(np.sum(efforts**2) * 0.02, rel=1e-9)
    assert tracking.peak_effort == np.max(np.abs(efforts))
    print(f'{plant}: final error {tracking.steering.final_error}, peak tracking error '
          f'{tracking.peak_tracking_error}, integral |u|^2 dt {tracking.effort_integral:.6g}, '
          f'peak |u| {tracking.peak_effort:.6g}, corrections {tracking.steering.corrections}')


def test_disk_velocities_meet_the_reference_at_every_sample():
    """Deadbeat computed torque on the disk is exact: the measured (v, ω) at each sample
    is the plan's, so the velocity error while steering is rounding only (checked along
    the last plan, the replan from the measured pose at the last replan_period)."""
    tracking, times, states, _ = LOOPS['disk']
    model = PLANTS['disk']()
    steering = tracking.steering
    elapsed = times - steering.plan_start
    along = (elapsed > 1e-9) & (elapsed < steering.plan.duration - 1e-9)
    assert steering.corrections == 0 and np.count_nonzero(along) >= 10
    references = np.array(steering.plan.velocities_along(elapsed[along])).T
    for state, reference in zip(states[along], references):
        assert measured(model, state)[1] == pytest.approx(reference, abs=1e-9)



@pytest.mark.parametrize('plant', SIMULATORS)
def test_over_topics_in_lockstep_the_plant_reaches_the_goal_as_without_ros(probe, plant):
    ns = f'/test_tracking_{plant}'
    odom = probe.record(Odometry, f'{ns}/odom')
    efforts = probe.record(Float64MultiArray, f'{ns}/effort_cmd')
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    processes = [started(SIMULATORS[plant], ns, mode='dynamic', lockstep=True,
                         real_time_factor=0.0),
                 started('planner', ns, actuation='effort', plant=plant)]
    try:
        pub = probe.publisher(PoseStamped, f'{ns}/goal_pose', timeout=60.0)
        probe.wait_for(lambda: odom and probe.node.count_publishers(f'{ns}/effort_cmd') > 0,
                       20.0, 'odometry and the planner')
        goal = goal_msg(*GOAL)
        pub.publish(goal)
        status = wait_answer(probe, diagnostics, f'{ns}/planner', goal, ('arrived', 'failed'),
                             30.0, 'the planner to finish', progress=lambda: len(odom))
        final_stamp = LOOPS[plant][1][-1]  # lockstep: the sampled loop's last stamp
        probe.wait_for(lambda: stamp_seconds(odom[-1]) >= final_stamp - 1e-9, 30.0,
                       'the last odometry', progress=lambda: len(odom))
        # the zero answers the last odometry: it may still be on its way
        probe.wait_for(lambda: list(efforts[-1].data) == [0.0, 0.0], 30.0,
                       'the zero after the arrival')
    finally:
        codes = stop_all(processes)
    assert codes == [0, 0], [p.output()[-2000:] for p in processes]
    assert status['state'] == 'arrived' and status['actuation'] == 'effort', status
    final = odom[-1]
    p, q, twist = final.pose.pose.position, final.pose.pose.orientation, final.twist.twist
    heading = 2 * math.atan2(q.z, q.w)
    assert math.hypot(p.x - GOAL[0], p.y - GOAL[1]) < TOLERANCE[0]
    assert abs(math.remainder(heading - GOAL[2], 2 * math.pi)) < TOLERANCE[1]
    assert max(abs(twist.linear.x), abs(twist.angular.z)) < 1e-9
    assert np.any(np.array(efforts[-2].data) != 0.0)  # one zero, after the last effort
    # lockstep is the sampled loop without ROS: the same run, the same final stamp
    tracking, times, states, _ = LOOPS[plant]
    pose, _ = measured(PLANTS[plant](), states[-1])
    assert (p.x, p.y, heading) == pytest.approx(pose, abs=1e-6)
    assert stamp_seconds(final) == pytest.approx(times[-1], abs=1e-9)
    assert float(status['effort_integral']) == pytest.approx(tracking.effort_integral, rel=1e-4)
    print(f'{plant} over topics: tracking error ({status["peak_tracking_position_error"]} m, '
          f'{status["peak_tracking_heading_error"]} rad), integral |u|^2 dt '
          f'{status["effort_integral"]}, peak |u| {status["peak_effort"]}')
