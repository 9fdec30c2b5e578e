"""Rigid bodies in a system file (nh_sim.mechanics.yaml_bodies): the Whipple bicycle
declared in systems/whipple_bicycle.yaml is bicycle_sim's, and declared_sim runs it; a
hostile file is refused with its reason and line, and nothing in it is ever run.

Oracles: the file's declaration field by field is WHIPPLE_BICYCLE's, and the equations
derived from the file (rates, energy, constraint matrix) equal those of bicycle_sim's
model (generated from the declaration in nh_sim.mechanics.systems) at random states;
the pitch is kept on the holonomic constraint's root; over topics, declared_sim
stepped in lock-step is the in-process model.
"""

import dataclasses
import math
import os
import re
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings, strategies as st
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState
from std_srvs.srv import Empty

from nh_sim.mechanics.systems import WHIPPLE_BICYCLE
from nh_sim.mechanics.yaml_system import SystemFileError, check, load
from nh_sim.models.bicycle import WhippleBicycle
from nh_sim.models.system_file import model_class
from nh_sim.simulation import Simulation
from rosutil import REPO, NodeProcess, stamp_seconds

FILE = REPO / 'systems' / 'whipple_bicycle.yaml'
TEXT = FILE.read_text()
MARKER = Path('/tmp') / f'nh_sim_bodies_payload_ran_{os.getppid()}'
PAYLOAD = f"__import__('os').system('touch {MARKER}')"


@pytest.fixture(scope='module')
def xdg(tmp_path_factory):
    """XDG_CACHE_HOME holding the file's derivation (derived once for this module, and
    found there by the declared_sim this module starts)."""
    home = tmp_path_factory.mktemp('xdg')
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv('XDG_CACHE_HOME', str(home))
        yield home


@pytest.fixture(scope='module')
def bicycle_file(xdg):
    model = model_class(FILE)
    assert model.generated.derived
    return model


def random_states(count, seed=1):
    """Leaning, steering, rolling at 1.5-9 m/s (wheel rate × 0.3 m), every coordinate."""
    rng = np.random.default_rng(seed)
    for _ in range(count):
        x = rng.uniform(-0.5, 0.5, 11)
        x[10] = rng.uniform(5.0, 30.0)
        yield x, rng.uniform(-1.0, 1.0, 3)


def test_the_example_file_declares_bicycle_sims_bicycle():
    """Field by field (the parameters by name, symbol and default; the title is the
    file's own)."""
    d = load(FILE).declaration
    for field in dataclasses.fields(d):
        if field.name == 'title':
            continue
        ours, theirs = getattr(d, field.name), getattr(WHIPPLE_BICYCLE, field.name)
        if field.name == 'parameters':
            ours, theirs = ([(p.name, p.symbol, p.default) for p in ps] for ps in (ours, theirs))
        assert ours == theirs, field.name


def test_its_equations_are_bicycle_sims_at_random_states(bicycle_file):
    """The rates, the energy, C(q) and the outputs' joints at 20 random states and inputs
    equal WhippleBicycle's (to 1e-12 relative: the same declaration, derived apart); the
    pitch is on the holonomic root (the front contact's height below 1e-14 m); the odometry
    is bicycle_sim's REP-103 contact point (x, y) and heading −ψ (the file's ``-y``,
    ``-yaw``), exactly."""
    ours, theirs = bicycle_file(), WhippleBicycle()
    worst = 0.0
    for x, u in random_states(20):
        mine, sims = ours.outputs(x), theirs.outputs(x)
        assert tuple(mine.position[:2]) == tuple(sims.position[:2])
        w, _, _, z = mine.orientation
        assert 2.0 * math.atan2(z, w) == pytest.approx(-ours.coordinates(x)[2], abs=1e-15)
        a, b = np.array(ours.rates(x, u)), np.array(theirs.rates(x, u))
        q = ours.coordinates(x)
        worst = max(worst, float(np.max(np.abs(a - b) / (1 + np.abs(b)))),
                    abs(ours.energy(x) - theirs.energy(x)) / abs(theirs.energy(x)),
                    float(np.max(np.abs(np.subtract(ours._constraint_matrix(q),
                                                    theirs._constraint_matrix(q))))),
                    float(np.max(np.abs(np.subtract(ours.outputs(x).joint_positions,
                                                    theirs.outputs(x).joint_positions)))))
        height, _ = theirs._pitch.residual(q[3], q[5], q[4])
        assert abs(height) < 1e-14
    print(f'file against bicycle_sim\'s model at 20 states: {worst:.1e}')
    assert worst <= 1e-12


