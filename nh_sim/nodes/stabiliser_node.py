"""Stabiliser node: energy-shaping (controlled Lagrangian) and LQR feedback on topics.

``system: cart_pendulum`` reads the state [s, phi, s_dot, phi_dot] from
``joint_states`` (joints ``cart`` and ``pendulum``); ``system: satellite``
reads the attitude and body rates from ``odom`` and the rotor from
``joint_states`` (joint ``rotor``). It publishes ``effort_cmd`` at
``control_rate``, saturated at ``max_effort``. It publishes zero and warns when
a measurement is missing, non-finite or older than ``measurement_timeout``
(wall time), or when the state is outside the law's domain of validity.
The laws are in :mod:`nh_sim.control.energy_shaping`; the plant parameters are
declared with the same names and defaults as the simulator's.
"""

from __future__ import annotations

import math
import re
import time

import numpy as np
from nav_msgs.msg import Odometry
from rcl_interfaces.msg import SetParametersResult
from rclpy.node import Node
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray

from nh_sim.control import energy_shaping as shaping
from nh_sim.models import CartPendulum, SatelliteRotor
from nh_sim.nodes.parameters import ParameterError, Spec, declare, refusal
from nh_sim.nodes.sim_node import QOS

SYSTEMS = {'cart_pendulum': CartPendulum, 'satellite': SatelliteRotor}

SPECS = [
    Spec('system', 'cart_pendulum', 'the plant', read_only=True, choices=tuple(SYSTEMS)),
    Spec('law', 'full', 'kinetic: kinetic shaping (satellite: the rotor law); full: with '
         'potential shaping and dissipation (satellite: rotor damping); lqr; off',
         choices=shaping.LAWS),
    Spec('control_rate', 100.0, 'effort_cmd rate (Hz)', 1.0, 1000.0, read_only=True),
    Spec('max_effort', 50.0, 'saturation of the effort (N or N m)', 0.0, 1e6),
    Spec('measurement_timeout', 0.5, 'older measurements (s, wall time) stop the control',
         0.001, 60.0),
    Spec('kappa', 20.0, 'cart-pendulum kinetic shaping gain (> M/m)', 0.0, 1e6),
    Spec('rho', -0.1, 'cart-pendulum kinetic shaping rho (< 0 for the full law)', -1e6, 1e6),
    Spec('epsilon', -0.5, 'cart-pendulum potential shaping gain (< 0 for the full law)',
         -1e6, 1e6),
    Spec('damping', 5.0, 'dissipation gain of the full law (> 0)', 0.0, 1e6),
    Spec('rotor_gain', 0.8, 'satellite rotor law gain k (> 1 - I3/lambda2)', -1e6, 1e6),
    Spec('spin_rate', 1.0, 'satellite middle-axis spin rate the LQR is designed for (rad/s)',
         -1e3, 1e3),
]


def make_law(model, values):
    """The feedback x -> u of ``values['law']`` for ``model``; ValueError if inconsistent."""
    law = values['law']
    if law == 'off':
        return None
    if isinstance(model, CartPendulum):
        if law == 'lqr':
            return shaping.LinearQuadratic.design(model.rhs, np.zeros(4), (0, 1, 2, 3),
                                                  [1, 10, 1, 1])
        if law == 'kinetic':
            return shaping.CartPendulumShaping(model, values['kappa'])
        return shaping.CartPendulumShaping(model, values['kappa'], values['rho'],
                                           values['epsilon'], values['damping'])
    if law == 'lqr':
        spin = np.array([1, 0, 0, 0, 0, values['spin_rate'], 0, 0, 0])
        return shaping.LinearQuadratic.design(model.rhs, spin, (4, 6, 8), [1, 1, 0.01])
    rotor = shaping.SatelliteShaping(model, values['rotor_gain'],
                                     values['damping'] if law == 'full' else 0.0)
    if not rotor.gain > rotor.min_gain:
        raise ValueError(f'rotor_gain {rotor.gain} must exceed 1 - I3/lambda2 = '
                         f'{rotor.min_gain:.6g}')
    return rotor


