"""Fixed-step integrators for x' = f(x, u) with the input held over the step."""

from __future__ import annotations

from typing import Callable

import numpy as np

VectorField = Callable[[np.ndarray, np.ndarray], np.ndarray]


def rk4_step(f: VectorField, x: np.ndarray, u: np.ndarray, dt: float) -> np.ndarray:
    """One classical Runge–Kutta step (global error O(dt⁴)) with u constant."""
    k1 = f(x, u)
    k2 = f(x + 0.5 * dt * k1, u)
    k3 = f(x + 0.5 * dt * k2, u)
    k4 = f(x + dt * k3, u)
    return x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


INTEGRATORS = {'rk4': rk4_step}
