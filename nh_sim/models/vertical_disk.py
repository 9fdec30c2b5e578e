"""The vertical rolling disk (Bloch, Nonholonomic Mechanics and Control, §1.4).

Configuration q = (x, y, φ, θ): the contact point, the heading of the disk and
its rotation (roll) angle. Lagrangian (1.4.1)

    L = ½ m (x'² + y'²) + ½ I θ'² + ½ J φ'²,

rolling without slipping (1.4.2): x' = R cos φ θ', y' = R sin φ θ'.
Eliminating the multipliers of the Lagrange–d'Alembert equations (1.4.3) gives
the controlled dynamics (1.4.4)–(1.4.5):

    J φ'' = u_φ,    (I + m R²) θ'' = u_θ,    x' = R cos φ θ',  y' = R sin φ θ'.

The kinematic mode is (1.4.6), q' = u1 X1 + u2 X2, with the forward speed of
the contact point v = R θ' and the heading rate ω = φ' as the inputs.
"""

from __future__ import annotations

import numpy as np

from nh_sim.discrete_mechanics import LagrangianForm
from nh_sim.models.base import Model, Outputs, PhysicalParameter, cos, planar_outputs, sin

_MASS = 1.0
_RADIUS = 0.1


class VerticalDisk(Model, LagrangianForm):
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
