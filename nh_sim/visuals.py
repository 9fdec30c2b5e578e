"""What each system looks like at a state: plain shape descriptions, without ROS.

:func:`shapes` maps a model and its state to a list of :class:`Shape` (a
cylinder, cube, sphere or line with pose, size and colour in the odometry
frame); the simulator node turns them into a ``visualization_msgs/MarkerArray``
(:mod:`nh_sim.nodes.markers`). A model is described by its ``name``; a model
without a description has no shapes (the node then publishes nothing).

Conventions (REP-103: x forward, y left, z up). A cylinder's axis is its local
z; a cube's edges are its local axes; the scale of a line is its width. Sizes
come from the model's parameters (the disk's radius, the sleigh's blade offset,
the racer's d1 + d2, the pendulum's length), so a change of parameters shows.
The orientation of the pose in the odometry ``Outputs`` is not reused here: the
shapes are an independent reading of the configuration variables of the text
(test/test_visuals.py compares both with formulas of its own).
"""

from __future__ import annotations

import dataclasses
import math
from typing import Callable

from nh_sim import rotations
from nh_sim.rotations import IDENTITY, about_x, about_z, multiply, rotate

# the local z of a cylinder turned onto the body's y axis (a wheel's axle)
AXLE_ALONG_Y = about_x(-0.5 * math.pi)

GREY = (0.6, 0.6, 0.65, 1.0)
DARK = (0.15, 0.15, 0.15, 1.0)
RED = (0.85, 0.2, 0.15, 1.0)
BLUE = (0.2, 0.4, 0.85, 1.0)
YELLOW = (0.95, 0.8, 0.1, 1.0)


@dataclasses.dataclass(frozen=True)
class Shape:
    """One drawable part. ``name`` is stable per model (the marker namespace).

    ``kind``: 'cylinder' (scale: diameters along local x, y; length along local z),
    'cube' (edge lengths along local x, y, z), 'sphere' (diameters), 'line'
    (``points``, two end points in the odometry frame; scale[0] is the width; the
    pose is the identity)."""

    name: str
    kind: str
    position: tuple[float, float, float]
    orientation: tuple[float, float, float, float]
    scale: tuple[float, float, float]
    colour: tuple[float, float, float, float]
    points: tuple[tuple[float, float, float], ...] = ()


def _line(name, start, end, width, colour) -> Shape:
    return Shape(name, 'line', (0.0, 0.0, 0.0), IDENTITY, (width, 0.0, 0.0), colour,
                 (tuple(start), tuple(end)))


def _plus(p, q, k=1.0):
    """p + k q for 3-vectors."""
    return (p[0] + k * q[0], p[1] + k * q[1], p[2] + k * q[2])


def vertical_disk(model, x) -> list[Shape]:
    """§1.4: the disk stands on (x, y) with heading φ; it rolls about its axle
    (−sin φ, cos φ, 0) by θ, so that θ' > 0 moves it forward (x' = R cos φ θ').
    The spoke points up at θ = 0 and turns forward: centre + R (sin θ ĥ + cos θ ẑ)."""
    px, py, phi, theta = x[0], x[1], x[2], x[3]
    r = model.radius
    thickness = 0.2 * r
    heading = about_z(phi)
    centre = (px, py, r)
    axle = rotate(heading, (0.0, 1.0, 0.0))
    spoke = rotate(heading, (math.sin(theta), 0.0, math.cos(theta)))
    start = _plus(centre, axle, 0.6 * thickness)  # on the left face, outside the wheel
    return [Shape('wheel', 'cylinder', centre, multiply(heading, AXLE_ALONG_Y),
                  (2 * r, 2 * r, thickness), GREY),
            _line('spoke', start, _plus(start, spoke, r), 0.1 * r, RED)]


def sleigh(model, x) -> list[Shape]:
    """§1.7: the blade at A = (x, y) along the heading θ, the body centred on the
    centre of mass C = A + a (cos θ, sin θ) (a box reaching just behind the blade)."""
    px, py, theta = x[0], x[1], x[2]
    a = model.blade_offset
    length = 2 * abs(a) + 0.1
    blade_height = 0.1 * length
    body_height = 0.15 * length
    heading = about_z(theta)
    forward = rotate(heading, (1.0, 0.0, 0.0))
    return [Shape('body', 'cube', (px + a * forward[0], py + a * forward[1],
                                   blade_height + 0.5 * body_height), heading,
                  (length, 0.5 * length, body_height), BLUE),
            Shape('blade', 'cube', (px, py, 0.5 * blade_height), heading,
                  (0.3 * length, 0.02 * length, blade_height), DARK)]


