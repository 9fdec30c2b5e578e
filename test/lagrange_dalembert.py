"""Independent derivation of reduced equations with sympy (test-only).

For a Lagrangian L(q, q') with linear constraints A(q) q' = 0 and generalised
forces Q, the Lagrange–d'Alembert equations (Bloch (1.3.6)) are

    d/dt ∂L/∂q' − ∂L/∂q = Q + Aᵀ λ,   A q' = 0.

Differentiating the constraint, A q'' + (dA/dt) q' = 0, and the block system

    [M  −Aᵀ] [q'']   [Q − (∂²L/∂q'∂q) q' + ∂L/∂q]
    [A   0 ] [ λ ] = [        −(dA/dt) q'       ]

gives q'' and the multipliers. Tests compare these accelerations with a
model's ``rhs`` at random states that satisfy the constraints.
"""

from __future__ import annotations

import sympy as sp


def accelerations(lagrangian, q, qdot, constraints=None, forces=None):
    """Symbolic q'' (and λ) of the Lagrange–d'Alembert equations.

    ``constraints`` is the matrix A(q) (rows are constraint one-forms),
    ``forces`` the vector Q of generalised forces (default zero).
    Returns ``(qddot, multipliers)`` as sympy matrices in q, q' and symbols.
    """
    n = len(q)
    q, qdot = sp.Matrix(q), sp.Matrix(qdot)
    forces = sp.zeros(n, 1) if forces is None else sp.Matrix(forces)
    momentum = sp.Matrix([sp.diff(lagrangian, v) for v in qdot])
    mass = momentum.jacobian(qdot)
    rest = forces - momentum.jacobian(q) * qdot + sp.Matrix([sp.diff(lagrangian, c) for c in q])
    if constraints is None or len(constraints) == 0:
        return sp.simplify(mass.LUsolve(rest)), sp.zeros(0, 1)
    a = sp.Matrix(constraints)
    k = a.shape[0]
    a_dot = sp.zeros(k, n)
    for i in range(k):
        for j in range(n):
            a_dot[i, j] = sum(sp.diff(a[i, j], q[m]) * qdot[m] for m in range(n))
    block = sp.zeros(n + k, n + k)
    block[:n, :n] = mass
    block[:n, n:] = -a.T
    block[n:, :n] = a
    rhs = sp.zeros(n + k, 1)
    rhs[:n, 0] = rest
    rhs[n:, 0] = -a_dot * qdot
    solution = block.LUsolve(rhs)
    return solution[:n, 0], solution[n:, 0]


def evaluate(expressions, substitutions):
    """Numeric values of sympy expressions at a dict of symbol values."""
    return [float(sp.N(e.subs(substitutions))) for e in expressions]