class StabiliserNode(Node):

    def __init__(self, node_name: str = 'stabiliser', **kwargs) -> None:
        super().__init__(node_name, **kwargs)
        system = declare(self, SPECS[:1])['system']
        self._model_class = SYSTEMS[system]
        self._specs = SPECS + [
            Spec(p.name, float(p.default) if p.size is None else [float(v) for v in p.default],
                 p.description, *((p.low, p.high) if p.size is None else (None, None)))
            for p in self._model_class.parameters]
        self._values = declare(self, self._specs[1:]) | {'system': system}
        try:
            self._model, self._law = self._build(self._values)
        except ValueError as error:
            raise ParameterError(self._values['law'], str(error)) from None
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self._joints = None
        self._odom = None
        self._last_reason = None
        self._received = {}
        self._pub = self.create_publisher(Float64MultiArray, 'effort_cmd', QOS)
        self.create_subscription(JointState, 'joint_states', self._on_joints, QOS)
        if system == 'satellite':
            self.create_subscription(Odometry, 'odom', self._on_odom, QOS)
        self.create_timer(1.0 / self._values['control_rate'], self._on_control)
        self.get_logger().info(f'{system}: law {self._values["law"]}')

    def _build(self, values):
        model = self._model_class(**{p.name: values[p.name]
                                     for p in self._model_class.parameters})
        return model, make_law(model, values)

    def _on_set_parameters(self, parameters) -> SetParametersResult:
        reason = refusal(self._specs, parameters)
        if reason is None:
            values = self._values | {p.name: p.value for p in parameters}
            try:
                self._model, self._law = self._build(values)
                self._values = values
            except ValueError as error:
                reason = str(error)
        return SetParametersResult(successful=reason is None, reason=reason or '')

    def _on_joints(self, msg: JointState) -> None:
        self._joints = dict(zip(msg.name, zip(msg.position, msg.velocity)))
        self._received['joint_states'] = time.monotonic()

    def _on_odom(self, msg: Odometry) -> None:
        self._odom = msg
        self._received['odom'] = time.monotonic()

    def _measured_state(self):
        """(state, None) or (None, why the control must not act)."""
        needed = ['joint_states'] + (['odom'] if self._model_class is SatelliteRotor else [])
        now = time.monotonic()
        for topic in needed:
            if topic not in self._received:
                return None, f'no {topic} yet'
            if now - self._received[topic] > self._values['measurement_timeout']:
                return None, f'{topic} is stale ({now - self._received[topic]:.2f} s old)'
        try:
            if self._model_class is CartPendulum:
                (s, s_dot), (phi, phi_dot) = self._joints['cart'], self._joints['pendulum']
                state = np.array([s, math.remainder(phi, 2 * math.pi), s_dot, phi_dot])
            else:
                q, w = self._odom.pose.pose.orientation, self._odom.twist.twist.angular
                angle, rate = self._joints['rotor']
                state = np.array([q.w, q.x, q.y, q.z, w.x, w.y, w.z, angle, rate])
        except (KeyError, ValueError) as error:
            return None, f'joint_states lacks the joints of the plant ({error})'
        if not np.all(np.isfinite(state)):
            return None, 'non-finite measurement'
        return state, None

    def _on_control(self) -> None:
        effort = 0.0
        if self._law is not None:
            state, reason = self._measured_state()
            if reason is None:
                reason = self._law.problem(state)
            if reason is None:
                effort = shaping.saturate(self._law(state), self._values['max_effort'])
                if not math.isfinite(effort):
                    effort, reason = 0.0, 'non-finite effort'
            self._report(reason)
        self._pub.publish(Float64MultiArray(data=[float(effort)]))

    def _report(self, reason: str | None) -> None:
        """Warn at once when the reason for not acting changes, then at most 1/s."""
        kind = re.sub(r'[-+]?\d[\d.e+-]*', '#', reason) if reason is not None else None
        if kind is not None and kind != self._last_reason:
            self.get_logger().warning(f'not acting: {reason}')
        elif kind is not None:
            self.get_logger().warning(f'not acting: {reason}', throttle_duration_sec=1.0)
        self._last_reason = kind
