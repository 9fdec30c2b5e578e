"""The one generic simulator node: any :class:`~nh_sim.models.base.Model` on ROS 2 topics.

Interface (DESIGN.md §2): ``cmd_vel`` (kinematic mode) or ``effort_cmd`` and
``effort_plan`` (dynamic mode; :mod:`nh_sim.effort_plan`) in; ``odom``, ``ground_truth``, ``joint_states``, ``markers``,
``/diagnostics``, optionally ``/clock`` and the model's pose array (a car's
``trailer_poses``) out; ``~/reset`` and ``~/step`` services.
``odom`` is the truth unless ``twist_noise_stddev`` makes it a noisy dead-reckoned
reading (:mod:`nh_sim.odometry_noise`); ``ground_truth`` is always exact; ``markers``
draws the shapes of :mod:`nh_sim.visuals`. Simulation time starts at 0, advances
``real_time_factor`` × wall time (0: as fast as possible), in fixed steps of ``dt``
(``integrator`` rk4, dla) or by error-controlled steps within ``tolerance`` landing on
every publish instant (dopri5), and stamps every message. Command age for ``cmd_vel_timeout`` is
measured in simulation time, as Gazebo's drive plugins do.

Time model: the node paces itself on the steady clock (:mod:`nh_sim.pacing`),
never on its ROS clock, so ``use_sim_time`` cannot freeze it; with
``use_sim_time`` it is the time source and publishes ``/clock`` (the default of
``publish_clock``). ``paused`` stops time (topics keep coming, with the last
stamp); ``~/step`` advances one publish period while paused; with ``lockstep``
each publish waits for the next command, so a controller that answers every
measurement closes the loop deterministically.
"""

from __future__ import annotations

import time
from collections import Counter

import numpy as np
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseArray, Twist, TwistStamped
from nav_msgs.msg import Odometry
from rcl_interfaces.msg import SetParametersResult
from rclpy.event_handler import PublisherEventCallbacks, SubscriptionEventCallbacks
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray
from std_srvs.srv import Empty, Trigger
from trajectory_msgs.msg import JointTrajectory
from visualization_msgs.msg import MarkerArray

from nh_sim.integrators import tolerance_problem
from nh_sim.models.base import Model
from nh_sim.nodes import msgs
from nh_sim.nodes.guarded import GuardedNode
from nh_sim.nodes.markers import MarkerFiller
from nh_sim.nodes.parameters import ParameterError, Spec, declare, refusal
from nh_sim.odometry_noise import OdometryNoise, stddev_problem
from nh_sim.pacing import Pacer, RunState, real_time_factor_problem
from nh_sim.simulation import ERROR_CONTROLLED, INTEGRATORS, Simulation, step_of
from nh_sim.visuals import shapes

QOS = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
NEWEST = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE)  # a controller's measurements
DIAGNOSTICS_PERIOD = 1.0  # s of wall time
FAST_SLICE = 0.005  # s of the node thread's CPU time one tick runs at real_time_factor 0
HOLD_PERIOD_BOUNDS = (0.01, 1.0)  # s of wall time between republished measurements when held
DEFAULT_POSE_COVARIANCE = [0.001, 0.001, 0.001, 0.001, 0.001, 0.01]
DEFAULT_TWIST_COVARIANCE = [0.001, 0.001, 0.001, 0.001, 0.001, 0.01]
# mode: (the topic it does not use, its type, the one it uses); a command there warns
IGNORED = {'dynamic': ('cmd_vel', Twist, 'effort_cmd'),
           'kinematic': ('effort_cmd', Float64MultiArray, 'cmd_vel')}


