"""The rolling ball (Bloch §1.9), in process: the equations against Lagrange–d'Alembert in
Euler angles derived here, and the text's results (DESIGN §6).

The integrations are the simulator's own: the generated RK4 step with the quaternion
normalised after each step (``Simulation``), dt = 1e-3 s unless said otherwise (the
error-controlled integrator is not there yet). Every expected value is computed here
from the state with scipy's rotations and the formulas of the text, never by the model.
"""

import math

import numpy as np
import pytest
import sympy as sp
from scipy.spatial.transform import Rotation

from nh_sim.integrators import PAIRS
from nh_sim.models.rolling_ball import RollingBall
from nh_sim.simulation import Simulation

E3 = np.array([0.0, 0.0, 1.0])


def matrix(state):
    return Rotation.from_quat(np.roll(state[2:6], -1)).as_matrix()  # scipy: (x, y, z, w)


def centre_velocity(ball, state):
    """ṙ of rolling: the contact point r − a e₃ moves with the plate (Ω̃ e₃ × r)."""
    omega = matrix(state) @ state[6:9]
    r = np.array([state[0], state[1], 0.0])
    return -np.cross(omega, -ball.radius * E3) + ball.plate_rate * np.cross(E3, r)


def integrals(ball, state):
    """T, c = e₃ᵀ𝕁ω (1.9.6), K = 𝕁ω + m a e₃ × ṙ (about the contact point)."""
    p, body = matrix(state), state[6:9]
    momentum = p @ (np.asarray(ball.inertia) * body)
    v = centre_velocity(ball, state)
    energy = 0.5 * (ball.mass * v @ v + body @ (np.asarray(ball.inertia) * body))
    return energy, momentum[2], momentum + ball.mass * ball.radius * np.cross(E3, v)


def random_start(rng, ball, position=1.0, speed=1.0, spin=1.0):
    """A random attitude, the centre within ``position`` of the origin, rolling at up to
    ``speed`` (m/s) and spinning at up to ``spin`` (rad/s) about the vertical: Ω = Pᵀω,
    ω solving the rolling condition for ṙ."""
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    r = rng.uniform(-position, position, 2)
    v = rng.uniform(-speed, speed, 2) - ball.plate_rate * np.array([-r[1], r[0]])
    omega = np.array([-v[1] / ball.radius, v[0] / ball.radius, rng.uniform(-spin, spin)])
    state = np.concatenate([r, q, [0.0, 0.0, 0.0]])
    state[6:9] = matrix(state).T @ omega
    return state


def on_the_circle(expression, angles):
    """``expression`` (a polynomial in the sines and cosines of ``angles``) with sin²
    replaced by 1 − cos² until none is left: a short form, quickly."""
    expression = sp.expand(expression)
    for angle in angles:
        while expression.has(sp.sin(angle)**2):
            expression = sp.expand(expression.subs(sp.sin(angle)**2, 1 - sp.cos(angle)**2))
    return expression


