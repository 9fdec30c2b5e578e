"""System files with an SO(3) attitude and with affine, time-dependent constraints (issue 18).

- systems/heavy_top.yaml (an attitude, the potential in the rotation's entry R_33): its
  generated rates equal, at random states and parameters, the Euler–Lagrange equations
  derived here with sympy in ZXZ Euler angles (R = Rz(φ) Rx(θ) Rz(ψ), Ω from Rᵀ Ṙ);
  over topics the energy and the vertical angular momentum e₃·R I Ω stay;
- systems/ball_on_turning_plate.yaml (an attitude and two affine constraints with the
  plate's rate Ω̃(t) = Ω₀ + ε sin νt): its rates equal the Lagrange–d'Alembert equations
  with the constraints A(q, t) q' + b(q, t) = 0 derived here in Euler angles
  (:class:`lagrange_dalembert.AffineLagrangeDalembert`); the homogeneous ball
  (J = m k², Bloch (1.9.16)–(1.9.17)): m ẍ = F_x, m k² ω̇ = (−a e₃) × F and the
  differentiated constraints give ẍ = −β (Ω̃ y)', ÿ = β (Ω̃ x)', β = k²/(a² + k²), so
  ẋ + β Ω̃(t) y and ẏ − β Ω̃(t) x are constant, and for ε = 0 the centre runs on a
  circle about r + e₃ × ṙ/(β Ω̃) (the text's circles); the energy E = T (inertial frame)
  changes at the power F_c·v₀ the generated ``energy_terms`` report, a run whose energy
  the plate pumps is not faulted, and without that power its steps would be;
- a planar file with the time and no attitude (a knife edge on a moving belt) is
  Lagrange–d'Alembert with its affine constraint too, published as a planar vehicle;
- systems/rattleback.yaml (an attitude, rolling, its contact point ``kept``): its rates
  equal rattleback_sim's, and a ``kept`` name that is no definition, or one that depends
  on the velocities, is refused on its line.
"""

import functools
import math

import numpy as np
import pytest
import sympy as sp
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Odometry
from scipy.spatial.transform import Rotation

from lagrange_dalembert import AffineLagrangeDalembert, LagrangeDalembert
from nh_sim.models.system_file import ENERGY_SLACK, energy_problem, model_class
from nh_sim.simulation import Simulation
from rosutil import REPO, NodeProcess, diagnostics_of, stamp_seconds

TOP = REPO / 'systems' / 'heavy_top.yaml'
BALL = REPO / 'systems' / 'ball_on_turning_plate.yaml'
RATTLEBACK = REPO / 'systems' / 'rattleback.yaml'


@pytest.fixture(scope='module')
def cache(tmp_path_factory):
    return tmp_path_factory.mktemp('cache')


@pytest.fixture(scope='module')
def top(cache):
    return model_class(TOP, cache_directory=cache)


@pytest.fixture(scope='module')
def ball(cache):
    return model_class(BALL, cache_directory=cache)


# --- the derivations in Euler angles ------------------------------------------------

ANGLES = sp.symbols('phi theta psi', real=True)
RATES = sp.symbols('phi_dot theta_dot psi_dot', real=True)


@functools.lru_cache(maxsize=None)
def euler_rotation():
    """R = Rz(φ) Rx(θ) Rz(ψ) and its body angular velocity, composed:
    Ω = Rz(ψ)ᵀ Rx(θ)ᵀ φ' e₃ + Rz(ψ)ᵀ θ' e₁ + ψ' e₃ (= (Rᵀ Ṙ)^∨, checked below)."""
    phi, theta, psi = ANGLES
    phi_dot, theta_dot, psi_dot = RATES

    def rz(a):
        return sp.Matrix([[sp.cos(a), -sp.sin(a), 0], [sp.sin(a), sp.cos(a), 0], [0, 0, 1]])

    rx = sp.Matrix([[1, 0, 0], [0, sp.cos(theta), -sp.sin(theta)],
                    [0, sp.sin(theta), sp.cos(theta)]])
    omega = rz(psi).T * (rx.T * sp.Matrix([0, 0, phi_dot]) + sp.Matrix([theta_dot, 0, 0])) \
        + sp.Matrix([0, 0, psi_dot])
    return rz(phi) * rx * rz(psi), omega.applyfunc(sp.expand)


