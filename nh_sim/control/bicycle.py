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
"""

from __future__ import annotations

import dataclasses

import numpy as np
from scipy.linalg import solve_continuous_are

from nh_sim.models.bicycle import WhippleBicycle
from nh_sim.models.bicycle_linear import LinearBicycle

SPEEDS = np.linspace(0.5, 10.0, 96)  # m/s: the schedule's grid (0.1 m/s apart)
ROLL, STEER, ROLL_RATE, STEER_RATE, WHEEL_RATE = 3, 5, 8, 9, 10
LOOP = (ROLL, STEER, ROLL_RATE, STEER_RATE)  # the state indices of x = (φ, δ, φ', δ')


@dataclasses.dataclass(frozen=True)
class BicycleBalance:
    """[Tφ, Tδ, pedal] = [0, −k(v) x, 0] (module docstring)."""

    model: WhippleBicycle
    gains: np.ndarray  # (len(SPEEDS), 4): k(v) on the grid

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
        return cls(model, np.array(gains))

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
        deviation = np.asarray(x, dtype=float)[list(LOOP)]
        return np.array([0.0, float(-self.gain(self.speed(x)) @ deviation), 0.0])
