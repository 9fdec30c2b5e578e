"""Planning for the car with N on-axle trailers by flatness (Fliess, Lévine, Martin &
Rouchon, "Flatness and defect of non-linear systems", Int. J. Control 61(6), 1995, §4.3;
the same chain as :mod:`nh_sim.models.trailer`).

The last trailer's axle midpoint p_N is a flat output: along any curve p_N(τ) the whole
configuration follows from its derivatives. Its axle cannot slip, so its heading θ_N is
the direction of p_N' (its opposite in reverse); the axle before is at
p_{N−1} = p_N + d (cos θ_N, sin θ_N) (on-axle hitching, d the hitch-to-axle length), its
heading the direction of p_{N−1}', and so on up to the car's rear axle p_0 and heading
θ_0; the steering angle is tan φ = ± l κ_0, κ_0 = (p_0' × p_0'') / |p_0'|³ the signed
curvature of p_0's path (θ_0' = (v / l) tan φ), and the hitch angles β_i = θ_{i−1} − θ_i.
Every derivative is carried exactly as truncated Taylor series in τ (:class:`Jet`): each
level of the chain takes one more derivative, so p_N is needed to order N + 3 for φ and
its rate.

A plan goes from the start, straight or bent (a correction's start, or a train left bent),
to the goal pose of the car with every hitch and the steering straight: p_N(τ), τ ∈ [0, 1],
is the polynomial of degree 2N + 7 with the start's and the goal's p_N, tangents
λ (cos θ_N, sin θ_N) (−λ in reverse: the gear is the side the goal lies on), its
derivatives 2 … N + 3 zero at the goal (straight there to that order, so every body is
aligned and φ = 0) and at the start those of the start's configuration
(:func:`start_derivatives`: its hitch angles and steering angle, at rest), so that the
plan begins where the train stands; a start within ``STRAIGHT`` of straight is taken as
straight (its hitch angles kept: forward they decay; its steering angle taken out along
the plan, ω less φ_0 dτ/dt). λ grows (``GROWTH``) from half the distance until the
steering angle and every hitch angle stay within their limits (``HITCH_MARGIN`` short of
the jack-knife), or the goal is refused with the reason: one gear has no room to
straighten a train bent close to its goal, and reversing a bent train (its hitch angles
unstable) found no path within the limits in the cases tried
(test/test_flat_trailers.py). The path is run on the clock τ(s) = s/T − sin(2πs/T)/(2π)
(starting and ending at rest, as :class:`nh_sim.control.chained.Step`), T the shortest
whole number of control periods within the speed and steering-rate limits.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.polynomial import polynomial as P
from scipy import optimize

from nh_sim.control.chained import CarSteering, PlanRefused
from nh_sim.control.steering import pose_from_frame, pose_in_frame

STRAIGHT = 1e-3       # rad: a start's hitch and steering angles within this are taken as
#                       straight (a correction's start close to the goal, where one gear
#                       has no room to straighten a bent train: the bend is carried on)
HITCH_MARGIN = 0.9    # of max_hitch_angle: the plan's hitch angles stay below
GROWTH, TRIES = 1.15, 20  # the tangent lengths tried: λ_0 × 1.15^k, λ_0 half the
#                           distance (up to 8 distances: longer ones loop)
SAMPLES = 400         # points of τ at which the limits are checked
RATE_MARGIN = 1.02    # the duration leaves 2 % to the speed and steering-rate limits


class Jet:
    """Truncated Taylor series: ``c[k]`` the k-th coefficient (shape (K + 1, …), the rest
    of the shape one series per sample)."""

    def __init__(self, c) -> None:
        self.c = np.asarray(c, dtype=float)

    def __add__(self, other):
        if not isinstance(other, Jet):
            return Jet(self.c + other)
        n = min(len(self.c), len(other.c))
        return Jet(self.c[:n] + other.c[:n])

    def __mul__(self, other):
        if not isinstance(other, Jet):
            return Jet(self.c * other)
        n = min(len(self.c), len(other.c))
        return Jet([sum(self.c[j] * other.c[k - j] for j in range(k + 1)) for k in range(n)])

    def derivative(self):
        """d/dτ: one order fewer."""
        orders = np.arange(1, len(self.c)).reshape((-1,) + (1,) * (self.c.ndim - 1))
        return Jet(self.c[1:] * orders)

    def power(self, exponent: float):
        """self^exponent for a series with a nonzero constant term (the J. C. P. Miller
        recurrence: a_0 b_k = Σ_{j=1..k} (exponent j − (k − j)) / k · a_j b_{k−j})."""
        a, b = self.c, np.zeros_like(self.c)
        b[0] = a[0] ** exponent
        for k in range(1, len(a)):
            b[k] = sum((exponent * j - (k - j)) * a[j] * b[k - j] for j in range(1, k + 1)) \
                / (k * a[0])
        return Jet(b)


def unit(vx: Jet, vy: Jet):
    """(vx, vy) / |(vx, vy)| as jets."""
    inverse = (vx * vx + vy * vy).power(-0.5)
    return vx * inverse, vy * inverse


def hermite(start, start_derivatives, end, end_derivatives, flat_order: int):
    """The coefficients (2, D + 1) of the polynomial p(τ) with p(0), p(1) and the
    derivatives 1 … ``flat_order`` at both ends given (the rows of ``start_derivatives``,
    ``end_derivatives``; degree 2 flat_order + 1)."""
    degree = 2 * flat_order + 1
    rows, values = [], []
    for tau, value, derivatives in ((0.0, start, start_derivatives), (1.0, end, end_derivatives)):
        for k in range(flat_order + 1):
            rows.append([math.perm(j, k) * tau ** (j - k) if j >= k else 0.0
                         for j in range(degree + 1)])
            values.append(value if k == 0 else derivatives[k - 1])
    return np.linalg.solve(np.array(rows), np.array(values, dtype=float)).T


def start_derivatives(heading: float, hitches, steering: float, gear: int,
                      trailer_length: float, wheelbase: float) -> np.ndarray:
    """The derivatives 1 … N + 3 (rows) of a path p_N(τ) of the last trailer's axle at
    unit speed whose configuration at τ = 0 is the train's: the last trailer heading
    ``heading`` (θ_N: p_N' = ±(cos θ_N, sin θ_N), the gear's sign), the hitch angles
    β_1 … β_N and the steering angle φ. Its derivative k ≥ 2 is taken normal to the
    path: the configuration fixes the path's geometry to order N + 2 (its curvature κ_N,
    κ_N's derivatives: β_N at order 2, β_{N−1} at 3, …, φ at N + 2; the chain is
    triangular), solved one order at a time by the secant method through
    :meth:`TrailerPlan.along` (the same chain that evaluates the plan); order N + 3
    (φ's rate) is 0. A path at speed λ has the derivatives λ^k times these."""
    n = len(hitches)
    order = n + 3
    tangent = np.array([math.cos(heading), math.sin(heading)])
    normal = np.array([-tangent[1], tangent[0]])
    derivatives = np.zeros((order, 2))
    derivatives[0] = gear * tangent
    targets = [*reversed(hitches), steering]  # order 2 … N + 2

    def angle_at(k: int, component: float) -> float:
        """The angle that order k fixes, with component ``component`` along the normal."""
        derivatives[k - 1] = component * normal
        coefficients = np.array([np.zeros(2), *(derivatives[j] / math.factorial(j + 1)
                                                for j in range(order))]).T
        cars, bends, _, _ = TrailerPlan((0.0, 0.0, 0.0), coefficients, gear, n,
                                        trailer_length, wheelbase).along(0.0)
        return float(bends[n + 1 - k, 0] if k <= n + 1 else cars[3, 0])

    for k, target in zip(range(2, n + 3), targets):
        if target != 0.0 or k > 2 and np.any(derivatives[1:k - 1]):
            derivatives[k - 1] = optimize.newton(
                lambda c: angle_at(k, c) - target, 0.0, x1=1e-3, tol=1e-14, maxiter=100) \
                * normal
    return derivatives


class TrailerPlan:
    """A flat path of the last trailer's axle in the goal's frame, run on the clock over
    ``duration``; evaluated in the outer (odometry) frame."""

    def __init__(self, goal, coefficients, gear: int, trailers: int, trailer_length: float,
                 wheelbase: float, duration: float = 1.0, steering: float = 0.0) -> None:
        self.goal = tuple(float(v) for v in goal)
        self.coefficients, self.gear = coefficients, gear
        self.trailers, self.d, self.wheelbase = trailers, trailer_length, wheelbase
        self.duration, self.steering = duration, steering  # a start's steering, taken out

    def retimed(self, duration: float, steering: float) -> 'TrailerPlan':
        return TrailerPlan(self.goal, self.coefficients, self.gear, self.trailers, self.d,
                           self.wheelbase, duration, steering)

    def along(self, tau):
        """At the path parameter(s) τ: the car's (x, y, θ, φ), the hitch angles (N, …),
        |p_0'| and dφ/dτ, all in the goal's frame."""
        tau = np.atleast_1d(np.asarray(tau, dtype=float))
        order = self.trailers + 3
        jets = []
        for c in self.coefficients:  # p_N's Taylor coefficients p^(k)(τ) / k!
            derivatives, ck = [], c
            for k in range(order + 1):
                derivatives.append(P.polyval(tau, ck) / math.factorial(k))
                ck = P.polyder(ck)
            jets.append(Jet(derivatives))
        px, py = jets
        headings = []  # (cos θ_i, sin θ_i) values, i = N … 0
        for _ in range(self.trailers):
            ex, ey = unit(px.derivative(), py.derivative())
            ex, ey = ex * self.gear, ey * self.gear
            headings.append((ex.c[0], ey.c[0]))
            px, py = px + ex * self.d, py + ey * self.d
        dx, dy = px.derivative(), py.derivative()
        speed = (dx * dx + dy * dy).power(0.5)
        curvature = (dx * dy.derivative() + dy * dx.derivative() * -1.0) * speed.power(-3.0)
        tangent = self.gear * np.array([dx.c[0], dy.c[0]]) / speed.c[0]
        headings.append(tuple(tangent))
        lk = self.gear * self.wheelbase * curvature.c[0]
        phi = np.arctan(lk)
        phi_rate = self.gear * self.wheelbase * curvature.c[1] / (1.0 + lk**2)
        theta = np.arctan2(tangent[1], tangent[0])
        cars = np.array([px.c[0], py.c[0], theta, phi])
        (cx, sx), hitches = headings[-1], []
        for ex, ey in reversed(headings[:-1]):  # θ_{i−1} − θ_i, i = 1 … N
            hitches.append(np.arctan2(ex * sx - ey * cx, ex * cx + ey * sx))
            cx, sx = ex, ey
        return cars, np.array(hitches).reshape(self.trailers, len(tau)), speed.c[0], phi_rate

    def clock(self, t):
        """(τ, dτ/dt) at the time(s) t since the plan's start."""
        s = np.clip(np.asarray(t, dtype=float) / self.duration, 0.0, 1.0)
        return s - np.sin(2 * math.pi * s) / (2 * math.pi), \
            (1 - np.cos(2 * math.pi * s)) / self.duration

    def inputs(self, t: float) -> tuple[float, float]:
        """The car's (v, ω) at t (0 after the end)."""
        if t >= self.duration:
            return 0.0, 0.0
        tau, rate = self.clock(t)
        _, _, speed, phi_rate = self.along(tau)
        return float(self.gear * speed[0] * rate), float((phi_rate[0] - self.steering) * rate)

    def state(self, t: float):
        """The car's (x, y, θ, φ) in the outer frame at t."""
        tau = self.clock(t)[0]
        car = self.along(tau)[0]
        return np.array([*pose_from_frame(self.goal, car[:3, 0]),
                         car[3, 0] + self.steering * (1 - tau)])

    def hitches(self, t: float):
        """The hitch angles β_1 … β_N at t."""
        return self.along(self.clock(t)[0])[1][:, 0]


def plan_trailers(start, hitches, goal, trailers: int, trailer_length: float, limits,
                  max_hitch_angle: float, period: float | None = None) -> TrailerPlan:
    """The car with ``trailers`` trailers from ``start`` (x, y, θ, φ) with ``hitches``
    (β_1 … β_N: straight or bent, a correction's start) to the car's pose ``goal``
    (x, y, θ) with every hitch and the steering straight, within ``limits``
    (:class:`nh_sim.control.chained.Limits`) and ``HITCH_MARGIN`` × ``max_hitch_angle``;
    :class:`PlanRefused` says why not."""
    d, n = trailer_length, trailers
    relative = pose_in_frame(goal, start[:3])  # the car's start in the goal's frame
    theta, begin = relative[2], np.array(relative[:2], dtype=float)
    for beta in hitches[:n]:  # back along the train: p_i = p_{i−1} − d (cos θ_i, sin θ_i)
        theta -= beta
        begin -= d * np.array([math.cos(theta), math.sin(theta)])
    end = np.array([-n * d, 0.0])
    heading_start, heading_end = np.array([math.cos(theta), math.sin(theta)]), np.array([1.0, 0])
    gear = 1 if (end - begin) @ (heading_start + heading_end) >= 0 else -1
    straight = max((abs(a) for a in (start[3], *hitches[:n])), default=0.0) <= STRAIGHT
    # straight: planned as from a straight train, its steering taken out along the plan,
    # its hitch angles kept
    bends, steering = ((0.0,) * n, 0.0) if straight else (hitches[:n], start[3])
    unit_start = start_derivatives(theta, bends, steering, gear, d, limits.wheelbase)
    taken_out = float(start[3]) if straight else 0.0
    powers = np.arange(1, n + 4)[:, None]
    shortest = 0.5 * max(float(np.hypot(*(end - begin))), limits.wheelbase)
    taus = np.linspace(0.0, 1.0, SAMPLES)
    for k in range(TRIES):
        speed_scale = shortest * GROWTH**k
        ends = np.zeros((n + 3, 2))
        ends[0] = gear * speed_scale * heading_end
        coefficients = hermite(begin, unit_start * speed_scale**powers, end, ends, n + 3)
        plan = TrailerPlan(goal, coefficients, gear, n, d, limits.wheelbase)
        cars, bends, speed, phi_rate = plan.along(taus)
        if np.max(np.abs(cars[3] + taken_out * (1 - taus))) <= limits.max_steering_angle and (
                not n or np.max(np.abs(bends)) <= HITCH_MARGIN * max_hitch_angle):
            break
    else:
        raise PlanRefused(f'no path up to a tangent of {speed_scale:.3g} m keeps the steering '
                          f'within {limits.max_steering_angle} rad and the hitches within '
                          f'{HITCH_MARGIN * max_hitch_angle:.3g} rad')
    # dτ/dt peaks at 2/T: the shortest T within the speed and steering-rate limits
    duration = RATE_MARGIN * 2 * max(np.max(speed) / limits.max_speed,
                                     np.max(np.abs(phi_rate)) / limits.max_steering_rate)
    if period is not None:
        duration = math.ceil(duration / period - 1e-9) * period
    return plan.retimed(duration, taken_out)


class TrailerSteering(CarSteering):
    """:class:`nh_sim.control.chained.CarSteering` (held commands, the end judged at rest,
    corrections from the measured state) for the car with ``trailers`` trailers on flat
    plans; the state is (x, y, θ, φ, β_1 … β_N) and the steering error the largest of
    |φ| and every |β_i|."""

    def __init__(self, limits, period: float, trailers: int, trailer_length: float,
                 max_hitch_angle: float, tolerance=(1e-3, 1e-3), max_corrections: int = 6):
        super().__init__(limits, period, tolerance, max_corrections)
        self.trailers, self.trailer_length = trailers, trailer_length
        self.max_hitch_angle = max_hitch_angle

    def _make_plan(self, state):
        return plan_trailers(state[:4], state[4:], self.goal, self.trailers,
                             self.trailer_length, self.limits, self.max_hitch_angle, self.period)

    def errors(self, state) -> tuple[float, float, float]:
        position, heading, steering = super().errors(state)
        return position, heading, max([steering, *(abs(b) for b in state[4:])])
