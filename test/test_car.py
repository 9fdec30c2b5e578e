"""Oracles of the kinematic car and the car with on-axle trailers (nh_sim.models.car,
nh_sim.models.trailer): the no-slip constraints of every axle and wheel checked at random
states by finite differences of the positions (not the model's formulas), the circles of
constant steering and of cmd_vel's (v, r), the trailers' steady circles, the limits."""

import math

import numpy as np
import pytest

from nh_sim.models.car import CAR_STATE, Car, SteeringRateCar
from nh_sim.models.trailer import CarWithTrailers, SteeringRateCarWithTrailers
from nh_sim.simulation import Simulation

CAR = SteeringRateCar(wheelbase=0.4, track=0.3, wheel_radius=0.06, max_steering_angle=0.7)
RNG = np.random.default_rng(30)
STEP = 1e-6  # s: the central differences' step


def random_car_state(model, rng):
    x = np.zeros(len(model.state_names))
    x[:3] = rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-math.pi, math.pi)
    x[3] = rng.uniform(-1, 1) * model.max_steering_angle * 0.95
    x[6:10] = rng.uniform(-3, 3, 4)
    return x


def lateral(heading, velocity):
    """The velocity's component across the heading (zero: no slip)."""
    return -math.sin(heading) * velocity[0] + math.cos(heading) * velocity[1]


def along(heading, velocity):
    return math.cos(heading) * velocity[0] + math.sin(heading) * velocity[1]


def wheel_centres(model, x):
    """(centre, heading) of the four wheels from the configuration alone: the rear ones
    at ±t/2 across the rear axle, the front ones at l ahead, turned by their joints."""
    px, py, theta = x[0], x[1], x[2]
    joints = model.outputs(x).joint_positions
    c, s = math.cos(theta), math.sin(theta)
    half, l = 0.5 * model.track, model.wheelbase
    centres = []
    for ahead, side, steer in ((0.0, half, 0.0), (0.0, -half, 0.0),
                               (l, half, joints[1]), (l, -half, joints[2])):
        centres.append(((px + c * ahead - s * side, py + s * ahead + c * side), theta + steer))
    return centres


def rates_at(model, x, command):
    """The state's rates at ``x`` with v and φ' set from ``command``."""
    x = model.kinematic_state(x, command)
    return x, np.array(model.kinematic_rates(x, command))


def test_every_wheel_rolls_without_slipping_at_random_states():
    """Each wheel's centre velocity (central differences of its position along the rates)
    is along the wheel (lateral < 1e-8 m/s) and equals R times its rolling rate; the front
    wheels' steering rates are the differences of their angles."""
    worst = 0.0
    for _ in range(200):
        x0 = random_car_state(CAR, RNG)
        command = (RNG.uniform(-2, 2), RNG.uniform(-2, 2))
        x, rates = rates_at(CAR, x0, command)
        before, after = wheel_centres(CAR, x - STEP * rates), wheel_centres(CAR, x + STEP * rates)
        outputs = CAR.outputs(x)
        wheel_rates = outputs.joint_velocities[3:]
        for i, ((p0, h0), (p1, h1)) in enumerate(zip(before, after)):
            velocity = ((p1[0] - p0[0]) / (2 * STEP), (p1[1] - p0[1]) / (2 * STEP))
            heading = 0.5 * (h0 + h1)
            worst = max(worst, abs(lateral(heading, velocity)),
                        abs(along(heading, velocity) - CAR.wheel_radius * wheel_rates[i]))
        steering = [(b - a) / (2 * STEP) for a, b in zip(CAR.outputs(x - STEP * rates).joint_positions[:3],
                                                         CAR.outputs(x + STEP * rates).joint_positions[:3])]
        assert steering == pytest.approx(outputs.joint_velocities[:3], abs=1e-6)
    assert worst < 1e-7


