"""The shapes of nh_sim.visuals against an independent reading of the configuration.

For every system the expected centres, axes and line end points are written here
from the configuration variables of the text (trigonometry in the fixed frame,
no quaternions), and the shapes' quaternions are read back with scipy; at random
states and parameters they agree to 1e-9.
"""

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from nh_sim.main import SIMULATORS
from nh_sim.models import (CartPendulum, ChaplyginSleigh, FallingDisk, GeneralisedRigidBody,
                           HeisenbergSystem, KnifeEdge, RollerRacer, SatelliteRotor, TodaLattice,
                           UnicycleRotor, VakonomicDisk, VakonomicKnifeEdge, VerticalDisk)
from nh_sim.models.bicycle import WhippleBicycle
from nh_sim.models.car import Car
from nh_sim.models.rattleback import ParaboloidRattleback, Rattleback
from nh_sim.models.rolling_ball import RollingBall
from nh_sim.models.trailer import CarWithTrailers
from nh_sim.visuals import shapes

TOLERANCE = 1e-9
SAMPLES = 200
UP = np.array([0.0, 0.0, 1.0])


def heading(angle):
    return np.array([math.cos(angle), math.sin(angle), 0.0])


def left_of(angle):
    return np.array([-math.sin(angle), math.cos(angle), 0.0])


def axes(shape):
    """The local x, y, z axes of a shape in the fixed frame (columns of its rotation)."""
    w, x, y, z = shape.orientation
    matrix = Rotation.from_quat([x, y, z, w]).as_matrix()
    return matrix[:, 0], matrix[:, 1], matrix[:, 2]


def expect_disk(model, state):
    x, y, phi, theta = state[:4]
    r = model.radius
    centre = np.array([x, y, r])
    start = centre + 0.6 * 0.2 * r * left_of(phi)
    # the spoke: up at theta = 0, the top turning forward as the disk rolls forward
    end = start + r * (math.sin(theta) * heading(phi) + math.cos(theta) * UP)
    return {'wheel': {'position': centre, 'z': left_of(phi)},
            'spoke': {'points': (start, end)}}


def expect_sleigh(model, state):
    x, y, theta = state[:3]
    a = model.blade_offset
    length = 2 * abs(a) + 0.1
    return {'body': {'position': np.array([x, y, 0.0]) + a * heading(theta)
                     + [0, 0, 0.1 * length + 0.075 * length],
                     'x': heading(theta), 'z': UP},
            'blade': {'position': np.array([x, y, 0.05 * length]), 'x': heading(theta),
                      'z': UP}}


def expect_roller_racer(model, state):
    x, y, theta, phi = state[:4]
    d1, d2 = model.d1, model.d2
    size = d1 + d2
    c1 = np.array([x, y, 0.0])
    joint = c1 + d1 * heading(theta)
    c2 = joint + d2 * heading(theta + phi)
    wheel_radius, track, height = 0.08 * size, 0.15 * size, 0.04 * size
    body_z = 2 * wheel_radius + 0.5 * height
    lift = np.array([0.0, 0.0, wheel_radius])
    bar = joint + [0, 0, body_z + height]
    expected = {
        'body1': {'position': c1 + 0.5 * d1 * heading(theta) + [0, 0, body_z],
                  'x': heading(theta), 'z': UP},
        'body2': {'position': joint + 0.5 * d2 * heading(theta + phi) + [0, 0, body_z],
                  'x': heading(theta + phi), 'z': UP},
        # the handlebar is across body 2 at the joint: it shows phi against body 1
        'handlebar': {'points': (bar - track * left_of(theta + phi),
                                 bar + track * left_of(theta + phi))},
    }
    for body, centre, angle in (('1', c1, theta), ('2', c2, theta + phi)):
        for side, sign in (('left', 1.0), ('right', -1.0)):
            expected[f'wheel{body}_{side}'] = {
                'position': centre + lift + sign * track * left_of(angle), 'z': left_of(angle)}
    return expected


def expect_tilted_wheel(radius, theta, psi, phi, x, y):
    """The wheel and spoke of a disk at tilt theta, spin psi, heading phi, contact (x, y)."""
    forward = heading(phi)
    # the wheel plane contains the heading; the centre R sin(theta) to its left (§1.5's L)
    up = math.cos(theta) * UP + math.sin(theta) * left_of(phi)
    axle = math.cos(theta) * left_of(phi) - math.sin(theta) * UP
    centre = np.array([x, y, 0.0]) + radius * up
    start = centre + 0.6 * 0.1 * radius * axle
    # x' = R psi' cos(phi): the top of the wheel turns forwards as psi grows
    end = start + radius * (math.sin(psi) * forward + math.cos(psi) * up)
    return {'wheel': {'position': centre, 'z': axle},
            'spoke': {'points': (start, end)}}


