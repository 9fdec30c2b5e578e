"""Fixed-step integrators for x' = f(t, x, u) with the input u held over the step."""

from __future__ import annotations

from typing import Callable

import numpy as np

VectorField = Callable[[float, np.ndarray, np.ndarray], np.ndarray]


def rk4_step(f: VectorField, t: float, x: np.ndarray, u: np.ndarray, dt: float) -> np.ndarray:
    """One classical Runge–Kutta step from time t (global error O(dt⁴)), u constant."""
    half = 0.5 * dt
    k1 = f(t, x, u)
    k2 = f(t + half, x + half * k1, u)
    k3 = f(t + half, x + half * k2, u)
    k4 = f(t + dt, x + dt * k3, u)
    return x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


def rk4_step_floats(f, t: float, x: list, u, dt: float) -> list:
    """:func:`rk4_step` on plain Python floats: f returns a sequence of floats.

    The single-vehicle hot path: on 4–10 state variables, list arithmetic costs
    less than numpy's per-call overhead (bench/stepping.py measures it)."""
    half = 0.5 * dt
    k1 = f(t, x, u)
    k2 = f(t + half, [a + half * b for a, b in zip(x, k1)], u)
    k3 = f(t + half, [a + half * b for a, b in zip(x, k2)], u)
    k4 = f(t + dt, [a + dt * b for a, b in zip(x, k3)], u)
    sixth = dt / 6.0
    return [a + sixth * (b + 2.0 * (c + d) + e) for a, b, c, d, e in zip(x, k1, k2, k3, k4)]

