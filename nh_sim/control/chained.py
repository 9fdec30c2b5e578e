"""Steering the kinematic car through its chained form by sinusoids (Murray & Sastry,
"Nonholonomic motion planning: steering using sinusoids", IEEE TAC 38(5), 1993, §III–IV).

The car (:mod:`nh_sim.models.car`: x' = v cos θ, y' = v sin θ, θ' = v tan φ / l, φ' = ω)
is the chained system

    x1' = u1,   x2' = u2,   x3' = x2 u1,   x4' = x3 u1

in the coordinates x1 = x, x2 = tan φ / (l cos³ θ), x3 = tan θ, x4 = y with the inputs
u1 = v cos θ and u2 = x2' = ω / (l cos³ θ cos² φ) + 3 v sin θ tan² φ / (l² cos⁴ θ)
(DESIGN.md §7; x3' = θ' / cos² θ = x2 u1, x4' = v sin θ = x3 u1). The map is a chart on
|θ| < π/2, |φ| < π/2; its inverse is θ = atan x3, φ = atan(l x2 cos³ θ),
v = u1 / cos θ, ω = (u2 − 3 v sin θ tan² φ / (l² cos⁴ θ)) l cos³ θ cos² φ. A manoeuvre is
planned in the goal's frame (the goal at the origin with zero heading and straight
steering, so the chart is centred on it): the planner is SE(2)-invariant.

Murray–Sastry's steps, each returning the coordinates the earlier ones fixed:

1. (x1, x2) to 0: the steering straightened at standstill (u1 = 0), then straight ahead
   or back (x2 = 0: the heading kept, x4 drifts by x3 Δx1);
2. u1 = a sin ωt, u2 = b cos ωt over one period 2π/ω: x1 and x2 return and
   Δx3 = π a b / ω² (x4 drifts);
3. u1 = a sin ωt, u2 = b cos 2ωt over one period: x1, x2, x3 return and
   Δx4 = π a² b / (4 ω³).

(The first bracket level moves x3, the second x4; the paper's Δ formulas, re-derived
in the tests.) Every step runs on the clock σ (:class:`Step`): the same path, starting
and ending at rest. With the excursion E = a/ω of x1 (it swings over [0, 2E]), step 2 needs
b/ω = Δx3/(πE), the amplitude of x2, and step 3 b/(2ω) = 2Δx4/(πE²): a longer
excursion steers less. The path of each step does not depend on its duration; the
steering rate and the speed scale as 1/duration. So :func:`plan_car` takes the shortest
excursions whose steering angle stays within the limit (and the heading within the
chart, |θ| ≤ ``CHART_HEADING``), but none shorter than the balanced one (E / l equal to
l b/ω, resp. l b/(2ω): E = l √(|Δx3|/π), E = l (2|Δx4|/(π l))^(1/3)), so that a small
change moves the car and its steering by small amounts; then it stretches each step's
time until the steering rate and the speed are within theirs (and to ``MIN_LINE_TIME``,
``MIN_BRACKET_TIME`` at least), or refuses the goal with the reason.
"""

from __future__ import annotations

import dataclasses
import enum
import math

import numpy as np

from nh_sim.control.steering import pose_from_frame, pose_in_frame, wrap

CHART_HEADING = 1.3  # rad: the plan keeps |θ| in the goal's frame below this (chart: π/2)
EXCURSION_GROWTH, EXCURSION_TRIES = 1.1, 80  # the excursions E tried: E_0 × 1.1^k
SAMPLES = 200  # points of a step at which the limits are checked
RATE_MARGIN = 1.02  # the durations leave 2 % to the steering-rate and speed limits
NEGLIGIBLE = 1e-12  # a coordinate change below this needs no step; an angle's rounding
MIN_LINE_TIME, MIN_BRACKET_TIME = 1.0, 2.0  # s: a straight step and a bracket step last at
#   least this: a small one steers slowly, and the jitter of the commands' lateness errs
#   by less (its error in a step of T s falls as T^-1.5)
KEPT_ERROR = 0.5  # of the tolerance: a heading or lateral error below it gets no bracket step
MIN_PERIODS = 10  # control periods a step lasts at least: inputs held over periods follow it
UNMOVED_WAIT = 2.0  # plan durations from a plan's start within which the car must be seen
#   to move before its end is judged (a command queue lagging by up to a plan's duration)


