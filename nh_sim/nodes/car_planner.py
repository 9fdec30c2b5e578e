"""The planner node's car (``plant: car``): Murray–Sastry steering through the chained
form (:class:`nh_sim.control.chained.CarSteering`) of a ``car_sim`` started with
``steering_input: steering_rate``; and the car with N trailers (``plant: trailer``): flat
plans (:class:`nh_sim.control.flat_trailers.TrailerSteering`) of a ``trailer_sim`` started
so, N, ``trailer_length`` and ``max_hitch_angle`` read from it as well and the hitch
angles measured on ``joint_states`` (``hitch_i``) with the steering.

It measures the pose on ``odom`` and the steering angle on ``joint_states`` (the joint
``steering`` of the same stamp), plans in the goal's frame on ``goal_pose``, and answers
every measurement while a goal is active with ``cmd_vel`` = (speed, steering rate), a new
command every control period (``control_rate``, stamp time) and the held one in between;
``plan`` is the planned path. The car's ``wheelbase``, ``max_steering_angle`` and
``max_steering_rate`` are read from the simulator node (``plant_node``, default
``car_sim``: :mod:`nh_sim.nodes.plant_parameters`), this node's own under the same names
the fallback; ``max_speed`` and ``goal_tolerance`` are the planner's. A goal the chained
chart or the limits cannot reach is refused with the reason on ``/diagnostics``.
"""

from __future__ import annotations

import math

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry, Path
from sensor_msgs.msg import JointState

from nh_sim.control.chained import CarSteering, Limits, PlanRefused, Status
from nh_sim.control.flat_trailers import TrailerSteering
from nh_sim.models.car import Car
from nh_sim.models.trailer import TRAILERS, CarWithTrailers, hitch_names
from nh_sim.nodes import msgs
from nh_sim.nodes.goal_answers import GoalAnswers
from nh_sim.nodes.parameters import Spec, declare, physical_specs
from nh_sim.nodes.plant_parameters import PlantParameters, plant_specs
from nh_sim.nodes.goal_checks import goal_problem, pose_problem, yaw_of
from nh_sim.nodes.planner_node import DIAGNOSTICS_PERIOD, PLAN_POINTS
from nh_sim.nodes.sim_node import NEWEST, QOS

CAR_PARAMETERS = ('wheelbase', 'max_steering_angle', 'max_steering_rate')
TRAILER_PARAMETERS = CAR_PARAMETERS + ('trailer_length', 'max_hitch_angle', TRAILERS.name)
STEERING_JOINT = 'steering'
KEPT_STEERING = 100  # joint_states stamps kept to pair with odometry
VEHICLES = {'car': (Car, CAR_PARAMETERS), 'trailer': (CarWithTrailers, TRAILER_PARAMETERS)}


def car_specs(plant: str = 'car'):
    """The planner's specs of the ``plant`` (car, trailer): where its parameters come
    from, and its own."""
    model, names = VEHICLES[plant]
    size = [Spec(TRAILERS.name, TRAILERS.default, TRAILERS.description, TRAILERS.low,
                 TRAILERS.high)] if plant == 'trailer' else []
    return plant_specs(model) + [s for s in physical_specs(model) if s.name in names] + size