def quaternion(angles):
    """(w, x, y, z) of Rz(φ) Rx(θ) Rz(ψ) (scipy: intrinsic ZXZ)."""
    x, y, z, w = Rotation.from_euler('ZXZ', angles).as_quat()
    return [float(w), float(x), float(y), float(z)]


class BodyRates:
    """Ω and Ω̇ = ∂Ω/∂q q' + ∂Ω/∂q' q'' of the Euler angles (numbers)."""

    def __init__(self, omega):
        q, v = sp.Matrix(ANGLES), sp.Matrix(RATES)
        self.omega = sp.lambdify([*ANGLES, *RATES], omega)
        self.rate = sp.lambdify([*ANGLES, *RATES, *sp.symbols('a1:4', real=True)],
                                omega.jacobian(q) * v + omega.jacobian(v) * sp.Matrix(
                                    sp.symbols('a1:4', real=True)))

    def __call__(self, angles, rates, accelerations):
        return (np.array(self.omega(*angles, *rates), dtype=float).ravel(),
                np.array(self.rate(*angles, *rates, *accelerations), dtype=float).ravel())


def scaled(a, b):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return float(np.max(np.abs(a - b) / np.maximum(1.0, np.abs(b))))


def test_scipy_and_the_derivation_agree_on_the_rotation():
    """R is scipy's intrinsic ZXZ, and Ω̂ = Rᵀ Ṙ at a point."""
    r, omega = euler_rotation()
    at = dict(zip((*ANGLES, *RATES), (0.3, 1.1, -0.7, 0.4, -1.2, 2.1)))
    numeric = np.array(r.subs(at), dtype=float)
    assert np.allclose(numeric, Rotation.from_euler('ZXZ', [at[a] for a in ANGLES]).as_matrix(),
                       atol=1e-14)
    r_dot = sum((sp.diff(r, a) * v for a, v in zip(ANGLES, RATES)), sp.zeros(3, 3))
    hat = np.array((r.T * r_dot).subs(at), dtype=float)
    w = np.array(omega.subs(at), dtype=float).ravel()
    assert np.allclose(hat, [[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]], atol=1e-14)


def random_parameters(model, rng):
    return {p.name: float(rng.uniform(max(p.low, -2.0), min(p.high, 2.0)) if p.low < 0
                          else rng.uniform(0.5, 2.0) * p.default or rng.uniform(0.5, 2.0))
            for p in model.parameters}


def draws(model_class, seed, count=200):
    """(rng, parameter values, the model with them, ZXZ angles away from the chart's
    singularity θ = 0, π, their rates), ``count`` times."""
    rng = np.random.default_rng(seed)
    for _ in range(count):
        values = random_parameters(model_class, rng)
        yield (rng, values, model_class(**values),
               [rng.uniform(-3, 3), rng.uniform(0.3, 2.8), rng.uniform(-3, 3)],
               rng.uniform(-3, 3, 3))


def quaternion_rate(q, omega):
    """½ P ⊗ (0, Ω)."""
    w, x, y, z = q
    a, b, c = omega
    return 0.5 * np.array([-x * a - y * b - z * c, w * a + y * c - z * b,
                           w * b - x * c + z * a, w * c + x * b - y * a])


