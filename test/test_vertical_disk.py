"""Oracles of the vertical rolling disk (Bloch §1.4) against nh_sim.models.VerticalDisk."""

import numpy as np
import pytest
import sympy as sp

from lagrange_dalembert import LagrangeDalembert
from nh_sim.models import VerticalDisk
from nh_sim.simulation import Simulation


def simulate(model, x0, u, dt, t_end, mode='dynamic'):
    """The final state of ``model`` from ``x0`` with the command ``u`` held."""
    sim = Simulation(model, mode, dt, x0)
    sim.command = np.asarray(u, dtype=float)
    sim.run(t_end)
    return sim.state


def test_defaults_are_a_uniform_disk():
    disk = VerticalDisk()
    assert disk.inertia_axle == pytest.approx(0.5 * disk.mass * disk.radius**2)
    assert disk.inertia_diameter == pytest.approx(0.25 * disk.mass * disk.radius**2)


def test_free_motion_is_the_closed_form_circle():
    """φ = ωt + φ0, θ = Ωt + θ0, x = (Ω/ω) R sin(ωt + φ0) + x0, y = −(Ω/ω) R cos(ωt + φ0) + y0."""
    disk = VerticalDisk(mass=2.0, radius=0.3, inertia_axle=0.07, inertia_diameter=0.05)
    omega, big_omega, phi0, theta0 = 0.7, 3.0, 0.4, -1.0
    t = 10.0
    r = big_omega / omega * disk.radius
    cx, cy = 1.5, -0.5
    x0 = r * np.sin(phi0) + cx
    y0 = -r * np.cos(phi0) + cy
    state = simulate(disk, [x0, y0, phi0, theta0, omega, big_omega], [0.0, 0.0], 1e-3, t)
    expected = [r * np.sin(omega * t + phi0) + cx, -r * np.cos(omega * t + phi0) + cy,
                omega * t + phi0, big_omega * t + theta0, omega, big_omega]
    assert np.max(np.abs(state - expected)) < 1e-9
    assert np.hypot(state[0] - cx, state[1] - cy) == pytest.approx(abs(r), abs=1e-9)


def test_constant_roll_torque_gives_uniform_angular_acceleration():
    disk = VerticalDisk()
    u_theta, u_phi, t = 0.02, -0.003, 2.0
    state = simulate(disk, np.zeros(6), [u_phi, u_theta], 1e-3, t)
    roll_inertia = disk.inertia_axle + disk.mass * disk.radius**2
    assert state[5] == pytest.approx(u_theta / roll_inertia * t, rel=1e-12)
    assert state[3] == pytest.approx(0.5 * u_theta / roll_inertia * t**2, rel=1e-10)
    assert state[4] == pytest.approx(u_phi / disk.inertia_diameter * t, rel=1e-12)


def test_energy_is_conserved_without_input_and_balances_the_work_with_it():
    disk = VerticalDisk()
    x = np.array([0.0, 0.0, 0.3, 0.0, -1.2, 4.0])
    free = simulate(disk, x, [0.0, 0.0], 1e-3, 5.0)
    assert disk.energy(free) == pytest.approx(disk.energy(x), rel=1e-13)
    u = np.array([0.01, -0.02])
    # dE/dt = u_φ φ' + u_θ θ' (exercise 1.4-1), compared along the motion
    dx = disk.rhs(x, u)
    eps = 1e-6
    rate = (disk.energy(x + eps * dx) - disk.energy(x - eps * dx)) / (2 * eps)
    assert rate == pytest.approx(u[0] * x[4] + u[1] * x[5], rel=1e-8)


def test_constraints_hold_along_dynamic_and_kinematic_motion():
    disk = VerticalDisk()
    rng = np.random.default_rng(1)
    for _ in range(20):
        x = rng.normal(size=6)
        for dx in (disk.rhs(x, rng.normal(size=2)), disk.kinematic(x, rng.normal(size=2))):
            phi = x[2]
            assert dx[0] == pytest.approx(disk.radius * np.cos(phi) * dx[3])
            assert dx[1] == pytest.approx(disk.radius * np.sin(phi) * dx[3])


