"""Integrators for x' = f(t, x, u) with the input u held over the step: fixed-step RK4
and the error-controlled Dormand–Prince 5(4) pair."""

from __future__ import annotations

import math
from typing import Callable

import numpy as np

from nh_sim.compiled import compilable

VectorField = Callable[[float, np.ndarray, np.ndarray], np.ndarray]


def rk4_step(f: VectorField, t: float, x: np.ndarray, u: np.ndarray, dt: float) -> np.ndarray:
    """One classical Runge–Kutta step from time t (global error O(dt⁴)), u constant."""
    half = 0.5 * dt
    k1 = f(t, x, u)
    k2 = f(t + half, x + half * k1, u)
    k3 = f(t + half, x + half * k2, u)
    k4 = f(t + dt, x + dt * k3, u)
    return x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


def fixed_steps(step, project=None):
    """advance(k, dt, x, u, n) -> (state, done): up to n steps of ``step`` (step(t, x, u)
    on tuples, a generated fused RK4 step) from mode time k·dt, u held, as n calls of
    it would take them, each new state then projected by ``project`` (the model's
    constrain, where it is one: :meth:`~nh_sim.models.base.Model.projection`); it stops
    before the first step that ends non-finite (done < n: the caller takes that step
    itself, for the fault it reports). Compiled with the step
    (:func:`nh_sim.compiled.compiled`): a publish period is then one call."""
    def advance(k, dt, x, u, n):
        for i in range(n):
            new = step((k + i) * dt, x, u)
            if not math.isfinite(sum(new)):
                return x, i
            x = new if project is None else project(new)
        return x, n
    return compilable(advance)


def rk4_step_floats(f, t: float, x: list, u, dt: float) -> list:
    """:func:`rk4_step` on plain Python floats: f returns a sequence of floats.

    The single-vehicle hot path: on 4–10 state variables, list arithmetic costs
    less than numpy's per-call overhead (bench/stepping.py measures it)."""
    half = 0.5 * dt
    k1 = f(t, x, u)
    k2 = f(t + half, [a + half * b for a, b in zip(x, k1)], u)
    k3 = f(t + half, [a + half * b for a, b in zip(x, k2)], u)
    k4 = f(t + dt, [a + dt * b for a, b in zip(x, k3)], u)
    sixth = dt / 6.0
    return [a + sixth * (b + 2.0 * (c + d) + e) for a, b, c, d, e in zip(x, k1, k2, k3, k4)]



# --- the embedded Dormand–Prince 5(4) pair with step-size control ---------------------
#
# Dormand & Prince (1980); Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.4–II.5. The
# step advances with the fifth-order solution (local extrapolation); the difference to
# the embedded fourth-order one estimates the local error. The last stage is the rate at
# the new state (FSAL: first same as last), so an accepted step costs six evaluations.

DOPRI5_C = (0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0)
DOPRI5_A = (
    (),
    (1 / 5,),
    (3 / 40, 9 / 40),
    (44 / 45, -56 / 15, 32 / 9),
    (19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729),
    (9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656),
    (35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84),
)
DOPRI5_B = DOPRI5_A[6] + (0.0,)  # the fifth-order weights: row 7 of A (FSAL)
# b − b̂: the fifth- minus the embedded fourth-order weights
DOPRI5_E = (71 / 57600, 0.0, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525, -1 / 40)
DOPRI5_ERROR_ORDER = 4  # the order of the embedded solution: h ∝ err^(-1/(4+1))

# the controller (HNW II.4 (4.12)–(4.13)): h_new = h · min(MAX, max(MIN, SAFETY · err^(-1/5)))
SAFETY, MIN_FACTOR, MAX_FACTOR = 0.9, 0.2, 10.0
MIN_STEP = 1e-12  # s per s of interval: a smaller step is a fault
LANDING_SLACK = 1e-3  # a proposal this much shorter than the rest of an interval takes it
DEFAULT_TOLERANCE = (1e-12, 1e-12)  # (relative, absolute): bench/accuracy.py chose it
MAX_STEPS = 2_000  # per interval: more is a fault (a publish period would stall the node)


def tolerance_problem(tolerance) -> str | None:
    """Why ``tolerance`` is not a (relative, absolute) pair of the controller, or None."""
    if len(tolerance) != 2:
        return f'needs two numbers [relative, absolute], got {list(tolerance)}'
    rtol, atol = tolerance
    if not (1e-14 <= rtol <= 0.1 and 0.0 < atol <= 1.0):
        return (f'relative tolerance must be in [1e-14, 0.1] and absolute in (0, 1], '
                f'got {list(tolerance)}')
    return None


