"""The nonperiodic finite Toda lattice (Bloch, Nonholonomic Mechanics and Control, §1.13).

n particles on a line at x_1 … x_n with momenta (unit masses: velocities)
y_1 … y_n and the Hamiltonian

    H(x, y) = ½ Σ_k y_k² + Σ_{k<n} exp(x_k − x_{k+1}),

so Hamilton's equations (1.13.1) are

    x_k' = y_k,   y_k' = exp(x_{k−1} − x_k) − exp(x_k − x_{k+1})

with exp(x_0 − x_1) = exp(x_n − x_{n+1}) = 0. Flaschka's variables (1.13.2)
a_k = ½ exp((x_k − x_{k+1})/2), b_k = −½ y_k make it the Lax equation (1.13.3)
L' = [B, L], L tridiagonal with diagonal b and off-diagonal a, B the skew matrix
with a above the diagonal: the eigenvalues of L are conserved, and H = 2 tr L².
As t → ∞ the a_k vanish (the particles separate), L tends to the diagonal of its
eigenvalues, so the velocities tend to −2 × the eigenvalues of L(0), in increasing
order along the lattice (particle 1 slowest): the scattering of the lattice.

The equations are generated from the declarations ``toda(n)``
(:mod:`nh_sim.mechanics.systems`: the Lagrangian ½ Σ x_k'² − Σ exp(x_k − x_{k+1}), the
speeds y_k = x_k'), one module per size n in ``TODA_SIZES`` (2 … 8): the number of
particles is the size of the family (``particles``, default 4), ``TodaLattice`` is the
lattice of 4, ``TodaLattice.of_size(n)`` that of n. A module of n particles has
O(n²) lines (its linearisation and DLA step) and takes O(n) s to derive, so the sizes
are those the generated folder ships (test/test_toda.py checks them against the
hand-written equations of test/oracles.py). No inputs, no pose: the joint
``particle_k`` reports x_k and y_k.
"""

from __future__ import annotations

import numpy as np

from nh_sim.mechanics.systems import TODA, TODA_SIZES
from nh_sim.models.base import Outputs, SizeParameter
from nh_sim.models.declared import DeclaredModel
from nh_sim.models.generated import toda_2, toda_3, toda_4, toda_5, toda_6, toda_7, toda_8

GENERATED = dict(zip(TODA_SIZES, (toda_2, toda_3, toda_4, toda_5, toda_6, toda_7, toda_8)))
DECLARATIONS = dict(zip(TODA_SIZES, TODA))


def lattice_names(particles: int) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """(state_names, joint_names) of a lattice of ``particles``."""
    return (DECLARATIONS[particles].state_names,
            tuple(f'particle_{k}' for k in range(1, particles + 1)))


class TodaLattice(DeclaredModel):
    """n particles on a line with exponential nearest-neighbour repulsion (1.13.1)."""

    default_integrator = 'dopri5'  # bench/accuracy.py: more accurate and faster

    name = 'toda'
    size_parameter = SizeParameter('particles', 4, min(TODA_SIZES), max(TODA_SIZES),
                                   'n: the number of particles of the lattice (a generated '
                                   'module per size)')
    size = size_parameter.default
    declaration, generated = DECLARATIONS[size], GENERATED[size]
    state_names, joint_names = lattice_names(size)

    @classmethod
    def sized_attributes(cls, size):
        state_names, joint_names = lattice_names(size)
        return {'state_names': state_names, 'joint_names': joint_names,
                'declaration': DECLARATIONS[size], 'generated': GENERATED[size]}

    def flaschka(self, x) -> tuple[np.ndarray, np.ndarray]:
        """(a_1 … a_{n−1}, b_1 … b_n) of (1.13.2)."""
        x = np.asarray(x, dtype=float)
        n = self.size
        return 0.5 * np.exp(0.5 * (x[:n - 1] - x[1:n])), -0.5 * x[n:]

    def lax_pair(self, x) -> tuple[np.ndarray, np.ndarray]:
        """(L, B) of (1.13.3): L = tridiag(a, b, a), B = a above the diagonal, −a below."""
        a, b = self.flaschka(x)
        lax = np.diag(b) + np.diag(a, 1) + np.diag(a, -1)
        return lax, np.diag(a, 1) - np.diag(a, -1)

    def outputs(self, x) -> Outputs:
        """No pose; the joint particle_k: position x_k, velocity y_k."""
        n = self.size
        return Outputs(joint_positions=tuple(float(v) for v in x[:n]),
                       joint_velocities=tuple(float(v) for v in x[n:]))
