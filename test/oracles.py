"""The hand-written equations of the declared systems, kept as oracles.

These are the model classes as they were before the equations were generated
from declarations (nh_sim/mechanics/systems.py); test/test_declared.py checks the
generated equations against them. Not used by the package.
"""

from __future__ import annotations

import math

import numpy as np

from nh_sim import rotations
from nh_sim.discrete_mechanics import LagrangianForm
from nh_sim.mechanics.systems import KNIFE_EDGE
from nh_sim.models.base import (AttitudeState, Model, Outputs, PhysicalParameter, cos,
                                planar_outputs, sin)
from nh_sim.models.base import cos as cosine
from nh_sim.models.base import sin as sine
from nh_sim.models.declared import declared_parameters
from nh_sim.models.rattleback import ParaboloidRattleback, Rattleback

MIN_JOINT_ARM_FRACTION = 0.05
FALL_TILT = math.pi / 2 - 0.02



_MASS = 1.0
_RADIUS = 0.1



class HandVerticalDisk(Model, LagrangianForm):
    """Vertical rolling disk; defaults are a uniform disk of 1 kg and 0.1 m radius."""

    name = 'disk'
    batchable = True
    parameters = (
        PhysicalParameter('mass', _MASS, 1e-6, 1e6, 'm: mass of the disk (kg)'),
        PhysicalParameter('radius', _RADIUS, 1e-6, 1e3, 'R: radius of the disk (m)'),
        PhysicalParameter('inertia_axle', 0.5 * _MASS * _RADIUS**2, 1e-12, 1e9,
                          'I: moment of inertia about the axle, normal to the disk (kg m^2)'),
        PhysicalParameter('inertia_diameter', 0.25 * _MASS * _RADIUS**2, 1e-12, 1e9,
                          'J: moment of inertia about a diameter (kg m^2)'),
    )
    state_names = ('x', 'y', 'phi', 'theta', 'phi_dot', 'theta_dot')
    input_names = ('steer', 'wheel')
    joint_names = ('steer', 'wheel')
    twist_fields = ('linear.x', 'angular.z')
    modes = ('kinematic', 'dynamic')

    def rates(self, x, u):
        """(1.4.4)–(1.4.5) with u = (u_φ, u_θ)."""
        _, _, phi, _, phi_dot, theta_dot = x
        u_phi, u_theta = u
        rolling_speed = self.radius * theta_dot
        return (rolling_speed * cos(phi), rolling_speed * sin(phi), phi_dot, theta_dot,
                u_phi / self.inertia_diameter,
                u_theta / (self.inertia_axle + self.mass * self.radius**2))

    def kinematic_rates(self, x, v):
        """(1.4.6) with u1 = θ' = v/R and u2 = φ' = ω; the velocities stay constant.

        Works on a batch too: x of shape (6, N), v of shape (2, N)."""
        phi = x[2]
        speed, turn_rate = v
        still = 0.0 * speed
        return (speed * cos(phi), speed * sin(phi), turn_rate + still, speed / self.radius,
                still, still)

    def kinematic_state(self, x, v):
        speed, turn_rate = v
        state = np.array(x, dtype=float)
        state[4] = turn_rate
        state[5] = speed / self.radius
        return state

    def energy(self, x):
        """The kinetic energy (1.4.1) on the constraint: ½((I + mR²) θ'² + J φ'²)."""
        phi_dot, theta_dot = x[4], x[5]
        return 0.5 * ((self.inertia_axle + self.mass * self.radius**2) * theta_dot**2
                      + self.inertia_diameter * phi_dot**2)

    def outputs(self, x) -> Outputs:
        px, py, phi, theta, phi_dot, theta_dot = x
        return planar_outputs(px, py, phi, self.radius * theta_dot, 0.0, phi_dot,
                              joint_positions=(phi, theta),
                              joint_velocities=(phi_dot, theta_dot))

    # --- LagrangianForm: q = (x, y, φ, θ), (1.4.1)–(1.4.3) -------------------------

    def configuration(self, x):
        px, py, phi, theta, phi_dot, theta_dot = x
        rolling = self.radius * theta_dot
        return (np.array([px, py, phi, theta]),
                np.array([rolling * np.cos(phi), rolling * np.sin(phi), phi_dot, theta_dot]))

    def state_from(self, q, q_dot):
        return np.array([q[0], q[1], q[2], q[3], q_dot[2], q_dot[3]])

    def mass_matrix(self, q):
        return np.diag([self.mass, self.mass, self.inertia_diameter, self.inertia_axle])

    def velocity_force(self, q, q_dot):
        return np.zeros(4)

    def constraint_matrix(self, q):
        phi = q[2]
        return np.array([[1.0, 0.0, 0.0, -self.radius * np.cos(phi)],
                         [0.0, 1.0, 0.0, -self.radius * np.sin(phi)]])

    def generalised_forces(self, q, u):
        return np.array([0.0, 0.0, u[0], u[1]])


