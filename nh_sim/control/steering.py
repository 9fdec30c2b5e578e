"""Steering the Heisenberg system and the vehicles that map onto it (Bloch §1.8).

The Heisenberg system (1.8.6)–(1.8.8), x' = u1, y' = u2, z' = y u1 − x u2, is
left-invariant on the Heisenberg group with the product
(a, b, c)·(x, y, z) = (a + x, b + y, c + z + b x − a y), so a steering problem
from p to q is the problem from 0 to p⁻¹·q (p⁻¹ = −p).

Optimal steering (minimise ½∫(u1² + u2²) dt over time T) from 0 to (X, Y, Z):
z(T) = ∫(y dx − x dy) = −2·(signed area between the path and its chord), so
the problem is Dido's: the shortest curve from 0 to (X, Y) enclosing the area
|Z|/2 with the chord, traversed at constant speed. It is a circular arc (the
charged particle in a constant field of (1.8.16)–(1.8.17)): with chord d and
half the turned angle α ∈ [0, π),

    |Z|/2 = d² (2α − sin 2α) / (8 sin² α),   length L = α d / sin α,

a full circle when d = 0 (the text's case: cost π|Z|/T), a straight line when
Z = 0. The controls are u(t) = (L/T) (cos ϑ(t), sin ϑ(t)) with
ϑ(t) = β − σα + 2σα t/T, β the chord direction and σ = −sign(Z); the cost is
L²/(2T).

Murray–Sastry steering by sinusoids (two stages, for comparison): first a
straight line to the planar goal in T/2, then one period of
u = s (σ sin 2πt/T2, cos 2πt/T2), T2 = T/2, which returns (x, y) and changes z
by σ s² T2²/(2π).

The vertical disk / unicycle (1.8.9), x' = V cos φ, y' = V sin φ, φ' = ω with
V = vR the forward speed, maps to the Heisenberg form (1.8.10)–(1.8.12) by
F(φ): x1 = φ, x2 = x cos φ + y sin φ, z = (φ cos φ − 2 sin φ) x + (φ sin φ + 2 cos φ) y,
with u1 = ω, u2 = V + w ω, w = −x sin φ + y cos φ = (z − x1 x2)/2. Checked by
hand and in the tests: x2' = V + w ω and z' = φ V + ω(φ w − x2) = x1 u2 − x2 u1,
exactly, and det ∂(x1, x2, z)/∂(x, y, φ) = 2. (1.8.12) has the opposite sign of
z from (1.8.8), so the Heisenberg z of (1.8.8) is −z here. φ enters F itself,
not only through its sine and cosine: pass the continuous (unwrapped) heading.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from scipy.optimize import brentq

STRATEGIES = ('optimal', 'sinusoids')


def group_inverse(p):
    return -np.asarray(p, dtype=float)


def group_product(p, q):
    """(a, b, c)·(x, y, z) = (a + x, b + y, c + z + b x − a y)."""
    a, b, c = p
    x, y, z = q
    return np.array([a + x, b + y, c + z + b * x - a * y])


@dataclasses.dataclass(frozen=True)
class HeisenbergPlan:
    """Open-loop controls u(t) on [0, T] from ``start`` to ``goal`` (Heisenberg coords)."""

    start: np.ndarray
    goal: np.ndarray
    duration: float
    strategy: str
    _params: tuple

    def controls(self, t):
        """(u1, u2) at time(s) t ∈ [0, T] (zero outside)."""
        t = np.asarray(t, dtype=float)
        inside = (t >= 0) & (t <= self.duration)
        if self.strategy == 'optimal':
            speed, start_angle, turn_rate = self._params
            angle = start_angle + turn_rate * t
            u = np.array([speed * np.cos(angle), speed * np.sin(angle)])
        else:
            (vx, vy), half, amplitude, sign = self._params
            omega = 2 * math.pi / half
            first = t < half
            u = np.where(first, np.array([vx + 0 * t, vy + 0 * t]),
                         np.array([sign * amplitude * np.sin(omega * (t - half)),
                                   amplitude * np.cos(omega * (t - half))]))
        return np.where(inside, u, 0.0)

    def states(self, t):
        """The Heisenberg state along the plan at time(s) t, in closed form."""
        t = np.clip(np.atleast_1d(np.asarray(t, dtype=float)), 0.0, self.duration)
        if self.strategy == 'optimal':
            speed, a0, k = self._params
            if abs(k) * self.duration < 1e-9:  # straight line
                relative = np.stack([speed * np.cos(a0) * t, speed * np.sin(a0) * t,
                                     np.zeros_like(t)], axis=-1)
            else:  # arc: z' = y u1 − x u2 = −(s²/k)(1 − cos kt)
                relative = np.stack([speed / k * (np.sin(a0 + k * t) - np.sin(a0)),
                                     -speed / k * (np.cos(a0 + k * t) - np.cos(a0)),
                                     -speed**2 / k * (t - np.sin(k * t) / k)], axis=-1)
        else:
            (vx, vy), half, amplitude, sign = self._params
            omega = 2 * math.pi / half
            s = np.minimum(t, half)
            tau = np.clip(t - half, 0.0, half)
            # the loop, z' = σ (a²/ω)(1 − cos ωτ), after the line from the origin
            loop = np.stack([sign * amplitude / omega * (1 - np.cos(omega * tau)),
                             amplitude / omega * np.sin(omega * tau),
                             sign * amplitude**2 / omega * (tau - np.sin(omega * tau) / omega)],
                            axis=-1)
            relative = np.array([group_product((vx * si, vy * si, 0.0), q)
                                 for si, q in zip(s, loop)])
        return np.array([group_product(self.start, r) for r in relative])

    @property
    def breakpoints(self) -> tuple[float, ...]:
        """Times where the controls jump (integrate across them piecewise)."""
        if self.strategy == 'optimal':
            return (0.0, self.duration)
        return (0.0, self._params[1], self.duration)

    def cost(self) -> float:
        """½∫(u1² + u2²) dt, closed form."""
        if self.strategy == 'optimal':
            return 0.5 * self._params[0]**2 * self.duration
        (vx, vy), half, amplitude, _ = self._params
        return 0.5 * (vx**2 + vy**2 + amplitude**2) * half


def _arc_half_angle(chord: float, area: float) -> float:
    """α with d² (2α − sin 2α)/(8 sin² α) = area (0 ≤ α < π)."""
    if area == 0.0:
        return 0.0
    ratio = area / chord**2

    def excess(alpha):
        return (2 * alpha - math.sin(2 * alpha)) / (8 * math.sin(alpha)**2) - ratio

    high = math.pi - 1e-3
    while excess(high) < 0:
        high = math.pi - (math.pi - high) / 10
    return brentq(excess, 1e-12, high, xtol=1e-15, rtol=1e-15, maxiter=200)


def plan(start, goal, duration: float, strategy: str = 'optimal') -> HeisenbergPlan:
    """Controls steering (1.8.6)–(1.8.8) from ``start`` to ``goal`` in ``duration``."""
    if not duration > 0:
        raise ValueError(f'the steering time must be positive, got {duration}')
    if strategy not in STRATEGIES:
        raise ValueError(f'strategy {strategy!r} is not one of {list(STRATEGIES)}')
    start = np.asarray(start, dtype=float)
    goal = np.asarray(goal, dtype=float)
    dx, dy, dz = group_product(group_inverse(start), goal)
    if strategy == 'sinusoids':
        half = duration / 2
        amplitude = math.sqrt(2 * math.pi * abs(dz)) / half
        return HeisenbergPlan(start, goal, duration, strategy,
                              ((dx / half, dy / half), half, amplitude,
                               1.0 if dz >= 0 else -1.0))
    chord = math.hypot(dx, dy)
    sigma = -1.0 if dz > 0 else 1.0
    if chord < 1e-12 * max(1.0, math.sqrt(abs(dz))):
        radius = math.sqrt(abs(dz) / (2 * math.pi))
        length, alpha, direction = 2 * math.pi * radius, math.pi, 0.0
        start_angle = 0.0
    else:
        alpha = _arc_half_angle(chord, abs(dz) / 2)
        length = chord if alpha == 0 else alpha * chord / math.sin(alpha)
        direction = math.atan2(dy, dx)
        start_angle = direction - sigma * alpha
    return HeisenbergPlan(start, goal, duration, strategy,
                          (length / duration, start_angle, 2 * sigma * alpha / duration))


# --- the vehicle ↔ Heisenberg map --------------------------------------------

def vehicle_to_heisenberg(x, y, heading):
    """F(φ) of §1.8, returned as Heisenberg (1.8.8) coordinates (x1, x2, −z)."""
    c, s = np.cos(heading), np.sin(heading)
    x2 = x * c + y * s
    z = (heading * c - 2 * s) * x + (heading * s + 2 * c) * y
    return np.array([heading, x2, -z])


def heisenberg_to_vehicle(h):
    """Inverse of :func:`vehicle_to_heisenberg`: (x, y, heading)."""
    x1, x2, minus_z = h
    w = (-minus_z - x1 * x2) / 2
    c, s = math.cos(x1), math.sin(x1)
    return np.array([x2 * c - w * s, x2 * s + w * c, x1])


def vehicle_velocities(u, x, y, heading):
    """(forward speed V, heading rate ω) realising the Heisenberg controls u at a pose."""
    u1, u2 = u
    w = -x * math.sin(heading) + y * math.cos(heading)
    return u2 - w * u1, u1


def unicycle_flow(pose, speed: float, turn_rate: float, duration: float):
    """Exact pose after ``duration`` of constant (V, ω) in (1.8.9): an arc or a line."""
    x, y, heading = pose
    if abs(turn_rate * duration) < 1e-9:
        mid = heading + 0.5 * turn_rate * duration
        return np.array([x + speed * duration * math.cos(mid),
                         y + speed * duration * math.sin(mid), heading + turn_rate * duration])
    end = heading + turn_rate * duration
    radius = speed / turn_rate
    return np.array([x + radius * (math.sin(end) - math.sin(heading)),
                     y - radius * (math.cos(end) - math.cos(heading)), end])


def carry_forward(pose, pose_time: float, commands, now: float):
    """The pose at ``now`` from one measured at ``pose_time`` and the commands sent since.

    ``commands`` is a time-ordered sequence of (time sent, V, ω), each in force
    until the next; the one in force at ``pose_time`` is the last sent before it.
    """
    pose = np.asarray(pose, dtype=float)
    t = pose_time
    in_force = (0.0, 0.0)
    for sent, speed, turn_rate in commands:
        if sent > t:
            pose = unicycle_flow(pose, *in_force, min(sent, now) - t)
            t = min(sent, now)
        if sent >= now:
            break
        in_force = (speed, turn_rate)
    if now > t:
        pose = unicycle_flow(pose, *in_force, now - t)
    return pose


def average_controls(p: HeisenbergPlan, begin: float, end: float):
    """The mean of u over [begin, end]: exact increments of x1 and x2 over the interval."""
    if end <= begin:
        return p.controls(begin)
    a, b = p.states([begin, end])
    return (b[:2] - a[:2]) / (end - begin)
