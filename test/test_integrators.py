"""RK4 has global order 4 (error ratio 16 per halving of dt); the Dormand–Prince pair
has order 5 with an order-4 estimate, DOP853 order 8 with an order-7 estimate, and
their control meets the tolerance."""

import numpy as np
import pytest

from nh_sim.integrators import (DOP853_ERROR_ORDER, ErrorControl, dop853_pair_floats,
                                dopri5_pair_floats, rk4_step)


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


# --- the Dormand–Prince 5(4) pair and its step-size control ---------------------------

def oscillator_floats(t, x, u):
    return [x[1], -x[0] + u[0]]


def exact_oscillator(t, u=0.3):
    return [(1.0 - u) * np.cos(t) + u, -(1.0 - u) * np.sin(t)]


def test_dopri5_is_fifth_order_and_its_estimate_fourth():
    """Local error of the step ∝ h⁶ (ratio 64 per halving), of the embedded one ∝ h⁵:
    the estimate, the difference of the two, falls by 32."""
    pair = dopri5_pair_floats(oscillator_floats, 1.0, 1.0)  # rtol = atol = 1: the raw norm
    x, u = [1.0, 0.0], [0.3]
    errors, estimates = [], []
    for h in (0.2, 0.1, 0.05):
        new, _, estimate = pair(0.0, x, u, h, oscillator_floats(0.0, x, u))
        errors.append(abs(new[0] - exact_oscillator(h)[0]))
        estimates.append(estimate)
    assert [errors[0] / errors[1], errors[1] / errors[2]] == pytest.approx([64, 64], rel=0.1)
    assert [estimates[0] / estimates[1], estimates[1] / estimates[2]] == \
        pytest.approx([32, 32], rel=0.1)


def test_dop853_is_eighth_order_and_its_step_is_scipys():
    """On x' = cos(t) x (x = exp(sin t)) the local error is ∝ h⁹: between the ratios of
    orders 7 and 9 (256, 1024) per halving of h before rounding sets in; the estimate
    shrinks faster than an order-5 one would (64). The new state is scipy's DOP853 step
    of the same h (the same tableau), the rate returned is the one at the new state."""
    import math
    from scipy.integrate import DOP853

    def growth(t, x, u):
        return [math.cos(t) * x[0]]
    pair = dop853_pair_floats(growth, 1.0, 1.0)  # rtol = atol = 1: the raw norm
    errors, estimates = [], []
    for h in (0.8, 0.4, 0.2):
        new, rate, estimate = pair(0.0, [1.0], [], h, growth(0.0, [1.0], []))
        errors.append(abs(new[0] - math.exp(math.sin(h))))
        estimates.append(estimate)
        assert rate == pytest.approx(growth(h, new, []), abs=1e-15)
        solver = DOP853(lambda t, y: growth(t, y, []), 0.0, [1.0], h, first_step=h, rtol=1.0,
                        atol=1.0)
        solver.step()
        assert (solver.t, list(solver.y)) == (h, pytest.approx(new, abs=1e-15))
    assert all(256 < errors[i] / errors[i + 1] < 1024 for i in range(2)), errors
    assert estimates[0] / estimates[1] > 2**(DOP853_ERROR_ORDER - 1), estimates


def run_controlled(tolerance, intervals=50, interval=0.1, inputs=None, method='dopri5'):
    pairs = {'dopri5': (dopri5_pair_floats, 4), 'dop853': (dop853_pair_floats, 7)}
    make, order = pairs[method]
    control = ErrorControl(oscillator_floats, make(oscillator_floats, tolerance, tolerance),
                           tolerance, tolerance, order)
    x, trajectory = [1.0, 0.0], []
    for i in range(intervals):
        x = control.advance(i * interval, x, inputs[i] if inputs else [0.3], interval)
        trajectory.append(x)
    return np.array(trajectory), control


@pytest.mark.parametrize('method, interval', [('dopri5', 0.1), ('dop853', 1.0)])
def test_error_control_meets_its_tolerance_and_lands_on_every_interval_end(method, interval):
    """(DOP853 covers a 0.1 s interval in one step to rounding: it gets longer ones.)"""
    times = interval * np.arange(1, 51)
    exact = np.array([exact_oscillator(t) for t in times])
    errors = []
    for tolerance in (1e-6, 1e-9, 1e-12):
        trajectory, control = run_controlled(tolerance, interval=interval, method=method)
        errors.append(np.max(np.abs(trajectory - exact)))
        assert errors[-1] <= 20 * tolerance, (tolerance, errors[-1])
        print(f'tolerance {tolerance:.0e}: error {errors[-1]:.2e} in {control.accepted} '
              f'steps ({control.rejected} rejected)')
    assert errors[0] > 100 * errors[2]  # it is the tolerance that buys the accuracy


def test_error_control_is_bitwise_repeatable_and_an_input_acts_from_its_interval_on():
    inputs = [[0.3] if i < 20 else [-0.5] for i in range(50)]
    first, _ = run_controlled(1e-9, inputs=inputs)
    second, _ = run_controlled(1e-9, inputs=inputs)
    assert np.array_equal(first, second)
    # from the state at t = 2 the input -0.5 acts exactly from t = 2 on
    x2, u = first[19], -0.5
    t = 0.1 * np.arange(1, 31)
    amplitude, phase = np.hypot(x2[0] - u, x2[1]), np.arctan2(-x2[1], x2[0] - u)
    exact = u + amplitude * np.cos(t + phase)
    assert np.max(np.abs(first[20:, 0] - exact)) < 1e-8


def test_a_step_that_cannot_meet_the_tolerance_is_an_arithmetic_error():
    def blow_up(t, x, u):
        return [x[0] * x[0]]  # x' = x², x(0) = 1: infinite at t = 1
    control = ErrorControl(blow_up, dopri5_pair_floats(blow_up, 1e-9, 1e-9), 1e-9, 1e-9)
    with pytest.raises(ArithmeticError):
        control.advance(0.0, [1.0], [], 2.0)
