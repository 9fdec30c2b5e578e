"""Independent derivation of a model's accelerations with sympy (test-only).

For a Lagrangian L(q, q') with linear constraints A(q) q' = 0 and generalised
forces Q(q, q'), the Lagrange–d'Alembert equations (Bloch (1.3.6)) are

    d/dt ∂L/∂q' − ∂L/∂q = Q + Aᵀ λ,   A q' = 0.

With the mass matrix M = ∂²L/∂q'², differentiating the constraint gives the
block system

    [M  −Aᵀ] [q'']   [Q − (∂²L/∂q'∂q) q' + ∂L/∂q]
    [A   0 ] [ λ ] = [        −(dA/dt) q'       ]

sympy derives every entry symbolically from L, A and Q; the system is then
solved numerically (a symbolic inverse of the block matrix is slow and adds
nothing to the check). Tests compare q'' with a model's ``rhs`` at random
states that satisfy the constraints.
"""

from __future__ import annotations

import numpy as np
import sympy as sp


def _terms(lagrangian, q, qdot, forces):
    """(M, Q − (∂²L/∂q'∂q) q' + ∂L/∂q) of the equations' left and right sides."""
    n = len(q)
    forces = sp.zeros(n, 1) if forces is None else sp.Matrix(forces)
    momentum = sp.Matrix([sp.diff(lagrangian, v) for v in qdot])
    return momentum.jacobian(qdot), forces - momentum.jacobian(q) * qdot + sp.Matrix(
        [sp.diff(lagrangian, c) for c in q])


def _solved(functions, arguments, n, k):
    """(q'', λ) of the block system of the module's docstring at numeric arguments, the
    functions giving M, the right side, A and the constraints' drift (A q'' = −drift)."""
    mass, rest, a, drift = (np.atleast_2d(np.array(f(*arguments), dtype=float))
                            for f in functions)
    block = np.zeros((n + k, n + k))
    block[:n, :n] = mass
    block[:n, n:] = -a.T
    block[n:, :n] = a
    solution = np.linalg.solve(block, np.concatenate([rest.ravel(), -drift.ravel()]))
    return solution[:n], solution[n:]


class LagrangeDalembert:
    """q'' = solve(L, A, Q) at numeric (symbols, q, q') values."""

    def __init__(self, lagrangian, q, qdot, constraints=(), forces=None, symbols=()):
        n = len(q)
        q, qdot = sp.Matrix(q), sp.Matrix(qdot)
        mass, rest = _terms(lagrangian, q, qdot, forces)
        a = sp.Matrix(constraints) if len(constraints) else sp.zeros(0, n)
        a_dot_qdot = (a * qdot).jacobian(q) * qdot
        arguments = [*symbols, *q, *qdot]
        self._functions = [sp.lambdify(arguments, expression, 'numpy')
                           for expression in (mass, rest, a, a_dot_qdot)]
        self.n, self.k = n, a.shape[0]

    def __call__(self, symbol_values, q, qdot):
        """(q'', λ) at the given numbers."""
        return _solved(self._functions, [*symbol_values, *q, *qdot], self.n, self.k)


class AffineLagrangeDalembert:
    """q'' of d/dt ∂L/∂q' − ∂L/∂q = Q + Aᵀλ with affine, time-dependent constraints
    C(q, q', t) = A(q, t) q' + b(q, t) = 0: differentiated along the motion,
    A q'' + (∂C/∂q) q' + ∂C/∂t = 0 (L and Q free of t)."""

    def __init__(self, lagrangian, q, qdot, constraints, time, forces=None, symbols=()):
        q, qdot = sp.Matrix(q), sp.Matrix(qdot)
        mass, rest = _terms(lagrangian, q, qdot, forces)
        c = sp.Matrix(constraints)
        a = c.jacobian(qdot)
        drift = c.jacobian(q) * qdot + sp.diff(c, time)
        arguments = [*symbols, time, *q, *qdot]
        self._functions = [sp.lambdify(arguments, expression, 'numpy')
                           for expression in (mass, rest, a, drift)]
        self.n, self.k = len(q), a.shape[0]

    def __call__(self, symbol_values, t, q, qdot):
        """(q'', λ) at the given numbers."""
        return _solved(self._functions, [*symbol_values, t, *q, *qdot], self.n, self.k)