class HandChaplyginSleigh(Model, LagrangianForm):
    """Chaplygin sleigh; state [x, y, theta, v, omega] of the blade point A."""

    name = 'sleigh'
    batchable = True
    parameters = (
        PhysicalParameter('mass', 1.0, 1e-6, 1e6, 'm: mass of the sleigh (kg)'),
        PhysicalParameter('inertia', 0.1, 1e-9, 1e9,
                          'I: moment of inertia about the centre of mass (kg m^2)'),
        PhysicalParameter('blade_offset', 0.3, -1e3, 1e3,
                          'a: distance from the blade A to the centre of mass C along '
                          'the blade (m); a < 0 puts C behind the blade'),
    )
    state_names = ('x', 'y', 'theta', 'v', 'omega')
    input_names = ('blade_force', 'yaw_torque')
    joint_names = ()
    twist_fields = ('linear.x', 'angular.z')
    modes = ('dynamic', 'kinematic')

    @property
    def inertia_about_blade(self) -> float:
        """I + m a²: the moment of inertia about the blade point A (kg m²)."""
        return self.inertia + self.mass * self.blade_offset**2

    @property
    def k(self) -> float:
        """k = m a / (I + m a²) of (1.7.3) (1/m)."""
        return self.mass * self.blade_offset / self.inertia_about_blade

    def rates(self, x, u):
        _, _, theta, v, omega = x
        force, torque = u
        a = self.blade_offset
        return (v * cos(theta), v * sin(theta), omega, a * omega**2 + force / self.mass,
                (torque - self.mass * a * v * omega) / self.inertia_about_blade)

    def kinematic_rates(self, x, v):
        """Unicycle kinematics of the blade point: x' = v cos θ, y' = v sin θ, θ' = ω."""
        theta = x[2]
        speed, turn_rate = v
        still = 0.0 * speed  # batch-safe zeros
        return (speed * cos(theta), speed * sin(theta), turn_rate + still, still, still)

    def kinematic_state(self, x, v):
        state = np.array(x, dtype=float)
        state[3:5] = v
        return state

    def energy(self, x):
        """½ (m v² + (I + m a²) ω²): the kinetic energy (1.7.4) on the constraint."""
        v, omega = x[3], x[4]
        return 0.5 * (self.mass * v**2 + self.inertia_about_blade * omega**2)

    def outputs(self, x) -> Outputs:
        px, py, theta, v, omega = x
        return planar_outputs(px, py, theta, v, 0.0, omega)

    # --- LagrangianForm: q = (x, y, θ), (1.7.4)–(1.7.5) -----------------------------

    def configuration(self, x):
        px, py, theta, v, omega = x
        return np.array([px, py, theta]), np.array([v * np.cos(theta), v * np.sin(theta), omega])

    def state_from(self, q, q_dot):
        theta = q[2]
        return np.array([q[0], q[1], theta, q_dot[0] * np.cos(theta) + q_dot[1] * np.sin(theta),
                         q_dot[2]])

    def mass_matrix(self, q):
        m, ma = self.mass, self.mass * self.blade_offset
        sin, cos = np.sin(q[2]), np.cos(q[2])
        return np.array([[m, 0.0, -ma * sin], [0.0, m, ma * cos],
                         [-ma * sin, ma * cos, self.inertia_about_blade]])

    def velocity_force(self, q, q_dot):
        """½ q'ᵀ ∂M/∂θ q' = −m a θ' (x' cos θ + y' sin θ) in the θ slot."""
        theta = q[2]
        along = q_dot[0] * np.cos(theta) + q_dot[1] * np.sin(theta)
        return np.array([0.0, 0.0, -self.mass * self.blade_offset * q_dot[2] * along])

    def constraint_matrix(self, q):
        return np.array([[-np.sin(q[2]), np.cos(q[2]), 0.0]])

    def generalised_forces(self, q, u):
        force, torque = u
        return np.array([force * np.cos(q[2]), force * np.sin(q[2]), torque])