def common_specs(model: type[Model], use_sim_time: bool = False,
                 integrator: str | None = None) -> list[Spec]:
    """The parameters every simulator node has (first the size of a model family, which
    chooses its class: the Toda lattice's ``particles``), then the model's physical ones.

    ``publish_clock`` defaults to ``use_sim_time``: a simulator told to use
    simulation time is the source of it. ``integrator`` overrides the model's default
    (``Model.default_integrator``)."""
    specs = [
        Spec('mode', model.modes[0], 'kinematic: cmd_vel sets the velocities; dynamic: '
             'effort_cmd sets the efforts', read_only=True, choices=model.modes),
        Spec('dt', 0.001, 'integration step (s) of rk4 and dla', 1e-6, 0.1, read_only=True),
        Spec('integrator', integrator or model.default_integrator,
             'rk4 (fixed step dt), dla (discrete Lagrange-d\'Alembert, fixed step dt, '
             'dynamic mode of the generated models), dopri5 (Dormand-Prince 5(4), '
             'error-controlled within tolerance, landing on every publish instant) or dop853 '
             '(Dormand-Prince 8(5,3), likewise: fewer steps at tight tolerances)',
             read_only=True, choices=INTEGRATORS),
        Spec('tolerance', list(model.default_tolerance), 'dopri5, dop853: [relative, absolute] '
             'error tolerance of each step (error_i <= absolute + relative |x_i|, RMS norm)',
             read_only=True, check=tolerance_problem),
        Spec('publish_rate', 50.0, 'odom/joint_states rate in simulation time (Hz)',
             0.1, 10000.0, read_only=True),
        Spec('real_time_factor', 1.0, 'simulation time per wall time; 0 runs as fast '
             'as possible', 0.0, 1000.0, check=real_time_factor_problem),
        Spec('paused', False, 'time stands still (topics and services stay alive, '
             'stamps keep their last value); ~/step advances one publish period'),
        Spec('lockstep', False, 'after each publish wait for the next command: one '
             'publish period per command', read_only=True),
        Spec('cmd_vel_timeout', 0.5, 'commands older than this (s, simulation time) '
             'are dropped: the vehicle stops, efforts are zeroed; 0 disables', 0.0, 3600.0),
        Spec('initial_state', [float(v) for v in model().default_state()],
             'the state at start and after ~/reset, in the order of state_names'),
        Spec('state_names', list(model.state_names), 'the order of the state vector',
             read_only=True),
        Spec('actuated_joints', list(model.input_names),
             'the order of the values of effort_cmd', read_only=True),
        Spec('odom_frame_id', 'odom', 'frame of the odometry pose', read_only=True),
        Spec('base_frame_id', 'base_link', 'frame of the odometry twist', read_only=True),
        Spec('pose_covariance_diagonal', DEFAULT_POSE_COVARIANCE,
             'diagonal of the odom pose covariance (x, y, z, roll, pitch, yaw)'),
        Spec('twist_covariance_diagonal', DEFAULT_TWIST_COVARIANCE,
             'diagonal of the odom twist covariance (vx, vy, vz, wx, wy, wz)'),
        Spec('twist_noise_stddev', [0.0] * 6, 'standard deviations of Gaussian noise on '
             'the odom body twist (vx, vy, vz: m/s; wx, wy, wz: rad/s); the odom pose '
             'integrates the noisy twist and drifts; ground_truth stays exact',
             check=stddev_problem),
        Spec('noise_seed', -1, 'seed of the odom noise: >= 0 repeatable, -1 from entropy',
             -1, 2**31 - 1),
        Spec('publish_markers', True, 'publish visualization_msgs/MarkerArray on markers '
             '(odom frame)'),
        Spec('marker_rate', 10.0, 'markers rate in simulation time (Hz); at most '
             'publish_rate', 0.1, 10000.0),
        Spec('enable_stamped_cmd_vel', False, 'cmd_vel is geometry_msgs/TwistStamped',
             read_only=True),
        Spec('publish_clock', use_sim_time, 'publish the simulation time on /clock '
             '(default: use_sim_time)', read_only=True),
    ]
    if model.size_parameter is not None:  # read first: it chooses the model class
        size = model.size_parameter
        specs.insert(0, Spec(size.name, model.size, size.description, size.low, size.high,
                             read_only=True))
    specs += [Spec(p.name, float(p.default), p.description, p.low, p.high)
              if p.size is None else
              Spec(p.name, [float(v) for v in p.default],
                   f'{p.description}; each in [{p.low}, {p.high}]')
              for p in model.parameters]
    return specs


