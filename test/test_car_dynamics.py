"""Oracles of the car's dynamic mode (nh_sim.models.car_dynamics): the equations re-derived
independently (the Lagrangian and the constraints from the geometry, sympy) at random
states; along dynamic runs every axle and wheel rolls without slipping (finite
differences of the positions), the energy changes by the work of the efforts (the work
read off the state: F × the distance the rear wheels rolled + τ × the steering's turn),
the front axle's absolute yaw rate changes only by the steering torque; the kinematic car
recovered (the steady circle of radius l / tan φ); the steering stop."""

import math

import numpy as np
import pytest
import sympy as sp

from lagrange_dalembert import LagrangeDalembert
from nh_sim.models.car import SteeringRateCar
from nh_sim.models.car_dynamics import DynamicCar, DynamicSteeringRateCar
from nh_sim.simulation import Simulation
from test_car import along, lateral, wheel_centres

CAR = DynamicSteeringRateCar(wheelbase=0.4, track=0.3, wheel_radius=0.06,
                             max_steering_angle=0.7, mass=3.0, yaw_inertia=0.05,
                             com_offset=0.12, steering_inertia=2e-3)
DT = 1e-3
# (drive force N, steering torque N m) held 0.5 s each: speeding up, turning both ways,
# braking, coasting; the steering stays off its stop (checked)
EFFORTS = ((1.5, 0.004), (0.5, -0.008), (-1.0, 0.006), (0.0, 0.0), (0.8, -0.002))


def dynamic_run(model, x0, efforts=EFFORTS, duration=0.5):
    """(times, states) of every step, each command of ``efforts`` held ``duration``."""
    sim = Simulation(model, 'dynamic', DT, x0)
    times, states = [0.0], [np.array(x0, dtype=float)]
    for u in efforts:
        sim.command = np.array(u, dtype=float)
        t, x = sim.run(duration)
        times += list(t[1:])
        states += list(x[1:])
    return np.array(times), np.array(states)


def start(v=0.3, phi=0.1, phi_dot=0.2, theta=0.4):
    x = np.zeros(len(CAR.state_names))
    x[2:6] = theta, phi, v, phi_dot
    return x


@pytest.fixture(scope='module')
def run():
    times, states = dynamic_run(CAR, start())
    assert np.max(np.abs(states[:, 3])) < CAR.max_steering_angle  # off the stop
    assert np.ptp(states[:, 4]) > 0.3 and np.ptp(states[:, 3]) > 0.3  # it speeds up, steers
    return times, states


def test_equations_rederived_from_the_geometry_at_random_states():
    """q'' of Lagrange–d'Alembert (lagrange_dalembert.py): L of the body's centre of mass
    and the front axle, the constraints from the axles' positions, the forces from their
    points of action; against the model's (v', φ'') and q' = B s."""
    m, yaw, b, j, l, force, torque = sp.symbols('m I b J l F tau')
    q = sp.symbols('x y theta phi')
    qd = sp.symbols('xd yd thetad phid')
    x, y, theta, phi = q
    velocity = sp.Matrix(qd)

    def point_velocity(point):
        return sp.Matrix(point).jacobian(q) * velocity

    def normal(angle):
        return sp.Matrix([-sp.sin(angle), sp.cos(angle)])

    rear = (x, y)
    front = (x + l * sp.cos(theta), y + l * sp.sin(theta))
    centre = point_velocity((x + b * sp.cos(theta), y + b * sp.sin(theta)))
    front_yaw = theta + phi
    lagrangian = (m * (centre.T * centre)[0] + yaw * qd[2]**2 + j * (qd[2] + qd[3])**2) / 2
    constraints = [(normal(theta).T * sp.Matrix(rear).jacobian(q)),
                   (normal(theta + phi).T * sp.Matrix(front).jacobian(q))]
    heading = sp.Matrix([sp.cos(theta), sp.sin(theta)])
    # F along the heading at the rear axle; τ on the front axle, −τ on the body
    forces = (sp.Matrix(rear).jacobian(q).T * heading * force
              + torque * (sp.Matrix([front_yaw]).jacobian(q) - sp.Matrix([theta]).jacobian(q)).T)
    solve = LagrangeDalembert(lagrangian, q, qd, [list(c) for c in constraints], list(forces),
                              symbols=(m, yaw, b, j, l, force, torque))
    rng = np.random.default_rng(30)
    for _ in range(20):
        params = dict(mass=rng.uniform(0.5, 5), yaw_inertia=rng.uniform(0.01, 0.5),
                      com_offset=rng.uniform(-0.3, 0.5), steering_inertia=rng.uniform(1e-4, 0.05),
                      wheelbase=rng.uniform(0.2, 1.0))
        car = DynamicCar(**params)
        for _ in range(5):
            state = np.zeros(10)
            state[:3] = rng.normal(size=3)
            state[3] = rng.uniform(-0.9, 0.9) * car.max_steering_angle
            state[4:6] = rng.normal(size=2)
            u = rng.normal(size=2)
            _, _, th, ph, v, ph_dot = state[:6]
            qdot = [v * math.cos(th), v * math.sin(th), v * math.tan(ph) / car.wheelbase, ph_dot]
            qdd, _ = solve([params[k] for k in ('mass', 'yaw_inertia', 'com_offset',
                                                'steering_inertia', 'wheelbase')] + list(u),
                           state[:4], qdot)
            rates = car.rhs(state, u)
            assert rates[:4] == pytest.approx(qdot, rel=1e-12, abs=1e-12)
            v_dot = qdd[0] * math.cos(th) + qdd[1] * math.sin(th)  # the lateral speed is 0
            assert rates[4:6] == pytest.approx([v_dot, qdd[3]], rel=1e-9, abs=1e-10)


