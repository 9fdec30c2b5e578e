"""The Whipple bicycle declared as four bodies, linearised: the benchmark of Meijaard,
Papadopoulos, Ruina & Schwab (2007, Proc. R. Soc. A 463) to its printed digits.

The printed matrices and speeds (test/bicycle_appendix_a.py) are the paper's; the same
digits are in the DynamicistToolKit (moorepants/DynamicistToolKit, dtk/bicycle.py,
``benchmark_matrices``), and sympy's own Whipple test (sympy/physics/mechanics/tests/
test_kane3.py) checks its linearisation against the same bicycle. The closed forms of the
paper's Appendix A, written out by hand in test/bicycle_appendix_a.py, are the oracle at
other parameter sets. Differences are relative to the largest entry of each matrix (or 1
for the speeds): the generated code and the closed forms sum the same terms in another
order, so they agree to a few rounding units of the largest term. The front contact, the
bicycle's holonomic constraint, lies on the ground upright whatever the parameters (the
geometry of the paper's §2), and off upright the pitch that Newton's iteration finds on
the generated constraint is the root of a height computed apart from the declaration.
"""

import math

import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar
from scipy.spatial.transform import Rotation

import bicycle_appendix_a as paper
from nh_sim.mechanics import generate, generate_bodies, systems
from nh_sim.models.bicycle_linear import DEFAULTS, PARAMETERS, LinearBicycle, problem
from nh_sim.models.bicycle_pitch import PitchSolver

BY_SYMBOL = {p.symbol: p.name for p in PARAMETERS}


def by_symbol(values):
    """The Table 1 parameters by the paper's symbols, of values by run-time name."""
    return {symbol: values[name] for symbol, name in BY_SYMBOL.items()}


