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

_compiles: list = []  # the compiles that run now (Compile)
_waits = 0  # the threads waiting for one (warm_up)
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


class Compile:
    """A first call that compiles, ``call()``, on a thread of its own (:func:`in_background`):
    ``done`` once it returned or raised, and ``raised`` what it raised (or None)."""

    def __init__(self, call) -> None:
        self.raised: BaseException | None = None
        self._finished = threading.Event()
        self._call = call

    def _run(self) -> None:
        try:
            self._call()
        except BaseException as error:  # noqa: BLE001 -- for the thread that takes the result
            self.raised = error
        finally:
            self._finished.set()
            _compiles.remove(self)

    @property
    def done(self) -> bool:
        return self._finished.is_set()

    def wait(self, timeout: float) -> bool:
        """Whether it is done within ``timeout`` s. An Event's wait, not Thread.join: a
        join that a signal's exception interrupts marks the thread dead while it runs on
        (CPython 3.11's threading, python/cpython#90882), and :func:`in_progress` would
        say no compile runs."""
        return self._finished.wait(timeout)


def in_background(call) -> Compile:
    """``call()``, a first call that compiles, started on a thread of its own, not waited
    for (a simulator steps interpreted meanwhile: nh_sim.simulation). A process asked to
    stop before it begins does not begin it (:func:`check_before_compiling`). Where
    compiling is off there is no compile: ``call()`` now, on the calling thread."""
    job, compiling = Compile(call), enabled()
    if compiling and _check is not None:
        _check()
    _compiles.append(job)
    if compiling:
        threading.Thread(target=job._run, name='nh_sim compile', daemon=True).start()
    else:
        job._run()
    return job


def warm_up(call) -> None:
    """``call()``, a first call that compiles, run on a thread of its own while the calling
    thread waits for it (and raises what it raised). Nothing of a compile is kept (no
    disk cache), so the wait may be given up: nh_sim.main's ``StopRequest`` raises
    KeyboardInterrupt into it when the process is asked to stop (:func:`waiting`; the
    rattleback's compile is 10 s of CPU, and a Ctrl-C waited for it). numba's own code is
    never interrupted: an exception raised inside it lands in ctypes callbacks and
    half-made llvmlite objects (bench/start_stop.py ``--together`` printed both)."""
    global _waits
    job = in_background(call)
    _waits += 1
    try:
        while not job.wait(0.1):  # a signal's handler runs here, on the waiting thread
            pass
    finally:
        _waits -= 1
    if job.raised is not None:
        raise job.raised


def waiting() -> bool:
    """Whether a thread waits for a compile now (:func:`warm_up`)."""
    return _waits > 0


def in_progress() -> bool:
    """Whether a compile runs now: in the background, waited for, or one whose wait was
    given up (the process then ends without waiting for it, nh_sim.main)."""
    return any(not job.done for job in _compiles)


def check_before_compiling(check) -> None:
    """Have ``check()`` called as each compile begins (the last one given: a process has
    one stop request); it raises to abandon the compile."""
    global _check
    _check = check
