"""The roller racer's gait (nh_sim.control.gait): the averaged velocities (G1)–(G3) of the
module docstring against the cycle map, the cycle map against the simulator, and the
gait steering in closed loop without ROS."""

import math

import numpy as np
import pytest

from nh_sim.control.closed_loop import run_sampled
from nh_sim.control.gait import Gait, GaitSettings, GaitSteering, Reference, cycle_of
from nh_sim.models import RollerRacer
from nh_sim.simulation import Simulation
from test_roller_racer import random_racer


def shape_run(racer, gait, v0, steps=4000):
    """One cycle of the simulator in shape mode: (end speed, mean speed, mean turn rate)."""
    model = racer.with_parameters(gait_amplitude=gait.amplitude,
                                  gait_frequency=gait.frequency, gait_offset=gait.offset)
    dt = gait.period / steps
    sim = Simulation(model, 'shape', dt, [0, 0, 0, gait.offset, v0, 0])
    speeds = [v0]
    for _ in range(steps):
        sim.step()
        speeds.append(sim.state[4])
    weights = np.full(steps + 1, 1.0)
    weights[[0, -1]] = 0.5
    return speeds[-1], weights @ speeds / steps, sim.state[2] / gait.period


def test_cycle_map_agrees_with_the_simulator_in_shape_mode():
    rng = np.random.default_rng(3)
    for _ in range(6):
        racer = random_racer(rng, wheel_damping=rng.uniform(0, 0.5))
        gait = Gait(rng.uniform(0.1, 0.4), rng.uniform(1, 6), rng.uniform(-0.5, 0.5))
        v0 = rng.uniform(-0.2, 0.2)
        cycle = cycle_of(racer, gait)
        end, mean, turn = shape_run(racer, gait, v0)
        assert [cycle.end(v0), cycle.speed(v0), cycle.turn_rate(v0)] == pytest.approx(
            [end, mean, turn], rel=1e-4, abs=1e-7)


def averaged_terms(racer, phi0):
    """α, β, γ, η, λ of v' = P v + Q (module docstring) and the derivatives (G1) needs, read
    off the model's equations at (φ, v, φ', φ'') and differenced in φ."""
    def f(phi, v, rate, acc):
        return racer.driven_rates((0, 0, 0, phi, v, rate), acc)[4]

    def terms(phi):
        lam = -f(phi, 1, 0, 0)
        plus, minus = f(phi, 0, 1, 0), f(phi, 0, -1, 0)
        return dict(alpha=f(phi, 1, 1, 0) - plus + lam, beta=(plus + minus) / 2,
                    gamma=f(phi, 0, 0, 1), eta=(minus - plus) / 2, lam=lam)
    h = 1e-3
    low, mid, high = terms(phi0 - h), terms(phi0), terms(phi0 + h)
    return mid | {'gamma1': (high['gamma'] - low['gamma']) / (2 * h),
                  'lam1': (high['lam'] - low['lam']) / (2 * h),
                  'lam2': (high['lam'] - 2 * mid['lam'] + low['lam']) / h**2}


def g1_steady_speed(racer, a, w, phi0):
    """V' = 0 of (G1): −λ0 V + a² [(β0 − γ0') Ω²/2 + α0 Ω A1/2 − λ0' B1/2 − λ0'' V/4]."""
    t = averaged_terms(racer, phi0)

    def bracket(v):
        c = w * (t['alpha'] * v - t['eta'])
        s = -(t['lam1'] * v + t['gamma'] * w * w)
        a1 = (t['lam'] * c - w * s) / (t['lam']**2 + w * w)
        b1 = (w * c + t['lam'] * s) / (t['lam']**2 + w * w)
        return ((t['beta'] - t['gamma1']) * w * w / 2 + t['alpha'] * w * a1 / 2
                - t['lam1'] * b1 / 2 - t['lam2'] * v / 4)
    k0, k1 = bracket(0.0), bracket(1.0) - bracket(0.0)
    return a * a * k0 / (t['lam'] - a * a * k1)


@pytest.mark.parametrize('phi0', [0.0, 0.3, -0.45])
def test_g1_averaged_speed_is_the_small_amplitude_limit_of_the_cycle_map(phi0):
    """The error of (G1) is O(a⁴): relative O(a²), so a quarter from a = 0.08 to 0.04."""
    rng = np.random.default_rng(11)
    for _ in range(3):
        racer = random_racer(rng, wheel_damping=rng.uniform(0.05, 0.5))
        w = rng.uniform(2, 5)
        errors = []
        for a in (0.08, 0.04):
            exact = cycle_of(racer, Gait(a, w, phi0)).steady_speed
            errors.append(abs(g1_steady_speed(racer, a, w, phi0) / exact - 1))
        assert errors[1] < 0.01 and errors[1] < 0.35 * errors[0] + 1e-4, errors


