"""Sampled-data closed loops without ROS: a law acting every ``period`` on a Simulation.

What the stabiliser node does over topics, minus the transport: the effort is
computed from the state at the sampling instant, saturated, and held. Used by
the gallery and the benchmarks.
"""

from __future__ import annotations

import numpy as np

from nh_sim.control.energy_shaping import saturate
from nh_sim.simulation import Simulation


def run_closed_loop(model, law, x0, duration: float, dt: float = 1e-3, period: float = 0.01,
                    max_effort: float = float('inf'), every: int = 10):
    """(times, states, efforts) of ``model`` under ``law`` (None: no control).

    Outside the law's domain (``law.problem``) the effort is zero, as in the node.
    """
    sim = Simulation(model, 'dynamic', dt, x0)
    hold = max(1, round(period / dt))
    times, states, efforts = [], [], []
    for k in range(int(round(duration / dt))):
        if k % hold == 0:
            state = sim.state
            effort = 0.0
            if law is not None and law.problem(state) is None:
                effort = saturate(law(state), max_effort)
            sim.command = np.array([effort])
        if k % every == 0:
            times.append(sim.time)
            states.append(sim.state.copy())
            efforts.append(sim.command[0])
        sim.step()
    return np.array(times), np.array(states), np.array(efforts)
