"""A model of rigid bodies with rolling wheels and holonomic constraints, from the module
generated from its :class:`~nh_sim.mechanics.bodies.BodiesDeclaration`
(:func:`nh_sim.mechanics.generate_bodies.generate_motion`).

The state is the coordinates q and the independent speeds s (rates of the coordinates
that no constraint fixes); the other rates follow from C(q) q' = 0 (the wheels' no-slip
rows and the holonomic gradients). Lagrange–d'Alembert's

    M q'' + h = Q u + Cᵀ λ,   C q'' + Ċ q' = 0

is solved for (q'', λ) at every evaluation. The dependent coordinates are not
integrated: every evaluation first puts them on the root of the holonomic constraints
f(q) = 0 by Newton's iteration on the generated residuals and Jacobian (``holonomic``),
so they are kept exactly, not only their rates. The energy T + V is conserved without
inputs.
"""

from __future__ import annotations

import types
from typing import ClassVar

import numpy as np

from nh_sim.mechanics.bodies import BodiesDeclaration
from nh_sim.models.base import Model

CLOSURES = ('constraint_matrix', 'dynamics', 'input_matrix', 'energy', 'drawing')
ITERATIONS = 30
STEP_TOLERANCE = 1e-13  # Newton converges quadratically, so the next step is ~1e-26


class BodiesModel(Model):
    """The equations of ``declaration``, from its generated module ``generated``."""

    declaration: ClassVar[BodiesDeclaration]
    generated: ClassVar[types.ModuleType]
    default_integrator = 'dopri5'

    def __init__(self, **values: float) -> None:
        super().__init__(**values)
        bound = self.parameter_values
        for name in (*CLOSURES, 'holonomic'):  # (holonomic: a file's module holds it)
            if hasattr(self.generated, name):
                object.__setattr__(self, f'_{name}', getattr(self.generated, name)(**bound))
        d = self.declaration
        n = len(d.coordinates)
        independent = [d.coordinates.index(rate[:-len('_dot')]) for _, rate in d.speeds]
        object.__setattr__(self, '_n', n)
        object.__setattr__(self, '_independent', independent)
        object.__setattr__(self, '_dependent', [i for i in range(n) if i not in independent])

    def put_on_constraints(self, q: list[float]) -> list[float]:
        """q with the dependent coordinates on the root of f(q) = 0 nearest theirs
        (:func:`on_constraints`)."""
        return on_constraints(self._holonomic, self.declaration, q)

    def state_problem(self, x):
        reason = super().state_problem(x)
        if reason is None:
            try:
                self.velocities(self.coordinates(x), np.asarray(x[self._n:], dtype=float))
            except (ValueError, np.linalg.LinAlgError) as error:
                return str(error)
        return reason

    def coordinates(self, x) -> list[float]:
        """q of the state, on the holonomic constraints."""
        return self.put_on_constraints([float(v) for v in x[:self._n]])

    def velocities(self, q, speeds) -> tuple[np.ndarray, np.ndarray]:
        """(q', C(q)): q' from the independent speeds, C_d q'_d = −C_i s."""
        c = np.array(self._constraint_matrix(q))
        q_dot = np.zeros(self._n)
        q_dot[self._independent] = speeds
        if self._dependent:
            q_dot[self._dependent] = np.linalg.solve(c[:, self._dependent],
                                                     -c[:, self._independent] @ speeds)
        return q_dot, c

    def rates(self, x, u):
        n = self._n
        q = self.coordinates(x)
        q_dot, c = self.velocities(q, np.asarray(x[n:], dtype=float))
        mass, force, drift = self._dynamics(q, q_dot.tolist())
        k = c.shape[0]
        system = np.zeros((n + k, n + k))
        system[:n, :n] = mass
        system[:n, n:] = -c.T
        system[n:, :n] = c
        inputs = np.array(self._input_matrix(q)).reshape(len(self.input_names), n).T
        right = np.concatenate([inputs @ np.asarray(u, dtype=float) - force,
                                -np.asarray(drift)])
        q_ddot = np.linalg.solve(system, right)[:n]
        return (*q_dot.tolist(), *q_ddot[self._independent].tolist())

    def constrain(self, mode, t, x, command):
        """The dependent coordinates put back on the holonomic constraints' root."""
        state = [float(v) for v in x]
        state[:self._n] = self.coordinates(state)
        return state

    def energy(self, x):
        q = self.coordinates(x)
        q_dot, _ = self.velocities(q, np.asarray(x[self._n:], dtype=float))
        return self._energy(q, q_dot.tolist())


def on_constraints(holonomic, declaration: BodiesDeclaration, q: list[float]) -> list[float]:
    """q with the dependent coordinates on the root of the holonomic constraints f(q) = 0
    that Newton's iteration reaches from them (``holonomic(q)``: f and ∂f/∂q_d, generated);
    ValueError if it does not converge."""
    held = [declaration.coordinates.index(c) for c in declaration.dependent]
    if not held:
        return q
    for _ in range(ITERATIONS):
        residuals, jacobian = holonomic(q)
        try:
            step = np.linalg.solve(np.array(jacobian, dtype=float), residuals)
        except np.linalg.LinAlgError:
            break
        if not np.all(np.isfinite(step)):
            break
        for i, dq in zip(held, step):
            q[i] -= float(dq)
        if np.max(np.abs(step)) <= STEP_TOLERANCE:
            return q
    near = ', '.join(f'{c} = {v:.6g}' for c, v in zip(declaration.coordinates, q))
    raise ValueError(f'the holonomic constraints have no root near {near}: the dependent '
                     f'coordinates {list(declaration.dependent)} cannot be found (a wheel '
                     'off the ground)')
