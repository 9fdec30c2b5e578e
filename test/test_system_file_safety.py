"""A system file is data: reading, deriving or loading it from the cache never runs code
in it, and a declared system refuses the states where its equations do not hold.

- the expression reader (:mod:`nh_sim.mechanics.expressions`): every Python construct
  but arithmetic is refused naming it; hypothesis generates expressions from a grammar
  of Python and whole YAML documents: loading gives a system or a SystemFileError, never
  another exception, and a payload's marker file never appears;
- the cache: a module planted under the right name, one made group-writable, one
  tampered with, one owned by another user is not imported;
- the state checks (start, reset, initial_state, every step) and the declarations
  checked as physics (Rayleigh function, reserved names).
"""

from __future__ import annotations

import hashlib
import os
import shutil
import stat
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings, strategies as st

from nh_sim.mechanics import expressions
from nh_sim.mechanics.yaml_system import SystemFileError, check, compiled, load

REPO = Path(__file__).resolve().parents[1]
KNIFE_FILE = REPO / 'systems' / 'knife_edge.yaml'
# the same path in every pytest-xdist worker (their parent: the session), so that the
# parametrised payloads collect alike
MARKER = Path('/tmp') / f'nh_sim_payload_ran_{os.getppid()}'


def written(tmp_path, text, name='system.yaml'):
    path = tmp_path / name
    path.write_text(text)
    return path


# --- the cache ------------------------------------------------------------------------

@pytest.fixture(scope='module')
def derived_once(tmp_path_factory):
    """A cache holding the knife edge's derivation (derived once for these tests)."""
    cache = tmp_path_factory.mktemp('derived') / 'cache'
    assert compiled(load(KNIFE_FILE), cache).derived
    return cache


@pytest.fixture()
def cached(tmp_path, derived_once):
    """(the knife edge's system, a cache directory of this test's own, its module): a
    copy of the derivation, as private as compiled() left it."""
    cache = tmp_path / 'cache'
    cache.mkdir(mode=0o700)
    for entry in derived_once.iterdir():
        shutil.copy2(entry, cache / entry.name)
    (module,) = cache.glob('knife_edge_*.py')
    return load(KNIFE_FILE), cache, module


def payload(module: Path) -> str:
    """A module of the right name that would leave the marker if it were imported."""
    return module.read_text() + f'\nopen({str(MARKER)!r}, "w").close()\n'


def test_the_cache_is_private(cached):
    _, cache, module = cached
    assert stat.S_IMODE(cache.stat().st_mode) == 0o700
    for path in (module, module.with_suffix('.sha256')):
        assert stat.S_IMODE(path.stat().st_mode) == 0o600
    assert not compiled(load(KNIFE_FILE), cache).derived


def test_a_module_planted_under_the_right_name_is_not_imported(cached):
    system, cache, module = cached
    module.with_suffix('.sha256').unlink()
    module.write_text(payload(module))
    assert compiled(system, cache).derived
    assert not MARKER.exists()


def test_a_tampered_module_is_not_imported(cached):
    system, cache, module = cached
    module.write_text(payload(module))  # its record still holds the sha256 of the original
    assert compiled(system, cache).derived
    assert not MARKER.exists()
    assert not compiled(system, cache).derived  # the new entry is proven


def test_a_group_writable_module_is_not_imported(cached):
    system, cache, module = cached
    module.chmod(0o620)
    assert compiled(system, cache).derived
    assert stat.S_IMODE(module.stat().st_mode) == 0o600


@pytest.mark.skipif(os.getuid() != 0, reason='giving a file to another user needs root')
def test_a_module_of_another_user_is_not_imported(cached):
    system, cache, module = cached
    text = payload(module)
    record = module.with_suffix('.sha256')
    key = record.read_text().split()[0]
    module.write_text(text)
    record.write_text(f'{key} {hashlib.sha256(text.encode()).hexdigest()}\n')  # consistent
    os.chown(module, 65534, 65534)
    assert compiled(system, cache).derived
    assert not MARKER.exists()