def test_the_heavy_top_is_the_euler_lagrange_top_at_random_states(top):
    r, omega = euler_rotation()
    m, g, l, u = sp.symbols('m g l u', real=True)
    inertia = sp.symbols('I1:4', real=True)
    lagrangian = sum(i * w**2 for i, w in zip(inertia, omega)) / 2 - m * g * l * r[2, 2]
    forces = [u * sp.diff(omega[2], v) for v in RATES]  # the torque about body axis 3
    derived = LagrangeDalembert(lagrangian, ANGLES, RATES, forces=forces,
                                symbols=[m, g, l, *inertia, u])
    body = BodyRates(omega)
    worst = 0.0
    for rng, values, model, angles, rates in draws(top, 18):
        torque = rng.uniform(-1, 1)
        accelerations, _ = derived([values['mass'], values['gravity'], values['length'],
                                    *(values[f'inertia{i}'] for i in (1, 2, 3)), torque],
                                   angles, rates)
        w, w_dot = body(angles, rates, accelerations)
        q = quaternion(angles)
        got = model.rates([*q, *w], [torque])
        worst = max(worst, scaled(got[4:7], w_dot), scaled(got[:4], quaternion_rate(q, w)))
    print(f'heavy top: largest scaled difference from the Euler-angle derivation {worst:.1e}')
    assert worst <= 1e-10


def plate_rate(values, t):
    return values['plate_rate'] + values['plate_wobble'] * math.sin(values['wobble_frequency']
                                                                    * t)


def test_the_ball_on_the_turning_plate_is_lagrange_dalembert_at_random_states(ball):
    r, omega_body = euler_rotation()
    x, y, t, m, a, u1, u2 = sp.symbols('x y t m a u1 u2', real=True)
    x_dot, y_dot = sp.symbols('x_dot y_dot', real=True)
    inertia = sp.symbols('J1:4', real=True)
    omega0, eps, nu = sp.symbols('Omega0 eps nu', real=True)
    plate = omega0 + eps * sp.sin(nu * t)
    omega = r * omega_body  # spatial
    lagrangian = m / 2 * (x_dot**2 + y_dot**2) + sum(
        j * w**2 for j, w in zip(inertia, omega_body)) / 2
    constraints = [x_dot - a * omega[1] + plate * y, y_dot + a * omega[0] - plate * x]
    q, v = [x, y, *ANGLES], [x_dot, y_dot, *RATES]
    names = [m, a, *inertia, omega0, eps, nu, u1, u2]
    derived = AffineLagrangeDalembert(lagrangian, q, v, constraints, t,
                                      forces=[u1, u2, 0, 0, 0], symbols=names)
    body = BodyRates(omega_body)
    spatial = sp.lambdify([*ANGLES, *RATES], omega)
    worst = 0.0
    for rng, values, model, angles, rates in draws(ball, 19):
        px, py, time = rng.uniform(-2, 2, 3)
        w = np.array(spatial(*angles, *rates), dtype=float).ravel()
        turning = plate_rate(values, time)
        vx, vy = values['radius'] * w[1] - turning * py, -values['radius'] * w[0] + turning * px
        forces = rng.uniform(-1, 1, 2)
        accelerations, _ = derived([values[p.name] for p in ball.parameters] + list(forces),
                                   time, [px, py, *angles], [vx, vy, *rates])
        w_body, w_dot = body(angles, rates, accelerations[2:])
        state = [px, py, *quaternion(angles), *w_body, time]
        got = model.rates(state, list(forces))
        worst = max(worst, scaled(got[:2], [vx, vy]), scaled(got[6:9], w_dot),
                    scaled(got[2:6], quaternion_rate(state[2:6], w_body)))
        assert got[9] == 1.0
    print(f'ball on the turning plate: largest scaled difference from Lagrange-d\'Alembert '
          f'{worst:.1e}')
    assert worst <= 1e-10