def roller_racer(model, x) -> list[Shape]:
    """§1.11: body 1 from its centre of mass C1 = (x, y) along θ to the joint
    J = C1 + d1 ĥ(θ); body 2 from J along θ + φ to C2 = J + d2 ĥ(θ + φ); a wheel
    pair across each body at its centre of mass; the handlebar across body 2 at J."""
    px, py, theta, phi = x[0], x[1], x[2], x[3]
    d1, d2 = model.d1, model.d2
    size = d1 + d2
    wheel_radius, track, width, height = 0.08 * size, 0.15 * size, 0.1 * size, 0.04 * size
    body_z = 2 * wheel_radius + 0.5 * height
    first, second = about_z(theta), about_z(theta + phi)
    forward1, forward2 = rotate(first, (1.0, 0.0, 0.0)), rotate(second, (1.0, 0.0, 0.0))
    left1, left2 = rotate(first, (0.0, 1.0, 0.0)), rotate(second, (0.0, 1.0, 0.0))
    c1 = (px, py, 0.0)
    joint = _plus(c1, forward1, d1)
    c2 = _plus(joint, forward2, d2)

    def wheel(name, centre, left, side, heading):
        return Shape(name, 'cylinder', _plus((centre[0], centre[1], wheel_radius), left,
                                             side * track),
                     multiply(heading, AXLE_ALONG_Y),
                     (2 * wheel_radius, 2 * wheel_radius, 0.3 * wheel_radius), DARK)

    bar = (joint[0], joint[1], body_z + height)
    return [Shape('body1', 'cube', _plus((px, py, body_z), forward1, 0.5 * d1), first,
                  (d1, width, height), BLUE),
            Shape('body2', 'cube', _plus((joint[0], joint[1], body_z), forward2, 0.5 * d2),
                  second, (d2, width, height), GREY),
            wheel('wheel1_left', c1, left1, 1.0, first),
            wheel('wheel1_right', c1, left1, -1.0, first),
            wheel('wheel2_left', c2, left2, 1.0, second),
            wheel('wheel2_right', c2, left2, -1.0, second),
            _line('handlebar', _plus(bar, left2, -track), _plus(bar, left2, track),
                  0.3 * height, RED)]


def _tilted_wheel(radius, theta, psi, phi, px, py):
    """(frame, centre, wheel and spoke) of a disk rolling at (x, y) with heading φ,
    tilt θ and spin ψ (§1.5): the frame is the heading φ about z, then the tilt θ about
    the backward heading axis −x (as the odometry); the centre is R along the frame's z
    above the contact point, R sin θ to the left of the heading. The wheel turns by ψ
    about its axle (the frame's y, to the left) in the sense that x' = R ψ' cos φ rolls
    it forwards: spoke along the frame's (sin ψ, 0, cos ψ)."""
    thickness = 0.1 * radius
    frame = multiply(about_z(phi), about_x(-theta))
    centre = _plus((px, py, 0.0), rotate(frame, (0.0, 0.0, 1.0)), radius)
    axle = rotate(frame, (0.0, 1.0, 0.0))
    start = _plus(centre, axle, 0.6 * thickness)
    spoke = rotate(frame, (math.sin(psi), 0.0, math.cos(psi)))
    return frame, centre, [
        Shape('wheel', 'cylinder', centre, multiply(frame, AXLE_ALONG_Y),
              (2 * radius, 2 * radius, thickness), GREY),
        _line('spoke', start, _plus(start, spoke, radius), 0.05 * radius, RED)]


def falling_disk(model, x) -> list[Shape]:
    """§1.5: the wheel and its spoke (:func:`_tilted_wheel`) at state
    (x, y, θ, φ, ψ, ...)."""
    return _tilted_wheel(model.radius, x[2], x[4], x[3], x[0], x[1])[2]