class HandCartPendulum(Model):
    """Pendulum on a cart; state [s, phi, s_dot, phi_dot], φ = 0 upright."""

    name = 'cart_pendulum'
    parameters = (
        PhysicalParameter('cart_mass', 1.0, 1e-6, 1e6, 'M: mass of the cart (kg)'),
        PhysicalParameter('pendulum_mass', 0.1, 1e-6, 1e6,
                          'm: mass of the pendulum bob (kg)'),
        PhysicalParameter('length', 0.5, 1e-6, 1e3, 'l: length of the pendulum (m)'),
        PhysicalParameter('gravity', 9.81, 0.0, 1e3, 'g: gravitational acceleration (m/s^2)'),
    )
    state_names = ('s', 'phi', 's_dot', 'phi_dot')
    input_names = ('cart',)
    joint_names = ('cart', 'pendulum')

    @property
    def constants(self) -> tuple[float, float, float, float]:
        """(α, β, γ, D) of (1.9.23)."""
        m, l = self.pendulum_mass, self.length
        return m * l**2, m * l, self.cart_mass + m, -m * self.gravity * l

    def rates(self, x, u):
        _, phi, s_dot, phi_dot = x
        alpha, beta, gamma, d = self.constants
        c, s = cos(phi), sin(phi)
        b_s = u[0] + beta * s * phi_dot**2
        b_phi = -d * s
        det = alpha * gamma - beta**2 * c**2
        s_ddot = (alpha * b_s - beta * c * b_phi) / det
        phi_ddot = (gamma * b_phi - beta * c * b_s) / det
        return s_dot, phi_dot, s_ddot, phi_ddot

    def energy(self, x):
        _, phi, s_dot, phi_dot = x
        alpha, beta, gamma, d = self.constants
        return 0.5 * (alpha * phi_dot**2 + 2 * beta * np.cos(phi) * s_dot * phi_dot
                      + gamma * s_dot**2) - d * np.cos(phi)

    def outputs(self, x) -> Outputs:
        """Odometry of the cart (along x); joints: the cart (prismatic) and the pendulum."""
        s, phi, s_dot, phi_dot = x
        return Outputs(position=(float(s), 0.0, 0.0), orientation=(1.0, 0.0, 0.0, 0.0),
                       linear_velocity=(float(s_dot), 0.0, 0.0),
                       angular_velocity=(0.0, 0.0, 0.0),
                       joint_positions=(float(s), float(phi)),
                       joint_velocities=(float(s_dot), float(phi_dot)))