def test_kinematic_mode_is_1_4_6():
    """q' = u1 X1 + u2 X2 with X1 = (R cos φ, R sin φ, 0, 1), X2 = (0, 0, 1, 0)."""
    disk = VerticalDisk()
    x = np.array([0.1, 0.2, 0.9, 0.0, 0.0, 0.0])
    v, omega = 0.5, -0.8
    u1 = v / disk.radius
    dx = disk.kinematic(x, [v, omega])
    expected_q = u1 * np.array([disk.radius * np.cos(0.9), disk.radius * np.sin(0.9), 0, 1]) \
        + omega * np.array([0, 0, 1, 0])
    assert dx[:4] == pytest.approx(expected_q)
    assert disk.kinematic_state(x, [v, omega])[4:] == pytest.approx([omega, u1])
    # over 5 s the simulated kinematic disk stays on the circle of radius v/omega
    final = simulate(disk, x, [v, omega], 1e-3, 5.0, mode='kinematic')
    centre = x[:2] + v / omega * np.array([-np.sin(x[2]), np.cos(x[2])])
    assert np.hypot(*(final[:2] - centre)) == pytest.approx(abs(v / omega), abs=1e-12)
    assert final[2] == pytest.approx(x[2] + omega * 5.0, abs=1e-12)


def test_equations_rederived_from_lagrangian_and_constraints():
    """(1.4.4) from (1.4.1)–(1.4.3) with sympy, compared at random states."""
    m, r, i_axle, j_diam, u_phi, u_theta = sp.symbols('m R I J u_phi u_theta')
    q = sp.symbols('x y phi theta')
    qd = sp.symbols('xd yd phid thetad')
    lagrangian = (m * (qd[0]**2 + qd[1]**2) + i_axle * qd[3]**2 + j_diam * qd[2]**2) / 2
    constraints = [[1, 0, 0, -r * sp.cos(q[2])], [0, 1, 0, -r * sp.sin(q[2])]]
    solve = LagrangeDalembert(lagrangian, q, qd, constraints, [0, 0, u_phi, u_theta],
                              symbols=(m, r, i_axle, j_diam, u_phi, u_theta))
    rng = np.random.default_rng(7)
    for _ in range(20):
        params = dict(mass=rng.uniform(0.5, 3), radius=rng.uniform(0.05, 1),
                      inertia_axle=rng.uniform(0.01, 1), inertia_diameter=rng.uniform(0.01, 1))
        disk = VerticalDisk(**params)
        x, y, phi, theta, phi_dot, theta_dot = rng.normal(size=6)
        u = rng.normal(size=2)
        rolling = disk.radius * theta_dot
        qdd, _ = solve([*params.values(), *u], [x, y, phi, theta],
                       [rolling * np.cos(phi), rolling * np.sin(phi), phi_dot, theta_dot])
        dx = disk.rhs([x, y, phi, theta, phi_dot, theta_dot], u)
        assert [dx[4], dx[5]] == pytest.approx(qdd[2:], rel=1e-10)
        # x'' from differentiating the model's constraint velocity
        x_dd = disk.radius * (np.cos(phi) * dx[5] - np.sin(phi) * phi_dot * theta_dot)
        assert x_dd == pytest.approx(qdd[0], rel=1e-9, abs=1e-12)


@pytest.mark.parametrize('bad', [dict(mass=-1.0), dict(radius=0.0),
                                 dict(inertia_axle=float('nan')), dict(mass='heavy')])
def test_invalid_parameters_are_refused_with_the_name(bad):
    with pytest.raises(ValueError, match=next(iter(bad))):
        VerticalDisk(**bad)


def test_models_are_immutable_and_copied_with_changes():
    disk = VerticalDisk()
    with pytest.raises(AttributeError):
        disk.mass = 3.0
    heavier = disk.with_parameters(mass=3.0)
    assert heavier.mass == 3.0 and disk.mass == 1.0
    with pytest.raises(ValueError, match='unknown'):
        VerticalDisk(weight=1.0)
