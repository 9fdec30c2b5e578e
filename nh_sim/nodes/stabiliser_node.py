"""Stabiliser node: energy-shaping (controlled Lagrangian) and LQR feedback on topics.

``system: cart_pendulum`` reads the state [s, phi, s_dot, phi_dot] from
``joint_states`` (joints ``cart`` and ``pendulum``); ``system: satellite``
reads the attitude and body rates from ``odom`` and the rotor from
``joint_states`` (joint ``rotor``); ``system: unicycle_rotor`` reads the tilt, rotor
and wheel from ``joint_states`` (joints ``wheel``, ``rotor``, ``tilt``; the law needs
no heading) and answers ``effort_cmd = [u_psi, u_chi]``; ``system: bicycle`` reads the
roll, steer and rear wheel from ``joint_states`` (joints ``steer``, ``rear_wheel``,
``front_wheel``, ``roll``, ``pitch``) and answers ``effort_cmd = [0, T_delta, 0]``, the
steer torque of an LQR law scheduled on the measured speed
(:mod:`nh_sim.control.bicycle`; law ``lqr`` only); it follows the heading last sent on
``heading_cmd`` (std_msgs/Float64: the odom frame's yaw in rad, REP-103, counter-clockwise
from its x axis), the yaw measured from the newest ``odom``. The other laws are in
:mod:`nh_sim.control.energy_shaping`; the plant parameters are declared with
the same names and defaults as the simulator's.

Time model: the node is driven by its measurements and keeps no clock of its
own. Every measurement with a stamp newer than the last one answered gets one
``effort_cmd`` (for the satellite: once ``odom`` and ``joint_states`` of that
stamp have both come), computed with the stamp as "now"; a repeated stamp gets
none, so a lockstep simulator advances exactly one period per measurement. An
answer published while nobody subscribes ``effort_cmd`` does not count: the
stamp is answered again when it comes again (a lockstep simulator republishes
it). ``control_rate`` is a zero-order hold in stamp time: the law is evaluated
when the stamp is at least 1/control_rate (less 1 ns) after the last evaluation,
otherwise the held effort is sent again. A stamp older than the last one answered
starts a new run (a restarted simulator): the hold is dropped. ``measurement_timeout``
(stamp time) bounds how far apart the satellite's ``odom`` and ``joint_states`` may be.
Where the law must not act (law off, a measurement that is malformed, non-finite or an
odd quaternion, outside the law's domain, a non-finite value of the law) the answer
is zero, with a throttled warning and the reason in ``/diagnostics``. With
``plan_horizon`` > 0, once answers have come late and the plant subscribes ``effort_plan``,
each answer is an effort plan there instead (:mod:`nh_sim.effort_plan`): the answers to the
measurements of the horizon to come, predicted over the plant
(:func:`~nh_sim.control.closed_loop.predict_plan`).
"""

from __future__ import annotations

import math
import re
import time

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from nav_msgs.msg import Odometry
from rcl_interfaces.msg import SetParametersResult
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64, Float64MultiArray

from nh_sim.control import energy_shaping as shaping
from nh_sim.control.bicycle import BicycleBalance
from nh_sim.control.closed_loop import held_feedback
from nh_sim.control.delay_margin import law_delay_margin
from nh_sim.models import CartPendulum, SatelliteRotor, UnicycleRotor
from nh_sim.models.bicycle import WhippleBicycle, yaw_of
from nh_sim.nodes import msgs
from nh_sim.nodes.msgs import joint_values, stamp_ns
from nh_sim.nodes.guarded import GuardedNode
from nh_sim.nodes.lateness import Lateness
from nh_sim.nodes.parameters import ParameterError, Spec, declare, physical_specs, refusal
from nh_sim.nodes.plan_answers import PlanAnswers
from nh_sim.nodes.plant_parameters import PlantParameters, plant_specs
from nh_sim.nodes.sim_node import NEWEST, QOS

SYSTEMS = {'cart_pendulum': CartPendulum, 'satellite': SatelliteRotor,
           'unicycle_rotor': UnicycleRotor, 'bicycle': WhippleBicycle}
CONFIGS = {'cart_pendulum': 'stabiliser.yaml', 'satellite': 'stabiliser_satellite.yaml',
           'unicycle_rotor': 'stabiliser_unicycle.yaml',
           'bicycle': 'stabiliser_bicycle.yaml'}  # the shipped pairing of each