class PlanRefused(ValueError):
    """A goal the planner cannot reach within the limits; the message says why."""


# --- the chained form ----------------------------------------------------------

def to_chained(state, wheelbase: float) -> np.ndarray:
    """(x1, x2, x3, x4) of the car's (x, y, θ, φ)."""
    x, y, theta, phi = state[:4]
    return np.array([x, math.tan(phi) / (wheelbase * math.cos(theta) ** 3), math.tan(theta), y])


def from_chained(z, wheelbase: float) -> np.ndarray:
    """(x, y, θ, φ) of the chained coordinates (θ, φ in (−π/2, π/2)); z may be (4, N)."""
    theta = np.arctan(z[2])
    return np.array([z[0], z[3], theta, np.arctan(wheelbase * z[1] * np.cos(theta) ** 3)])


def chained_inputs(state, speed: float, steering_rate: float, wheelbase: float):
    """(u1, u2) of the car's (v, ω) at (x, y, θ, φ)."""
    theta, phi, l = state[2], state[3], wheelbase
    c, tangent = math.cos(theta), math.tan(phi)
    return (speed * c, steering_rate / (l * c**3 * math.cos(phi) ** 2)
            + 3 * speed * math.sin(theta) * tangent**2 / (l * l * c**4))


def car_inputs(state, u1, u2, wheelbase: float):
    """(v, ω) of the chained inputs (u1, u2) at the car's (x, y, θ, φ) (or of arrays)."""
    theta, phi, l = state[2], state[3], wheelbase
    c, tangent = np.cos(theta), np.tan(phi)
    speed = u1 / c
    return speed, (u2 - 3 * speed * np.sin(theta) * tangent**2 / (l * l * c**4)) \
        * l * c**3 * np.cos(phi) ** 2


def chained_rates(z, u1: float, u2: float):
    return (u1, u2, z[1] * u1, z[2] * u1)


# --- steps -----------------------------------------------------------------------

