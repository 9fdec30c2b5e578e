"""Balancing the Whipple bicycle by steering: an LQR law scheduled on the forward speed.

About upright straight running at speed v the bicycle is (Meijaard et al. 2007, (3.9))
M q'' + v C1 q' + (g K0 + v² K2) q = f, q = (roll φ, steer δ), f = (Tφ, Tδ); its matrices
are generated from the four-body declaration (:mod:`nh_sim.models.bicycle_linear`). With
the steer torque alone, x = (φ, δ, φ', δ') and x' = A(v) x + b(v) Tδ, the law is

    Tδ = −k(v) x,   k(v) = r⁻¹ bᵀ P(v),

P(v) the stabilising solution of the continuous algebraic Riccati equation with the
weights Q = diag(``state_weight``), r = ``effort_weight``, designed on a grid of speeds
(``SPEEDS``) and interpolated linearly at the measured speed v = rR θR'. Outside the
grid the law does not act (at walking pace and below, the bicycle needs more than a
steer torque that small roll-and-steer models describe).

**A commanded heading** ψ_ref (``heading``, the paper's yaw: positive turning right) is
followed by a cascade: the heading error gives a yaw rate r = HEADING_GAIN ·
(ψ_ref − ψ) (wrapped to ±π), at most MAX_YAW_RATE and MAX_LATERAL/v; the steady turn
at that rate is, from the kinematics of the front contact and the first row of (3.9)
at rest (q'' = q' = 0, the lean torque 0),

    δ_r = r w / (v cos λ),   φ_r = −K₁₂ δ_r / K₁₁,   T_r = K₂₁ φ_r + K₂₂ δ_r,

K = g K0 + v² K2 (the turn leans into the curve, the rider's centrifugal and gravity
moments balanced), and the law steers to it: Tδ = T_r − k(v) (x − (φ_r, δ_r, 0, 0)).
The balance loop is fast (its slowest closed-loop pole at −1.4 /s or faster on the
grid) and the heading loop slow (HEADING_GAIN), so the turn is the balance loop's
set-point. Without a heading (None) the law is the balance alone.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from scipy.linalg import solve_continuous_are

from nh_sim.models.bicycle import WhippleBicycle
from nh_sim.models.bicycle_linear import LinearBicycle

SPEEDS = np.linspace(0.5, 10.0, 96)  # m/s: the schedule's grid (0.1 m/s apart)
ROLL, STEER, ROLL_RATE, STEER_RATE, WHEEL_RATE = 3, 5, 8, 9, 10
YAW = 2
LOOP = (ROLL, STEER, ROLL_RATE, STEER_RATE)  # the state indices of x = (φ, δ, φ', δ')
HEADING_GAIN = 0.6  # 1/s: the commanded yaw rate per radian of heading error
MAX_YAW_RATE = 0.5  # rad/s
MAX_LATERAL = 1.5  # m/s²: the turn's centripetal acceleration r v, at most (a lean of ~0.15 rad)


@dataclasses.dataclass(frozen=True)
class BicycleBalance:
    """[Tφ, Tδ, pedal] = [0, −k(v) x, 0], or towards the turn to ``heading`` (module
    docstring)."""

    model: WhippleBicycle
    gains: np.ndarray  # (len(SPEEDS), 4): k(v) on the grid
    linear: LinearBicycle
    heading: float | None = None  # ψ_ref (rad, the paper's yaw), or None: balance only

    @classmethod
    def linear_quadratic(cls, model: WhippleBicycle, state_weight=(100.0, 1.0, 10.0, 1.0),
                         effort_weight: float = 1.0) -> 'BicycleBalance':
        linear = LinearBicycle(**model.parameter_values)
        q, r = np.diag(state_weight), np.array([[effort_weight]])
        gains = []
        for v in SPEEDS:
            a, b = linear.state_matrices(v)
            steer = b[:, 1:2]
            p = solve_continuous_are(a, steer, q, r)
            gains.append(np.linalg.solve(r, steer.T @ p).ravel())
        return cls(model, np.array(gains), linear)

    def steering_to(self, heading: float | None) -> 'BicycleBalance':
        """The same law following ``heading`` (None: balance only)."""
        return dataclasses.replace(self, heading=heading)

    def turn(self, speed: float, yaw: float) -> tuple[np.ndarray, float]:
        """((φ_r, δ_r, 0, 0), T_r): the steady turn towards the heading from ``yaw``."""
        if self.heading is None:
            return np.zeros(4), 0.0
        p = self.linear.parameters
        limit = min(MAX_YAW_RATE, MAX_LATERAL / speed)
        rate = float(np.clip(HEADING_GAIN * math.remainder(self.heading - yaw, 2 * math.pi),
                             -limit, limit))
        steer = rate * p['wheelbase'] / (speed * math.cos(p['steer_axis_tilt']))
        k = self.linear.gravity * self.linear.K0 + speed * speed * self.linear.K2
        roll = -k[0, 1] * steer / k[0, 0]
        return np.array([roll, steer, 0.0, 0.0]), float(k[1, 0] * roll + k[1, 1] * steer)

    def speed(self, x) -> float:
        return self.model.rear_wheel_radius * float(x[WHEEL_RATE])

    def gain(self, speed: float) -> np.ndarray:
        """k(v), interpolated linearly on the grid."""
        return np.array([np.interp(speed, SPEEDS, column) for column in self.gains.T])

    def problem(self, x) -> str | None:
        v = self.speed(x)
        if not SPEEDS[0] <= v <= SPEEDS[-1]:
            return (f'the forward speed {v:.3g} m/s is outside the schedule '
                    f'[{SPEEDS[0]:g}, {SPEEDS[-1]:g}] m/s')
        return None

    def __call__(self, x) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        speed = self.speed(x)
        target, torque = self.turn(speed, float(x[YAW]))
        return np.array([0.0, torque - float(self.gain(speed) @ (x[list(LOOP)] - target)),
                         0.0])
