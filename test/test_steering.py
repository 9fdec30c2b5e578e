"""Oracles of Heisenberg steering and the vehicle map (Bloch §1.8)."""

import math

import numpy as np
import pytest

from nh_sim.control.steering import (group_inverse, group_product, heisenberg_to_vehicle, plan,
                                     vehicle_to_heisenberg, vehicle_velocities)
from nh_sim.integrators import rk4_step


def heisenberg(t, h, controls):
    u1, u2 = controls(t)
    return np.array([u1, u2, h[1] * u1 - h[0] * u2])


def integrate_plan(p, steps_per_piece=2000):
    """RK4 over each smooth piece of the plan (controls held inside it)."""
    h = np.array(p.start, dtype=float)
    for begin, end in zip(p.breakpoints[:-1], p.breakpoints[1:]):
        dt = (end - begin) / steps_per_piece
        inside = lambda t, lo=begin, hi=end: p.controls(min(max(t, lo), hi - 1e-15))  # noqa
        for k in range(steps_per_piece):
            h = rk4_step(lambda t, x, u: heisenberg(t, x, inside), begin + k * dt, h, None, dt)
    return h


def test_the_text_case_circle_cost_and_z_of_t():
    a, duration = 0.7, 3.0
    p = plan([0, 0, 0], [0, 0, a], duration)
    assert p.cost() == pytest.approx(math.pi * a / duration, rel=1e-14)
    t = np.linspace(0, duration, 50)
    z = t * a / duration - a / (2 * math.pi) * np.sin(2 * math.pi * t / duration)
    assert p.states(t)[:, 2] == pytest.approx(z, abs=1e-14)
    xy = p.states(t)[:, :2]
    fit = np.linalg.lstsq(np.column_stack([2 * xy, np.ones(len(xy))]), (xy**2).sum(axis=1),
                          rcond=None)[0]  # x² + y² = 2 cx x + 2 cy y + c
    radius = np.hypot(*(xy - fit[:2]).T)
    assert np.ptp(radius) < 1e-12 and radius[0] == pytest.approx(math.sqrt(a / (2 * math.pi)))
    assert integrate_plan(p) == pytest.approx([0, 0, a], abs=1e-12)


@pytest.mark.parametrize('strategy', ['optimal', 'sinusoids'])
def test_integrated_controls_reach_random_goals(strategy):
    rng = np.random.default_rng(21)
    cases = [rng.normal(size=(2, 3)) for _ in range(8)]
    cases += [np.array([[0.2, 0.1, 0.3], [1.2, -0.4, 0.3 + 0.1 * 1.2 + 0.2 * 0.4]]),  # dz = 0
              np.array([[0.5, 0.5, 0.0], [0.5, 0.5, -2.0]])]  # pure z
    for start, goal in cases:
        p = plan(start, goal, rng.uniform(0.5, 5), strategy)
        assert p.states(p.duration)[0] == pytest.approx(goal, abs=1e-12)
        assert integrate_plan(p) == pytest.approx(goal, abs=1e-10)


def test_zero_z_change_is_a_straight_line():
    p = plan([0, 0, 0], [1.0, 2.0, 0.0], 2.0)
    u = p.controls(np.linspace(0, 2, 7))
    assert np.ptp(u, axis=1) == pytest.approx([0, 0], abs=1e-15)
    assert p.cost() == pytest.approx(0.5 * 5 / 2.0)


