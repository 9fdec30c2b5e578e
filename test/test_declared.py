"""Declared mechanics: the generated modules are current, and agree with the
hand-written equations of test/oracles.py at 1000 random states per model and mode.

Agreement is |generated − hand| ≤ 1e-12 · max(1, |hand|): both sides evaluate the
same function with a few dozen floating-point operations in a different order, so
they differ by a small multiple of the rounding unit (1.1e-16) times the size of
the terms that are summed. Those terms are O(1)–O(10³) at the sampled states and
parameters (O(1) masses, lengths and speeds; the largest come from 1/J with J down
to 0.01), hence a relative bound with an absolute floor of 1e-12 for rates near 0. The
rattleback's ω' is the solution of a 3×3 system (condition number up to 760 at its
samples): its error is measured against the solution's size, max(1, |ω'|∞), and its
steps are compared at dt = 1e-5 s, where they do not amplify the stages' rounding
(its random bodies are stiff, |∂f/∂x| up to 3e4 /s).
"""

import subprocess
import sys

import numpy as np
import pytest

import oracles
from nh_sim.discrete_mechanics import DiscreteLagrangeDalembert
from nh_sim.integrators import PAIRS, rk4_step_floats
from nh_sim.mechanics import generate, systems
from nh_sim.mechanics.declaration import Declaration, Parameter
from nh_sim.mechanics.derive import derive
from nh_sim.models import (CartPendulum, ChaplyginSleigh, RollerRacer, SatelliteRotor,
                           UnicycleRotor, VerticalDisk)
from nh_sim.models.rattleback import ParaboloidRattleback, Rattleback

TOLERANCE = 1e-12
PARAMETER_SETS, STATES_PER_SET = 50, 20  # 1000 states per model


def disk_case(rng):
    return dict(mass=rng.uniform(0.5, 3), radius=rng.uniform(0.05, 1),
                inertia_axle=rng.uniform(0.01, 1), inertia_diameter=rng.uniform(0.01, 1)), \
        lambda: rng.normal(size=6)


def sleigh_case(rng):
    return dict(mass=rng.uniform(0.5, 3), inertia=rng.uniform(0.01, 1),
                blade_offset=rng.uniform(-1, 1)), lambda: rng.normal(size=5)


def cart_case(rng):
    return dict(cart_mass=rng.uniform(0.5, 3), pendulum_mass=rng.uniform(0.05, 1),
                length=rng.uniform(0.1, 2), gravity=rng.uniform(0, 20)), \
        lambda: rng.normal(size=4)


def racer_case(rng):
    while True:
        params = dict(mass=rng.uniform(0.5, 3), inertia_body1=rng.uniform(0.01, 0.5),
                      inertia_body2=rng.uniform(0.01, 0.5), d1=rng.uniform(0.1, 1),
                      d2=rng.uniform(0.1, 1), phi_limit=1.0, wheel_damping=rng.uniform(0, 0.5),
                      gait_amplitude=rng.uniform(0, 0.6), gait_frequency=rng.uniform(0, 5),
                      gait_offset=rng.uniform(-0.4, 0.4))
        try:
            RollerRacer(**params)
        except ValueError:
            continue
        break

    def state():
        x = rng.normal(size=6)
        x[3] = rng.uniform(-1, 1)
        return x
    return params, state


def unicycle_case(rng):
    def state():
        x = rng.normal(size=10)
        x[0] = rng.uniform(-1.2, 1.2)
        return x
    return dict(mass=rng.uniform(0.5, 3), radius=rng.uniform(0.1, 1),
                inertia_axle=rng.uniform(0.01, 1), inertia_diameter=rng.uniform(0.01, 1),
                rotor_inertia=rng.uniform(0.01, 1), gravity=rng.uniform(0, 20)), state


def satellite_case(rng):
    while True:
        inertia = tuple(sorted(rng.uniform(0.05, 5, 3), reverse=True))
        params = dict(inertia=inertia, rotor_inertia=(rng.uniform(0, 1), rng.uniform(0.01, 1)))
        if SatelliteRotor.problem(params) is None:
            break

    def state():
        x = rng.normal(size=9)
        x[:4] /= np.linalg.norm(x[:4])
        return x
    return params, state