def test_g3_closed_form_and_the_direction_set_by_the_coupling():
    rng = np.random.default_rng(5)
    for _ in range(6):
        racer = random_racer(rng, wheel_damping=rng.uniform(0.05, 0.5))
        a, w = 0.04, rng.uniform(2, 5)
        coupling = racer.inertia_body2 * racer.d1 - racer.inertia_body1 * racer.d2
        closed = coupling * a * a * w * w / (4 * racer.wheel_damping * (racer.d1 + racer.d2)**2)
        assert cycle_of(racer, Gait(a, w)).steady_speed == pytest.approx(closed, rel=0.01)
        assert GaitSteering(racer).direction == math.copysign(1.0, coupling)


def g2_turn_rate(racer, a, w, phi0, v):
    """(G2): V σ0 + a² [σ0' B1/2 + σ0'' V/4], σ = sin φ / c, B1 of (G1) at V."""
    t = averaged_terms(racer, phi0)

    def sigma(phi):  # θ' per unit speed
        return racer.driven_rates((0, 0, 0, phi, 1, 0), 0)[2]
    h = 1e-3
    s0, s1 = sigma(phi0), (sigma(phi0 + h) - sigma(phi0 - h)) / (2 * h)
    s2 = (sigma(phi0 + h) - 2 * s0 + sigma(phi0 - h)) / h**2
    c = w * (t['alpha'] * v - t['eta'])
    s = -(t['lam1'] * v + t['gamma'] * w * w)
    b1 = (w * c + t['lam'] * s) / (t['lam']**2 + w * w)
    return v * s0 + a * a * (s1 * b1 / 2 + s2 * v / 4)


def test_g2_mean_turn_rate_of_an_offset():
    """The steady curvature sin φ0 / c0 and, as large at small amplitude (V ∝ a²), the
    turn of the oscillation itself; relative error O(a²)."""
    rng = np.random.default_rng(6)
    for _ in range(4):
        racer = random_racer(rng, wheel_damping=rng.uniform(0.05, 0.5))
        phi0, w = rng.uniform(-0.5, 0.5), rng.uniform(2, 5)
        errors = []
        for a in (0.08, 0.04):
            cycle = cycle_of(racer, Gait(a, w, phi0))
            v = cycle.end_speed[0] / (1 - cycle.end_speed[1])  # the periodic regime
            errors.append(abs(g2_turn_rate(racer, a, w, phi0, cycle.speed(v))
                              / cycle.turn_rate(v) - 1))
        assert errors[1] < 0.01 and errors[1] < 0.35 * errors[0] + 1e-4, errors


def test_without_drag_g1_is_the_momentum_equation_and_the_speed_keeps_growing():
    """b = 0: V' = (a²Ω²/2)(β − γ' + αγ)(φ0): each cycle adds the same speed."""
    racer = RollerRacer()
    for phi0 in (0.0, 0.3):
        t = averaged_terms(racer, phi0)
        a, w = 0.04, 3.0
        gait = Gait(a, w, phi0)
        cycle = cycle_of(racer, gait)
        growth = a * a * w * w / 2 * (t['beta'] - t['gamma1'] + t['alpha'] * t['gamma'])
        assert cycle.end_speed[1] == pytest.approx(1.0, abs=1e-9)  # no decay
        assert cycle.end_speed[0] == pytest.approx(growth * gait.period, rel=0.01)
        assert math.isnan(cycle.steady_speed)


def test_reference_is_smooth_within_and_across_cycles():
    g0, g1, g2 = Gait(0.3, 3.0, 0.1), Gait(0.5, 5.0, -0.2), Gait(0.0, 5.0, 0.0)
    first, second = Reference(g0, g1), Reference(g1, g2)
    s = np.linspace(0, first.period, 2001)
    phi, rate, acc = first.handlebar(s)
    assert np.gradient(phi, s)[5:-5] == pytest.approx(rate[5:-5], abs=1e-4)
    assert np.gradient(rate, s)[5:-5] == pytest.approx(acc[5:-5], abs=2e-3)
    end = [float(v) for v in first.handlebar(first.period)]
    assert end == pytest.approx([float(v) for v in second.handlebar(0.0)], abs=1e-12)
    assert end == pytest.approx([float(v) for v in Reference(g1, g1).handlebar(0.0)], abs=1e-12)
    assert float(second.handlebar(second.period)[0]) == pytest.approx(0.0, abs=1e-12)


def issue_run(racer=None, goal=(1.0, 0.3), duration=60.0, **settings):
    racer = racer or RollerRacer(wheel_damping=0.1)
    steering = GaitSteering(racer, GaitSettings(**settings))
    assert steering.set_goal(goal) is None
    times, states, efforts = run_sampled(racer, steering.on_measurement, duration,
                                         period=0.02, every=20)
    return steering, times, states, efforts


