"""Error against work of every shipped simulator config: RK4 at its dt against the
Dormand–Prince 5(4) pair at a range of tolerances.

For each config/<simulator>.yaml (its model, mode, initial state, publish rate; no
input), the published trajectory over the demo horizon (10 s, every publish instant)
against scipy's DOP853 at rtol = atol = 1e-12: the largest deviation of any state
variable, and the CPU time per simulated second (the least of 3 runs). The
``integrator``/``tolerance`` each simulator ships with are chosen from this table
(README, "Integrators"); test/test_accuracy.py checks the shipped ones' errors.

    ./dev bench accuracy [simulator ...]
"""

from __future__ import annotations

import platform
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / 'test'))
from shipped import HORIZON, SIMULATORS, published, reference, shipped_simulation  # noqa: E402

TOLERANCES = (1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12)  # rtol = atol
REPEATS = 3
SLOW = {}  # simulators whose runs take long: only some tolerances (none since issue 18)
NOT_ONE_MODEL = ('fleet_sim', 'declared_sim')


def measure(executable: str, **overrides) -> tuple[float, float, int]:
    """(largest error, CPU s per simulated s, steps) of the shipped config with overrides."""
    seconds, states = np.inf, None
    for _ in range(REPEATS if executable not in SLOW else 1):
        start = time.process_time()
        sim, times, states = published(executable, HORIZON, **overrides)
        seconds = min(seconds, time.process_time() - start)
    control = getattr(sim, '_control', None)
    steps = control.accepted if control is not None else sim.steps
    truth = reference(shipped_simulation(executable, **overrides), times)
    return float(np.max(np.abs(states - truth))), seconds / HORIZON, steps


def main(argv) -> None:
    """``[--integrator dopri5|dop853] [simulator ...]``: the error-controlled columns of
    one pair (default dopri5)."""
    pair = 'dopri5'
    if argv[:1] == ['--integrator']:
        pair, argv = argv[1], argv[2:]
    names = argv or sorted(set(SIMULATORS) - set(NOT_ONE_MODEL))
    print(f'# {platform.node()} {platform.machine()}, Python {platform.python_version()}; '
          f'published trajectory over {HORIZON:g} s against DOP853 at 1e-12')
    print('| simulator | RK4 at dt: error, CPU ms per s | '
          + ' | '.join(f'{pair} {t:.0e}' for t in TOLERANCES) + ' |')
    print('|---|---|' + '---|' * len(TOLERANCES))
    for name in names:
        error, cost, steps = measure(name, integrator='rk4')
        cells = [f'{error:.1e}, {1e3 * cost:.1f} ({steps} steps)']
        for tolerance in TOLERANCES:
            if tolerance not in SLOW.get(name, TOLERANCES):
                cells.append('')
                continue
            error, cost, steps = measure(name, integrator=pair,
                                         tolerance=[tolerance, tolerance])
            cells.append(f'{error:.1e}, {1e3 * cost:.1f} ({steps})')
        print(f'| {name} | ' + ' | '.join(cells) + ' |', flush=True)


if __name__ == '__main__':
    main(sys.argv[1:])