def plant_joints(msg, plant) -> tuple[list | None, str | None]:
    """:func:`joint_values` of ``plant``'s joints in ``msg``; where they are missing, the
    reason names the ``system`` whose joints ``msg`` has (the user started another
    plant's simulator), with its shipped pairing."""
    values, reason = joint_values(msg, plant.joint_names)
    if values is None and msg.name:
        fits = [name for name, other in SYSTEMS.items()
                if other is not plant and set(other.joint_names) <= set(msg.name)]
        if fits:
            reason += (f': these are the joints of system {fits[0]}; start with '
                       f'-p system:={fits[0]} or --params-file config/{CONFIGS[fits[0]]}')
    return values, reason


DIAGNOSTICS_PERIOD = 1.0  # s of steady wall time
LOG_PERIOD = 1.0  # s of wall time between warnings of one kind

SPECS = [
    Spec('system', 'cart_pendulum', 'the plant', read_only=True, choices=tuple(SYSTEMS)),
    Spec('law', 'full', 'kinetic: kinetic shaping (satellite: the rotor law); full: with '
         'potential shaping and dissipation (satellite: rotor damping; unicycle: with '
         'rotor-rate feedback); lqr; off',
         choices=shaping.LAWS),
    Spec('control_rate', 100.0, 'zero-order hold in stamp time (Hz): the law is evaluated '
         'on a measurement at least 1/control_rate after the last evaluation, otherwise '
         'the held effort is sent', 1.0, 1000.0),
    Spec('max_effort', 50.0, 'saturation of the effort (N or N m)', 0.0, 1e6),
    Spec('max_lateness', 0.02, 'answers later than this on the mean of the last ten (s of '
         'stamp time beyond the publish period and the plans\' horizon) are reported as not '
         'keeping up', 0.0, 60.0),
    Spec('plan_horizon', 0.0, 'effort plans (opt-in): once answers have come late (beside '
         'a simulator running free faster than this node keeps up with), each answer is an '
         'effort plan on effort_plan, if the plant subscribes it: the answers to the '
         'measurements of this horizon to come (s of stamp time), predicted over the plant; '
         '0: effort_cmd only', 0.0, 10.0),
    Spec('measurement_timeout', 0.5, 'satellite: odom and joint_states further apart than '
         'this (s, stamp time) are not paired; the answer is zero', 0.001, 60.0),
    Spec('kappa', 20.0, 'cart-pendulum kinetic shaping gain (> M/m); used while kappa_margin '
         'is 0', 0.0, 1e6),
    Spec('kappa_margin', 0.0, 'cart-pendulum: kappa as this multiple of its bound M/m, '
         're-derived whenever the plant changes (> 1); 0: kappa as given', 0.0, 1e6,
         check=lambda v: None if v == 0 or v > 1 else 'must be 0 (off) or > 1'),
    Spec('rho', -0.1, 'cart-pendulum kinetic shaping rho (< 0 for the full law)', -1e6, 1e6),
    Spec('epsilon', -0.5, 'cart-pendulum potential shaping gain (< 0 for the full law)',
         -1e6, 1e6),
    Spec('damping', 5.0, 'dissipation gain of the full law (> 0)', 0.0, 1e6),
    Spec('rotor_gain', 0.8, 'satellite rotor law gain k (> 1 - I3/lambda2); used while '
         'rotor_gain_margin is 0', -1e6, 1e6),
    Spec('rotor_gain_margin', 0.0, 'satellite: the rotor gain as this multiple of its bound '
         '1 - I3/lambda2, re-derived whenever the plant changes (> 1); 0: rotor_gain as given',
         0.0, 1e6, check=lambda v: None if v == 0 or v > 1 else 'must be 0 (off) or > 1'),
    Spec('spin_rate', 1.0, 'satellite middle-axis spin rate the LQR is designed for (rad/s)',
         -1e3, 1e3),
    Spec('wheel_rate', 1.65, 'unicycle: the wheel rate the law holds and is designed for '
         '(rad/s; default half the critical rate of the default plant)', -1e3, 1e3),
    Spec('wheel_gain', 0.5, 'unicycle: u_psi = -wheel_gain (psi_dot - wheel_rate)', 0.0, 1e6),
    Spec('tilt_gain', 7.0, 'unicycle: k in u_chi = k theta + k_d theta_dot + k_r chi_dot '
         '(> m g R - I (I + m R^2) wheel_rate^2 / J)', -1e6, 1e6),
    Spec('tilt_rate_gain', 1.6, 'unicycle: k_d', -1e6, 1e6),
    Spec('rotor_rate_gain', 0.025, 'unicycle: k_r of the full law (the sign of m g R - '
         'I (I + m R^2) wheel_rate^2 / J)', -1e6, 1e6),
    Spec('bicycle_speed', 5.0, 'bicycle: the forward speed (m/s) at which the delay margin '
         'in /diagnostics is computed; the law itself is scheduled on the measured speed',
         0.5, 10.0),
]
GAIN_PARAMETERS = {'gain': 'rotor_gain'}  # the law's field -> the parameter, where they differ
# the state each system's law holds (from the parameters) and the coordinates of the loop it
# closes there (nh_sim.control.delay_margin): the cart at rest under the upright pendulum;
# the satellite spinning about its middle axis; the unicycle upright at its wheel rate
EQUILIBRIA = {
    'cart_pendulum': (lambda values: np.zeros(4), (0, 1, 2, 3)),
    'satellite': (lambda values: np.array([1.0, 0, 0, 0, 0, values['spin_rate'], 0, 0, 0]),
                  (4, 5, 6, 8)),
    'unicycle_rotor': (lambda values: np.eye(10)[8] * values['wheel_rate'], (0, 6, 7, 8, 9)),
    # upright straight running at bicycle_speed (the rear wheel's rate v/rR); the loop of
    # roll, steer and their rates
    'bicycle': (lambda values: np.eye(11)[10] * values['bicycle_speed']
                / values['rear_wheel_radius'], (3, 5, 8, 9)),
}