def rattleback_case(paraboloid):
    """A body of random inertia and surface, tilted up to 0.6 rad (the paraboloid has no
    contact point near 90 degrees), random rates and position."""
    from scipy.spatial.transform import Rotation

    def case(rng):
        a, b = rng.uniform(1e-4, 2e-3, 2)
        params = dict(inertia_per_mass=(a, b, 0.9 * (a + b)), mass=rng.uniform(0.2, 3),
                      product_per_mass=rng.uniform(-5e-5, 5e-5), gravity=rng.uniform(0, 20))
        params |= dict(curvatures=tuple(rng.uniform(0.3, 30, 2)),
                       vertex_depth=rng.uniform(0.001, 0.05)) if paraboloid else dict(
            semi_axes=tuple(rng.uniform(0.02, 0.3, 3)), com_offset=rng.uniform(-0.01, 0.01))

        def state():
            axis = np.array([*rng.normal(size=2), 0.0])
            attitude = Rotation.from_rotvec(rng.uniform(0, 0.6) * axis / np.linalg.norm(axis)) \
                * Rotation.from_euler('z', rng.uniform(-np.pi, np.pi))
            return np.concatenate([np.roll(attitude.as_quat(), 1), rng.normal(0, 3, 3),
                                   rng.normal(size=2)])
        return params, state
    return case


CASES = {
    'disk': (VerticalDisk, oracles.HandVerticalDisk, disk_case),
    'sleigh': (ChaplyginSleigh, oracles.HandChaplyginSleigh, sleigh_case),
    'cart_pendulum': (CartPendulum, oracles.HandCartPendulum, cart_case),
    'roller_racer': (RollerRacer, oracles.HandRollerRacer, racer_case),
    'unicycle_rotor': (UnicycleRotor, oracles.HandUnicycleRotor, unicycle_case),
    'satellite': (SatelliteRotor, oracles.HandSatelliteRotor, satellite_case),
    'rattleback': (Rattleback, oracles.HandRattleback, rattleback_case(False)),
    'rattleback_paraboloid': (ParaboloidRattleback, oracles.HandParaboloidRattleback,
                              rattleback_case(True)),
}
ATTITUDE_CASES = {'satellite', 'rattleback', 'rattleback_paraboloid'}  # no linearisation
# The rattleback's ω' solves a 3×3 system (condition number up to 760 at these samples):
# its error is measured against the solution's size, max(1, |ω'|∞), not entry by entry.
SOLVED = {'rattleback': slice(4, 7), 'rattleback_paraboloid': slice(4, 7)}
# dt (s) of the step comparisons: the random rattlebacks are stiff (|∂f/∂x| up to 3e4 /s),
# and at dt |∂f/∂x| ≫ 1 a step amplifies the rounding of its stages by (1 + dt |∂f/∂x|)^4
STEP = {'rattleback': 1e-5, 'rattleback_paraboloid': 1e-5}


def samples(name, seed=0):
    """(generated model, hand model, state, input) at 1000 random points."""
    generated_class, hand_class, case = CASES[name]
    rng = np.random.default_rng(seed)
    for _ in range(PARAMETER_SETS):
        params, state = case(rng)
        generated, hand = generated_class(**params), hand_class(**params)
        for _ in range(STATES_PER_SET):
            yield generated, hand, state(), rng.normal(size=len(generated.input_names))


class Worst:
    """The largest scaled difference seen, |a − b| / max(1, |b|); the entries of
    ``solved`` (a slice) scaled together, by max(1, |b[solved]|∞)."""

    def __init__(self, solved=None):
        self.error = 0.0
        self.solved = solved

    def __call__(self, a, b):
        a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
        assert a.shape == b.shape
        if a.size:
            scale = np.maximum(1, np.abs(b))
            if self.solved is not None and a.ndim == 1:
                scale[self.solved] = max(1.0, float(np.max(np.abs(b[self.solved]))))
            self.error = max(self.error, float(np.max(np.abs(a - b) / scale)))


def report(what, worst):
    print(f'{what}: worst scaled difference {worst.error:.2e}')
    assert worst.error <= TOLERANCE, (what, worst.error)


def test_generated_modules_match_their_declarations():
    """Regenerate every module; any difference fails (run python -m nh_sim.mechanics.generate)."""
    for declaration in systems.ALL:
        path = generate.OUTPUT / f'{declaration.name}.py'
        assert path.read_text() == generate.generate(declaration), path


@pytest.mark.parametrize('name', sorted(CASES))
def test_dynamic_rates_energy_and_rk4_step_agree_with_the_hand_written(name):
    rates, energies, steps = Worst(SOLVED.get(name)), Worst(), Worst(SOLVED.get(name))
    dt = STEP.get(name, 1e-3)
    for generated, hand, x, u in samples(name):
        rates(generated.rates(x, u), hand.rates(x, u))
        energies(generated.energy(x), hand.energy(x))
        step = generated.stepper('dynamic', dt)
        steps(step(0.0, x.tolist(), u.tolist()),
              rk4_step_floats(lambda t, y, v: hand.rates(y, v), 0.0, x.tolist(), u.tolist(), dt))
    report(f'{name} rates', rates)
    report(f'{name} energy', energies)
    report(f'{name} rk4 step', steps)


