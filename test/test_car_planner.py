"""planner (plant: car, config/planner_car.yaml) steering car_sim (config/car_sim.yaml with
steering_input steering_rate) over real topics, as users start them: in lock-step and
free-running (real_time_factor 1, then 4), the planner or the simulator started first
(the other once the first is up). One pair of processes serves every test of its
configuration. The car reaches goal poses with the steering straight within 1 mm and
1 mrad, parks 0.5 m sideways, and on the way the steering angle and rate that car_sim
publishes stay within its limits (and car_sim clipped no command)."""

import bisect
import math

import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState

from nh_sim.models.car import SteeringRateCar
from rosutil import (REPO, NodeProcess, diagnostics_of, goal_msg, stamp_ns, stamp_seconds,
                     stop_all, wait_answer)

CAR = SteeringRateCar()  # car_sim's shipped geometry and limits are the model's defaults
TOLERANCE = 1e-3  # m; rad of heading and of steering (config/planner_car.yaml)
DONE = ('arrived', 'failed', 'refused')
CONFIGURATIONS = [pytest.param((lockstep, planner_first),
                               id=f'{"lockstep" if lockstep else "free"}-'
                                  f'{"planner" if planner_first else "sim"}-first')
                  for lockstep in (True, False) for planner_first in (True, False)]


class Pair:
    """The simulator (``car_sim``, ``trailer_sim``) and the planner of its shipped configs
    (config/planner_car.yaml, config/planner_trailer.yaml) in namespace ``ns``, one
    started after the other is up."""

    def __init__(self, probe, lockstep: bool, planner_first: bool, vehicle: str = 'car') -> None:
        self.probe, self.lockstep, self.simulator = probe, lockstep, f'{vehicle}_sim'
        self.ns = ns = f'/test_{vehicle}_{"lockstep" if lockstep else "free"}_' \
                       f'{"planner" if planner_first else "sim"}_first'
        self.odom = probe.listen(Odometry, f'{ns}/odom')
        self.joints = probe.record(JointState, f'{ns}/joint_states')
        self.diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
        pacing = ('-p', 'lockstep:=true', '-p', 'real_time_factor:=0.0') if lockstep else ()
        start_sim = lambda: NodeProcess(  # noqa: E731
            self.simulator, '--params-file', str(REPO / f'config/{self.simulator}.yaml'),
            '-r', f'__ns:={ns}', '-p', 'steering_input:=steering_rate', *pacing)
        start_planner = lambda: NodeProcess(  # noqa: E731
            'planner', '--params-file', str(REPO / f'config/planner_{vehicle}.yaml'),
            '-r', f'__ns:={ns}')
        first, up = (start_planner, self.planner) if planner_first else (start_sim, self.sim)
        self.processes = [first()]
        try:
            probe.wait_for(up, 30.0, f'{ns}: the first node up')
            self.processes.append((start_sim if planner_first else start_planner)())
            # the goals once the planner has the simulator's car (its parameter services
            # can be found later than its odometry on a loaded machine)
            probe.wait_for(lambda: self.odom and self.planner().get('plant_source')
                           == f'from {ns}/{self.simulator}', 30.0,
                           f'{ns}: the planner with the {vehicle}')
            self.goal_pub = probe.publisher(PoseStamped, f'{ns}/goal_pose')
        except BaseException:
            self.stop()
            raise

    def planner(self) -> dict:
        return diagnostics_of(self.diagnostics, f'{self.ns}/planner: planner') or {}

    def sim(self) -> dict:
        return diagnostics_of(self.diagnostics, f'{self.ns}/{self.simulator}') or {}

    def drive_to(self, goal):
        """Send ``goal`` (x, y, θ); (the planner's answer, the car's state (x, y, θ, φ) at
        rest after it, the joint_states on the way)."""
        first = len(self.joints)
        msg = goal_msg(goal[0], goal[1], goal[2])
        self.goal_pub.publish(msg)
        # a stall bounds the wait in lock-step; free-running, the time the plan may take
        answer = wait_answer(self.probe, self.diagnostics, f'{self.ns}/planner: planner', msg,
                             DONE, 30.0 if self.lockstep else 120.0,
                             f'{self.ns}: the car to arrive at {goal}',
                             progress=(lambda: len(self.odom)) if self.lockstep else None)
        odom_topic = f'{self.ns}/odom'
        # the answer's stamp: the measurement it was judged on (the probe's newest odometry
        # can be older on a loaded machine, 0.08 s of simulation time at real-time factor 4)
        arrived = answer['_stamp'].sec * 1_000_000_000 + answer['_stamp'].nanosec
        if self.lockstep:  # the arrival's answer, (0, 0), releases one period; then it holds
            self.probe.wait_stamp(odom_topic, arrived)
            rest = self.probe.settled(odom_topic)
            self.probe.wait_for(lambda: any(stamp_ns(j) == rest for j in self.joints), 10.0,
                                'the joint_states of the rest')  # held: republished
            odom = next(m for m in reversed(self.odom) if stamp_ns(m) == rest)
            joints = next(j for j in reversed(self.joints) if stamp_ns(j) == rest)
        else:  # free-running: the car stopped by the (0, 0) answering the arrival, seen 0.2 s
            # on, by the first odom and the first joint_states after that instant, each of its
            # own stamp (at rest they say the same; a probe slowed by the load can miss either
            # of one stamp's pair, a reliable writer keeping 10 samples)
            after = arrived + 200_000_000

            def first_after(box):
                index = bisect.bisect_right(box, after, key=stamp_ns)
                return box[index] if index < len(box) else None
            odom, joints = self.probe.wait_for(
                lambda: (o := first_after(self.odom)) and (j := first_after(self.joints))
                and (o, j), 30.0, 'an odom and a joint_states of the rest')
        self.rest_joints = joints
        pose, q = odom.pose.pose.position, odom.pose.pose.orientation
        steering = dict(zip(joints.name, joints.position))['steering']
        return answer, (pose.x, pose.y, 2 * math.atan2(q.z, q.w), steering), \
            self.joints[first:]

    def pose(self):
        """(x, y, θ) of the newest odometry."""
        pose, q = self.odom[-1].pose.pose.position, self.odom[-1].pose.pose.orientation
        return pose.x, pose.y, 2 * math.atan2(q.z, q.w)

    def stop(self) -> list[int]:
        return stop_all(self.processes[::-1])