class HandRollerRacer(Model):
    """Roller racer; state [x, y, theta, phi, v, phi_dot] of body 1 and the handlebar."""

    name = 'roller_racer'
    parameters = (
        PhysicalParameter('mass', 1.0, 1e-6, 1e6, 'm: mass of body 1 (kg)'),
        PhysicalParameter('inertia_body1', 0.1, 1e-9, 1e9,
                          'I1: moment of inertia of body 1 about its centre of mass (kg m^2)'),
        PhysicalParameter('inertia_body2', 0.05, 1e-9, 1e9,
                          'I2: moment of inertia of body 2 about its centre of mass (kg m^2)'),
        PhysicalParameter('d1', 0.5, 1e-6, 1e3,
                          'd1: from the centre of mass of body 1 to the joint (m)'),
        PhysicalParameter('d2', 0.2, 1e-6, 1e3,
                          'd2: from the joint to the centre of mass of body 2 (m)'),
        PhysicalParameter('phi_limit', 1.2, 0.01, math.pi - 0.01,
                          'handlebar joint limit |phi| (rad)'),
        PhysicalParameter('wheel_damping', 0.0, 0.0, 1e6,
                          'b: viscous drag of each wheel pair on its rolling speed (N s/m)'),
        PhysicalParameter('gait_amplitude', 0.5, 0.0, math.pi,
                          'A: handlebar gait amplitude in shape mode (rad)'),
        PhysicalParameter('gait_frequency', 2.0, 0.0, 1e3,
                          'Omega: handlebar gait frequency in shape mode (rad/s)'),
        PhysicalParameter('gait_offset', 0.0, -math.pi, math.pi,
                          'phi0: handlebar gait offset in shape mode (rad)'),
    )
    state_names = ('x', 'y', 'theta', 'phi', 'v', 'phi_dot')
    input_names = ('handlebar',)
    joint_names = ('handlebar',)
    modes = ('dynamic', 'shape')

    @classmethod
    def consistency_problem(cls, values):
        d1, d2, limit = values['d1'], values['d2'], values['phi_limit']
        arm = d1 * math.cos(limit) + d2
        if arm < MIN_JOINT_ARM_FRACTION * (d1 + d2):
            jack_knife = math.acos(-d2 / d1)
            return (f'phi_limit {limit} reaches too close to the jack-knife angle '
                    f'{jack_knife:.4f} rad of d1 = {d1}, d2 = {d2} (c = d1 cos phi + d2 '
                    f'must stay >= {MIN_JOINT_ARM_FRACTION} (d1 + d2))')
        if values['gait_amplitude'] + abs(values['gait_offset']) > limit:
            return f"gait_amplitude {values['gait_amplitude']} + |gait_offset| exceeds phi_limit"
        return None

    # --- the reduced equations ----------------------------------------------

    def _kinematics(self, phi, v, phi_dot):
        """c, θ', body 2's rolling speed v2 and its coefficients (g_v, g_φ)."""
        d1, d2 = self.d1, self.d2
        sin, cos = sine(phi), cosine(phi)
        c = d1 * cos + d2
        g_v = cos + d1 * sin**2 / c
        g_phi = -d1 * d2 * sin / c
        return c, (v * sin - d2 * phi_dot) / c, g_v * v + g_phi * phi_dot, g_v, g_phi

    def _terms(self, phi, v, phi_dot):
        """c, θ', the mass matrix entries, Γ and the drag forces at (φ, v, φ')."""
        d1, d2, i1, i2 = self.d1, self.d2, self.inertia_body1, self.inertia_body2
        sin, cos = sine(phi), cosine(phi)
        c, theta_dot, v2, g_v, g_phi = self._kinematics(phi, v, phi_dot)
        coupling = i2 * d1 * cos - i1 * d2
        m11 = self.mass * c**2 + (i1 + i2) * sin**2
        m12 = coupling * sin
        m22 = i1 * d2**2 + i2 * d1**2 * cos**2
        gamma = ((d1 + d2 * cos) * v - d1 * d2 * sin * phi_dot) * phi_dot / c
        drag_v = -self.wheel_damping * (v + g_v * v2)
        drag_phi = -self.wheel_damping * g_phi * v2
        return c, theta_dot, coupling, m11, m12, m22, gamma, drag_v, drag_phi

    def rates(self, x, u):
        _, _, theta, phi, v, phi_dot = x
        c, theta_dot, coupling, m11, m12, m22, gamma, drag_v, drag_phi = \
            self._terms(phi, v, phi_dot)
        sin = sine(phi)
        b1 = -(self.inertia_body1 + self.inertia_body2) * sin * gamma + c**2 * drag_v
        b2 = c**2 * (u[0] + drag_phi) - coupling * gamma
        det = m11 * m22 - m12**2
        v_dot = (m22 * b1 - m12 * b2) / det
        phi_ddot = (m11 * b2 - m12 * b1) / det
        return v * cosine(theta), v * sine(theta), theta_dot, phi_dot, v_dot, phi_ddot

    # --- shape mode: the handlebar follows the gait ----------------------------

    def gait(self, t):
        """φ, φ', φ'' of the gait φ0 + A sin(Ω t)."""
        a, w = self.gait_amplitude, self.gait_frequency
        return (self.gait_offset + a * sine(w * t), a * w * cosine(w * t),
                -a * w**2 * sine(w * t))

    def shape_rhs(self, t, x):
        return np.array(self.shape_rates(t, x))

    def shape_rates(self, t, x):
        """Body 1 driven by the prescribed handlebar motion: row 1 of the equations."""
        theta, v = x[2], x[4]
        phi, phi_dot, phi_ddot = self.gait(t)
        c, theta_dot, _, m11, m12, _, gamma, drag_v, _ = self._terms(phi, v, phi_dot)
        b1 = -(self.inertia_body1 + self.inertia_body2) * sine(phi) * gamma + c**2 * drag_v
        v_dot = (b1 - m12 * phi_ddot) / m11
        return v * cosine(theta), v * sine(theta), theta_dot, phi_dot, v_dot, phi_ddot

    def gait_torque(self, t, x):
        """The handlebar torque u the gait takes at time t: row 2 solved for u."""
        phi, phi_dot, phi_ddot = self.gait(t)
        v = x[4]
        c, _, coupling, m11, m12, m22, gamma, drag_v, drag_phi = self._terms(phi, v, phi_dot)
        v_dot = self.shape_rates(t, x)[4]
        return (m12 * v_dot + m22 * phi_ddot + coupling * gamma) / c**2 - drag_phi

    # --- the Model hooks -----------------------------------------------------

    def rate_field(self, mode):
        if mode == 'shape':
            return lambda t, x, u: self.shape_rates(t, x)
        return super().rate_field(mode)

    def constrain(self, mode, t, x, command):
        """Shape mode: impose the gait. Dynamic: the joint stop at ±phi_limit."""
        if mode == 'shape':
            state = np.array(x, dtype=float)
            state[3], state[5], _ = self.gait(t)
            return state
        phi, v, phi_dot = x[3], x[4], x[5]
        if abs(phi) <= self.phi_limit:
            return x
        state = np.array(x, dtype=float)
        side = math.copysign(1.0, phi)
        state[3] = side * self.phi_limit
        if phi_dot * side > 0:  # still moving into the stop: plastic impact
            _, _, _, m11, m12, _, _, _, _ = self._terms(state[3], v, phi_dot)
            state[4] = v + m12 / m11 * phi_dot
            state[5] = 0.0
        return state

    def applied_efforts(self, mode, t, x, command):
        if mode == 'shape':
            return (float(self.gait_torque(t, x)),)
        return super().applied_efforts(mode, t, x, command)

    def energy(self, x):
        """½ m v² + ½ I1 θ'² + ½ I2 (θ' + φ')²."""
        phi, v, phi_dot = x[3], x[4], x[5]
        theta_dot = self._kinematics(phi, v, phi_dot)[1]
        return 0.5 * (self.mass * v**2 + self.inertia_body1 * theta_dot**2
                      + self.inertia_body2 * (theta_dot + phi_dot)**2)

    def dissipation(self, x):
        """Power lost to wheel drag, b (v² + v2²) (W)."""
        v, v2 = x[4], self._kinematics(x[3], x[4], x[5])[2]
        return self.wheel_damping * (v**2 + v2**2)

    def outputs(self, x) -> Outputs:
        px, py, theta, phi, v, phi_dot = x
        theta_dot = self._kinematics(phi, v, phi_dot)[1]
        return planar_outputs(px, py, theta, v, 0.0, theta_dot,
                              joint_positions=(phi,), joint_velocities=(phi_dot,))


