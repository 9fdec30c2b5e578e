"""The rolling ball (Bloch, Nonholonomic Mechanics and Control, §1.9): Chaplygin's
inhomogeneous ball on a plane (1.9.6)–(1.9.13), or on a plate turning at Ω̃ about the
vertical through the origin (1.9.14)–(1.9.19).

A ball of radius a and mass m, its centre of mass at its centre r = (x, y, a), its
principal moments J = diag(J₁, J₂, J₃) in the body frame (equal moments m k²: the
homogeneous ball), attitude P (body to space, a unit quaternion), body angular
velocity Ω, spatial ω = P Ω, 𝕁 = P J Pᵀ. It rolls without slipping on the plate: the
contact point r − a e₃ moves with the plate, ṙ + ω × (−a e₃) = Ω̃ e₃ × r, i.e.

    ẋ − a ω₂ = −Ω̃ y,   ẏ + a ω₁ = Ω̃ x.

(The text's (1.9.7), (1.9.15) write ẋ + a ω₂, ẏ − a ω₁: its ω has the opposite
orientation, which does not change the centre's motion. The centre's velocity of the
homogeneous ball turns with the plate, ṙ' = α e₃ × ṙ, α = k²Ω̃/(a² + k²), on the circles
x = A cos αt + B sin αt + C; the text's (1.9.14)–(1.9.15) integrated as written do so
too, so the −α of its (1.9.17) is a misprint, and its (1.9.18)–(1.9.19) need x‴, not x″.) Forces u₁, u₂ act at the
centre. The equations are generated from the declaration ``ROLLING_BALL``
(:mod:`nh_sim.mechanics.systems`), Hamel's equations with the constraints; the state
is (x, y, P, Ω).

Integrals without forces (:meth:`RollingBall.conserved`): the angular momentum about
the contact point, K = 𝕁ω + m a e₃ × ṙ (the reaction acts at the contact point, which
moves with the centre; on the fixed plane K = 𝕁ω + m a² n × (ω × n)), with its
vertical part e₃ᵀ𝕁ω = c (1.9.6); the energy in the plate's frame (the Jacobi integral,
the time-independent Lagrangian of the plate's frame with linear constraints),

    E_plate = ½ m |ṙ − Ω̃ e₃ × r|² + ½ (ω − Ω̃ e₃)ᵀ 𝕁 (ω − Ω̃ e₃) − ½ m Ω̃² |r|² − ½ Ω̃² e₃ᵀ𝕁e₃;

on the fixed plane that is the energy T. ``energy`` is T in the inertial frame: on a
turning plate the plate's constraint does work on it.
"""

from __future__ import annotations

import numpy as np

from nh_sim import rotations
from nh_sim.mechanics.systems import ROLLING_BALL
from nh_sim.models.attitude import AttitudeModel
from nh_sim.models.base import Outputs, PhysicalParameter
from nh_sim.models.declared import declared_parameters
from nh_sim.models.generated import rolling_ball as generated

_DECLARED = {p.name: p for p in declared_parameters(ROLLING_BALL)}


class RollingBall(AttitudeModel):
    """The Chaplygin ball; state [x, y, q_w, q_x, q_y, q_z, Omega1, Omega2, Omega3]."""

    # bench/accuracy.py: one DOP853 step a publish period is at rounding (8.9e-12 over the
    # demo's 10 s) in 3.3 ms a simulated second; RK4 at 1 ms 1.2e-11 in 11, dopri5 at
    # 1e-12 1.6e-11 in 5.6
    default_integrator = 'dop853'

    name = 'ball'
    declaration = ROLLING_BALL
    generated = generated
    parameters = (
        _DECLARED['mass'], _DECLARED['radius'],
        PhysicalParameter('inertia', tuple(_DECLARED[f'inertia{i}'].default for i in (1, 2, 3)),
                          1e-12, 1e9, '(J₁, J₂, J₃): principal moments about the centre, body '
                          'frame; equal moments m k² make the homogeneous ball (kg m^2)'),
        PhysicalParameter('plate_rate', 0.0, -1e3, 1e3,
                          'Ω̃: rate of the plate turning under the ball about the vertical '
                          'through the origin; 0 = a fixed plane (rad/s)'))
    state_names = ROLLING_BALL.state_names
    input_names = ROLLING_BALL.input_names
    joint_names = ()

    def declared_values(self):
        return [self.mass, self.radius, *self.inertia, self.plate_rate]

    def attitude(self, x) -> np.ndarray:
        """P (body to space) of the state, as a matrix: its columns rotate e₁, e₂, e₃."""
        q = rotations.normalised(tuple(float(v) for v in x[2:6]))
        return np.array([rotations.rotate(q, axis) for axis in np.eye(3)]).T

    def centre_velocity(self, x) -> np.ndarray:
        """ṙ (inertial frame) of the rolling condition."""
        omega = self.attitude(x) @ np.asarray(x[6:9], dtype=float)
        a, rate = self.radius, self.plate_rate
        return np.array([a * omega[1] - rate * x[1], -a * omega[0] + rate * x[0], 0.0])

    def conserved(self, x) -> dict[str, float]:
        """The integrals of the free ball (module docstring): K, c = e₃ᵀ𝕁ω, E_plate."""
        p = self.attitude(x)
        inertia = p @ np.diag(self.inertia) @ p.T  # 𝕁
        omega = p @ np.asarray(x[6:9], dtype=float)
        momentum = inertia @ omega
        v = self.centre_velocity(x)
        m, a, rate = self.mass, self.radius, self.plate_rate
        k = momentum + m * a * np.cross((0.0, 0.0, 1.0), v)
        relative = v - rate * np.array([-x[1], x[0], 0.0])
        turning = omega - (0.0, 0.0, rate)
        plate_energy = 0.5 * (m * relative @ relative + turning @ inertia @ turning
                              - rate * rate * (m * (x[0] * x[0] + x[1] * x[1])
                                               + inertia[2, 2]))
        return {'spin_momentum': float(momentum[2]), 'contact_momentum_x': float(k[0]),
                'contact_momentum_y': float(k[1]), 'contact_momentum_z': float(k[2]),
                'plate_frame_energy': float(plate_energy)}

    def carried_state(self, previous, x):
        """New parameters (a jump of the plate's rate) at the state x keep the position,
        the attitude and K = 𝕁ω + m a e₃ × ṙ: the plate's impulse acts at the contact
        point. With ṙ = ω × a e₃ + Ω̃ e₃ × r of rolling,
        K = (𝕁 + m a² diag(1, 1, 0)) ω − m a Ω̃ (x, y, 0), solved for the new ω."""
        k = np.array([previous.conserved(x)[f'contact_momentum_{i}'] for i in 'xyz'])
        p = self.attitude(x)
        m, a = self.mass, self.radius
        matrix = p @ np.diag(self.inertia) @ p.T + m * a * a * np.diag((1.0, 1.0, 0.0))
        omega = np.linalg.solve(matrix, k + m * a * self.plate_rate * np.array([x[0], x[1], 0.0]))
        return [*x[:6], *(p.T @ omega)]

    def outputs(self, x) -> Outputs:
        """Odometry: the centre (x, y, a), the attitude P, the body twist (Pᵀṙ, Ω)."""
        attitude = rotations.normalised(tuple(float(v) for v in x[2:6]))
        velocity = self.attitude(x).T @ self.centre_velocity(x)
        return Outputs(position=(float(x[0]), float(x[1]), self.radius), orientation=attitude,
                       linear_velocity=tuple(float(v) for v in velocity),
                       angular_velocity=tuple(float(v) for v in x[6:9]))
