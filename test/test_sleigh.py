"""Oracles of the Chaplygin sleigh (Bloch §1.7) against nh_sim.models.ChaplyginSleigh."""

import numpy as np
import pytest
import sympy as sp

from lagrange_dalembert import LagrangeDalembert
from nh_sim.models import ChaplyginSleigh
from nh_sim.simulation import Simulation

SLEIGH = ChaplyginSleigh(mass=2.0, inertia=0.15, blade_offset=0.4)


def run(model, x0, duration, dt=1e-3, u=(0.0, 0.0), every=1):
    sim = Simulation(model, 'dynamic', dt, x0)
    sim.command = np.array(u, dtype=float)
    return sim.run(duration, every)


def test_energy_is_conserved_when_free():
    x0 = [0.0, 0.0, 0.0, -0.5, 1.5]
    _, states = run(SLEIGH, x0, 20.0, every=100)
    energies = np.array([SLEIGH.energy(x) for x in states])
    assert np.max(np.abs(energies / energies[0] - 1)) < 1e-10


def test_closed_form_tanh_sech_solution():
    """v = V tanh(kVt + c0), ω = W0 sech(kVt + c0)."""
    m, big_i, a = SLEIGH.mass, SLEIGH.inertia_about_blade, SLEIGH.blade_offset
    v0, w0 = -0.3, 1.2
    energy = 0.5 * (m * v0**2 + big_i * w0**2)
    big_v, big_w = np.sqrt(2 * energy / m), np.sqrt(2 * energy / big_i)
    c0 = np.arctanh(v0 / big_v)
    assert big_w / np.cosh(c0) == pytest.approx(w0)
    times, states = run(SLEIGH, [0, 0, 0, v0, w0], 10.0, every=50)
    phase = SLEIGH.k * big_v * times + c0
    assert np.max(np.abs(states[:, 3] - big_v * np.tanh(phase))) < 1e-10
    assert np.max(np.abs(states[:, 4] - big_w / np.cosh(phase))) < 1e-10
    assert a > 0


def test_total_turn_of_the_heading():
    """∫ω dt over the whole motion = π √(I + m a²) / (a √m)."""
    m, big_i, a = SLEIGH.mass, SLEIGH.inertia_about_blade, SLEIGH.blade_offset
    big_v = 1.0
    big_w = big_v * np.sqrt(m / big_i)  # same energy, all in rotation at the start
    c_start = -12.0  # tanh(-12) ≈ -1: starts from (v, ω) ≈ (-V, 0)
    v0, w0 = big_v * np.tanh(c_start), big_w / np.cosh(c_start)
    dt = 2e-3
    steps = 24.0 / (SLEIGH.k * big_v) / dt
    c_end = c_start + SLEIGH.k * big_v * dt * round(steps)
    _, states = run(SLEIGH, [0, 0, 0, v0, w0], dt * round(steps), dt=dt, every=round(steps))
    total = states[-1, 2] - states[0, 2]
    # over the run: W0/(kV) [gd(c)] from c = -12 to 12, gd(c) = 2 atan(tanh(c/2)) the
    # Gudermannian (∫ sech); over the whole motion (c from -inf to inf) gd spans π
    gudermannian = 2 * np.arctan(np.tanh(np.array([c_start, c_end]) / 2))
    over_run = big_w / (SLEIGH.k * big_v) * (gudermannian[1] - gudermannian[0])
    assert total == pytest.approx(over_run, rel=1e-9)
    whole_motion = np.pi * np.sqrt(big_i) / (a * np.sqrt(m))
    assert over_run == pytest.approx(whole_motion, rel=1e-5)
    assert big_w / (SLEIGH.k * big_v) * np.pi == pytest.approx(whole_motion, rel=1e-14)


def test_positive_v_axis_attracts():
    """Fig. 1.7.2: every non-equilibrium motion tends to ω = 0, v = +V > 0."""
    rng = np.random.default_rng(3)
    for _ in range(5):
        v0, w0 = rng.uniform(-1, 1), rng.uniform(-2, 2)
        _, states = run(SLEIGH, [0, 0, 0, v0, w0], 60.0, dt=2e-3, every=30000)
        v_end, w_end = states[-1, 3:]
        speed = np.sqrt(2 * SLEIGH.energy([0, 0, 0, v0, w0]) / SLEIGH.mass)
        assert v_end == pytest.approx(speed, rel=1e-4) and abs(w_end) < 1e-3


def test_linearisation_at_equilibria():
    """(v, 0): eigenvalues {0, −k v}: negative for v > 0, positive for v < 0."""
    for v in (0.7, -0.7):
        eps = 1e-7
        x = np.array([0, 0, 0, v, 0.0])
        jac = np.column_stack([(SLEIGH.rhs(x + eps * e, [0, 0]) - SLEIGH.rhs(x - eps * e, [0, 0]))
                               [3:] / (2 * eps) for e in np.eye(5)[3:]])
        eig = np.sort(np.linalg.eigvals(jac).real)
        assert sorted(eig, key=abs)[0] == pytest.approx(0, abs=1e-6)
        assert sorted(eig, key=abs)[1] == pytest.approx(-SLEIGH.k * v, rel=1e-6)


def test_work_balance_under_efforts():
    """dE/dt = F v + τ ω."""
    rng = np.random.default_rng(5)
    for _ in range(10):
        x = rng.normal(size=5)
        u = rng.normal(size=2)
        dx = SLEIGH.rhs(x, u)
        grad = np.array([0, 0, 0, SLEIGH.mass * x[3], SLEIGH.inertia_about_blade * x[4]])
        assert grad @ dx == pytest.approx(u[0] * x[3] + u[1] * x[4], rel=1e-12)


def test_equations_rederived_from_1_7_4_and_1_7_5():
    m, big_i, a, force, torque = sp.symbols('m I a F tau')
    q = sp.symbols('x y theta')
    qd = sp.symbols('xd yd thetad')
    x_dot, y_dot, th_dot = qd
    th = q[2]
    lagrangian = (m * x_dot**2 + m * y_dot**2 + (big_i + m * a**2) * th_dot**2
                  - 2 * m * a * x_dot * th_dot * sp.sin(th)
                  + 2 * m * a * y_dot * th_dot * sp.cos(th)) / 2
    constraint = [[-sp.sin(th), sp.cos(th), 0]]
    forces = [force * sp.cos(th), force * sp.sin(th), torque]
    solve = LagrangeDalembert(lagrangian, q, qd, constraint, forces,
                              symbols=(m, big_i, a, force, torque))
    rng = np.random.default_rng(11)
    for _ in range(20):
        params = dict(mass=rng.uniform(0.5, 3), inertia=rng.uniform(0.01, 1),
                      blade_offset=rng.uniform(-1, 1))
        sleigh = ChaplyginSleigh(**params)
        state = rng.normal(size=5)
        u = rng.normal(size=2)
        _, _, theta, v, omega = state
        qdd, _ = solve([*params.values(), *u], state[:3],
                       [v * np.cos(theta), v * np.sin(theta), omega])
        v_dot = qdd[0] * np.cos(theta) + qdd[1] * np.sin(theta)  # lateral velocity is 0
        dx = sleigh.rhs(state, u)
        assert [dx[3], dx[4]] == pytest.approx([v_dot, qdd[2]], rel=1e-9, abs=1e-12)