class VehicleTopics:
    """The topics of one vehicle under ``prefix`` ('' or 'robot1/'): its command
    subscription, odom and joint_states publishers, the held command and its age.
    ``on_change(command)`` hands every new (or expired) command to the simulation."""

    def __init__(self, node: Node, prefix: str, model_class: type[Model], mode: str,
                 stamped: bool, on_change, quiet: bool = False, index: int = 0) -> None:
        self.prefix = prefix
        self._on_change = on_change
        self._node = node
        self._model_class = model_class
        self.command = np.zeros(len(model_class().command_names(mode)))
        self.command_time = 0.0
        self.timed_out = True
        self.rejected = Counter()
        self.clipped = Counter()  # (topic, limit): commands taken at a model's limit
        self.accepted = 0
        self.accepted_plans = 0
        self._plan = None        # the effort plan followed (nh_sim.effort_plan), if any
        self._plan_index = 0     # its point in force
        self._plan_start = -1    # the newest plan's stamp (ns): an older one is refused
        self._odom_key, self._odom, self._joints = None, None, None
        self._noisy_key, self._noisy = None, None
        self.noise = OdometryNoise(stream=index)
        self._markers = MarkerFiller(node.odom_frame_id)
        # a fleet drops the per-entity QoS event handlers: each one costs every executor
        # wait a little, and hundreds of them dominate (bench/fleet.py)
        events = {'event_callbacks': PublisherEventCallbacks(use_default_callbacks=False)} \
            if quiet else {}
        sub_events = {'event_callbacks': SubscriptionEventCallbacks(use_default_callbacks=False)} \
            if quiet else {}
        if model_class.has_pose():
            self.odom_pub = node.create_publisher(Odometry, prefix + 'odom', QOS, **events)
            self.truth_pub = node.create_publisher(Odometry, prefix + 'ground_truth', QOS,
                                                   **events)
        else:  # no pose, no odometry (particles on a line)
            self.odom_pub = self.truth_pub = None
        self.marker_pub = node.create_publisher(MarkerArray, prefix + 'markers', QOS, **events)
        self.joint_pub = (node.create_publisher(JointState, prefix + 'joint_states', QOS,
                                                **events)
                          if model_class.joint_names else None)
        self.poses_pub = (node.create_publisher(PoseArray, prefix + model_class.pose_array_topic,
                                                QOS, **events)
                          if model_class.pose_array_topic else None)
        self._subscription = None
        self._plan_subscription = None
        if mode == 'dynamic':
            self._subscription = node.create_subscription(
                Float64MultiArray, prefix + 'effort_cmd', self._on_effort, QOS, **sub_events)
            if not quiet:  # a fleet's vehicles take effort_cmd only
                self._plan_subscription = node.create_subscription(
                    JointTrajectory, prefix + 'effort_plan', self._on_plan, QOS, **sub_events)
        elif mode == 'kinematic' and stamped:
            self._subscription = node.create_subscription(
                TwistStamped, prefix + 'cmd_vel', lambda msg: self._on_twist(msg.twist), QOS,
                **sub_events)
        elif mode == 'kinematic':
            self._subscription = node.create_subscription(
                Twist, prefix + 'cmd_vel', self._on_twist, QOS, **sub_events)
        if not quiet and mode in IGNORED:  # the other mode's command: said once
            topic, msg_type, used = IGNORED[mode]
            other = next(m for m in ('kinematic', 'dynamic') if m != mode)
            start = f'start with -p mode:={other} or ' if other in model_class.modes else ''
            if stamped and msg_type is Twist:
                msg_type = TwistStamped
            node.create_warning_subscription(
                msg_type, prefix + topic, f'{prefix}{topic} ignored: mode is {mode}; {start}send '
                f'{prefix}{used}', QOS)

    def _accept(self, topic: str, command, reason: str | None, plan=None) -> None:
        """Take ``command`` (and follow ``plan``, None: no plan), or count and log why not."""
        if reason is not None:
            self.rejected[topic] += 1
            self._node.get_logger().warning(f'rejected {self.prefix}{topic}: {reason}',
                                            throttle_duration_sec=1.0)
            return
        if plan is None:
            command = self._clip(topic, command)
        self.accepted += 1
        self._plan = plan
        self._set(command)
        self.command_time = self._node.sim_time
        if plan is not None:  # its age counts from its last point
            self.command_time = max(self.command_time, plan.end_ns * 1e-9)
        self.timed_out = False
        self._node.command_received(self)

    def _clip(self, topic: str, command):
        """The command the model realises (:meth:`~nh_sim.models.base.Model.clipped`);
        a command past a limit is counted under that limit and logged."""
        command, limit = self._node.model.clipped(self._node.mode, command)
        if limit is not None:
            self.clipped[topic, limit] += 1
            self._node.get_logger().warning(f'{self.prefix}{topic} clipped at {limit}',
                                            throttle_duration_sec=1.0)
        return command

    def _set(self, command) -> None:
        self.command = command
        self._on_change(command)

    def _on_twist(self, twist: Twist) -> None:
        self._accept('cmd_vel', *msgs.twist_to_input(twist, self._model_class.twist_fields))

    def _on_effort(self, msg: Float64MultiArray) -> None:
        self._accept('effort_cmd', *msgs.efforts_to_input(msg.data, self._model_class.input_names))

    def _on_plan(self, msg: JointTrajectory) -> None:
        plan, reason = msgs.plan_to_input(msg, self._model_class.input_names)
        if reason is None and plan.start_ns < self._plan_start:
            reason = (f'its stamp {plan.start_ns * 1e-9:.9f} s is older than the plan\'s '
                      f'before it ({self._plan_start * 1e-9:.9f} s)')
        if reason is not None:
            self._accept('effort_plan', None, reason)
            return
        self._plan_start = plan.start_ns
        self.accepted_plans += 1
        self._plan_index = plan.index_at(round(self._node.sim_time * 1e9))
        self._accept('effort_plan', plan.efforts[self._plan_index], None, plan)

    def follow_plan(self, now: float) -> None:
        """At a publish instant ``now`` (s): the effort of the plan followed, where it
        changes."""
        plan = self._plan
        if plan is not None:
            index = plan.index_at(round(now * 1e9))
            if index != self._plan_index:
                self._plan_index = index
                self._set(plan.efforts[index])

    def take_command(self) -> None:
        """Take the next waiting command, if any, and handle it now (its guarded callback),
        as the executor would: one message a call, in the order they came."""
        for subscription in (self._subscription, self._plan_subscription):
            if subscription is None:
                continue
            with subscription.handle:
                taken = subscription.handle.take_message(subscription.msg_type,
                                                         subscription.raw)
            if taken is not None:
                subscription.callback(taken[0])

    def expire(self, now: float, timeout: float) -> bool:
        """Drop a command older than ``timeout`` (zero command); True when it just did."""
        if timeout > 0 and not self.timed_out and now - self.command_time > timeout:
            self.timed_out = True
            self._plan = None
            self._set(np.zeros_like(self.command))
            return True
        return False

    def clear(self) -> None:
        self._plan = None
        self._set(np.zeros_like(self.command))
        self.timed_out = True

    def publish(self, outputs, efforts, stamp, frames, covariances, time: float) -> None:
        """Publish odom, ground_truth and joint_states at ``stamp`` (sec, nanosec) as
        serialised messages, each this vehicle's template with the new values written in
        (:class:`~nh_sim.nodes.msgs.Serialised`); ground_truth only while it has
        subscribers (a fleet has many vehicles). Without noise odom and ground_truth are
        the same bytes."""
        if self.odom_pub is not None:
            self._publish_odometry(outputs, stamp, frames, covariances, time)
        if self.joint_pub is not None:
            if self._joints is None:
                self._joints = msgs.JointStateBytes(self._model_class.joint_names)
            self.joint_pub.publish(self._joints.fill(outputs, efforts, stamp))
        if self.poses_pub is not None:
            self.poses_pub.publish(msgs.pose_array(frames[0], Time(sec=stamp[0], nanosec=stamp[1]),
                                                   outputs.poses))

    def _publish_odometry(self, outputs, stamp, frames, covariances, time: float) -> None:
        key = (frames, tuple(covariances[0]), tuple(covariances[1]))
        if key != self._odom_key:
            self._odom = msgs.OdometryBytes(*frames, *covariances)
            self._odom_key = key
        truth = self._odom.fill(outputs, stamp)
        if self.truth_pub.get_subscription_count():
            self.truth_pub.publish(truth)
        measured = self.noise.measure(time, outputs)
        if measured is None:
            self.odom_pub.publish(truth)
        else:
            if frames != self._noisy_key:
                self._noisy = msgs.OdometryBytes(*frames, [0.0] * 6, [0.0] * 6)
                self._noisy_key = frames
            self.odom_pub.publish(self._noisy.fill(
                measured, stamp, (self.noise.pose_covariance(covariances[0]),
                                  self.noise.twist_covariance(covariances[1]))))

    def publish_markers(self, model: Model, state, stamp) -> None:
        """The shapes of ``model`` at ``state`` on markers, while it has subscribers."""
        if self.marker_pub.get_subscription_count():
            described = shapes(model, state)
            if described:
                self.marker_pub.publish(self._markers.fill(described, stamp))

    def delete_markers(self, stamp) -> None:
        """Remove this vehicle's markers from RViz (publish_markers switched off)."""
        self.marker_pub.publish(self._markers.delete_all(stamp))