def test_every_axle_and_wheel_rolls_without_slipping_along_a_dynamic_run(run):
    """Central differences of the axles' and wheels' positions between steps: the rear
    axle moves along θ, the front axle along θ + φ, each wheel along itself at R times the
    difference of its rolling angle (the truncation of the differences: dt² x''' / 6),
    away from the instants where the efforts change."""
    _, states = run
    l, worst, wheels = CAR.wheelbase, 0.0, 0.0
    per = round(0.5 / DT)  # where the efforts change, the accelerations jump: not there
    for k in (k for k in range(1, len(states) - 1) if k % per):
        before, x, after = states[k - 1:k + 2]
        rear = (after[:2] - before[:2]) / (2 * DT)
        heading_rate = (after[2] - before[2]) / (2 * DT)
        front = rear + l * heading_rate * np.array([-math.sin(x[2]), math.cos(x[2])])
        worst = max(worst, abs(lateral(x[2], rear)), abs(lateral(x[2] + x[3], front)),
                    abs(along(x[2], rear) - x[4]))
        for i, ((p0, h0), (p1, h1)) in enumerate(zip(wheel_centres(CAR, before),
                                                     wheel_centres(CAR, after))):
            centre = ((p1[0] - p0[0]) / (2 * DT), (p1[1] - p0[1]) / (2 * DT))
            rolling = (after[6 + i] - before[6 + i]) / (2 * DT)
            heading = 0.5 * (h0 + h1)
            wheels = max(wheels, abs(lateral(heading, centre)),
                         abs(along(heading, centre) - CAR.wheel_radius * rolling))
    print(f'axles {worst:.2e} m/s, wheels {wheels:.2e} m/s')
    assert worst < 1e-5 and wheels < 1e-5  # a slip would be of the speed, 0.3-0.6 m/s


def test_the_energy_changes_by_the_work_of_the_efforts(run):
    """Over each held command, ΔE = F s + τ Δφ: s the distance the rear axle rolled (the
    mean of the rear wheels' angles times R), Δφ the steering's turn; no other loss."""
    _, states = run
    per = round(0.5 / DT)
    worst = 0.0
    for k, (force, torque) in enumerate(EFFORTS):
        a, b = states[k * per], states[(k + 1) * per]
        rolled = CAR.wheel_radius * 0.5 * ((b[6] - a[6]) + (b[7] - a[7]))
        work = force * rolled + torque * (b[3] - a[3])
        change = CAR.energy(b) - CAR.energy(a)
        assert abs(change) > 1e-3 or (force, torque) == (0.0, 0.0)
        worst = max(worst, abs(change - work))
    print(f'|dE - W| {worst:.2e} J')
    assert worst < 1e-10


