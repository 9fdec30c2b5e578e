"""What compiling costs a simulator at start (nh_sim.compiled, issue 29).

For each shipped simulator whose steps compile, in a fresh process each (as a node
starts): the CPU time of importing numba, of the first ``Simulation.compile()`` (its
shipped config: numba's first compilation in the process, then the model's kernels)
and of a second one of the same model (a new parameter set: every model is compiled
anew; what a later model costs in the same process). There is no on-disk cache
(doc/building.md), so every start pays the first two. CPU time of the child process:
other load on the machine drops out (the wall time is at least that).

    ./dev bench compiling [EXECUTABLE ...]
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
COMPILED = ('ball_sim', 'cart_pendulum_sim', 'falling_disk_sim', 'knife_edge_sim',
            'rattleback_sim', 'satellite_sim', 'sleigh_sim', 'toda_sim',
            'unicycle_rotor_sim')  # test/test_compiled.py
CHILD = '''
import json, os, sys, time
os.environ['NH_SIM_COMPILE'] = '1'
sys.path.insert(0, {test!r})
from shipped import shipped_simulation
clock = time.process_time
sim = shipped_simulation({executable!r})
start = clock()
import numba  # noqa: F401
imported = clock()
assert sim.compile().stepping == 'compiled'
first = clock()
shipped_simulation({executable!r}).compile()
print(json.dumps([imported - start, first - imported, clock() - first]))
'''


def measured(executable: str) -> list[float]:
    code = CHILD.format(test=str(REPO / 'test'), executable=executable)
    output = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                            check=True, cwd=REPO).stdout
    return json.loads(output.splitlines()[-1])


def main() -> None:
    executables = sys.argv[1:] or COMPILED
    print('| simulator | import numba (s) | first compile (s) | the same model again (s) |')
    print('|---|---|---|---|')
    for executable in executables:
        imported, first, again = measured(executable)
        print(f'| {executable} | {imported:.2f} | {first:.2f} | {again:.2f} |', flush=True)


if __name__ == '__main__':
    main()