class SimNode(GuardedNode):
    """Simulates one model and serves it on topics."""

    integrator = None  # the default integrator: None is the model's

    def __init__(self, model_class: type[Model], node_name: str, **node_kwargs) -> None:
        super().__init__(node_name, **node_kwargs)
        self._setup(model_class)

    def _setup(self, model_class: type[Model]) -> None:
        sized = model_class.size_parameter is not None
        if sized:  # the size (particles, dimension) shapes the state: read it first
            size = declare(self, common_specs(model_class)[:1])[model_class.size_parameter.name]
            model_class = model_class.of_size(size)
        self._model_class = model_class
        self._specs = common_specs(model_class, self.get_parameter('use_sim_time').value,
                                   self.integrator)
        values = declare(self, self._specs[1:] if sized else self._specs)
        problem = self._problem(values)
        if problem is not None:
            raise ParameterError(*problem)
        self._mode = values['mode']
        self._dt = step_of(values['integrator'], values['dt'], values['publish_rate'])
        self._steps_per_publish = max(1, round(1.0 / (values['publish_rate'] * self._dt)))
        self.odom_frame_id = values['odom_frame_id']
        self._child_frame_id = values['base_frame_id']
        self._sim = None
        self._pacer = Pacer(self._dt, self._steps_per_publish, values['real_time_factor'],
                            time.monotonic(), lockstep=values['lockstep'],
                            paused=values['paused'])
        self._tick = None
        self._apply(values)
        self._sim = self._build_simulation(values)
        self._reported_fault = None
        self._vehicles = [VehicleTopics(self, prefix, model_class, self._mode,
                                        values['enable_stamped_cmd_vel'],
                                        lambda command, i=i: self._set_command(i, command),
                                        quiet=len(self._prefixes) > 1, index=i)
                          for i, prefix in enumerate(self._prefixes)]
        self._publish_count = 0  # markers go with every marker_every-th publish
        self._configure_noise()
        self._answered = set()  # lock-step: vehicles commanded since the last publish
        self._clock_pub = (self.create_publisher(Clock, '/clock', QOS)
                           if values['publish_clock'] else None)
        self._clock_cdr = msgs.clock_bytes()
        self._diagnostics_pub = self.create_publisher(DiagnosticArray, '/diagnostics', QOS)
        self.create_service(Empty, '~/reset', self._on_reset)
        self.create_service(Trigger, '~/step', self._on_step)
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self.add_post_set_parameters_callback(
            lambda _: self._apply({name: self.get_parameter(name).value
                                   for name in self._runtime_names()}))
        self._restart_tick()
        publish_period = self._steps_per_publish * self._dt
        self.create_steady_timer(
            min(max(publish_period, HOLD_PERIOD_BOUNDS[0]), HOLD_PERIOD_BOUNDS[1]), self._on_hold)
        self._diagnostics_window = (time.monotonic(), 0.0)
        self.create_steady_timer(DIAGNOSTICS_PERIOD, self._publish_diagnostics)
        self._publish()
        self.get_logger().info(
            f'{model_class.__name__} in {self._mode} mode, {values["integrator"]} '
            + (f'within {values["tolerance"]}, ' if values['integrator'] in ERROR_CONTROLLED
               else f'dt={self._dt} s, ')
            + f'state {list(model_class.state_names)}'
            + (', lock-step' if values['lockstep'] else '')
            + (', paused' if values['paused'] else ''))

    # --- parameters -------------------------------------------------------------

    def _runtime_names(self) -> list[str]:
        return [s.name for s in self._specs if not s.read_only]

    def _problem(self, values: dict) -> tuple[str, str] | None:
        """(name, reason) of the first inconsistent value, or None."""
        for name in ('pose_covariance_diagonal', 'twist_covariance_diagonal'):
            if name in values:
                diagonal = np.asarray(values[name], dtype=float)
                if diagonal.shape != (6,) or not np.all(np.isfinite(diagonal)) \
                        or np.any(diagonal < 0):
                    return name, 'needs 6 finite non-negative values'
        if 'initial_state' in values:
            reason = self._model_class().state_problem(
                np.asarray(values['initial_state'], dtype=float))
            if reason is not None:
                return 'initial_state', reason
        model = getattr(self, '_model', None) or self._model_class()
        physical = {name: values.get(name, value)
                    for name, value in model.parameter_values.items()}
        reason = self._model_class.problem(physical)
        if reason is not None:
            return reason.split()[0], reason
        return None

    def _on_set_parameters(self, parameters) -> SetParametersResult:
        reason = refusal(self._specs, parameters)
        if reason is not None:
            return SetParametersResult(successful=False, reason=reason)
        problem = self._problem({p.name: p.value for p in parameters})
        if problem is not None:
            return SetParametersResult(successful=False, reason=f'{problem[0]}: {problem[1]}')
        return SetParametersResult(successful=True)

    def _apply(self, values: dict) -> None:
        """Take the run-time parameters into use (after they were validated)."""
        self._model = self._model_class(
            **{p.name: values[p.name] for p in self._model_class.parameters})
        if self._sim is not None:
            self._sim.model = self._model
        self._initial_state = list(values['initial_state'])
        self._timeout = values['cmd_vel_timeout']
        self._pose_covariance = list(values['pose_covariance_diagonal'])
        self._twist_covariance = list(values['twist_covariance_diagonal'])
        self._noise_parameters = (list(values['twist_noise_stddev']), values['noise_seed'])
        if getattr(self, '_publish_markers', False) and not values['publish_markers']:
            stamp = msgs.time_msg(self.sim_time)
            for vehicle in self._vehicles:
                vehicle.delete_markers(stamp)
        self._publish_markers = values['publish_markers']
        publish_period = self._steps_per_publish * self._dt
        self._marker_every = max(1, round(1.0 / (values['marker_rate'] * publish_period)))
        self._configure_noise()
        steps = self._sim.steps if self._sim is not None else 0
        if values['real_time_factor'] != self._pacer.real_time_factor:
            self._pacer.set_real_time_factor(values['real_time_factor'], steps,
                                             time.monotonic())
            self._restart_tick()
        if values['paused'] and not self._pacer.paused:
            self._pacer.pause()
        elif not values['paused'] and self._pacer.paused:
            self._pacer.resume(steps, time.monotonic())
            self._wake()

    # --- simulation ---------------------------------------------------------------

    _prefixes = ('',)

    def _build_simulation(self, values):
        try:
            # compiled in the background (nh_sim.compiled): the node steps interpreted
            # meanwhile (the rattleback's compile is 10 s of CPU)
            return Simulation(self._model, self._mode, self._dt, self._initial_state,
                              values['integrator'], values['tolerance']).compile(wait=False)
        except ValueError as error:
            raise ParameterError('integrator', str(error)) from None

    @property
    def sim_time(self) -> float:
        return self._sim.time

    @property
    def model(self) -> Model:
        """The model with the parameters in force."""
        return self._model

    @property
    def mode(self) -> str:
        return self._mode

    def _restart_tick(self) -> None:
        """The stepping timer, on the steady clock: one tick per publish period of wall
        time (none between ticks at real_time_factor 0)."""
        if self._tick is not None:
            self.destroy_timer(self._tick)
        rate = self._pacer.real_time_factor
        publish_period = self._steps_per_publish * self._dt
        self._tick = self.create_steady_timer(publish_period / rate if rate else 0.0,
                                              self._on_tick)

    def _configure_noise(self) -> None:
        for vehicle in getattr(self, '_vehicles', ()):
            vehicle.noise.configure(*self._noise_parameters)

    def _wake(self) -> None:
        if self._tick is not None and self._tick.is_canceled():
            self._tick.reset()

    def _on_tick(self) -> None:
        """Advance to the step the pacer allows now; sleep while paused or waiting.

        At real_time_factor 0 one tick runs for ``FAST_SLICE`` of CPU time (not wall time: a
        loaded machine preempts it without ending the slice early) and takes each
        vehicle's next command at every publish instant on the way (as the executor would
        deliver it between two ticks: it acts from that period on, and in lock-step it
        releases the next one), so that the executor's wait, a few hundred µs a spin, is
        paid once a slice rather than once every few periods; services, parameters and the
        other timers are served between slices."""
        pacer, sim = self._pacer, self._sim
        fast = not pacer.real_time_factor
        end = time.thread_time() + FAST_SLICE
        while True:
            self._advance_to(pacer.target(sim.steps, time.monotonic()), take_commands=fast)
            if pacer.state(sim.steps) is not RunState.RUNNING:
                self._tick.cancel()  # woken by a command (lock-step) or by resuming
                return
            if not fast or time.thread_time() >= end or not self.context.ok():
                return

    def _advance_to(self, target: int, take_commands: bool = False) -> None:
        """Step to ``target``, publishing at every publish instant on the way (and then
        taking each vehicle's next waiting command, if ``take_commands``)."""
        sim, period = self._sim, self._steps_per_publish
        while sim.steps < target and self.context.ok():
            sim.advance(min(target, (sim.steps // period + 1) * period) - sim.steps)
            if sim.steps % period == 0:
                for vehicle in self._vehicles:
                    vehicle.follow_plan(self.sim_time)
                self._check_timeouts()
                self._answered.clear()
                self._publish()
                if take_commands:
                    for vehicle in self._vehicles:
                        vehicle.take_command()
        fault = self._fault()
        if fault is not None and fault != self._reported_fault:
            self._reported_fault = fault
            self.get_logger().error(f'{fault} (call ~/reset)')

    def _on_hold(self) -> None:
        """While time stands still the last measurement is repeated, stamp unchanged,
        so that late subscribers (a controller started after the simulator) see it."""
        if self._pacer.state(self._sim.steps) is not RunState.RUNNING:
            self._publish()

    def command_received(self, vehicle: VehicleTopics) -> None:
        """Lock-step: once every vehicle has commanded, release one publish period."""
        if not self._pacer.lockstep:
            return
        self._answered.add(vehicle.prefix)
        if len(self._answered) == len(self._vehicles) \
                and self._pacer.release(self._sim.steps, time.monotonic()):
            self._wake()

    def _check_timeouts(self) -> None:
        for vehicle in self._vehicles:
            if vehicle.expire(self.sim_time, self._timeout):
                self.get_logger().info(f'{vehicle.prefix}command timed out: '
                                       + ('stopping' if self._mode == 'kinematic'
                                          else 'zeroing efforts'))

    def _set_command(self, index: int, command) -> None:
        self._sim.command = command

    def _fault(self) -> str | None:
        return self._sim.fault

    def _vehicle_outputs(self):
        """(vehicle, state, outputs, efforts) of every vehicle now."""
        sim = self._sim
        try:
            state = sim.state  # (a new array each time it is read)
            return [(self._vehicles[0], state, self._model.outputs(state),
                     sim.applied_efforts())]
        except (ArithmeticError, ValueError) as error:
            sim.fault = sim.fault or f'{type(error).__name__} ({error}) in the outputs'
            return []

    def _publish(self) -> None:
        """odom, ground_truth, joint_states of every vehicle, and its markers with every
        marker_every-th publish (vehicle i in phase i, so that a fleet spreads them)."""
        sim_time = self.sim_time
        stamp = msgs.stamp_parts(sim_time)
        frames = (self.odom_frame_id, self._child_frame_id)
        covariances = (self._pose_covariance, self._twist_covariance)
        count, every = self._publish_count, self._marker_every
        self._publish_count += 1
        for i, (vehicle, state, outputs, efforts) in enumerate(self._vehicle_outputs()):
            vehicle.publish(outputs, efforts, stamp, frames, covariances, sim_time)
            if self._publish_markers and (count + i) % every == 0:
                vehicle.publish_markers(self._model, state, msgs.time_msg(sim_time))
        if self._clock_pub is not None:
            self._clock_pub.publish(self._clock_cdr.fill(stamp))

    # --- services and diagnostics ------------------------------------------------

    def _on_reset(self, request, response):
        for vehicle in self._vehicles:
            vehicle.clear()
            vehicle.noise.reset()
        try:
            self._reset()
        except ValueError as error:
            self.get_logger().error(f'reset refused: {error}')
            return response
        self._reported_fault = None
        self.get_logger().info(f'reset to {self._initial_state}')
        self._publish()
        return response

    def _reset(self) -> None:
        self._sim.reset(self._initial_state)

    def _on_step(self, request, response):
        """Advance one publish period while paused (StepSimulation of simulation_interfaces)."""
        if not self._pacer.paused:
            response.success = False
            response.message = 'not paused: ~/step advances one publish period while paused'
            return response
        steps = self._sim.steps
        self._advance_to((steps // self._steps_per_publish + 1) * self._steps_per_publish)
        response.success = True
        response.message = f'advanced to t={self.sim_time:.6f} s'
        return response

    def _run_state(self) -> str:
        if self._fault() is not None:
            return 'fault'
        return self._pacer.state(self._sim.steps).value

    def _publish_diagnostics(self) -> None:
        wall_start, sim_start = self._diagnostics_window
        now = time.monotonic()
        sim_time = self.sim_time
        achieved = (sim_time - sim_start) / max(now - wall_start, 1e-9)
        self._diagnostics_window = (now, sim_time)
        status = DiagnosticStatus(name=f'{self.get_fully_qualified_name()}: simulator',
                                  hardware_id=self._model_class.name)
        fault = self._fault()
        run_state = self._run_state()
        stepping = self._sim.stepping
        if self._sim.compile_problem is not None:  # (nh_sim.compiled)
            self.warn_once('compile', f'stepping interpreted: numba cannot compile the steps '
                                      f'({self._sim.compile_problem})')
        if fault is not None:
            status.level, status.message = DiagnosticStatus.ERROR, fault
        else:
            status.level, status.message = DiagnosticStatus.OK, run_state
        vehicles = self._vehicles
        values = {
            'mode': self._mode,
            'run_state': run_state,
            'sim_time': f'{sim_time:.6f}',
            'real_time_factor': f'{achieved:.3f}',
            'real_time_factor_target': f'{self._pacer.real_time_factor:g}',
            'lockstep': str(self._pacer.lockstep),
            'rejected_cmd_vel': str(sum(v.rejected['cmd_vel'] for v in vehicles)),
            'rejected_effort_cmd': str(sum(v.rejected['effort_cmd'] for v in vehicles)),
            'rejected_effort_plan': str(sum(v.rejected['effort_plan'] for v in vehicles)),
            'accepted_commands': str(sum(v.accepted for v in vehicles)),
            'accepted_plans': str(sum(v.accepted_plans for v in vehicles)),
            'dropped_steps': str(self._pacer.dropped_steps),
            'command_timed_out': str(all(v.timed_out for v in vehicles)),
            'callback_exceptions': str(self.callback_exception_count),
            'warnings': self.warning_text,
            'stepping': stepping,
        } | self._clipped_diagnostics() | self._extra_diagnostics()
        stamp = msgs.time_msg(sim_time)
        self._diagnostics_pub.publish(msgs.diagnostic_array(status, values, stamp))

    def _clipped_diagnostics(self) -> dict:
        """``clipped_<topic>_<limit>``: how many commands were taken at which limit."""
        counts = Counter()
        for vehicle in self._vehicles:
            counts.update(vehicle.clipped)
        return {f'clipped_{topic}_{limit}': str(count)
                for (topic, limit), count in sorted(counts.items())}

    def _extra_diagnostics(self) -> dict:
        try:
            energy = f'{self._model.energy(self._sim.state):.9g}'
            conserved = {name: f'{value:.12g}'
                         for name, value in self._model.conserved(self._sim.state).items()}
        except (ArithmeticError, ValueError):
            energy, conserved = 'nan', {}
        return {'energy': energy, **conserved}