@dataclasses.dataclass(frozen=True)
class Step:
    """One step of duration T: a line (u1, u2 constant: ``a``, ``b``; ``level`` 0) or one
    period of u1 = a sin ωt, u2 = b cos(level ωt), ω = 2π/T, both run on the clock
    t = σ(s) = s − T sin(2πs/T) / (2π) of the time s since the step's start: the same path
    (σ(0) = 0, σ(T) = T) with the inputs σ'(s) = 1 − cos(2πs/T) times the paper's, so that
    each step starts and ends at rest (speed and steering rate 0: a command held on past
    the step's end, as a free-running simulator holds it for the planner's latency, moves
    the car and its steering by second-order amounts only)."""

    duration: float
    a: float
    b: float
    level: int = 0

    def clock(self, s):
        """(σ(s), σ'(s)) at the time(s) s since the step's start."""
        angle = 2 * math.pi * np.asarray(s, dtype=float) / self.duration
        return angle * self.duration / (2 * math.pi) - self.duration * np.sin(angle) / (
            2 * math.pi), 1 - np.cos(angle)

    def inputs(self, s):
        """(u1, u2) at the time s since the step's start (or at an array of times)."""
        t, rate = self.clock(s)
        if self.level == 0:
            return self.a * rate, self.b * rate
        omega = 2 * math.pi / self.duration
        return rate * self.a * np.sin(omega * t), rate * self.b * np.cos(self.level * omega * t)

    def stretched(self, factor: float) -> 'Step':
        """The same path in ``factor`` × the time: every input over ``factor``."""
        return Step(self.duration * factor, self.a / factor, self.b / factor, self.level)

    def chained(self, z0, s):
        """The chained state at the time(s) s since the step's start from z0, in closed
        form: x1 and x2 integrate the inputs, x3 = x3(0) + ∫ x2 u1, x4 = x4(0) + ∫ x3 u1
        (their integrals written out; test/test_chained.py integrates them numerically)."""
        x1, x2, x3, x4 = (float(v) for v in z0)
        a, b, s = self.a, self.b, self.clock(s)[0]  # the closed forms in the clock's time
        if self.level == 0:
            return np.array([x1 + a * s, x2 + b * s, x3 + a * (x2 * s + b * s**2 / 2),
                             x4 + a * (x3 * s + a * (x2 * s**2 / 2 + b * s**3 / 6))])
        w = 2 * math.pi / self.duration
        k = self.level
        rise = 1 - np.cos(w * s)  # ∫ u1 = (a/ω) rise
        if k == 1:  # ∫ sin² ωs, then ∫ of it times sin ωs
            inner = s / 2 - np.sin(2 * w * s) / (4 * w)
            outer = ((np.sin(w * s) - w * s * np.cos(w * s)) / (2 * w**2)
                     - (np.sin(w * s) - np.sin(3 * w * s) / 3) / (8 * w**2))
        else:  # ∫ sin 2ωs sin ωs, then ∫ of it times sin ωs
            inner = (np.sin(w * s) - np.sin(3 * w * s) / 3) / (2 * w)
            outer = (s / 2 - np.sin(2 * w * s) / (4 * w)
                     - (np.sin(2 * w * s) / (2 * w) - np.sin(4 * w * s) / (4 * w)) / 6) / (2 * w)
        return np.array([x1 + a * rise / w, x2 + b * np.sin(k * w * s) / (k * w),
                         x3 + x2 * a * rise / w + a * b * inner / (k * w),
                         x4 + x3 * a * rise / w + x2 * a * a * (rise / w - np.sin(w * s) ** 2
                                                                 / (2 * w)) / w
                         + a * a * b * outer / (k * w)])


def steer(z0, duration: float = 1.0) -> Step:
    """Step 1, first half: x2 to 0 at standstill (the steering straightened)."""
    return Step(duration, 0.0, -z0[1] / duration)


def drive_straight(z0, duration: float = 1.0) -> Step:
    """Step 1, second half: x1 to 0 with x2 = 0 (the heading kept, x4 drifts by x3 Δx1)."""
    return Step(duration, -z0[0] / duration, 0.0)


def first_bracket(change: float, excursion: float, duration: float = 1.0) -> Step:
    """Step 2: Δx3 = π a b / ω² with a = E ω."""
    omega = 2 * math.pi / duration
    return Step(duration, excursion * omega, change * omega / (math.pi * excursion), 1)


def second_bracket(change: float, excursion: float, duration: float = 1.0) -> Step:
    """Step 3: Δx4 = π a² b / (4 ω³) with a = E ω."""
    omega = 2 * math.pi / duration
    return Step(duration, excursion * omega, 4 * change * omega / (math.pi * excursion**2), 2)


# --- plans -------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True)
class Limits:
    """The car's geometry and limits the plan keeps."""

    wheelbase: float
    max_steering_angle: float
    max_steering_rate: float
    max_speed: float


