"""RK4 has global order 4 (error ratio 16 per halving of dt)."""

import numpy as np
import pytest

from nh_sim.integrators import rk4_step


def oscillator(t, x, u):
    """x'' = -x + u: exact solution known for constant u."""
    return np.array([x[1], -x[0] + u[0]])


def final_error(dt, t_end=2.0, u=0.3):
    x = np.array([1.0, 0.0])
    for _ in range(int(round(t_end / dt))):
        x = rk4_step(oscillator, 0.0, x, np.array([u]), dt)
    exact = (1.0 - u) * np.cos(t_end) + u
    return abs(x[0] - exact)


def test_rk4_is_fourth_order():
    errors = [final_error(dt) for dt in (0.1, 0.05, 0.025)]
    ratios = [errors[i] / errors[i + 1] for i in range(2)]
    assert ratios == pytest.approx([16.0, 16.0], rel=0.1), ratios


def test_rk4_is_exact_for_polynomials_of_degree_four():
    """x' = t³ (time passed through the stages) is integrated to rounding."""
    x, t, dt = np.array([0.0]), 0.0, 0.1
    for _ in range(10):
        x = rk4_step(lambda t, x, u: np.array([t**3]), t, x, None, dt)
        t += dt
    assert x[0] == pytest.approx(0.25, abs=1e-14)