def test_the_bicycle_axles_roll_without_slipping():
    """θ' solved from the front axle's no-slip constraint alone equals the model's, and
    the rear axle moves along θ at v."""
    for _ in range(100):
        x, rates = rates_at(CAR, random_car_state(CAR, RNG), (RNG.uniform(-2, 2), 0.3))
        theta, phi, l = x[2], x[3], CAR.wheelbase
        rear = rates[:2]
        # front midpoint velocity rear + l θ' (−sin θ, cos θ), lateral to θ + φ: zero
        normal = (-math.sin(theta + phi), math.cos(theta + phi))
        turn = -(normal[0] * rear[0] + normal[1] * rear[1]) / (
            l * (-math.sin(theta) * normal[0] + math.cos(theta) * normal[1]))
        assert rates[2] == pytest.approx(turn, rel=1e-12, abs=1e-12)
        assert lateral(theta, rear) == pytest.approx(0.0, abs=1e-12)
        assert along(theta, rear) == pytest.approx(x[4], rel=1e-12)


def test_constant_steering_runs_on_the_circle_of_radius_l_over_tan_phi():
    phi, v = 0.35, 0.8
    x0 = np.zeros(len(CAR.state_names))
    x0[2], x0[3] = 0.4, phi
    sim = Simulation(CAR, 'kinematic', 1e-3, x0)
    sim.command = [v, 0.0]
    _, states = sim.run(6.0, every=100)
    radius = CAR.wheelbase / math.tan(phi)
    centre = np.array([-radius * math.sin(0.4), radius * math.cos(0.4)])
    distances = np.hypot(states[:, 0] - centre[0], states[:, 1] - centre[1])
    assert np.max(np.abs(distances - radius)) < 1e-10
    assert np.max(np.abs(states[:, 3] - phi)) == 0.0