class HandUnicycleRotor(Model):
    """Unicycle with rotor; defaults: a uniform 1 kg wheel of 0.3 m radius."""

    name = 'unicycle_rotor'
    parameters = (
        PhysicalParameter('mass', 1.0, 1e-6, 1e6, 'm: mass of the wheel (kg)'),
        PhysicalParameter('radius', 0.3, 1e-6, 1e3, 'R: radius of the wheel (m)'),
        PhysicalParameter('inertia_axle', 0.045, 1e-12, 1e9,
                          'I: moment of inertia of the wheel about its axle (kg m^2)'),
        PhysicalParameter('inertia_diameter', 0.0225, 1e-12, 1e9,
                          'J: moment of inertia of the wheel about a diameter (kg m^2)'),
        PhysicalParameter('rotor_inertia', 0.01, 1e-12, 1e9,
                          'C: moment of inertia of the rotor about the tilt axis (kg m^2)'),
        PhysicalParameter('gravity', 9.81, 0.0, 1e3, 'g: gravitational acceleration (m/s^2)'),
    )
    state_names = ('theta', 'chi', 'psi', 'phi', 'x', 'y',
                   'theta_dot', 'chi_dot', 'psi_dot', 'phi_dot')
    input_names = ('wheel', 'rotor')
    joint_names = ('wheel', 'rotor', 'tilt')

    @property
    def critical_wheel_rate(self) -> float:
        """Ω above which vertical rolling is stable without control (rad/s)."""
        m, r, i, j, g = self.mass, self.radius, self.inertia_axle, self.inertia_diameter, \
            self.gravity
        return math.sqrt(j * m * g * r / (i * (i + m * r**2)))

    def rates(self, x, u):
        theta, _, _, phi, _, _, theta_dot, chi_dot, psi_dot, phi_dot = x
        u_psi, u_chi = u
        m, r, i, j, rotor, g = (self.mass, self.radius, self.inertia_axle,
                                self.inertia_diameter, self.rotor_inertia, self.gravity)
        s, c = sin(theta), cos(theta)
        roll_inertia = i + m * r**2
        omega3 = phi_dot * s - psi_dot  # ψ' > 0 rolls forwards: the text's spin is −ψ
        omega3_dot = (-u_psi - m * r**2 * phi_dot * theta_dot * c) / roll_inertia
        phi_ddot = (2 * j * phi_dot * theta_dot * s - i * theta_dot * omega3
                    + u_psi * s / c) / (j * c)
        psi_ddot = phi_ddot * s + phi_dot * theta_dot * c - omega3_dot
        theta_ddot = (-u_chi - j * phi_dot**2 * s * c + roll_inertia * omega3 * phi_dot * c
                      + m * g * r * s) / (j + m * r**2)
        chi_ddot = u_chi / rotor - theta_ddot
        return (theta_dot, chi_dot, psi_dot, phi_dot,
                r * psi_dot * cos(phi), r * psi_dot * sin(phi),
                theta_ddot, chi_ddot, psi_ddot, phi_ddot)

    def energy(self, x):
        """Kinetic energy on the constraints plus m g R cos θ."""
        theta, theta_dot, chi_dot, psi_dot, phi_dot = x[0], x[6], x[7], x[8], x[9]
        m, r = self.mass, self.radius
        omega3 = phi_dot * np.sin(theta) - psi_dot
        return 0.5 * ((self.inertia_diameter + m * r**2) * theta_dot**2
                      + self.inertia_diameter * phi_dot**2 * np.cos(theta)**2
                      + (self.inertia_axle + m * r**2) * omega3**2
                      + self.rotor_inertia * (theta_dot + chi_dot)**2) \
            + m * self.gravity * r * np.cos(theta)

    def fault(self, x):
        if abs(x[0]) >= FALL_TILT:
            return f'fell over: tilt {x[0]:.3f} rad (|tilt| >= {FALL_TILT:.3f})'
        return None

    def outputs(self, x) -> Outputs:
        """Pose of the contact point: heading φ about z, then tilt θ about the heading
        axis; body twist in that tilted frame: forward speed −R ψ', rates (θ', φ' sin θ,
        φ' cos θ)."""
        theta, chi, psi, phi, px, py, theta_dot, chi_dot, psi_dot, phi_dot = x
        cz, sz, cx, sx = math.cos(phi / 2), math.sin(phi / 2), math.cos(theta / 2), \
            math.sin(theta / 2)
        return Outputs(
            position=(float(px), float(py), 0.0),
            orientation=(cz * cx, cz * sx, sz * sx, sz * cx),
            linear_velocity=(float(-self.radius * psi_dot), 0.0, 0.0),
            angular_velocity=(float(theta_dot), float(phi_dot * math.sin(theta)),
                              float(phi_dot * math.cos(theta))),
            joint_positions=(float(psi), float(chi), float(theta)),
            joint_velocities=(float(psi_dot), float(chi_dot), float(theta_dot)),
        )