# the declared systems with a fused DOP853 pair (the rattlebacks' default integrator)
FUSED_DOP853 = ('rattleback', 'rattleback_paraboloid')


@pytest.mark.parametrize('name, method', [(name, 'dopri5') for name in sorted(CASES)]
                         + [(name, 'dop853') for name in FUSED_DOP853])
def test_fused_pairs_agree_with_the_generic_pairs_on_the_hand_written_rates(name, method):
    """The generated pair (stages inline) against nh_sim.integrators' generic one over the
    hand-written rates: new state, last stage (FSAL) and the error norm."""
    states, last, norms = Worst(SOLVED.get(name)), Worst(SOLVED.get(name)), Worst()
    h = 10 * STEP.get(name, 1e-3)
    for generated, hand, x, u in list(samples(name, seed=5))[:200]:
        fused = generated.pair('dynamic', 1e-6, 1e-6, method)
        generic = PAIRS[method](lambda t, y, v: hand.rates(y, v), 1e-6, 1e-6)
        k1 = list(generated.rates(x, u))
        (a, ka, ea), (b, kb, eb) = (pair(0.0, x.tolist(), u.tolist(), h, k1)
                                    for pair in (fused, generic))
        states(a, b)
        last(ka, kb)
        norms(ea / max(eb, 1.0), eb / max(eb, 1.0))  # relative where the norm exceeds 1
    report(f'{name} {method} step', states)
    report(f'{name} {method} last stage', last)
    print(f'{name} {method} error norm: worst scaled difference {norms.error:.2e}')
    assert norms.error <= 1e-9  # a sum of cancelling terms: rounding differs in the last bits


@pytest.mark.parametrize('name', ['disk', 'sleigh'])
def test_kinematic_step_batch_rows_and_lagrangian_form_agree(name):
    kinematic, batch, terms = Worst(), Worst(), Worst()
    for generated, hand, x, u in samples(name, seed=1):
        v = u  # a twist command
        state = hand.kinematic_state(x, v)
        step = generated.stepper('kinematic', 1e-3)
        kinematic(step(0.0, state.tolist(), v.tolist()),
                  rk4_step_floats(lambda t, y, w: hand.kinematic_rates(y, w), 0.0,
                                  state.tolist(), v.tolist(), 1e-3))
        rows = np.column_stack([x, 2 * x])
        inputs = np.column_stack([u, -u])
        batch(np.array(generated.rates(rows, inputs)),
              np.column_stack([hand.rates(rows[:, i], inputs[:, i]) for i in range(2)]))
        q, q_dot = hand.configuration(x)
        for a, b in zip(generated.configuration(x), (q, q_dot)):
            terms(a, b)
        terms(generated.state_from(q, q_dot + 0.1), hand.state_from(q, q_dot + 0.1))
        terms(generated.mass_matrix(q), hand.mass_matrix(q))
        terms(generated.velocity_force(q, q_dot + 0.1), hand.velocity_force(q, q_dot + 0.1))
        terms(generated.constraint_matrix(q), hand.constraint_matrix(q))
        terms(generated.generalised_forces(q, u), hand.generalised_forces(q, u))
    report(f'{name} kinematic rk4 step', kinematic)
    report(f'{name} batch rates', batch)
    report(f'{name} Lagrangian form', terms)


def test_roller_racer_shape_mode_joint_stop_and_drag_agree():
    shape, torque, stop, drag = Worst(), Worst(), Worst(), Worst()
    rng = np.random.default_rng(2)
    for generated, hand, x, u in samples('roller_racer', seed=2):
        t = rng.uniform(0, 10)
        shape(generated.shape_rates(t, x), hand.shape_rates(t, x))
        torque(generated.gait_torque(t, x), hand.gait_torque(t, x))
        drag(generated.dissipation(x), hand.dissipation(x))
        beyond = x.copy()
        beyond[3] = np.sign(x[3]) * (generated.phi_limit + 0.01)
        stop(generated.constrain('dynamic', 0.0, beyond, u),
             hand.constrain('dynamic', 0.0, beyond, u))
    report('roller racer shape rates', shape)
    report('roller racer gait torque', torque)
    report('roller racer joint stop', stop)
    report('roller racer drag power', drag)


def test_cart_pendulum_constants_come_from_the_declaration():
    worst = Worst()
    rng = np.random.default_rng(3)
    for _ in range(100):
        params, _ = cart_case(rng)
        worst(CartPendulum(**params).constants, oracles.HandCartPendulum(**params).constants)
    report('cart-pendulum (alpha, beta, gamma, D)', worst)


