"""Oracles of the cart–pendulum (Bloch §1.9) against nh_sim.models.CartPendulum."""

import math

import numpy as np
import pytest
import sympy as sp

from lagrange_dalembert import LagrangeDalembert
from nh_sim.models import CartPendulum
from nh_sim.simulation import Simulation

MODEL = CartPendulum()


def test_equations_rederived_from_1_9_22():
    """L = K − V with the velocity (1.9.20) of the bob, not the book's (1.9.23) form."""
    big_m, m, l, g, u = sp.symbols('M m l g u')
    q = sp.symbols('s phi')
    qd = sp.symbols('sd phid')
    bob = sp.Matrix([qd[0] + l * sp.cos(q[1]) * qd[1], -l * sp.sin(q[1]) * qd[1]])  # (1.9.20)
    lagrangian = (big_m * qd[0]**2 + m * (bob.T * bob)[0]) / 2 - m * g * l * sp.cos(q[1])
    solve = LagrangeDalembert(lagrangian, q, qd, (), [u, 0], symbols=(big_m, m, l, g, u))
    rng = np.random.default_rng(1)
    for _ in range(20):
        params = dict(cart_mass=rng.uniform(0.5, 3), pendulum_mass=rng.uniform(0.05, 1),
                      length=rng.uniform(0.1, 2), gravity=9.81)
        model = CartPendulum(**params)
        x, force = rng.normal(size=4), rng.normal()
        qdd, _ = solve([*params.values(), force], x[:2], x[2:])
        assert model.rhs(x, [force])[2:] == pytest.approx(qdd, rel=1e-10, abs=1e-12)


def test_energy_conserved_without_force_and_balanced_with_it():
    _, states = Simulation(MODEL, 'dynamic', 1e-3, [0, 2.5, 0.3, 1.0]).run(10.0, every=100)
    energies = [MODEL.energy(x) for x in states]
    assert np.ptp(energies) < 1e-9 * max(abs(e) for e in energies)
    rng = np.random.default_rng(2)
    for _ in range(10):
        x, force = rng.normal(size=4), rng.normal()
        dx = MODEL.rhs(x, [force])
        eps = 1e-6
        rate = (MODEL.energy(x + eps * dx) - MODEL.energy(x - eps * dx)) / (2 * eps)
        assert rate == pytest.approx(force * x[2], rel=1e-6, abs=1e-9)


def test_linearised_eigenvalues_at_the_upright():
    eps = 1e-7
    jac = np.column_stack([(MODEL.rhs(eps * e, [0]) - MODEL.rhs(-eps * e, [0])) / (2 * eps)
                           for e in np.eye(4)])
    eig = np.sort(np.linalg.eigvals(jac).real)
    big_m, l, g, m = MODEL.cart_mass, MODEL.length, MODEL.gravity, MODEL.pendulum_mass
    rate = math.sqrt(g * (big_m + m) / (big_m * l))
    assert eig == pytest.approx([-rate, 0, 0, rate], abs=1e-6)


def test_upright_falls_without_control():
    _, states = Simulation(MODEL, 'dynamic', 1e-3, [0, 0.01, 0, 0]).run(3.0, every=100)
    assert abs(states[-1, 1]) > 1.0
