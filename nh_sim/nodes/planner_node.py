"""Planner node: drives a unicycle-like vehicle to a goal pose by Heisenberg steering.

Subscribes ``odom`` and ``goal_pose`` (as RViz's "2D Goal Pose" sends it),
publishes ``cmd_vel`` at ``control_rate`` and the predicted ``plan``. The
mathematics is in :mod:`nh_sim.control.steering`; this node keeps the clock:
every ``replan_period`` it carries the latest odometry forward to now with the
commands already sent (odometry is up to a publish period old) and re-solves
with the time that is left. At the horizon it stops, waits for odometry from
after the stop and, if the pose is outside ``goal_tolerance``, runs a short
correction manoeuvre (at most ``max_corrections``).

Odometry stamps of nh_sim simulators are simulation time: run the planner with
``use_sim_time:=true`` and the simulator with ``publish_clock:=true``.
"""

from __future__ import annotations

import math

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry, Path
from rcl_interfaces.msg import SetParametersResult
from rclpy.node import Node

from nh_sim.control import steering
from nh_sim.nodes import msgs
from nh_sim.nodes.parameters import Spec, declare, refusal
from nh_sim.nodes.sim_node import QOS

SPECS = [
    Spec('horizon', 5.0, 'steering time T of a manoeuvre (s)', 0.1, 3600.0),
    Spec('strategy', 'optimal', 'optimal: the Heisenberg optimum; sinusoids: '
         'Murray-Sastry two-stage steering', choices=steering.STRATEGIES),
    Spec('control_rate', 50.0, 'cmd_vel rate (Hz)', 1.0, 1000.0),
    Spec('replan_period', 0.5, 're-solve from the measured pose this often (s); 0: open loop',
         0.0, 3600.0),
    Spec('goal_tolerance', [0.005, 0.01], 'arrival tolerance [position (m), heading (rad)]',
         check=lambda v: None if len(v) == 2 and min(v) > 0 else 'needs [position, heading] > 0'),
    Spec('correction_horizon', 0.5, 'steering time of a correction manoeuvre (s)', 0.05, 60.0),
    Spec('max_corrections', 3, 'correction manoeuvres before giving up', 0, 100),
    Spec('odom_frame_id', 'odom', 'the frame goals must be given in', read_only=True),
]


def yaw_of(q) -> float:
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y**2 + q.z**2))


def wrap(angle: float) -> float:
    return math.atan2(math.sin(angle), math.cos(angle))