class HandVakonomicKnifeEdge(Model):
    """The vakonomic knife edge as it was written by hand (nh_sim/models/knife_edge.py
    before its equations were generated); state [x, y, phi, x_dot, y_dot, phi_dot, lambda].
    Its rates are those of the module docstring of nh_sim.models.knife_edge."""

    name = 'knife_edge_vakonomic'
    principle = 'vakonomic'
    parameters = declared_parameters(KNIFE_EDGE)
    state_names = ('x', 'y', 'phi', 'x_dot', 'y_dot', 'phi_dot', 'lambda')
    input_names = KNIFE_EDGE.input_names

    def rates(self, x, u):
        """The vakonomic equations of the module docstring, on floats."""
        _, _, phi, x_dot, y_dot, phi_dot, lam = x
        force, torque = u
        m = self.mass
        c, s = math.cos(phi), math.sin(phi)
        g_slope = self.gravity * math.sin(self.slope)
        along = x_dot * c + y_dot * s
        lam_dot = -m * (phi_dot * along + g_slope * s)
        return (x_dot, y_dot, phi_dot,
                g_slope + (force * c + lam_dot * s + lam * phi_dot * c) / m,
                (force * s - lam_dot * c + lam * phi_dot * s) / m,
                (torque - lam * along) / self.inertia,
                lam_dot)

    def energy(self, x):
        """½ m (x'² + y'²) + ½ J φ'² − m g x sin α, conserved by L_C."""
        return (0.5 * self.mass * (x[3]**2 + x[4]**2) + 0.5 * self.inertia * x[5]**2
                - self.mass * self.gravity * x[0] * math.sin(self.slope))