MARGINS = {'kappa': 'kappa_margin', 'rotor_gain': 'rotor_gain_margin'}  # gain: its margin
# Answers later than this share of the delay margin are a warning: the margin is that of
# a constant delay, and one that varies loses a loop sooner (bicycle_sim at 2 m/s lost
# free-running with answers at most 0.08 s late against its 0.08 s margin)
BEHIND_FRACTION = 0.5


def overruled_gain(gain: str, values) -> str:
    """Why an explicit ``gain`` cannot take effect while its margin is on (``values``)."""
    margin = MARGINS[gain]
    return (f'{gain} is not used while {margin} is {values[margin]:g} (it makes {gain} '
            f'{values[margin]:g} times its bound, following the plant): give {gain} with '
            f'{margin} 0 (-p {margin}:=0.0)')


def gains_in_force(model, values) -> dict:
    """``values`` with the gains given as margins over their plant-dependent bounds made
    absolute for ``model``: κ = kappa_margin × M/m, k = rotor_gain_margin × (1 − I3/λ2)."""
    if isinstance(model, CartPendulum) and values.get('kappa_margin'):
        return values | {'kappa': values['kappa_margin']
                         * shaping.CartPendulumShaping.kappa_bound(model)}
    if isinstance(model, SatelliteRotor) and values.get('rotor_gain_margin'):
        return values | {'rotor_gain': values['rotor_gain_margin']
                         * shaping.SatelliteShaping.gain_bound(model)}
    return values


