"""Oracles of the roller racer (Bloch §1.11) against nh_sim.models.RollerRacer."""

import math

import numpy as np
import pytest
import sympy as sp

from lagrange_dalembert import LagrangeDalembert
from nh_sim.models import RollerRacer
from nh_sim.simulation import Simulation


def derived_equations():
    """Lagrange–d'Alembert from L, the two no-slip constraints, u and the wheel drag."""
    m, i1, i2, d1, d2, b, u = sp.symbols('m I1 I2 d1 d2 b u')
    q = sp.symbols('x y theta phi')
    qd = sp.symbols('xd yd thetad phid')
    x, y, th, ph = q
    lagrangian = (m * (qd[0]**2 + qd[1]**2) + i1 * qd[2]**2 + i2 * (qd[2] + qd[3])**2) / 2
    e = lambda a: sp.Matrix([sp.cos(a), sp.sin(a)])  # noqa: E731
    r1 = sp.Matrix([x, y])
    r2 = r1 + d1 * e(th) + d2 * e(th + ph)
    jac1, jac2 = r1.jacobian(q), r2.jacobian(q)
    v1_vec, v2_vec = jac1 * sp.Matrix(qd), jac2 * sp.Matrix(qd)
    n = lambda a: sp.Matrix([-sp.sin(a), sp.cos(a)])  # noqa: E731
    constraints = [list((n(th).T * jac1)), list((n(th + ph).T * jac2))]
    drag1 = -b * (v1_vec.T * e(th))[0] * e(th)
    drag2 = -b * (v2_vec.T * e(th + ph))[0] * e(th + ph)
    forces = jac1.T * drag1 + jac2.T * drag2 + sp.Matrix([0, 0, 0, u])
    return LagrangeDalembert(lagrangian, q, qd, constraints, forces,
                             symbols=(m, i1, i2, d1, d2, b, u))


def velocities(model, state):
    """(x', y', θ', φ') on the constraints from the state [x, y, θ, φ, v, φ']."""
    theta, phi, v, phi_dot = state[2:]
    theta_dot = (v * math.sin(phi) - model.d2 * phi_dot) / (model.d1 * math.cos(phi) + model.d2)
    return [v * math.cos(theta), v * math.sin(theta), theta_dot, phi_dot]


def random_racer(rng, **fixed):
    while True:
        params = dict(mass=rng.uniform(0.5, 3), inertia_body1=rng.uniform(0.01, 0.5),
                      inertia_body2=rng.uniform(0.01, 0.5), d1=rng.uniform(0.1, 1),
                      d2=rng.uniform(0.1, 1), phi_limit=1.0,
                      wheel_damping=rng.uniform(0, 0.5)) | fixed
        try:
            return RollerRacer(**params)
        except ValueError:
            continue


def test_equations_rederived_at_random_states_including_phi_zero():
    solve = derived_equations()
    rng = np.random.default_rng(4)
    for i in range(30):
        racer = random_racer(rng)
        state = rng.normal(size=6)
        state[3] = 0.0 if i % 3 == 0 else rng.uniform(-1, 1)
        u = rng.normal()
        p = racer.parameter_values
        qdd, _ = solve([p['mass'], p['inertia_body1'], p['inertia_body2'], p['d1'], p['d2'],
                        p['wheel_damping'], u], state[:4], velocities(racer, state))
        theta = state[2]
        v_dot = qdd[0] * math.cos(theta) + qdd[1] * math.sin(theta)  # no lateral slip
        dx = racer.rhs(state, [u])
        assert [dx[4], dx[5]] == pytest.approx([v_dot, qdd[3]], rel=1e-8, abs=1e-10)
        assert dx[2] == pytest.approx(velocities(racer, state)[2])


def test_work_balance_under_any_input():
    """dE/dt = u φ' − b (v² + v2²)."""
    rng = np.random.default_rng(8)
    for _ in range(20):
        racer = random_racer(rng)
        state = rng.normal(size=6)
        state[3] = rng.uniform(-1, 1)
        u = rng.normal()
        dx = racer.rhs(state, [u])
        eps = 1e-6
        rate = (racer.energy(state + eps * dx) - racer.energy(state - eps * dx)) / (2 * eps)
        assert rate == pytest.approx(u * state[5] - racer.dissipation(state), rel=1e-6, abs=1e-9)


def test_energy_conserved_when_free():
    racer = RollerRacer()
    for x0 in ([0, 0, 0, -0.2, 1.0, 0.2], [0, 0, 0, -0.1, 2.0, 0.1]):
        _, states = Simulation(racer, 'dynamic', 1e-3, x0).run(30.0, every=100)
        assert np.max(np.abs(states[:, 3])) < racer.phi_limit  # no stop reached
        assert states[0, 3] < 0 < states[-1, 3]  # crosses phi = 0
        energies = np.array([racer.energy(x) for x in states])
        assert np.max(np.abs(energies / energies[0] - 1)) < 1e-9