def family_cost(displacement, duration, harmonic, direction):
    """Cheapest u = c + s (A cos ωt + B sin ωt) reaching (X, Y, Z) from 0, ω = 2πk/T."""
    x_goal, y_goal, z_goal = displacement
    c = np.array([x_goal, y_goal]) / duration
    omega = 2 * math.pi * harmonic / duration
    a, b = direction[:2], direction[2:]
    t = np.linspace(0, duration, 8001)
    w = a[:, None] * np.cos(omega * t) + b[:, None] * np.sin(omega * t)
    big_w = (a[:, None] * np.sin(omega * t) + b[:, None] * (1 - np.cos(omega * t))) / omega
    linear = np.trapezoid(c[1] * t * w[0] + big_w[1] * c[0] - c[0] * t * w[1] - big_w[0] * c[1], t)
    quadratic = np.trapezoid(big_w[1] * w[0] - big_w[0] * w[1], t)
    roots = np.roots([quadratic, linear, -z_goal])
    real = roots[np.abs(roots.imag) < 1e-12].real
    if real.size == 0:
        return math.inf
    s = real[np.argmin(np.abs(real))]
    return 0.5 * c @ c * duration + s**2 * duration / 4 * (a @ a + b @ b)


@pytest.mark.parametrize('goal', [[0, 0, 1.0], [1.0, 0.5, -0.4], [0.2, -0.1, 2.0]])
def test_optimal_cost_is_never_above_a_dense_family_of_sinusoids(goal):
    duration = 2.0
    optimal = plan([0, 0, 0], goal, duration).cost()
    rng = np.random.default_rng(5)
    directions = rng.normal(size=(300, 4))
    directions = np.vstack([directions, [[1, 0, 0, -1], [0, 1, 1, 0]]])  # circles
    best = min(family_cost(goal, duration, k, d / np.linalg.norm(d))
               for k in (1, 2, 3) for d in directions)
    assert optimal <= best * (1 + 1e-6)
    if goal[:2] == [0, 0]:  # the family holds the optimal circle: equality, not a loose bound
        assert best == pytest.approx(optimal, rel=1e-6)
    assert plan([0, 0, 0], goal, duration, 'sinusoids').cost() >= optimal


def test_left_translation_maps_trajectories_to_trajectories():
    rng = np.random.default_rng(3)
    p, q, r = rng.normal(size=(3, 3))
    assert group_product(group_inverse(p), p) == pytest.approx([0, 0, 0])
    assert group_product(group_product(p, q), r) == pytest.approx(
        group_product(p, group_product(q, r)))
    base = plan([0, 0, 0], q, 1.5)
    moved = plan(p, group_product(p, q), 1.5)
    t = np.linspace(0, 1.5, 9)
    assert moved.states(t) == pytest.approx(np.array([group_product(p, s)
                                                      for s in base.states(t)]))


def test_vehicle_map_is_exact_with_jacobian_determinant_two():
    rng = np.random.default_rng(8)
    for _ in range(10):
        pose = rng.normal(size=3) * [1, 1, 4]
        assert heisenberg_to_vehicle(vehicle_to_heisenberg(*pose)) == pytest.approx(pose)
        eps = 1e-6
        jac = np.column_stack([(vehicle_to_heisenberg(*(pose + eps * e))
                                - vehicle_to_heisenberg(*(pose - eps * e))) / (2 * eps)
                               for e in np.eye(3)])
        assert abs(np.linalg.det(jac)) == pytest.approx(2.0, rel=1e-8)


def test_vehicle_driven_by_mapped_controls_follows_the_heisenberg_plan():
    """Integrate the unicycle (1.8.9) with V, ω from the map and compare in F coordinates."""
    start_pose = np.array([0.3, -0.2, 2 * math.pi + 0.4])  # an unwrapped heading
    goal_pose = np.array([1.0, 0.5, 2 * math.pi + 0.6])
    p = plan(vehicle_to_heisenberg(*start_pose), vehicle_to_heisenberg(*goal_pose), 4.0)

    def unicycle(t, q, _):
        speed, turn = vehicle_velocities(p.controls(t), *q)
        return np.array([speed * math.cos(q[2]), speed * math.sin(q[2]), turn])
    q, dt = start_pose.copy(), 1e-3
    for k in range(4000):
        q = rk4_step(unicycle, k * dt, q, None, dt)
        if k % 500 == 499:
            h_plan = p.states((k + 1) * dt)[0]
            assert vehicle_to_heisenberg(*q) == pytest.approx(h_plan, abs=1e-10)
    assert q == pytest.approx(goal_pose, abs=1e-10)