@pytest.mark.parametrize('change, reason', [
    (dict(rear_frame_mass=0.0), 'mass of body rear_frame, 0, is not positive'),
    (dict(front_frame_inertia_xz=0.2), 'inertia of body front_frame is not positive definite'),
    (dict(rear_frame_inertia_zz=30.0), 'triangle inequality'),
])
def test_parameters_that_are_not_bodies_are_refused_at_run_time(bicycle_file, change, reason):
    with pytest.raises(ValueError, match=reason):
        bicycle_file(**change)


def test_declared_sim_runs_the_file_as_bicycle_sim_in_lock_step(bicycle_file, xdg, probe):
    """declared_sim with the file, paused, stepped 25 publish periods over ~/step: every
    joint_states equals an in-process Simulation of the file's model to 1e-9."""
    x0 = [0.0, 0.0, 0.0, 0.05, 0.0, 0.0, 0.0, 0.0, 0.1, 0.0, 5.0 / 0.3]
    ns = '/test_bodies_file'
    process = NodeProcess('declared_sim', '-r', f'__ns:={ns}', '-p',
                          f'system_file:={FILE}', '-p', 'paused:=true',
                          '-p', f'initial_state:={x0}')
    try:
        topics = [f'{ns}/odom', f'{ns}/joint_states']
        probe.listen(Odometry, topics[0])
        joints = probe.listen(JointState, topics[1])
        probe.wait_for(lambda: joints or not process.running(), 90.0, 'the paused file')
        assert process.running(), process.output()
        assert 'deriving' not in process.output()  # found in the cache
        node = f'{ns}/declared_sim'
        probe.call(Empty, f'{node}/reset', Empty.Request())
        sim = Simulation.as_node(bicycle_file(), 'dynamic', x0)
        worst = 0.0
        for _ in range(25):
            got = probe.step(node, topics)[topics[1]]
            sim.step()
            assert stamp_seconds(got) == pytest.approx(sim.time, abs=1e-9)
            expected = bicycle_file().outputs(sim.state).joint_positions
            worst = max(worst, float(np.max(np.abs(np.subtract(got.position, expected)))))
        print(f'declared_sim in lock-step, 25 steps: {worst:.1e} from the in-process model')
        assert worst < 1e-9
        assert list(got.name) == ['steer', 'rear_wheel', 'front_wheel', 'roll', 'pitch']
        assert got.position[3] != x0[3]  # it moved
    finally:
        assert process.stop() == 0, process.output()[-3000:]


DISK_FILE = """name: disk_bodies
coordinates: [x, y, theta, phi, psi]
parameters:
  mass: {symbol: m, default: 1.0, range: [1.0e-6, 1.0e6], unit: kg}
  radius: {symbol: R, default: 0.3, range: [1.0e-6, 1.0e3], unit: m}
  inertia_axle: {symbol: I, default: 0.045, range: [1.0e-12, 1.0e9], unit: kg m^2}
  inertia_diameter: {symbol: J, default: 0.0225, range: [1.0e-12, 1.0e9], unit: kg m^2}
  gravity: {symbol: g, default: 9.81, range: [0.0, 1.0e3], unit: m/s^2}
gravity: [0, 0, -g]
frames:
  tilted: {parent: ground, rotations: [[z, phi], [x, -theta]]}
  disk: {parent: tilted, rotations: [[y, psi]]}
points:
  contact: {base: origin, offset: [x, y, 0], frame: ground}
  centre: {base: contact, offset: [0, 0, R], frame: tilted}
bodies:
  disk: {frame: disk, mass_centre: centre, mass: m, inertia: [J, I, J, 0, 0, 0],
         inertia_frame: tilted}
wheels:
  - {body: disk, centre: centre, axle: y, radius: R}
speeds: {theta_dot: theta_dot, phi_dot: phi_dot, psi_dot: psi_dot}
inputs: {steer: phi_dot, wheel: psi_dot}
odometry: {x: x, y: y, yaw: phi}
"""


