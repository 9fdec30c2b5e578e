"""Many vehicles of one model stepped as one batched array, without ROS.

States are held as an (n, N) array (a column per vehicle), commands as (m, N);
one RK4 step advances the whole fleet, since the vector fields of batchable
models (``Model.batchable``) work column-wise. A vehicle whose state turns
non-finite is frozen and reported; the others go on.
"""

from __future__ import annotations

import numpy as np

from nh_sim.integrators import rk4_step
from nh_sim.models.base import Model


class FleetSimulation:
    """N copies of ``model`` in ``mode`` stepped together by ``dt``."""

    stepping = 'interpreted'  # numpy over the batch, not compiled (Simulation.stepping)

    def __init__(self, model: Model, mode: str, dt: float, initial_states) -> None:
        if not model.batchable:
            raise ValueError(f'{type(model).__name__} cannot be stepped as a batch')
        if mode not in model.modes:
            raise ValueError(f'{type(model).__name__} has no mode {mode!r}')
        self.mode = mode
        self.dt = float(dt)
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
        """``n`` calls of :meth:`step` (as :meth:`nh_sim.simulation.Simulation.advance`)."""
        for _ in range(n):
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