def worst(a, b):
    """max |a − b| / max(1e-300, max |b|) over the entries of matrices a, b."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return float(np.max(np.abs(a - b)) / max(1e-300, np.max(np.abs(b))))


def test_generated_module_matches_its_declaration():
    """Derive the bicycle's linearisation again (about 10 s); any difference fails (run
    python -m nh_sim.mechanics.generate)."""
    path = generate.OUTPUT / f'whipple_bicycle{generate_bodies.SUFFIX}.py'
    assert path.read_text() == generate_bodies.generate(systems.WHIPPLE_BICYCLE), path


def test_the_declaration_holds_table_1():
    assert by_symbol(DEFAULTS) == paper.BENCHMARK
    assert len(PARAMETERS) == 26  # Table 1: 25 numbers of the bicycle and g


def test_benchmark_matrices_equal_the_printed_ones_to_1e_12():
    bicycle = LinearBicycle()
    errors = {}
    for name, matrix in zip(('M', 'C1', 'K0', 'K2'),
                            (bicycle.M, bicycle.C1, bicycle.K0, bicycle.K2)):
        printed = np.array(paper.PRINTED[name])
        zero = printed == 0
        assert np.all(matrix[zero] == 0), name  # the paper's zeros are exact
        errors[name] = float(np.max(np.abs(matrix[~zero] - printed[~zero]) / abs(printed[~zero])))
    print('max relative error against the printed digits:', errors)
    assert max(errors.values()) <= 1e-12, errors
    assert np.array_equal(bicycle.F, np.eye(2))  # f = (Tφ, Tδ)


def random_bicycle(rng):
    """An admissible parameter set around the benchmark: lengths and masses scaled by up
    to ×2 either way, the trail of either sign, the tilt within ±1.2 rad; each frame's
    inertia of random principal moments (the triangle inequality kept) turned about y,
    each wheel's axial moment between ½ and 2 times its diametral one; drawn again where
    the wheels would overlap."""
    def scaled(name):
        return DEFAULTS[name] * math.exp(rng.uniform(-0.7, 0.7))

    values = {name: scaled(name) for name in DEFAULTS}
    values['trail'] *= rng.choice((-1, 1))
    values['steer_axis_tilt'] = rng.uniform(-1.2, 1.2)
    for body in ('rear_frame', 'front_frame'):
        first, third = scaled(f'{body}_inertia_xx'), scaled(f'{body}_inertia_zz')
        values[f'{body}_inertia_yy'] = rng.uniform(abs(first - third), first + third)
        turn = rng.uniform(-math.pi, math.pi)
        c, s = math.cos(turn), math.sin(turn)
        values[f'{body}_inertia_xx'] = first * c * c + third * s * s
        values[f'{body}_inertia_zz'] = first * s * s + third * c * c
        values[f'{body}_inertia_xz'] = (first - third) * s * c
    for wheel in ('rear_wheel', 'front_wheel'):
        values[f'{wheel}_inertia_yy'] = values[f'{wheel}_inertia_xx'] * rng.uniform(0.5, 2)
    return values if problem(values) is None else random_bicycle(rng)


def test_generated_matrices_equal_appendix_a_at_random_parameter_sets():
    rng = np.random.default_rng(31)
    largest = 0.0
    for _ in range(200):
        values = random_bicycle(rng)
        bicycle = LinearBicycle(**values)
        for ours, theirs in zip((bicycle.M, bicycle.C1, bicycle.K0, bicycle.K2),
                                paper.matrices(by_symbol(values))):
            largest = max(largest, worst(ours, theirs))
    print(f'generated against Appendix A: worst relative difference {largest:.2e}')
    assert largest <= 1e-10


def printed_eigenvalues(v):
    m, c1, k0, k2 = (np.array(paper.PRINTED[n]) for n in ('M', 'C1', 'K0', 'K2'))
    a = np.block([[np.zeros((2, 2)), np.eye(2)],
                  [-np.linalg.solve(m, paper.BENCHMARK['g'] * k0 + v * v * k2),
                   -np.linalg.solve(m, v * c1)]])
    return np.linalg.eigvals(a)


@pytest.mark.parametrize('v', range(11))
def test_eigenvalues_agree_with_those_of_the_printed_matrices(v):
    ours, theirs = LinearBicycle().eigenvalues(v), printed_eigenvalues(v)
    for value in theirs:  # each printed eigenvalue has one of ours beside it
        nearest = ours[np.argmin(abs(ours - value))]
        assert abs(nearest - value) <= 1e-10 * max(1.0, abs(value)), (v, nearest, value)
    assert sorted(np.round(ours, 6), key=lambda z: (z.real, z.imag)) == \
        sorted(np.round(theirs, 6), key=lambda z: (z.real, z.imag))


def test_eigenvalues_at_5_m_s_are_those_the_paper_prints():
    """Meijaard et al. (2007), §5: at v = 5 m/s, the weave pair −0.775341882195 ±
    4.464867713788 i, the capsize mode −0.322866429004 and the castering −14.078389692798."""
    values = sorted(LinearBicycle().eigenvalues(5.0), key=lambda z: (z.real, z.imag))
    expected = [-14.078389692798, -0.775341882195 - 4.464867713788j,
                -0.775341882195 + 4.464867713788j, -0.322866429004]
    assert np.allclose(values, expected, rtol=0, atol=1e-11)


def test_weave_and_capsize_speeds_are_the_papers():
    weave, capsize = LinearBicycle().self_stable()
    print(f'weave {weave!r} m/s (printed {paper.WEAVE_SPEED}), capsize {capsize!r} m/s '
          f'(printed {paper.CAPSIZE_SPEED})')
    assert abs(weave - paper.WEAVE_SPEED) <= 1e-9
    assert abs(capsize - paper.CAPSIZE_SPEED) <= 1e-9
    bicycle = LinearBicycle()
    inside = [max(bicycle.eigenvalues(v).real) for v in np.linspace(weave + 1e-6, capsize - 1e-6, 50)]
    assert max(inside) < 0  # self-stable between them
    assert max(bicycle.eigenvalues(weave - 1e-3).real) > 0
    assert max(bicycle.eigenvalues(capsize + 1e-3).real) > 0


@pytest.mark.parametrize('changes, words', [
    (dict(rear_frame_mass=-85.0), 'rear frame mass mB = -85.0 kg is not positive'),
    (dict(front_wheel_mass=0.0), 'front wheel mass mF = 0.0 kg is not positive'),
    (dict(rear_frame_inertia_xz=6.0), 'rear frame inertia .* not positive definite'),
    (dict(front_frame_inertia_yy=1.0), 'front frame inertia .* triangle inequality'),
    (dict(rear_wheel_inertia_yy=0.13), 'rear wheel inertia .* triangle inequality'),
    (dict(wheelbase=0.6), 'front wheel cannot touch the ground'),
    (dict(front_wheel_radius=-0.35), 'wheel radii'),
    (dict(steer_axis_tilt=math.pi / 2), 'steer axis tilt'),
    (dict(front_frame_com_z=0.1), 'front frame mass centre is not above the ground'),
    (dict(trail=math.nan), 'trail .* finite number'),
])
def test_a_parameter_set_that_is_not_a_bicycle_is_refused_with_its_reason(changes, words):
    with pytest.raises(ValueError, match=words):
        LinearBicycle(**changes)
    assert problem({**DEFAULTS, **changes}) is not None


def test_a_thin_disk_on_the_triangle_bound_is_a_bicycle():
    LinearBicycle(rear_wheel_inertia_yy=2 * DEFAULTS['rear_wheel_inertia_xx'])


def test_the_bicycles_front_contact_is_on_the_ground_upright_at_any_parameters():
    assert systems.WHIPPLE_BICYCLE.dependent == ('pitch',)
    rng = np.random.default_rng(1)
    for _ in range(50):
        solver = PitchSolver(**random_bicycle(rng))
        assert abs(solver.residual(0.0, 0.0, 0.0)[0]) < 1e-15
        # and it leaves the ground when the frame pitches with the front wheel on it
        assert abs(solver.residual(0.0, 0.0, 0.1)[0]) > 1e-6


def front_contact_height(values, roll, steer, pitch):
    """An oracle apart from the declaration's formulas: the frames turned by scipy's
    rotations, the rim of the front wheel sampled and its lowest point found by a bounded
    search over the rim angle (z down, as the paper's axes)."""
    lam = values['steer_axis_tilt']
    leaned = Rotation.from_euler('ZX', [0.0, roll])
    rear = leaned * Rotation.from_euler('Y', pitch)
    front = rear * Rotation.from_rotvec(steer * np.array([np.sin(lam), 0.0, np.cos(lam)]))
    w, c, r_rear, r_front = (values[n] for n in ('wheelbase', 'trail', 'rear_wheel_radius',
                                                 'front_wheel_radius'))
    steer_point = leaned.apply([0, 0, -r_rear]) + rear.apply([w + c, 0, r_rear])
    centre = steer_point + front.apply([-c, 0, -r_front])

    def minus_depth(angle):  # a rim point, in the wheel plane (the front frame's x-z)
        return -(centre + front.apply(r_front * np.array([np.cos(angle), 0, np.sin(angle)])))[2]
    angles = np.linspace(0, 2 * np.pi, 73)
    rim = front.apply(r_front * np.column_stack([np.cos(angles), 0 * angles, np.sin(angles)]))
    best = angles[np.argmax(rim[:, 2])]
    found = minimize_scalar(minus_depth, bounds=(best - 0.1, best + 0.1), method='bounded',
                            options={'xatol': 1e-12})
    return -found.fun


def test_the_pitch_solved_by_newton_puts_the_front_wheel_on_the_ground():
    """Newton on the generated constraint against a root of the oracle's height."""
    rng = np.random.default_rng(3)
    assert PitchSolver().pitch(0.0, 0.0, guess=0.2) == pytest.approx(0.0, abs=1e-15)
    worst = 0.0
    for values in (DEFAULTS, random_bicycle(rng), random_bicycle(rng)):
        solver = PitchSolver(**values)
        for _ in range(3):
            roll, steer = rng.uniform(-0.8, 0.8), rng.uniform(-1.0, 1.0)
            pitch = solver.pitch(roll, steer)
            assert abs(solver.residual(roll, steer, pitch)[0]) < 1e-15  # kept exactly
            oracle = brentq(lambda p: front_contact_height(values, roll, steer, p), -1.0, 1.0,
                            xtol=1e-14)
            worst = max(worst, abs(pitch - oracle))
    print(f'pitch: Newton against the oracle, worst difference {worst:.1e} rad')
    assert worst < 1e-9


def shipped_bicycle(name, directory):
    """(bicycleparameters' Bicycle, its Table 1 parameters by run-time name) of a bicycle
    the package ships, its files copied to ``directory`` (the package may write there)."""
    import shutil
    from pathlib import Path

    import bicycleparameters
    from bicycleparameters.io import remove_uncertainties
    shipped = Path(bicycleparameters.__file__).parent / 'app-data' / 'bicycles' / name
    shutil.copytree(shipped, directory / 'bicycles' / name)
    theirs = bicycleparameters.Bicycle(name, pathToData=str(directory))
    table = remove_uncertainties(theirs.parameters['Benchmark'])
    return theirs, {name: float(table[symbol]) for symbol, name in BY_SYMBOL.items()}


def test_a_bicycle_that_bicycleparameters_ships_agrees_with_its_own_linear_model(tmp_path):
    """The Batavus Crescendo (bicycle alone) of the bicycleparameters package (Moore 2012):
    its canonical matrices (the paper's closed forms in the package's own code) and its
    eigenvalues from 0.5 to 10 m/s, against the generated matrices at its parameters."""
    theirs, values = shipped_bicycle('Crescendo', tmp_path)
    ours = LinearBicycle(**values)
    differences = [worst(a, b) for a, b in zip((ours.M, ours.C1, ours.K0, ours.K2),
                                               theirs.canonical(nominal=True))]
    print('Crescendo against bicycleparameters: worst relative differences', differences)
    assert max(differences) <= 1e-10
    speeds = np.linspace(0.5, 10.0, 20)
    eigenvalues, _ = theirs.eig(speeds)
    for v, row in zip(speeds, eigenvalues):
        mine = ours.eigenvalues(v)
        assert max(min(abs(mine - z)) for z in row) <= 1e-10 * max(1.0, max(abs(row))), v


def test_a_shipped_bicycle_whose_measured_inertia_no_body_has_is_refused(tmp_path):
    """The Browser's measured rear frame: principal moments 0.481, 0.806, 1.316 kg m²,
    the two smallest summing to 2.3 % less than the largest."""
    _, values = shipped_bicycle('Browser', tmp_path)
    with pytest.raises(ValueError, match='rear frame inertia .* triangle inequality'):
        LinearBicycle(**values)