def test_a_falling_disk_of_bodies_is_the_falling_disk_of_the_text(tmp_path):
    """Another system of rolling rims: the disk of Bloch §1.5 as one body on one wheel
    (the coordinates keep its contact on the plane: no holonomic constraint) has the
    rates of falling_disk_sim, derived from the text's Lagrangian and constraints, at 20
    random states (|θ| < 1.2, the disk above the plane)."""
    from nh_sim.models import FallingDisk
    path = tmp_path / 'disk.yaml'
    path.write_text(DISK_FILE)
    ours = model_class(path, cache_directory=tmp_path / 'cache')(
        mass=1.3, radius=0.4, inertia_axle=0.1, inertia_diameter=0.06)
    theirs = FallingDisk(mass=1.3, radius=0.4, inertia_axle=0.1, inertia_diameter=0.06)
    assert ours.state_names == theirs.state_names
    rng = np.random.default_rng(6)
    worst = 0.0
    for _ in range(20):
        x = rng.uniform(-1.2, 1.2, 8)
        u = rng.uniform(-1.0, 1.0, 2)
        a, b = np.array(ours.rates(x, u)), np.array(theirs.rates(x, u))
        worst = max(worst, float(np.max(np.abs(a - b) / (1 + np.abs(b)))))
    print(f'the disk of bodies against falling_disk_sim: {worst:.1e}')
    assert worst < 1e-12


# --- hostile files ----------------------------------------------------------------------

def edited(tmp_path, old, new, name='bodies.yaml'):
    assert TEXT.count(old) == 1, old
    path = tmp_path / name
    path.write_text(TEXT.replace(old, new))
    return path


DEEP = '-(' * 120 + 'yaw' + ')' * 120
REAR_WHEEL = '  rear_wheel: {frame: rear_wheel, mass_centre: rear_centre, mass: mR,'
LEANED = 'leaned: {parent: ground, rotations: [[z, yaw], [x, roll]]}'
UPRIGHT = 'upright: {speed: v, rates: {rear_wheel: v/rR}, perturbed: [roll, steer]}'
REAR_INERTIA = 'inertia: [IBxx, IByy, IBzz, 0, 0, IBxz]'