class CarPlan:
    """Steps in the goal's frame from a start; evaluated in the outer (odometry) frame."""

    def __init__(self, goal, start_chained, steps, wheelbase: float) -> None:
        self.goal = tuple(float(v) for v in goal)
        self.wheelbase = wheelbase
        self.steps = tuple(steps)
        self.step_starts, z = [], np.asarray(start_chained, dtype=float)
        for step in self.steps:
            self.step_starts.append(z)
            z = step.chained(z, step.duration)
        self.end_chained = z
        self.starts = np.concatenate([[0.0], np.cumsum([s.duration for s in self.steps])])

    @property
    def duration(self) -> float:
        return float(self.starts[-1])

    def _locate(self, t: float):
        i = int(np.clip(np.searchsorted(self.starts, t, side='right') - 1, 0,
                        max(len(self.steps) - 1, 0)))
        return i, min(max(t - self.starts[i], 0.0), self.steps[i].duration)

    def chained(self, t: float) -> np.ndarray:
        if not self.steps:
            return self.end_chained
        i, s = self._locate(t)
        return self.steps[i].chained(self.step_starts[i], s)

    def relative_state(self, t: float) -> np.ndarray:
        """(x, y, θ, φ) in the goal's frame at t."""
        return from_chained(self.chained(t), self.wheelbase)

    def state(self, t: float) -> np.ndarray:
        """(x, y, θ, φ) in the outer frame at t."""
        relative = self.relative_state(t)
        return np.array([*pose_from_frame(self.goal, relative[:3]), relative[3]])

    def inputs(self, t: float) -> tuple[float, float]:
        """The car's (v, ω) at t (0 after the end)."""
        if not self.steps or t >= self.duration:
            return 0.0, 0.0
        i, s = self._locate(t)
        return car_inputs(self.relative_state(t), *self.steps[i].inputs(s), self.wheelbase)

    def samples(self, per_step: int = SAMPLES):
        """(times, states (x, y, θ, φ) in the goal's frame, inputs (v, ω))."""
        times = np.concatenate([start + np.linspace(0.0, step.duration, per_step)
                                for start, step in zip(self.starts, self.steps)]) \
            if self.steps else np.zeros(1)
        states = np.array([self.relative_state(t) for t in times])
        inputs = np.array([self.inputs(t) if t < self.duration else (0.0, 0.0) for t in times])
        return times, states, inputs

    def length(self) -> float:
        """The rear axle's path length (m)."""
        times, _, inputs = self.samples(2000)
        return float(np.trapezoid(np.abs(inputs[:, 0]), times))


def _peaks(step: Step, z0, wheelbase: float):
    """(peak |φ|, peak |θ|, peak |ω|, peak |v|) along ``step`` from z0."""
    times = np.linspace(0.0, step.duration, SAMPLES)
    states = from_chained(step.chained(z0, times), wheelbase)
    speed, rate = car_inputs(states, *step.inputs(times), wheelbase)
    peaks = [np.max(np.abs(values)) for values in (states[3], states[2], rate, speed)]
    return np.array(peaks), step.chained(z0, step.duration)


def _within(step: Step, z0, limits: Limits):
    """The step stretched into the rate and speed limits and its end, or None when its
    steering angle or heading leaves the limits."""
    peaks, end = _peaks(step, z0, limits.wheelbase)
    if peaks[0] > limits.max_steering_angle + NEGLIGIBLE or peaks[1] > CHART_HEADING:
        return None
    factor = RATE_MARGIN * max(peaks[2] / limits.max_steering_rate,
                               peaks[3] / limits.max_speed, 1e-3) / step.duration
    return step.stretched(factor), end


def _bracket_step(design, change: float, z0, limits: Limits, what: str, shortest: float):
    """The first excursion E_0 × 1.1^k from ``shortest`` = E_0 whose step stays within the
    limits."""
    for k in range(EXCURSION_TRIES):
        excursion = shortest * EXCURSION_GROWTH**k
        found = _within(design(change, excursion), z0, limits)
        if found is not None:
            return found
    raise PlanRefused(f'no excursion up to {excursion:.3g} m changes {what} by '
                      f'{change:.4g} within max_steering_angle {limits.max_steering_angle} '
                      f'and |heading| < {CHART_HEADING} rad from the goal')


