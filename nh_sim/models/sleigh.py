"""The Chaplygin sleigh (Bloch, Nonholonomic Mechanics and Control, §1.7).

A rigid body on a knife edge at A = (x, y), heading θ, its centre of mass C a
distance a ahead of A on the blade. Lagrangian (1.7.4)

    L = ½ (m x'² + m y'² + (I + m a²) θ'² − 2 m a x' θ' sin θ + 2 m a y' θ' cos θ),

knife-edge constraint (1.7.5): y' cos θ − x' sin θ = 0. With the blade speed
v = x' cos θ + y' sin θ (1.7.7) and ω = θ' the free motion is (1.7.3):
v' = a ω², ω' = −m a v ω / (I + m a²).

Efforts: a force F along the blade at A and a torque τ about the vertical.
Their generalised forces in (x, y, θ) are F (cos θ, sin θ, 0) and (0, 0, τ);
the Lagrange–d'Alembert equations (1.7.6) with these forces reduce, as in
(1.7.8)–(1.7.9), to

    m (v' − a ω²) = F,    (I + m a²) ω' + m a v ω = τ,

so that dE/dt = F v + τ ω. (Re-derived from (1.7.4)–(1.7.5) with sympy in
test/test_sleigh.py.)
"""

from __future__ import annotations

import numpy as np

from nh_sim.discrete_mechanics import LagrangianForm
from nh_sim.models.base import Model, Outputs, PhysicalParameter, cos, planar_outputs, sin


class ChaplyginSleigh(Model, LagrangianForm):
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