@pytest.mark.skipif(os.getuid() != 0, reason='giving a directory to another user needs root')
def test_a_cache_directory_of_another_user_is_not_used(cached, tmp_path):
    system, cache, module = cached
    module.write_text(payload(module))
    os.chown(cache, 65534, 65534)
    loaded = compiled(system, cache)
    assert loaded.derived and not MARKER.exists()
    assert not Path(loaded.__file__).is_relative_to(cache)  # a private temporary directory


def test_a_symbolic_link_as_the_cache_is_not_followed(cached, tmp_path):
    system, cache, module = cached
    link = tmp_path / 'link'
    link.symlink_to(cache)
    loaded = compiled(system, link)
    assert loaded.derived and not Path(loaded.__file__).is_relative_to(cache)


def test_a_group_accessible_cache_directory_is_made_private(cached):
    system, cache, _ = cached
    cache.chmod(0o777)
    assert not compiled(system, cache).derived  # the entries are still proven one by one
    assert stat.S_IMODE(cache.stat().st_mode) == 0o700


# --- the expression reader ------------------------------------------------------------

NAMES = ('x', 'y', 'm')


def read(text):
    import sympy as sp
    return expressions.read(text, {n: sp.Symbol(n, real=True) for n in NAMES})


@pytest.mark.parametrize('text, words', [
    (f"__import__('os').system('touch {MARKER}')", 'a call of anything but a function name'),
    ("x.__class__", 'attribute access'), ("x[0]", 'subscript'), ("'a'", 'a string'),
    ("b'a'", 'bytes'), ("f'{x}'", 'f-string'), ("lambda: 1", 'lambda'),
    ("[i for i in x]", 'comprehension'), ("(y := 1)", ':='), ("x if y else m", 'conditional'),
    ("x and y", '"and"/"or"'), ("x < 1", 'comparison'), ("sin(x=1)", 'keyword argument'),
    ("sin(*x)", 'starred'), ("x^2", 'use ** for a power'), ("x % 2", '%'),
    ("_x", 'beginning with _'), ("__builtins__", 'beginning with _'), ("x, y", 'tuple'),
    ("eval('1')", 'not a function'), ("getattr(x, 'a')", 'not a function'),
    ("sympify('x')", 'not a function'), ("x()", 'not a function'), ("1j", 'imaginary'),
    ("sin", 'a function: call it'), ("t", 'reserved for the time'), ("k*x", "['k']"),
    ("atan2(x)", 'takes 2 arguments'), ("x;x", 'not an expression'),
    ("(" * 300 + "x" + ")" * 300, 'not an expression'),
    ("-" * 10000 + "x", 'too deeply nested'), ("x" + "+x" * 20000, 'too deeply nested'),
    ("1" * 5000, 'not an expression'), ("10**10**10", 'exponent'), ("1" * 19, 'digits'),
    ("((x + 1)**16)**16", 'exponent'), ("(x + y)**16*(x + y)**16", 'exponent'),
    ("1e400", 'too large'), ("1/0", 'divides by zero'), ("sqrt(-1)", 'not real'),
    ("x" * (expressions.MAX_LENGTH + 1), 'characters')])
def test_the_reader_refuses_all_but_arithmetic_naming_the_construct(text, words):
    with pytest.raises(expressions.ExpressionError) as refused:
        read(text)
    assert words in str(refused.value)
    assert not MARKER.exists()


def test_the_reader_builds_the_expression_python_would():
    import sympy as sp
    x, y, m = (sp.Symbol(n, real=True) for n in NAMES)
    assert read('m/2*(x**2 + y**2) - -x + +y') == m / 2 * (x**2 + y**2) + x + y
    assert read('atan2(y, x) + abs(x)*sign(y) + log(cosh(x)) + asin(y/2)') == \
        sp.atan2(y, x) + sp.Abs(x) * sp.sign(y) + sp.log(sp.cosh(x)) + sp.asin(y / 2)
    assert read('1/2*x**-2 + 0.25*pi') == x**-2 / 2 + sp.Float('0.25') * sp.pi