def test_from_rest_reaches_the_issue_goal_and_stops_oscillating():
    """§1.11's racer, wheel_damping 0.1: (1.0, 0.3) within 0.05 m in 60 s (the issue)."""
    steering, times, states, efforts = issue_run()
    miss = np.hypot(states[:, 0] - 1.0, states[:, 1] - 0.3)
    assert steering.state == 'arrived' and miss[-1] < 0.01, (steering.state, miss[-1])
    arrived = times[np.argmax(miss < 0.05)]
    assert arrived < 50.0
    last = times > times[-1] - 5.0
    assert np.abs(states[last, 5]).max() < 1e-3 and np.abs(states[last, 4]).max() < 1e-3
    assert np.abs(states[:, 3]).max() < 1.2  # never at the joint stop
    assert steering.cycles > 10 and steering.peak_effort < 5.0


@pytest.mark.parametrize('goal', [(2.0, 0.5), (1.5, -0.5), (0.5, 0.0)])
def test_other_goals_ahead(goal):
    steering, _, states, _ = issue_run(goal=goal)
    assert math.hypot(states[-1, 0] - goal[0], states[-1, 1] - goal[1]) < 0.02, steering.state


def test_a_racer_that_goes_backwards_is_steered_backwards():
    racer = RollerRacer(d1=0.2, d2=0.5, wheel_damping=0.1)  # I2 d1 < I1 d2
    steering, _, states, _ = issue_run(racer, goal=(-1.0, 0.3))
    assert steering.direction == -1.0 and states[:, 4].min() < -0.01
    assert math.hypot(states[-1, 0] + 1.0, states[-1, 1] - 0.3) < 0.02


def test_without_drag_goals_are_refused():
    steering = GaitSteering(RollerRacer())
    assert 'wheel_damping' in steering.set_goal((1.0, 0.0)) and steering.state == 'refused'
    assert steering.on_measurement(0.0, np.zeros(6)) is None


def test_each_stamp_answered_once_and_an_older_stamp_is_a_new_run():
    steering = GaitSteering(RollerRacer(wheel_damping=0.1))
    x = np.zeros(6)
    assert steering.on_measurement(0.0, x) is None  # no goal: quiet
    steering.set_goal((1.0, 0.0))
    assert steering.on_measurement(0.0, x) is not None
    assert steering.on_measurement(0.0, x) is None  # the same stamp again
    assert steering.on_measurement(0.0, x, heard=True) is None
    assert steering.on_measurement(0.02, x, heard=False) is not None
    assert steering.on_measurement(0.02, x) is not None  # nobody heard it: again
    for t in np.arange(0.04, 3.0, 0.02):
        steering.on_measurement(t, x)
    assert steering.reference.start > 0
    assert steering.on_measurement(0.0, x) is not None  # older: a new run
    assert steering.reference.start == 0.0


@pytest.mark.parametrize('phi0', [0.0, 0.3])
def test_averaged_velocities_against_the_simulator(phi0):
    """(G1) and (G2) against the simulator itself (shape mode, from rest to the periodic
    regime): the cycle means of v and θ' over the last cycle of 60 s, a = 0.1."""
    racer = RollerRacer(wheel_damping=0.1)
    a, w = 0.1, 4.0
    model = racer.with_parameters(gait_amplitude=a, gait_frequency=w, gait_offset=phi0)
    period, steps = 2 * math.pi / w, 400
    sim = Simulation(model, 'shape', period / steps, [0, 0, 0, phi0, 0, 0])
    for _ in range(int(60.0 / period) * steps):
        sim.step()
    speeds, heading0 = [sim.state[4]], sim.state[2]
    for _ in range(steps):
        sim.step()
        speeds.append(sim.state[4])
    mean = (sum(speeds) - (speeds[0] + speeds[-1]) / 2) / steps
    assert mean == pytest.approx(g1_steady_speed(racer, a, w, phi0), rel=0.02)
    turn = (sim.state[2] - heading0) / period
    assert turn == pytest.approx(g2_turn_rate(racer, a, w, phi0, mean), rel=0.02, abs=1e-6)
    if phi0 == 0.0:  # (G3)
        coupling = racer.inertia_body2 * racer.d1 - racer.inertia_body1 * racer.d2
        assert mean == pytest.approx(coupling * a * a * w * w / (
            4 * racer.wheel_damping * (racer.d1 + racer.d2)**2), rel=0.02)


@pytest.mark.parametrize('goal', [(-1.0, 0.0), (0.0, 1.5)], ids=['behind', 'abeam, close'])
def test_goals_behind_or_inside_the_turning_circle_are_reached_slowly(goal):
    """Behind: the tightest turn towards it; inside that turn's circle: straight on out of it
    first. Turning at full lock the gait pushes least, so it takes minutes."""
    steering, _, states, _ = issue_run(goal=goal, duration=250.0)
    assert steering.state == 'arrived', steering.state
    assert math.hypot(states[-1, 0] - goal[0], states[-1, 1] - goal[1]) < 0.02