class EulerAngleBall:
    """Lagrange–d'Alembert (1.3.6) of the ball in q = (x, y, ψ, θ, φ), P = Rz(ψ) Ry(θ)
    Rx(φ): L = ½ m |ṙ|² + ½ Ωᵀ J Ω with Ω̂ = Pᵀ ∂P/∂t, the affine constraints
    ṙ + ω × (−a e₃) − Ω̃ e₃ × r = 0 (first two rows), forces u at the centre:
    M q̈ − Aᵀλ = Q + ∂L/∂q − (∂p/∂q) q̇,  A q̈ = −d/dt(A) q̇ − ḃ."""

    def __init__(self):
        m, a, j1, j2, j3, w, u1, u2 = sp.symbols('m a J1 J2 J3 W u1 u2', real=True)
        q = sp.symbols('x y psi theta phi', real=True)
        qd = sp.symbols('xd yd psid thetad phid', real=True)
        psi, theta, phi = q[2:]
        p = sp.rot_axis3(-psi) * sp.rot_axis2(-theta) * sp.rot_axis1(-phi)  # sympy: passive
        body = sp.zeros(3, 1)
        for angle, rate in zip(q[2:], qd[2:]):
            generator = p.T * p.diff(angle)  # skew: its axial vector, simplified
            axial = [on_the_circle(generator[i, j], q[2:]) for i, j in ((2, 1), (0, 2), (1, 0))]
            body += sp.Matrix(axial) * rate
        self.euler_rates = sp.lambdify(q[2:], body.jacobian(qd[2:]), 'numpy')
        self.matrix = sp.lambdify(q[2:], p, 'numpy')
        omega = p * body
        lagrangian = (m * (qd[0]**2 + qd[1]**2) + j1 * body[0]**2 + j2 * body[1]**2
                      + j3 * body[2]**2) / 2
        r = sp.Matrix([q[0], q[1], 0])
        contact = (sp.Matrix([qd[0], qd[1], 0]) + omega.cross(sp.Matrix([0, 0, -a]))
                   - w * sp.Matrix([0, 0, 1]).cross(r))
        constraint = sp.Matrix(contact[:2])
        a_matrix = constraint.jacobian(qd)
        qv, qdv = sp.Matrix(q), sp.Matrix(qd)
        momentum = sp.Matrix([sp.diff(lagrangian, v) for v in qd])
        rest = (sp.Matrix([u1, u2, 0, 0, 0]) + sp.Matrix([sp.diff(lagrangian, c) for c in q])
                - momentum.jacobian(q) * qdv)
        drift = constraint.jacobian(q) * qdv  # d/dt of A q̇ + b at fixed q̈
        symbols = (m, a, j1, j2, j3, w, u1, u2, *q, *qd)
        self.functions = [sp.lambdify(symbols, e, 'numpy', cse=True)
                          for e in (momentum.jacobian(qd), rest, a_matrix, drift, constraint)]
        qdd = sp.symbols('xdd ydd psidd thetadd phidd', real=True)
        body_dot = body.jacobian(q) * sp.Matrix(qd) + body.jacobian(qd) * sp.Matrix(qdd)
        self.body_rate = sp.lambdify((*q, *qd, *qdd), body_dot, 'numpy', cse=True)  # Ω'

    def accelerations(self, values, q, qd):
        mass, rest, a, drift, _ = (np.atleast_2d(np.array(f(*values, *q, *qd), dtype=float))
                                   for f in self.functions)
        block = np.zeros((7, 7))
        block[:5, :5], block[:5, 5:], block[5:, :5] = mass, -a.T, a
        return np.linalg.solve(block, np.concatenate([rest.ravel(), -drift.ravel()]))[:5]


@pytest.fixture(scope='module')
def euler():
    return EulerAngleBall()


