"""Machine code for the hot loops, where numba is installed (the ``fast`` extra).

Decided at each :func:`compiled` call (a simulation's ``compile``): the generated fused
steps and the integrators' loops are compiled when the environment's ``NH_SIM_COMPILE``
is not ``'0'`` and numba imports (it is imported then, not before: 1–3 s); otherwise
:func:`compiled` returns its function unchanged, so the same Python source runs
interpreted with the card's dependency set alone. The source is written for both:
scalar floats, tuples (a list handed to or returned from compiled code is "reflected",
converted element by element at every call: 30 µs against 0.3 µs for a tuple, measured
on the vertical disk's step) and ``math``.

Compiling is asked for, not automatic: a model marks the functions numba compiles
unchanged (:func:`compilable`: the generated fused steps, the integrators' loops) and a
:class:`~nh_sim.simulation.Simulation` replaces its stepper by the compiled one only when
:meth:`~nh_sim.simulation.Simulation.compile` is called (the simulator node does, at
start: a long run). The generated closures hold their parameter values as constants, so
every model (every parameter set) is compiled anew, 0.3–1.4 s of CPU each, 5–10 s for
the fused DOP853 pairs of the ball and the rattleback (bench/compiling.py, doc/building.md): a test that builds hundreds of models and steps
each a few hundred times would spend its time compiling.

Compiled code lives in memory only: there is no on-disk cache (``cache=False``: numba's
holds pickles, so a cache file planted where it looks would run as code; compiling at
start costs about a second, test/test_compiled.py plants one). Numba's arithmetic is IEEE
like CPython's (no fast-math), and its default error model raises ZeroDivisionError as
Python does; a domain error or an overflow in ``math`` gives a NaN or an infinity
instead of ValueError or OverflowError, so a compiled step that ends non-finite is
taken again interpreted for the fault it reports (nh_sim.simulation).
"""

from __future__ import annotations

import functools
import os
import threading

_compiles: list = []  # each compile's end (threading.Event) while it runs (warm_up)
_check = None  # called as each compile begins (check_before_compiling)


@functools.cache
def _numba():
    """The numba module, or None where it is missing."""
    try:
        import numba
    except ImportError:
        return None
    return numba


def enabled() -> bool:
    """Whether :func:`compiled` compiles now: ``NH_SIM_COMPILE`` is not ``'0'`` and numba
    is installed."""
    return os.environ.get('NH_SIM_COMPILE', '1') != '0' and _numba() is not None


def compile_errors() -> tuple:
    """The exceptions numba raises for a function it cannot compile (none without it)."""
    numba = _numba()
    return (numba.core.errors.NumbaError,) if numba is not None else ()


def compilable(function):
    """``function`` itself, marked as one numba compiles unchanged."""
    function.compilable = True
    return function


def compiled(function):
    """``function`` compiled to machine code at its first call (numba's ``njit``, no
    on-disk cache), if it is :func:`compilable` and compiling is :func:`enabled`; else
    ``function`` itself."""
    if not getattr(function, 'compilable', False) or not enabled():
        return function
    return _numba().njit(function, cache=False)


def warm_up(call) -> None:
    """``call()``, a first call that compiles, run on a thread of its own while the calling
    thread waits for it (and raises what it raised). Nothing of a compile is kept (no
    disk cache), so the wait may be given up: nh_sim.main's ``StopRequest`` raises
    KeyboardInterrupt into it when the process is asked to stop (the rattleback's compile
    is 10 s of CPU, and a Ctrl-C waited for it), and a process asked before the compile
    begins does not begin it (:func:`check_before_compiling`). numba's own code is never
    interrupted: an exception raised inside it lands in ctypes callbacks and half-made
    llvmlite objects (bench/start_stop.py ``--together`` printed both). Where compiling
    is off there is no compile: ``call()`` on the calling thread."""
    if not enabled():
        call()
        return
    if _check is not None:
        _check()
    raised, finished = [], threading.Event()

    def compile_() -> None:
        try:
            call()
        except BaseException as error:  # noqa: BLE001 -- raised again by the waiting thread
            raised.append(error)
        finally:
            finished.set()

    _compiles.append(finished)
    threading.Thread(target=compile_, name='nh_sim compile', daemon=True).start()
    # waited for on an Event, not by Thread.join: a join that a signal's exception
    # interrupts marks the thread dead while it runs on (CPython 3.11's threading,
    # python/cpython#90882), and in_progress() would say no compile runs
    while not finished.wait(0.1):  # a signal's handler runs here, on the waiting thread
        pass
    _compiles.remove(finished)
    if raised:
        raise raised[0]


def in_progress() -> bool:
    """Whether a compile runs now: one waited for, or one whose wait was given up (the
    process then ends without waiting for it, nh_sim.main)."""
    return any(not finished.is_set() for finished in _compiles)


def check_before_compiling(check) -> None:
    """Have ``check()`` called as each compile begins (the last one given: a process has
    one stop request); it raises to abandon the compile."""
    global _check
    _check = check
