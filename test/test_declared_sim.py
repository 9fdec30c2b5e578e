"""declared_sim: a system declared in a YAML file, checked against the built-in disk and
against the knife edge's cycloid (Bloch §1.6), in-process and over topics.

- every malformed file is refused with "file:line: reason" (the line of the fault);
- the derivation is cached: a second load derives nothing and imports no sympy;
- systems/vertical_disk.yaml re-declares disk_sim: its generated equations, steps,
  outputs and DLA step equal the built-in disk's at 1000 random states (1e-12 scaled),
  and over topics declared_sim and disk_sim publish equal odom / joint_states at every
  stamp (paused, advanced by ~/step: deterministic) in both modes and with the DLA;
- systems/knife_edge.yaml, spun from rest with φ' = ω, follows
  x = g sin α/(2ω²) sin² ωt, y = g sin α/(2ω²)(ωt − ½ sin 2ωt) over topics.
"""

import math
import subprocess
import sys
import time

import numpy as np
import pytest
import yaml
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray
from std_srvs.srv import Empty

from nh_sim.mechanics import generate, systems, yaml_system
from nh_sim.mechanics.attitude import AttitudeDeclaration
from nh_sim.mechanics.yaml_system import SystemFileError, check, load, resolve
from nh_sim.models import VerticalDisk
from nh_sim.models.system_file import model_class
from nh_sim.nodes.declared_sim_node import SYSTEM_FILE
from nh_sim.nodes.sim_node import common_specs
from nh_sim.simulation import Simulation
from rosutil import REPO, NodeProcess, diagnostics_of, run_to_exit, shipped_parameters, stamp_seconds

DISK_FILE = REPO / 'systems' / 'vertical_disk.yaml'
KNIFE_FILE = REPO / 'systems' / 'knife_edge.yaml'
CONFIG = REPO / 'config' / 'declared_sim.yaml'
DISK_PARAMETERS = dict(mass=1.3, radius=0.2, inertia_axle=0.021, inertia_diameter=0.011)

# a small valid file (the knife edge on a level plane); each case below changes one line
BASE = """name: skate
coordinates: [x, y, phi]
parameters:
  mass: {symbol: m, default: 1.0, range: [0.1, 10.0], unit: kg}
  inertia: {symbol: J, default: 0.1, range: [0.01, 1.0], unit: kg m^2}
kinetic: m/2*(x_dot**2 + y_dot**2) + J/2*phi_dot**2
potential: 0
constraints:
  - x_dot*sin(phi) - y_dot*cos(phi)
speeds:
  v: x_dot*cos(phi) + y_dot*sin(phi)
  omega: phi_dot
inputs:
  push: x_dot*cos(phi) + y_dot*sin(phi)
odometry: {x: x, y: y, yaw: phi}
joints: {heading: phi}
kinematic:
  v: linear_x
  omega: angular_z
""".splitlines()