class CarPlanner:
    """The car's planning on a planner ``node`` whose parameters ``values`` are declared."""

    def __init__(self, node, values: dict) -> None:
        self._node = node
        self._p = values | declare(node, car_specs(values['plant']))
        self._parameter_names = VEHICLES[values['plant']][1]
        self._steering = None
        self._state = 'idle'
        self._reason = ''
        self._steer_angles = {}   # stamp (ns) -> {joint: angle}, from joint_states
        self._waiting = None      # (stamp ns, pose) of an odometry awaiting its steering
        self._latest = None       # (stamp s, (x, y, θ, φ)) of the newest measurement
        self._goal = None         # a goal awaiting a measurement or the car's parameters
        self._held, self._next_control = (0.0, 0.0), -math.inf
        self._rejected_goals = self._ignored_odom = 0
        self._goals = GoalAnswers()
        self._plant = PlantParameters(node, self._parameter_names, self._p, self._p['plant_node'],
                                      self._p['plant_source'], self._start_when_ready)
        self._cmd_pub = node.create_publisher(Twist, 'cmd_vel', QOS)
        self._plan_pub = node.create_publisher(Path, 'plan', QOS)
        self._diagnostics_pub = node.create_publisher(DiagnosticArray, '/diagnostics', QOS)
        node.create_subscription(Odometry, 'odom', self._on_odom, NEWEST)
        node.create_subscription(JointState, 'joint_states', self._on_joints, QOS)
        node.create_subscription(PoseStamped, 'goal_pose', self._on_goal, QOS)
        node.create_steady_timer(DIAGNOSTICS_PERIOD, self._publish_diagnostics)

    # --- measurements -----------------------------------------------------------------

    def _on_odom(self, msg: Odometry) -> None:
        position = msg.pose.pose.position
        yaw = yaw_of(msg.pose.pose.orientation)
        problem = pose_problem(position.x, position.y, yaw)
        if problem is not None:
            self._ignored_odom += 1
            self._node.get_logger().warning(f'ignored odom: {problem}',
                                            throttle_duration_sec=1.0)
            return
        self._waiting = (msgs.stamp_ns(msg), (position.x, position.y, yaw))
        self._pair()

    def _joints(self) -> tuple[str, ...]:
        """The joints measured: the steering, and every hitch of the trailers known."""
        if TRAILERS.name not in self._parameter_names:
            return (STEERING_JOINT,)
        return (STEERING_JOINT,) + hitch_names(int(self._plant.values[TRAILERS.name]))

    def _on_joints(self, msg: JointState) -> None:
        angles = {name: float(angle) for name, angle in zip(msg.name, msg.position)
                  if math.isfinite(angle)}
        if STEERING_JOINT in angles:
            self._steer_angles[msgs.stamp_ns(msg)] = angles
            while len(self._steer_angles) > KEPT_STEERING:
                del self._steer_angles[next(iter(self._steer_angles))]
            self._pair()

    def _pair(self) -> None:
        """The odometry waiting and the joint angles of its stamp: one measurement."""
        if self._waiting is None or self._waiting[0] not in self._steer_angles:
            return
        stamp_ns, pose = self._waiting
        angles = self._steer_angles[stamp_ns]
        joints = self._joints()
        if not all(name in angles for name in joints):
            return
        self._waiting = None
        self._measured(stamp_ns * 1e-9, (*pose, *(angles[name] for name in joints)))

    def _measured(self, stamp: float, state) -> None:
        """Answer a measurement once: a republished one (a simulator holding still repeats
        its newest) gets no second command, which would release a lock-step period. Every
        one asks for the car's parameters until they are known and takes those that came
        (a plan keeps the limits it was made with)."""
        self._plant.ask(stamp)
        self._plant.take()
        if self._latest is not None and stamp <= self._latest[0] and self._goal is None:
            return
        self._latest = (stamp, state)
        if self._goal is not None:
            self._start_when_ready()
            return
        self._answer(stamp, state)

    def _answer(self, stamp: float, state) -> None:
        steering = self._steering
        if steering is None or self._state != 'moving':
            return
        if stamp >= self._next_control - 1e-9:
            self._held = steering.command(stamp, state)
            self._next_control = stamp + steering.period
            if steering.status is not Status.MOVING:
                self._state = steering.status.value
                self._reason = steering.reason
                self._publish_diagnostics()
        if steering.plan is not None and steering.plans_made != self._plans_published:
            if steering.corrections:
                self._node.get_logger().info(
                    f'correction {steering.corrections} at t = {stamp:.3f} s from '
                    '(position m, heading rad, steering rad) = ('
                    + ', '.join(f'{e:.2e}' for e in steering.errors(state)) + ')')
            self._publish_plan()
        self._publish_command(self._held)

    # --- goals --------------------------------------------------------------------------

    def _on_goal(self, msg: PoseStamped) -> None:
        goal = self._goals.receive(msg)
        yaw = yaw_of(msg.pose.orientation)
        problem = goal_problem(msg, self._p['odom_frame_id'], yaw)
        if problem is not None:
            self._rejected_goals += 1
            self._goals.refuse(goal, problem)
            self._node.get_logger().warning(f'rejected goal_pose: {problem}')
            self._publish_diagnostics()  # the refusal is the answer: said at once
            return
        self._goals.take(goal)
        self._plant.ask()
        self._goal = (msg.pose.position.x, msg.pose.position.y, yaw)
        self._steering, self._state, self._reason = None, 'waiting_for_odom', ''
        self._start_when_ready()
        if self._goal is not None:  # waiting: the goal's state, said at once
            self._publish_diagnostics()

    def _start_when_ready(self) -> None:
        """Plan the goal waiting once a measurement came and the car's parameters are
        known (the simulator's, or this node's own when it does not answer)."""
        if self._goal is not None and self._latest is not None and self._plant.ready:
            goal, self._goal = self._goal, None
            self._start(goal)

    def _limits(self) -> Limits:
        self._plant.take()  # a plan starts on the newest values (on_ready: before a stamp)
        values = self._plant.values
        return Limits(values['wheelbase'], values['max_steering_angle'],
                      values['max_steering_rate'], self._p['max_speed'])

    def _steering_for(self):
        """A new goal's steering, of the plant's values in force."""
        limits, period = self._limits(), 1.0 / self._p['control_rate']
        tolerance, corrections = tuple(self._p['goal_tolerance']), self._p['max_corrections']
        if TRAILERS.name not in self._parameter_names:
            return CarSteering(limits, period, tolerance, corrections)
        values = self._plant.values
        return TrailerSteering(limits, period, int(values[TRAILERS.name]),
                               values['trailer_length'], values['max_hitch_angle'], tolerance,
                               corrections)

    def _start(self, goal) -> None:
        stamp, state = self._latest
        steering = self._steering_for()
        if len(state) != 3 + len(self._joints()):  # measured before N was known
            self._goal = goal
            return
        try:
            steering.set_goal(goal, stamp, state)
        except PlanRefused as refusal:
            self._state, self._reason = 'refused', str(refusal)
            self._node.get_logger().warning(f'goal refused: {refusal}')
            self._publish_diagnostics()
            return
        self._steering, self._plans_published = steering, -1
        self._state, self._reason = 'moving', ''
        self._next_control = -math.inf
        self._publish_diagnostics()  # the goal's new state, said at once
        self._answer(stamp, state)

    # --- outputs ------------------------------------------------------------------------

    def _publish_command(self, command) -> None:
        msg = Twist()
        msg.linear.x, msg.angular.z = float(command[0]), float(command[1])
        self._cmd_pub.publish(msg)

    def _publish_plan(self) -> None:
        steering = self._steering
        self._plans_published = steering.plans_made
        plan, start = steering.plan, steering.start
        path = Path()
        path.header.frame_id = self._p['odom_frame_id']
        path.header.stamp = msgs.time_msg(max(start, 0.0))
        for k in range(PLAN_POINTS):
            t = plan.duration * k / (PLAN_POINTS - 1)
            x, y, heading, _ = plan.state(t)
            pose = PoseStamped()
            pose.header.frame_id = path.header.frame_id
            pose.header.stamp = msgs.time_msg(max(start + t, 0.0))
            pose.pose.position.x, pose.pose.position.y = float(x), float(y)
            pose.pose.orientation.z, pose.pose.orientation.w = (math.sin(heading / 2),
                                                                math.cos(heading / 2))
            path.poses.append(pose)
        self._plan_pub.publish(path)

    def _publish_diagnostics(self) -> None:
        failed = self._state in ('failed', 'refused')
        status = DiagnosticStatus(name=f'{self._node.get_fully_qualified_name()}: planner',
                                  level=DiagnosticStatus.WARN if failed else DiagnosticStatus.OK,
                                  message=self._state + (f': {self._reason}' if self._reason
                                                         else ''))
        steering, latest = self._steering, self._latest
        errors = steering.errors(latest[1]) if steering is not None and latest else (
            math.nan,) * 3
        values = {
            'state': self._state,
            'plant': self._p['plant'],
            'reason': self._reason,
            'final_position_error': f'{errors[0]:.6e}',
            'final_heading_error': f'{errors[1]:.6e}',
            'final_steering_error': f'{errors[2]:.6e}',
            'corrections': str(steering.corrections if steering else 0),
            'rejected_goals': str(self._rejected_goals),
            'ignored_odom': str(self._ignored_odom),
            'callback_exceptions': str(self._node.callback_exception_count),
        } | self._goals.report() | self._plant.report()
        stamp = msgs.time_msg(max(latest[0], 0.0) if latest else 0.0)
        self._diagnostics_pub.publish(msgs.diagnostic_array(status, values, stamp))
