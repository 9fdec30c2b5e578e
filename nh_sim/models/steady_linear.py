"""Linearised equations about a steady motion, numerically: M z'' + v C1 z' + (g K0 + v² K2) z
= F u (nh_sim.mechanics.derive_bodies.Linearisation at one parameter set), the state
matrices of x = (z, z'), the eigenvalues against the speed v, and the speeds where the
largest real part of the eigenvalues changes sign.
"""

from __future__ import annotations

import numpy as np


class SteadyLinear:
    """The matrices of one steady motion's linearisation at one parameter set."""

    def __init__(self, mass, c1, k0, k2, inputs, gravity: float) -> None:
        self.M, self.C1, self.K0, self.K2, self.F = (np.array(m, dtype=float)
                                                     for m in (mass, c1, k0, k2, inputs))
        self.gravity = float(gravity)

    def state_matrices(self, v: float) -> tuple[np.ndarray, np.ndarray]:
        """(A, B) of x' = A x + B u, x = (z, z')."""
        n = self.M.shape[0]
        inverse = np.linalg.inv(self.M)
        a = np.zeros((2 * n, 2 * n))
        a[:n, n:] = np.eye(n)
        a[n:, :n] = -inverse @ (self.gravity * self.K0 + v * v * self.K2)
        a[n:, n:] = -inverse @ (v * self.C1)
        return a, np.vstack([np.zeros(self.F.shape), inverse @ self.F])

    def eigenvalues(self, v: float) -> np.ndarray:
        return np.linalg.eigvals(self.state_matrices(v)[0])

    def largest_real_part(self, v: float) -> float:
        return float(max(self.eigenvalues(v).real))

    def brackets(self, speeds) -> list[tuple[tuple[float, float], tuple[float, float]]]:
        """[((a, at a), (b, at b))]: the neighbours on ``speeds`` between which the largest
        real part of the eigenvalues changes sign, with its values there."""
        values = [(v, self.largest_real_part(v)) for v in speeds]
        return [(left, right) for left, right in zip(values[:-1], values[1:])
                if (left[1] < 0) != (right[1] < 0)]

    def sign_changes(self, speeds, xtol: float = 1e-12) -> list[float]:
        """The speeds where the motion gains or loses stability: where the largest real part
        changes sign, refined by brentq on it (continuous in v). A marginal motion (real
        parts 0 to rounding: a conservative one) has none to find this way."""
        from scipy.optimize import brentq  # here: importing scipy.optimize costs every start
        return [brentq(self.largest_real_part, a, b, xtol=xtol)
                for (a, _), (b, _) in self.brackets(speeds)]