def expect_falling_disk(model, state):
    x, y, theta, phi, psi = state[:5]
    return expect_tilted_wheel(model.radius, theta, psi, phi, x, y)


def expect_unicycle(model, state):
    theta, chi, psi, phi, x, y = state[:6]
    expected = expect_tilted_wheel(model.radius, theta, psi, phi, x, y)
    # the rotor turns about the tilt axis by chi relative to the tilted frame, so by
    # theta + chi from the level axle, the same way as the tilt
    bar = math.cos(theta + chi) * left_of(phi) - math.sin(theta + chi) * UP
    return expected | {'rotor': {'position': expected['wheel']['position'],
                                 'x': heading(phi), 'y': bar}}


def expect_knife_edge(model, state):
    x, y, phi = state[:3]
    contact = np.array([x, y, 0.0])
    # the blade lies along phi on the plane; the line points down the slope (+x)
    return {'blade': {'position': contact + [0, 0, 0.03], 'x': heading(phi), 'z': UP},
            'downhill': {'points': (contact, contact + [0.3, 0, 0])}}


def expect_cart_pendulum(model, state):
    s, phi = state[:2]
    length = model.length
    pivot = np.array([s, 0.0, 0.2 * length])
    # phi from the upright; the bob's x is s + l sin(phi) (the beta cos(phi) s' phi' term)
    bob = pivot + length * np.array([math.sin(phi), 0.0, math.cos(phi)])
    return {'cart': {'position': np.array([s, 0.0, 0.1 * length]), 'x': [1, 0, 0],
                     'z': UP},
            'rod': {'points': (pivot, bob)},
            'bob': {'position': bob}}


def expect_satellite(model, state):
    qw, qx, qy, qz = state[:4] / np.linalg.norm(state[:4])
    alpha = state[7]
    # body to inertial rotation matrix of the unit quaternion, written out
    matrix = np.array([
        [1 - 2 * (qy**2 + qz**2), 2 * (qx * qy - qw * qz), 2 * (qx * qz + qw * qy)],
        [2 * (qx * qy + qw * qz), 1 - 2 * (qx**2 + qz**2), 2 * (qy * qz - qw * qx)],
        [2 * (qx * qz - qw * qy), 2 * (qy * qz + qw * qx), 1 - 2 * (qx**2 + qy**2)]])
    e1, e2, e3 = matrix[:, 0], matrix[:, 1], matrix[:, 2]
    rotor_x = math.cos(alpha) * e1 + math.sin(alpha) * e2
    face = 0.5 + 0.1 + 0.01
    return {'body': {'position': np.zeros(3), 'x': e1, 'y': e2, 'z': e3},
            'rotor': {'position': 0.55 * e3, 'x': rotor_x, 'z': e3},
            'rotor_spoke': {'points': (face * e3, face * e3 + 0.25 * rotor_x)}}


def expect_toda(model, state):
    return {f'particle_{k + 1}': {'position': np.array([state[k], 0.0, 0.0])}
            for k in range(model.size)}


def expect_rigid_body(model, state):
    q = np.reshape(state[:9], (3, 3))  # the body axes in space: the columns of Q
    return {'body': {'position': np.zeros(3), 'x': q[:, 0], 'y': q[:, 1], 'z': q[:, 2]}}


def expect_rattleback(model, state):
    q = Rotation.from_quat(np.roll(state[:4], -1)).as_matrix()  # scipy: (x, y, z, w)
    semi_axes, centre_height = model.drawn_ellipsoid
    centre = np.array([state[7], state[8], model.height(state)]) + centre_height * q[:, 2]
    return {'body': {'position': centre, 'x': q[:, 0], 'y': q[:, 1], 'z': q[:, 2]}}


def expect_heisenberg(model, state):
    point = np.array(state[:3])
    return {'point': {'position': point},
            'height': {'points': (point * [1, 1, 0], point)}}
def expect_ball(model, state):
    q = Rotation.from_quat(np.roll(state[2:6], -1)).as_matrix()
    centre = np.array([state[0], state[1], model.radius])
    return {'ball': {'position': centre, 'x': q[:, 0], 'y': q[:, 1], 'z': q[:, 2]},
            'axis_1': {'points': [centre, centre + model.radius * q[:, 0]]}}