def make_law(model, values):
    """The feedback x -> u of ``values['law']`` for ``model`` (None for off), its gains
    given absolutely or as margins over their bounds (:func:`gains_in_force`).

    Raises :class:`~nh_sim.control.energy_shaping.GainError` naming the parameter
    (``name``) when the gains do not stabilise.
    """
    values = gains_in_force(model, values)
    law = values['law']
    try:
        if law == 'off':
            return None
        if isinstance(model, CartPendulum):
            if law == 'lqr':
                return shaping.LinearQuadratic.design(model.linearisation, np.zeros(4), (0, 1, 2, 3),
                                                      [1, 10, 1, 1])
            if law == 'kinetic':
                return shaping.CartPendulumShaping(model, values['kappa'])
            return shaping.CartPendulumShaping.full(model, values['kappa'], values['rho'],
                                                    values['epsilon'], values['damping'])
        if isinstance(model, WhippleBicycle):
            if law != 'lqr':
                raise shaping.GainError('law', f'the bicycle has the law lqr (or off), not '
                                        f'{law!r}')
            return BicycleBalance.linear_quadratic(model)
        if isinstance(model, UnicycleRotor):
            wheel = values['wheel_rate'], values['wheel_gain']
            if law == 'lqr':
                return shaping.UnicycleBalance.linear_quadratic(model, wheel[0], [10, 1, 0.01],
                                                                wheel[1])
            return shaping.UnicycleBalance.stabilising(
                model, wheel[0], values['tilt_gain'], values['tilt_rate_gain'],
                values['rotor_rate_gain'] if law == 'full' else 0.0, wheel[1])
        if law == 'lqr':
            spin = np.array([1, 0, 0, 0, 0, values['spin_rate'], 0, 0, 0])
            return shaping.LinearQuadratic.design(model.linearisation, spin, (4, 6, 8), [1, 1, 0.01])
        if law == 'kinetic':
            return shaping.SatelliteShaping.stabilising(model, values['rotor_gain'])
        return shaping.SatelliteShaping.full(model, values['rotor_gain'], values['damping'])
    except shaping.GainError as error:
        raise shaping.GainError(GAIN_PARAMETERS.get(error.name, error.name),
                                str(error)) from None


