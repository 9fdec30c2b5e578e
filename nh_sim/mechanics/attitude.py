"""Declarations with attitudes on SO(3) and affine constraints (plain data, no sympy).

An :class:`Attitude` is a coordinate kind: a unit quaternion P = (w, x, y, z), body to
space (the convention of ``geometry_msgs/Quaternion`` and of :mod:`nh_sim.rotations`),
whose velocities are the body angular velocity Ω (``frame='body'``, Ṗ = P Ω̂, the
quaternion rate ½ P ⊗ (0, Ω)) or the spatial one ω (``frame='spatial'``, Ṗ = ω̂ P,
½ (0, ω) ⊗ P). The other frame's velocity (ω = R Ω or Ω = Rᵀ ω) and the entries
``<matrix>_ij`` of the rotation matrix R(P) are names the expressions may use. The
quaternion's norm is kept by projection: the models normalise it after every step
(:class:`nh_sim.models.attitude.AttitudeModel`); the vector fields are tangent to the
unit sphere, so the exact flow keeps |P| = 1 and the projection only removes the
integrator's error.

The velocities v of an :class:`AttitudeDeclaration` are the ordinary q' and the
angular velocities; T(q, v) may have terms of degree 2, 1 and 0 in v (gyroscopic,
rotating frames); each constraint is affine, A(q) v + b(q) = 0. A ``timed``
declaration's expressions may use the time ``t`` (A(q, t) v + b(q, t) = 0, a plate
turning at a rate Ω̃(t)): its state ends with t itself (t' = 1), so that every generated
closure is a function of the state alone. The equations are derived by
:mod:`nh_sim.mechanics.derive_attitude`.
"""


from __future__ import annotations

import dataclasses

from nh_sim.mechanics.declaration import Declaration

FRAMES = ('body', 'spatial')


@dataclasses.dataclass(frozen=True)
class Attitude:
    """An attitude on SO(3): the quaternion's names, the rotation matrix's name (its
    entries ``<matrix>_ij``, i, j = 1..3), the body (Ω) and spatial (ω) angular
    velocities' names, and which of them are the velocities (``frame``)."""

    quaternion: tuple[str, str, str, str] = ('q_w', 'q_x', 'q_y', 'q_z')
    matrix: str = 'R'
    body: tuple[str, str, str] = ('Omega1', 'Omega2', 'Omega3')
    spatial: tuple[str, str, str] = ('omega1', 'omega2', 'omega3')
    frame: str = 'body'

    @property
    def velocities(self) -> tuple[str, str, str]:
        return self.body if self.frame == 'body' else self.spatial

    @property
    def entries(self) -> tuple[str, ...]:
        """The names of R's entries, row by row."""
        return tuple(f'{self.matrix}_{i}{j}' for i in (1, 2, 3) for j in (1, 2, 3))

    def matrix_of(self, quaternion) -> list:
        """R(P) row by row, of the quaternion's components (P of unit norm)."""
        w, x, y, z = quaternion
        return [1 - 2 * (y**2 + z**2), 2 * (x * y - w * z), 2 * (x * z + w * y),
                2 * (x * y + w * z), 1 - 2 * (x**2 + z**2), 2 * (y * z - w * x),
                2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x**2 + y**2)]

    def definitions(self) -> tuple[tuple[str, str], ...]:
        """The other frame's velocity: ω = R Ω or Ω = Rᵀ ω."""
        r = self.matrix
        if self.frame == 'body':
            return tuple((self.spatial[i - 1], ' + '.join(
                f'{r}_{i}{j}*{self.body[j - 1]}' for j in (1, 2, 3))) for i in (1, 2, 3))
        return tuple((self.body[j - 1], ' + '.join(
            f'{r}_{i}{j}*{self.spatial[i - 1]}' for i in (1, 2, 3))) for j in (1, 2, 3))


@dataclasses.dataclass(frozen=True)
class AttitudeDeclaration(Declaration):
    """A :class:`~nh_sim.mechanics.declaration.Declaration` with attitudes. Its
    ``coordinates`` are the ordinary ones; the state is those, each attitude's
    quaternion, then the speeds. ``constraints`` may be affine in the velocities and
    ``kinetic`` may have terms linear in them."""

    attitudes: tuple[Attitude, ...] = ()
    order: tuple[str, ...] = ()  # the state's names in another order (default: as above)
    timed: bool = False  # the expressions may use t; the state ends with t (t' = 1)
    # definitions of the configuration kept whole through the derivation (functions of
    # the symbols they use, differentiated by the chain rule) and written out only in
    # the end: a contact point of the attitude, whose derivatives written out would swell
    kept: tuple[str, ...] = ()
    # definitions the generated module evaluates at a state (its closure ``reported``):
    # what a model publishes besides the state (a contact point, a height)
    reported: tuple[str, ...] = ()
    # the fused steps to generate, by integrator: 'rk4' (rk4_step), 'dopri5' and 'dop853'
    # (dopri5_pair, dop853_pair); the models step the others by the generic ones over the
    # generated rates (interpreted, faster where the rates are long)
    fused: tuple[str, ...] = ('rk4', 'dopri5')

    @property
    def velocities(self) -> tuple[str, ...]:
        return tuple(f'{c}_dot' for c in self.coordinates) + tuple(
            name for attitude in self.attitudes for name in attitude.velocities)

    @property
    def quaternions(self) -> tuple[str, ...]:
        return tuple(name for attitude in self.attitudes for name in attitude.quaternion)

    @property
    def chart_names(self) -> tuple[str, ...]:
        """The coordinates, the quaternions, the speeds (and t if ``timed``): the state in
        the derivation's order."""
        return self.coordinates + self.quaternions + tuple(name for name, _ in self.speeds) \
            + (('t',) if self.timed else ())

    @property
    def state_names(self) -> tuple[str, ...]:
        return self.order or self.chart_names

    def quaternion_slices(self) -> tuple[slice, ...]:
        """Where each attitude's quaternion is in the state (its components in a row)."""
        starts = [self.state_names.index(a.quaternion[0]) for a in self.attitudes]
        return tuple(slice(start, start + 4) for start in starts)