@pytest.mark.parametrize('old, new, words', [
    # code in an expression, dunder names, huge exponents, deep nesting
    ('mass: mR,', f'mass: "{PAYLOAD}",', 'a call of anything but a function name'),
    ('mass: mR,', 'mass: mR.__class__,', 'attribute access'),
    ('mass: mR,', 'mass: "eval(\'1\')",', 'not a function'),
    (REAR_INERTIA, 'inertia: [__builtins__, IByy, IBzz, 0, 0, IBxz]', 'beginning with _'),
    (LEANED, LEANED.replace('leaned', '__class__', 1), 'not a usable name'),
    ('  rear_frame_com: {', '  _hidden: {', 'not a usable name'),
    (LEANED, LEANED.replace('[z, yaw]', f'[z, "{DEEP}"]'), 'levels deep'),
    (LEANED, LEANED.replace('[z, yaw]', '[[[[[[[[[[z]]]]]]]]], yaw]'), 'three components'),
    (LEANED, LEANED.replace('[z, yaw]', '[[[[[[[[[[z, yaw]]]]]]]]]]'), '[axis, angle]'),
    # wrong types
    (REAR_INERTIA, 'inertia: {xx: IBxx}', 'must be a list'),
    (REAR_INERTIA, 'inertia: [IBxx, IByy, IBzz]', 'six entries'),
    ('mass: mR,', 'mass: [mR, mR],', 'must be a single value'),
    (LEANED, 'leaned: {parent: ground, rotations: yaw}', 'must be a list'),
    (LEANED, LEANED.replace('[z, yaw]', '[w, yaw]'), "one of ['x', 'y', 'z']"),
    ('axle: y, radius: rR}', 'axle: [0, 1, 0], radius: rR}', 'must be a single value'),
    ('  - {body: rear_wheel, centre: rear_centre, axle: y, radius: rR}', '  - rear_wheel',
     'must be a mapping'),
    ('  - {body: rear_wheel, centre', '  - {body: rear_wheel, colour: red, centre',
     "unknown field 'colour'"),
    # missing or misnamed bodies, frames, points, coordinates
    ('  - {body: rear_wheel, centre', '  - {body: rear_hub, centre', "'rear_hub' is not a body"),
    (REAR_WHEEL, REAR_WHEEL.replace('mass_centre: rear_centre', 'mass_centre: hub'),
     "'hub' is not a point"),
    (LEANED, LEANED.replace('parent: ground', 'parent: rear_frame'),
     "'rear_frame' is not a frame declared before it"),
    ('dependent: pitch}', 'dependent: tilt}', "'tilt' is not a coordinate"),
    ('dependent: pitch}', 'dependent: roll}', 'no constraint fixes'),
    ('  rear_wheel_rate: rear_wheel_dot\n', '', '5 constraints (two per wheel, one per '
     'dependent coordinate) and 2 speeds for 8 coordinates'),
    ('  roll_rate: roll_dot', '  roll_rate: roll_dot + steer_dot', 'the rate of a coordinate'),
    ('  roll_rate: roll_dot', '  roll_rate: pitch_dot', 'the rate of a coordinate'),
    ('frames:  ', 'kinetic: x_dot**2\nframes:  ', 'not available with bodies'),
    ('speeds:  ', 'holonomic: {pitch: pitch}\nspeeds:  ', 'fixed by two constraints'),
    ('speeds:  ', 'holonomic: {tilt: roll}\nspeeds:  ', "'tilt' is not a coordinate"),
    ('speeds:  ', 'holonomic: {steer: "__import__(\'os\')"}\nspeeds:  ',
     "the name '__import__' (names beginning with _ are reserved)"),
    # steady motions
    (UPRIGHT, UPRIGHT.replace('perturbed', 'perturbd'), "unknown field 'perturbd'"),
    (UPRIGHT, UPRIGHT.replace('rear_wheel:', 'rear_hub:'), "'rear_hub' is not a coordinate"),
    (UPRIGHT, UPRIGHT.replace('[roll, steer]', '[roll, roll]'), "'roll' is not a coordinate "
     '(once)'),
    (UPRIGHT, UPRIGHT.replace('[roll, steer]', '[]'), 'at least one perturbed coordinate'),
    (UPRIGHT, UPRIGHT.replace('speed: v', 'speed: __class__'), 'not a usable name'),
    (UPRIGHT, UPRIGHT.replace('speed: v', 'speed: rR'), "'rR' is already a name in parameters"),
    (UPRIGHT, UPRIGHT.replace('v/rR', '"__import__(\'os\')"'),
     "the name '__import__' (names beginning with _ are reserved)"),
])
def test_a_hostile_bodies_file_is_refused_on_load_naming_the_reason(tmp_path, old, new, words):
    path = edited(tmp_path, old, new)
    with pytest.raises(SystemFileError) as refused:
        load(path)
    message = str(refused.value)
    print(message)
    assert words in message and '\n' not in message
    assert re.match(rf'{re.escape(str(path))}:\d+: ', message)
    assert not MARKER.exists()