def plan_car(start, goal, limits: Limits, period: float | None = None,
             within=(NEGLIGIBLE, NEGLIGIBLE)) -> CarPlan:
    """Murray–Sastry steering of the car from ``start`` (x, y, θ, φ) to the pose ``goal``
    (x, y, θ) with the steering straight, within ``limits``; :class:`PlanRefused` says why
    a goal cannot be reached. With a control ``period`` (s) every step lasts a whole
    number of periods, at least ``MIN_PERIODS`` and ``MIN_LINE_TIME`` (a bracket step
    ``MIN_BRACKET_TIME``; stretched: slower, the same path), so that inputs held over each
    period from its midpoint follow the plan to second order. A tan(heading) and a lateral
    offset (m) already ``within`` (the pair) need no bracket step (a correction then only
    straightens the steering and drives straight: first-order steps, whose errors are as
    small as the change)."""
    relative = pose_in_frame(goal, start[:3])
    relative[2] = wrap(relative[2])
    if not abs(relative[2]) < CHART_HEADING:
        raise PlanRefused(f'the start heading is {relative[2]:.3f} rad from the goal\'s: '
                          f'the chained chart needs less than {CHART_HEADING} rad')
    if not abs(start[3]) <= limits.max_steering_angle:
        raise PlanRefused(f'the start steering angle {start[3]:.4g} is past the limit')
    z = to_chained([*relative, start[3]], limits.wheelbase)
    steps = []
    for design, index in ((steer, 1), (drive_straight, 0)):  # step 1: (x1, x2) to 0
        if abs(z[index]) > NEGLIGIBLE:
            step, z = _within(design(z), z, limits)  # within: |φ| falls, θ is kept
            steps.append(step)
    # the excursions begin where |x2| ≤ tan φ_max / l would first hold (x2's amplitudes
    # above), a little short of it, or where the excursion in wheelbases equals the
    # amplitude of l x2 (about the steering angle's, rad), if that is longer: a small
    # change then moves the car and its steering by small amounts (the square root of
    # Δx3, the cube root of Δx4), and so do the errors of the commands taken late, so that
    # the corrections converge
    l = limits.wheelbase
    max_x2 = math.tan(limits.max_steering_angle) / l
    for design, index, what, shortest, balanced in (
            (first_bracket, 2, 'tan(heading)', lambda d: abs(d) / (math.pi * max_x2),
             lambda d: l * math.sqrt(abs(d) / math.pi)),
            (second_bracket, 3, 'the lateral offset',
             lambda d: math.sqrt(2 * abs(d) / (math.pi * max_x2)),
             lambda d: l * (2 * abs(d) / (math.pi * l)) ** (1 / 3))):
        if abs(z[index]) > max(within[index - 2], NEGLIGIBLE):
            step, z = _bracket_step(design, -z[index], z, limits, what,
                                    max(0.8 * shortest(z[index]), balanced(z[index])))
            steps.append(step)
    if period is not None:
        shortest = lambda step: max(step.duration / period, MIN_PERIODS,  # noqa: E731
                                    (MIN_BRACKET_TIME if step.level else MIN_LINE_TIME) / period)
        steps = [step.stretched(math.ceil(shortest(step) - 1e-9) * period / step.duration)
                 for step in steps]
    return CarPlan(goal, to_chained([*relative, start[3]], limits.wheelbase), steps,
                   limits.wheelbase)


class Status(enum.Enum):
    IDLE = 'idle'
    MOVING = 'moving'
    ARRIVED = 'arrived'
    FAILED = 'failed'