# a grammar of Python expressions: arithmetic and everything that is not
atoms = st.sampled_from(['x', 'y', 'm', '1', '2.5', 'pi', '__class__', '_x', 'os', 'open',
                         '__import__', 'eval', 'exec', 'print', 'globals', 'self', 't', 'zz',
                         "'s'", "b'b'", '1j', 'None', 'True', '...', '10**10**10', 'sin'])


def compound(inner):
    return st.one_of(
        st.tuples(inner, st.sampled_from(['+', '-', '*', '/', '**', '^', '%', '//', '@', '<',
                                          'and', 'if x else', '==', '|', ',']), inner)
        .map(lambda t: f'{t[0]} {t[1]} {t[2]}'),
        st.tuples(st.sampled_from(['-', '+', '~', 'not ', '*', 'await ', 'lambda: ']), inner)
        .map(''.join),
        inner.map(lambda a: f'({a})'),
        st.tuples(st.sampled_from(['sin', 'atan2', 'sqrt', 'log', 'eval', 'open', '__import__',
                                   'getattr', 'type', 'x', '(lambda q: q)']),
                  st.lists(inner, max_size=3)).map(lambda t: f'{t[0]}({", ".join(t[1])})'),
        st.tuples(inner, st.sampled_from(['__class__', '__globals__', 'real', 'func']))
        .map(lambda t: f'{t[0]}.{t[1]}'),
        st.tuples(inner, inner).map(lambda t: f'{t[0]}[{t[1]}]'),
        inner.map(lambda a: f'[q for q in ({a},)]'), inner.map(lambda a: f"f'{{{a}}}'"),
        inner.map(lambda a: f'(q := {a})'), inner.map(lambda a: f'sin(x={a})'),
        inner.map(lambda a: f'sin(*[{a}])'), inner.map(lambda a: f'{{{a}}}'))


python_expressions = st.recursive(atoms, compound, max_leaves=12)
PAYLOAD = f"__import__('os').system('touch {MARKER}')"


