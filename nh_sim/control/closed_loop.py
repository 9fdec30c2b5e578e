"""Sampled-data closed loops without ROS: a law (or a steering) acting every ``period`` on a
Simulation; a controller's own answers predicted over its model (effort plans).

What the stabiliser node does over topics, minus the transport: the effort is
computed from the state at the sampling instant by :func:`feedback` (the node's
own function), saturated, and held. Used by the gallery and the benchmarks.
"""

from __future__ import annotations

import math

import numpy as np

from nh_sim.control.energy_shaping import saturate
from nh_sim.simulation import Simulation


def feedback(law, state, max_effort: float) -> tuple[float | np.ndarray, str | None]:
    """(the saturated effort of ``law`` at ``state``, None), or (0, why the law must not act).

    The effort is a float, or an array (one value per input) where the law gives one;
    every value is saturated at ``max_effort``.

    It must not act outside the law's domain (``law.problem``) or where the law's value
    is not a finite number (an overflow from a huge measurement): that is checked
    before saturating, which would turn an infinite value into a full push.
    """
    reason = law.problem(state)
    if reason is not None:
        return 0.0, reason
    try:
        with np.errstate(all='ignore'):
            value = law(state)
            effort = float(value) if np.ndim(value) == 0 else np.array(value, dtype=float)
    except (ArithmeticError, np.linalg.LinAlgError) as error:
        return 0.0, f'the law failed at this state ({type(error).__name__}: {error})'
    if not np.all(np.isfinite(effort)):
        return 0.0, f'the law gave a non-finite effort ({effort}) at this state'
    if isinstance(effort, float):
        return saturate(effort, max_effort), None
    return np.clip(effort, -max_effort, max_effort), None


def held_feedback(law, hold, stamp_ns: int, state, hold_ns: int, max_effort: float):
    """:func:`feedback` behind a zero-order hold in stamp time: (effort, reason, hold).

    ``hold`` is (stamp of the last evaluation, its effort) or None; the law is evaluated
    when ``stamp_ns`` is at least ``hold_ns`` (less 1 ns: stamps are rounded) after it,
    otherwise the held effort is the answer. A refusal drops the hold."""
    if hold is not None and stamp_ns - hold[0] < hold_ns - 1:
        return hold[1], None, hold
    effort, reason = feedback(law, state, max_effort)
    return effort, reason, ((stamp_ns, effort) if reason is None else None)


def predict_answers(model, answer, state, points: int, period: float,
                    max_dt: float = 1e-3) -> np.ndarray:
    """The efforts a controller will answer at the next ``points`` instants k·``period``
    (k = 0, 1, …) of ``model`` in dynamic mode from ``state`` at instant 0, each held
    until the next: ``answer(k, state)`` is the effort at instant k (a scalar goes to every
    input). One row per instant: an effort plan (:mod:`nh_sim.effort_plan`). RK4 in steps
    of at most ``max_dt`` that land on every instant."""
    steps = max(1, math.ceil(period / max_dt - 1e-9))
    sim = Simulation(model, 'dynamic', period / steps, state)
    efforts = np.zeros((points, len(model.input_names)))
    for k in range(points):
        if k:
            for _ in range(steps):
                sim.step()
        efforts[k] = answer(k, sim.state)
        sim.command = efforts[k]
    return efforts


def predict_plan(model, answer, state, start_ns: int, period_ns: int, points: int,
                 sent=None, in_flight: int = 0) -> np.ndarray:
    """An effort plan (:mod:`nh_sim.effort_plan`) answering the measurement ``state`` of
    stamp ``start_ns``: the efforts at the ``points`` instants start + k·period
    (:func:`predict_answers`; ``answer(stamp_ns, state)`` is the controller's answer).

    A plan comes into force late, by about the controller's lateness; until then the
    plant follows the plan ``sent`` before ((start in ns, rows), or None). So the first
    ``in_flight`` instants that plan covers keep its rows, and the prediction runs over
    what the plant will get: with the model of the plant exact, the plant gets the efforts
    of a controller in time (a Smith predictor for a delay up to ``in_flight`` periods)."""
    kept = []
    if sent is not None:
        for k in range(min(points, in_flight)):
            index, rest = divmod(start_ns + k * period_ns - sent[0], period_ns)
            if rest or not 0 <= index < len(sent[1]):
                break
            kept.append(sent[1][index])

    def planned(k, x):
        return kept[k] if k < len(kept) else answer(start_ns + k * period_ns, x)
    return predict_answers(model, planned, state, points, period_ns * 1e-9)


def run_sampled(model, answer, duration: float, x0=None, dt: float = 1e-3,
                period: float = 0.01, every: int = 10):
    """(times, states, efforts) of ``model`` in dynamic mode answered every ``period`` as a
    controller node answers a simulator's measurements: ``answer(stamp, state)`` gives the
    effort (a scalar goes to every input), or None: the effort is held.

    The efforts are one column per input, or a vector for a model of one input.
    """
    sim = Simulation(model, 'dynamic', dt, x0)
    hold = max(1, round(period / dt))
    times, states, efforts = [], [], []
    for k in range(int(round(duration / dt))):
        if k % hold == 0:
            effort = answer(sim.time, sim.state)
            if effort is not None:
                sim.command = np.zeros(len(model.input_names)) + effort
        if k % every == 0:
            times.append(sim.time)
            states.append(sim.state.copy())
            efforts.append(sim.command.copy())
        sim.step()
    efforts = np.array(efforts)
    return (np.array(times), np.array(states),
            efforts[:, 0] if efforts.shape[1] == 1 else efforts)


def run_closed_loop(model, law, x0, duration: float, dt: float = 1e-3, period: float = 0.01,
                    max_effort: float = float('inf'), every: int = 10):
    """:func:`run_sampled` under ``law`` (None: no control). Where :func:`feedback` refuses
    to act the effort is zero, as in the node."""
    def answer(_, state):
        return 0.0 if law is None else feedback(law, state, max_effort)[0]
    return run_sampled(model, answer, duration, x0, dt, period, every)
