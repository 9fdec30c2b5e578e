"""Planner node: drives a unicycle-like vehicle to a goal pose by Heisenberg steering.

Subscribes ``odom`` and ``goal_pose`` (as RViz's "2D Goal Pose" sends it),
publishes ``cmd_vel`` (``actuation: velocity``, the default) or ``effort_cmd``
(``actuation: effort``: the efforts of the ``plant``, disk, sleigh or Heisenberg
system in dynamic mode, by :class:`nh_sim.control.tracking.EffortTracking`, computed torque on the
plan's (v, ω) measured from odom's twist, the plant's physical parameters read from the
simulator node and followed, :mod:`nh_sim.nodes.plant_parameters`; this node's own,
under the simulator's names, are the fallback) and the predicted ``plan``. It is event-driven on the
odometry: every ``odom`` is handed with its header stamp as "now" to
:class:`nh_sim.control.steering.GoalSteering`, which does the steering (plans in
the frame of the start pose, zero-order hold at ``control_rate`` in stamp time,
replanning, speed limits, corrections) and answers each new stamp exactly once
while a goal is active. The node's clock is not used for control, so the planner
works with or without ``use_sim_time`` and /clock. This node checks the inputs
and keeps the parameters, the messages and the diagnostics.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry, Path
from rcl_interfaces.msg import SetParametersResult
from std_msgs.msg import Float64MultiArray

from nh_sim.control import steering, tracking
from nh_sim.nodes import msgs
from nh_sim.nodes.goal_answers import GoalAnswers
from nh_sim.nodes.goal_checks import goal_problem, point_problem, pose_problem, yaw_of
from nh_sim.nodes.guarded import GuardedNode
from nh_sim.nodes.lateness import Lateness
from nh_sim.nodes.parameters import ParameterError, Spec, declare, physical_specs, refusal
from nh_sim.nodes.plant_parameters import PlantParameters, plant_specs
from nh_sim.nodes.sim_node import NEWEST, QOS

DEFAULTS = steering.Settings()
STOPPED_SPEED = tracking.STOPPED_SPEED
PLAN_POINTS = 60
DIAGNOSTICS_PERIOD = 1.0  # s of wall time

SPECS = [
    Spec('horizon', DEFAULTS.horizon, 'steering time T of a manoeuvre (s)', 0.1,
         steering.MAX_HORIZON),
    Spec('strategy', DEFAULTS.strategy, 'optimal: the Heisenberg optimum; sinusoids: '
         'Murray-Sastry two-stage steering', choices=steering.STRATEGIES),
    Spec('control_rate', DEFAULTS.control_rate, 'recompute cmd_vel this often in odometry '
         'stamp time (Hz); every odom is answered, in between with the held command',
         1.0, 1000.0),
    Spec('replan_period', DEFAULTS.replan_period, 're-solve from the measured pose this often '
         '(s, stamp time); 0: open loop', 0.0, 3600.0),
    Spec('goal_tolerance', list(DEFAULTS.goal_tolerance),
         'arrival tolerance [position (m), heading (rad)]',
         check=lambda v: None if len(v) == 2 and min(v) > 0 else 'needs [position, heading] > 0'),
    Spec('correction_horizon', DEFAULTS.correction_horizon,
         'steering time of the first correction manoeuvre (s); doubled for each further one',
         0.05, 60.0),
    Spec('max_corrections', DEFAULTS.max_corrections, 'correction manoeuvres before giving up',
         0, 100),
    Spec('max_speed', DEFAULTS.max_speed, 'largest |forward speed| of a plan (m/s): a longer '
         'horizon when the optimum would exceed it', 1e-3, 100.0),
    Spec('max_turn_rate', DEFAULTS.max_turn_rate, 'largest |turn rate| of a plan (rad/s): a '
         'longer horizon when the optimum would exceed it', 1e-3, 100.0),
    Spec('max_lateness', 0.05, 'answers later than this on the mean of the last ten (s of '
         'stamp time beyond the publish period) are reported as not keeping up', 0.0, 60.0),
    Spec('odom_frame_id', 'odom', 'the frame goals must be given in', read_only=True),
    Spec('actuation', 'velocity', 'velocity: cmd_vel (a kinematic vehicle); effort: '
         'effort_cmd of the plant in dynamic mode, computed torque on the plan',
         read_only=True, choices=tracking.ACTUATIONS),
    Spec('plant', 'disk', 'effort actuation: the dynamic plant (disk_sim, sleigh_sim or '
         'heisenberg_sim, whose goal is the position (x, y, z)); its physical parameters '
         'follow, named as the simulator names them; car: car_sim with steering_input '
         'steering_rate, steered through its chained form (nh_sim.nodes.car_planner); '
         'trailer: trailer_sim so started, on flat plans (nh_sim.control.flat_trailers)',
         read_only=True, choices=tuple(tracking.PLANTS) + ('car', 'trailer')),
]
SETTINGS = [f.name for f in dataclasses.fields(steering.Settings)]


class PlannerNode(GuardedNode):

    def __init__(self, node_name: str = 'planner', **kwargs) -> None:
        super().__init__(node_name, **kwargs)
        self._p = declare(self, SPECS)
        if self._p['plant'] in ('car', 'trailer'):  # car_sim, trailer_sim (their own module)
            from nh_sim.nodes.car_planner import CarPlanner
            self._car = CarPlanner(self, self._p)
            return
        self._plant_class = tracking.PLANTS[self._p['plant']]
        self._specs = SPECS + plant_specs(self._plant_class) + physical_specs(self._plant_class)
        self._p |= declare(self, self._specs[len(SPECS):])
        self._effort = self._p['actuation'] == 'effort'
        plant = self._plant(self._p)
        if isinstance(plant, str):
            raise ParameterError(plant.split()[0], plant)
        # effort actuation is model-based: its plant is read from the simulator node
        self._plant_parameters = PlantParameters(
            self, [p.name for p in self._plant_class.parameters], self._p,
            self._p['plant_node'], self._p['plant_source'] if self._effort else 'own',
            self._guard('plant parameters', self._on_plant_ready))
        self._waiting_odom = None  # the odometry that waited for the plant
        self._plant_problem = None  # why the plant in force cannot be tracked
        self._lateness = Lateness(self._p['max_lateness'])
        # the Heisenberg plant's poses and goals are positions (x, y, z), without heading
        self._point = self._effort and tracking.geometry_of(plant) is steering.PointGeometry
        self._steering = steering.GoalSteering(self._settings(), self._report,
                                               tracking.geometry_of(plant) if self._effort
                                               else steering.VehicleGeometry)
        self._tracking = tracking.EffortTracking(self._steering, plant)
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self.add_post_set_parameters_callback(self._on_parameters_set)
        self._rejected_goals = 0
        self._ignored_odom = 0
        self._plans_published = 0
        self._reported_state = None
        self._goals = GoalAnswers()
        self._reported_goal = self._goals.answering
        self._last_stamp = 0.0
        self._path = Path()
        self._path.header.frame_id = self._p['odom_frame_id']
        for _ in range(PLAN_POINTS):
            self._path.poses.append(PoseStamped())
            self._path.poses[-1].header.frame_id = self._path.header.frame_id
        self._cmd_pub = self.create_publisher(Float64MultiArray, 'effort_cmd', QOS) \
            if self._effort else self.create_publisher(Twist, 'cmd_vel', QOS)
        self._plan_pub = self.create_publisher(Path, 'plan', QOS)
        self._diagnostics_pub = self.create_publisher(DiagnosticArray, '/diagnostics', QOS)
        # only the newest odometry waits: a planner that falls behind answers the newest
        # measurement, not a backlog whose commands the vehicle would never apply
        self.create_subscription(Odometry, 'odom', self._on_odom, NEWEST)
        self.create_subscription(PoseStamped, 'goal_pose', self._on_goal, QOS)
        # diagnostics on wall time: they must flow whatever the clock (use_sim_time, no /clock)
        self.create_steady_timer(DIAGNOSTICS_PERIOD, self._publish_diagnostics)

    def _settings(self) -> steering.Settings:
        values = {name: self._p[name] for name in SETTINGS}
        return steering.Settings(**values | {'goal_tolerance': tuple(values['goal_tolerance'])})

    def _plant(self, values):
        """The plant model of the physical parameters in ``values``, or (a str) why none."""
        try:
            return self._plant_class(**{p.name: values[p.name]
                                        for p in self._plant_class.parameters})
        except ValueError as error:
            return str(error)

    def _on_set_parameters(self, parameters) -> SetParametersResult:
        reason = refusal(self._specs, parameters)
        if reason is None:  # the own plant checked, also where it is the fallback
            plant = self._plant(self._p | {p.name: p.value for p in parameters})
            reason = plant if isinstance(plant, str) else None
        if reason is not None:
            return SetParametersResult(successful=False, reason=reason)
        for p in parameters:
            self._p[p.name] = p.value
        return SetParametersResult(successful=True)

    def _on_parameters_set(self, _) -> None:
        self._steering.settings = self._settings()
        self._lateness.bound = self._p['max_lateness']
        self._plant_parameters.set_own(self._p)
        self._tracking.model = self._plant(self._p | self._plant_parameters.values)

    def _take_plant(self, stamp: float) -> bool:
        """Effort actuation, at a measurement: ask for the plant's parameters while none are
        known and take those that came (logged once; until they come the plant is the own
        one). False: the plant in force cannot be tracked, or the plant node is asked and
        silent for less than its timeout (no command before its answer)."""
        plant = self._plant_parameters
        plant.ask(stamp)
        if not plant.ready:
            return False
        if plant.take() is not None:
            before = {name: getattr(self._tracking.model, name) for name in plant.names}
            model = self._plant(self._p | plant.values)
            change = f'{plant.describe_change(before)} (at stamp {stamp:.6f} s)'
            self._plant_problem = model if isinstance(model, str) else None
            if self._plant_problem is None:
                self._tracking.model = model
                self.get_logger().info(f'{change}: computed torque re-designed')
            else:
                self.get_logger().error(f'{change}: {model}; not commanding')
        return self._plant_problem is None

    def _on_plant_ready(self) -> None:
        if self._waiting_odom is not None:
            self._on_odom(self._waiting_odom)

    def _report(self, level: str, text: str) -> None:
        if level == 'warning':  # rclpy wants one severity per call site
            self.get_logger().warning(text)
        else:
            self.get_logger().info(text)

    # --- inputs ------------------------------------------------------------------

    def _on_odom(self, msg: Odometry) -> None:
        position = msg.pose.pose.position
        yaw = yaw_of(msg.pose.pose.orientation)
        problem = point_problem(position.x, position.y, position.z) if self._point \
            else pose_problem(position.x, position.y, yaw)
        stamp = msg.header.stamp.sec + 1e-9 * msg.header.stamp.nanosec
        twist = msg.twist.twist
        rates = (twist.linear.x, twist.linear.y, twist.linear.z if self._point
                 else twist.angular.z)
        if problem is None and not all(math.isfinite(v) for v in rates):
            problem = 'non-finite twist'
        if problem is not None:
            self._ignored_odom += 1
            self.get_logger().warning(f'ignored odom: {problem}', throttle_duration_sec=1.0)
            return
        if stamp < self._last_stamp:
            self._lateness.restart()
        self._lateness.seen(msgs.stamp_ns(msg))
        self._last_stamp = stamp
        moving = max(abs(v) for v in rates) > STOPPED_SPEED
        if self._point:
            pose, velocity = (position.x, position.y, position.z), rates[:2]
        else:
            pose, velocity = (position.x, position.y, yaw), (twist.linear.x, twist.angular.z)
        if self._effort:
            if not self._take_plant(stamp):
                # the plant in force cannot be tracked (said in diagnostics), or its answer
                # is awaited: this odometry is answered when it comes
                self._waiting_odom = msg
                return
            self._waiting_odom = None
            self._act(self._tracking.on_measurement(stamp, pose, velocity, moving,
                                                    self._heard()), msgs.stamp_ns(msg))
        else:
            self._act(self._steering.on_measurement(stamp, pose, moving, self._heard()),
                      msgs.stamp_ns(msg))

    def _on_goal(self, msg: PoseStamped) -> None:
        goal = self._goals.receive(msg)
        position = msg.pose.position
        yaw = yaw_of(msg.pose.orientation)
        problem = goal_problem(msg, self._p['odom_frame_id'], yaw)
        if problem is None and self._point:
            problem = point_problem(position.x, position.y, position.z)
            yaw = position.z  # the goal (x, y, z): the orientation is not steered
        if problem is not None:
            self._rejected_goals += 1
            self._goals.refuse(goal, problem)
            self.get_logger().warning(f'rejected goal_pose: {problem}')
            self._publish_diagnostics()  # the refusal is the answer: said at once
            return
        self._goals.take(goal)
        self._plant_parameters.ask()
        controller = self._tracking if self._effort else self._steering
        self._act(controller.set_goal((position.x, position.y, yaw), self._heard()))

    def _heard(self) -> bool:
        """A cmd_vel (effort_cmd) subscriber is matched: commands sent now reach the vehicle."""
        return self._cmd_pub.get_subscription_count() > 0

    # --- outputs ------------------------------------------------------------------

    def _act(self, command, stamp_ns: int | None = None) -> None:
        if command is not None and stamp_ns is not None:
            self._lateness.answered(stamp_ns)
        if command is not None and self._effort:
            self._cmd_pub.publish(Float64MultiArray(data=[float(u) for u in command]))
        elif command is not None:
            msg = Twist()
            msg.linear.x, msg.angular.z = float(command[0]), float(command[1])
            self._cmd_pub.publish(msg)
        if self._steering.plans_made != self._plans_published:
            self._plans_published = self._steering.plans_made
            self._publish_plan()
        if self._steering.state != self._reported_state \
                or self._goals.answering != self._reported_goal:
            self._publish_diagnostics()

    def _publish_plan(self) -> None:
        """The plan's poses, filled into one reused Path (building 60 poses costs ms)."""
        plan, start = self._steering.plan, self._steering.plan_start
        path = self._path
        path.header.stamp = msgs.time_msg(max(start, 0.0))
        times = np.linspace(0.0, plan.duration, PLAN_POINTS)
        for pose, t, (x, y, third) in zip(path.poses, times, plan.poses(times)):
            pose.header.stamp = msgs.time_msg(max(start + t, 0.0))
            pose.pose.position.x, pose.pose.position.y = float(x), float(y)
            if self._point:  # (x, y, z), identity orientation
                pose.pose.position.z = float(third)
            else:  # (x, y, heading)
                pose.pose.orientation.z, pose.pose.orientation.w = (math.sin(third / 2),
                                                                    math.cos(third / 2))
        self._plan_pub.publish(path)

    def _publish_diagnostics(self) -> None:
        s = self._steering
        self._reported_state, self._reported_goal = s.state, self._goals.answering
        failed = s.state in ('failed', 'refused', 'abandoned')
        status = DiagnosticStatus(name=f'{self.get_fully_qualified_name()}: planner',
                                  level=DiagnosticStatus.WARN if failed else DiagnosticStatus.OK,
                                  message=s.state)
        values = {
            'state': s.state,
            'strategy': self._p['strategy'],
            'final_position_error': f'{s.final_error[0]:.6e}',
            'final_heading_error': f'{s.final_error[1]:.6e}',
            'cost': f'{s.cost:.9g}',
            'optimal_cost': f'{s.optimal_cost:.9g}',
            'corrections': str(s.corrections),
            'speed_limits': s.limit,
            'planned_peak_speed': f'{s.peaks[0]:.6g}',
            'planned_peak_turn_rate': f'{s.peaks[1]:.6g}',
            'rejected_goals': str(self._rejected_goals),
            'ignored_odom': str(self._ignored_odom),
            'time_base_restarts': str(s.time_base_restarts),
            'callback_exceptions': str(self.callback_exception_count),
            'warnings': self.warning_text,
            'actuation': self._p['actuation'],
        } | self._goals.report() | self._lateness.report()
        if self._effort:
            t = self._tracking
            values |= {'plant': self._p['plant'],
                       'peak_tracking_position_error': f'{t.peak_tracking_error[0]:.6e}',
                       'peak_tracking_heading_error': f'{t.peak_tracking_error[1]:.6e}',
                       'effort_integral': f'{t.effort_integral:.9g}',
                       'peak_effort': f'{t.peak_effort:.9g}'} | self._plant_parameters.report()
            if self._plant_problem is not None:
                status.level, status.message = DiagnosticStatus.WARN, (
                    f'not commanding: the plant {self._plant_parameters.source}: '
                    f'{self._plant_problem}')
        if not self._lateness.keeping_up:
            status.message += f'; not keeping up: answers {self._lateness.mean:.3g} s late'
        stamp = msgs.time_msg(max(self._last_stamp, 0.0))
        self._diagnostics_pub.publish(msgs.diagnostic_array(status, values, stamp))