def expect_bicycle(model, state):
    """The wheels' centres and the frames' mass centres rebuilt from the paper's geometry
    (§2, Fig. 1) with scipy's rotations: the rear frame yaw ψ about z, roll φ about x,
    pitch θ about y (z down), the front frame turned from it by δ about the steer axis
    (sin λ, 0, cos λ); the pitch the model's root of the front wheel's contact."""
    pitch = model.coordinates(state)[4]
    yaw, roll, steer = state[2], state[3], state[5]
    lam, rr, rf, w, c = (model.steer_axis_tilt, model.rear_wheel_radius,
                         model.front_wheel_radius, model.wheelbase, model.trail)
    leaned = Rotation.from_euler('ZX', [yaw, roll])
    rear = leaned * Rotation.from_euler('Y', pitch)
    front = rear * Rotation.from_rotvec(steer * np.array([math.sin(lam), 0.0, math.cos(lam)]))
    rear_centre = np.array([state[0], state[1], 0.0]) + leaned.apply([0.0, 0.0, -rr])
    steer_foot = rear_centre + rear.apply([w + c, 0.0, rr])
    front_centre = steer_foot + front.apply([-c, 0.0, -rf])
    com_b = rear_centre + rear.apply([model.rear_frame_com_x, 0.0, model.rear_frame_com_z + rr])
    com_h = steer_foot + front.apply([model.front_frame_com_x - w - c, 0.0,
                                      model.front_frame_com_z])
    flip = np.array([1.0, -1.0, -1.0])  # the paper's axes to REP-103's
    return {'rear_wheel': {'position': flip * rear_centre, 'z': flip * rear.apply([0, 1, 0])},
            'front_wheel': {'position': flip * front_centre,
                            'z': flip * front.apply([0, 1, 0])},
            'frame': {'points': [flip * rear_centre, flip * com_b]},
            'fork': {'points': [flip * front_centre, flip * com_h]}}
def expect_car(model, state):
    """The car's body between its axles, its wheels at ±t/2 across them: the front ones
    along the velocity of their centres, (1, 0) + (tan φ / l) ẑ × (l, ±t/2) in the body
    frame per unit speed; then each trailer behind the axle before it."""
    x, y, theta, phi = state[:4]
    l, r, half = model.wheelbase, model.wheel_radius, 0.5 * model.track
    rear = np.array([x, y, r])
    expected = {'body': {'position': rear + 0.5 * l * heading(theta) + [0, 0, r],
                         'x': heading(theta), 'z': UP}}
    turn = math.tan(phi) / l
    for name, ahead, side in (('rear_left', 0.0, half), ('rear_right', 0.0, -half),
                              ('front_left', l, half), ('front_right', l, -half)):
        steer = 0.0 if ahead == 0.0 else math.atan2(turn * ahead, 1 - turn * side)
        expected[f'{name}_wheel'] = {
            'position': rear + ahead * heading(theta) + side * left_of(theta),
            'z': left_of(theta + steer)}
    hitch, angle = rear, theta
    for i, beta in enumerate(state[10:], start=1):
        angle -= beta
        axle = hitch - model.trailer_length * heading(angle)
        expected[f'trailer_{i}'] = {'position': axle + 0.3 * model.trailer_length
                                    * heading(angle) + [0, 0, r], 'x': heading(angle)}
        expected[f'drawbar_{i}'] = {'points': (axle, hitch)}
        for side, sign in (('left', 1.0), ('right', -1.0)):
            expected[f'trailer_{i}_{side}_wheel'] = {
                'position': axle + sign * half * left_of(angle), 'z': left_of(angle)}
        hitch = axle
    return expected


def random_state(model_class, rng):
    if model_class is WhippleBicycle:  # rolls and steers where the front wheel touches
        state = rng.uniform(-3.0, 3.0, len(model_class.state_names))
        state[[3, 5]] = rng.uniform(-0.6, 0.6, 2)
        return state
    if model_class is GeneralisedRigidBody:
        skew = rng.normal(size=(3, 3))
        return np.concatenate([Rotation.random(random_state=rng).as_matrix().ravel(),
                               (skew - skew.T).ravel()])
    if model_class is RollingBall:
        q = rng.normal(size=4)
        return np.concatenate([rng.uniform(-5, 5, 2), q / np.linalg.norm(q),
                               rng.uniform(-5, 5, 3)])
    if model_class in (SatelliteRotor, Rattleback, ParaboloidRattleback):
        q = rng.normal(size=4)
        return np.concatenate([q / np.linalg.norm(q), rng.uniform(-5, 5, 5)])
    state = rng.uniform(-math.pi, math.pi, len(model_class.state_names))
    state[:] += rng.uniform(-10, 10) * (rng.uniform() < 0.5)  # angles beyond one turn too
    return state