def test_equations_equal_lagrange_dalembert_in_euler_angles(euler):
    """At 300 random states, parameter sets and forces (plate turning or not): the centre's
    velocity, Ω' and the quaternion's rate (through Ṗ = P Ω̂) of the generated equations
    equal those of the Euler-angle derivation."""
    rng = np.random.default_rng(19)
    worst = 0.0
    checked = 0
    while checked < 300:
        ball = RollingBall(mass=rng.uniform(0.5, 3), radius=rng.uniform(0.05, 1),
                           inertia=tuple(rng.uniform(0.01, 1, 3)),
                           plate_rate=rng.uniform(-2, 2) * (rng.uniform() < 0.7))
        state = random_start(rng, ball, speed=2.0, spin=5.0)
        psi, theta, phi = Rotation.from_matrix(matrix(state)).as_euler('ZYX')
        if abs(math.cos(theta)) < 0.2:
            continue  # near the angles' singularity
        checked += 1
        u = rng.normal(size=2)
        angles = (psi, theta, phi)
        assert np.allclose(euler.matrix(*angles), matrix(state), atol=1e-12)
        angle_rates = np.linalg.solve(euler.euler_rates(*angles), state[6:9])
        values = (ball.mass, ball.radius, *ball.inertia, ball.plate_rate, *u)
        q = (state[0], state[1], *angles)
        # the centre's velocity the constraints leave (A's first columns are the identity)
        residual = euler.functions[4](*values, *q, 0.0, 0.0, *angle_rates)
        qd = np.array([*(-np.ravel(residual)), *angle_rates])
        qdd = euler.accelerations(values, q, qd)
        expected_omega_dot = np.ravel(euler.body_rate(*q, *qd, *qdd))
        rates = np.array(ball.rates(state.tolist(), u.tolist()))
        scale = max(1.0, np.max(np.abs(expected_omega_dot)))
        worst = max(worst, np.max(np.abs(rates[6:9] - expected_omega_dot)) / scale,
                    np.max(np.abs(rates[:2] - qd[:2])) / max(1.0, np.max(np.abs(qd[:2]))))
        # Ṗ = P Ω̂ from the quaternion's rate: dP/dt = Σ ∂P/∂q_i q̇_i
        h = 1e-7
        quaternion = state[2:6]
        moved = [Rotation.from_quat(np.roll(quaternion + s * h * rates[2:6], -1)).as_matrix()
                 for s in (1, -1)]
        p_dot = (moved[0] - moved[1]) / (2 * h)
        w1, w2, w3 = state[6:9]
        hat = np.array([[0, -w3, w2], [w3, 0, -w1], [-w2, w1, 0]])
        assert np.max(np.abs(p_dot - matrix(state) @ hat)) < 1e-6 * max(1, np.abs(hat).max())
        assert abs(quaternion @ rates[2:6]) < 1e-12 * np.abs(rates[2:6]).max() + 1e-15
    print(f'largest relative deviation from the Euler-angle equations: {worst:.1e}')
    assert worst < 1e-11  # rounding, through the angles' conversions


def test_the_homogeneous_ball_moves_as_a_point_mass_with_reduced_force():
    """(1.9.13): m ẍ = a²/(a² + k²) u — constant forces for 10 s from a rolling, spinning
    start (|Ω| ≈ 10 rad/s): the centre within 1e-9 m of the parabola (dt = 5e-4 s)."""
    m, a, k2 = 2.0, 0.1, 0.4 * 0.01  # a solid ball: k² = 2a²/5
    ball = RollingBall(mass=m, radius=a, inertia=(m * k2,) * 3)
    rng = np.random.default_rng(3)
    start = random_start(rng, ball)
    u = np.array([0.3, -0.2])
    sim = Simulation(ball, 'dynamic', 5e-4, start)  # 1e-3 s: 1.4e-9 m (RK4's h⁴)
    sim.command = u
    times, states = sim.run(10.0, every=200)
    v0 = centre_velocity(ball, start)[:2]
    expected = (start[:2] + np.outer(times, v0)
                + 0.5 * np.outer(times**2, a * a / (a * a + k2) * u / m))
    error = np.max(np.abs(states[:, :2] - expected))
    print(f'homogeneous ball, 10 s of constant force: {error:.1e} m from (1.9.13)')
    assert error < 1e-9


def test_the_chaplygin_ball_keeps_its_integrals():
    """The inhomogeneous ball on the fixed plane, free, 60 s: the energy, c = e₃ᵀ𝕁ω
    (1.9.6) and K = 𝕁ω + m a² n × (ω × n) within 1e-10 relative; /diagnostics' values
    (the model's ``conserved``) are those computed here."""
    ball = RollingBall(mass=1.0, radius=0.1, inertia=(0.003, 0.004, 0.005))
    start = random_start(np.random.default_rng(7), ball, speed=0.2, spin=2.0)
    sim = Simulation(ball, 'dynamic', 1e-3, start)
    _, states = sim.run(60.0, every=1000)
    energy0, c0, k0 = integrals(ball, start)
    omega0 = matrix(start) @ start[6:9]
    n = E3
    assert np.allclose(k0, matrix(start) @ (np.asarray(ball.inertia) * start[6:9])
                       + ball.mass * ball.radius**2 * np.cross(n, np.cross(omega0, n)))
    worst = np.zeros(3)
    for state in states:
        energy, c, k = integrals(ball, state)
        worst = np.maximum(worst, [abs(energy - energy0) / energy0, abs(c - c0) / abs(c0),
                                   np.linalg.norm(k - k0) / np.linalg.norm(k0)])
        reported = ball.conserved(state)
        assert reported['spin_momentum'] == pytest.approx(c, rel=1e-12)
        assert [reported[f'contact_momentum_{i}'] for i in 'xyz'] == pytest.approx(k, rel=1e-12)
        assert reported['plate_frame_energy'] == pytest.approx(energy, rel=1e-12)
        assert ball.energy(state.tolist()) == pytest.approx(energy, rel=1e-12)
    print(f'60 s: energy {worst[0]:.1e}, c {worst[1]:.1e}, K {worst[2]:.1e} relative')
    assert np.all(worst < 1e-10)
    assert np.linalg.norm(states[-1, 6:9] - start[6:9]) > 0.1  # it did tumble


