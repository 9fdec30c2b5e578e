"""The console scripts' module (setup.py ``console_scripts``): ``from nh_sim.console import
disk_sim`` takes SIGINT and SIGTERM as a request to stop from that instant on, before the
executable's imports (rclpy, numpy, the models: about half a second) begin, and then gives
the entry point of :mod:`nh_sim.main`.

Without it a Ctrl-C during those imports raised KeyboardInterrupt inside one of them, where
it can be swallowed ("Exception ignored ... KeyboardInterrupt"), and the node then ran until
killed (seen once in bench/start_stop.py). Recorded here, the request is the first one
:class:`nh_sim.main.StopRequest` sees, and the executable ends with code 0 before it
builds its node.

It also keeps OpenBLAS (numpy's and scipy's) to one thread in a node process, unless the
environment says otherwise (``OPENBLAS_NUM_THREADS``): a node's linear algebra is a few
matrices of at most 12 rows, which OpenBLAS computes on the calling thread, and its pool
of one more thread a core only spun at start, 0.27 s of CPU at every start of a node that
imports scipy.linalg (ten starts of the stabiliser's imports, 2 cores: 11.5 s of CPU against
8.8 s with one thread).
"""

from __future__ import annotations

import os
import signal

EARLY: list[int] = []  # the signals that came before the entry point ran


def _record(signum, frame) -> None:
    EARLY.append(signum)


def __getattr__(name: str):
    """The entry point ``name`` of :mod:`nh_sim.main`, once the signals are recorded."""
    if name.startswith('_'):
        raise AttributeError(name)
    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, _record)
    os.environ.setdefault('OPENBLAS_NUM_THREADS', '1')  # before numpy is imported
    from nh_sim import main
    return getattr(main, name)