# (line changed, its new text, the line the error names, words of the reason)
MALFORMED = {
    'unknown symbol': (6, 'kinetic: m/2*(x_dot**2 + y_dot**2) + k*J/2*phi_dot**2', 6,
                       "unknown symbol(s) ['k']"),
    'unknown function': (7, 'potential: foo(x)', 7, 'foo(…) is not a function'),
    'constraint quadratic in the velocities': (9, '  - x_dot**2*sin(phi) - y_dot*cos(phi)', 9,
                                               'not linear in the velocities'),
    'constraint with a velocity-free term': (9, '  - x_dot*sin(phi) - y_dot*cos(phi) + x', 9,
                                             'term free of the velocities'),
    'singular chart': (11, '  v: x_dot*sin(phi) - y_dot*cos(phi)', 10, 'chart is singular'),
    'speed not linear': (12, '  omega: phi_dot*x_dot', 12, 'not linear in the velocities'),
    'wrong count': (2, 'coordinates: [x, y, phi, z]', 10,
                    '1 constraints and 2 speeds for 4 coordinates'),
    'kinetic not quadratic': (6, 'kinetic: m*x_dot**3 + J/2*phi_dot**2', 6, 'not quadratic'),
    'kinetic degenerate on the constraints': (6, 'kinetic: m/2*(x_dot**2 + y_dot**2)', 6,
                                              'not positive'),
    'potential with a velocity': (7, 'potential: m*x_dot', 7, 'depends on the velocities'),
    'reserved name': (5, '  inertia: {symbol: sin, default: 0.1, range: [0.01, 1.0], unit: kg}', 5,
                      'reserved'),
    'name used twice': (5, '  inertia: {symbol: m, default: 0.1, range: [0.01, 1.0], unit: kg}',
                        5, 'already'),
    'parameter named like a symbol': (
        5, '  m: {symbol: J, default: 0.1, range: [0.01, 1.0], unit: kg m^2}', 5, 'already'),
    'unknown key': (7, 'potentail: 0', 7, "unknown key 'potentail'"),
    'pose not a coordinate': (15, 'odometry: {x: x, y: y, yaw: theta}', 15, 'not a coordinate'),
    'pose negated twice': (15, 'odometry: {x: x, y: --y, yaw: phi}', 15, "'-y' is not a"),
    'a joint negated': (16, 'joints: {heading: -phi}', 16, "'-phi' is not a coordinate"),
    'default outside the range': (
        4, '  mass: {symbol: m, default: 100.0, range: [0.1, 10.0], unit: kg}', 4, 'outside'),
    'kinematic speed reads a velocity': (18, '  v: linear_x + x_dot', 18, 'cmd_vel fields'),
    'kinetic energy in the speeds': (6, 'kinetic: m/2*v**2 + J/2*phi_dot**2', 6, "uses ['v']"),
    'an input symbol in the mechanics': (7, 'potential: u_push*x', 7, "uses ['u_push']"),
    'kinematic mode missing a speed': (19, '', 17, "missing ['omega']"),
    'syntax of an expression': (14, '  push: x_dot*cos(phi +', 14, 'not an expression'),
    'not YAML': (9, '  - [x_dot', 10, 'not valid YAML'),
    'kept without attitudes': (7, 'kept: [x]', 7, 'kept needs attitudes'),
}


def written(tmp_path, lines, name='system.yaml'):
    path = tmp_path / name
    path.write_text('\n'.join(lines) + '\n')
    return path


def test_the_base_file_is_valid(tmp_path):
    system = load(written(tmp_path, BASE))
    check(system)
    assert system.twist_fields == ('linear.x', 'angular.z')
    assert system.modes == ('dynamic', 'kinematic')


@pytest.mark.parametrize('case', sorted(MALFORMED))
def test_a_malformed_file_is_refused_naming_the_line(tmp_path, case):
    changed, text, line, words = MALFORMED[case]
    lines = list(BASE)
    lines[changed - 1] = text
    path = written(tmp_path, lines)
    with pytest.raises(SystemFileError) as refused:
        check(load(path))
    message = str(refused.value)
    print(message)
    assert message.startswith(f'{path}:{line}: '), message
    assert words in message
    assert '\n' not in message


def test_a_simulator_parameter_name_is_refused(tmp_path):
    lines = list(BASE)
    lines[4] = '  dt: {symbol: J, default: 0.1, range: [0.01, 1.0], unit: kg m^2}'
    with pytest.raises(SystemFileError, match=r'system.yaml:5: .*simulator'):
        load(written(tmp_path, lines), reserved_parameters=('dt', 'mode'))