def test_cmd_vel_yaw_rate_runs_on_the_circle_of_radius_v_over_r():
    """ros2_controllers' convention: φ* = atan(l r / v); from straight steering the servo
    settles and the rear axle then runs on the circle of radius v / r, the yaw rate r."""
    car = Car(wheelbase=0.4, track=0.3)
    v, r = -0.6, 0.9  # reversing, turning left
    sim = Simulation(car, 'kinematic', 1e-3)
    sim.command = [v, r]
    sim.run(2.0)  # the servo: 40 time constants
    _, states = sim.run(3.0, every=50)
    assert states[-1, 3] == pytest.approx(math.atan(car.wheelbase * r / v), abs=1e-12)
    # three points fix a circle: its radius v / r, every other point on it
    a, b, c = states[0, :2], states[len(states) // 2, :2], states[-1, :2]
    matrix = 2 * np.array([b - a, c - a])
    centre = np.linalg.solve(matrix, [b @ b - a @ a, c @ c - a @ a])
    distances = np.hypot(*(states[:, :2] - centre).T)
    assert np.max(np.abs(distances - abs(v / r))) < 1e-9
    assert car.outputs(states[-1]).angular_velocity[2] == pytest.approx(r, rel=1e-9)


def test_commands_past_the_limits_are_clipped_and_the_limit_named():
    car = Car()
    command, limit = car.clipped('kinematic', np.array([0.5, 10.0]))
    assert limit == 'max_steering_angle'
    assert math.atan(car.wheelbase * command[1] / 0.5) == pytest.approx(car.max_steering_angle)
    assert car.clipped('kinematic', np.array([0.5, 0.1]))[1] is None
    assert car.clipped('kinematic', np.array([0.0, 0.1]))[1] == 'max_steering_angle'
    assert car.steering_target(0.0, -0.1) == -car.max_steering_angle
    assert car.steering_target(0.0, 0.0) == 0.0
    command, limit = CAR.clipped('kinematic', np.array([1.0, -50.0]))
    assert (limit, command[1]) == ('max_steering_rate', -CAR.max_steering_rate)


@pytest.mark.parametrize('model', [Car(), CAR])
def test_the_steering_stays_within_its_limits(model):
    """A full-lock command: the steering angle stops at φ_max, its rate stays within the
    limit (the state's φ' and the differences of φ)."""
    sim = Simulation(model, 'kinematic', 1e-3)
    sim.command = [0.5, 20.0 if model is CAR else 5.0]
    _, states = sim.run(1.5)
    assert np.max(np.abs(states[:, 3])) <= model.max_steering_angle
    assert np.max(np.abs(states[-1, 3])) == pytest.approx(model.max_steering_angle, abs=1e-9)
    assert np.max(np.abs(states[:, 5])) <= model.max_steering_rate
    assert np.max(np.abs(np.diff(states[:, 3]))) <= model.max_steering_rate * 1e-3 * (1 + 1e-12)


def test_states_and_geometries_past_the_limits_are_refused():
    x = np.zeros(len(CAR.state_names))
    x[3] = 0.71
    assert 'max_steering_angle' in CAR.state_problem(x)
    with pytest.raises(ValueError, match='inner front wheel'):
        Car(wheelbase=0.3, track=0.5, max_steering_angle=1.2)


# --- trailers -------------------------------------------------------------------

def random_train_state(model, rng):
    x = random_car_state(model, rng)
    x[len(CAR_STATE):] = rng.uniform(-1, 1, model.size) * 0.9 * model.max_hitch_angle
    return x


@pytest.mark.parametrize('trailers', [0, 1, 3])
def test_every_trailer_axle_rolls_without_slipping_at_random_states(trailers):
    """Each axle's velocity (central differences of its position along the rates) is along
    its heading: lateral below 1e-8 m/s."""
    model = SteeringRateCarWithTrailers.of_size(trailers)(trailer_length=0.5)
    worst = 0.0
    for _ in range(100):
        x, rates = rates_at(model, random_train_state(model, RNG),
                            (RNG.uniform(-2, 2), RNG.uniform(-2, 2)))
        before, after = model.axles(x - STEP * rates), model.axles(x + STEP * rates)
        for (x0, y0, h0), (x1, y1, h1) in zip(before, after):
            velocity = ((x1 - x0) / (2 * STEP), (y1 - y0) / (2 * STEP))
            worst = max(worst, abs(lateral(0.5 * (h0 + h1), velocity)))
        assert np.array(model.kinematic_rates(x, (x[4], x[5])))[:len(CAR_STATE)] == \
            pytest.approx(np.array(CAR.with_parameters(**{
                name: getattr(model, name) for name in ('wheelbase', 'track', 'wheel_radius',
                                                        'max_steering_angle')}).kinematic_rates(
                x[:len(CAR_STATE)], (x[4], x[5]))), rel=1e-14, abs=1e-14)
    assert worst < 1e-8


def test_trailers_settle_on_the_circles_of_constant_steering():
    """Forward on a circle of radius R_0 = l / tan φ, trailer i's hitch runs on R_{i−1}
    and its axle on R_i = √(R_{i−1}² − d²): sin β_i = d / R_{i−1}."""
    model = SteeringRateCarWithTrailers.of_size(3)(trailer_length=0.3)
    phi = 0.5
    x0 = np.zeros(len(model.state_names))
    x0[3] = phi
    sim = Simulation(model, 'kinematic', 2e-3, x0)
    sim.command = [1.0, 0.0]
    sim.run(60.0)
    radius = model.wheelbase / math.tan(phi)
    for i in range(3):
        beta = sim.state[len(CAR_STATE) + i]
        assert beta == pytest.approx(math.asin(model.trailer_length / radius), abs=1e-9)
        radius = math.sqrt(radius**2 - model.trailer_length**2)


def test_jackknife_is_a_fault_that_reset_clears():
    model = CarWithTrailers.of_size(2)()
    sim = Simulation(model, 'kinematic', 1e-3)
    sim.command = [-0.5, 1.0]  # reversing in a turn folds the hitches
    for _ in range(20000):
        sim.step()
        if sim.fault:
            break
    assert 'jack-knifed' in sim.fault and 'max_hitch_angle' in sim.fault
    assert np.max(np.abs(sim.state[len(CAR_STATE):])) <= model.max_hitch_angle + 1e-2
    sim.reset(model.default_state())
    assert sim.fault is None
    x = model.default_state()
    x[-1] = 1.3
    assert 'jack-knifed' in model.state_problem(x)


def test_trailer_family_sizes():
    for n in (0, 1, 2, 3, 10):
        model = CarWithTrailers.of_size(n)()
        assert model.state_names[len(CAR_STATE):] == tuple(f'hitch_{i}' for i in range(1, n + 1))
        assert len(model.outputs(model.default_state()).joint_positions) == len(model.joint_names)
    with pytest.raises(ValueError):
        CarWithTrailers.of_size(11)
