"""Gait planner node: brings the roller racer (``roller_racer_sim`` in dynamic mode) to a
goal position by choosing its handlebar gait (Bloch §1.11; :mod:`nh_sim.control.gait`).

Subscribes ``odom`` (pose and forward speed of body 1), ``joint_states`` (joint
``handlebar``: φ, φ') and ``goal_pose`` (its position; the racer's heading at rest is not
steered, the orientation is ignored); publishes ``effort_cmd`` = [u_phi]. Event-driven
like the other controllers: once ``odom`` and ``joint_states`` of one stamp have both
come, that stamp is answered once while a goal is active (a repeated stamp is not,
unless nobody heard the answer), computed with the stamp as "now"; an older stamp is a
new run. The node's clock is not used for control, so it works with or without
``use_sim_time``, /clock and lock-step. The plant's physical parameters are read from
the simulator node and followed (:mod:`nh_sim.nodes.plant_parameters`; a change is taken
at the next measurement stamp, the cycle map re-designed); this node's own, with the
simulator's names and defaults, are the fallback. Answers that come too late
(``max_lateness``, :mod:`nh_sim.nodes.lateness`) stop the gait and hold the handlebar.
With ``plan_horizon`` > 0, answers that come late are effort plans on ``effort_plan``: the
torques the steering will answer over the horizon, predicted over the racer
(:func:`~nh_sim.control.closed_loop.predict_plan`).
"""

from __future__ import annotations

import copy
import dataclasses
import math

import numpy as np

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from rcl_interfaces.msg import SetParametersResult
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray

from nh_sim.control.gait import GaitSettings, GaitSteering
from nh_sim.models import RollerRacer
from nh_sim.nodes import msgs
from nh_sim.nodes.goal_answers import GoalAnswers
from nh_sim.nodes.msgs import joint_values, stamp_ns
from nh_sim.nodes.guarded import GuardedNode
from nh_sim.nodes.lateness import Lateness
from nh_sim.nodes.parameters import ParameterError, Spec, declare, physical_specs, refusal
from nh_sim.nodes.plan_answers import PlanAnswers
from nh_sim.nodes.plant_parameters import PlantParameters, plant_specs
from nh_sim.nodes.goal_checks import goal_problem, pose_problem, yaw_of
from nh_sim.nodes.sim_node import NEWEST, QOS

DEFAULTS = GaitSettings()
DIAGNOSTICS_PERIOD = 1.0  # s of steady wall time
SPEED_BOUND = 1e3  # m/s: odometry beyond is refused
RATE_BOUND = 1e4  # rad/s: handlebar rates beyond are refused
SHAPE_MODE_ONLY = {'gait_amplitude', 'gait_frequency', 'gait_offset'}  # the simulator's own

SPECS = [
    Spec('gait_frequency', DEFAULTS.gait_frequency, 'Omega of the gait (rad/s)', 0.1, 50.0),
    Spec('max_gait_frequency', DEFAULTS.max_gait_frequency,
         'Omega is raised up to this when max_amplitude is not enough (rad/s)', 0.1, 50.0),
    Spec('max_amplitude', DEFAULTS.max_amplitude, 'largest gait amplitude (rad)', 0.01, 3.0),
    Spec('max_speed', DEFAULTS.max_speed, 'cycle-end speed aimed at (m/s)', 1e-3, 10.0),
    Spec('goal_tolerance', DEFAULTS.goal_tolerance, 'arrival tolerance of body 1 (m)',
         1e-4, 10.0),
    Spec('handlebar_bandwidth', DEFAULTS.handlebar_bandwidth,
         'natural frequency of the handlebar tracking loop (rad/s, critically damped)',
         0.1, 1000.0),
    Spec('max_effort', DEFAULTS.max_effort, 'saturation of the handlebar torque (N m)',
         0.0, 1e6),
    Spec('max_attempts', DEFAULTS.max_attempts, 'roll-outs that stop outside goal_tolerance '
         'before giving up', 1, 1000),
    Spec('max_lateness', 0.2, 'answers later than this on the mean of the last ten (s of '
         'stamp time beyond the publish period and the plans\' horizon) stop the gait and '
         'hold the handlebar (less late ones are compensated by predicting the handlebar)',
         0.0, 60.0),
    Spec('plan_horizon', 0.0, 'effort plans (opt-in): once answers have come late (beside '
         'a simulator running free faster than this node keeps up with), each answer is an '
         'effort plan on effort_plan, if the plant subscribes it: the answers to the '
         'measurements of this horizon to come (s of stamp time), predicted over the plant; '
         '0: effort_cmd only', 0.0, 10.0),
    Spec('odom_frame_id', 'odom', 'the frame goals must be given in', read_only=True),
]
PLANT_SPECS = [s for s in physical_specs(RollerRacer) if s.name not in SHAPE_MODE_ONLY]
SETTINGS = [f.name for f in dataclasses.fields(GaitSettings)]


