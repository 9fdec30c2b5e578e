"""Sampled-data closed loops without ROS: a law (or a steering) acting every ``period`` on a
Simulation.

What the stabiliser node does over topics, minus the transport: the effort is
computed from the state at the sampling instant by :func:`feedback` (the node's
own function), saturated, and held. Used by the gallery and the benchmarks.
"""

from __future__ import annotations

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
