"""The nonlinear Whipple bicycle (bicycle_sim) against the paper's linearised equations
and its own energy; over topics, the shipped benchmark bicycle stepped in lock-step.

Oracles: the energy T + V is conserved without inputs; a small roll decays at 5 m/s
(inside the self-stable band 4.29-6.02 m/s of Meijaard et al. 2007), grows in the weave
at 3 m/s and in the slow capsize at 7 m/s; started in an eigenvector of the linearised
equations (3.9) at a small amplitude, the motion grows or decays at its eigenvalue (the
linearisation comes from its own derivation, nh_sim.mechanics.derive_bodies.linearise).
"""

import random

import numpy as np
import pytest
import sympy as sp
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from nav_msgs.msg import Odometry
from scipy.optimize import curve_fit
from sensor_msgs.msg import JointState
from std_srvs.srv import Empty

from nh_sim.mechanics import generate, generate_bodies
from nh_sim.mechanics.derive_bodies import kinematics
from nh_sim.mechanics.systems import WHIPPLE_BICYCLE
from nh_sim.models.bicycle import FALL_ROLL, WhippleBicycle
from nh_sim.models.bicycle_linear import LinearBicycle
from nh_sim.simulation import Simulation
from rosutil import REPO, NodeProcess, diagnostics_of, shipped_parameters, stamp_seconds

TOLERANCE = (1e-11, 1e-11)
ROLL, STEER, ROLL_RATE, STEER_RATE, WHEEL_RATE = 3, 5, 8, 9, 10


def upright(model, speed, roll=0.0, steer=0.0, roll_rate=0.0, steer_rate=0.0):
    x = np.zeros(len(model.state_names))
    x[[ROLL, STEER, ROLL_RATE, STEER_RATE]] = roll, steer, roll_rate, steer_rate
    x[WHEEL_RATE] = speed / model.rear_wheel_radius
    return x


def run(model, x0, duration, dt=0.01):
    sim = Simulation(model, 'dynamic', dt, x0, 'dopri5', TOLERANCE)
    times, states = sim.run(duration)
    assert sim.fault is None, sim.fault
    return np.asarray(times), np.asarray(states)


def test_the_generated_module_is_its_declaration():
    path = generate.OUTPUT / f'whipple_bicycle{generate_bodies.MOTION_SUFFIX}.py'
    assert path.read_text() == generate_bodies.generate_motion(WHIPPLE_BICYCLE)


def test_the_inertia_forces_are_lagranges():
    """h of the generated M q'' + h = Q u (body by body, Kane's form) equals
    d/dt ∂T/∂q' − ∂T/∂q + ∂V/∂q of the declaration's T and V at random states: with the
    rates w substituted, Lagrange's form at q'' = 0 is ∂(M(q) w)/∂q w − ∂T(q, w)/∂q +
    ∂V/∂q, each derivative by the complex step (exact to the rounding, no subtraction)
    of M(q) w, T(q, w) and V(q) compiled here by sympy's lambdify."""
    k = kinematics(WHIPPLE_BICYCLE)
    numbers = k.defaults()
    model = WhippleBicycle()
    potential = sp.lambdify([k.q], k.potential.xreplace(numbers), 'numpy')
    step = 1e-30
    rng = random.Random(3)
    for _ in range(2):
        q = np.array([rng.uniform(-0.6, 0.6) for _ in k.q])
        w = np.array([rng.uniform(-0.6, 0.6) for _ in k.q_dot])
        momentum = k.momentum(sp.Matrix(w)).xreplace(numbers)  # M(q) w
        p = sp.lambdify([k.q], list(momentum), 'numpy')
        kinetic = sp.lambdify([k.q], (sp.Matrix(w).T * momentum)[0] / 2, 'numpy')

        def gradient(f):  # the columns ∂f/∂q_j at q
            return np.array([np.imag(f(q + 1j * step * e)) / step
                             for e in np.eye(len(q))]).T
        b = gradient(p) @ w - gradient(kinetic) + gradient(potential)
        _, force, _ = model._dynamics(q.tolist(), w.tolist())
        a = np.array(force)
        print(f'Kane against Lagrange: {np.max(np.abs(a - b)):.1e} of {np.max(np.abs(b)):.1e}')
        assert np.allclose(a, b, rtol=1e-12, atol=1e-11)


def test_energy_is_conserved_without_input():
    """20 s from a wobbling start at 4 m/s: T + V to 1e-9 relative, the pitch on the
    holonomic constraint's root all along."""
    model = WhippleBicycle()
    times, states = run(model, upright(model, 4.0, roll=0.1, steer=0.05, roll_rate=0.2), 20.0,
                        dt=0.05)
    energy = np.array([model.energy(x) for x in states])
    drift = np.max(np.abs(energy - energy[0])) / abs(energy[0])
    print(f'energy {energy[0]:.6f} J, drift {drift:.1e} relative over {times[-1]:.0f} s')
    assert drift < 1e-9
    assert np.ptp(states[:, ROLL]) > 0.01  # it moved
    for x in states[::40]:
        height, _ = model._pitch.residual(x[ROLL], x[STEER], x[4])
        assert abs(height) < 1e-14