class HandSatelliteRotor(AttitudeState, Model):
    """Rigid body with a rotor on its third axis (the hand-written satellite, §1.9:
    (1.9.24)–(1.9.25), the quaternion renormalised after every step)."""

    name = 'satellite'
    parameters = (
        PhysicalParameter('inertia', (3.0, 2.0, 1.0), 1e-9, 1e9,
                          '(I1, I2, I3): principal moments of the carrier, I1 > I2 > I3 '
                          '(kg m^2)'),
        PhysicalParameter('rotor_inertia', (0.1, 0.2), 0.0, 1e9,
                          '(J1 = J2, J3): rotor moments about a transverse axis and its '
                          'spin axis, axis 3 (kg m^2)'),
    )
    state_names = ('q_w', 'q_x', 'q_y', 'q_z', 'omega_1', 'omega_2', 'omega_3',
                   'rotor_angle', 'rotor_rate')
    input_names = ('rotor',)
    joint_names = ('rotor',)

    @classmethod
    def consistency_problem(cls, values):
        i1, i2, i3 = values['inertia']
        if not i1 > i2 > i3:
            return f'inertia needs I1 > I2 > I3, got {list(values["inertia"])}'
        if not values['rotor_inertia'][1] > 0:
            return 'rotor_inertia needs J3 > 0'
        return None

    @property
    def inertia_3(self) -> float:
        return self.inertia[2]

    @property
    def rotor_inertia_3(self) -> float:
        return self.rotor_inertia[1]

    @property
    def lambdas(self) -> tuple[float, float, float]:
        """(λ1, λ2, λ3) = (I1 + J1, I2 + J2, I3 + J3)."""
        (i1, i2, i3), (j12, j3) = self.inertia, self.rotor_inertia
        return i1 + j12, i2 + j12, i3 + j3

    def default_state(self):
        return np.array([1.0, 0, 0, 0, 0, 0, 0, 0, 0])

    def momenta(self, x):
        """(Π1, Π2, Π3, l3) of the state."""
        l1, l2, l3 = self.lambdas
        w1, w2, w3, rate = x[4], x[5], x[6], x[8]
        j3 = self.rotor_inertia_3
        return l1 * w1, l2 * w2, l3 * w3 + j3 * rate, j3 * (w3 + rate)

    def rates(self, x, u):
        qw, qx, qy, qz, w1, w2, w3, _, rate = x
        l1, l2, _ = self.lambdas
        pi3 = self.momenta(x)[2]
        w1_dot = (l2 * w2 * w3 - pi3 * w2) / l1
        w2_dot = (-l1 * w1 * w3 + pi3 * w1) / l2
        w3_dot = ((l1 - l2) * w1 * w2 - u[0]) / self.inertia_3
        return (0.5 * (-qx * w1 - qy * w2 - qz * w3),
                0.5 * (qw * w1 + qy * w3 - qz * w2),
                0.5 * (qw * w2 + qz * w1 - qx * w3),
                0.5 * (qw * w3 + qx * w2 - qy * w1),
                w1_dot, w2_dot, w3_dot, rate, u[0] / self.rotor_inertia_3 - w3_dot)

    def energy(self, x):
        l1, l2, _ = self.lambdas
        w1, w2, w3, rate = x[4], x[5], x[6], x[8]
        return 0.5 * (l1 * w1**2 + l2 * w2**2 + self.inertia_3 * w3**2
                      + self.rotor_inertia_3 * (w3 + rate)**2)

    def outputs(self, x) -> Outputs:
        """Odometry: attitude quaternion and the carrier's body rates; joint: the rotor."""
        return Outputs(position=(0.0, 0.0, 0.0), orientation=tuple(float(v) for v in x[:4]),
                       linear_velocity=(0.0, 0.0, 0.0),
                       angular_velocity=(float(x[4]), float(x[5]), float(x[6])),
                       joint_positions=(float(x[7]),), joint_velocities=(float(x[8]),))


