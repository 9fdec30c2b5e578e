"""car_sim and trailer_sim over real topics, started as a user starts them (console script,
shipped config): car_sim paused and stepped (~/step), driven by cmd_vel (v, yaw rate r) as
ros2_controllers' steering controllers read it, runs its rear axle on the circle of radius
v / r; a yaw rate past the steering limit is clipped and /diagnostics counts it under its
limit. In dynamic mode, paused and stepped under a constant effort_cmd, it runs as the
in-process Simulation does. trailer_sim publishes every trailer's pose and hitch angle."""

import math

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseArray, Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray

from nh_sim.models.car import Car
from nh_sim.models.car_dynamics import DynamicCar
from nh_sim.simulation import Simulation
from rosutil import REPO, NodeProcess, diagnostics_of, shipped_parameters, stamp_seconds

NS = '/test_car_sim'
NODE = f'{NS}/car_sim'
TOPICS = [f'{NS}/odom', f'{NS}/joint_states']
TRAILERS_NS = '/test_trailer_sim'
DYNAMIC_NS = '/test_car_sim_dynamic'


@pytest.fixture(scope='module')
def car_sim():
    """Paused, a command held until the next (no timeout: the steps are not real time)."""
    sim = NodeProcess('car_sim', '--params-file', str(REPO / 'config/car_sim.yaml'), '-r',
                      f'__ns:={NS}', '-p', 'paused:=true', '-p', 'cmd_vel_timeout:=0.0')
    yield sim
    assert sim.stop() == 0, sim.output()


def twist(v, r):
    msg = Twist()
    msg.linear.x, msg.angular.z = v, r
    return msg


def drive(probe, pub, msg, periods):
    """Send ``msg`` to the paused car, ~/step it until its odometry has the commanded speed
    (the command taken: each test's speed is its own), then ``periods`` publish periods:
    the (odom, joint_states) of each."""
    pub.publish(msg)
    probe.wait_for(lambda: probe.step(NODE, TOPICS)[TOPICS[0]].twist.twist.linear.x
                   == msg.linear.x, 30.0, f'{msg.linear.x} m/s taken')
    return [tuple(probe.step(NODE, TOPICS).values()) for _ in range(periods)]