def test_the_second_load_comes_from_the_cache(tmp_path, monkeypatch):
    """The first load derives (and checks); the second derives nothing: check and
    generate may not even be called; a changed file is derived again."""
    cache = tmp_path / 'cache'
    start = time.perf_counter()
    first = model_class(DISK_FILE, cache_directory=cache)
    first_time = time.perf_counter() - start

    def refuse(*args, **kwargs):
        raise AssertionError('derived again')
    monkeypatch.setattr(yaml_system, 'check', refuse)
    monkeypatch.setattr(yaml_system, 'source', refuse)
    start = time.perf_counter()
    second = model_class(DISK_FILE, cache_directory=cache)
    second_time = time.perf_counter() - start
    print(f'first load {first_time:.3f} s (derived), second {second_time:.3f} s (cached)')
    assert first.generated.derived and not second.generated.derived
    x, u = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6], [0.7, 0.8]
    assert first().rates(x, u) == second().rates(x, u)
    changed = tmp_path / 'disk.yaml'
    changed.write_text(DISK_FILE.read_text() + '# changed\n')
    with pytest.raises(AssertionError, match='derived again'):
        model_class(changed, cache_directory=cache)


def test_a_damaged_cache_entry_is_derived_again(tmp_path):
    first = model_class(KNIFE_FILE, cache_directory=tmp_path)
    (entry,) = tmp_path.glob('knife_edge_*.py')
    entry.write_text(entry.read_text()[:200])  # cut short
    again = model_class(KNIFE_FILE, cache_directory=tmp_path)
    assert first.generated.derived and again.generated.derived
    assert again().rates([0.0] * 5, [1.0, 0.0]) == first().rates([0.0] * 5, [1.0, 0.0])


def test_a_cached_system_needs_no_sympy(tmp_path):
    model_class(KNIFE_FILE, cache_directory=tmp_path)
    code = ('import sys; sys.modules["sympy"] = None\n'  # an import of sympy would fail
            'from nh_sim.models.system_file import model_class\n'
            f'cls = model_class({str(KNIFE_FILE)!r}, cache_directory={str(tmp_path)!r})\n'
            'assert not cls.generated.derived\n'
            'print(cls().rates([0.0] * 5, [1.0, 0.0]))')
    subprocess.run([sys.executable, '-c', code], check=True, timeout=60)


def test_without_sympy_an_uncached_file_is_refused_in_one_line(tmp_path):
    system = load(KNIFE_FILE)
    code = ('import sys; sys.modules["sympy"] = None\n'
            'from nh_sim.mechanics.yaml_system import load, compiled\n'
            f'compiled(load({str(KNIFE_FILE)!r}), {str(tmp_path)!r})')
    result = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                            timeout=60)
    assert result.returncode != 0
    assert f'{system.path}: deriving its equations needs sympy' in result.stderr
    assert 'nh_sim[declared]' in result.stderr