def _cross(a, b):
    return np.array((a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]))


class HandRattleback(AttitudeState, Model):
    """The rattleback on an ellipsoid as it was written by hand (§1.12): the balance of
    angular momentum about the contact point (Kane and Levinson 1982),

        [I + m(|r|² 𝟙 − r rᵀ)] ω' = −ω × Iω + m r × (r' × ω + ω × (r × ω) + g γ),

    r' = (∂r/∂γ)(γ × ω), γ the vertical in the body frame, (x', y') the horizontal part
    of q (r × ω) q*."""

    name = 'rattleback'
    parameters = Rattleback.parameters
    state_names = Rattleback.state_names
    inertia_matrix = Rattleback.inertia_matrix
    vertical = staticmethod(Rattleback.vertical)

    def contact(self, gamma):
        """(r, ∂r/∂γ): r = (0, 0, h) − G γ/√(γᵀ G γ), G = diag(a², b², c²)."""
        g = np.array(self.semi_axes) ** 2
        g_gamma = g * gamma
        s = math.sqrt(gamma @ g_gamma)
        r = -g_gamma / s
        r[2] += self.com_offset
        return r, -np.diag(g) / s + np.outer(g_gamma, g_gamma) / s**3

    def angular_acceleration(self, x) -> np.ndarray:
        omega = np.asarray(x[4:7], dtype=float)
        gamma = self.vertical(x[:4])
        r, dr = self.contact(gamma)
        r_dot = dr @ _cross(gamma, omega)
        inertia, m = self.inertia_matrix, self.mass
        matrix = inertia + m * ((r @ r) * np.eye(3) - np.outer(r, r))
        force = _cross(r_dot, omega) + _cross(omega, _cross(r, omega)) + self.gravity * gamma
        return np.linalg.solve(matrix, -_cross(omega, inertia @ omega) + m * _cross(r, force))

    def centre_velocity(self, x) -> np.ndarray:
        r, _ = self.contact(self.vertical(x[:4]))
        return _cross(r, np.asarray(x[4:7], dtype=float))

    def rates(self, x, u):
        qw, qx, qy, qz, w1, w2, w3 = (float(v) for v in x[:7])
        rotation = np.array([rotations.rotate((qw, qx, qy, qz), axis) for axis in np.eye(3)]).T
        velocity = rotation @ self.centre_velocity(x)
        w_dot = self.angular_acceleration(x)
        return (0.5 * (-qx * w1 - qy * w2 - qz * w3),
                0.5 * (qw * w1 + qy * w3 - qz * w2),
                0.5 * (qw * w2 + qz * w1 - qx * w3),
                0.5 * (qw * w3 + qx * w2 - qy * w1),
                float(w_dot[0]), float(w_dot[1]), float(w_dot[2]),
                float(velocity[0]), float(velocity[1]))

    def height(self, x) -> float:
        gamma = self.vertical(x[:4])
        return float(-gamma @ self.contact(gamma)[0])

    def energy(self, x) -> float:
        omega = np.asarray(x[4:7], dtype=float)
        v = self.centre_velocity(x)
        return float(0.5 * omega @ self.inertia_matrix @ omega + 0.5 * self.mass * v @ v
                     + self.mass * self.gravity * self.height(x))


class HandParaboloidRattleback(HandRattleback):
    """The rattleback on the paraboloid z = −d + ½(κ1 x² + κ2 y²), by hand."""

    name = 'rattleback_paraboloid'
    parameters = ParaboloidRattleback.parameters

    def contact(self, gamma):
        """(r, ∂r/∂γ) at the point where the outward normal (κ1 x, κ2 y, −1) is along −γ."""
        k1, k2 = self.curvatures
        g1, g2, g3 = gamma
        x, y = -g1 / (k1 * g3), -g2 / (k2 * g3)
        dx = np.array((-1.0 / (k1 * g3), 0.0, g1 / (k1 * g3 * g3)))
        dy = np.array((0.0, -1.0 / (k2 * g3), g2 / (k2 * g3 * g3)))
        r = np.array((x, y, -self.vertex_depth + 0.5 * (k1 * x * x + k2 * y * y)))
        return r, np.array((dx, dy, k1 * x * dx + k2 * y * dy))