def test_cmd_vel_drives_the_rear_axle_on_the_circle_of_radius_v_over_r(car_sim, probe):
    v, r = 0.4, 0.8
    odom = probe.listen(Odometry, TOPICS[0])
    probe.listen(JointState, TOPICS[1])
    pub = probe.publisher(Twist, f'{NS}/cmd_vel', timeout=30.0)
    probe.wait_for(lambda: odom, 15.0, 'the paused car')
    # 1 s: the steering servo settles (20 τ); then 2 s on the circle
    stepped = drive(probe, pub, twist(v, r), 150)[50:]
    odom, joints = [m for m, _ in stepped], [j for _, j in stepped]
    assert stamp_seconds(odom[-1]) - stamp_seconds(odom[0]) == pytest.approx(99 * 0.02)
    points = np.array([(m.pose.pose.position.x, m.pose.pose.position.y) for m in odom])
    a, b, c = points[0], points[len(points) // 2], points[-1]
    centre = np.linalg.solve(2 * np.array([b - a, c - a]), [b @ b - a @ a, c @ c - a @ a])
    radii = np.hypot(*(points - centre).T)
    print(f'over topics: {len(points)} poses, {np.max(np.abs(radii - v / r)):.1e} m off '
          f'the circle of radius v/r')
    assert len(points) > 50 and np.max(np.abs(radii - v / r)) < 1e-6
    assert odom[-1].twist.twist.angular.z == pytest.approx(r, rel=1e-6)
    steering = dict(zip(joints[-1].name, joints[-1].position))
    assert steering['steering'] == pytest.approx(math.atan(Car().wheelbase * r / v), abs=1e-6)


def test_a_yaw_rate_past_the_steering_limit_is_clipped_and_counted(car_sim, probe):
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    odom = probe.listen(Odometry, TOPICS[0])
    probe.listen(JointState, TOPICS[1])
    pub = probe.publisher(Twist, f'{NS}/cmd_vel', timeout=30.0)
    probe.wait_for(lambda: odom, 15.0, 'the paused car')
    last, _ = drive(probe, pub, twist(0.5, 10.0), 60)[-1]
    limit = 0.5 * math.tan(Car().max_steering_angle) / Car().wheelbase
    assert last.twist.twist.angular.z == pytest.approx(limit, rel=1e-6)
    counted = lambda: (diagnostics_of(diagnostics, NODE) or {}).get(  # noqa: E731
        'clipped_cmd_vel_max_steering_angle')
    probe.wait_for(lambda: counted() and int(counted()) >= 1, 15.0, 'the clipped count')


def measured_state(odom, joints):
    """The car's state from one stamp's odometry and joint_states (every entry is there)."""
    q = odom.pose.pose.orientation
    named = dict(zip(joints.name, zip(joints.position, joints.velocity)))
    return [odom.pose.pose.position.x, odom.pose.pose.position.y, 2 * math.atan2(q.z, q.w),
            named['steering'][0], odom.twist.twist.linear.x, named['steering'][1],
            *(named[wheel][0] for wheel in Car.state_names[6:])]


def test_the_dynamic_car_stepped_under_an_effort_is_the_in_process_simulation(probe):
    """mode: dynamic, paused: effort_cmd (drive 0.4 N, steering 5e-4 N m) is held (the
    held measurement's steering effort shows it), then 50 ~/step periods from the initial
    state run as Simulation.as_node does in process, to 1e-9."""
    shipped = shipped_parameters('car_sim')
    initial = [0.0, 0.0, 0.3, 0.1, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0]
    effort = [0.4, 5e-4]
    node, topics = f'{DYNAMIC_NS}/car_sim', [f'{DYNAMIC_NS}/odom', f'{DYNAMIC_NS}/joint_states']
    odom, joints = probe.listen(Odometry, topics[0]), probe.listen(JointState, topics[1])
    sim = NodeProcess('car_sim', '--params-file', str(REPO / 'config/car_sim.yaml'), '-r',
                      f'__ns:={DYNAMIC_NS}', '-p', 'mode:=dynamic', '-p', 'paused:=true',
                      '-p', 'cmd_vel_timeout:=0.0', '-p', f'initial_state:={initial}')
    try:
        pub = probe.publisher(Float64MultiArray, f'{DYNAMIC_NS}/effort_cmd', timeout=30.0)
        pub.publish(Float64MultiArray(data=effort))
        probe.wait_for(lambda: joints and dict(zip(joints[-1].name, joints[-1].effort)).get(
            'steering') == effort[1], 20.0, 'the effort held by the paused car')
        assert stamp_seconds(odom[-1]) == 0.0
        stepped = [tuple(probe.step(node, topics).values()) for _ in range(50)]
    finally:
        code = sim.stop()
    assert code == 0, sim.output()
    model = DynamicCar(**{p.name: shipped[p.name] for p in DynamicCar.parameters})
    reference = Simulation.as_node(model, 'dynamic', initial, integrator=shipped['integrator'],
                                   dt=shipped['dt'], publish_rate=shipped['publish_rate'])
    reference.command = np.array(effort)
    times, states = reference.run(1.0, every=round(0.02 / shipped['dt']))
    measured = np.array([measured_state(o, j) for o, j in stepped])
    assert [stamp_seconds(o) for o, _ in stepped] == pytest.approx(times[1:], abs=1e-12)
    measured[:, 2] = states[1:, 2] + np.remainder(measured[:, 2] - states[1:, 2] + math.pi,
                                                  2 * math.pi) - math.pi  # yaw in (−π, π]
    worst = np.max(np.abs(measured - states[1:]))
    print(f'over topics: 50 stepped periods, {worst:.1e} from the in-process Simulation')
    assert np.ptp(states[:, 4]) > 0.1 and np.ptp(states[:, 3]) > 0.1  # it drives and steers
    assert worst < 1e-9


def test_trailer_sim_publishes_every_trailer_pose_and_hitch(probe):
    """Two trailers at hitch angles (0.3, −0.2) behind a car at (1, 2) heading 0.5: each
    axle d behind the one before along its own heading θ_i = θ_{i−1} − β_i."""
    hitches = [0.3, -0.2]
    state = [1.0, 2.0, 0.5] + [0.0] * 7 + hitches
    sim = NodeProcess('trailer_sim', '--params-file', str(REPO / 'config/trailer_sim.yaml'),
                      '-r', f'__ns:={TRAILERS_NS}', '-p', 'paused:=true',
                      '-p', f'initial_state:={state}')
    try:
        poses = probe.listen(PoseArray, f'{TRAILERS_NS}/trailer_poses')
        joints = probe.listen(JointState, f'{TRAILERS_NS}/joint_states')
        probe.wait_for(lambda: poses and joints, 20.0, 'the trailer poses and joints')
        d, (x, y, heading) = 0.4, state[:3]
        assert poses[-1].header.frame_id == 'odom' and len(poses[-1].poses) == 2
        for beta, pose in zip(hitches, poses[-1].poses):
            heading -= beta
            x, y = x - d * math.cos(heading), y - d * math.sin(heading)
            q = pose.orientation
            assert (pose.position.x, pose.position.y, 2 * math.atan2(q.z, q.w)) == \
                pytest.approx((x, y, heading), abs=1e-12)
        named = dict(zip(joints[-1].name, joints[-1].position))
        assert (named['hitch_1'], named['hitch_2']) == pytest.approx(hitches, abs=1e-15)
    finally:
        code = sim.stop()
    assert code == 0, sim.output()