def unicycle_rotor(model, x) -> list[Shape]:
    """§1.5: the falling disk's wheel and spoke (:func:`_tilted_wheel`) and the rotor,
    a bar at the centre turning by χ relative to the frame about the tilt axis (the
    frame's −x, as the tilt: its rate about it is θ' + χ')."""
    theta, chi, psi, phi, px, py = x[0], x[1], x[2], x[3], x[4], x[5]
    r = model.radius
    frame, centre, wheel = _tilted_wheel(r, theta, psi, phi, px, py)
    return wheel + [Shape('rotor', 'cube', centre, multiply(frame, about_x(-chi)),
                          (0.05 * r, 1.4 * r, 0.1 * r), YELLOW)]


def cart_pendulum(model, x) -> list[Shape]:
    """§1.9: the cart at s on the x axis; the pendulum from the pivot P on top of the
    cart to the bob P + l (sin φ, 0, cos φ) (φ from the upright, as the kinetic term
    β cos φ s' φ' of (1.9.23) says)."""
    s, phi = x[0], x[1]
    length = model.length
    cart_height = 0.2 * length
    pivot = (s, 0.0, cart_height)
    bob = (s + length * math.sin(phi), 0.0, cart_height + length * math.cos(phi))
    return [Shape('cart', 'cube', (s, 0.0, 0.5 * cart_height), IDENTITY,
                  (0.5 * length, 0.3 * length, cart_height), BLUE),
            _line('rod', pivot, bob, 0.02 * length, DARK),
            Shape('bob', 'sphere', bob, IDENTITY, (0.1 * length,) * 3, RED)]


SATELLITE_BODY = (0.6, 0.8, 1.0)  # m: a box with I1 > I2 > I3 has edges a < b < c
SATELLITE_ROTOR = (0.5, 0.1)  # m: diameter, thickness of the rotor on axis 3


def satellite(model, x) -> list[Shape]:
    """§1.9: the carrier at the attitude q (body to inertial), a box with its edges on
    the principal axes; the rotor on axis 3 on top of it, turned by α relative to the
    carrier, with a spoke on its top face along the rotor's x."""
    attitude = rotations.normalised((x[0], x[1], x[2], x[3]))
    alpha = x[7]
    top = 0.5 * SATELLITE_BODY[2]
    diameter, thickness = SATELLITE_ROTOR
    rotor = multiply(attitude, about_z(alpha))
    face = top + thickness + 0.01
    return [Shape('body', 'cube', (0.0, 0.0, 0.0), attitude, SATELLITE_BODY, GREY),
            Shape('rotor', 'cylinder', rotate(attitude, (0.0, 0.0, top + 0.5 * thickness)),
                  rotor, (diameter, diameter, thickness), YELLOW),
            _line('rotor_spoke', rotate(attitude, (0.0, 0.0, face)),
                  rotate(attitude, (0.5 * diameter * math.cos(alpha),
                                    0.5 * diameter * math.sin(alpha), face)),
                  0.02, RED)]


KNIFE_EDGE_BLADE = (0.3, 0.01, 0.06)  # m: length, width, height of the blade


def knife_edge(model, x) -> list[Shape]:
    """§1.6, in the frame of the inclined plane (x down the slope, z its normal): the
    blade centred on the contact point (x, y) along φ, and a line from the contact point
    down the slope (+x), as long as the blade, showing where gravity pulls. The same
    for both principles (the state begins with x, y, φ)."""
    px, py, phi = x[0], x[1], x[2]
    length, width, height = KNIFE_EDGE_BLADE
    return [Shape('blade', 'cube', (px, py, 0.5 * height), about_z(phi),
                  KNIFE_EDGE_BLADE, DARK),
            _line('downhill', (px, py, 0.0), (px + length, py, 0.0), 0.5 * width, BLUE)]


RIGID_BODY_SIZE = 1.0  # m: the longest edge of the rigid body's box


def rigid_body(model, x) -> list[Shape]:
    """§1.10, n = 3: a box at the attitude Q (its edges on the body axes). Λ is the
    body's second moment of mass (I_1 = Λ_2 + Λ_3, ...): a uniform box of edges e_i has
    Λ_i = m e_i²/12, so the edges are ∝ √Λ_i (at least a tenth of the longest, since
    the text allows a Λ_i ≤ 0). Other dimensions are not drawn."""
    if model.size != 3:
        return []
    attitude, _ = model.attitude_and_momentum(x)
    largest = max(model.lambda_diagonal)
    edges = tuple(RIGID_BODY_SIZE * math.sqrt(max(lam, 0.01 * largest) / largest)
                  for lam in model.lambda_diagonal)
    return [Shape('body', 'cube', (0.0, 0.0, 0.0), rotations.from_matrix(attitude.tolist()),
                  edges, GREY)]