def error_norm(x, new, error, rtol, atol) -> float:
    """The root mean square of error_i / (atol + rtol · max(|x_i|, |new_i|)) (HNW (4.11))."""
    total = 0.0
    for a, b, e in zip(x, new, error):
        scaled = e / (atol + rtol * max(abs(a), abs(b)))
        total += scaled * scaled
    return math.sqrt(total / len(error))


def dopri5_pair_floats(f, rtol: float, atol: float):
    """pair(t, x, u, h, k1) -> (new, k7, err): one Dormand–Prince 5(4) step of h on float
    lists from the rate k1 = f(t, x, u), its last stage k7 = f(t + h, new, u) and the
    scaled error norm (:func:`error_norm`): the generic form of the generated fused pair,
    for models written by hand. The stages are written out, as in :func:`rk4_step_floats`
    (per-element loops over the tableau cost more than the arithmetic)."""
    c, a, e = DOPRI5_C, DOPRI5_A, DOPRI5_E
    (a21,), (a31, a32), (a41, a42, a43), (a51, a52, a53, a54) = a[1:5]
    (a61, a62, a63, a64, a65), (b1, _, b3, b4, b5, b6) = a[5:7]
    e1, _, e3, e4, e5, e6, e7 = e

    def pair(t, x, u, h, k1):
        k2 = f(t + c[1] * h, [p + h * a21 * q for p, q in zip(x, k1)], u)
        k3 = f(t + c[2] * h, [p + h * (a31 * q + a32 * r) for p, q, r in zip(x, k1, k2)], u)
        k4 = f(t + c[3] * h, [p + h * (a41 * q + a42 * r + a43 * s)
                              for p, q, r, s in zip(x, k1, k2, k3)], u)
        k5 = f(t + c[4] * h, [p + h * (a51 * q + a52 * r + a53 * s + a54 * v)
                              for p, q, r, s, v in zip(x, k1, k2, k3, k4)], u)
        k6 = f(t + h, [p + h * (a61 * q + a62 * r + a63 * s + a64 * v + a65 * w)
                       for p, q, r, s, v, w in zip(x, k1, k2, k3, k4, k5)], u)
        new = [p + h * (b1 * q + b3 * s + b4 * v + b5 * w + b6 * z)
               for p, q, s, v, w, z in zip(x, k1, k3, k4, k5, k6)]
        k7 = f(t + h, new, u)
        error = [h * (e1 * q + e3 * s + e4 * v + e5 * w + e6 * z + e7 * y)
                 for q, s, v, w, z, y in zip(k1, k3, k4, k5, k6, k7)]
        return new, k7, error_norm(x, new, error, rtol, atol)

    return pair


# --- the Dormand–Prince 8(5,3) pair (DOP853) ------------------------------------------
#
# HNW I §II.5 and Hairer's DOP853: twelve stages of order 8, the rate at the new state
# for the next step (FSAL), and an error estimate mixing embedded solutions of orders 5
# and 3. The tableau is scipy's (scipy.integrate.DOP853's public class attributes), not
# copied here. At tight tolerances it needs some 3.5 times fewer evaluations than the
# 5(4) pair for the same error (bench/accuracy.py: the rattleback), which pays where an
# evaluation costs more than the stage arithmetic of a generic (not generated) step.

DOP853_ERROR_ORDER = 7  # h ∝ err^(-1/(7+1)), as scipy's and Hairer's controllers


def dop853_tableau() -> tuple[tuple, tuple, tuple, tuple]:
    """(c, a, e5, e3) of scipy's DOP853 as float tuples, in the form of DOPRI5_C and
    DOPRI5_A: c ends with the new state's 1.0, row i of a holds stage i+1's weights and
    its last row the eighth-order weights b (the rate at the new state is the thirteenth
    stage, FSAL); e5, e3 weigh the thirteen rates for the two error estimates (what the
    generated fused pair is written from, nh_sim.mechanics.generate)."""
    from scipy.integrate import DOP853
    stages = DOP853.n_stages
    rows = tuple(tuple(float(w) for w in DOP853.A[i, :i]) for i in range(stages))
    return (tuple(float(v) for v in DOP853.C) + (1.0,),
            rows + (tuple(float(w) for w in DOP853.B),),
            tuple(float(w) for w in DOP853.E5), tuple(float(w) for w in DOP853.E3))