def test_on_a_turning_plate_the_contact_momentum_and_plate_energy_are_kept():
    """The inhomogeneous ball on a plate at Ω̃ = 1.5 rad/s, 10 s: K = 𝕁ω + m a e₃ × ṙ, c
    and the energy in the plate's frame are kept (1e-10 relative), the inertial energy is
    not (the plate does work), and the contact point never slips on the plate."""
    ball = RollingBall(mass=1.0, radius=0.3, inertia=(0.03, 0.04, 0.05), plate_rate=1.5)
    start = random_start(np.random.default_rng(8), ball, position=0.3, speed=0.2, spin=2.0)
    sim = Simulation(ball, 'dynamic', 1e-3, start)
    _, states = sim.run(10.0, every=100)

    def kept(state):
        energy, c, k = integrals(ball, state)
        p, w = matrix(state), ball.plate_rate
        r, v = np.array([state[0], state[1], 0.0]), centre_velocity(ball, state)
        relative = v - w * np.cross(E3, r)
        spin = p @ state[6:9] - w * E3
        inertia = p @ np.diag(ball.inertia) @ p.T
        plate = 0.5 * (ball.mass * relative @ relative + spin @ inertia @ spin
                       - ball.mass * w * w * (r @ r) - w * w * inertia[2, 2])
        return energy, np.array([c, *k, plate])

    energy0, kept0 = kept(start)
    energies = []
    for state in states:
        energy, values = kept(state)
        energies.append(energy)
        assert np.abs(values[-1] - kept0[-1]) <= 1e-10 * abs(kept0[-1])
        assert np.linalg.norm(values[:-1] - kept0[:-1]) <= 1e-10 * np.linalg.norm(kept0[:-1])
        assert ball.conserved(state)['plate_frame_energy'] == pytest.approx(values[-1],
                                                                             rel=1e-12)
        rates = ball.rates(state.tolist(), [0.0, 0.0])
        contact = (np.array([rates[0], rates[1], 0.0])
                   + np.cross(matrix(state) @ state[6:9], -ball.radius * E3)
                   - ball.plate_rate * np.cross(E3, [state[0], state[1], 0.0]))
        assert np.max(np.abs(contact)) < 1e-12
    assert np.ptp(energies) > 1e-3 * energy0


def test_the_homogeneous_ball_on_a_turning_plate_runs_on_a_circle():
    """(1.9.17)–(1.9.19): the centre's velocity turns at α = k²Ω̃/(a² + k²) with the plate
    (the text's (1.9.17) misprints its sign, see nh_sim/models/rolling_ball.py), so
    x = A cos αt + B sin αt + C: within 1e-9 m over 60 s, and on the circle of radius
    |ṙ(0)|/α about C for 600 s (dt = 0.01 s: within 1e-6 m)."""
    m, a, k2, rate = 1.0, 0.5, 0.4 * 0.25, 1.0
    alpha = k2 * rate / (a * a + k2)
    ball = RollingBall(mass=m, radius=a, inertia=(m * k2,) * 3, plate_rate=rate)
    start = random_start(np.random.default_rng(5), ball, position=0.3, speed=0.05)
    v0 = centre_velocity(ball, start)[:2]
    centre = start[:2] + np.array([-v0[1], v0[0]]) / alpha  # C: ṙ = α e₃ × (r − C)

    def expected(t):
        turn = np.stack([np.cos(alpha * t), np.sin(alpha * t)], axis=1)
        radial = (start[:2] - centre)
        return centre + turn[:, :1] * radial + turn[:, 1:] * np.array([-radial[1], radial[0]])

    times, states = Simulation(ball, 'dynamic', 1e-3, start).run(60.0, every=100)
    error = np.max(np.abs(states[:, :2] - expected(times)))
    print(f'turning plate, 60 s: {error:.1e} m from x = A cos αt + B sin αt + C')
    assert error < 1e-9
    _, states = Simulation(ball, 'dynamic', 1e-2, start).run(600.0, every=100)
    radius = np.linalg.norm(v0) / alpha
    spread = np.max(np.abs(np.linalg.norm(states[:, :2] - centre, axis=1) - radius))
    print(f'600 s: |r - C| within {spread:.1e} m of |v|/α = {radius:.3f} m')
    assert spread < 1e-6


