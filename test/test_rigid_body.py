"""Oracles of the generalised rigid body on SO(n) (Bloch §1.10) against
nh_sim.models.GeneralisedRigidBody.

The Euler–Poincaré form (M = ∂l/∂Ω under the pairing (1.10.1)), Manakov's Lax equation
with parameter (1.10.6), Q in SO(n) and M skew along the flow, the Manakov integrals
conserved, Proposition 1.10.1 against an independent integration of the right-invariant
system (1.10.5), and n = 3 against Euler's equations and against satellite_sim's model
with the rotor taken out. n = 3 is generated (the declaration RIGID_BODY): its rates,
energy and step against the matrix equations (1.10.2) of MatrixRigidBody, the model of
the other n and the oracle of n = 3.
"""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from nh_sim.models import GeneralisedRigidBody, SatelliteRotor
from nh_sim.models.rigid_body import MatrixRigidBody
from nh_sim.simulation import Simulation


def body(n, **parameters):
    return GeneralisedRigidBody.of_size(n)(**parameters)


def hat(w):
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def pairing(xi, eta):
    """(1.10.1): ⟨ξ, η⟩ = −½ tr(ξη)."""
    return -0.5 * np.trace(xi @ eta)


def random_skew(rng, n, scale=1.0):
    a = rng.normal(scale=scale, size=(n, n))
    return a - a.T


def random_rotation(rng, n):
    q, r = np.linalg.qr(rng.normal(size=(n, n)))
    q = q * np.sign(np.diag(r))
    if np.linalg.det(q) < 0:
        q[:, 0] = -q[:, 0]
    return q


def random_state(rng, n):
    return np.concatenate([random_rotation(rng, n).ravel(), random_skew(rng, n).ravel()])


def random_lambda(rng, n):
    return tuple(rng.uniform(0.2, 3.0, n))


