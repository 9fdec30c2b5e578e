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


INTEGRATORS = {'rk4': rk4_step}