@settings(max_examples=150, derandomize=True, deadline=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(python_expressions, st.booleans())
def test_any_python_expression_is_read_or_refused_and_never_run(text, poisoned):
    text = f'{text} + 0*({PAYLOAD})' if poisoned else text
    try:
        read(text)
    except expressions.ExpressionError:
        pass
    assert not MARKER.exists()


# whole YAML documents: the knife edge with its expressions, keys and values replaced
KNIFE = yaml.safe_load(KNIFE_FILE.read_text())
values = st.one_of(python_expressions, st.integers(-3, 3), st.floats(allow_nan=True),
                   st.none(), st.booleans(), st.lists(python_expressions, max_size=3),
                   st.dictionaries(st.sampled_from(['symbol', 'default', 'range', 'unit', 'x']),
                                   python_expressions, max_size=3))


@settings(max_examples=40, derandomize=True, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(st.dictionaries(st.sampled_from([*KNIFE, 'definitions', 'dissipation', '!!python/object',
                                        'zz']), values, max_size=4),
       st.sampled_from(['', '!!python/object/apply:os.system ["touch MARK"]\n',
                        'kinetic: !!python/name:os.system\n', '&a [*a]\n', '%YAML 1.1\n---\n']))
def test_any_yaml_document_is_loaded_or_refused_and_never_run(tmp_path, changes, raw):
    document = {**KNIFE, **changes}
    text = raw.replace('MARK', str(MARKER)) + yaml.safe_dump(document, allow_unicode=True) \
        if not raw.startswith(('kinetic', '&a')) else raw.replace('MARK', str(MARKER))
    path = written(tmp_path, text)
    try:
        system = load(path)
        check(system)
    except SystemFileError as error:
        assert '\n' not in str(error) and str(error).startswith(str(path))
    assert not MARKER.exists()


# --- names ----------------------------------------------------------------------------

PLAIN = """name: {name}
coordinates: [{a}, {b}, {c}]
parameters:
  {p}: {{default: 1.5, range: [0.1, 10.0], unit: kg}}
  {r}: {{default: 0.3, range: [0.01, 1.0], unit: m}}
kinetic: {p}/2*({a}_dot**2 + {b}_dot**2) + {p}*{r}**2/2*{c}_dot**2
potential: {p}*{r}*{a}**2/2
dissipation: {r}*{c}_dot**2/2
constraints: [{a}_dot*sin({c}) - {b}_dot*cos({c})]
speeds: {{{s}: {a}_dot*cos({c}) + {b}_dot*sin({c}), {w}: {c}_dot}}
inputs: {{{i}: {c}_dot}}
odometry: {{x: {a}, y: {b}, yaw: {c}}}
"""
ORDINARY = dict(name='plain', a='x', b='y', c='phi', p='mass', r='radius', s='v', w='omega',
                i='turn')
# names the generated code used for itself before they were all given a leading _
FORMER = dict(name='former', a='state', b='q0', c='z1', p='p0', r='half', s='k_state', w='x_1',
              i='max')


def test_any_ordinary_name_works(tmp_path):
    """The same system under the names the generated code once took for itself (state,
    q0, p0, z1, half, k_x, x_1, max as an input): the same equations."""
    from nh_sim.models.system_file import model_class
    models = [model_class(written(tmp_path, PLAIN.format(**names), f'{names["name"]}.yaml'),
                          cache_directory=tmp_path / 'cache')() for names in (ORDINARY, FORMER)]
    import numpy as np
    rng = np.random.default_rng(3)
    for _ in range(5):
        x, u = rng.uniform(-1, 1, 5).tolist(), rng.uniform(-1, 1, 1).tolist()
        plain, former = (m.rates(x, u) for m in models)
        assert np.allclose(plain, former, rtol=1e-13, atol=1e-13)
        steps = [m.stepper('dynamic', 0.01)(0.0, x, u) for m in models]
        assert np.allclose(*steps, rtol=1e-13, atol=1e-13)
        dla = [m.discrete_integrator(0.01) for m in models]
        starts = [d.start(x) for d in dla]
        steps = [d.step(*start, u) for d, start in zip(dla, starts)]
        assert np.allclose(np.concatenate(steps[0]), np.concatenate(steps[1]), rtol=1e-13,
                           atol=1e-13)


@pytest.mark.parametrize('name, words', [('_x', 'not a usable name'), ('sin', 'not a usable name'),
                                         ('t', 'not a usable name'), ('lambda', 'not a usable'),
                                         ('linear_x', 'reserved')])
def test_reserved_names_are_refused_by_the_one_rule(tmp_path, name, words):
    text = PLAIN.format(**{**ORDINARY, 'a': name})
    with pytest.raises(SystemFileError, match=words):
        check(load(written(tmp_path, text)))


def test_negative_dissipation_is_refused_naming_a_point(tmp_path):
    text = PLAIN.format(**ORDINARY).replace('dissipation: radius*phi_dot**2/2',
                                            'dissipation: -radius*phi_dot**2/2 + x_dot**2')
    with pytest.raises(SystemFileError) as refused:
        check(load(written(tmp_path, text)))
    message = str(refused.value)
    assert ':8: the dissipation function is not positive semi-definite' in message
    assert 'phi_dot = ' in message and 'eigenvalue -0.3' in message


def test_a_derivation_logs_its_start_and_end(tmp_path, caplog):
    import logging
    caplog.set_level(logging.INFO, logger='nh_sim.declared_sim')
    compiled(load(written(tmp_path, PLAIN.format(**ORDINARY))), tmp_path / 'cache')
    start, end = (r.getMessage() for r in caplog.records)
    assert "deriving plain (3 coordinates ['x', 'y', 'phi'], 1 constraints)" in start
    assert 'derived plain in ' in end and str(tmp_path / 'cache') in end


# --- states checked where the equations hold --------------------------------------------

# Lewis, Ostrowski, Murray, Burdick 1994; Bloch, Krishnaprasad, Marsden, Murray 1996: the
# wheels turn by ±φ, the rotor by ψ; the chart (v = forward speed, ψ', φ') gives
# θ' = −tan φ v / l, singular at φ = π/2 (both wheels across the board)
SNAKEBOARD = """name: snakeboard
title: The snakeboard (Lewis et al. 1994; Bloch, Krishnaprasad, Marsden, Murray 1996)
coordinates: [x, y, theta, psi, phi]
parameters:
  mass: {symbol: m, default: 1.0, range: [0.1, 10.0], unit: kg}
  half_length: {symbol: l, default: 0.5, range: [0.1, 2.0], unit: m}
  inertia: {symbol: J, default: 0.2, range: [0.01, 1.0], unit: kg m^2}
  rotor_inertia: {symbol: Jr, default: 0.05, range: [0.001, 1.0], unit: kg m^2}
  wheel_inertia: {symbol: Jw, default: 0.01, range: [0.001, 1.0], unit: kg m^2}
kinetic: >
  m/2*(x_dot**2 + y_dot**2) + J/2*theta_dot**2 + Jr/2*(theta_dot + psi_dot)**2
  + Jw/2*((theta_dot + phi_dot)**2 + (theta_dot - phi_dot)**2)
constraints:
  - -sin(theta + phi)*x_dot + cos(theta + phi)*y_dot - l*cos(phi)*theta_dot
  - -sin(theta - phi)*x_dot + cos(theta - phi)*y_dot + l*cos(phi)*theta_dot
speeds:
  v: x_dot*cos(theta) + y_dot*sin(theta)
  psi_dot: psi_dot
  phi_dot: phi_dot
inputs:
  rotor: psi_dot
  steer: phi_dot
odometry: {x: x, y: y, yaw: theta}
"""
# a pendulum on a spring, in Cartesian coordinates: V divides by |r| at the pivot
SPRING_PENDULUM = """name: spring_pendulum
coordinates: [x, y]
parameters:
  mass: {symbol: m, default: 1.0, range: [0.1, 10.0], unit: kg}
  stiffness: {symbol: k, default: 10.0, range: [0.1, 100.0], unit: N/m}
  rest_length: {symbol: l, default: 1.0, range: [0.1, 10.0], unit: m}
  gravity: {symbol: g, default: 9.81, range: [0.0, 20.0], unit: m/s^2}
kinetic: m/2*(x_dot**2 + y_dot**2)
potential: k/2*(sqrt(x**2 + y**2) - l)**2 + m*g*y
speeds: {x_dot: x_dot, y_dot: y_dot}
"""


@pytest.fixture(scope='module')
def snakeboard_file(tmp_path_factory):
    """(the snakeboard's file, an XDG cache home holding its derivation)."""
    directory = tmp_path_factory.mktemp('snakeboard')
    path = written(directory, SNAKEBOARD, 'snakeboard.yaml')
    compiled(load(path), directory / 'cache' / 'nh_sim')
    return path, directory / 'cache'


@pytest.fixture(scope='module')
def snakeboard(snakeboard_file):
    from nh_sim.models.system_file import model_class
    path, cache = snakeboard_file
    return model_class(path, cache_directory=cache / 'nh_sim')()


def test_the_snakeboard_at_its_singular_chart_is_refused_at_the_start(snakeboard):
    import numpy as np
    from nh_sim.simulation import Simulation
    assert snakeboard.state_problem(np.zeros(8)) is None
    singular = np.zeros(8)
    singular[4], singular[5] = np.pi / 2, 1.0
    with pytest.raises(ValueError) as refused:
        Simulation(snakeboard, 'dynamic', 0.01, singular)
    message = str(refused.value)
    assert ':16: the chart is singular at x = 0, y = 0, theta = 0, psi = 0, phi = 1.5708' \
        in message and 'condition number' in message and 'not below 1e+08' in message
    assert snakeboard.fault(singular) == message  # the check after each step, too
    assert snakeboard.fault(np.zeros(8)) is None


@pytest.mark.parametrize('integrator', ['rk4', 'dla'])
def test_a_snakeboard_steered_through_its_singular_chart_faults_and_reset_recovers(
        snakeboard, integrator):
    """φ' = 1 held from φ = π/2 − 0.3 with v = 1: the step across φ = π/2 is a fault
    (never a state of 1e16 published), the state stays the last good one, reset clears."""
    import numpy as np
    from nh_sim.simulation import Simulation
    start = np.zeros(8)
    start[4], start[5], start[7] = np.pi / 2 - 0.3, 1.0, 1.0
    sim = Simulation(snakeboard, 'dynamic', 0.001, start, integrator=integrator)
    for _ in range(1000):
        sim.step()
        if sim.fault:
            break
    print(sim.fault)
    assert sim.fault is not None and ('energy grew' in sim.fault or 'chart' in sim.fault)
    assert np.all(np.abs(sim.state) < 1e6)
    frozen = sim.state
    sim.step()
    assert np.array_equal(sim.state, frozen)
    sim.reset(np.zeros(8))
    assert sim.fault is None


def test_a_spring_pendulum_at_its_pivot_names_the_line_that_divides(tmp_path):
    import numpy as np
    from nh_sim.models.system_file import model_class
    pendulum = model_class(written(tmp_path, SPRING_PENDULUM),
                           cache_directory=tmp_path / 'cache')()
    reason = pendulum.state_problem(np.zeros(4))
    assert reason == f'{tmp_path / "system.yaml"}:9: the potential energy divides by ' \
        'x**2 + y**2 = 0 here'
    assert pendulum.state_problem(np.array([0.0, -1.0, 0.0, 0.0])) is None


def test_a_degenerate_reduced_mass_is_refused_with_its_eigenvalues(tmp_path):
    """Polar coordinates at r = 0: Mr = diag(m, m r²) is singular."""
    import numpy as np
    from nh_sim.models.system_file import model_class
    text = SPRING_PENDULUM.replace('[x, y]', '[r, phi]').replace(
        'm/2*(x_dot**2 + y_dot**2)', 'm/2*(r_dot**2 + r**2*phi_dot**2)').replace(
        'k/2*(sqrt(x**2 + y**2) - l)**2 + m*g*y', 'k/2*(r - l)**2 - m*g*r*cos(phi)').replace(
        '{x_dot: x_dot, y_dot: y_dot}', '{r_dot: r_dot, phi_dot: phi_dot}')
    pendulum = model_class(written(tmp_path, text), cache_directory=tmp_path / 'cache')()
    reason = pendulum.state_problem(np.zeros(4))
    assert ':8: the reduced mass matrix Bᵀ M B is not positive definite at r = 0, phi = 0 ' \
        '(eigenvalues [0, 1], the smallest not above 1e-12 × the largest)' in reason


def test_a_blow_up_over_topics_is_a_fault_in_diagnostics_and_reset_recovers(
        probe, snakeboard_file, monkeypatch):
    """declared_sim with the snakeboard, paused, stepped across φ = π/2: /diagnostics
    turns ERROR with the reason, odom never carries the blow-up, ~/reset clears it."""
    import math
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
    from nav_msgs.msg import Odometry
    from std_srvs.srv import Empty, Trigger
    from rosutil import NodeProcess, diagnostics_of
    path, cache = snakeboard_file
    monkeypatch.setenv('XDG_CACHE_HOME', str(cache))  # the node finds the derivation there
    start = [0.0, 0.0, 0.0, 0.0, math.pi / 2 - 0.3, 1.0, 0.0, 1.0]
    process = NodeProcess('declared_sim', '-r', '__ns:=/snake', '-p', f'system_file:={path}',
                          '-p', 'paused:=true', '-p', 'dt:=0.001',
                          '-p', f'initial_state:={start}')
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    odom = probe.listen(Odometry, '/snake/odom')

    def status():
        return diagnostics_of(diagnostics, '/snake/declared_sim: simulator') or {}
    try:
        probe.wait_for(lambda: odom or not process.running(), 60, 'odom')
        assert process.running(), process.output()
        for _ in range(40):
            answer = probe.call(Trigger, '/snake/declared_sim/step', Trigger.Request())
            assert answer.success, answer.message
            if status().get('run_state') == 'fault':
                break
        probe.wait_for(lambda: status().get('_level') == DiagnosticStatus.ERROR, 10, 'a fault')
        print(status()['_message'])
        assert 'energy grew' in status()['_message'] or 'chart' in status()['_message']
        for msg in odom:
            assert abs(msg.twist.twist.angular.z) < 1e3 and abs(msg.pose.pose.position.x) < 1e3
        probe.call(Empty, '/snake/declared_sim/reset', Empty.Request())
        probe.wait_for(lambda: status().get('_level') == DiagnosticStatus.OK, 10, 'reset')
    finally:
        process.stop()


# --- attitudes and the time (issue 18) ---------------------------------------------------

BALL_FILE = REPO / 'systems' / 'ball_on_turning_plate.yaml'
BALL = BALL_FILE.read_text()


@pytest.mark.parametrize('entry, words', [
    (f"{{frame: \"__import__('os').system('touch {MARKER}')\"}}", 'is one of'),
    ("{frame: body, matrix: __import__}", 'not a usable name'),
    (f"{{quaternion: [w, x1, y1, \"exec('touch {MARKER}')\"]}}", 'not a usable name'),
    ("{body: [a1, a2]}", 'are 3 names'), ("{frame: body, code: 1}", "unknown field 'code'"),
    ("!!python/object/apply:os.system ['touch MARK']", 'must be a mapping'),
    ("{spatial: !!python/name:os.system ''}", "must be a list"),
    ("{body: [m, w2, w3]}", "'m' is already a name in attitudes")])
def test_an_attitude_is_read_as_names_never_run(tmp_path, entry, words):
    text = BALL.replace('  - {frame: body}', '  - ' + entry.replace('MARK', str(MARKER)))
    with pytest.raises(SystemFileError, match=words) as refused:
        load(written(tmp_path, text))
    assert str(refused.value).startswith(f'{tmp_path}/system.yaml:13:') or 'already' in str(
        refused.value)
    assert not MARKER.exists()


@pytest.mark.parametrize('constraint', [
    f"x_dot - a*omega2 + plate*y + 0*__import__('os').system('touch {MARKER}')",
    "x_dot - a*omega2 + t.__class__*y", "x_dot - a*omega2 + t(1)*y",
    "x_dot - a*omega2 + plate*y + 0*sympify('t')"])
def test_a_payload_beside_the_time_in_a_constraint_is_refused(tmp_path, constraint):
    text = BALL.replace('  - x_dot - a*omega2 + plate*y', f'  - "{constraint}"')
    with pytest.raises(SystemFileError) as refused:
        load(written(tmp_path, text))
    assert str(refused.value).startswith(f'{tmp_path}/system.yaml:')
    assert not MARKER.exists()


attitude_entries = st.one_of(
    python_expressions, st.lists(python_expressions, max_size=4),
    st.dictionaries(st.sampled_from(['frame', 'quaternion', 'matrix', 'body', 'spatial',
                                     '__class__']),
                    st.one_of(python_expressions, st.lists(python_expressions, max_size=4),
                              st.sampled_from(['body', 'spatial'])), max_size=4))


@settings(max_examples=60, derandomize=True, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(st.one_of(attitude_entries, st.lists(attitude_entries, max_size=3)))
def test_any_attitudes_section_is_loaded_or_refused_and_never_run(tmp_path, attitudes):
    document = {**yaml.safe_load(BALL), 'attitudes': attitudes}
    path = written(tmp_path, yaml.safe_dump(document, allow_unicode=True))
    try:
        load(path)
    except SystemFileError as error:
        assert '\n' not in str(error) and str(error).startswith(str(path))
    assert not MARKER.exists()
