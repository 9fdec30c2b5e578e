"""The delay margin of a sampled law (nh_sim.control.delay_margin) against the motion it
predicts: the cart–pendulum under its full controlled-Lagrangian law and its LQR, sampled at
100 Hz, answers held d periods late. The nonlinear plant (Simulation, RK4 at 1 ms) from
0.05 rad is caught when d is within the margin and lost (or swinging ever wider) when d
is two periods past it: the linear prediction holds for the plant itself."""

from collections import deque

import numpy as np
import pytest

from nh_sim.control.closed_loop import feedback
from nh_sim.control.delay_margin import delay_margin, law_delay_margin, spectral_radius, \
    sampled
from nh_sim.models import CartPendulum, UnicycleRotor
from nh_sim.nodes.stabiliser_node import EQUILIBRIA, SPECS, SYSTEMS, make_law
from nh_sim.simulation import Simulation

DEFAULTS = {spec.name: spec.default for spec in SPECS} | {'system': 'cart_pendulum'}
PERIOD = 0.01  # s: the stabiliser's 100 Hz


def delayed_run(model, law, start, angle: int, delay: int, period: float,
                seconds: float = 8.0):
    """|state[angle]| over the last second of a run from ``start`` with every answer of
    ``law`` held ``delay`` periods late (RK4 at 1 ms, zero-order hold of ``period``)."""
    sim = Simulation(model, 'dynamic', 0.001, start)
    in_flight = deque([np.zeros(len(model.input_names))] * delay)
    angles = []
    for _ in range(int(round(seconds / period))):
        in_flight.append(np.atleast_1d(feedback(law, sim.state, 50.0)[0]))
        sim.command = in_flight.popleft()
        for _ in range(int(round(period / 0.001))):
            sim.step()
        angles.append(abs(sim.state[angle]) if sim.fault is None else np.pi)
    return max(angles[-int(1.0 / period):])


@pytest.mark.parametrize('name', ['full', 'lqr'])
def test_within_the_margin_the_pendulum_is_caught_and_past_it_lost(name):
    law = make_law(CartPendulum(), DEFAULTS | {'law': name})
    margin = law_delay_margin(CartPendulum(), law, np.zeros(4), (0, 1, 2, 3), PERIOD)
    periods = round(margin / PERIOD)
    assert 2 <= periods < 64, margin
    start = [0.0, 0.05, 0.0, 0.0]
    assert delayed_run(CartPendulum(), law, start, 1, periods - 1, PERIOD) < 0.01
    assert delayed_run(CartPendulum(), law, start, 1, periods + 2, PERIOD) > 0.05


def held_within_and_lost_past(model, values, angle: int, period: float) -> None:
    """From its equilibrium (EQUILIBRIA) tilted 0.02 rad in ``angle``, ``model`` under the
    law of ``values`` at ``period`` stays within 0.02 rad with answers one period inside
    the law's delay margin and leaves it two periods past."""
    law = make_law(model, values)
    state, coordinates = EQUILIBRIA[values['system']]
    margin = law_delay_margin(model, law, state(values), coordinates, period)
    periods = round(margin / period)
    assert 1 <= periods < 64, margin
    start = state(values) + np.eye(len(model.state_names))[angle] * 0.02
    assert delayed_run(model, law, start, angle, periods - 1, period) < 0.02
    assert delayed_run(model, law, start, angle, periods + 2, period) > 0.02


@pytest.mark.parametrize('name', ['full', 'lqr'])
def test_the_unicycle_within_its_margin_is_held_and_past_it_falls(name):
    """The same for the unicycle with rotor at 50 Hz, upright at its wheel rate, from a
    tilt of 0.02 rad: its loop (tilt, rates) leaves heading and position alone."""
    held_within_and_lost_past(UnicycleRotor(), DEFAULTS | {'system': 'unicycle_rotor',
                                                          'law': name}, 0, 0.02)


def test_the_bicycle_within_its_margin_is_held_and_past_it_falls():
    """The same for the Whipple bicycle's scheduled LQR at 50 Hz, upright at 2 m/s (weave
    unstable there), from a roll of 0.02 rad: its loop (roll, steer, their rates) leaves
    position, yaw and the wheels alone."""
    from nh_sim.models.bicycle import WhippleBicycle
    model = WhippleBicycle()
    held_within_and_lost_past(model, DEFAULTS | model.parameter_values | {
        'system': 'bicycle', 'law': 'lqr', 'bicycle_speed': 2.0}, 3, 0.02)


def test_a_marginally_stable_law_has_no_margin_and_neutral_directions_do_not_count():
    kinetic = make_law(CartPendulum(), DEFAULTS | {'law': 'kinetic'})
    assert law_delay_margin(CartPendulum(), kinetic, np.zeros(4), (0, 1, 2, 3), PERIOD) is None
    # x'' = u under u = -x - x' is stable; a drifting coordinate beside it (y' = 0) keeps
    # an eigenvalue at 1 for every delay and changes nothing
    a = np.array([[0.0, 1.0], [0.0, 0.0]])
    b = np.array([[0.0], [1.0]])
    gain = np.array([[-1.0, -1.0]])
    alone = delay_margin(a, b, gain, 0.1)
    a3 = np.zeros((3, 3))
    a3[:2, :2] = a
    with_drift = delay_margin(a3, np.vstack([b, [[0.0]]]), np.hstack([gain, [[0.0]]]), 0.1)
    assert alone == with_drift and alone is not None and alone > 0
    a_h, b_h = sampled(a, b, 0.1)
    assert spectral_radius(a_h, b_h, gain, round(alone / 0.1)) < 1.0
    assert spectral_radius(a_h, b_h, gain, round(alone / 0.1) + 1) >= 1.0


@pytest.mark.parametrize('system', next(s.choices for s in SPECS if s.name == 'system'))
def test_each_system_s_law_holds_its_equilibrium_there(system):
    """What the stabiliser takes the margin about is a rest point of the loop: the rates of
    its coordinates vanish there and so does the law's answer (every law that acts)."""
    model = SYSTEMS[system]()
    state, coordinates = EQUILIBRIA[system]
    values = DEFAULTS | model.parameter_values | {'system': system}
    x = state(values)
    rates = np.array(model.rates(list(x), [0.0] * len(model.input_names)))
    assert np.abs(rates[list(coordinates)]).max() < 1e-12
    for name in ('lqr',) if system == 'bicycle' else ('kinetic', 'full', 'lqr'):
        law = make_law(model, values | {'law': name})
        assert np.abs(np.atleast_1d(law(x))).max() < 1e-12, name
