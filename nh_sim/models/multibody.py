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

The evaluation (:func:`rates_function`) is written once for Python and numba alike
(arrays, the generated closures unpacking them): :meth:`BodiesModel.compiled_rates` is
the same source compiled (:mod:`nh_sim.compiled`; the bicycle's, bitwise the
interpreted one's, test/test_bicycle_compiled.py).
"""

from __future__ import annotations

import types
from typing import ClassVar

import numpy as np

from nh_sim.compiled import compilable, compiled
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
        object.__setattr__(self, '_rates', rates_function(
            self._constraint_matrix, self._dynamics, self._input_matrix,
            lambda x: np.array(self.coordinates(x)), n, independent))

    def compiled_rates(self):
        """rates(x, u) -> array: :func:`rates_function` of the closures compiled by numba
        (:func:`nh_sim.compiled.compiled`; interpreted where compiling is off), with
        :meth:`compiled_coordinates`."""
        machine = [compiled(compilable(getattr(self, f'_{name}'))) for name in
                   ('constraint_matrix', 'dynamics', 'input_matrix')]
        return compiled(compilable(rates_function(*machine, self.compiled_coordinates(),
                                                  self._n, self._independent)))

    def compiled_coordinates(self):
        """coordinates(x) -> array on the constraints, compilable; this default (the
        n-dimensional Newton with its messages) runs interpreted."""
        return lambda x: np.array(self.coordinates(x))

    def put_on_constraints(self, q: list[float]) -> list[float]:
        """q with the dependent coordinates on the root of f(q) = 0 nearest theirs
        (:func:`on_constraints`)."""
        if not self.declaration.dependent:
            return q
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
        return tuple(self._rates(x, u).tolist())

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


def rates_function(constraint_matrix, dynamics, input_matrix, coordinates, n: int,
                   independent):
    """rates(x, u) -> the array (q', s') at the state x = (q, s) and the inputs u: q on
    the constraints by ``coordinates(x)``, q' from C_d q'_d = −C_i s, and (q'', λ) from
    [M −Cᵀ; C 0] (q'', λ) = (Q u − h, −Ċ q'). Written for numba and Python alike."""
    independent = np.array(independent, dtype=np.int64)
    dependent = np.array([i for i in range(n) if i not in independent], dtype=np.int64)
    count = len(independent)

    def rates(x, u):
        q = coordinates(x)
        c = np.array(constraint_matrix(q))
        speeds = np.empty(count)
        for j in range(count):
            speeds[j] = x[n + j]
        q_dot = np.zeros(n)
        q_dot[independent] = speeds
        q_dot[dependent] = np.linalg.solve(c[:, dependent], -(c[:, independent] @ speeds))
        mass, force, drift = dynamics(q, q_dot)
        k = c.shape[0]
        system = np.zeros((n + k, n + k))
        system[:n, :n] = np.array(mass)
        system[:n, n:] = -c.T
        system[n:, :n] = c
        inputs = np.array(input_matrix(q), dtype=np.float64).T.copy()  # Q u = Σ u_i ∂w_i/∂q'
        right = np.concatenate((inputs @ np.asarray(u, dtype=np.float64) - np.array(force),
                                -np.array(drift)))
        q_ddot = np.linalg.solve(system, right)
        return np.concatenate((q_dot, q_ddot[independent]))

    return rates