RANDOM_PARAMETERS = {
    VerticalDisk: lambda rng: {'radius': rng.uniform(0.01, 2.0)},
    VakonomicDisk: lambda rng: {'radius': rng.uniform(0.01, 2.0)},
    ChaplyginSleigh: lambda rng: {'blade_offset': rng.uniform(-1.0, 1.0)},
    RollerRacer: lambda rng: {'d1': rng.uniform(0.3, 1.0), 'd2': rng.uniform(0.05, 0.3),
                              'phi_limit': 0.5},
    UnicycleRotor: lambda rng: {'radius': rng.uniform(0.05, 1.0)},
    CartPendulum: lambda rng: {'length': rng.uniform(0.1, 3.0)},
    SatelliteRotor: lambda rng: {},
    FallingDisk: lambda rng: {'radius': rng.uniform(0.05, 1.0)},
    KnifeEdge: lambda rng: {},
    HeisenbergSystem: lambda rng: {},
    VakonomicKnifeEdge: lambda rng: {},
    TodaLattice: lambda rng: {},
    GeneralisedRigidBody: lambda rng: {'lambda_diagonal': tuple(rng.uniform(0.1, 5.0, 3))},
    Rattleback: lambda rng: {'semi_axes': tuple(rng.uniform(0.02, 0.3, 3)), 'com_offset': 0.0},
    ParaboloidRattleback: lambda rng: {'vertex_depth': rng.uniform(0.001, 0.1)},
    RollingBall: lambda rng: {'radius': rng.uniform(0.01, 2.0)},
    WhippleBicycle: lambda rng: {'trail': rng.uniform(0.0, 0.15),
                                 'steer_axis_tilt': rng.uniform(0.0, 0.5)},
    Car: lambda rng: {'wheelbase': (l := rng.uniform(0.2, 3.0)), 'track': rng.uniform(0, 1) * l,
                      'wheel_radius': rng.uniform(0.01, 0.5), 'max_steering_angle': 0.5},
    CarWithTrailers: lambda rng: {'wheelbase': (l := rng.uniform(0.2, 3.0)),
                                  'track': rng.uniform(0, 1) * l,
                                  'trailer_length': rng.uniform(0.1, 2.0),
                                  'max_steering_angle': 0.5},
}
EXPECTED = {VerticalDisk: expect_disk, VakonomicDisk: expect_disk,
            ChaplyginSleigh: expect_sleigh, RollerRacer: expect_roller_racer,
            UnicycleRotor: expect_unicycle,
            CartPendulum: expect_cart_pendulum, SatelliteRotor: expect_satellite,
            FallingDisk: expect_falling_disk, KnifeEdge: expect_knife_edge,
            VakonomicKnifeEdge: expect_knife_edge,
            TodaLattice: expect_toda, GeneralisedRigidBody: expect_rigid_body,
            Rattleback: expect_rattleback, ParaboloidRattleback: expect_rattleback,
            HeisenbergSystem: expect_heisenberg,
            RollingBall: expect_ball, WhippleBicycle: expect_bicycle, Car: expect_car,
            CarWithTrailers: expect_car}


@pytest.mark.parametrize('model_class', list(EXPECTED), ids=lambda c: c.__name__)
def test_shapes_equal_an_independent_computation_at_random_states(model_class):
    rng = np.random.default_rng(12)
    worst = 0.0
    for _ in range(SAMPLES):
        model = model_class(**RANDOM_PARAMETERS[model_class](rng))
        state = random_state(model_class, rng)
        described = {shape.name: shape for shape in shapes(model, state)}
        expected = EXPECTED[model_class](model, state)
        assert set(described) == set(expected)
        for name, want in expected.items():
            shape = described[name]
            local = dict(zip('xyz', axes(shape)))
            for key, value in want.items():
                if key == 'points':
                    got = np.array(shape.points)
                elif key == 'position':
                    got = np.array(shape.position)
                else:
                    got = local[key]
                error = np.max(np.abs(got - np.asarray(value, dtype=float)))
                assert error < TOLERANCE, (name, key, got, value)
                worst = max(worst, error)
    print(f'{model_class.__name__}: largest deviation {worst:.1e}')


@pytest.mark.parametrize('model_class', list(EXPECTED), ids=lambda c: c.__name__)
def test_shapes_are_well_formed_and_stable(model_class):
    rng = np.random.default_rng(3)
    model = model_class()
    layouts = set()
    for _ in range(20):
        described = shapes(model, random_state(model_class, rng))
        layouts.add(tuple((s.name, s.kind) for s in described))
        for shape in described:
            assert shape.kind in ('cylinder', 'cube', 'sphere', 'line')
            assert math.isclose(sum(c * c for c in shape.orientation), 1.0, abs_tol=1e-12)
            assert (shape.kind == 'line') == (len(shape.points) == 2)
            assert shape.scale[0] > 0 and (shape.kind == 'line' or min(shape.scale) > 0)
    assert len(layouts) == 1  # names and kinds do not depend on the state (marker ids)


def test_every_simulator_has_a_description_and_an_unknown_model_none():
    for model_class in SIMULATORS.values():
        assert shapes(model_class(), model_class().default_state())

    class Unknown:
        name = 'no_such_system'
    assert shapes(Unknown(), np.zeros(3)) == []