BELT = """name: belt_skate
coordinates: [x, y, phi]
parameters:
  mass: {symbol: m, default: 1.0, range: [0.1, 10.0], unit: kg}
  inertia: {symbol: J, default: 0.1, range: [0.01, 1.0], unit: kg m^2}
  belt: {symbol: c, default: 0.5, range: [-10.0, 10.0], unit: m/s}
kinetic: m/2*(x_dot**2 + y_dot**2) + J/2*phi_dot**2
constraints:   # the blade does not slip on a belt running along x at c sin t
  - (x_dot - c*sin(t))*sin(phi) - y_dot*cos(phi)
speeds:
  v: x_dot*cos(phi) + y_dot*sin(phi)
  phi_dot: phi_dot
odometry: {x: x, y: y, yaw: phi}
"""


def test_a_planar_file_with_the_time_is_lagrange_dalembert_at_random_states(tmp_path, cache):
    """Without an attitude: a knife edge on a belt, (x' − c sin t) sin φ − y' cos φ = 0."""
    path = tmp_path / 'belt.yaml'
    path.write_text(BELT)
    belt = model_class(path, cache_directory=cache)
    assert belt.state_names == ('x', 'y', 'phi', 'v', 'phi_dot', 't')
    x, y, phi, t, m, j, c = sp.symbols('x y phi t m J c', real=True)
    v = sp.symbols('x_dot y_dot phi_dot', real=True)
    derived = AffineLagrangeDalembert(
        m / 2 * (v[0]**2 + v[1]**2) + j / 2 * v[2]**2, [x, y, phi], v,
        [(v[0] - c * sp.sin(t)) * sp.sin(phi) - v[1] * sp.cos(phi)], t, symbols=[m, j, c])
    rng = np.random.default_rng(20)
    worst = 0.0
    for _ in range(100):
        values = random_parameters(belt, rng)
        px, py, angle, speed, turn, time = rng.uniform(-2, 2, 6)
        cs, sn = math.cos(angle), math.sin(angle)
        drift = values['belt'] * math.sin(time)
        vx, vy = np.linalg.solve([[sn, -cs], [cs, sn]], [drift * sn, speed])
        a, _ = derived(list(values.values()), time, [px, py, angle], [vx, vy, turn])
        speed_rate = a[0] * cs + a[1] * sn + turn * (-vx * sn + vy * cs)
        got = belt(**values).rates([px, py, angle, speed, turn, time], [])
        worst = max(worst, scaled(got, [vx, vy, turn, speed_rate, a[2], 1.0]))
    print(f'belt skate: largest scaled difference from Lagrange-d\'Alembert {worst:.1e}')
    assert worst <= 1e-10
    out = belt().outputs([0.0, 0.0, 0.3, 1.0, 0.5, 0.0])
    assert out.linear_velocity[:2] == pytest.approx((1.0, 0.0)) and out.angular_velocity[2] == 0.5


# --- the oracles of the text ----------------------------------------------------------

HOMOGENEOUS = dict(mass=1.0, radius=0.1, inertia1=0.004, inertia2=0.004, inertia3=0.004)


def centre_velocity(values, state):
    """ṙ of the rolling condition (spatial ω = R Ω)."""
    q = state[2:6]
    w = Rotation.from_quat([*q[1:], q[0]]).apply(state[6:9])
    turning = plate_rate(values, state[9])
    a = values['radius']
    return np.array([a * w[1] - turning * state[1], -a * w[0] + turning * state[0]])


def integrals(values, state):
    """(ẋ + β Ω̃ y, ẏ − β Ω̃ x) of the homogeneous ball (module docstring)."""
    k2 = values['inertia1'] / values['mass']
    beta = k2 / (values['radius']**2 + k2)
    v = centre_velocity(values, state)
    turning = beta * plate_rate(values, state[9])
    return np.array([v[0] + turning * state[1], v[1] - turning * state[0]])


START = [0.5, -0.2, *quaternion((0.3, 1.0, -0.4)), 4.0, -3.0, 2.0, 0.0]