class CarSteering:
    """Drives the car to a goal on measured states, one held command a control period: the
    plan's inputs at the period's midpoint (open loop within a plan: commands that come
    late by about the same time, as to a free-running simulator, follow the same path
    later, its steps starting and ending at rest). After a plan's end it holds (0, 0)
    until the car, seen to move since the plan was made, is at rest: two measurements in a
    row equal. Commands are taken in the order they were sent, so a car at rest after
    moving has taken every command of the plan, however late, while a car not yet moved
    may still be standing on the (0, 0) held before the plan (a simulator whose command
    queue lags by more than a plan: judged there, it got a second correction on top of the
    first, and arrival was reported with the plan's commands still to come); a car not
    seen to move within ``UNMOVED_WAIT`` plan durations of the plan's start (its commands
    lost) is judged where it stands. Then, within ``tolerance`` (position m, heading and
    steering rad) it has arrived, else a correction is planned from the measured state (at most
    ``max_corrections``; each one is smaller: its excursions scale with the error, the held
    inputs' error is second order in the period, and errors within ``KEPT_ERROR`` of the
    tolerance get no bracket step)."""

    def __init__(self, limits: Limits, period: float, tolerance=(1e-3, 1e-3),
                 max_corrections: int = 6) -> None:
        self.limits, self.period = limits, period
        self.tolerance, self.max_corrections = tuple(tolerance), max_corrections
        self.status, self.reason, self.goal, self.plan = Status.IDLE, '', None, None
        self.corrections = self.plans_made = 0

    def set_goal(self, goal, time: float, state) -> None:
        """Plan from the measured ``state`` (x, y, θ, φ) at ``time``; PlanRefused says why not."""
        self.goal, self.corrections = tuple(float(v) for v in goal), 0
        self._plan(time, state)

    def _make_plan(self, state):
        """The plan from the measured ``state`` to the goal (PlanRefused: why not)."""
        return plan_car(state, self.goal, self.limits, self.period,
                        (KEPT_ERROR * self.tolerance[1], KEPT_ERROR * self.tolerance[0]))

    def _plan(self, time: float, state) -> None:
        try:
            self.plan = self._make_plan(state)
        except PlanRefused as refusal:
            self.status, self.reason, self.plan = Status.FAILED, str(refusal), None
            raise
        self.start, self.status, self.reason = time, Status.MOVING, ''
        self.plans_made += 1
        self.ended_at = None  # the state measured first after the plan's end
        self.planned_from = tuple(float(v) for v in state)
        self.moved = self.plan.duration <= 0  # the car seen to move since the plan was made

    def errors(self, state) -> tuple[float, float, float]:
        """(position m, heading rad, steering rad) of ``state`` from the goal."""
        return (math.hypot(state[0] - self.goal[0], state[1] - self.goal[1]),
                abs(wrap(state[2] - self.goal[2])), abs(state[3]))

    def command(self, time: float, state) -> tuple[float, float]:
        """(v, ω) to hold over [time, time + period) from the state measured at ``time``."""
        if self.status is not Status.MOVING:
            return 0.0, 0.0
        state = tuple(float(v) for v in state)
        self.moved = self.moved or state != self.planned_from
        if self.ended_at is None and time - self.start >= self.plan.duration - 1e-9 * self.period:
            self.ended_at = ()  # the plan over: (0, 0) until the car is at rest
        if self.ended_at is not None:
            if not (self.moved or time - self.start >= UNMOVED_WAIT * self.plan.duration):
                return 0.0, 0.0  # the plan's commands not taken yet
            if state != self.ended_at:  # not yet at rest
                self.ended_at = state
                return 0.0, 0.0
            position, heading, steering = self.errors(state)
            if position <= self.tolerance[0] and max(heading, steering) <= self.tolerance[1]:
                self.status = Status.ARRIVED
                return 0.0, 0.0
            if self.corrections >= self.max_corrections:
                self.status, self.reason = Status.FAILED, (
                    f'{self.corrections} corrections left ({position:.3g} m, {heading:.3g} rad, '
                    f'steering {steering:.3g} rad)')
                return 0.0, 0.0
            self.corrections += 1
            try:
                self._plan(time, state)
            except PlanRefused:
                return 0.0, 0.0
        return self.plan.inputs(time - self.start + 0.5 * self.period)
