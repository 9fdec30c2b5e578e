"""Declarations of rigid bodies (nh_sim.mechanics.bodies, derive_bodies): the energies and
constraints derived from bodies and wheels are the text's.

Oracle: the falling rolling disk of Bloch §1.5 declared as one body and one wheel gives
the Lagrangian and the rolling constraints that nh_sim.mechanics.systems.FALLING_DISK
writes out by hand from the text, and its linearisation about upright rolling the
critical spin of the text.
"""

import dataclasses
import random

import numpy as np
import pytest
import sympy as sp

from nh_sim.mechanics import systems
from nh_sim.mechanics.bodies import (GROUND, ORIGIN, BodiesDeclaration, Body, Frame, Point,
                                     Steady, Wheel)
from nh_sim.mechanics.derive import parser
from nh_sim.mechanics.derive_bodies import Kinematics, linearise
from nh_sim.models import FallingDisk

TEXT = systems.FALLING_DISK

# Bloch §1.5: heading φ about the vertical, tilt θ from it (towards the heading's right,
# hence −θ about the heading's x), spin ψ about the axle (ψ' > 0 rolls forwards)
DISK = BodiesDeclaration(
    name='falling_disk_bodies', title='The falling rolling disk (Bloch §1.5), as a body',
    coordinates=TEXT.coordinates, parameters=TEXT.parameters,
    frames=(Frame('tilted', GROUND, (('z', 'phi'), ('x', '-theta'))),
            Frame('disk', 'tilted', (('y', 'psi'),))),
    points=(Point('contact', ORIGIN, ('x', 'y', '0'), GROUND),
            Point('centre', 'contact', ('0', '0', 'R'), 'tilted')),
    bodies=(Body('disk', 'disk', 'centre', 'm', ('J', 'I', 'J', '0', '0', '0'),
                 inertia_frame='tilted'),),
    gravity=('0', '0', '-g'),
    wheels=(Wheel('disk', 'centre', 'y', 'R'),),
    speeds=TEXT.speeds)


def random_points(symbols, count=20, seed=0):
    """Positive parameters, coordinates and velocities in ±1.2 (the disk above the plane,
    |θ| < π/2)."""
    rng = random.Random(seed)
    for _ in range(count):
        yield {s: rng.uniform(0.2, 2) if str(s) in ('m', 'R', 'I', 'J', 'g')
               else rng.uniform(-1.2, 1.2) for s in symbols}


def test_the_falling_disk_as_a_body_has_the_texts_lagrangian_and_constraints():
    derived = Kinematics(DISK)
    parse, symbols = parser(TEXT, real=False)
    kinetic, potential = parse(TEXT.kinetic, 'T'), parse(TEXT.potential, 'V')
    rows = sp.Matrix([[sp.diff(parse(c, 'c'), symbols[v]) for v in TEXT.velocities]
                      for c in TEXT.constraints])
    assert derived.holonomic == []  # the coordinates keep the contact on the plane
    for point in random_points(symbols.values()):
        assert abs(float((derived.kinetic - kinetic).xreplace(point))) < 1e-12
        assert abs(float((derived.potential - potential).xreplace(point))) < 1e-12
        # the derived no-slip rows span the text's (1.5: x' = R ψ' cos φ, y' = R ψ' sin φ)
        stacked = derived.constraint.col_join(rows).xreplace(point)
        assert stacked.rank(iszerofunc=lambda e: abs(e) < 1e-12) == 2


def test_the_disk_spinning_the_other_way_is_not_the_text():
    """A check that can fail: ψ about −y makes ψ' > 0 roll backwards, and T differs."""
    turned = dataclasses.replace(DISK, frames=(DISK.frames[0],
                                               Frame('disk', 'tilted', (('y', '-psi'),))))
    parse, symbols = parser(TEXT, real=False)
    point = next(random_points(symbols.values()))
    difference = (Kinematics(turned).kinetic - parse(TEXT.kinetic, 'T')).xreplace(point)
    assert abs(float(difference)) > 1e-3


@pytest.mark.parametrize('changes, words', [
    (dict(points=(Point('contact', ORIGIN, ('x', 'y', '0'), GROUND),
                  Point('centre', 'contact', ('0', '0', '2*R'), 'tilted'))),
     'leaves the ground'),
    (dict(points=(Point('centre', 'contact', ('0', '0', 'R'), 'tilted'),)), 'no point'),
    (dict(frames=(Frame('tilted', 'nowhere', (('z', 'phi'),)),)), 'no frame'),
    (dict(frames=(Frame('tilted', GROUND, (('w', 'phi'),)),)), 'axis'),
    (dict(wheels=(Wheel('disk', 'centre', 'y', 'R', dependent='alpha'),)), 'not coordinates'),
    (dict(gravity=('g', '0', '0')), 'gravity along z'),
    (dict(bodies=(Body('disk', 'disk', 'centre', 'm*k', ('J', 'I', 'J', '0', '0', '0')),)),
     'unknown symbol'),
])
def test_bad_declarations_of_bodies_are_refused_with_a_reason(changes, words):
    with pytest.raises(ValueError, match=words):
        Kinematics(dataclasses.replace(DISK, **changes))


def test_a_steady_motion_that_needs_forces_is_refused():
    """The disk tilted by 0.3 rad rolling straight is not a motion without forces."""
    leaning = dataclasses.replace(DISK, steady=(Steady(
        'tilted', 'v', (('psi', 'v/R'),), ('theta', 'phi'), coordinates=(('theta', '0.3'),)),))
    with pytest.raises(ValueError, match='not a steady motion'):
        linearise(leaning, leaning.steady[0])


def test_the_disk_rolling_upright_is_stable_above_the_critical_spin():
    """The linearisation about a steady motion, on a second system: the disk rolling
    upright at spin Ω (ψ' = Ω) is stable iff Ω² > J m g R / (I (I + m R²)) (Bloch §1.5; a
    uniform disk: v² > g R / 3), marginally (its tilt and heading oscillate)."""
    rolling = dataclasses.replace(DISK, steady=(Steady(
        'upright', 'Omega', (('psi', 'Omega'),), ('theta', 'phi')),))
    linear = linearise(rolling, rolling.steady[0])
    k = Kinematics(rolling)
    rng = random.Random(2)
    for _ in range(5):
        disk = FallingDisk(mass=rng.uniform(0.5, 2), radius=rng.uniform(0.1, 1),
                           inertia_axle=rng.uniform(0.01, 0.5),
                           inertia_diameter=rng.uniform(0.01, 0.5), gravity=9.81)
        values = {k.symbols[p.symbol]: getattr(disk, p.name) for p in TEXT.parameters}
        largest = {}
        for factor in (0.98, 1.02):
            at = {**values, linear.speed: factor * disk.critical_spin}
            m, c, s = (np.array(x.xreplace(at), dtype=float) for x in
                       (linear.mass, linear.damping, linear.stiffness))
            a = np.block([[np.zeros((2, 2)), np.eye(2)],
                          [-np.linalg.solve(m, s), -np.linalg.solve(m, c)]])
            largest[factor] = max(np.linalg.eigvals(a).real)
        assert largest[0.98] > 1e-3 and abs(largest[1.02]) < 1e-9, largest