TODA_PARTICLE = 0.3  # m: the diameter of a particle of the Toda lattice


def toda(model, x) -> list[Shape]:
    """§1.13: particle k a sphere at x_k on the x axis (the lattice's line)."""
    return [Shape(f'particle_{k + 1}', 'sphere', (float(x[k]), 0.0, 0.0), IDENTITY,
                  (TODA_PARTICLE,) * 3, BLUE if k % 2 else RED)
            for k in range(model.size)]


def rattleback(model, x) -> list[Shape]:
    """§1.12: the body as an ellipsoid (a sphere scaled to its diameters) at the attitude
    q, its centre above the centre of mass G = (x, y, z_G) along the body's axis 3; a
    paraboloid is drawn as the ellipsoid of the same vertex and curvatures."""
    attitude = rotations.normalised((x[0], x[1], x[2], x[3]))
    semi_axes, centre_height = model.drawn_ellipsoid
    offset = rotate(attitude, (0.0, 0.0, centre_height))
    centre = (x[7] + offset[0], x[8] + offset[1], model.height(x) + offset[2])
    return [Shape('body', 'sphere', centre, attitude, tuple(2 * s for s in semi_axes), YELLOW)]


HEISENBERG_POINT = 0.05  # m: the diameter of the Heisenberg system's point


def heisenberg(model, x) -> list[Shape]:
    """§1.8: the point (x, y, z) as a sphere, and a line from (x, y, 0) up to it (z as a
    height over the plane of (x, y))."""
    point = (float(x[0]), float(x[1]), float(x[2]))
    return [Shape('point', 'sphere', point, IDENTITY, (HEISENBERG_POINT,) * 3, RED),
            _line('height', (point[0], point[1], 0.0), point, 0.2 * HEISENBERG_POINT, DARK)]
def ball(model, x) -> list[Shape]:
    """§1.9: the ball, a sphere of diameter 2a at its centre (x, y, a) turned by P, and a
    line from the centre to the surface along the body's axis 1 (the sphere alone would
    not show it turning)."""
    attitude = rotations.normalised((x[2], x[3], x[4], x[5]))
    a = model.radius
    centre = (float(x[0]), float(x[1]), a)
    return [Shape('ball', 'sphere', centre, attitude, (2 * a,) * 3, BLUE),
            _line('axis_1', centre, _plus(centre, rotate(attitude, (1.0, 0.0, 0.0)), a),
                  0.1 * a, RED)]


def _axis_onto(v):
    """The turn taking the local z onto the unit vector v (about z × v)."""
    s = math.hypot(v[0], v[1])
    angle = math.atan2(s, v[2])
    if s == 0.0:
        return IDENTITY if v[2] > 0 else about_x(math.pi)
    return rotations.from_rotation_vector((-v[1] / s * angle, v[0] / s * angle, 0.0))


def bicycle(model, x) -> list[Shape]:
    """Meijaard et al. 2007: both wheels (cylinders at their centres along their axles),
    the frame (a line from the rear wheel's centre to the rear frame's mass centre, the
    rider's) and the fork (from the front wheel's centre to the front frame's mass
    centre), at the declared points of the model (the paper's axes, z down: y and z are
    negated here)."""
    points = {name: (float(v[0]), -float(v[1]), -float(v[2]))
              for name, v in model.points(x).items()}
    rear, front = model.rear_wheel_radius, model.front_wheel_radius
    return [Shape('rear_wheel', 'cylinder', points['rear_centre'],
                  _axis_onto(points['rear_axle']), (2 * rear, 2 * rear, 0.1 * rear), DARK),
            Shape('front_wheel', 'cylinder', points['front_centre'],
                  _axis_onto(points['front_axle']), (2 * front, 2 * front, 0.1 * front), DARK),
            _line('frame', points['rear_centre'], points['rear_frame_com'], 0.1 * rear, BLUE),
            _line('fork', points['front_centre'], points['front_frame_com'], 0.1 * front, RED)]