class GaitPlannerNode(GuardedNode):

    def __init__(self, node_name: str = 'gait_planner', **kwargs) -> None:
        super().__init__(node_name, **kwargs)
        self._specs = SPECS + plant_specs(RollerRacer) + PLANT_SPECS
        self._p = declare(self, self._specs)
        made = self._make(self._p)
        if isinstance(made, str):
            raise ParameterError(made.split()[0].strip(":'"), made)
        self._steering = GaitSteering(*made)
        self._plant = PlantParameters(self, [s.name for s in PLANT_SPECS], self._p,
                                      self._p['plant_node'], self._p['plant_source'],
                                      self._guard('plant parameters', self._on_plant_ready))
        self._lateness = Lateness(self._p['max_lateness'])
        self._waiting_goal = None  # (goal, identity) that came before the plant was known
        self._goals = GoalAnswers()
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self._latest = {}  # topic -> (stamp ns, message)
        self._last_stamp = 0
        self._rejected_goals = 0
        self._ignored = 0
        self._reported_state = None  # (state, held) published last
        self._pub = self.create_publisher(Float64MultiArray, 'effort_cmd', QOS)
        self._plans = PlanAnswers(self, RollerRacer.input_names, self._lateness)
        self._diagnostics_pub = self.create_publisher(DiagnosticArray, '/diagnostics', QOS)
        for topic, kind in (('odom', Odometry), ('joint_states', JointState)):
            # only the newest waits: a planner that falls behind (a cycle's choice takes tens
            # of ms) answers the newest measurement, not a backlog
            self.create_subscription(kind, topic,
                                     lambda msg, topic=topic: self._on_measurement(topic, msg),
                                     NEWEST)
        self.create_subscription(PoseStamped, 'goal_pose', self._on_goal, QOS)
        self.create_steady_timer(DIAGNOSTICS_PERIOD, self._publish_diagnostics)

    # --- parameters ---------------------------------------------------------------

    def _make(self, values):
        """(plant, settings) of ``values``, or (a str) why not."""
        try:
            plant = RollerRacer(**{s.name: values[s.name] for s in PLANT_SPECS})
        except ValueError as error:
            return str(error)
        if values['max_gait_frequency'] < values['gait_frequency']:
            return "max_gait_frequency: must be >= gait_frequency"
        return plant, GaitSettings(**{name: values[name] for name in SETTINGS})

    def _on_set_parameters(self, parameters) -> SetParametersResult:
        reason = refusal(self._specs, parameters)
        if reason is None:
            changed = {p.name: p.value for p in parameters}
            values = self._p | changed
            made = self._make(values)  # the own plant checked, also where it is the fallback
            in_force = made if isinstance(made, str) or self._plant.source == 'own' else \
                self._make(values | self._plant.values)
            if isinstance(made, str) or isinstance(in_force, str):
                reason = made if isinstance(made, str) else in_force
            else:
                self._p = values
                self._plant.set_own(changed)
                self._lateness.bound = values['max_lateness']
                self._steering.settings, self._steering.model = in_force[1], in_force[0]
        return SetParametersResult(successful=reason is None, reason=reason or '')

    def _on_plant_ready(self) -> None:
        """The plant is known (or its node silent): the goal that waited is taken."""
        if self._waiting_goal is not None:
            self._take_plant(self._last_stamp)

    def _take_plant(self, stamp: int) -> None:
        """At a measurement: ask for the plant's parameters while none are known, take those
        that came (the cycle map re-designed; logged once) and a goal that waited for them
        (a goal waits: refused on the own plant it might be steerable on the real one)."""
        plant = self._plant
        plant.ask()
        if not plant.ready:
            return
        taken = plant.take()
        if taken is not None:
            before = {name: getattr(self._steering.model, name) for name in plant.names}
            made = self._make(self._p | taken)
            change = f'{plant.describe_change(before)} (at stamp {stamp * 1e-9:.6f} s)'
            if isinstance(made, str):
                problem = made
            else:
                self._steering.model = made[0]
                problem = self._steering.refusal()
            if problem is None:
                self.get_logger().info(f'{change}: cycle map re-designed')
            else:
                self.get_logger().error(f'{change}: {problem}; not steering')
                if self._steering.active:
                    self._steering.refuse(f'the plant {plant.source}: {problem}')
        if self._waiting_goal is not None:
            waiting, self._waiting_goal = self._waiting_goal, None
            self._set_goal(*waiting)

    # --- inputs ---------------------------------------------------------------------

    def _ignore(self, why: str) -> None:
        self._ignored += 1
        self.get_logger().warning(f'ignored measurement: {why}', throttle_duration_sec=1.0)

    def _on_measurement(self, topic: str, msg) -> None:
        stamp = stamp_ns(msg)
        self._latest[topic] = (stamp, msg)
        partner = self._latest.get('joint_states' if topic == 'odom' else 'odom')
        if partner is None or partner[0] != stamp:
            return  # the partner of this stamp is still to come
        odom, joints = self._latest['odom'][1], self._latest['joint_states'][1]
        position, twist = odom.pose.pose.position, odom.twist.twist
        yaw = yaw_of(odom.pose.pose.orientation)
        problem = pose_problem(position.x, position.y, yaw)
        values, reason = joint_values(joints, RollerRacer.joint_names)
        problem = problem or reason
        if problem is None:
            (phi, phi_dot), = values
            state = [position.x, position.y, yaw, phi, twist.linear.x, phi_dot]
            problem = self._steering.model.state_problem(np.array(state)) or (
                None if abs(state[4]) <= SPEED_BOUND and abs(phi_dot) <= RATE_BOUND
                and abs(phi) <= math.pi else
                f'implausible v {state[4]:.3g} m/s, handlebar {phi:.3g} rad, {phi_dot:.3g} rad/s')
        if problem is not None:
            self._ignore(problem)
            return
        if stamp < self._last_stamp:
            self._lateness.restart()
            self._plans.forget()
        self._lateness.seen(stamp)
        self._last_stamp = stamp
        self._take_plant(stamp)
        points = self._plans.points(self._p['plan_horizon'])
        late = not self._lateness.keeping_up
        before = copy.copy(self._steering) if points > 1 else None  # all its changes rebind
        effort = self._steering.on_measurement(stamp * 1e-9, state,
                                               self._pub.get_subscription_count() > 0
                                               or points > 1, late=late,
                                               delay=0.0 if points > 1 else self._lateness.delay)
        if effort is not None and points > 1:
            self._answer_plan(stamp, state, before, points, late)
        elif effort is not None:
            self._pub.publish(Float64MultiArray(data=[float(effort)]))
            self._lateness.answered(stamp)
            self._plans.forget()
        if (self._steering.state, self._steering.held) != self._reported_state:
            self._publish_diagnostics()

    def _answer_plan(self, stamp: int, state, steering: GaitSteering, points: int,
                     late: bool) -> None:
        """Answer ``stamp`` with the torques ``steering`` (a copy of the steering as it was
        before this stamp) will answer at the next ``points`` measurements, predicted over
        the plant from ``state``; the instants the plan sent before covers within the recent
        peak lateness keep its torques (:func:`predict_plan`)."""
        torque = 0.0

        def answer(at, x):
            nonlocal torque
            answered = steering.on_measurement(at * 1e-9, x, True, late=late)
            torque = torque if answered is None else answered  # quiet: the last one holds
            return torque
        _, horizon = self._plans.send(self._steering.model, answer, state, stamp, points)
        self._lateness.answered(stamp, horizon)

    def _on_goal(self, msg: PoseStamped) -> None:
        identity = self._goals.receive(msg)
        position = msg.pose.position
        problem = goal_problem(msg, self._p['odom_frame_id'])
        goal = (position.x, position.y)  # the orientation is not steered: not read
        self._plant.ask()
        if problem is not None:
            self._rejected_goals += 1
            self._goals.refuse(identity, problem)
            self.get_logger().warning(f'rejected goal_pose: {problem}')
            self._publish_diagnostics()  # the refusal is the answer: said at once
        elif not self._plant.ready or self._plant.pending:
            self._waiting_goal = (goal, identity)  # taken with the plant, at the next measurement
            self.get_logger().info(f'goal ({goal[0]:.4g}, {goal[1]:.4g}) waits for the plant')
        else:
            self._set_goal(goal, identity)

    def _set_goal(self, goal, identity) -> None:
        """Take ``goal``: the state answers it from now on (``refused`` if the steering
        cannot serve it on the plant in force)."""
        self._goals.take(identity)
        problem = self._steering.set_goal(goal)
        if problem is not None:
            self._rejected_goals += 1
            self.get_logger().warning(f'rejected goal_pose: {problem}')
        else:
            self.get_logger().info(f'goal ({goal[0]:.4g}, {goal[1]:.4g})')
        self._publish_diagnostics()

    # --- diagnostics -------------------------------------------------------------------

    def _publish_diagnostics(self) -> None:
        s = self._steering
        self._reported_state = (s.state, s.held)
        level = DiagnosticStatus.WARN if s.state in ('failed', 'refused') else DiagnosticStatus.OK
        status = DiagnosticStatus(name=f'{self.get_fully_qualified_name()}: gait_planner',
                                  level=level, message=s.state, hardware_id='roller_racer')
        gait = s.reference.gait if s.reference is not None else None
        values = {
            'state': s.state,
            'reason': s.reason,
            'goal': '' if s.goal is None else f'{s.goal[0]:.9g} {s.goal[1]:.9g}',
            'gait_amplitude': '' if gait is None else f'{gait.amplitude:.6g}',
            'gait_frequency': '' if gait is None else f'{gait.frequency:.6g}',
            'gait_offset': '' if gait is None else f'{gait.offset:.6g}',
            'predicted_stop_beyond_goal': f'{s.predicted_stop:.6g}',
            'cycles': str(s.cycles),
            'attempts': str(s.attempts),
            'peak_effort': f'{s.peak_effort:.9g}',
            'effort_integral': f'{s.effort_integral:.9g}',
            'max_offset': f'{s.max_offset:.6g}',
            'direction_of_travel': 'forward' if s.direction > 0 else 'backward',
            'rejected_goals': str(self._rejected_goals),
            'answered_with_plans': str(self._plans.count),
            'plan_horizon': f'{self._p["plan_horizon"]:g}',
            'ignored_measurements': str(self._ignored),
            'callback_exceptions': str(self.callback_exception_count),
            'warnings': self.warning_text,
        } | self._goals.report() | self._plant.report() | self._lateness.report()
        if s.held:
            status.message += (f'; not keeping up (answers {self._lateness.mean:.3g} s late): '
                               f'gait stopped, handlebar held')
            status.level = DiagnosticStatus.WARN
        stamp = msgs.time_msg(self._last_stamp * 1e-9)
        self._diagnostics_pub.publish(msgs.diagnostic_array(status, values, stamp))