class PlannerNode(Node):

    def __init__(self, node_name: str = 'planner', **kwargs) -> None:
        super().__init__(node_name, **kwargs)
        self._p = declare(self, SPECS)
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self._pose = None          # (x, y, unwrapped heading) from the latest odom
        self._pose_time = None     # its stamp (s)
        self._goal = None
        self._plan = None
        self._plan_start = 0.0
        self._stop_time = None
        self._commands = []        # (time sent, V, ω)
        self._state = 'idle'
        self._corrections = 0
        self._last_replan = 0.0
        self._cost = 0.0
        self._optimal_cost = 0.0
        self._final_error = (math.nan, math.nan)
        self._cmd_pub = self.create_publisher(Twist, 'cmd_vel', QOS)
        self._plan_pub = self.create_publisher(Path, 'plan', QOS)
        self._diagnostics_pub = self.create_publisher(DiagnosticArray, '/diagnostics', QOS)
        self.create_subscription(Odometry, 'odom', self._on_odom, QOS)
        self.create_subscription(PoseStamped, 'goal_pose', self._on_goal, QOS)
        self.create_timer(1.0 / self._p['control_rate'], self._on_control)
        self.create_timer(1.0, self._publish_diagnostics)
        if not self.get_parameter('use_sim_time').value:
            self.get_logger().warning('use_sim_time is false: nh_sim odometry is stamped with '
                                      'simulation time; run with use_sim_time:=true and the '
                                      'simulator with publish_clock:=true')

    def _on_set_parameters(self, parameters) -> SetParametersResult:
        reason = refusal(SPECS, parameters)
        if reason is not None:
            return SetParametersResult(successful=False, reason=reason)
        for p in parameters:
            self._p[p.name] = p.value
        return SetParametersResult(successful=True)

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    # --- inputs ------------------------------------------------------------------

    def _on_odom(self, msg: Odometry) -> None:
        position = msg.pose.pose.position
        yaw = yaw_of(msg.pose.pose.orientation)
        values = (position.x, position.y, yaw)
        if not all(math.isfinite(v) for v in values):
            self.get_logger().warning('ignored non-finite odometry', throttle_duration_sec=1.0)
            return
        heading = yaw if self._pose is None else self._pose[2] + wrap(yaw - self._pose[2])
        self._pose = np.array([position.x, position.y, heading])
        self._pose_time = msg.header.stamp.sec + 1e-9 * msg.header.stamp.nanosec
        if self._goal is not None and self._state == 'waiting_for_odom':
            self._start(self._p['horizon'])

    def _on_goal(self, msg: PoseStamped) -> None:
        position = msg.pose.position
        yaw = yaw_of(msg.pose.orientation)
        values = (position.x, position.y, yaw)
        if not all(math.isfinite(v) for v in values):
            self.get_logger().warning('rejected goal_pose: non-finite values')
            return
        if msg.header.frame_id != self._p['odom_frame_id']:
            self.get_logger().warning(f"rejected goal_pose in frame '{msg.header.frame_id}': "
                                      f"goals must be in '{self._p['odom_frame_id']}'")
            return
        self._goal = (position.x, position.y, yaw)
        self._corrections = 0
        self._cost = 0.0
        self._optimal_cost = math.nan
        if self._pose is None:
            self._state = 'waiting_for_odom'
            return
        self._start(self._p['horizon'])

    # --- steering ---------------------------------------------------------------------

    def _estimate(self, now: float):
        return steering.carry_forward(self._pose, self._pose_time, self._commands, now)

    def _goal_heisenberg(self, heading_now: float):
        x, y, yaw = self._goal
        return steering.vehicle_to_heisenberg(x, y, heading_now + wrap(yaw - heading_now))

    def _start(self, horizon: float) -> None:
        now = self._now()
        pose = self._estimate(now)
        self._plan = steering.plan(steering.vehicle_to_heisenberg(*pose),
                                   self._goal_heisenberg(pose[2]), horizon,
                                   self._p['strategy'])
        if math.isnan(self._optimal_cost):
            self._optimal_cost = self._plan.cost()
        self._plan_start = self._last_replan = now
        self._state = 'steering'
        self._publish_plan()
        self.get_logger().info(f'steering to {self._goal} in {horizon:.3f} s '
                               f'({self._p["strategy"]}, cost {self._plan.cost():.6g})')

    def _on_control(self) -> None:
        now = self._now()
        if self._state == 'steering':
            self._steer(now)
        elif self._state == 'settling' and self._pose_time is not None \
                and self._pose_time >= self._stop_time:
            self._check_arrival()

    def _steer(self, now: float) -> None:
        plan = self._plan
        elapsed = now - self._plan_start
        remaining = plan.duration - elapsed
        period = 1.0 / self._p['control_rate']
        if remaining <= 0.5 * period:
            self._send(now, 0.0, 0.0)
            self._state, self._stop_time = 'settling', now + period
            return
        replan = self._p['replan_period']
        if replan > 0 and now - self._last_replan >= replan and remaining > 3 * period:
            pose = self._estimate(now)
            self._plan = plan = steering.plan(steering.vehicle_to_heisenberg(*pose),
                                              self._goal_heisenberg(pose[2]), remaining,
                                              self._p['strategy'])
            self._plan_start, self._last_replan, elapsed = now, now, 0.0
        u = steering.average_controls(plan, elapsed, min(elapsed + period, plan.duration))
        speed, turn_rate = steering.vehicle_velocities(u, *self._estimate(now))
        self._cost += 0.5 * float(u @ u) * period
        self._send(now, speed, turn_rate)

    def _send(self, now: float, speed: float, turn_rate: float) -> None:
        msg = Twist()
        msg.linear.x, msg.angular.z = float(speed), float(turn_rate)
        self._cmd_pub.publish(msg)
        self._commands.append((now, float(speed), float(turn_rate)))
        if self._pose_time is not None:  # older commands are no longer needed
            keep = next((i for i, c in enumerate(self._commands) if c[0] > self._pose_time),
                        len(self._commands))
            del self._commands[:max(0, keep - 1)]

    def _check_arrival(self) -> None:
        x, y, yaw = self._goal
        position_error = math.hypot(self._pose[0] - x, self._pose[1] - y)
        heading_error = abs(wrap(self._pose[2] - yaw))
        self._final_error = (position_error, heading_error)
        position_tolerance, heading_tolerance = self._p['goal_tolerance']
        if position_error <= position_tolerance and heading_error <= heading_tolerance:
            self._state = 'arrived'
            self.get_logger().info(
                f'arrived: position error {position_error:.3e} m, heading error '
                f'{heading_error:.3e} rad, cost {self._cost:.6g} (optimum '
                f'{self._optimal_cost:.6g}), corrections {self._corrections}')
        elif self._corrections < self._p['max_corrections']:
            self._corrections += 1
            self._start(self._p['correction_horizon'])
        else:
            self._state = 'failed'
            self.get_logger().warning(f'gave up: position error {position_error:.3e} m, '
                                      f'heading error {heading_error:.3e} rad')
        self._publish_diagnostics()

    # --- outputs ------------------------------------------------------------------

    def _publish_plan(self) -> None:
        path = Path()
        path.header.frame_id = self._p['odom_frame_id']
        path.header.stamp = msgs.time_msg(max(self._plan_start, 0.0))
        times = np.linspace(0.0, self._plan.duration, 60)
        for t, h in zip(times, self._plan.states(times)):
            x, y, heading = steering.heisenberg_to_vehicle(h)
            pose = PoseStamped()
            pose.header.frame_id = path.header.frame_id
            pose.header.stamp = msgs.time_msg(max(self._plan_start + t, 0.0))
            pose.pose.position.x, pose.pose.position.y = float(x), float(y)
            pose.pose.orientation.z, pose.pose.orientation.w = (math.sin(heading / 2),
                                                                math.cos(heading / 2))
            path.poses.append(pose)
        self._plan_pub.publish(path)

    def _publish_diagnostics(self) -> None:
        status = DiagnosticStatus(name=f'{self.get_fully_qualified_name()}: planner',
                                  level=DiagnosticStatus.WARN if self._state == 'failed'
                                  else DiagnosticStatus.OK, message=self._state)
        values = {
            'state': self._state,
            'strategy': self._p['strategy'],
            'final_position_error': f'{self._final_error[0]:.6e}',
            'final_heading_error': f'{self._final_error[1]:.6e}',
            'cost': f'{self._cost:.9g}',
            'optimal_cost': f'{self._optimal_cost:.9g}',
            'corrections': str(self._corrections),
        }
        status.values = [KeyValue(key=k, value=v) for k, v in values.items()]
        array = DiagnosticArray(status=[status])
        array.header.stamp = self.get_clock().now().to_msg()
        self._diagnostics_pub.publish(array)