# (speed, grows, horizon): the capsize mode is slow at 5 m/s (−0.32 /s) and at 7 m/s (0.10 /s)
@pytest.mark.parametrize('speed, grows, horizon', [(5.0, False, 10.0), (3.0, True, 2.0),
                                                   (7.0, True, 12.0)])
def test_a_small_roll_decays_only_inside_the_self_stable_band(speed, grows, horizon):
    model = WhippleBicycle()
    times, states = run(model, upright(model, speed, roll=0.05 if not grows else 0.005),
                        horizon)
    late = np.max(np.abs(states[times > horizon - 1.0, ROLL]))
    start = abs(states[0, ROLL])
    print(f'{speed} m/s: |roll| from {start} to {late:.2e} rad')
    assert (late > 2 * start) if grows else (late < 0.1 * start)


def modes(speed):
    """The eigenvalues (with eigenvectors over (φ, δ, φ', δ')) of the slower modes: all but
    the fastest decaying one (gone within a publish period)."""
    values, vectors = np.linalg.eig(LinearBicycle().state_matrices(speed)[0])
    order = np.argsort(-values.real)
    kept = [i for i in order[:3] if values[i].imag >= 0]
    return [(values[i], vectors[:, i]) for i in kept]


@pytest.mark.parametrize('speed', [3.0, 5.0, 7.0])
def test_small_motions_grow_and_decay_at_the_linearised_eigenvalues(speed):
    """From amplitude 1e-4 in an eigenvector of (3.9): the fitted growth (or decay) rate
    and frequency within 1 % of the eigenvalue's."""
    model = WhippleBicycle()
    for value, vector in modes(speed):
        vector = 1e-4 * vector / np.max(np.abs(vector))
        x0 = upright(model, speed, *np.real(vector))
        duration = min(3.0, 3.0 / abs(value.real))
        times, states = run(model, x0, duration)
        roll = states[:, ROLL]
        if value.imag == 0:
            def shape(t, a, s):
                return a * np.exp(s * t)
            p0 = (roll[0], value.real)
        else:
            def shape(t, a, b, s, w):
                return np.exp(s * t) * (a * np.cos(w * t) + b * np.sin(w * t))
            p0 = (roll[0], 0.0, value.real, value.imag)
        fitted, _ = curve_fit(shape, times, roll, p0=p0, maxfev=20000)
        rate = fitted[len(p0) // 2] if value.imag == 0 else complex(fitted[2], fitted[3])
        print(f'{speed} m/s: eigenvalue {value:.6f}, fitted {rate:.6f}, '
              f'{abs(rate - value) / abs(value):.1e} relative')
        assert abs(rate.real - value.real) <= 0.01 * abs(value.real)
        assert abs(rate.imag - value.imag) <= 0.01 * abs(value.imag)


def test_a_fall_is_a_fault():
    model = WhippleBicycle()
    sim = Simulation(model, 'dynamic', 0.02, upright(model, 1.0, roll=0.05), 'dopri5', TOLERANCE)
    sim.run(5.0)
    assert sim.fault is not None and 'fell over' in sim.fault
    assert abs(sim.state[ROLL]) >= FALL_ROLL - 0.1


@pytest.mark.parametrize('change, reason', [
    (dict(rear_frame_mass=-1.0), 'mass'),
    (dict(front_frame_inertia_xz=0.2), 'not positive definite'),
    (dict(rear_frame_inertia_zz=30.0), 'triangle inequality'),
    (dict(wheelbase=0.5), 'cannot touch the ground'),
])
def test_what_is_not_a_bicycle_is_refused_with_its_reason(change, reason):
    with pytest.raises(ValueError, match=reason):
        WhippleBicycle(**change)


@pytest.fixture(scope='module')
def shipped_sim():
    """The shipped benchmark bicycle, paused: stepped one publish period at a time."""
    process = NodeProcess('bicycle_sim', '--params-file', str(REPO / 'config/bicycle_sim.yaml'),
                          '-r', '__ns:=/test_bicycle', '-p', 'paused:=true')
    yield process
    assert process.stop() == 0, process.output()[-3000:]


NODE = '/test_bicycle/bicycle_sim'


def test_the_shipped_bicycle_in_lock_step_is_the_model(shipped_sim, probe):
    """50 steps of the shipped config over ~/step: every joint_states and odom equals an
    in-process Simulation of the same model to 1e-9; the roll decays (5 m/s); a fall is an
    ERROR that ~/reset clears."""
    topics = ['/test_bicycle/odom', '/test_bicycle/joint_states']
    odom = probe.listen(Odometry, topics[0])
    joints = probe.listen(JointState, topics[1])
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    probe.wait_for(lambda: (odom and joints) or not shipped_sim.running(), 90.0,
                   'the paused bicycle')
    assert shipped_sim.running(), shipped_sim.output()
    probe.call(Empty, f'{NODE}/reset', Empty.Request())
    shipped = shipped_parameters('bicycle_sim')
    model = WhippleBicycle(**{p.name: shipped[p.name] for p in WhippleBicycle.parameters})
    sim = Simulation.as_node(model, 'dynamic', shipped['initial_state'],
                             integrator=shipped['integrator'], tolerance=shipped['tolerance'])
    worst = 0.0
    for _ in range(50):
        got_odom, got_joints = probe.step(NODE, topics).values()
        sim.step()
        expected = model.outputs(sim.state)
        assert stamp_seconds(got_joints) == pytest.approx(sim.time, abs=1e-9)
        p = got_odom.pose.pose.position
        worst = max(worst, np.max(np.abs(np.array(got_joints.position)
                                          - expected.joint_positions)),
                    abs(p.x - expected.position[0]), abs(p.y - expected.position[1]))
    print(f'lock-step, 50 steps: {worst:.1e} from the in-process model')
    assert worst < 1e-9
    assert got_joints.name[:1] == ['steer']
    # a fall: slow, leaning; a fault on /diagnostics until ~/reset
    assert probe.set_parameters(NODE, initial_state=upright(model, 1.0, roll=0.3).tolist(),
                                paused=False)[0].successful
    probe.call(Empty, f'{NODE}/reset', Empty.Request())
    status = probe.wait_for(lambda: (diagnostics_of(diagnostics, NODE) or {}).get(
        '_level') == DiagnosticStatus.ERROR and diagnostics_of(diagnostics, NODE), 60.0,
        'the fall reported in diagnostics')
    print('fault:', status['_message'])
    assert 'fell over' in status['_message'] and status['run_state'] == 'fault'
    assert probe.set_parameters(NODE, initial_state=shipped['initial_state'])[0].successful
    probe.call(Empty, f'{NODE}/reset', Empty.Request())
    since = len(diagnostics)
    probe.wait_for(lambda: (diagnostics_of(diagnostics[since:], NODE) or {}).get('_level')
                   == DiagnosticStatus.OK, 30.0, 'the fault cleared by ~/reset')


# --- balance control: stabiliser system: bicycle ------------------------------------

def test_the_linearisation_of_the_nonlinear_model_is_the_generated_one():
    """∂f/∂x, ∂f/∂u of the nonlinear rates at upright straight running (central
    differences) on (φ, δ, φ', δ') equal (A, B) of the generated (3.9)."""
    model = WhippleBicycle()
    loop = [ROLL, STEER, ROLL_RATE, STEER_RATE]
    for speed in (2.0, 5.0, 8.0):
        jx, ju = model.linearisation(upright(model, speed), [0.0, 0.0, 0.0])
        a, b = LinearBicycle().state_matrices(speed)
        assert np.allclose(jx[np.ix_(loop, loop)], a, rtol=0, atol=1e-8)
        assert np.allclose(ju[loop][:, :2], b, rtol=0, atol=1e-8)


@pytest.mark.parametrize('speed', [2.0, 8.0])
def test_the_scheduled_lqr_holds_the_bicycle_outside_its_self_stable_band(speed):
    """In-process, sampled at 50 Hz as over topics: from a 0.1 rad roll at 2 m/s (weave
    unstable) and 8 m/s (capsize unstable) the roll is below 1e-3 rad after 6 s; without
    the law it falls (2 m/s) or keeps leaning (8 m/s)."""
    from nh_sim.control.closed_loop import run_closed_loop
    from nh_sim.nodes.stabiliser_node import SPECS, make_law
    model = WhippleBicycle()
    values = {s.name: s.default for s in SPECS} | model.parameter_values | {'law': 'lqr'}
    law = make_law(model, values)
    x0 = upright(model, speed, roll=0.1)
    times, states, efforts = run_closed_loop(model, law, x0, 7.0, dt=0.02, period=0.02,
                                             max_effort=50.0, every=1)
    late = np.max(np.abs(states[times > 6.0, ROLL]))
    print(f'{speed} m/s: |roll| after 6 s below {late:.1e} rad, largest steer torque '
          f'{np.max(np.abs(efforts[:, 1])):.2f} N m')
    assert late < 1e-3
    assert np.all(efforts[:, [0, 2]] == 0.0)
    sim = Simulation(model, 'dynamic', 0.02, x0, 'dopri5', TOLERANCE)
    while sim.time < 8.0 - 1e-9 and sim.fault is None:  # (a fall ends it at once)
        sim.step()
    assert sim.fault is not None or abs(sim.state[ROLL]) > 0.1


def test_the_bicycle_has_the_lqr_law_only():
    from nh_sim.control.energy_shaping import GainError
    from nh_sim.nodes.stabiliser_node import SPECS, make_law
    model = WhippleBicycle()
    values = {s.name: s.default for s in SPECS} | model.parameter_values
    with pytest.raises(GainError, match='lqr'):
        make_law(model, values | {'law': 'full'})
    assert make_law(model, values | {'law': 'off'}) is None


# over topics in lock-step (balance from 0.1 rad at 2, 5 and 8 m/s, then a commanded
# heading): test/test_bicycle_heading.py
