"""Declarations of rigid bodies (plain data, no sympy): frames, points, bodies, wheels.

A :class:`BodiesDeclaration` says a multibody system the way a drawing of it does, and
:mod:`nh_sim.mechanics.derive_bodies` derives its energies and constraints:

- a :class:`Frame` is its parent (``ground`` or another frame) turned by a sequence of
  rotations, each about an axis of the frame turned so far (``x``, ``y``, ``z``, or the
  components of a unit vector in it) by an angle in the coordinates;
- a :class:`Point` is another point (``origin``, fixed in the ground) plus an offset,
  its components along the axes of a frame;
- a :class:`Body` has a frame, a mass centre (a point), a mass and the inertia dyadic
  about its mass centre, its components in its frame;
- a :class:`Wheel` is a knife-edge disk of a body: centre, axle (an axis of the body's
  frame) and radius. It touches the ground plane (through the origin, normal to the
  gravity) at the rim point lowest along the gravity, and rolls there without
  slipping: the material point at the contact has no velocity along the plane (two
  nonholonomic constraints). If the coordinates do not keep that point on the plane by
  themselves, the contact height f(q) = 0 is a holonomic constraint whose ``dependent``
  coordinate the wheel names (the bicycle's pitch);
- ``holonomic`` lists further constraints f(q) = 0, each with the coordinate it fixes.

T = Σ ½ m |v_G|² + ½ ω·I·ω and V = −Σ m g·r_G follow from the bodies; ``inputs``,
``speeds`` and ``definitions`` are as in :class:`~nh_sim.mechanics.declaration.Declaration`.
A :class:`Steady` motion (the bicycle's upright straight running at speed v) is where
the equations are linearised. Every expression is a string of the language of
:mod:`nh_sim.mechanics.expressions` (read, never evaluated).
"""

from __future__ import annotations

import dataclasses

from nh_sim.mechanics.declaration import Parameter

GROUND = 'ground'  # the inertial frame
ORIGIN = 'origin'  # the point fixed at its origin
AXES = ('x', 'y', 'z')


@dataclasses.dataclass(frozen=True)
class Frame:
    """``parent`` turned by ``rotations``: (axis, angle), each about an axis of the frame
    turned so far; an axis is ``x``, ``y``, ``z`` or a unit vector's three components."""

    name: str
    parent: str
    rotations: tuple[tuple[str | tuple[str, str, str], str], ...]


@dataclasses.dataclass(frozen=True)
class Point:
    """``base`` + ``offset`` (its components along ``frame``'s axes)."""

    name: str
    base: str
    offset: tuple[str, str, str]
    frame: str


@dataclasses.dataclass(frozen=True)
class Body:
    """A rigid body turning with ``frame``: the inertia (xx, yy, zz, xy, yz, zx) is the
    dyadic about the mass centre, its components (the entries of the inertia matrix,
    products with their sign as entries) along the axes of ``inertia_frame`` (default
    ``frame``; a frame in which it is constant: a wheel's is in the frame it turns in)."""

    name: str
    frame: str
    mass_centre: str
    mass: str
    inertia: tuple[str, str, str, str, str, str]
    inertia_frame: str = ''


@dataclasses.dataclass(frozen=True)
class Wheel:
    """A knife-edge disk of ``body`` rolling on the ground: its ``centre`` (a point), its
    ``axle`` (an axis of the body's frame), its ``radius``; ``dependent``: the coordinate
    that its contact height f(q) = 0 fixes ('' if the coordinates keep it at 0)."""

    body: str
    centre: str
    axle: str
    radius: str
    dependent: str = ''


@dataclasses.dataclass(frozen=True)
class Steady:
    """A steady motion: the coordinates at ``coordinates`` (the others 0), the rates of
    ``rates`` (functions of the speed symbol ``speed``; the other independent speeds 0,
    the dependent rates from the constraints). Linearised in the ``perturbed``
    coordinates, the others ignorable there."""

    name: str
    speed: str
    rates: tuple[tuple[str, str], ...]
    perturbed: tuple[str, ...]
    coordinates: tuple[tuple[str, str], ...] = ()


@dataclasses.dataclass(frozen=True)
class BodiesDeclaration:
    """A system of rigid bodies. ``gravity``: the acceleration of gravity, its ground
    components (the ground plane z = 0 is normal to it)."""

    name: str
    title: str
    coordinates: tuple[str, ...]
    parameters: tuple[Parameter, ...]
    frames: tuple[Frame, ...]
    points: tuple[Point, ...]
    bodies: tuple[Body, ...]
    speeds: tuple[tuple[str, str], ...]  # (state name, S_i(q) q'), as in Declaration
    gravity: tuple[str, str, str] = ('0', '0', '0')
    wheels: tuple[Wheel, ...] = ()
    holonomic: tuple[tuple[str, str], ...] = ()  # (dependent coordinate, f(q)) (= 0)
    inputs: tuple[tuple[str, str], ...] = ()  # (input name, w_i(q, q')): power u_i w_i
    definitions: tuple[tuple[str, str], ...] = ()
    steady: tuple[Steady, ...] = ()

    @property
    def velocities(self) -> tuple[str, ...]:
        return tuple(f'{c}_dot' for c in self.coordinates)

    @property
    def input_names(self) -> tuple[str, ...]:
        return tuple(name for name, _ in self.inputs)

    @property
    def state_names(self) -> tuple[str, ...]:
        """The coordinates, then the speeds."""
        return (*self.coordinates, *(name for name, _ in self.speeds))

    @property
    def dependent(self) -> tuple[str, ...]:
        """The coordinates that the holonomic constraints fix, in their order."""
        return tuple(w.dependent for w in self.wheels if w.dependent) + tuple(
            name for name, _ in self.holonomic)