@pytest.mark.parametrize('name', sorted(set(CASES) - ATTITUDE_CASES))  # not generated for them
def test_linearisation_is_the_jacobian_of_the_rates(name):
    for generated, _, x, u in list(samples(name, seed=4))[:20]:
        jx, ju = generated.linearisation(x, u)
        eps = 1e-6
        for matrix, point, other, as_state in ((jx, x, u, True), (ju, u, x, False)):
            for i, e in enumerate(np.eye(len(point))):
                def f(p):
                    return np.array(generated.rates(p, other) if as_state else
                                    generated.rates(other, p))
                column = (f(point + eps * e) - f(point - eps * e)) / (2 * eps)
                assert matrix[:, i] == pytest.approx(column, rel=1e-6, abs=1e-6)


def test_parameters_are_declared_once():
    for model, declaration in ((VerticalDisk, systems.VERTICAL_DISK),
                               (UnicycleRotor, systems.UNICYCLE_ROTOR)):
        assert [p.name for p in model.parameters] == [p.name for p in declaration.parameters]
        assert all(f'({p.unit})' in q.description
                   for p, q in zip(declaration.parameters, model.parameters))
    assert [p.description for p in ChaplyginSleigh.parameters] == \
        [p.description for p in oracles.HandChaplyginSleigh.parameters]


def test_run_time_parameter_change_reaches_the_generated_code():
    disk = VerticalDisk()
    heavier = disk.with_parameters(inertia_diameter=2 * disk.inertia_diameter)
    assert heavier.rates([0] * 6, [1.0, 0.0])[4] == pytest.approx(
        0.5 * disk.rates([0] * 6, [1.0, 0.0])[4], rel=1e-15)


def particle(**changes):
    fields = dict(name='particle', title='a test particle', coordinates=('x', 'y'),
                  parameters=(Parameter('mass', 'm', 1.0, 0.1, 10, 'kg', 'mass'),),
                  kinetic='m/2*(x_dot**2 + y_dot**2)', constraints=('y_dot - x*x_dot',),
                  speeds=(('x_dot', 'x_dot'),))
    return Declaration(**{**fields, **changes})


@pytest.mark.parametrize('changes, words', [
    (dict(kinetic='m/2*(x_dot**2 + y_dot**2) + k*x'), 'unknown symbol'),
    (dict(constraints=('y_dot - x_dot**2',)), 'linear'),
    (dict(kinetic='m*x_dot**3'), 'quadratic'),
    (dict(constraints=()), 'speeds for 2 coordinates'),
])
def test_bad_declarations_are_refused_with_a_reason(changes, words):
    with pytest.raises(ValueError, match=words):
        derive(particle(**changes))


def test_a_new_declaration_derives_the_nonholonomic_particle():
    """x' = s, y' = x s: Mr = m (1 + x²), b = −m x s², so s' = −x s²/(1 + x²)."""
    equations = derive(particle())
    x, s = equations.q[0], equations.speeds[0]
    assert equations.velocity[1] == x * s
    assert (equations.accelerations[0] + x * s**2 / (1 + x**2)).simplify() == 0


def test_run_time_needs_no_sympy():
    code = ('import sys, nh_sim.models, nh_sim.simulation, nh_sim.fleet, nh_sim.control; '
            'assert "sympy" not in sys.modules')
    subprocess.run([sys.executable, '-c', code], check=True, timeout=60)


@pytest.mark.parametrize('symbol', ['_half', 'sin', 't', 'lambda'])
def test_reserved_names_are_refused(symbol):
    """One rule (nh_sim.mechanics.expressions.reserved): names beginning with _ (the
    generated code's own), the words of the expressions, Python's keywords."""
    with pytest.raises(ValueError, match='reserved'):
        generate.generate(particle(
            parameters=(Parameter('mass', symbol, 1.0, 0.1, 10, 'kg', 'mass'),),
            kinetic='mass/2*(x_dot**2 + y_dot**2)'))


@pytest.mark.parametrize('name', ['disk', 'sleigh'])
def test_fused_dla_step_agrees_with_the_numpy_integrator_on_the_hand_written_terms(name):
    """The same Newton iteration, its linear solves written out: (q1, p1) agree to the
    Newton tolerance (1e-13 of the momentum scale), so to 1e-11 relative here."""
    worst = Worst()
    for generated, hand, x, u in list(samples(name, seed=5))[:200]:
        fused = generated.discrete_integrator(0.01)
        reference = DiscreteLagrangeDalembert(hand, 0.01)
        q, p = reference.start(x)
        for a, b in zip(fused.start(x), (q, p)):
            worst(a, b)
        worst(fused.velocity(q, p), reference.velocity(q, p))
        for a, b in zip(fused.step(q, p, u), reference.step(q, p, u)):
            worst(a, b)
    print(f'{name} DLA: worst scaled difference {worst.error:.2e}')
    assert worst.error <= 1e-11