@pytest.fixture(scope='module', params=CONFIGURATIONS)
def pair(request, module_probe):
    rig = Pair(module_probe, *request.param)
    yield rig
    codes = rig.stop()
    assert codes == [0, 0], [p.output()[-3000:] for p in rig.processes]


def assert_reached(pair, goal, what: str) -> None:
    """The car at rest at ``goal`` within the tolerance, the steering straight, the
    steering angle and rate within the limits on the way, nothing clipped."""
    answer, (x, y, heading, steering), joints = pair.drive_to(goal)
    assert answer['state'] == 'arrived', answer
    position = math.hypot(x - goal[0], y - goal[1])
    heading = abs(math.remainder(heading - goal[2], math.tau))
    angles = [dict(zip(j.name, j.position))['steering'] for j in joints]
    rates = [dict(zip(j.name, j.velocity))['steering'] for j in joints]
    print(f'{pair.ns} {what} {goal}: {position:.1e} m, {heading:.1e} rad, steering '
          f'{steering:.1e} rad at rest (t = {stamp_seconds(pair.odom[-1]):.2f} s); corrections '
          f'{answer["corrections"]}; peaks {max(map(abs, angles)):.3f} rad, '
          f'{max(map(abs, rates)):.3f} rad/s')
    assert position <= TOLERANCE and heading <= TOLERANCE and abs(steering) <= TOLERANCE
    assert len(joints) > 50 and max(map(abs, angles)) <= CAR.max_steering_angle
    assert max(map(abs, rates)) <= CAR.max_steering_rate
    assert not [key for key in pair.sim() if key.startswith('clipped_')], pair.sim()


def test_the_car_reaches_goal_poses_with_the_steering_straight(pair):
    """Two goals in lock-step; free-running, the first at real_time_factor 1 (at 4: the next
    test)."""
    assert_reached(pair, (0.8, -0.4, 0.5), 'at rtf 1' if not pair.lockstep else 'lock-step')
    if pair.lockstep:
        assert_reached(pair, (-0.3, 0.2, -0.3), 'lock-step')
    assert pair.planner()['plant_source'] == f'from {pair.ns}/{pair.simulator}'


def test_free_running_at_four_times_real_time(pair):
    """Free-running at real_time_factor 4, the second goal."""
    if pair.lockstep:
        pytest.skip('free-running only')
    pair.probe.set_parameters(f'{pair.ns}/{pair.simulator}', real_time_factor=4.0)
    try:
        assert_reached(pair, (-0.3, 0.2, -0.3), 'at rtf 4')
    finally:
        pair.probe.set_parameters(f'{pair.ns}/{pair.simulator}', real_time_factor=1.0)


def test_parallel_parking_reaches_its_goal(pair):
    """0.5 m sideways (to the car's left) at the same heading, from where the car stands."""
    x, y, heading = pair.pose()
    assert_reached(pair, (x - 0.5 * math.sin(heading), y + 0.5 * math.cos(heading), heading),
                   'parking')
