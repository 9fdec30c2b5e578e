"""Flat plans for the car with N trailers (nh_sim.control.flat_trailers): the Taylor-series
arithmetic against binomial series, plans against the trailer chain's equations
integrated independently (written here from the hitch geometry, not the model's code),
the limits along the plan, SE(2) invariance, refusals with the reason, and the plan's
commands held over control periods by the simulator's trailer model."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from nh_sim.control.chained import Limits, PlanRefused
from nh_sim.control.flat_trailers import Jet, plan_trailers
from nh_sim.control.steering import pose_from_frame
from nh_sim.models.trailer import SteeringRateCarWithTrailers
from nh_sim.simulation import Simulation

WHEELBASE, D, MAX_HITCH = 0.3, 0.4, 1.2  # config/trailer_sim.yaml
LIMITS = Limits(WHEELBASE, max_steering_angle=0.6, max_steering_rate=3.0, max_speed=1.0)
GOALS = [(2.0, 0.5, 0.3), (-2.5, 0.3, 0.0), (1.0, 2.0, 1.5)]  # ahead, behind, a turn
FAR = [(5.0, 0.5, 0.0), (4.0, -1.0, -0.3)]  # three trailers need room: 0.5 m sideways in 5 m
REVERSE_GROWTH = 100.0  # reversing, the hitch angles are unstable: errors grow this much


def chain_rates(state, speed, steering_rate):
    """x' = v cos θ, y' = v sin θ, θ' = v tan φ / l, φ' = ω; trailer i's axle, d behind the
    axle before it along θ_i, moves along θ_i only: θ_i' = (v_{i−1}/d) sin(θ_{i−1} − θ_i),
    v_i = v_{i−1} cos(θ_{i−1} − θ_i). The state is (x, y, θ, φ, θ_1 … θ_N)."""
    x, y, theta, phi, *headings = state
    rates = [speed * math.cos(theta), speed * math.sin(theta),
             speed * math.tan(phi) / WHEELBASE, steering_rate]
    before, v = theta, speed
    for heading in headings:
        rates.append(v / D * math.sin(before - heading))
        before, v = heading, v * math.cos(before - heading)
    return rates


def drive(plan, trailers):
    """The chain integrated from a straight train at the origin under the plan's (v, ω):
    (times, states)."""
    times = np.linspace(0.0, plan.duration, 50)
    solution = solve_ivp(lambda t, s: chain_rates(s, *plan.inputs(t)), (0.0, plan.duration),
                         np.zeros(4 + trailers), method='DOP853', rtol=1e-10, atol=1e-10,
                         t_eval=times)
    return times, solution.y.T


def test_jets_are_the_binomial_series():
    """(a + h)^α = a^α Σ C(α, k) (h/a)^k, C(α, k) = α (α − 1) … (α − k + 1) / k!, and
    products truncate."""
    a = np.array([2.0, 0.5])
    for exponent in (-3.0, -0.5, 0.5):
        got = Jet([a, np.ones(2), np.zeros(2), np.zeros(2), np.zeros(2)]).power(exponent).c
        expected = [a**exponent * math.prod(exponent - j for j in range(k)) / math.factorial(k)
                    / a**k for k in range(5)]
        assert got == pytest.approx(np.array(expected), rel=1e-13)
    square = Jet([1.0, 1.0, 0.0]) * Jet([1.0, 1.0, 0.0])
    assert square.c.tolist() == [1.0, 2.0, 1.0]


@pytest.mark.parametrize('trailers, goals', [(0, GOALS), (1, GOALS), (2, GOALS), (3, FAR)])
def test_plans_reach_the_goal_with_every_hitch_straight(trailers, goals):
    """Goals ahead, behind (in reverse) and round a turn: the integrated chain ends at the
    goal with the steering and every hitch straight (1e-8; reversing, where the hitch
    angles are unstable and amplify the integration's own error, 1e-6), follows the
    plan's states on the way (1e-7, 1e-5), and the steering, hitch angles, speed and
    steering rate stay within their limits."""
    worst = 0.0
    for goal in goals:
        plan = plan_trailers((0.0, 0.0, 0.0, 0.0), (0.0,) * trailers, goal, trailers, D, LIMITS,
                             MAX_HITCH, 0.02)
        times, states = drive(plan, trailers)
        headings = states[:, 4:]
        hitches = np.diff(np.column_stack([states[:, 2], headings]), axis=1) * -1.0
        final = np.array([*states[-1, :4], *hitches[-1]])
        growth = REVERSE_GROWTH if plan.gear < 0 else 1.0
        assert final == pytest.approx([*goal, 0.0] + [0.0] * trailers, abs=1e-8 * growth)
        for t, state, bends in zip(times, states, hitches):
            car, planned = plan.state(t), plan.hitches(t)
            off = max(np.max(np.abs(state[:4] - car)), np.max(np.abs(bends - planned),
                                                              initial=0.0))
            worst = max(worst, off / growth)
            assert abs(car[3]) <= LIMITS.max_steering_angle
            assert np.all(np.abs(planned) < MAX_HITCH)
        inputs = np.array([plan.inputs(t) for t in np.linspace(0.0, plan.duration, 400)])
        assert np.max(np.abs(inputs[:, 0])) <= LIMITS.max_speed
        assert np.max(np.abs(inputs[:, 1])) <= LIMITS.max_steering_rate
        assert (plan.gear < 0) == (goal[0] < 0)
    print(f'{trailers} trailers: the integrated chain within {worst:.1e} of the plan '
          f'(reversing: / {REVERSE_GROWTH:g})')
    assert worst < 1e-7


def test_plans_are_se2_invariant():
    start, goal = (1.0, -2.0, 0.7, 0.0), (*pose_from_frame((1.0, -2.0, 0.7), GOALS[0]),)
    moved = (0.4, 3.0, -2.0)
    moved_start = (*pose_from_frame(moved, start[:3]), 0.0)
    moved_goal = pose_from_frame(moved, goal)
    plan = plan_trailers(start, (0.0, 0.0), goal, 2, D, LIMITS, MAX_HITCH)
    other = plan_trailers(moved_start, (0.0, 0.0), moved_goal, 2, D, LIMITS, MAX_HITCH)
    for t in np.linspace(0.0, plan.duration, 20):
        assert other.inputs(t) == pytest.approx(plan.inputs(t), abs=1e-9)


@pytest.mark.parametrize('trailers, start, hitches, goal', [
    (0, (0.0, 0.0, 0.0, 0.2), (), (2.0, 0.5, 0.3)),
    (1, (0.3, 0.1, 0.2, -0.05), (0.1,), (2.0, 0.5, 0.3)),
    (2, (0.0, 0.0, 0.0, 0.1), (0.05, -0.1), (2.0, 0.5, 0.3)),
    (2, (0.0, 0.0, 0.0, 0.0), (0.0014, -0.001), (0.5, 0.0, 0.0)),  # just past STRAIGHT
    (3, (0.0, 0.0, 0.0, 0.05), (0.02, -0.03, 0.04), (5.0, 0.5, 0.0))])
def test_a_plan_from_a_bent_train_begins_where_it_stands(trailers, start, hitches, goal):
    """From a bent train (the steering and hitch angles not 0): the plan's first state is
    the train's, and the chain integrated from it under the plan's inputs (chain_rates,
    independent of the planner's jets) ends at the goal with every hitch straight."""
    plan = plan_trailers(start, hitches, goal, trailers, D, LIMITS, MAX_HITCH, 0.02)
    assert plan.state(0.0) == pytest.approx(start, abs=1e-12)
    assert plan.hitches(0.0) == pytest.approx(hitches, abs=1e-12)
    headings = np.array(start[2]) - np.cumsum(hitches)  # θ_i = θ_{i−1} − β_i
    solution = solve_ivp(lambda t, s: chain_rates(s, *plan.inputs(t)), (0.0, plan.duration),
                         [*start, *headings], method='DOP853', rtol=1e-11, atol=1e-11)
    final = solution.y[:, -1]
    bends = -np.diff(np.concatenate([[final[2]], final[4:]]))
    assert [*final[:4], *bends] == pytest.approx([*goal, 0.0] + [0.0] * trailers, abs=1e-8)


def test_goals_the_plans_cannot_reach_are_refused_with_the_reason():
    # a train bent (past STRAIGHT) close to its goal: one gear has no room to straighten it
    with pytest.raises(PlanRefused, match='steering within 0.6 rad and the hitches'):
        plan_trailers((0.0, 0.0, 0.0, 0.0), (0.0014, -0.001), (0.004, 0.0, 0.0), 2, D, LIMITS,
                      MAX_HITCH)
    # reversing a bent train (its hitch angles unstable): none found within the limits
    with pytest.raises(PlanRefused, match='steering within 0.6 rad and the hitches'):
        plan_trailers((0.0, 0.0, 0.0, 0.0), (0.0, 0.157), (-2.0, 0.0, 0.0), 2, D, LIMITS,
                      MAX_HITCH)
    # 0.5 m sideways at the same heading, in one gear: too sharp for the steering limit
    with pytest.raises(PlanRefused, match='steering within 0.6 rad and the hitches'):
        plan_trailers((0.0, 0.0, 0.0, 0.0), (0.0, 0.0), (0.0, 0.5, 0.0), 2, D, LIMITS, MAX_HITCH)


def test_commands_held_over_periods_by_the_simulators_model():
    """trailer_sim's model (steering-rate input, RK4, 1 ms) under the plan's inputs held
    over 20 ms periods from each period's midpoint: at the goal within 1 mm and 1 mrad,
    every hitch and the steering within 1 mrad, open loop."""
    model = SteeringRateCarWithTrailers.of_size(2)(wheelbase=WHEELBASE, trailer_length=D,
                                                   max_hitch_angle=MAX_HITCH)
    goal, period = (2.0, 0.5, 0.3), 0.02
    plan = plan_trailers((0.0, 0.0, 0.0, 0.0), (0.0, 0.0), goal, 2, D, LIMITS, MAX_HITCH, period)
    sim = Simulation(model, 'kinematic', 1e-3, np.zeros(len(model.state_names)))
    for k in range(round(plan.duration / period)):
        sim.command = plan.inputs((k + 0.5) * period)
        for _ in range(round(period / sim.dt)):
            sim.step()
    x = sim.state
    position = math.hypot(x[0] - goal[0], x[1] - goal[1])
    angles = [abs(math.remainder(x[2] - goal[2], math.tau)), abs(x[3]), *np.abs(x[-2:])]
    print(f'held over periods: {position:.1e} m, heading, steering, hitches '
          f'{", ".join(f"{a:.1e}" for a in angles)} rad')
    assert position <= 1e-3 and max(angles) <= 1e-3 and sim.fault is None