def dop853_pair_floats(f, rtol: float, atol: float):
    """pair(t, x, u, h, k1) -> (new, k13, err): one DOP853 step of h on float lists from
    k1 = f(t, x, u), the rate k13 = f(t + h, new, u) at the new state and the error norm
    |h| ‖e5‖² / √((‖e5‖² + 0.01 ‖e3‖²) n) of the scaled order-5 and order-3 estimates
    (Hairer's DOP853; scipy's ``DOP853._estimate_error_norm``), scale
    atol + rtol · max(|x_i|, |new_i|)."""
    from scipy.integrate import DOP853
    a, b, c = DOP853.A, DOP853.B, DOP853.C
    e3, e5 = DOP853.E3, DOP853.E5
    stages = DOP853.n_stages

    def pair(t, x, u, h, k1):
        start = np.asarray(x, dtype=float)
        rates = np.empty((stages + 1, start.size))
        rates[0] = k1
        for stage in range(1, stages):
            rates[stage] = f(t + c[stage] * h,
                             (start + h * (a[stage, :stage] @ rates[:stage])).tolist(), u)
        new = (start + h * (b @ rates[:stages])).tolist()
        rates[stages] = f(t + h, new, u)
        scale = atol + rtol * np.maximum(np.abs(start), np.abs(new))
        high = float(np.sum((e5 @ rates / scale) ** 2))
        low = float(np.sum((e3 @ rates / scale) ** 2))
        norm = 0.0 if high == 0.0 and low == 0.0 else \
            abs(h) * high / math.sqrt((high + 0.01 * low) * start.size)
        return new, rates[stages].tolist(), norm

    return pair


ERROR_ORDERS = {'dopri5': DOPRI5_ERROR_ORDER, 'dop853': DOP853_ERROR_ORDER}
PAIRS = {'dopri5': dopri5_pair_floats, 'dop853': dop853_pair_floats}  # the generic ones


def initial_step(f, t, x, u, k1, rtol, atol, order=DOPRI5_ERROR_ORDER) -> float:
    """A first step from the sizes of x, x' and x'' (HNW II.4, 'starting step size')."""
    scale = [atol + rtol * abs(v) for v in x]
    size = math.sqrt(sum((v / s)**2 for v, s in zip(x, scale)) / len(x))
    rate = math.sqrt(sum((v / s)**2 for v, s in zip(k1, scale)) / len(x))
    h0 = 1e-6 if size < 1e-5 or rate < 1e-5 else 0.01 * size / rate
    k2 = f(t + h0, tuple(v + h0 * r for v, r in zip(x, k1)), u)
    curvature = math.sqrt(sum(((b - a) / s)**2 for a, b, s in zip(k1, k2, scale))
                          / len(x)) / h0
    largest = max(rate, curvature)
    h1 = max(1e-6, h0 * 1e-3) if largest <= 1e-15 else (0.01 / largest)**(1 / (order + 1))
    return min(100 * h0, h1)


