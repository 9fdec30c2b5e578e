"""The car's chained form and Murray–Sastry steering (nh_sim.control.chained): the map
and its inverse, the chained equations along car trajectories (central differences of
the car's own motion), the steps' closed forms against numerical integration, and plans
that reach random goals within the limits when the car's equations are integrated."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from nh_sim.control.chained import (CHART_HEADING, UNMOVED_WAIT, CarSteering, Limits,
                                    PlanRefused, Status, Step, car_inputs, chained_inputs,
                                    chained_rates, first_bracket, from_chained, plan_car,
                                    second_bracket, to_chained)
from nh_sim.control.steering import pose_from_frame
from nh_sim.models.car import SteeringRateCar
from nh_sim.simulation import Simulation

WHEELBASE = 0.3
LIMITS = Limits(WHEELBASE, max_steering_angle=0.6, max_steering_rate=3.0, max_speed=1.0)
RNG = np.random.default_rng(1993)


def car_rates(state, speed, steering_rate):
    """DESIGN.md §7: x' = v cos θ, y' = v sin θ, θ' = v tan φ / l, φ' = ω."""
    theta, phi = state[2], state[3]
    return np.array([speed * math.cos(theta), speed * math.sin(theta),
                     speed * math.tan(phi) / WHEELBASE, steering_rate])


def random_state(rng):
    return np.array([rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-1.3, 1.3),
                     rng.uniform(-1.2, 1.2)])


def drive(plan, start):
    """The car's equations integrated under the plan's inputs (v, ω), step by step."""
    state = np.asarray(start, dtype=float)
    for begin, end in zip(plan.starts[:-1], plan.starts[1:]):
        state = solve_ivp(lambda t, s: car_rates(s, *plan.inputs(t)), (begin, end), state,
                          method='DOP853', rtol=1e-10, atol=1e-10).y[:, -1]
    return state


def test_the_chained_map_and_its_inverse_round_trip():
    for _ in range(500):
        state = random_state(RNG)
        assert from_chained(to_chained(state, WHEELBASE), WHEELBASE) == \
            pytest.approx(state, rel=1e-12, abs=1e-12)
        speed, rate = RNG.uniform(-2, 2, 2)
        assert car_inputs(state, *chained_inputs(state, speed, rate, WHEELBASE), WHEELBASE) == \
            pytest.approx((speed, rate), rel=1e-12, abs=1e-12)


def test_the_chained_system_holds_along_car_trajectories():
    """d/dt of the chained coordinates along the car's motion (central differences) is
    (u1, u2, x2 u1, x3 u1) exactly, at random states and inputs."""
    step, worst = 1e-5, 0.0
    for _ in range(300):
        state = random_state(RNG)
        speed, rate = RNG.uniform(-2, 2, 2)
        rates = car_rates(state, speed, rate)
        z = to_chained(state, WHEELBASE)
        derivative = (to_chained(state + step * rates, WHEELBASE)
                      - to_chained(state - step * rates, WHEELBASE)) / (2 * step)
        expected = np.array(chained_rates(z, *chained_inputs(state, speed, rate, WHEELBASE)))
        worst = max(worst, np.max(np.abs(derivative - expected)) / max(1, np.max(np.abs(expected))))
    assert worst < 1e-6


@pytest.mark.parametrize('step', [Step(1.7, 0.8, -0.4), Step(2.0, 1.3, 0.7, 1),
                                  Step(1.1, -0.9, 1.6, 2)])
def test_the_steps_closed_forms_are_the_chained_flow(step):
    for _ in range(5):
        z0 = RNG.uniform(-1, 1, 4)
        times = np.linspace(0, step.duration, 7)
        numerical = solve_ivp(lambda s, z: chained_rates(z, *step.inputs(s)),
                              (0, step.duration), z0, method='DOP853', rtol=1e-13,
                              atol=1e-13, t_eval=times).y
        assert step.chained(z0, times) == pytest.approx(numerical, abs=1e-11)


def test_the_bracket_steps_move_one_coordinate():
    """Step 2 changes x3 by π a b / ω², step 3 x4 by π a² b / (4 ω³); x1, x2 (and for
    step 3 x3) return."""
    z0 = np.array([0.0, 0.0, 0.2, -0.3])
    end = first_bracket(0.5, 0.7, 2.5).chained(z0, 2.5)
    assert end[:3] == pytest.approx([0.0, 0.0, 0.7], abs=1e-14)
    end = second_bracket(-0.4, 0.9, 3.0).chained(z0, 3.0)
    assert end == pytest.approx([0.0, 0.0, 0.2, -0.7], abs=1e-14)


def check_plan(start, goal):
    plan = plan_car(start, goal, LIMITS)
    end = drive(plan, start)
    error = np.abs(end - [*goal, 0.0])
    error[2] = abs(math.remainder(end[2] - goal[2], 2 * math.pi))
    _, states, inputs = plan.samples()
    peaks = np.max(np.abs(states[:, 3])), *np.max(np.abs(inputs), axis=0)
    assert peaks[0] <= LIMITS.max_steering_angle
    assert peaks[1] <= LIMITS.max_speed and peaks[2] <= LIMITS.max_steering_rate
    assert np.max(np.abs(states[:, 2])) <= CHART_HEADING
    return plan, error


def test_plans_reach_random_goals_within_the_limits():
    """The car's equations under the plan's inputs end on the goal with straight
    steering (to the integration's error) and the limits hold along the way."""
    worst = 0.0
    for _ in range(4):
        start = [*RNG.uniform(-2, 2, 2), RNG.uniform(-1, 1), RNG.uniform(-0.5, 0.5)]
        goal = [*RNG.uniform(-2, 2, 2), start[2] + RNG.uniform(-1, 1)]
        _, error = check_plan(start, goal)
        worst = max(worst, np.max(error))
    print(f'worst final error {worst:.2e}')
    assert worst < 1e-7


def test_parallel_parking():
    """0.5 m sideways with the same heading: one step of the second bracket; the
    steering-rate car of the simulator, its inputs held over steps of about 1 ms, parks too."""
    start, goal = [1.0, 2.0, 0.3, 0.0], [1.0 - 0.5 * math.sin(0.3), 2.0 + 0.5 * math.cos(0.3), 0.3]
    plan, error = check_plan(start, goal)
    assert [step.level for step in plan.steps] == [2] and np.max(error) < 1e-8
    print(f'parallel parking: open loop {np.max(error):.2e}', end=', ')
    car = SteeringRateCar(wheelbase=WHEELBASE, max_steering_angle=LIMITS.max_steering_angle,
                          max_steering_rate=LIMITS.max_steering_rate)
    x0 = np.zeros(len(car.state_names))
    x0[:4] = start
    steps = round(plan.duration / 1e-3)
    sim = Simulation(car, 'kinematic', plan.duration / steps, x0)
    for _ in range(steps):
        sim.command = plan.inputs(sim.time + 0.5 * sim.dt)  # the step's midpoint
        sim.step()
    print(f'simulated {np.max(np.abs(sim.state[:4] - [*goal, 0.0])):.2e}')
    assert sim.state[:4] == pytest.approx([*goal, 0.0], abs=1e-5)


def test_plans_are_se2_invariant():
    start, goal = np.array([0.3, -0.2, 0.4, 0.1]), np.array([1.0, 0.5, -0.2])
    frame = (2.0, -1.0, 2.5)
    moved_start = [*pose_from_frame(frame, start[:3]), start[3]]
    moved_goal = pose_from_frame(frame, goal)
    plan, moved = plan_car(start, goal, LIMITS), plan_car(moved_start, moved_goal, LIMITS)
    assert moved.duration == pytest.approx(plan.duration, rel=1e-12)
    for t in np.linspace(0, plan.duration, 9):
        assert moved.inputs(t) == pytest.approx(plan.inputs(t), abs=1e-9)


def test_goals_out_of_the_chart_are_refused():
    with pytest.raises(PlanRefused, match='heading'):
        plan_car([0, 0, 0, 0], [1, 0, math.pi], LIMITS)
    with pytest.raises(PlanRefused, match='steering angle'):
        plan_car([0, 0, 0, 0.7], [1, 0, 0], LIMITS)


def closed_loop(start, goal, tolerance, period=0.02, late=0.0, stall=(math.inf, 0.0),
                lag=0.0):
    """The simulator's steering-rate car (RK4, 1 ms) under CarSteering's commands, one held
    over each control period, each taken by the car ``lag`` s and up to ``late`` s more
    after its measurement (uniformly at random, in order: a free-running simulator and a
    busy planner), none measured over ``stall`` = (from s, for s) (a planner that stalls);
    the commands still on their way after the end are taken (the end's judgement is then
    checked against the car's final state):
    (steering, simulation, peak |v|, peak |ω|, peak |φ|)."""
    car = SteeringRateCar(wheelbase=WHEELBASE, max_steering_angle=LIMITS.max_steering_angle,
                          max_steering_rate=LIMITS.max_steering_rate)
    x0 = np.zeros(len(car.state_names))
    x0[:4] = start
    sim = Simulation(car, 'kinematic', 1e-3, x0)
    steering = CarSteering(LIMITS, period, tolerance)
    steering.set_goal(goal, 0.0, start)
    peaks, pending, rng = np.zeros(3), [], np.random.default_rng(30)

    def take():
        while pending and pending[0][0] <= sim.time + 1e-12:
            sim.command = pending.pop(0)[1]

    while steering.status is Status.MOVING and sim.time < 100.0:
        if not stall[0] <= sim.time < stall[0] + stall[1]:
            pending.append((sim.time + lag + rng.uniform(0.0, late),
                            steering.command(sim.time, sim.state[:4])))
        for _ in range(round(period / sim.dt)):
            take()
            sim.step()
            peaks = np.maximum(peaks, np.abs([*sim.command, sim.state[3]]))
    while pending:  # the last command, (0, 0), taken late too
        take()
        sim.step()
    return steering, sim, *peaks


@pytest.mark.parametrize('tolerance', [(1e-3, 1e-3), (1e-6, 1e-6)])
def test_the_closed_loop_reaches_the_goal_with_the_steering_straight(tolerance):
    """Commands held over 20 ms periods (50 Hz): within 1 mm and 1 mrad, steering straight,
    at the plan's end; a tolerance of 1e-6 takes a correction planned from the measured
    state. The held commands stay within the limits."""
    steering, sim, speed, rate, steer_peak = closed_loop([1.0, 2.0, 0.3, 0.2], [-1.0, 0.5, -0.4],
                                                         tolerance)
    assert steering.status is Status.ARRIVED, steering.reason
    position, heading, steer = steering.errors(sim.state[:4])
    print(f'{tolerance}: {steering.corrections} corrections, {position:.1e} m, '
          f'{heading:.1e} rad, steering {steer:.1e} rad')
    assert position <= tolerance[0] and max(heading, steer) <= tolerance[1]
    assert speed <= LIMITS.max_speed and rate <= LIMITS.max_steering_rate
    assert steer_peak <= LIMITS.max_steering_angle


@pytest.mark.parametrize('late', [0.04, 0.08])
def test_commands_taken_late_still_reach_the_goal(late):
    """Commands taken up to 2 and 4 periods late, at random: each step starts and ends at
    rest, and the corrections' excursions scale with the error, so the car arrives within
    1 mm and 1 mrad, at rest, with the steering straight (when every correction swung the
    steering to its limit, the steering's error from the jitter of 2 periods stayed at
    2e-3 to 1e-2 rad)."""
    steering, sim, speed, rate, steer_peak = closed_loop([0.0, 0.0, 0.0, 0.0], [0.0, 0.5, 0.0],
                                                         (1e-3, 1e-3), late=late)
    assert steering.status is Status.ARRIVED, steering.reason
    position, heading, steer = steering.errors(sim.state[:4])
    print(f'late up to {late} s: {steering.corrections} corrections, {position:.1e} m, '
          f'{heading:.1e} rad, steering {steer:.1e} rad')
    assert position <= 1e-3 and max(heading, steer) <= 1e-3 and sim.state[4] == 0.0
    assert speed <= LIMITS.max_speed and rate <= LIMITS.max_steering_rate
    assert steer_peak <= LIMITS.max_steering_angle


@pytest.mark.parametrize('late', [0.12, 0.2])
def test_commands_taken_up_to_ten_periods_late_reach_the_goal(late):
    """Up to 6 and 10 periods late at random (a loaded machine at real-time factor 4): the
    goals of test/test_car_planner.py within 1 mm and 1 mrad, the steering straight, the
    limits kept (corrections planned with the steering at its limit however small the
    error never arrived from 6 periods on)."""
    for goal in [(0.8, -0.4, 0.5), (-0.3, 0.2, -0.3), (0.0, 0.5, 0.0)]:
        steering, sim, speed, rate, steer_peak = closed_loop([0.0, 0.0, 0.0, 0.0], goal,
                                                             (1e-3, 1e-3), late=late)
        assert steering.status is Status.ARRIVED, steering.reason
        position, heading, steer = steering.errors(sim.state[:4])
        print(f'late up to {late} s, {goal}: {steering.corrections} corrections, '
              f'{position:.1e} m, {heading:.1e} rad, steering {steer:.1e} rad')
        assert position <= 1e-3 and max(heading, steer) <= 1e-3
        assert speed <= LIMITS.max_speed and rate <= LIMITS.max_steering_rate
        assert steer_peak <= LIMITS.max_steering_angle


def test_commands_lagging_by_more_than_a_plan_are_waited_for():
    """Every command taken 0.5 s after the plan's end (a simulator whose command queue lags
    by more than a plan): at the plan's end the car has not moved, standing on the (0, 0)
    held before it. Judged there, a second plan went after the first, and arrival was
    reported with it still to come (the car then drove it: 0.5 m off); waited for, the car
    arrives within 1 mm and 1 mrad once it has taken them all."""
    start, goal = [0.0, 0.0, 0.0, 0.0], (0.0, 0.5, 0.0)
    lag = plan_car(start, goal, LIMITS, 0.02).duration + 0.5
    steering, sim, *_ = closed_loop(start, goal, (1e-3, 1e-3), lag=lag)
    assert steering.status is Status.ARRIVED, steering.reason
    position, heading, steer = steering.errors(sim.state[:4])  # every command taken
    print(f'lag {lag:.2f} s: {steering.corrections} corrections, {position:.1e} m, '
          f'{heading:.1e} rad, steering {steer:.1e} rad')
    assert position <= 1e-3 and max(heading, steer) <= 1e-3


def test_a_car_that_never_moves_is_judged_where_it_stands():
    """Its commands lost (the car measured where it started, every period): the plan's end
    is judged once UNMOVED_WAIT plan durations have passed, a correction planned from
    there, and after max_corrections the goal has failed with the reason."""
    start, period = (0.0, 0.0, 0.0, 0.0), 0.02
    steering = CarSteering(LIMITS, period, (1e-3, 1e-3), max_corrections=1)
    steering.set_goal((0.0, 0.5, 0.0), 0.0, start)
    duration, times = steering.plan.duration, iter(np.arange(0.0, 100.0, period))
    time = next(times)
    while steering.corrections == 0 and time < 100.0:
        steering.command(time, start)
        time = next(times)
    assert steering.corrections == 1 and time > UNMOVED_WAIT * duration
    while steering.status is Status.MOVING and time < 100.0:
        steering.command(time, start)
        time = next(times)
    assert steering.status is Status.FAILED and 'corrections left' in steering.reason


def test_a_planner_that_stalls_mid_plan_still_reaches_the_goal():
    """No command for 1 s in the middle of parking (the car holding the last one, moving
    and steering): the plan's end is judged once the car is at rest, and corrections
    planned from where it stands reach the goal within 1 mm and 1 mrad."""
    steering, sim, *_ = closed_loop([0.0, 0.0, 0.0, 0.0], (0.0, 0.5, 0.0), (1e-3, 1e-3),
                                    stall=(3.0, 1.0))
    assert steering.status is Status.ARRIVED, steering.reason
    position, heading, steer = steering.errors(sim.state[:4])
    print(f'stalled 1 s: {steering.corrections} corrections, {position:.1e} m, '
          f'{heading:.1e} rad, steering {steer:.1e} rad')
    assert steering.corrections >= 1 and position <= 1e-3 and max(heading, steer) <= 1e-3