def test_relative_paths_are_found_among_the_installed_examples(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert resolve('vertical_disk.yaml', [tmp_path / 'none', REPO / 'systems']) == DISK_FILE
    (tmp_path / 'vertical_disk.yaml').write_text('x')
    assert resolve('vertical_disk.yaml', [REPO / 'systems']).resolve() == \
        (tmp_path / 'vertical_disk.yaml').resolve()  # the current directory first


def test_a_file_is_read_where_the_user_stands_and_a_missing_one_names_every_place(
        tmp_path, cache):
    lines = list(BASE)
    lines[8] = '  - x_dot**2*sin(phi) - y_dot*cos(phi)'
    written(tmp_path, lines, 'mine.yaml')
    code, output = run_to_exit('declared_sim', '-p', 'system_file:=mine.yaml', cwd=tmp_path)
    assert code == 2 and output.startswith('declared_sim: mine.yaml:9: a constraint'), output
    code, output = run_to_exit('declared_sim', '-p', 'system_file:=nowhere.yaml',
                               cwd=tmp_path)
    assert code == 2, output
    line, = output.strip().splitlines()
    assert line.startswith('declared_sim: nowhere.yaml: no such system file; searched '
                           f'{tmp_path / "nowhere.yaml"}, '), line
    assert str(REPO / 'systems' / 'nowhere.yaml') in line, line


def test_dev_run_stays_where_the_user_stands(tmp_path):
    """`./dev run` takes paths as typed, relative to where the user stands (the venv is
    found by the script's own place; `./dev plot` changes directory the same way)."""
    (tmp_path / 'mine.py').write_text('import os; print(os.getcwd())\n')
    result = subprocess.run([str(REPO / 'dev'), 'run', 'python', 'mine.py'], cwd=tmp_path,
                            capture_output=True, text=True, timeout=60)
    assert result.stdout.strip() == str(tmp_path), result.stderr


def as_system_file(declaration):
    """A built-in declaration written as a system file."""
    return yaml.safe_dump(dict(
        name=declaration.name, title=declaration.title,
        coordinates=list(declaration.coordinates),
        parameters={p.name: dict(symbol=p.symbol, default=p.default, range=[p.low, p.high],
                                 unit=p.unit, meaning=p.meaning, **({'note': p.note} if p.note
                                                                    else {}))
                    for p in declaration.parameters},
        kinetic=declaration.kinetic, potential=declaration.potential,
        dissipation=declaration.dissipation, constraints=list(declaration.constraints),
        speeds=dict(declaration.speeds), inputs=dict(declaration.inputs),
        definitions=dict(declaration.definitions),
        **({'attitudes': [dict(frame=a.frame, quaternion=list(a.quaternion), matrix=a.matrix,
                               body=list(a.body), spatial=list(a.spatial))
                          for a in declaration.attitudes], 'fused': list(declaration.fused)}
           if isinstance(declaration, AttitudeDeclaration) else {})), sort_keys=False)


@pytest.mark.parametrize('declaration', [d for d in systems.ALL  # a file has no state order
                                         if not getattr(d, 'order', ())],
                         ids=lambda d: d.name)
def test_every_built_in_declaration_as_a_system_file_generates_the_built_in_code(
        tmp_path, declaration):
    """The loader keeps every field (definitions, potential, dissipation): the module
    generated from the file holds the built-in generated module's code unchanged."""
    path = tmp_path / f'{declaration.name}.yaml'
    path.write_text(as_system_file(declaration))
    system = load(path)
    assert system.declaration == declaration
    check(system)
    header_end = '\nimport numpy as _numpy  # noqa: F401\n'
    built_in = (generate.OUTPUT / f'{declaration.name}.py').read_text().split(header_end)[1]
    assert yaml_system.source(system, 'a test').endswith(built_in)


def scaled(a, b):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    assert a.shape == b.shape
    return float(np.max(np.abs(a - b) / np.maximum(1, np.abs(b)), initial=0.0))


def test_the_redeclared_disk_equals_the_built_in_disk_at_random_states(tmp_path):
    declared_class = model_class(DISK_FILE, cache_directory=tmp_path)
    assert declared_class.state_names == VerticalDisk.state_names
    assert declared_class.input_names == VerticalDisk.input_names
    assert declared_class.joint_names == VerticalDisk.joint_names
    assert declared_class.twist_fields == VerticalDisk.twist_fields
    assert declared_class.modes == VerticalDisk.modes
    assert [p.description for p in declared_class.parameters] == \
        [p.description for p in VerticalDisk.parameters]
    rng = np.random.default_rng(0)
    worst = dict.fromkeys(['rates', 'energy', 'rk4', 'kinematic', 'outputs', 'dla', 'linear'],
                          0.0)
    for _ in range(50):
        values = dict(mass=rng.uniform(0.5, 3), radius=rng.uniform(0.05, 1),
                      inertia_axle=rng.uniform(0.01, 1), inertia_diameter=rng.uniform(0.01, 1))
        ours, theirs = declared_class(**values), VerticalDisk(**values)
        steps = [(m.stepper('dynamic', 1e-3), m.stepper('kinematic', 1e-3),
                  m.discrete_integrator(0.01)) for m in (ours, theirs)]
        for _ in range(20):
            x, u = rng.normal(size=6), rng.normal(size=2)
            worst['rates'] = max(worst['rates'], scaled(ours.rates(x, u), theirs.rates(x, u)))
            worst['energy'] = max(worst['energy'], scaled(ours.energy(x), theirs.energy(x)))
            worst['rk4'] = max(worst['rk4'], scaled(steps[0][0](0.0, x.tolist(), u.tolist()),
                                                    steps[1][0](0.0, x.tolist(), u.tolist())))
            worst['kinematic'] = max(
                worst['kinematic'],
                scaled(ours.kinematic_state(x, u), theirs.kinematic_state(x, u)),
                scaled(steps[0][1](0.0, x.tolist(), u), steps[1][1](0.0, x.tolist(), u)),
                scaled(ours.kinematic_rates(x, u), theirs.kinematic_rates(x, u)))
            a, b = ours.outputs(x), theirs.outputs(x)
            worst['outputs'] = max(worst['outputs'], *(
                scaled(getattr(a, f), getattr(b, f)) for f in a.__dataclass_fields__))
            q, p = steps[1][2].start(x)
            worst['dla'] = max(worst['dla'], scaled(steps[0][2].start(x)[1], p), *(
                scaled(s, t) for s, t in zip(steps[0][2].step(q, p, u), steps[1][2].step(q, p, u))))
            worst['linear'] = max(worst['linear'], *(
                scaled(s, t) for s, t in zip(ours.linearisation(x, u), theirs.linearisation(x, u))))
    print('re-declared disk against disk_sim\'s, worst scaled difference:',
          {k: f'{v:.1e}' for k, v in worst.items()})
    assert max(worst.values()) <= 1e-12, worst


def knife_edge_closed_form(t, omega, g, alpha):
    """Bloch §1.6: x(0) = y(0) = φ(0) = 0, at rest, φ' = ω: (x, y, φ, v) at t."""
    c = g * math.sin(alpha) / (2 * omega**2)
    return (c * math.sin(omega * t)**2, c * (omega * t - 0.5 * math.sin(2 * omega * t)),
            omega * t, 2 * c * omega * math.sin(omega * t))


def test_the_knife_edge_traces_the_cycloid_in_process(tmp_path):
    knife = model_class(KNIFE_FILE, cache_directory=tmp_path)()
    omega = 2.0
    for integrator, tolerance in (('rk4', 1e-9), ('dla', 1e-5)):  # RK4: dt^4, the DLA: dt^2
        sim = Simulation(knife, 'dynamic', 1e-3, [0, 0, 0, 0, omega], integrator)
        times, states = sim.run(3.0, every=100)
        expected = np.array([knife_edge_closed_form(t, omega, knife.gravity, knife.inclination)
                             for t in times])
        error = np.max(np.abs(states[:, :4] - expected))
        print(f'{integrator}: largest deviation from the cycloid {error:.2e}')
        assert error <= tolerance
    errors = []  # the DLA's energy error over 20 s: bounded (it oscillates), O(dt^2)
    for dt in (1e-3, 5e-4):
        sim = Simulation(knife, 'dynamic', dt, [0, 0, 0, 0, omega], 'dla')
        _, states = sim.run(20.0, every=50)
        energies = np.array([knife.energy(s) for s in states])
        errors.append(float(np.max(np.abs(energies - energies[0])) / energies[0]))
    print(f'dla: largest relative energy error over 20 s {errors[0]:.2e} at dt = 1 ms, '
          f'{errors[1]:.2e} at 0.5 ms')
    assert errors[0] <= 1.5e-5 and 3.5 <= errors[0] / errors[1] <= 4.5


# --- over topics -----------------------------------------------------------------

@pytest.fixture
def cache(tmp_path, monkeypatch):
    """A cache of its own for the processes this test starts."""
    monkeypatch.setenv('XDG_CACHE_HOME', str(tmp_path / 'cache'))
    return tmp_path / 'cache'


def ros_args(namespace, **parameters):
    args = ['-r', f'__ns:={namespace}']
    for name, value in parameters.items():
        text = str(value).lower() if isinstance(value, bool) else str(value)
        args += ['-p', f'{name}:={text}']
    return args


def stepped_run(probe, processes, command_topic, command, steps):
    """Each (namespace, process) paused: send ``command``, wait until it is accepted,
    then ~/step ``steps`` times, each step's odom and joint_states awaited before the next
    (:meth:`rosutil.Probe.step`: every stamp certain); {namespace: {stamp: (odom,
    joint_states)}}."""
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    result = {}
    for ns, process in processes:
        topics = [f'{ns}/odom', f'{ns}/joint_states']
        probe.listen(Odometry, topics[0])
        probe.listen(JointState, topics[1])
        probe.wait_for(lambda: all(probe.inbox[t] for t in topics) or not process.running(),
                       30, f'{ns}/odom and joint_states')
        assert process.running(), process.output()
        publisher = probe.publisher(type(command), f'{ns}/{command_topic}')
        publisher.publish(command)
        probe.wait_for(lambda: (diagnostics_of(diagnostics, f'{ns}/') or {})
                       .get('accepted_commands') == '1', 30, f'{ns} accepting the command')
        result[ns] = {}
        for _ in range(steps):
            odom, joints = probe.step(f'{ns}/{process.name}', topics).values()
            result[ns][stamp_seconds(odom)] = (odom, joints)
    return result


def odom_values(msg):
    p, o, v, w = msg.pose.pose.position, msg.pose.pose.orientation, msg.twist.twist.linear, \
        msg.twist.twist.angular
    return [p.x, p.y, p.z, o.w, o.x, o.y, o.z, v.x, v.y, v.z, w.x, w.y, w.z]


class Started(NodeProcess):
    def __init__(self, executable, *args):
        super().__init__(executable, *args)
        self.name = executable


@pytest.mark.parametrize('mode, integrator', [('dynamic', 'rk4'), ('dynamic', 'dla'),
                                              ('kinematic', 'rk4')])
def test_declared_sim_publishes_what_disk_sim_publishes(probe, cache, mode, integrator):
    parameters = dict(DISK_PARAMETERS, mode=mode, integrator=integrator, paused=True,
                      cmd_vel_timeout=0.0, initial_state='[0.1, -0.2, 0.3, 0.4, 0.5, -0.6]')
    processes = [('/declared', Started('declared_sim', *ros_args(
                     '/declared', system_file='systems/vertical_disk.yaml', **parameters))),
                 ('/builtin', Started('disk_sim', *ros_args('/builtin', **parameters)))]
    try:
        if mode == 'dynamic':
            command, topic = Float64MultiArray(data=[0.02, -0.01]), 'effort_cmd'
        else:
            command, topic = Twist(), 'cmd_vel'
            command.linear.x, command.angular.z = 0.4, -0.7
        runs = stepped_run(probe, processes, topic, command, steps=60)
    finally:
        for _, process in processes:
            process.stop()
    declared, builtin = runs['/declared'], runs['/builtin']
    stamps = sorted(t for t in set(declared) & set(builtin) if t > 0)  # after the command
    assert len(stamps) == 60 and stamps[-1] == pytest.approx(1.2), stamps[-3:]
    worst = 0.0
    for t in stamps:
        (a, ja), (b, jb) = declared[t], builtin[t]
        worst = max(worst, float(np.max(np.abs(np.subtract(odom_values(a), odom_values(b))))))
        assert stamp_seconds(ja) == stamp_seconds(jb) == t and list(ja.name) == list(jb.name)
        for field in ('position', 'velocity', 'effort'):
            worst = max(worst, float(np.max(np.abs(np.subtract(getattr(ja, field),
                                                               getattr(jb, field))))))
    moved = odom_values(builtin[stamps[-1]][0])[:2]
    assert np.hypot(moved[0] - 0.1, moved[1] + 0.2) > 0.05  # the disk went somewhere
    print(f'{mode}/{integrator}: {len(stamps)} stamps to t={stamps[-1]:.2f} s, largest '
          f'odom/joint_states difference {worst:.1e}')
    assert worst <= 1e-9


def test_the_config_names_declared_parameters(tmp_path):
    values = shipped_parameters('declared_sim')
    knife = model_class(resolve(values['system_file']), cache_directory=tmp_path)
    specs = {spec.name: spec for spec in [*common_specs(knife), SYSTEM_FILE]}
    assert set(values) <= set(specs), set(values) - set(specs)
    for name, value in values.items():
        assert type(value) is type(specs[name].default), name
        assert specs[name].problem(value) is None, name
    knife(**{p.name: values[p.name] for p in knife.parameters})


def test_the_knife_edge_traces_the_cycloid_over_topics(probe, cache):
    """Started from the shipped config (system_file: knife_edge.yaml, found among the
    examples), spun at ω = 2 rad/s from rest: the cycloid, the conserved energy ½ J ω²
    on /diagnostics, and after ~/reset the cycloid again from the reset's stamp."""
    omega, g, alpha, inertia = 2.0, 9.81, 0.4, 0.1
    process = Started('declared_sim', '--params-file', str(CONFIG),
                      '-p', 'real_time_factor:=5.0', '-p', f'inclination:={alpha}')
    try:
        odom = probe.listen(Odometry, '/odom')
        diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
        probe.wait_for(lambda: len(odom) >= 120 or not process.running(), 30,
                       '120 odometry messages', progress=lambda: len(odom))
        assert process.running(), process.output()
        status = probe.wait_for(lambda: diagnostics_of(diagnostics, '/declared_sim:'), 10,
                                'diagnostics')
        # paused for the reset, so that its state is held (republished) until it has come
        assert probe.set_parameters('/declared_sim', paused=True)[0].successful
        before = len(odom)
        probe.call(Empty, '/declared_sim/reset', Empty.Request())
        reset = probe.wait_for(
            lambda: next((i for i in range(before, len(odom))
                          if odom_values(odom[i])[:7] == [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]),
                         None), 10, 'the reset state')
        assert probe.set_parameters('/declared_sim', paused=False)[0].successful
        # ten steps past the held copies (which may still be arriving after the unpause)
        probe.wait_for(lambda: sum(stamp_seconds(m) > stamp_seconds(odom[reset])
                                   for m in odom[reset:]) >= 10, 30,
                       'ten odometry messages after the reset')
    finally:
        process.stop()
    reset = max(i for i in range(reset, len(odom))
                if stamp_seconds(odom[i]) == stamp_seconds(odom[reset]))  # the last held copy
    worst = 0.0
    for messages, start in ((odom[:before], 0.0), (odom[reset + 1:], stamp_seconds(odom[reset]))):
        for msg in messages:
            x, y, phi, v = knife_edge_closed_form(stamp_seconds(msg) - start, omega, g, alpha)
            expected = [x, y, 0.0, math.cos(phi / 2), 0.0, 0.0, math.sin(phi / 2), v, 0.0, 0.0,
                        0.0, 0.0, omega]
            worst = max(worst, float(np.max(np.abs(np.subtract(odom_values(msg), expected)))))
    print(f'knife edge over topics: {before} odometry messages to '
          f't={stamp_seconds(odom[before - 1]):.2f} s and {len(odom) - reset - 1} after the '
          f'reset, largest deviation from the cycloid {worst:.1e}; energy {status["energy"]}')
    assert stamp_seconds(odom[before - 1]) >= 2.0 and len(odom) - reset - 1 >= 10
    assert worst <= 1e-8
    assert float(status['energy']) == pytest.approx(0.5 * inertia * omega**2, abs=1e-8)


def test_a_malformed_file_ends_declared_sim_with_code_2_and_one_line(tmp_path, cache):
    lines = list(BASE)
    lines[8] = '  - x_dot**2*sin(phi) - y_dot*cos(phi)'
    path = written(tmp_path, lines, 'bad.yaml')
    code, output = run_to_exit('declared_sim', '-p', f'system_file:={path}')
    assert code == 2, output
    assert output.strip().splitlines() == [
        f'declared_sim: {path}:9: a constraint is not linear in the velocities (its second '
        'derivative by x_dot*x_dot is not 0)'], output