class StabiliserNode(GuardedNode):

    def __init__(self, node_name: str = 'stabiliser', **kwargs) -> None:
        super().__init__(node_name, **kwargs)
        self._revision = 0  # the laws designed so far: the one in force is named by it
        self._margin = (None, None)  # ((revision, period), the law's delay margin) computed
        self._behind = None  # 'error' past the delay margin, 'warning' past half of it
        system = declare(self, SPECS[:1])['system']
        self._model_class = SYSTEMS[system]
        self._heading = None  # the bicycle's commanded heading (the paper's ψ), if any
        self._yaw = None  # the bicycle's newest measured yaw ψ (from odom)
        self._topics = ('odom', 'joint_states') if system == 'satellite' else ('joint_states',)
        self._specs = SPECS + plant_specs(self._model_class) + physical_specs(self._model_class)
        values = declare(self, self._specs[1:]) | {'system': system}
        problem = self._take(values)
        if problem is not None:
            raise ParameterError(*problem)
        for gain, margin in MARGINS.items():  # a start-up override its margin overrules
            if values[margin] and gain in self._parameter_overrides:
                self.warn_once(f'{gain} ignored', f'{gain} ignored: ' + overruled_gain(gain, values))
        self._invalid = None  # why the plant in force makes the law invalid
        self._plant = PlantParameters(self, [p.name for p in self._model_class.parameters],
                                      values, values['plant_node'], values['plant_source'],
                                      self._guard('plant parameters', self._on_plant_ready))
        self._lateness = Lateness(values['max_lateness'])
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self._latest = {}  # topic -> (stamp in ns, message)
        self._unicycle_odom = None  # (stamp in ns, message): the newest odom (unicycle plans)
        self._last_stamp = None  # the stamp answered last (ns)
        self._heard = False  # whether that answer had a subscriber
        self._answers = 0
        self._effort = np.zeros(len(self._model_class.input_names))
        self._reason = f'no {" and ".join(self._topics)} yet'
        self._reported = self._reason  # the kind of reason reported last (None: acting)
        self._logged = {}  # kind -> when it was logged last (steady time)
        self._pub = self.create_publisher(Float64MultiArray, 'effort_cmd', QOS)
        self._plans = PlanAnswers(self, self._model_class.input_names, self._lateness)
        # only the newest waits: a stabiliser that falls behind answers the newest measurement
        # (and measures how late it is), not a backlog
        self.create_subscription(JointState, 'joint_states',
                                 lambda msg: self._on_measurement('joint_states', msg), NEWEST)
        if system == 'satellite':
            self.create_subscription(Odometry, 'odom',
                                     lambda msg: self._on_measurement('odom', msg), NEWEST)
        if system == 'bicycle':
            self.create_subscription(Odometry, 'odom', self._on_bicycle_odom, NEWEST)
            self.create_subscription(Float64, 'heading_cmd', self._on_heading, QOS)
        self._diagnostics_pub = self.create_publisher(DiagnosticArray, '/diagnostics', QOS)
        self.create_steady_timer(DIAGNOSTICS_PERIOD, self._publish_diagnostics)
        self.get_logger().info(f'{system}: law {self._values["law"]}, answering every new '
                               f'stamp of {" + ".join(self._topics)}')

    # --- parameters -------------------------------------------------------------

    def _take(self, values) -> tuple[str, str] | None:
        """Build the plant and the law of ``values`` and use them; (name, reason) if not."""
        try:
            model = self._model_class(**{p.name: values[p.name]
                                         for p in self._model_class.parameters})
        except ValueError as error:
            return str(error).split()[0], str(error)
        try:
            law = make_law(model, values)
        except shaping.GainError as error:
            return error.name, str(error)
        if isinstance(law, BicycleBalance):
            law = law.steering_to(self._heading)
        self._values, self._model, self._law = values, model, law
        self._revision += 1
        self._period_ns = round(1e9 / values['control_rate'])
        self._hold = None  # (stamp of the last evaluation of the law, its effort)
        return None

    def _on_set_parameters(self, parameters) -> SetParametersResult:
        reason = refusal(self._specs, parameters)
        changed = {p.name: p.value for p in parameters}
        if reason is None:
            reason = next((overruled_gain(gain, self._values | changed) for gain in MARGINS
                           if gain in changed and (self._values | changed)[MARGINS[gain]]),
                          None)
        if reason is None and self._plant.source != 'own':  # the own plant: the fallback
            own = self._plant.own | {k: v for k, v in changed.items() if k in self._plant.own}
            try:
                self._model_class(**own)
            except ValueError as error:
                reason = str(error)
        if reason is None:
            in_force = self._plant.values if self._plant.source != 'own' else {}
            problem = self._take(self._values | changed | in_force)
            reason = None if problem is None else f'{problem[0]}: {problem[1]}'
        if reason is None:
            self._plant.set_own(changed)
            self._lateness.bound = self._values['max_lateness']
            self._invalid = None
        return SetParametersResult(successful=reason is None, reason=reason or '')

    def _take_plant(self, stamp: int) -> bool:
        """At a measurement: ask for the plant's parameters while none are known and take
        those that came (re-designing the law, logged once); until they come the law is
        the one of the own plant. False: not to act yet (the plant node asked and silent
        for less than its timeout; see :mod:`nh_sim.nodes.plant_parameters`)."""
        plant = self._plant
        plant.ask(stamp * 1e-9)
        if not plant.ready:
            return False
        taken = plant.take()
        if taken is not None:
            before = {name: self._values[name] for name in plant.names}
            problem = self._take(self._values | taken)
            change = f'{plant.describe_change(before)} (at stamp {stamp * 1e-9:.6f} s)'
            if problem is None:
                self._invalid = None
                self.get_logger().info(f'{change}: law {self._values["law"]} re-designed')
            else:
                self._invalid = f'the plant {plant.source} makes the law invalid: {problem[1]}'
                self.get_logger().error(f'{change}: {self._invalid}; not acting')
        return True

    def _on_plant_ready(self) -> None:
        """The plant answered (or its node was silent too long): the newest measurement,
        which waited for it, is answered now."""
        if self._latest:
            topic, (_, msg) = max(self._latest.items(), key=lambda item: item[1][0])
            self._on_measurement(topic, msg)

    # --- measurements -------------------------------------------------------------

    def _on_measurement(self, topic: str, msg) -> None:
        stamp = stamp_ns(msg)
        if self._last_stamp is not None and stamp < self._last_stamp:
            self.get_logger().warning(
                f'{topic} stamp went back from {self._last_stamp * 1e-9:.6f} s to '
                f'{stamp * 1e-9:.6f} s: a new run (simulator restarted); the hold is dropped',
                throttle_duration_sec=1.0)
            self._latest = {k: v for k, v in self._latest.items() if v[0] <= stamp}
            self._last_stamp, self._hold = None, None
            self._lateness.restart()
            self._plans.forget()
        self._latest[topic] = (stamp, msg)
        self._lateness.seen(stamp)
        if stamp == self._last_stamp and self._heard:
            return  # answered already
        if not self._take_plant(stamp):
            self._reason = f'waiting for the plant parameters of {self._plant.remote}'
            self._report(self._reason)
            return  # no command: a simulator in lock-step waits, a free-running one holds
        if self._invalid is not None:
            self._hold = None
            self._answer(stamp, 0.0, self._invalid)
            return
        if self._law is None:
            self._answer(stamp, 0.0, 'law off')
            return
        measured = self._measured_state(topic, stamp)
        if measured is None:
            return  # the partner of this stamp is still to come
        state, reason = measured
        if reason is None:
            hold = self._hold
            effort, reason = self._evaluate(stamp, state)
            points = self._plans.points(self._values['plan_horizon'])
            start = self._plan_start(stamp, state) if reason is None and points > 1 else None
            if start is not None:
                self._answer_plan(stamp, start, hold, points)
                return
        else:
            effort, self._hold = 0.0, None
        self._answer(stamp, effort, reason)

    def _measured_state(self, topic: str, stamp: int):
        """(state, None), (None, why it cannot be used), or None: wait for the partner."""
        if self._model_class is CartPendulum:
            values, reason = plant_joints(self._latest[topic][1], CartPendulum)
            if reason is not None:
                return None, reason
            (s, s_dot), (phi, phi_dot) = values
            state = np.array([s, phi, s_dot, phi_dot], dtype=float)
        elif self._model_class is UnicycleRotor:
            values, reason = plant_joints(self._latest[topic][1], UnicycleRotor)
            if reason is not None:
                return None, reason
            (psi, psi_dot), (chi, chi_dot), (theta, theta_dot) = values
            # heading and contact point are not measured here: the law does not use them
            state = np.array([theta, chi, psi, 0, 0, 0, theta_dot, chi_dot, psi_dot, 0],
                             dtype=float)
        elif self._model_class is WhippleBicycle:
            values, reason = plant_joints(self._latest[topic][1], WhippleBicycle)
            if reason is not None:
                return None, reason
            (steer, steer_dot), (rear, rear_dot), (front, _), (roll, roll_dot), (pitch, _) = \
                values
            # the position is not measured here: the law does not use it; the yaw is the
            # newest odom's (until one comes, the heading's: no turn)
            yaw = self._yaw if self._yaw is not None else (self._heading or 0.0)
            state = np.array([0, 0, yaw, roll, pitch, steer, rear, front, roll_dot, steer_dot,
                              rear_dot], dtype=float)
        else:
            partner = 'odom' if topic == 'joint_states' else 'joint_states'
            if partner not in self._latest:
                self._reason = f'no {partner} yet'
                return None
            partner_stamp = self._latest[partner][0]
            if partner_stamp != stamp:
                if stamp - partner_stamp > self._values['measurement_timeout'] * 1e9:
                    return None, (f'{partner} is {(stamp - partner_stamp) * 1e-9:.3f} s older '
                                  f'than {topic} (more than measurement_timeout)')
                return None
            values, reason = plant_joints(self._latest['joint_states'][1], SatelliteRotor)
            if reason is not None:
                return None, reason
            odom = self._latest['odom'][1]
            q, w = odom.pose.pose.orientation, odom.twist.twist.angular
            (angle, rate), = values
            state = np.array([q.w, q.x, q.y, q.z, w.x, w.y, w.z, angle, rate], dtype=float)
        reason = self._model.state_problem(state)
        if reason is not None:
            return None, f'measurement rejected: {reason}'
        if self._model_class is CartPendulum:
            state[1] = math.remainder(state[1], 2 * math.pi)
        if self._model_class is UnicycleRotor:
            state[0] = math.remainder(state[0], 2 * math.pi)
        return state, None

    def _evaluate(self, stamp: int, state) -> tuple[float, str | None]:
        """The zero-order hold in stamp time around :func:`feedback`."""
        effort, reason, self._hold = held_feedback(self._law, self._hold, stamp, state,
                                                   self._period_ns, self._values['max_effort'])
        return effort, reason

    def _on_bicycle_odom(self, msg: Odometry) -> None:
        q = msg.pose.pose.orientation
        yaw = yaw_of((q.w, q.x, q.y, q.z))
        if math.isfinite(yaw):
            self._yaw = yaw

    def _on_heading(self, msg: Float64) -> None:
        """A commanded heading (REP-103 yaw of the odom frame), followed from the next
        measurement on; one that is not a finite number is refused with a warning."""
        if not math.isfinite(msg.data):
            self.warn_once('heading_cmd', f'heading_cmd {msg.data} ignored: not a finite '
                           'number of radians')
            return
        self._heading = -math.remainder(msg.data, 2 * math.pi)  # the paper's yaw: clockwise
        if self._law is not None:
            self._law = self._law.steering_to(self._heading)
            self._hold = None

    def _on_unicycle_odom(self, msg: Odometry) -> None:
        self._unicycle_odom = (stamp_ns(msg), msg)

    def _plan_start(self, stamp: int, state):
        """The plant's whole state at ``stamp`` for a prediction, or None. The unicycle's
        heading rate φ' is not in joint_states: it is read from the odom of the same
        stamp, whose body rates are (−θ', −φ' sin θ, φ' cos θ) (the tilted frame of
        :func:`~nh_sim.models.falling_disk.tilted_disk_outputs`); heading and contact
        point do not enter the equations and stay 0. Its odom is subscribed at the first
        plan (until then its first plans are efforts), not while plans are off."""
        if self._model_class is not UnicycleRotor:
            return state
        if self._unicycle_odom is None:
            self._unicycle_odom = (None, None)
            self.create_subscription(Odometry, 'odom', self._on_unicycle_odom, NEWEST)
        stamped = self._unicycle_odom
        if stamped[0] != stamp:
            return None
        w, theta = stamped[1].twist.twist.angular, state[0]
        phi_dot = w.z * math.cos(theta) - w.y * math.sin(theta)
        if not math.isfinite(phi_dot):
            return None
        state = state.copy()
        state[9] = phi_dot
        return state

    def _answer_plan(self, stamp: int, state, hold, points: int) -> None:
        """Answer ``stamp`` with the answers to the next ``points`` measurements (one per
        publish period), predicted over the plant in force from ``state`` with the hold
        as it was before this stamp; the instants the plan sent before covers within the
        recent peak lateness keep its efforts (:func:`predict_plan`)."""
        law, max_effort, hold_ns = self._law, self._values['max_effort'], self._period_ns

        def answer(at, x):
            nonlocal hold
            effort, _, hold = held_feedback(law, hold, at, x, hold_ns, max_effort)
            return effort
        efforts, horizon = self._plans.send(self._model, answer, state, stamp, points)
        self._answered(stamp, efforts[0], None, horizon, self._plans.heard())

    def _answer(self, stamp: int, effort, reason: str | None) -> None:
        """Publish ``effort`` (a scalar is sent to every input of the plant)."""
        effort = np.zeros(len(self._model_class.input_names)) + effort
        self._pub.publish(Float64MultiArray(data=[float(u) for u in effort]))
        self._answered(stamp, effort, reason, 0.0, self._pub.get_subscription_count() > 0)
        self._plans.forget()

    def _answered(self, stamp: int, effort, reason: str | None, horizon: float,
                  heard: bool) -> None:
        """The bookkeeping of an answer to ``stamp`` (a plan of ``horizon`` s, or 0), which
        a subscriber ``heard``."""
        if stamp != self._last_stamp:
            self._answers += 1
            self._lateness.answered(stamp, horizon)
        self._last_stamp, self._heard = stamp, heard
        self._effort, self._reason = effort, reason
        self._report(reason)
        margin = self._delay_margin()
        behind = None if margin is None else 'error' if self._lateness.uncovered > margin \
            else 'warning' if self._lateness.recent_uncovered_peak > BEHIND_FRACTION * margin \
            else None
        if behind != self._behind:
            self._behind = behind
            if behind == 'error':  # (rclpy's logger: one severity a call site)
                self.get_logger().error(self._falling_behind(margin))
            elif behind == 'warning':
                self.get_logger().warning(self._falling_behind(margin))
            self._publish_diagnostics()  # at once: before the plant is lost

    def _delay_margin(self) -> float | None:
        """The lateness the law in force holds near its equilibrium at the sampling period
        seen (the publish period, or the hold of control_rate if longer), s; None while no
        period is known, for law off, or where the law is only marginally stable there
        (:func:`~nh_sim.control.delay_margin.law_delay_margin`; computed once per law and
        period)."""
        period = max(self._lateness.period, 1.0 / self._values['control_rate'])
        key = (self._revision, period)
        if self._law is None or not math.isfinite(period):
            return None
        if self._margin[0] != key:
            state, coordinates = EQUILIBRIA[self._values['system']]
            try:
                margin = law_delay_margin(self._model, self._law, state(self._values),
                                          coordinates, period)
            except (ArithmeticError, ValueError, np.linalg.LinAlgError):
                margin = None
            self._margin = (key, margin)
        return self._margin[1]

    def _gains_in_force(self) -> str:
        """The gains with plant-dependent bounds as the law in force uses them."""
        values = gains_in_force(self._model, self._values)
        names = {CartPendulum: ('kappa',), SatelliteRotor: ('rotor_gain',)}
        return ' '.join(f'{name}={values[name]:.9g}'
                        for name in names.get(self._model_class, ()))

    def _falling_behind(self, margin: float) -> str:
        if self._behind == 'error':
            return (f'falling behind: {self._lateness.uncovered:.3g} s late, the law cannot '
                    f'hold (delay margin {margin:.3g} s)')
        peak = self._lateness.recent_uncovered_peak
        return (f'falling behind: answers up to {peak:.3g} s late, over half the delay margin '
                f'{margin:.3g} s: the law may not hold')

    def _report(self, reason: str | None) -> None:
        """Log when the reason for not acting (or acting) changes, each kind at most once per
        second of wall time (a hostile stream alternating good and bad stays quiet)."""
        kind = re.sub(r'[-+]?\d[\d.e+-]*', '#', reason) if reason is not None else None
        now = time.monotonic()
        if kind != self._reported and kind != 'law off' \
                and now - self._logged.get(kind, -math.inf) >= LOG_PERIOD:
            self._logged[kind] = now
            if kind is None:
                self.get_logger().info(f'acting (law {self._values["law"]})')
            else:
                self.get_logger().warning(f'not acting: {reason}')
        elif kind is not None and kind != 'law off':
            self.get_logger().warning(f'not acting: {reason}', throttle_duration_sec=LOG_PERIOD)
        self._reported = kind

    # --- diagnostics ----------------------------------------------------------------

    def _publish_diagnostics(self) -> None:
        acting = self._reason is None
        status = DiagnosticStatus(name=f'{self.get_fully_qualified_name()}: stabiliser',
                                  hardware_id=self._model_class.name)
        if (acting or self._reason == 'law off') and self._lateness.keeping_up:
            status.level = DiagnosticStatus.OK
        else:
            status.level = DiagnosticStatus.WARN
        status.message = 'acting' if acting else f'not acting: {self._reason}'
        margin = self._delay_margin()
        if self._behind is not None and margin is not None:  # (a law since without one)
            status.level = max(status.level, DiagnosticStatus.ERROR if self._behind == 'error'
                               else DiagnosticStatus.WARN)
            status.message += f'; {self._falling_behind(margin)}'
        elif not self._lateness.keeping_up:
            status.message += (f'; not keeping up: answers {self._lateness.mean:.3g} s late '
                               f'(max_lateness {self._lateness.bound:g} s)')
        last = self._last_stamp
        values = {
            'law': self._values['law'],
            'law_revision': str(self._revision),
            'acting': str(acting),
            'reason': self._reason or '',
            'last_effort': ' '.join(f'{u:.9g}' for u in self._effort),
            'last_stamp': '' if last is None else f'{last * 1e-9:.9f}',
            'answered_stamps': str(self._answers),
            'answered_with_plans': str(self._plans.count),
            'plan_horizon': f'{self._values["plan_horizon"]:g}',
            'control_rate': f'{self._values["control_rate"]:g}',
            **({'heading_cmd': 'none' if self._heading is None else f'{-self._heading:.9g}'}
               if self._model_class is WhippleBicycle else {}),
            'delay_margin': 'none' if margin is None else f'{margin:.6g}',
            'gains_in_force': self._gains_in_force(),
            'callback_exceptions': str(self.callback_exception_count),
            'warnings': self.warning_text,
        } | self._plant.report() | self._lateness.report()
        stamp = msgs.time_msg(0.0 if last is None else last * 1e-9)
        self._diagnostics_pub.publish(msgs.diagnostic_array(status, values, stamp))