def test_the_homogeneous_ball_keeps_its_integrals_on_the_wobbling_plate(ball):
    values = dict(HOMOGENEOUS, plate_rate=1.0, plate_wobble=0.8, wobble_frequency=1.5)
    sim = Simulation(ball(**values), 'dynamic', 1e-3, START)
    _, states = sim.run(10.0, every=100)
    found = np.array([integrals(values, s) for s in states])
    drift = float(np.max(np.abs(found - found[0])))
    speeds = [np.hypot(*centre_velocity(values, s)) for s in states]
    print(f'wobbling plate: integrals {found[0]}, largest drift over 10 s {drift:.1e}; the '
          f'speed of the centre from {min(speeds):.3f} to {max(speeds):.3f} m/s')
    assert drift <= 1e-9
    assert max(speeds) - min(speeds) > 0.1  # the plate's varying rate changes the motion


def test_on_a_steadily_turning_plate_the_centre_runs_on_a_circle(ball):
    values = dict(HOMOGENEOUS, plate_rate=2.0, plate_wobble=0.0, wobble_frequency=1.0)
    k2 = values['inertia1'] / values['mass']
    rate = k2 / (values['radius']**2 + k2) * values['plate_rate']
    sim = Simulation(ball(**values), 'dynamic', 1e-3, START)
    _, states = sim.run(2 * math.pi / rate, every=50)  # one turn of the circle
    centres, radii = [], []
    for s in states:
        v = centre_velocity(values, s)
        centre = np.array(s[:2]) + np.array([-v[1], v[0]]) / rate
        centres.append(centre)
        radii.append(np.hypot(*(np.array(s[:2]) - centre)))
    centres = np.array(centres)
    print(f'steady plate: circle of radius {radii[0]:.4f} m about {centres[0]}, largest '
          f'drift of the centre {np.max(np.abs(centres - centres[0])):.1e} m')
    # RK4's error at dt = 1 ms over the turn (the body spins up to 17 rad/s): 1.3e-7 m
    assert np.max(np.abs(centres - centres[0])) <= 1e-6
    assert np.max(np.abs(np.array(radii) - radii[0])) <= 1e-6 and radii[0] > 0.05


PUMPED = dict(HOMOGENEOUS, plate_rate=0.0, plate_wobble=50.0, wobble_frequency=20.0)


