"""How late a sampled state-feedback law's answers may come before the loop it closes is
lost: the delay margin in whole publish periods.

A controller answers the measurement of stamp k with u = K x_k; the simulator holds each
effort over a publish period h (zero-order hold), and an answer that comes d periods late
(:mod:`nh_sim.nodes.lateness`) acts d periods after its measurement. About an equilibrium
the loop is then

    x_{k+1} = A_h x_k + B_h K x_{k−d},   A_h = e^{A h},  B_h = ∫₀ʰ e^{A s} ds B,

with (A, B) the plant's linearisation (∂f/∂x, ∂f/∂u) and K the law's Jacobian. On the
stacked state (x_k, x_{k−1}, …, x_{k−d}) it is linear, and it is asymptotically stable iff
every eigenvalue of that companion matrix lies inside the unit circle. The delay margin is
the largest d that keeps it so, times h: answers later than that on average cannot hold
the equilibrium even near it (farther away, less). A law that is only marginally stable
without delay (kinetic shaping conserves E_c) has no margin.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import expm

MAX_PERIODS = 64  # the search stops here: a margin this long is reported as at least it
STABLE = 1.0 - 1e-9  # spectral radius below this: asymptotically stable
NEUTRAL = 1e-7  # eigenvalues this near 1 are neutral directions (see spectral_radius)


def jacobian(law, x, step: float = 1e-6) -> np.ndarray:
    """∂u/∂x of the feedback ``law`` (x -> u, a number or a vector) at ``x``, by central
    differences (rows: the inputs)."""
    x = np.asarray(x, dtype=float)
    columns = []
    for i in range(x.size):
        delta = np.zeros_like(x)
        delta[i] = step * max(1.0, abs(x[i]))
        columns.append((np.atleast_1d(law(x + delta)) - np.atleast_1d(law(x - delta)))
                       / (2 * delta[i]))
    return np.column_stack(columns)


def sampled(a, b, period: float) -> tuple[np.ndarray, np.ndarray]:
    """(A_h, B_h): the plant over one period of zero-order hold (one matrix exponential)."""
    n, m = b.shape
    block = np.zeros((n + m, n + m))
    block[:n, :n], block[:n, n:] = a, b
    flow = expm(block * period)
    return flow[:n, :n], flow[:n, n:]


def spectral_radius(a_h, b_h, gain, delay: int) -> float:
    """The largest |eigenvalue| of the loop with answers ``delay`` periods late, but for
    eigenvalues at 1: z = 1 is a root of det(z^{d+1} − z^d A_h − B_h K) for every d or for
    none (a neutral direction: a heading rate the law leaves alone), so it is no part of
    what lateness can lose. The delay line holds the answers u_{k−1} … u_{k−d} = K x_j of
    the inputs the law drives (not the states: n + m d rather than n (d + 1) entries, the
    same roots but for zeros; the bicycle's 46 periods of margin cost 0.05 s, not 3 s)."""
    n = a_h.shape[0]
    driven = np.flatnonzero(np.any(gain != 0.0, axis=1))
    b, k = b_h[:, driven], gain[driven, :]
    m = len(driven)
    loop = np.zeros((n + m * delay, n + m * delay))
    loop[:n, :n] = a_h
    if delay == 0:
        loop[:n, :n] += b @ k
    else:  # x_{k+1} = A_h x_k + B_h u_{k−d};  the line: (K x_k, u_{k−1}, …, u_{k−d+1})
        loop[:n, n + m * (delay - 1):] = b
        loop[n:n + m, :n] = k
        loop[n + m:, n:n + m * (delay - 1)] = np.eye(m * (delay - 1))
    eigenvalues = np.linalg.eigvals(loop)
    return float(np.max(np.abs(eigenvalues[np.abs(eigenvalues - 1.0) > NEUTRAL]),
                        initial=0.0))


def delay_margin(a, b, gain, period: float, max_periods: int = MAX_PERIODS) -> float | None:
    """The largest lateness (s, a whole number of ``period``) with which the loop of
    ``gain`` about the linearisation (``a``, ``b``) stays asymptotically stable; None if
    it is not even without lateness; ``max_periods`` × period if it holds that long (the
    search ends there). Stability is lost at the first delay that loses it: the search
    doubles, then bisects."""
    a_h, b_h = sampled(np.asarray(a, float), np.asarray(b, float), period)
    gain = np.atleast_2d(np.asarray(gain, dtype=float))

    def holds(delay: int) -> bool:
        return spectral_radius(a_h, b_h, gain, delay) < STABLE
    if not holds(0):
        return None
    good, bad = 0, 1
    while holds(bad):
        if bad == max_periods:
            return max_periods * period
        good, bad = bad, min(2 * bad, max_periods)
    while bad - good > 1:
        middle = (good + bad) // 2
        good, bad = (middle, bad) if holds(middle) else (good, middle)
    return good * period


def law_delay_margin(model, law, equilibrium, coordinates, period: float) -> float | None:
    """:func:`delay_margin` of the feedback ``law`` (x -> u) of ``model`` about its
    ``equilibrium`` (the state the law holds, inputs zero), on the ``coordinates`` (state
    indices) of the loop it closes: the others (positions, angles the law ignores) do not
    enter the rates there."""
    rows = list(coordinates)
    jx, ju = model.linearisation(equilibrium, [0.0] * len(model.input_names))
    a = np.asarray(jx, dtype=float)[np.ix_(rows, rows)]
    b = np.asarray(ju, dtype=float)[rows]
    return delay_margin(a, b, jacobian(law, equilibrium)[:, rows], period)
