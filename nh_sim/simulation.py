"""Simulation of one model in one mode, without ROS: fixed steps of ``dt`` (RK4, DLA), or
intervals of ``dt`` each covered by error-controlled steps (Dormand–Prince 5(4) or
8(5,3)).

The simulator node wraps a :class:`Simulation`; tests, demos and benchmarks
use it directly, so what they check is exactly what the node runs.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from nh_sim.compiled import compile_errors, compiled, in_background, warm_up
from nh_sim.discrete_mechanics import LagrangianForm
from nh_sim.integrators import (DEFAULT_TOLERANCE, ERROR_ORDERS, ErrorControl,
                                controlled_steps, fixed_steps, tolerance_problem)
from nh_sim.models.base import Model

ERROR_CONTROLLED = tuple(ERROR_ORDERS)  # dopri5, dop853: dt is the interval they land on
INTEGRATORS = ('rk4', 'dla', *ERROR_CONTROLLED)  # dla: models with a LagrangianForm, dynamic


def step_of(integrator: str, dt: float, publish_rate: float) -> float:
    """The ``dt`` of the :class:`Simulation` a simulator node runs: its ``dt`` parameter
    for the fixed-step integrators, the publish period for an error-controlled one."""
    return 1.0 / publish_rate if integrator in ERROR_CONTROLLED else dt


def constrains(model: Model, mode: str) -> bool:
    """Whether ``model``'s ``constrain`` may change a state of ``mode``: it is not the
    base model's, which leaves a dynamic state alone (the attitude models' projections,
    the roller racer's joint stop, any kinematic mode; not the sleigh, the disks, the
    knife edge, the cart–pendulum, the Toda lattice)."""
    return mode != 'dynamic' or type(model).constrain is not Model.constrain


class Simulation:
    """State, time and the held command of ``model`` in ``mode``, stepped by ``dt``.

    With ``integrator='dopri5'`` (or ``'dop853'``) each :meth:`step` covers ``dt`` (the
    node's publish period, where commands change) by as many Dormand–Prince steps as
    ``tolerance`` = (relative, absolute) needs, landing exactly on its end; the model's
    ``constrain`` acts after every accepted one. :meth:`compile` has the steps run as
    machine code where numba is installed (:mod:`nh_sim.compiled`, doc/building.md), the
    same trajectory bitwise; :meth:`advance` takes a publish period of steps in one call."""

    def __init__(self, model: Model, mode: str, dt: float, initial_state=None,
                 integrator: str = 'rk4', tolerance=DEFAULT_TOLERANCE) -> None:
        if mode not in model.modes:
            raise ValueError(f'{type(model).__name__} has no mode {mode!r}; '
                             f'modes: {list(model.modes)}')
        self.mode = mode
        self.dt = float(dt)
        self.integrator = integrator
        if integrator == 'dla' and not (isinstance(model, LagrangianForm) and mode == 'dynamic'
                                        and model.has_lagrangian_form()):
            raise ValueError(f'the dla integrator needs the dynamic mode of a model with a '
                             f'Lagrangian form; {type(model).__name__} in {mode} mode has none')
        if integrator not in INTEGRATORS:
            raise ValueError(f'unknown integrator {integrator!r}')
        reason = tolerance_problem(tolerance)
        if reason is not None:
            raise ValueError(f'tolerance {reason}')
        self.tolerance = tuple(float(v) for v in tolerance)
        self.steps = 0
        self._compiling = self._background = False
        self._pending = None  # (steppers, Compile): compiling in the background
        self.compile_problem = None  # why compile() left the steps interpreted
        self.model = model
        self.command = np.zeros(len(model.command_names(mode)))
        self.reset(model.default_state() if initial_state is None else initial_state)

    @classmethod
    def as_node(cls, model: Model, mode: str, initial_state=None, *, integrator=None,
                dt: float = 0.001, publish_rate: float = 50.0,
                tolerance=None) -> 'Simulation':
        """The simulation a simulator node runs with these parameters (the node's
        defaults: the model's ``default_integrator`` and ``default_tolerance``)."""
        integrator = integrator or model.default_integrator
        return cls(model, mode, step_of(integrator, dt, publish_rate), initial_state,
                   integrator, tolerance or model.default_tolerance)

    @property
    def model(self) -> Model:
        return self._model

    @model.setter
    def model(self, model: Model) -> None:
        """Swap in a model with new parameters; the state is kept (as the model's
        ``carried_state`` says)."""
        if hasattr(self, '_values'):
            self._values = tuple(float(v) for v in model.carried_state(self._model, self._values))
        self._model = model
        self._build_steppers()
        if self.integrator == 'dla':
            self._dla = model.discrete_integrator(self.dt)
            if hasattr(self, 'state'):
                self._momentum_state = self._dla.start(self.state)

    def _steppers(self, compiling: bool) -> dict:
        """The model's stepper (or error control) of the mode, compiled if ``compiling``: the
        attributes :meth:`step` and :meth:`advance` step by."""
        model = self._model
        machine = compiled if compiling else (lambda function: function)

        def projection_of(step):
            """The model's constrain after every step where it may act: within the loop
            of a compilable ``step`` (on tuples: the generated ones) where it is a
            projection the model writes for compiled code (else None: between the loop's
            calls, in Python)."""
            return model.projection(self.mode) if constrains(model, self.mode) \
                and getattr(step, 'compilable', False) else None

        if self.integrator in ERROR_CONTROLLED:
            rtol, atol = self.tolerance
            field, pair = model.rate_field(self.mode), model.pair(self.mode, rtol, atol,
                                                                  self.integrator)
            order = ERROR_ORDERS[self.integrator]
            projection = projection_of(pair)
            fast = machine(pair)
            fast_projection = None if projection is None else tuple(map(machine, projection))
            machine_code = fast is not pair and (projection is None
                                                 or fast_projection[0] is not projection[0])
            control = ErrorControl(field, fast if machine_code else pair, rtol, atol, order,
                                   cover=compiled(controlled_steps(fast, order, fast_projection))
                                   if machine_code else None, projection=projection)
            return {
                '_control': control, '_stepper': control, '_steps': None,
                # the same steps interpreted: where the compiled ones end in a fault, they
                # name it
                '_fallback': ErrorControl(field, pair, rtol, atol, order,
                                          projection=projection) if machine_code else None,
                '_after_step': self._constrained if constrains(model, self.mode)
                and projection is None else None}
        step = model.stepper(self.mode, self.dt)
        stepper = step if self.integrator == 'dla' else machine(step)  # (dla: unused)
        # n steps in one call where nothing acts between them but a projection (no fault)
        projection = projection_of(step)
        free = self.integrator == 'rk4' and type(model).fault is Model.fault and \
            self.mode == 'dynamic' and (projection is not None
                                        or not constrains(model, self.mode))
        fast = machine if stepper is not step else (lambda function: function)
        return {'_stepper': stepper, '_fallback': None if stepper is step else step,
                '_steps': fast(fixed_steps(stepper, projection and fast(projection[0])))
                if free else None}

    def _build_steppers(self) -> None:
        """The model's steppers: compiled now where :meth:`compile` waits, else
        interpreted, and compiled in the background where it does not wait (a compile of
        an earlier model is not taken)."""
        self._pending = None
        waits = self._compiling and not self._background
        self.__dict__.update(self._steppers(waits))
        if not self._compiling or not hasattr(self, '_values'):
            return
        if waits:
            self._warm_up()
            return
        steppers = self._steppers(True)
        if steppers['_fallback'] is not None:  # (else nothing compiles: interpreted)
            self._pending = steppers, in_background(self._first_call(steppers))

    def compile(self, wait: bool = True) -> 'Simulation':
        """Step by machine code from now on where the model's steps are compilable and
        compiling is on (:mod:`nh_sim.compiled`): the same trajectory as interpreted (the
        same arithmetic). They compile now, by a call on the current state whose result
        is dropped (0.3–10 s of CPU, doc/building.md), and again for every new model
        (parameters). With ``wait=False`` (the simulator node) they compile on a thread of
        their own, the steps going on interpreted meanwhile (``stepping`` 'compiling'), and
        the compiled ones are taken at the first step after the compile ended: bitwise
        the same trajectory, so the switch is seen only in the time a step takes."""
        if not self._compiling:
            self._compiling, self._background = True, not wait
            previous = getattr(self, '_control', None)
            self._build_steppers()
            if previous is not None:  # the step size and stored rate go on
                self._control.carry_on(previous)
        return self

    @property
    def stepping(self) -> str:
        """'compiled' where the steps between publish instants run as machine code
        (:meth:`compile`), 'compiling' while they compile in the background, else
        'interpreted' (a compile that ended is taken here too: a paused simulation says
        so before its next step)."""
        if self._pending is not None:
            self._take_compiled()
        if self._fallback is not None:
            return 'compiled'
        return 'interpreted' if self._pending is None else 'compiling'

    def _first_call(self, steppers: dict):
        """The call of ``steppers`` on the current state that compiles them (its result
        is dropped)."""
        x, u, t = self._values, self._inputs, self.mode_time
        if self.integrator in ERROR_CONTROLLED:
            control = steppers['_control']
            return functools.partial(control._cover, t, x, u, self.dt, self.dt,
                                     control._field(t, x, u), 0.0, 0,
                                     steppers['_after_step'] is not None)
        if steppers['_steps'] is not None:
            return functools.partial(steppers['_steps'], 0, self.dt, x, u, 0)
        return functools.partial(steppers['_stepper'], t, x, u)

    def _warm_up(self) -> None:
        """Compile the steps by their first call, waited for; where numba cannot compile
        them (a system file's equations it cannot type), they stay interpreted and
        ``compile_problem`` says why."""
        try:
            warm_up(self._first_call(self.__dict__))
        except (ArithmeticError, ValueError):  # compiled all the same; a step will say
            pass
        except compile_errors() as error:
            self._compile_failed(error)

    def _compile_failed(self, error: BaseException) -> None:
        """Interpreted steps from now on, and ``compile_problem`` says why."""
        self._compiling = False
        self.compile_problem = str(error).splitlines()[0] if str(error) else \
            type(error).__name__
        self._build_steppers()

    def _take_compiled(self) -> None:
        """The steps compiled in the background from now on, once they are (called by
        :meth:`step` on its thread: at a step's boundary); the step size and stored rate
        of the error control go on. A compile that raised but for a step's arithmetic
        leaves the steps interpreted, and ``compile_problem`` says why."""
        steppers, job = self._pending
        if not job.done:
            return
        self._pending = None
        if job.raised is not None and not isinstance(job.raised, (ArithmeticError, ValueError)):
            self._compile_failed(job.raised)
            return
        previous = getattr(self, '_control', None)
        self.__dict__.update(steppers)
        if previous is not None:
            self._control.carry_on(previous)

    @property
    def time(self) -> float:
        """Simulation time (s) since the start; it never runs backwards."""
        return self.steps * self.dt

    @property
    def mode_time(self) -> float:
        """Time since the last reset: the clock of prescribed motions (gaits)."""
        return (self.steps - self._reset_step) * self.dt

    def reset(self, state) -> None:
        """Restart from ``state`` (validated by the model) and clear any fault."""
        state = np.array(state, dtype=float)
        reason = self._model.state_problem(state)
        if reason is not None:
            raise ValueError(reason)
        try:
            constrained = self._model.constrain(self.mode, 0.0, state, self.command)
            fault = self._model.fault(constrained)
        except ArithmeticError as error:
            raise ValueError(f'{type(error).__name__} ({error}) from this state') from None
        self._reset_step = self.steps
        self._values, self.fault = tuple(np.asarray(constrained, dtype=float).tolist()), fault
        if self.integrator in ERROR_CONTROLLED:
            self._control.restart()
        if self.integrator == 'dla':
            self._momentum_state = self._dla.start(self.state)

    @property
    def state(self) -> np.ndarray:
        """The state, in the order of the model's ``state_names`` (a new array)."""
        return np.array(self._values)

    def step(self) -> None:
        """Advance one step of ``dt``; a fault freezes the state, time goes on.

        A step whose arithmetic overflows or leaves the domain of a function
        (``OverflowError``, ``ValueError`` from ``math``, ...) or ends non-finite is
        a fault, exactly like a fall: the state stays at the last good one and
        :meth:`reset` clears it. A compiled step (:mod:`nh_sim.compiled`) that ends so is
        taken again interpreted, whose fault (or state) counts. The state is held as a
        tuple of floats between steps: the generated steppers work on plain floats (and
        compiled, on tuples), and the models' ``constrain`` and ``fault`` read any
        sequence (bench/stepping.py measures the bookkeeping)."""
        if self._pending is not None:
            self._take_compiled()
        t = (self.steps - self._reset_step) * self.dt
        self.steps += 1
        if self.fault is not None:
            return
        new, fault = self._stepped(t, self._stepper)
        if new is None and self._fallback is not None:
            new, fault = self._stepped(t, self._fallback)
        if new is not None:
            self._values = new
        self.fault = fault

    def advance(self, n: int) -> None:
        """``n`` calls of :meth:`step`; where nothing but a projection acts between the
        fixed RK4 steps (no fault, :meth:`~nh_sim.models.base.Model.projection`), they
        are one call of the stepper's loop (compiled: a publish period is one call of
        machine code), and from a step that ends non-finite on, :meth:`step` takes
        them."""
        if self._pending is not None:
            self._take_compiled()
        done = 0
        if self._steps is not None and self.fault is None:
            try:
                self._values, done = self._steps(self.steps - self._reset_step, self.dt,
                                                 self._values, self._inputs, n)
            except (ArithmeticError, ValueError):  # (it raised before assigning: none kept)
                pass
            self.steps += done
        for _ in range(n - done):
            self.step()

    def _stepped(self, t: float, stepper) -> tuple[tuple | None, str | None]:
        """(new state, fault) of the step from mode time t by ``stepper`` (a fixed step or
        an ErrorControl); the state None if the step's arithmetic failed or ended
        non-finite."""
        fallback = stepper is self._fallback
        try:
            if self.integrator in ERROR_CONTROLLED:
                if fallback:  # from where the compiled control stands
                    stepper.carry_on(self._control)
                new = stepper.advance(t, self._values, self._inputs, self.dt,
                                      self._after_step)
            else:
                new = self._dla_step() if self.integrator == 'dla' else \
                    stepper(t, self._values, self._inputs)
            if not math.isfinite(sum(new)):  # a NaN or an infinity anywhere (or an overflow)
                return None, f'non-finite state at t={self.time:.6f} s; integration stopped'
            if self.integrator not in ERROR_CONTROLLED:  # (there: after every step)
                new = self._constrained(t + self.dt, new)
            fault = self._model.fault(new)
        except (ArithmeticError, ValueError) as error:
            return None, (f'{type(error).__name__} ({error}) in the step to '
                          f't={self.time:.6f} s; integration stopped')
        if self.integrator == 'dla' and new is not self._dla_values:  # a joint stop acted
            self._momentum_state = self._dla.start(new)
        if fallback and self.integrator in ERROR_CONTROLLED:  # the compiled one goes on from here
            self._control.carry_on(stepper)
        return (new if type(new) is tuple else tuple(np.asarray(new, dtype=float).tolist()),
                fault)

    def _constrained(self, t: float, x: tuple) -> tuple:
        """The model's ``constrain`` at mode time t, as a float tuple (x itself if
        unchanged)."""
        new = self._model.constrain(self.mode, t, x, self._command)
        return new if new is x or type(new) is tuple else \
            tuple(np.asarray(new, dtype=float).tolist())

    def _dla_step(self) -> list:
        """The discrete Lagrange-d'Alembert integrator's new state (its momentum kept)."""
        momentum_state = self._dla.step(*self._momentum_state, self._command)
        q, p = momentum_state
        new = self._model.state_from(q, self._dla.velocity(q, p))
        if np.all(np.isfinite(new)):
            self._momentum_state = momentum_state
        self._dla_values = tuple(new.tolist())
        return self._dla_values

    @property
    def command(self) -> np.ndarray:
        """The input held over the steps: efforts, Twist fields, or nothing."""
        return self._command

    @command.setter
    def command(self, value) -> None:
        self._command = np.array(value, dtype=float)
        self._inputs = tuple(self._command.tolist())

    def run(self, duration: float, every: int = 1):
        """Step for ``duration`` seconds; (times, states) sampled every ``every`` steps."""
        times, states = [self.time], [self.state.copy()]
        for i in range(1, int(round(duration / self.dt)) + 1):
            self.step()
            if i % every == 0:
                times.append(self.time)
                states.append(self.state.copy())
        return np.array(times), np.array(states)

    def applied_efforts(self) -> tuple[float, ...]:
        return self._model.applied_efforts(self.mode, self.mode_time, self.state, self.command)