def _car_parts(model, x) -> list[Shape]:
    """The car (:mod:`nh_sim.models.car`): a body over both axles, from the rear axle
    midpoint (x, y) along θ, the rear wheels at ±t/2 across it, the front wheels a wheelbase
    ahead, each turned by its Ackermann angle (the joints)."""
    px, py, theta = x[0], x[1], x[2]
    l, r = model.wheelbase, model.wheel_radius
    joints = model.outputs(x).joint_positions
    heading = about_z(theta)
    forward, left = rotate(heading, (1.0, 0.0, 0.0)), rotate(heading, (0.0, 1.0, 0.0))
    width = max(0.8 * model.track, 0.2 * l)
    rear = (px, py, r)
    parts = [Shape('body', 'cube', _plus(_plus(rear, forward, 0.5 * l), (0.0, 0.0, r)),
                   heading, (l + 2 * r, width, r), BLUE)]
    for name, ahead, side, steer in (('rear_left_wheel', 0.0, 1.0, 0.0),
                                     ('rear_right_wheel', 0.0, -1.0, 0.0),
                                     ('front_left_wheel', l, 1.0, joints[1]),
                                     ('front_right_wheel', l, -1.0, joints[2])):
        centre = _plus(_plus(rear, forward, ahead), left, 0.5 * side * model.track)
        parts.append(Shape(name, 'cylinder', centre,
                           multiply(about_z(theta + steer), AXLE_ALONG_Y),
                           (2 * r, 2 * r, 0.5 * r), DARK))
    return parts


def car(model, x) -> list[Shape]:
    """The car, and each trailer of a car with trailers (:mod:`nh_sim.models.trailer`): a
    body from its axle midpoint towards its hitch, a drawbar to the hitch (the axle
    midpoint before it), a wheel pair across the axle."""
    parts = _car_parts(model, x)
    if not hasattr(model, 'axles'):
        return parts
    r, d = model.wheel_radius, model.trailer_length
    width = max(0.8 * model.track, 0.2 * model.wheelbase)
    axles = model.axles(x)
    for i, ((hx, hy, _), (px, py, theta)) in enumerate(zip(axles, axles[1:]), start=1):
        heading = about_z(theta)
        forward, left = rotate(heading, (1.0, 0.0, 0.0)), rotate(heading, (0.0, 1.0, 0.0))
        axle = (px, py, r)
        parts += [Shape(f'trailer_{i}', 'cube', _plus(_plus(axle, forward, 0.3 * d),
                                                      (0.0, 0.0, r)),
                        heading, (0.6 * d + 2 * r, width, r), GREY),
                  _line(f'drawbar_{i}', (px, py, r), (hx, hy, r), 0.2 * r, RED)]
        for side, name in ((1.0, 'left'), (-1.0, 'right')):
            parts.append(Shape(f'trailer_{i}_{name}_wheel', 'cylinder',
                               _plus(axle, left, 0.5 * side * model.track),
                               multiply(heading, AXLE_ALONG_Y), (2 * r, 2 * r, 0.5 * r), DARK))
    return parts


DESCRIPTIONS: dict[str, Callable] = {
    'disk': vertical_disk,
    'disk_vakonomic': vertical_disk,
    'sleigh': sleigh,
    'roller_racer': roller_racer,
    'unicycle_rotor': unicycle_rotor,
    'cart_pendulum': cart_pendulum,
    'satellite': satellite,
    'falling_disk': falling_disk,
    'knife_edge': knife_edge,
    'knife_edge_vakonomic': knife_edge,
    'toda': toda,
    'rigid_body': rigid_body,
    'rattleback': rattleback,
    'rattleback_paraboloid': rattleback,
    'heisenberg': heisenberg,
    'ball': ball,
    'bicycle': bicycle,
    'car': car,
    'car_steering_rate': car,
    'trailer': car,
    'trailer_steering_rate': car,
}


def shapes(model, state) -> list[Shape]:
    """The shapes of ``model`` at ``state`` (order ``state_names``); [] when the model
    has no description."""
    describe = DESCRIPTIONS.get(model.name)
    return describe(model, state) if describe is not None else []