def test_states_off_the_sphere_are_refused_and_steps_stay_on_it():
    ball = RollingBall()
    bad = ball.default_state()
    bad[2] = 1.1
    assert 'unit norm' in ball.state_problem(bad)
    sim = Simulation(ball, 'dynamic', 0.05, random_start(np.random.default_rng(1), ball, 5))
    _, states = sim.run(5.0)
    assert np.max(np.abs(np.linalg.norm(states[:, 2:6], axis=1) - 1)) < 1e-15


def test_a_new_plate_rate_keeps_the_momentum_about_the_contact_point():
    """plate_rate changed at run time (Simulation.model, as the node does): the position,
    the attitude and K are kept (the plate's impulse acts at the contact point), and
    the ball rolls on the plate at its new rate."""
    ball = RollingBall(inertia=(0.003, 0.004, 0.005))
    sim = Simulation(ball, 'dynamic', 1e-3, random_start(np.random.default_rng(2), ball))
    sim.run(0.5)
    before = sim.state
    sim.model = ball.with_parameters(plate_rate=2.0)
    after = sim.state
    assert np.array_equal(after[:6], before[:6])
    assert np.allclose(integrals(sim.model, after)[2], integrals(ball, before)[2],
                       rtol=1e-12, atol=1e-15)
    assert not np.allclose(after[6:9], before[6:9])
    rates = sim.model.rates(after.tolist(), [0.0, 0.0])
    assert np.allclose(rates[:2], centre_velocity(sim.model, after)[:2], rtol=1e-12)


@pytest.mark.parametrize('method', ['dopri5', 'dop853'])
def test_the_fused_pairs_agree_with_the_generic_pairs_over_the_generated_rates(method):
    """The generated pairs (stages inline) against nh_sim.integrators' generic ones over
    the ball's generated rates, pushed and on a turning plate: new state, last stage
    (FSAL) and error norm, within rounding."""
    rng, largest = np.random.default_rng(4), 0.0
    for _ in range(20):
        ball = RollingBall(inertia=tuple(rng.uniform(0.002, 0.006, 3)),
                           plate_rate=rng.uniform(-2, 2))
        x, u = random_start(rng, ball, spin=3.0).tolist(), rng.normal(size=2).tolist()
        k1 = list(ball.rates(x, u))
        fused = ball.pair('dynamic', 1e-8, 1e-8, method)
        generic = PAIRS[method](ball.rate_field('dynamic'), 1e-8, 1e-8)
        (a, ka, ea), (b, kb, eb) = (pair(0.0, x, u, 0.05, k1) for pair in (fused, generic))
        assert eb > 0.0 and fused is not generic
        assert np.allclose(a, b, rtol=1e-14, atol=1e-14)
        assert np.allclose(ka, kb, rtol=1e-13, atol=1e-13)
        # sums of cancelling terms (weights up to 5.8 on rates of order 1) over scales of
        # 1e-8: rounding of some 1e-7 in the scaled estimates
        assert ea == pytest.approx(eb, rel=1e-7, abs=1e-6)
        largest = max(largest, eb)
    assert largest > 1.0  # steps rejected among them: norms of the size that decides
