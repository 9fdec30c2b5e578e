"""Oracles of the Toda lattice (Bloch §1.13) against nh_sim.models.TodaLattice.

The generated equations of every size against the hand-written ones (test/oracles.py)
at 1000 random states, Hamilton's equations re-derived from H with sympy, the Lax
form (1.13.3) of the Flaschka variables (1.13.2), H = 2 tr L², the spectrum of L
conserved, the explicit solution (1.13.5) and the scattering: the velocities tend to
−2 × the eigenvalues of L(0), sorted.
"""

import numpy as np
import pytest
import sympy as sp
from scipy.linalg import expm

import oracles
from nh_sim.integrators import dopri5_pair_floats, rk4_step_floats
from nh_sim.mechanics.systems import TODA_SIZES
from nh_sim.models import TodaLattice
from nh_sim.models.toda import LongTodaLattice
from nh_sim.simulation import Simulation

SCATTERING = [-2.0, -0.5, 0.5, 2.0, 1.5, 0.3, -0.2, -1.0]  # config/toda_sim.yaml


def lattice(n):
    return TodaLattice.of_size(n)()


def scaled_difference(a, b):
    """|a − b| / max(1, |b|), the largest entry (test/test_declared.py's measure)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    assert a.shape == b.shape
    return float(np.max(np.abs(a - b) / np.maximum(1.0, np.abs(b))))


@pytest.mark.parametrize('n', TODA_SIZES)
def test_generated_equations_agree_with_the_hand_written(n):
    """At 1000 random states (positions spread over ±3, far from the origin too:
    exp(x_k − x_{k+1}) is generated whole, not as exp(x_k)·exp(−x_{k+1})): the rates,
    H, the fused RK4 step and the fused Dormand–Prince pair (new state, last stage,
    error norm) against the hand-written lattice, to 1e-12 scaled."""
    model, hand = lattice(n), LongTodaLattice.of_size(n)()
    field = lambda t, y, v: hand.rates(y, v)  # noqa: E731
    step, fused = model.stepper('dynamic', 1e-3), model.pair('dynamic', 1e-6, 1e-6)
    generic = dopri5_pair_floats(field, 1e-6, 1e-6)
    rng = np.random.default_rng(40 + n)
    worst = 0.0
    for i in range(1000):
        x = np.concatenate([rng.uniform(-3, 3, n) + (800.0 if i % 10 == 0 else 0.0),
                            rng.normal(size=n)]).tolist()
        worst = max(worst, scaled_difference(model.rates(x, []), hand.rates(x, [])),
                    scaled_difference(model.energy(x), hand.energy(x)),
                    scaled_difference(step(0.0, x, []), rk4_step_floats(field, 0.0, x, [], 1e-3)))
        k1 = list(hand.rates(x, []))
        (a, ka, ea), (b, kb, eb) = (pair(0.0, x, [], 0.01, k1) for pair in (fused, generic))
        worst = max(worst, scaled_difference(a, b), scaled_difference(ka, kb),
                    abs(ea - eb) / max(eb, 1.0) * 1e-3)  # the norm: to 1e-9
    print(f'n={n}: worst scaled difference {worst:.1e}')
    assert worst <= 1e-12


@pytest.mark.parametrize('n', [2, 3, 4, 6])
def test_equations_are_hamiltons_for_the_hamiltonian_of_the_text(n):
    """(1.13.1): x' = ∂H/∂y, y' = −∂H/∂x for H = ½ Σ y² + Σ exp(x_k − x_{k+1})."""
    x = sp.symbols(f'x1:{n + 1}')
    y = sp.symbols(f'y1:{n + 1}')
    hamiltonian = sum(v**2 for v in y) / 2 + sum(sp.exp(x[k] - x[k + 1]) for k in range(n - 1))
    field = sp.lambdify([*x, *y], [sp.diff(hamiltonian, v) for v in y]
                        + [-sp.diff(hamiltonian, v) for v in x])
    energy = sp.lambdify([*x, *y], hamiltonian)
    model = lattice(n)
    rng = np.random.default_rng(n)
    for _ in range(50):
        state = rng.normal(scale=2.0, size=2 * n)
        np.testing.assert_allclose(model.rates(list(state), []), field(*state),
                                   rtol=1e-13, atol=1e-13)
        assert model.energy(state) == pytest.approx(energy(*state), rel=1e-13)


@pytest.mark.parametrize('n', [2, 4, 5])
def test_flaschka_variables_obey_the_lax_equation(n):
    """(1.13.2)-(1.13.3): with a, b of the state, a' = a (b_{k+1} − b_k),
    b' = 2 (a_k² − a_{k−1}²), i.e. L' = BL − LB; and H = 2 tr L²."""
    model = lattice(n)
    rng = np.random.default_rng(10 + n)
    for _ in range(50):
        state = rng.normal(size=2 * n)
        rates = np.array(model.rates(list(state), []))
        a, b = model.flaschka(state)
        # L' by the chain rule through (1.13.2), from the rates of x and y
        a_dot = a * 0.5 * (rates[:n - 1] - rates[1:n])
        b_dot = -0.5 * rates[n:]
        padded = np.concatenate([[0.0], a, [0.0]])  # a_0 = a_n = 0
        np.testing.assert_allclose(a_dot, a * (b[1:] - b[:-1]), rtol=1e-12, atol=1e-14)
        np.testing.assert_allclose(b_dot, 2 * (padded[1:]**2 - padded[:-1]**2), rtol=1e-12,
                                   atol=1e-14)
        lax, partner = model.lax_pair(state)
        lax_dot = np.diag(b_dot) + np.diag(a_dot, 1) + np.diag(a_dot, -1)
        np.testing.assert_allclose(lax_dot, partner @ lax - lax @ partner, atol=1e-12)
        assert model.energy(state) == pytest.approx(2 * np.trace(lax @ lax), rel=1e-13)


@pytest.mark.parametrize('n', [4, 6])
def test_energy_and_the_spectrum_of_l_are_conserved(n):
    model = lattice(n)
    rng = np.random.default_rng(20 + n)
    state = np.concatenate([np.sort(rng.uniform(-3, 3, n)), rng.normal(size=n)])
    spectrum = np.linalg.eigvalsh(model.lax_pair(state)[0])
    _, states = Simulation(model, 'dynamic', 1e-3, state).run(20.0, every=100)
    energies = np.array([model.energy(x) for x in states])
    spectra = np.array([np.linalg.eigvalsh(model.lax_pair(x)[0]) for x in states])
    print(f'n={n}: energy drift {np.ptp(energies):.1e}, '
          f'eigenvalues {np.max(np.abs(spectra - spectrum)):.1e}')
    assert np.ptp(energies) < 1e-9
    assert np.max(np.abs(spectra - spectrum)) < 1e-9


def test_the_flow_is_the_explicit_solution_1_13_5():
    """L(t) from the QR (Gram–Schmidt) factor k of exp(t L0). With B and L of (1.13.3)
    (L' = BL − LB) the flow is kᵀ L0 k; the text's k L0 kᵀ is the flow of −B
    (it misses the simulated L(3) by 0.85 here)."""
    model = TodaLattice()
    lax0 = model.lax_pair(SCATTERING)[0]
    sim = Simulation(model, 'dynamic', 1e-3, SCATTERING)
    for t in (0.5, 1.5, 3.0):
        sim.run(t - sim.time)
        k, u = np.linalg.qr(expm(t * lax0))
        k = k * np.sign(np.diag(u))  # Gram–Schmidt: u has a positive diagonal
        np.testing.assert_allclose(model.lax_pair(sim.state)[0], k.T @ lax0 @ k, atol=1e-10)
    assert np.max(np.abs(model.lax_pair(sim.state)[0] - k @ lax0 @ k.T)) > 0.5


@pytest.mark.parametrize('n', [3, 4, 7])
def test_asymptotic_velocities_are_minus_twice_the_eigenvalues_of_l0_sorted(n):
    """Scattering: a_k → 0, L → diag(b) with the spectrum of L(0), so y(∞) = −2 eig L(0),
    increasing along the lattice (particle 1 slowest)."""
    model = lattice(n)
    middle = np.arange(n) - 0.5 * (n - 1)  # spread out and running into each other
    state = np.array(SCATTERING) if n == 4 else np.concatenate([2 * middle, -0.8 * middle])
    prediction = np.sort(-2 * np.linalg.eigvalsh(model.lax_pair(state)[0]))
    sim = Simulation(model, 'dynamic', 1e-3, state)
    errors = {}
    for horizon in (20.0, 40.0):
        sim.run(horizon - sim.time)
        errors[horizon] = np.max(np.abs(sim.state[n:] - prediction))
    print(f'n={n}: |y(t) + 2 eig L(0)| at t=20: {errors[20.0]:.1e}, t=40: {errors[40.0]:.1e}')
    assert errors[20.0] < 1e-4 and errors[40.0] < 1e-10  # exponentially closer
    assert np.all(np.diff(sim.state[:n]) > 0)  # the particles in lattice order


def test_the_family_has_one_class_per_size_and_refuses_other_sizes():
    assert TodaLattice.of_size(4) is TodaLattice
    six = TodaLattice.of_size(6)
    assert six is TodaLattice.of_size(6) and six.of_size(3) is TodaLattice.of_size(3)
    assert six.state_names == tuple(f'x_{k}' for k in range(1, 7)) + tuple(
        f'y_{k}' for k in range(1, 7))
    assert six.joint_names == tuple(f'particle_{k}' for k in range(1, 7))
    assert not six.has_pose() and six().outputs(np.arange(12.0)).joint_velocities == tuple(
        np.arange(6.0, 12.0))
    assert max(TODA_SIZES) == 8 and TodaLattice.size_parameter.high == 64
    assert not issubclass(TodaLattice.of_size(8), LongTodaLattice)  # a generated module each
    long = TodaLattice.of_size(64)  # beyond them: (1.13.1) written out
    assert issubclass(long, LongTodaLattice) and long is TodaLattice.of_size(64)
    assert long.state_names[-1] == 'y_64' and long.joint_names[-1] == 'particle_64'
    for bad in (1, 65, 4.0, True):
        with pytest.raises(ValueError, match='particles'):
            TodaLattice.of_size(bad)