def test_yaml_nested_too_deeply_is_refused(tmp_path):
    path = edited(tmp_path, LEANED, LEANED.replace('[[z, yaw], [x, roll]]',
                                                   '[' * 5000 + ']' * 5000))
    with pytest.raises(SystemFileError, match='nested too deeply'):
        load(path)


def test_a_file_without_bodies_is_refused(tmp_path):
    start, end = TEXT.index('bodies:  '), TEXT.index('wheels:  ')
    path = tmp_path / 'bodies.yaml'
    path.write_text(TEXT[:start] + 'bodies: {}\n' + TEXT[end:])
    with pytest.raises(SystemFileError, match='at least one body'):
        load(path)
    path.write_text(TEXT[:start] + TEXT[end:])
    with pytest.raises(SystemFileError, match='the section gravity needs the section bodies'):
        load(path)


@pytest.mark.parametrize('old, new, words', [
    (REAR_INERTIA, 'inertia: [IBxx, IByy, IBzz, 0, 0, 20]', 'not positive definite'),
    (REAR_INERTIA, 'inertia: [IBxx, IByy, 30, 0, 0, IBxz]', 'triangle inequality'),
    ('mass: mR,', 'mass: -mR,', 'is not positive'),
    ('mass: mR,', 'mass: mR*roll,', 'write it in the parameters alone'),
    (LEANED, LEANED.replace('[z, yaw]', '[z, yaw_dot]'), 'write it in the coordinates'),
    ('radius: rR}', 'radius: rR*zz}', "unknown symbol(s) ['zz']"),
    ('radius: rR}', 'radius: rR**100000}', 'exponent'),
    ('radius: rR}', 'radius: 10**10**10}', 'exponent'),
    # the front centre 1 cm from the rear one, 5 cm lower than its radius needs: no pitch
    ('front_centre: {base: steer_axis, offset: [-c, 0, -rF]',
     'front_centre: {base: rear_centre, offset: [0.01, 0, 0]', 'cannot touch the ground'),
    (UPRIGHT, UPRIGHT.replace('v/rR', 'v/rR + roll'), 'write it in the parameters and its '
     'speed v'),
])
def test_a_body_that_is_not_one_is_refused_before_deriving(tmp_path, old, new, words):
    """check() (sympy reads the expressions; nothing is derived before these refusals)."""
    path = edited(tmp_path, old, new)
    system = load(path)
    with pytest.raises(SystemFileError) as refused:
        check(system)
    print(refused.value)
    assert words in str(refused.value) and str(refused.value).startswith(f'{path}:')


BODY_SECTIONS = yaml.safe_load(TEXT)
atoms = st.sampled_from(['yaw', 'rR', '1', '__class__', 'ground', 'origin', 'y', PAYLOAD,
                         '10**10**10', 'eval(1)', None, True])
junk = st.recursive(atoms, lambda inner: st.one_of(
    st.lists(inner, max_size=4), st.dictionaries(st.sampled_from(
        ['parent', 'rotations', 'base', 'offset', 'frame', 'mass', 'inertia', 'body', 'axle',
         'radius', 'dependent', 'speed', 'rates', 'perturbed', '__init__', 'x']), inner,
        max_size=4)), max_leaves=10)


@settings(max_examples=60, derandomize=True, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(st.dictionaries(st.sampled_from(['gravity', 'frames', 'points', 'bodies', 'wheels',
                                        'holonomic', 'steady']), junk, min_size=1, max_size=2))
def test_any_bodies_sections_are_loaded_or_refused_and_never_run(tmp_path, changes):
    path = tmp_path / 'bodies.yaml'
    path.write_text(yaml.safe_dump({**BODY_SECTIONS, **changes}, allow_unicode=True))
    try:
        load(path)
    except SystemFileError as error:
        assert '\n' not in str(error) and str(error).startswith(str(path))
    assert not MARKER.exists()