def scaled_difference(a, b):
    """|a − b| / max(1, |b|), the largest entry (test/test_declared.py's measure)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    assert a.shape == b.shape
    return float(np.max(np.abs(a - b) / np.maximum(1.0, np.abs(b))))


def test_generated_body_agrees_with_the_matrix_equations():
    """n = 3 from the declaration (Euler–Poincaré on the quaternion chart) against the
    matrix equations (1.10.2) at 1000 random states and 50 parameter sets (one Λ_i
    negative in a fifth of them): the rates (Q', M') and the energy to 1e-12 scaled; one
    RK4 step (the generated fused step on the chart, then (Q, M) of it, against RK4 on
    (Q, M) and Q's polar factor: two discretisations, equal to O(h⁵)) of 0.1 ms to 1e-12
    and of 1 ms to 1e-10."""
    rng = np.random.default_rng(7)
    worst = {'rates and energy': 0.0, 'step 0.1 ms': 0.0, 'step 1 ms': 0.0}
    for _ in range(50):
        lam = random_lambda(rng, 3)
        if rng.uniform() < 0.2:  # the text allows one negative Λ_i
            lam = (-0.5 * min(lam[1], lam[2]), lam[1], lam[2])
        ours, theirs = body(3, lambda_diagonal=lam), MatrixRigidBody(lambda_diagonal=lam)
        for _ in range(20):
            x = random_state(rng, 3)
            worst['rates and energy'] = max(
                worst['rates and energy'],
                scaled_difference(ours.rates(x.tolist(), []), theirs.rates(x, [])),
                scaled_difference(ours.energy(x.tolist()), theirs.energy(x)))
            for dt, key in ((1e-4, 'step 0.1 ms'), (1e-3, 'step 1 ms')):
                a = ours.constrain('dynamic', dt, ours.stepper('dynamic', dt)(
                    0.0, x.tolist(), []), [])
                b = theirs.constrain('dynamic', dt, theirs.stepper('dynamic', dt)(0.0, x, []), [])
                worst[key] = max(worst[key], scaled_difference(a, b))
    print('n=3 generated against the matrix equations, worst scaled differences: '
          + ', '.join(f'{key} {value:.1e}' for key, value in worst.items()))
    assert worst['rates and energy'] <= 1e-12 and worst['step 0.1 ms'] <= 1e-12
    assert worst['step 1 ms'] <= 1e-10


@pytest.mark.parametrize('n', [3, 4, 5])
def test_momentum_is_the_derivative_of_the_lagrangian_and_energy_is_l(n):
    """Euler–Poincaré (1.10.3): l(Ω) = ½⟨Ω, J(Ω)⟩, and M = J(Ω) is its gradient under
    ⟨,⟩; the model's energy is l; Ω = J⁻¹(M) inverts J."""
    rng = np.random.default_rng(n)
    for _ in range(20):
        model = body(n, lambda_diagonal=random_lambda(rng, n))
        omega = random_skew(rng, n)
        m = model.momentum(omega)
        lagrangian = lambda w: 0.5 * pairing(w, model.momentum(w))  # noqa: E731
        direction = random_skew(rng, n)
        eps = 1e-6
        slope = (lagrangian(omega + eps * direction) - lagrangian(omega - eps * direction)) \
            / (2 * eps)
        assert slope == pytest.approx(pairing(direction, m), rel=1e-7, abs=1e-9)
        np.testing.assert_allclose(model.angular_velocity(m), omega, atol=1e-12)
        state = np.concatenate([np.eye(n).ravel(), m.ravel()])
        assert model.energy(state) == pytest.approx(lagrangian(omega), rel=1e-12)


@pytest.mark.parametrize('n', [3, 4, 6])
def test_equations_are_manakovs_lax_equation_with_parameter(n):
    """(1.10.6): d/dt (M + λΛ²) = [M + λΛ², Ω + λΛ] for every λ, with M' from the model;
    and Q' = QΩ (1.10.2)."""
    rng = np.random.default_rng(10 + n)
    for _ in range(20):
        model = body(n, lambda_diagonal=random_lambda(rng, n))
        state = random_state(rng, n)
        q, m = model.attitude_and_momentum(state)
        rates = np.asarray(model.rates(state, []))
        q_dot, m_dot = rates[:n * n].reshape(n, n), rates[n * n:].reshape(n, n)
        omega = m / (np.add.outer(model.lambda_diagonal, model.lambda_diagonal))
        np.fill_diagonal(omega, 0.0)
        lam = np.diag(model.lambda_diagonal)
        for parameter in rng.normal(size=3):
            lax = m + parameter * lam @ lam
            partner = omega + parameter * lam
            np.testing.assert_allclose(m_dot, lax @ partner - partner @ lax, atol=1e-11)
        np.testing.assert_allclose(q_dot, q @ omega, atol=1e-12)


def test_three_dimensions_are_eulers_equations():
    """n = 3: hat(m)' = [hat(m), hat(ω)] is m' = m × ω with m_i = I_i ω_i,
    I_1 = Λ_2 + Λ_3, I_2 = Λ_3 + Λ_1, I_3 = Λ_1 + Λ_2 (§1.10)."""
    rng = np.random.default_rng(3)
    for _ in range(20):
        lam = np.array(random_lambda(rng, 3))
        model = body(3, lambda_diagonal=tuple(lam))
        inertia = np.array([lam[1] + lam[2], lam[2] + lam[0], lam[0] + lam[1]])
        w = rng.normal(size=3)
        state = np.concatenate([random_rotation(rng, 3).ravel(), hat(inertia * w).ravel()])
        m_dot = np.asarray(model.rates(state, []))[9:].reshape(3, 3)
        np.testing.assert_allclose(m_dot, hat(np.cross(inertia * w, w)), atol=1e-12)
        assert model.energy(state) == pytest.approx(0.5 * inertia @ w**2, rel=1e-12)
        assert model.outputs(state).angular_velocity == pytest.approx(tuple(w), abs=1e-12)


def test_manakov_integrals_are_the_coefficients_of_the_traces():
    """The coefficients of λ^j in tr (M + λΛ²)^k, read off by fitting the polynomial
    through k + 1 values of λ (independent of the model's expansion)."""
    rng = np.random.default_rng(5)
    n = 5
    model = body(n, lambda_diagonal=random_lambda(rng, n))
    state = random_state(rng, n)
    _, m = model.attitude_and_momentum(state)
    lam2 = np.diag(np.square(model.lambda_diagonal))
    integrals = model.manakov_integrals(state)
    assert set(integrals) == {(2, 0), (3, 1), (4, 0), (4, 2), (5, 1), (5, 3)}
    for k in range(2, n + 1):
        points = np.linspace(-1.0, 1.0, k + 1)
        traces = [np.trace(np.linalg.matrix_power(m + p * lam2, k)) for p in points]
        coefficients = np.linalg.solve(np.vander(points, increasing=True), traces)
        for j in range(k + 1):
            if (k, j) in integrals:
                assert integrals[(k, j)] == pytest.approx(coefficients[j], rel=1e-9, abs=1e-9)
            elif j < k:  # an odd number of M: identically zero
                assert coefficients[j] == pytest.approx(0.0, abs=1e-8)
    assert integrals[(2, 0)] == pytest.approx(np.trace(m @ m), rel=1e-12)


@pytest.mark.parametrize('n', [3, 4, 5])
def test_flow_stays_on_so_n_keeps_m_skew_and_conserves_manakov_integrals(n):
    rng = np.random.default_rng(20 + n)
    model = body(n, lambda_diagonal=random_lambda(rng, n))
    state = random_state(rng, n)
    integrals, energy = model.manakov_integrals(state), model.energy(state)
    _, states = Simulation(model, 'dynamic', 1e-3, state).run(20.0, every=200)
    orthogonality = skewness = drift = energy_drift = 0.0
    for x in states:
        q, m = model.attitude_and_momentum(x)
        orthogonality = max(orthogonality, np.max(np.abs(q.T @ q - np.eye(n))))
        assert np.linalg.det(q) > 0
        skewness = max(skewness, np.max(np.abs(m + m.T)))
        now = model.manakov_integrals(x)
        drift = max(drift, max(abs(now[key] - value) / max(1.0, abs(value))
                               for key, value in integrals.items()))
        energy_drift = max(energy_drift, abs(model.energy(x) - energy))
    print(f'n={n}: |QᵀQ − I| {orthogonality:.1e}, |M + Mᵀ| {skewness:.1e}, Manakov '
          f'integrals (relative) {drift:.1e}, energy {energy_drift:.1e}')
    assert orthogonality < 1e-14 and skewness < 1e-14
    assert drift < 1e-9 and energy_drift < 1e-10


def right_invariant_flow(model, q, m, dt, steps):
    """(1.10.5), integrated here on its own: Q_r' = Ω_r Q_r, M_r' = [Ω_r, M_r],
    Ω_r = J⁻¹(M_r), classical RK4 on the pair."""
    def field(qr, mr):
        omega = model.angular_velocity(mr)
        return omega @ qr, omega @ mr - mr @ omega
    for _ in range(steps):
        k1 = field(q, m)
        k2 = field(q + 0.5 * dt * k1[0], m + 0.5 * dt * k1[1])
        k3 = field(q + 0.5 * dt * k2[0], m + 0.5 * dt * k2[1])
        k4 = field(q + dt * k3[0], m + dt * k3[1])
        q = q + dt / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        m = m + dt / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
    return q, m


@pytest.mark.parametrize('n', [3, 4])
def test_proposition_1_10_1_left_and_right_systems(n):
    """(Q(t)ᵀ, −M(t)) of the simulated left system (1.10.2) is the solution of the
    right-invariant system (1.10.5) from (Q(0)ᵀ, −M(0)); and Ω_r = Q_r' Q_r⁻¹ = J⁻¹(M_r)."""
    rng = np.random.default_rng(30 + n)
    model = body(n, lambda_diagonal=random_lambda(rng, n))
    state = random_state(rng, n)
    q0, m0 = model.attitude_and_momentum(state)
    sim = Simulation(model, 'dynamic', 1e-3, state)
    qr, mr = q0.T, -m0
    worst = 0.0
    for _ in range(5):
        sim.run(1.0)
        qr, mr = right_invariant_flow(model, qr, mr, 1e-3, 1000)
        q, m = model.attitude_and_momentum(sim.state)
        worst = max(worst, np.max(np.abs(q.T - qr)), np.max(np.abs(-m - mr)))
    print(f'n={n}: |(Qᵀ, −M) − right-invariant solution| {worst:.1e}')
    assert worst < 1e-9
    q, m = model.attitude_and_momentum(sim.state)
    rates = np.asarray(model.rates(sim.state, []))
    qr_dot = rates[:n * n].reshape(n, n).T  # d/dt Qᵀ
    np.testing.assert_allclose(qr_dot @ q, model.angular_velocity(-m), atol=1e-12)


def test_three_dimensions_agree_with_the_satellite_without_its_rotor():
    """satellite_sim's model with J1 = J2 = 0 (no transverse rotor inertia), no torque and
    the rotor at rest in space about its axis (α' = −Ω3, so l3 = J3(Ω3 + α') = 0 forever)
    is Euler's free body with inertia (I1, I2, I3) exactly (1.9.25 with Π3 = I3 Ω3): the
    same attitude quaternion and body rates as the rigid body with I_1 = Λ_2 + Λ_3, …"""
    lam = (1.0, 2.0, 3.0)
    model = body(3, lambda_diagonal=lam)
    satellite = SatelliteRotor(inertia=(5.0, 4.0, 3.0), rotor_inertia=(0.0, 0.2))
    w0 = np.array([0.3, -0.8, 0.5])
    attitude = Rotation.from_rotvec([0.2, 0.5, -0.3])
    state = np.concatenate([attitude.as_matrix().ravel(), model.momentum(hat(w0)).ravel()])
    x, y, z, w = attitude.as_quat()
    ours = Simulation(model, 'dynamic', 1e-3, state)
    theirs = Simulation(satellite, 'dynamic', 1e-3, [w, x, y, z, *w0, 0.0, -w0[2]])
    worst = 0.0
    for _ in range(20):
        ours.run(1.0)
        theirs.run(1.0)
        a, b = model.outputs(ours.state), satellite.outputs(theirs.state)
        qa, qb = np.array(a.orientation), np.array(b.orientation)
        worst = max(worst, min(np.max(np.abs(qa - qb)), np.max(np.abs(qa + qb))),
                    np.max(np.abs(np.subtract(a.angular_velocity, b.angular_velocity))))
    print(f'n=3 against the satellite without rotor over 20 s: {worst:.1e}')
    assert worst < 1e-9


def test_states_and_parameters_outside_the_text_are_refused():
    model = body(3)
    good = model.default_state()
    assert model.state_problem(good) is None
    bad_q = good.copy()
    bad_q[:9] = np.diag([1.0, 1.0, -1.0]).ravel()  # orthogonal, det −1
    assert 'rotation' in model.state_problem(bad_q)
    bad_q[:9] = (2 * np.eye(3)).ravel()
    assert 'rotation' in model.state_problem(bad_q)
    bad_m = good.copy()
    bad_m[9 + 1] = 0.5  # M_1_2 without M_2_1
    assert 'skew' in model.state_problem(bad_m)
    with pytest.raises(ValueError, match='Λ_i \\+ Λ_j > 0'):
        body(3, lambda_diagonal=(-1.0, 0.5, 2.0))
    body(3, lambda_diagonal=(-0.5, 1.0, 2.0))  # the text allows a negative Λ_i
    with pytest.raises(ValueError, match='3 numbers'):
        body(3, lambda_diagonal=(1.0, 2.0))


def test_the_family_has_one_class_per_dimension():
    assert GeneralisedRigidBody.of_size(3) is GeneralisedRigidBody
    four = GeneralisedRigidBody.of_size(4)
    # SO(4) has no chart among the declarations' coordinate kinds: the matrix equations
    assert issubclass(four, MatrixRigidBody) and not issubclass(four, GeneralisedRigidBody)
    assert MatrixRigidBody.of_size(3) is GeneralisedRigidBody
    assert len(four.state_names) == 32 and four.state_names[16] == 'M_1_1'
    assert four.parameters[0].default == (1.0, 2.0, 3.0, 4.0)
    assert GeneralisedRigidBody.has_pose() and not four.has_pose()
    with pytest.raises(ValueError, match='dimension'):
        GeneralisedRigidBody.of_size(9)