def test_work_balance_over_a_long_run_crossing_phi_zero_many_times():
    """Free handlebar motion relaxes (φ' → 0, no oscillation about φ = 0), so the
    long-run check drives it: a PD torque tracking 0.4 sin(2t), held over each step,
    does the work Σ u_k Δφ_k exactly, and E(T) − E(0) must equal it."""
    racer = RollerRacer()
    sim = Simulation(racer, 'dynamic', 1e-3, [0, 0, 0, 0, 0.3, 0])
    work, crossings, widest, energy0 = 0.0, 0, 0.0, racer.energy(sim.state)
    for k in range(60000):
        phi_before, phi_dot = sim.state[3], sim.state[5]
        sim.command = np.array([0.5 * (0.4 * math.sin(2.0 * k * sim.dt) - phi_before)
                                - 0.05 * phi_dot])
        sim.step()
        work += sim.command[0] * (sim.state[3] - phi_before)
        crossings += (phi_before < 0) != (sim.state[3] < 0)
        widest = max(widest, abs(sim.state[3]))
    assert widest < racer.phi_limit and crossings > 30
    assert racer.energy(sim.state) - energy0 == pytest.approx(work, rel=1e-10)


def test_gait_locomotes_in_the_direction_set_by_the_geometry():
    """From rest, φ = A sin(Ω t) with A = 0.5, Ω = 2 rad/s: net motion whose sign is
    that of I2 d1 − I1 d2 (the coupling in Mt); without drag the speed keeps growing."""
    for params in (dict(), dict(d1=0.2, d2=0.5), dict(inertia_body1=0.01, inertia_body2=0.2)):
        racer = RollerRacer(**params)
        times, states = Simulation(racer, 'shape', 2e-3, np.zeros(6)).run(30.0, every=50)
        coupling = racer.inertia_body2 * racer.d1 - racer.inertia_body1 * racer.d2
        mean_speed = np.mean(states[:, 4])
        assert np.sign(mean_speed) == np.sign(coupling) and abs(mean_speed) > 0.01
        assert np.all(np.abs(states[:, 3] - 0.5 * np.sin(2 * times)) < 1e-12)
        early, late = np.mean(states[:100, 4]), np.mean(states[-100:, 4])  # 0-10 s, 20-30 s
        assert abs(late) > 3 * abs(early)  # about linear growth would give 5


def test_wheel_damping_gives_a_steady_speed():
    racer = RollerRacer(wheel_damping=0.1)
    _, states = Simulation(racer, 'shape', 2e-3, np.zeros(6)).run(60.0, every=50)
    window = int(2 * math.pi / 2.0 / (50 * 2e-3))  # one gait period
    mean_early = np.mean(states[-3 * window:-2 * window, 4])
    mean_late = np.mean(states[-window:, 4])
    assert mean_late > 0 and mean_late == pytest.approx(mean_early, rel=0.02)


def test_gait_torque_reproduces_the_gait_in_dynamic_mode():
    racer = RollerRacer(wheel_damping=0.2)
    rng = np.random.default_rng(9)
    for _ in range(10):
        t = rng.uniform(0, 10)
        state = rng.normal(size=6)
        state[3], state[5], phi_ddot = racer.gait(t)
        u = racer.applied_efforts('shape', t, state, None)
        dx = racer.rhs(state, u)
        assert dx[5] == pytest.approx(phi_ddot, abs=1e-10)
        assert dx[4] == pytest.approx(racer.shape_rhs(t, state)[4], abs=1e-10)


def test_joint_limit_is_a_plastic_stop():
    racer = RollerRacer()
    sim = Simulation(racer, 'dynamic', 1e-3, [0, 0, 0, 0, 0.5, 0])
    sim.command = np.array([0.05])
    energies, phis = [], []
    for _ in range(5000):
        sim.step()
        energies.append(racer.energy(sim.state))
        phis.append(sim.state[3])
    assert max(phis) == pytest.approx(racer.phi_limit)
    assert np.all(np.array(phis) <= racer.phi_limit)
    assert sim.state[5] == 0.0  # held against the stop by the torque
    # the impact: momentum conjugate to v kept, φ' removed, energy can only drop
    state = np.array([0, 0, 0, racer.phi_limit + 1e-4, 0.7, 0.9])
    after = racer.constrain('dynamic', 0.0, state, np.zeros(1))
    assert after[5] == 0.0 and racer.energy(after) < racer.energy(state)


@pytest.mark.parametrize('bad, words', [
    (dict(d1=1.0, d2=0.1, phi_limit=1.7), 'jack-knife'),
    (dict(gait_amplitude=1.5, phi_limit=1.2), 'gait_amplitude'),
    (dict(wheel_damping=-1.0), 'wheel_damping'),
])
def test_inconsistent_parameters_are_refused(bad, words):
    with pytest.raises(ValueError, match=words):
        RollerRacer(**bad)