def test_the_front_axle_turns_in_space_only_by_the_steering_torque(run):
    """J (ω + φ')' = τ: the front axle's absolute yaw rate changes by τ t / J whatever the
    drive force does to the speed and the steering."""
    times, states = run
    per = round(0.5 / DT)
    absolute = states[:, 4] * np.tan(states[:, 3]) / CAR.wheelbase + states[:, 5]
    for k, (_, torque) in enumerate(EFFORTS):
        segment = slice(k * per, (k + 1) * per + 1)
        expected = absolute[k * per] + torque / CAR.steering_inertia * (
            times[segment] - times[k * per])
        assert np.max(np.abs(absolute[segment] - expected)) < 1e-10


def test_the_centre_of_mass_enters_through_i_plus_m_b_squared_alone():
    """Two cars of one K = I + m b² (the centre of mass elsewhere) run the same; another K
    does not."""
    x0 = start()
    k = CAR.yaw_inertia + CAR.mass * CAR.com_offset**2
    same = CAR.with_parameters(com_offset=-0.05, yaw_inertia=k - CAR.mass * 0.05**2)
    other = CAR.with_parameters(com_offset=0.3)
    _, ours = dynamic_run(CAR, x0, EFFORTS[:2])
    _, theirs = dynamic_run(same, x0, EFFORTS[:2])
    _, different = dynamic_run(other, x0, EFFORTS[:2])
    assert np.max(np.abs(ours - theirs)) < 1e-12
    assert np.max(np.abs(ours - different)) > 1e-2


@pytest.mark.parametrize('v', [0.8, -0.5])
def test_the_kinematic_car_at_constant_steering_is_a_steady_motion(v):
    """Free, at a constant steering angle φ: the speed and the steering stay, the rear axle
    runs on the circle of radius l / tan φ, and the kinematic car driven at (v, φ' = 0)
    runs the same path."""
    phi = 0.35
    x0 = start(v=v, phi=phi, phi_dot=0.0)
    _, states = dynamic_run(CAR, x0, [(0.0, 0.0)], duration=6.0)
    assert np.max(np.abs(states[:, 3:6] - [phi, v, 0.0])) < 1e-12
    radius = CAR.wheelbase / math.tan(phi)
    centre = x0[:2] + radius * np.array([-math.sin(x0[2]), math.cos(x0[2])])
    assert np.max(np.abs(np.hypot(*(states[:, :2] - centre).T) - radius)) < 1e-10
    assert abs(states[-1, 2] - x0[2] - v * 6.0 / radius) < 1e-10
    kinematic = Simulation(SteeringRateCar(**{p.name: getattr(CAR, p.name)
                                              for p in SteeringRateCar.parameters}),
                           'kinematic', DT, x0)
    kinematic.command = np.array([v, 0.0])
    _, path = kinematic.run(6.0)
    assert np.max(np.abs(path[1:] - states[1:])) < 1e-10  # path[0]: before the command


def test_the_steering_stops_at_its_limit_keeping_the_momentum_of_v():
    """Turned into the stop by a steady torque, φ never passes max_steering_angle; at the
    impact φ' goes to 0, Mr11 v + Mr12 φ' is kept and energy is lost."""
    limit = CAR.max_steering_angle
    _, states = dynamic_run(CAR, start(v=0.5, phi=0.6), [(0.5, 0.01)], duration=2.0)
    assert np.max(np.abs(states[:, 3])) == limit and states[-1, 3] == limit
    assert states[-1, 5] == 0.0 and states[-1, 4] > 0.5
    hitting = start(v=0.5, phi=limit + 1e-3, phi_dot=2.0)
    stopped = CAR.constrain('dynamic', 0.0, hitting, np.zeros(2))
    (m11, m12), _ = CAR.reduced_equations(stopped, (0.0, 0.0))[0]
    assert stopped[3] == limit and stopped[5] == 0.0
    assert m11 * stopped[4] == pytest.approx(m11 * hitting[4] + m12 * hitting[5], rel=1e-15)
    assert CAR.energy(stopped) < CAR.energy(hitting)
    assert CAR.state_problem(stopped) is None


def test_efforts_are_not_clipped_and_the_kinematic_commands_are():
    effort = np.array([100.0, -50.0])
    assert CAR.clipped('dynamic', effort) == (effort, None)
    assert CAR.clipped('kinematic', np.array([0.5, 100.0]))[1] == 'max_steering_rate'
    assert DynamicCar().clipped('kinematic', np.array([0.5, 100.0]))[1] == 'max_steering_angle'
    assert CAR.command_names('dynamic') == ('drive', 'steering')