class ErrorControl:
    """Integrates x' = f(t, x, u) with ``pair`` (an embedded pair on float lists: the
    generated fused one, or :func:`dopri5_pair_floats`) under the error tolerance
    (rtol, atol), landing exactly on the end of every interval it is asked to cover (a
    publish instant, where the held input u may change): the rest of an interval is split
    into equal steps no longer than the proposed one, and a step shortened so is not
    taken as the next proposal, which carries over from interval to interval.
    Everything is a function of the states and inputs only, so runs repeat bitwise.
    ``cover`` is the loop over the steps, :func:`controlled_steps` of ``pair`` (given:
    compiled with a compiled pair, :class:`nh_sim.simulation.Simulation`)."""

    def __init__(self, field, pair, rtol: float, atol: float,
                 order: int = DOPRI5_ERROR_ORDER, cover=None, projection=None) -> None:
        self._field, self._pair = field, pair
        self.rtol, self.atol = rtol, atol
        self.order = order  # of the pair's error estimate: h ∝ err^(-1/(order+1))
        self._cover = cover if cover is not None else controlled_steps(pair, order,
                                                                       projection)
        self.restart()

    def restart(self) -> None:
        """Forget the step size and the stored rate (after a reset or a model change)."""
        self._h = None
        self._last = (None, None, None)  # (state, input, its rate): FSAL across intervals
        self.accepted = self.rejected = 0

    def carry_on(self, other: 'ErrorControl') -> None:
        """Go on from where ``other`` stands (its step size and stored rate): the same
        control of the same steps, compiled and interpreted (nh_sim.simulation)."""
        self._h, self._last = other._h, other._last

    def advance(self, t: float, x: tuple, u: tuple, duration: float,
                after_step=None) -> tuple:
        """The state at t + duration; ``after_step(t, x)`` (the model's ``constrain``)
        may change each accepted state (a rate is reused only if it returns x itself).
        Without ``after_step`` the whole interval is one call of the loop (compiled with
        the pair: :func:`controlled_steps`)."""
        state, held, rate = self._last
        k1 = rate if state is x and held == u else self._field(t, x, u)
        if self._h is None:
            self._h = initial_step(self._field, t, x, u, k1, self.rtol, self.atol,
                                   self.order)
        h, done, tries = self._h, 0.0, 0
        while True:
            x, k1, h, done, tries, accepted, rejected, outcome, step, err = self._cover(
                t, x, u, duration, h, k1, done, tries, after_step is not None)
            self.accepted += accepted
            self.rejected += rejected
            if outcome == TOO_MANY_STEPS:
                raise ArithmeticError(f'the tolerance takes more than {MAX_STEPS} steps in '
                                      f'{duration:g} s (step {step:.1e} s)')
            if outcome == UNDERFLOW:
                raise ArithmeticError(f'the step size {step:.1e} s underflows at the '
                                      f'error norm {err:.3g}')
            if after_step is not None:
                kept = after_step(t + done, x)
                if kept is not x:
                    k1, x = self._field(t + done, kept, u), kept
            if outcome == LANDED:
                self._h = h
                self._last = (x, tuple(u), k1)
                return x


LANDED, STEPPED, TOO_MANY_STEPS, UNDERFLOW = range(4)  # how a call of cover ends


def controlled_steps(pair, order: int, projection=None):
    """cover(t, x, u, duration, h, k1, done, tries, one) -> (x, k1, h, done, tries,
    accepted, rejected, outcome, step, err): the steps of :class:`ErrorControl` over the
    interval [t, t + duration], from ``done`` into it with the proposal h and the rate
    k1 at x, to its end (outcome LANDED) or, if ``one``, to the end of the next accepted
    step (STEPPED: the caller's ``after_step`` acts there); TOO_MANY_STEPS or UNDERFLOW
    at a fault (the last step and error norm tell it). ``projection`` = (project(x),
    rates(x, u)), if given, projects each accepted state (the model's constrain, where it
    is one: :meth:`~nh_sim.models.base.Model.projection`) and takes the rate there, as
    :meth:`ErrorControl.advance`'s ``after_step`` would. Plain floats and tuples, so
    numba compiles it with a compiled ``pair`` and projection (:mod:`nh_sim.compiled`):
    an interval is then one call of machine code."""
    project, rates = projection if projection is not None else (None, None)
    exponent = -1.0 / (order + 1)

    def cover(t, x, u, duration, h, k1, done, tries, one):
        after_rejection, accepted, rejected = False, 0, 0
        while True:
            remaining = duration - done
            count = math.ceil(remaining * (1.0 - LANDING_SLACK) / h)  # steps of h still needed
            landing = count <= 1
            step = remaining if landing else remaining / count  # equal steps to the end
            new, k7, err = pair(t + done, x, u, step, k1)
            tries += 1
            if tries > MAX_STEPS:
                return x, k1, h, done, tries, accepted, rejected, TOO_MANY_STEPS, step, err
            if not err <= 1.0:  # rejected (a NaN too: shrink; if that fails, a fault)
                if step <= MIN_STEP * max(1.0, duration):
                    return x, k1, h, done, tries, accepted, rejected, UNDERFLOW, step, err
                h = step * (max(MIN_FACTOR, SAFETY * err**exponent) if math.isfinite(err)
                            else MIN_FACTOR)
                rejected += 1
                after_rejection = True
                continue
            accepted += 1
            growth = 1.0 if after_rejection else MAX_FACTOR  # no growth right after a rejection
            factor = growth if err == 0.0 else min(growth, SAFETY * err**exponent)
            after_rejection = False
            # a step shortened to land keeps the proposal unless its error asks for less
            h = step * factor if factor < 1.0 else max(h, step * factor)
            done = duration if landing else done + step
            if project is None:
                x, k1 = new, k7
            else:
                x = project(new)
                k1 = rates(x, u)
            if landing or one:
                return (x, k1, h, done, tries, accepted, rejected,
                        LANDED if landing else STEPPED, step, err)

    return compilable(cover)
