"""Many vehicles of one model stepped as one batched array, without ROS.

States are held as an (n, N) array (a column per vehicle), commands as (m, N);
one RK4 step advances the whole fleet, since the vector fields of batchable
models (``Model.batchable``) work column-wise. A vehicle whose state turns
non-finite is frozen and reported; the others go on.
"""

from __future__ import annotations

import numpy as np

from nh_sim.compiled import compilable, compile_errors, compiled, warm_up
from nh_sim.integrators import rk4_step
from nh_sim.models.base import Model


def batch_steps(rates_batch, dt: float):
    """advance(x, u, n) -> (states, done): up to n RK4 steps of dt of the (n, N) batch x
    under the held (m, N) inputs u, ``rates_batch`` (a generated closure: a tuple of
    rows) the vector field, the arithmetic of :func:`nh_sim.integrators.rk4_step`
    element by element; it stops before the first step that leaves any vehicle
    non-finite (done < n: the caller takes that step, freezing the vehicle). Numpy on
    whole rows, so numba compiles it unchanged (:mod:`nh_sim.compiled`): a publish period
    of the fleet is then one call of machine code, bitwise the interpreted one."""
    half, sixth = 0.5 * dt, dt / 6.0

    def advance(x, u, n):
        for i in range(n):
            k1 = np.vstack(rates_batch(x, u))
            k2 = np.vstack(rates_batch(x + half * k1, u))
            k3 = np.vstack(rates_batch(x + half * k2, u))
            k4 = np.vstack(rates_batch(x + dt * k3, u))
            new = x + sixth * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
            if not np.all(np.isfinite(new)):
                return x, i
            x = new
        return x, n
    return compilable(advance)


class FleetSimulation:
    """N copies of ``model`` in ``mode`` stepped together by ``dt``; :meth:`compile` has
    the steps run as machine code (the same trajectories bitwise)."""

    def __init__(self, model: Model, mode: str, dt: float, initial_states) -> None:
        if not model.batchable:
            raise ValueError(f'{type(model).__name__} cannot be stepped as a batch')
        if mode not in model.modes:
            raise ValueError(f'{type(model).__name__} has no mode {mode!r}')
        self.mode = mode
        self.dt = float(dt)
        self.compile_problem = None  # why compile() left the steps interpreted
        self._compiling = False
        self.model = model
        initial = np.atleast_2d(np.asarray(initial_states, dtype=float))
        self.count = initial.shape[0]
        self.steps = 0
        self.commands = np.zeros((len(model.command_names(mode)), self.count))
        self.states = np.zeros((len(model.state_names), self.count))
        self.faults = [None] * self.count
        self._frozen = np.zeros(self.count, dtype=bool)
        for i, state in enumerate(initial):
            self.reset(i, state)

    @property
    def model(self) -> Model:
        return self._model

    @model.setter
    def model(self, model: Model) -> None:
        """Swap in a model with new parameters (the states kept); its steps compiled anew
        if :meth:`compile` was called."""
        self._model = model
        # a period of steps in one call where nothing acts between them (the generated
        # batch rates of the dynamic mode, no constrain)
        rates = getattr(getattr(model, '_equations', None), 'rates_batch', None)
        self._rates = rates if self.mode == 'dynamic' and rates is not None \
            and type(model).constrain is Model.constrain else None
        self._steps = self._interpreted = None if self._rates is None else \
            batch_steps(self._rates, self.dt)
        if self._compiling:
            self._compile()

    def compile(self) -> 'FleetSimulation':
        """Step a period by machine code from now on where compiling is on
        (:mod:`nh_sim.compiled`; compiled now, by a call of no steps, 0.5 s of CPU), and
        again for every new model."""
        self._compiling = True
        self._compile()
        return self

    def _compile(self) -> None:
        if self._steps is None:
            return
        self._steps = compiled(batch_steps(compiled(compilable(self._rates)), self.dt))
        try:
            warm_up(lambda: self._steps(self.states, self.commands, 0))
        except compile_errors() as error:
            self._compiling, self.compile_problem = False, str(error).splitlines()[0]
            self._steps = self._interpreted

    @property
    def stepping(self) -> str:
        """'compiled' where a period's steps run as machine code, else 'interpreted'
        (as :attr:`nh_sim.simulation.Simulation.stepping`)."""
        return 'interpreted' if self._steps is self._interpreted else 'compiled'

    @property
    def time(self) -> float:
        return self.steps * self.dt

    def state(self, i: int) -> np.ndarray:
        return self.states[:, i]

    def reset(self, i: int, state) -> None:
        state = np.asarray(state, dtype=float)
        reason = self.model.state_problem(state)
        if reason is not None:
            raise ValueError(reason)
        self.states[:, i] = self.model.constrain(self.mode, 0.0, state, self.commands[:, i])
        self.faults[i] = None
        self._frozen[i] = False

    def advance(self, n: int) -> None:
        """``n`` calls of :meth:`step` (as :meth:`nh_sim.simulation.Simulation.advance`):
        while no vehicle is frozen, of the batch's steps in one call (:func:`batch_steps`)
        up to a step that leaves one non-finite, which :meth:`step` takes."""
        done = 0
        if self._steps is not None and not self._frozen.any():
            with np.errstate(all='ignore'):  # (an overflow: that step is taken again)
                self.states, done = self._steps(self.states, self.commands, n)
            self.steps += done
        for _ in range(n - done):
            self.step()

    def step(self) -> None:
        """One RK4 step of every vehicle (faulted ones stay frozen)."""
        field = self.model.vector_field(self.mode)  # the model may have been swapped
        with np.errstate(all='ignore'):  # an overflow freezes that vehicle, below
            new = rk4_step(field, 0.0, self.states, self.commands, self.dt)
            new = self.model.constrain(self.mode, 0.0, new, self.commands)
        newly_frozen = ~np.all(np.isfinite(new), axis=0) & ~self._frozen
        for i in np.flatnonzero(newly_frozen):
            self.faults[i] = f'non-finite state at t={self.time:.6f} s; vehicle frozen'
        self._frozen |= newly_frozen
        self.states = np.where(self._frozen, self.states, new)
        self.steps += 1

    def applied_efforts(self, i: int) -> tuple[float, ...]:
        return self.model.applied_efforts(self.mode, self.time, self.states[:, i],
                                           self.commands[:, i])
