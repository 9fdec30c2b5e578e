"""Every shipped demo stepped as its node steps it, interpreted and compiled, in-process.

For each config/<simulator>.yaml (its integrator, tolerance, dt, publish rate), the
published trajectory over the demo horizon (10 s) stepped one ``Simulation.advance`` a
publish period, as the node does: the simulated seconds per CPU second (the least
time of 3 runs, this process's CPU time), interpreted and after ``compile()`` (its cost
is bench/compiling.py's), whether the two are bitwise equal, and the largest deviation
of any state variable from scipy's DOP853 at rtol = atol = 1e-12 (test/shipped.py's
reference, as bench/accuracy.py). No ROS: what is left for the node's publish path is
bench/node_speed.py's.

    ./dev bench demo_speed [simulator ...]
"""

from __future__ import annotations

import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / 'test'))
from shipped import (HORIZON, SIMULATORS, reference, shipped_simulation,  # noqa: E402
                     shipped_values)

REPEATS = 3
NOT_ONE_MODEL = ('fleet_sim', 'declared_sim')


def run(executable: str, compile_: bool) -> tuple[float, np.ndarray, str]:
    """(least CPU s of the demo, its published states, stepping) of ``REPEATS`` runs."""
    best, states = np.inf, None
    sim = shipped_simulation(executable)
    if compile_:
        sim.compile()
    start_state = sim.state
    period = max(1, round(1.0 / (shipped_values(executable)['publish_rate'] * sim.dt)))
    for _ in range(REPEATS):
        sim.reset(start_state)  # (the same run again: the mode's time and control restart)
        published = []
        start = time.process_time()
        for _ in range(round(HORIZON / (period * sim.dt))):
            sim.advance(period)
            published.append(sim.state)
        best = min(best, time.process_time() - start)
        states = np.array(published)
    return best, states, sim.stepping


def main(argv) -> None:
    os.environ['NH_SIM_COMPILE'] = '1'
    names = argv or sorted(set(SIMULATORS) - set(NOT_ONE_MODEL))
    print(f'# {platform.node()} {platform.machine()}, Python {platform.python_version()}, '
          f'load average {os.getloadavg()[0]:.1f}; {HORIZON:g} s of each shipped demo')
    print('| simulator | integrator | interpreted: sim s per CPU s | compiled | ratio | '
          'bitwise | error vs DOP853 1e-12 |')
    print('|---|---|---|---|---|---|---|')
    for name in names:
        interpreted, states, _ = run(name, False)
        compiled, compiled_states, stepping = run(name, True)
        sim = shipped_simulation(name)
        period = max(1, round(1.0 / (shipped_values(name)['publish_rate'] * sim.dt)))
        times = sim.dt * period * np.arange(len(states) + 1)
        error = float(np.max(np.abs(states - reference(sim, times)[1:])))
        print(f'| {name} | {sim.integrator} | {HORIZON / interpreted:.0f} | '
              f'{HORIZON / compiled:.0f} ({stepping}) | {interpreted / compiled:.1f} | '
              f'{np.array_equal(states, compiled_states)} | {error:.1e} |', flush=True)


if __name__ == '__main__':
    main(sys.argv[1:])
