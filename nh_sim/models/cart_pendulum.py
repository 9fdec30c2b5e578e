"""The inverted pendulum on a cart (Bloch, Nonholonomic Mechanics and Control, §1.9).

Cart position s, pendulum angle φ from the upright. With α = m l², β = m l,
γ = M + m and D = −m g l the Lagrangian (1.9.23) is

    L = ½ (α φ'² + 2 β cos φ s' φ' + γ s'²) + D cos φ,

and with the force u on the cart the equations of motion (below (1.9.23)) are

    γ s'' + β cos φ φ'' − β sin φ φ'² = u,    β cos φ s'' + α φ'' + D sin φ = 0.

The energy ½(α φ'² + 2β cos φ s'φ' + γ s'²) − D cos φ changes at the rate u s'.
Linearised at the upright (φ = 0, D < 0) the pendulum has the eigenvalues
±√(−D γ / (α γ − β²)) = ±√(g (M + m) / (M l)) and a double zero of the cart.
"""

from __future__ import annotations

import numpy as np

from nh_sim.models.base import Model, Outputs, PhysicalParameter, cos, sin


class CartPendulum(Model):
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