def test_the_energy_changes_at_the_power_of_the_constraints(ball):
    """dE/dt (central differences of E along the run) = the reported power F_c·v₀; a run
    the plate pumps is not faulted, and with that power left out its steps would be."""
    model = ball(**PUMPED)
    dt = 1e-4
    sim = Simulation(model, 'dynamic', dt, [1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    _, states = sim.run(0.3, every=1)
    states = [list(map(float, s)) for s in states]
    energies = np.array([model.energy(s) for s in states])
    terms = model.generated.energy_terms(*model._bound)
    powers = np.array([terms(s, [0.0, 0.0])[2] for s in states])
    rate = (energies[2:] - energies[:-2]) / (2 * dt)
    error = float(np.max(np.abs(rate - powers[1:-1])) / np.max(np.abs(powers)))
    print(f'pumped ball: energy from {energies[0]:.3g} to {energies.max():.3g} J, power up to '
          f'{np.max(np.abs(powers)):.3g} W; dE/dt against the power: {error:.1e} relative')
    # central differences at h = 0.1 ms of a plate at ν = 20 rad/s: (νh)² ~ 4e-6
    assert energies.max() > 10 * energies[0] + 1.0 and error <= 2e-5
    coarse = 1e-3
    unpowered = lambda x, u: (*terms(x, u)[:2], 0.0)  # noqa: E731
    faults = [energy_problem(unpowered, a, b, [0.0, 0.0], coarse) is not None
              for a, b in zip(states[::10], states[10::10])]
    assert not any(energy_problem(terms, a, b, [0.0, 0.0], coarse)
                   for a, b in zip(states[::10], states[10::10]))
    assert any(faults), f'the check without the power is vacuous here ({ENERGY_SLACK=})'
    Simulation(model, 'dynamic', coarse, states[0]).run(1.0)  # the checked steps: no fault


# --- over topics ------------------------------------------------------------------------

def stepped(probe, system_file, initial_state, steps, **parameters):
    """declared_sim paused on ``system_file``, ~/step'ped ``steps`` times: the odometry of
    each step and the last /diagnostics status."""
    arguments = ['-r', '__ns:=/filed', '-p', f'system_file:={system_file}', '-p', 'paused:=true',
                 '-p', f'initial_state:={list(initial_state)}']
    for name, value in parameters.items():
        arguments += ['-p', f'{name}:={value}']
    process = NodeProcess('declared_sim', *arguments)
    try:
        odom = probe.listen(Odometry, '/filed/odom')
        diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
        probe.wait_for(lambda: odom or not process.running(), 60, 'the first odometry')
        assert process.running(), process.output()
        messages = [probe.step('/filed/declared_sim', ['/filed/odom'])['/filed/odom']
                    for _ in range(steps)]
        status = probe.wait_for(lambda: diagnostics_of(diagnostics, '/filed/declared_sim:'),
                                30, 'diagnostics')
    finally:
        process.stop()
    return messages, status


def spatial_velocity(msg):
    o, v = msg.pose.pose.orientation, msg.twist.twist.linear
    return Rotation.from_quat([o.x, o.y, o.z, o.w]).apply([v.x, v.y, v.z])


def test_over_topics_the_ball_keeps_its_integrals(probe, tmp_path, monkeypatch):
    monkeypatch.setenv('XDG_CACHE_HOME', str(tmp_path))
    values = dict(HOMOGENEOUS, plate_rate=1.0, plate_wobble=0.8, wobble_frequency=1.5)
    messages, status = stepped(probe, 'ball_on_turning_plate.yaml', START, 40,
                               **{k: v for k, v in values.items()})
    k2 = values['inertia1'] / values['mass']
    beta = k2 / (values['radius']**2 + k2)
    found = []
    for msg in messages:
        p, t = msg.pose.pose.position, stamp_seconds(msg)
        v = spatial_velocity(msg)
        turning = beta * plate_rate(values, t)
        found.append([v[0] + turning * p.y, v[1] - turning * p.x])
    found = np.array(found)
    expected = integrals(values, START)
    worst = float(np.max(np.abs(found - expected)))
    print(f'over topics: {len(messages)} steps to t = {stamp_seconds(messages[-1]):.2f} s, '
          f'integrals {expected}, largest deviation {worst:.1e}; energy {status["energy"]}')
    assert stamp_seconds(messages[-1]) > stamp_seconds(messages[0]) > 0.0
    assert worst <= 1e-8


def test_over_topics_the_top_keeps_its_energy_and_vertical_momentum(probe, top, tmp_path,
                                                                    monkeypatch):
    monkeypatch.setenv('XDG_CACHE_HOME', str(tmp_path))
    start = [*quaternion((0.2, 0.8, 0.0)), 0.5, -0.3, 20.0]
    messages, status = stepped(probe, 'heavy_top.yaml', start, 40)
    model = top()
    inertia = np.array([model.inertia1, model.inertia2, model.inertia3])

    def vertical(msg):
        o, w = msg.pose.pose.orientation, msg.twist.twist.angular
        return Rotation.from_quat([o.x, o.y, o.z, o.w]).apply(inertia * [w.x, w.y, w.z])[2]

    def energy(msg):
        o, w = msg.pose.pose.orientation, msg.twist.twist.angular
        height = Rotation.from_quat([o.x, o.y, o.z, o.w]).as_matrix()[2, 2]
        return 0.5 * inertia @ np.square([w.x, w.y, w.z]) + (
            model.mass * model.gravity * model.length * height)

    initial = model.energy(start)
    momentum = [vertical(m) for m in messages]
    energies = [energy(m) for m in messages]
    turned = messages[-1].pose.pose.orientation
    print(f'heavy top over topics: energy {initial:.6f} J, largest change '
          f'{max(abs(e - initial) for e in energies):.1e}; vertical momentum {momentum[0]:.6f}, '
          f'largest change {max(abs(m - momentum[0]) for m in momentum):.1e}')
    assert max(abs(e - initial) for e in energies) <= 1e-7
    assert max(abs(m - momentum[0]) for m in momentum) <= 1e-7
    assert float(status['energy']) == pytest.approx(initial, abs=1e-7)
    assert abs(turned.w - start[0]) > 1e-3  # it moved


def test_the_rattleback_file_is_rattleback_sim(cache):
    """The file's state is (x, y, q, ω), rattleback_sim's (q, ω, x, y): the same rates."""
    from nh_sim.models.rattleback import Rattleback
    model, reference = model_class(RATTLEBACK, cache_directory=cache)(), Rattleback()
    rng = np.random.default_rng(12)
    for _ in range(100):
        tilt = Rotation.from_rotvec([*rng.uniform(-0.4, 0.4, 2), 0.0]) \
            * Rotation.from_euler('z', rng.uniform(-math.pi, math.pi))
        q, w, xy = np.roll(tilt.as_quat(), 1), rng.normal(0, 3, 3), rng.normal(size=2)
        got = np.array(model.rates([*xy, *q, *w], []))
        expected = np.array(reference.rates([*q, *w, *xy], []))
        expected = np.concatenate([expected[7:], expected[:7]])
        assert np.max(np.abs(got - expected)) <= 1e-12 * max(1.0, np.max(np.abs(expected)))


@pytest.mark.parametrize('kept, words', [('[r1, nothing]', "'nothing' is not a definition"),
                                         ('[r1, v1]', 'must not depend on the velocities'),
                                         ('["__import__(\'os\').system(\'x\')"]',
                                          'not a usable name')])
def test_a_bad_kept_name_is_refused_on_its_line(tmp_path, kept, words):
    from nh_sim.mechanics.yaml_system import SystemFileError, check, load
    lines = RATTLEBACK.read_text().splitlines()
    line = next(i for i, text in enumerate(lines) if text.startswith('kept:'))
    lines[line] = f'kept: {kept}'
    path = tmp_path / 'rattleback.yaml'
    path.write_text('\n'.join(lines) + '\n')
    with pytest.raises(SystemFileError) as refused:
        check(load(path))
    assert str(refused.value).startswith(f'{path}:{line + 1}: ') and words in str(refused.value)


@pytest.mark.parametrize('fused, words', [('[rk4, rk4]', "'rk4' is not one of"),
                                          ('[euler]', "'euler' is not one of"),
                                          ('["__import__(\'os\').system(\'x\')"]',
                                           'not a usable name')])
def test_a_bad_fused_integrator_is_refused_on_its_line(tmp_path, fused, words):
    from nh_sim.mechanics.yaml_system import SystemFileError, load
    lines = RATTLEBACK.read_text().splitlines() + [f'fused: {fused}']
    path = tmp_path / 'rattleback.yaml'
    path.write_text('\n'.join(lines) + '\n')
    with pytest.raises(SystemFileError) as refused:
        load(path)
    assert str(refused.value).startswith(f'{path}:{len(lines)}: ') and words in str(refused.value)


def test_fused_steps_are_chosen_in_a_file_with_attitudes_only(tmp_path):
    from nh_sim.mechanics.yaml_system import SystemFileError, load
    assert load(RATTLEBACK).declaration.fused == ('rk4', 'dopri5')  # the default
    path = tmp_path / 'rattleback.yaml'
    path.write_text(RATTLEBACK.read_text() + 'fused: [dop853]\n')
    assert load(path).declaration.fused == ('dop853',)
    disk = tmp_path / 'vertical_disk.yaml'
    disk.write_text((REPO / 'systems' / 'vertical_disk.yaml').read_text() + 'fused: [rk4]\n')
    with pytest.raises(SystemFileError, match='the section fused needs attitudes'):
        load(disk)
