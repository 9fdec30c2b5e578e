"""The rattleback (Bloch, Nonholonomic Mechanics and Control, §1.12).

A convex rigid body of mass m rolling without slipping on a horizontal plane. The
body frame has its origin at the centre of mass G and its axes along the geometric
axes of the surface (z up when the body rests); the inertia tensor about G in that
frame is m [[A, D, 0], [D, B, 0], [0, 0, C]]: the product D turns the principal axes
of inertia away from the geometric axes in the a–b plane, which is what makes the
body a rattleback. The text's Lagrangian (§1.12) is

    L = ½ ωᵀ I ω + ½ m |v_G|² − m g z_G,

with the rolling constraint that the material point of the body at the contact point
P has zero velocity,

    v_G + ω × r = 0,                                                  (rolling)

r = P − G in the body frame. The contact point (ξ, η, ζ) of the text is the point of
the surface whose outward normal is −γ, γ the upward vertical in the body frame
(γ' = γ × ω): r = r(γ) for a convex surface, and z_G = −γ · r. Two surfaces
(the parameter ``shape`` of rattleback_sim, :data:`SHAPES`):

* an ellipsoid of semi-axes (a, b, c) whose centre is ``com_offset`` h above G:
  r = (0, 0, h) − G γ/√(γᵀ G γ), G = diag(a², b², c²);
* a paraboloid z = −d + ½(κ1 x² + κ2 y²) (curvatures κ1, κ2 at its vertex, the
  vertex d below G): r = (−γ1/(κ1 γ3), −γ2/(κ2 γ3), −d + ½(κ1 r1² + κ2 r2²)).

The equations are generated from the declarations ``RATTLEBACK`` and
``RATTLEBACK_PARABOLOID`` (:mod:`nh_sim.mechanics.systems`): Hamel's equations on
SO(3) with the horizontal rolling constraints, the height z_G(γ) eliminated, the
contact point kept whole through the derivation and R's orthogonality used. They are
the balance of angular momentum about the contact point (Kane and Levinson 1982;
Garcia and Hubbard 1988), in the body frame,

    [I + m(|r|² 𝟙 − r rᵀ)] ω' = −ω × Iω + m r × (r' × ω + ω × (r × ω) + g γ),   (Euler)

r' = (∂r/∂γ)(γ × ω), which test/oracles.py writes by hand (test/test_declared.py
compares them at 1000 random states and parameter sets, test/test_rattleback.py
against a Newton–Euler solve). The energy E = ½ ωᵀ I ω + ½ m |r × ω|² − m g γ · r is
conserved (Proposition 1.3.3, the constraint is ideal and there is no sliding). With
the defaults a spin of −5 rad/s about the vertical reverses within about 4 s,
+5 rad/s only after about 22 s (without dissipation both directions keep reversing).

State ``[q_w, q_x, q_y, q_z, omega_1, omega_2, omega_3, x, y]``: the attitude
quaternion q (body to space, normalised after every step), the body angular velocity
ω, and the horizontal position (x, y) of G, moved by (x', y') = horizontal part of
q (r × ω) q*. The height of G is z_G.
"""

from __future__ import annotations

import math

import numpy as np

from nh_sim import rotations
from nh_sim.mechanics.systems import (RATTLEBACK, RATTLEBACK_COM_OFFSET,
                                      RATTLEBACK_INERTIA_PER_MASS, RATTLEBACK_PARABOLOID,
                                      RATTLEBACK_PRODUCT_PER_MASS, RATTLEBACK_SEMI_AXES)
from nh_sim.models.attitude import AttitudeModel
from nh_sim.models.base import Outputs, PhysicalParameter
from nh_sim.models.generated import rattleback as ellipsoid_equations
from nh_sim.models.generated import rattleback_paraboloid as paraboloid_equations

MINIMUM_COS_TILT = 0.05  # the paraboloid's contact point runs off to infinity as γ3 → 0


def _common_parameters():
    return (
        PhysicalParameter('mass', 1.0, 1e-6, 1e6, 'm: mass (kg)'),
        PhysicalParameter('inertia_per_mass', RATTLEBACK_INERTIA_PER_MASS, 1e-12, 1e6,
                          '(A, B, C): moments of inertia about the centre of mass along '
                          'the geometric axes, per unit mass (m^2)'),
        PhysicalParameter('product_per_mass', RATTLEBACK_PRODUCT_PER_MASS, -1e6, 1e6,
                          'D: the product of inertia I_12 / m in the a-b plane (m^2)'),
        PhysicalParameter('gravity', 9.81, 0.0, 1e3, 'g (m/s^2)'),
    )


def inertia_problem(values):
    """Why (A, B, C, D) per mass is not the inertia of a body, or None."""
    a, b, c = values['inertia_per_mass']
    d = values['product_per_mass']
    if not (a * b > d * d and a + b >= c * (1 - 1e-12) and a + c >= b * (1 - 1e-12)
            and b + c >= a * (1 - 1e-12)):
        return ('inertia_per_mass and product_per_mass must be the inertia of a body: '
                'positive definite, each principal moment at most the sum of the others')
    return None


class Rattleback(AttitudeModel):
    """The rattleback on an ellipsoid; defaults: the set of Kane and Levinson (1982)."""

    # bench/accuracy.py: over the demo's 10 s, 2e-7 (RK4 at 1 ms: 0.39) in 58 ms of CPU a
    # simulated second (RK4 at 1 ms: 19; dopri5 needs 1e-12 and 179 ms for 2e-7): the spin
    # reversal amplifies local errors some 1e4-fold, and DOP853 pays at tight tolerances
    default_integrator = 'dop853'
    default_tolerance = (1e-11, 1e-11)

    name = 'rattleback'
    shape = 'ellipsoid'
    declaration = RATTLEBACK
    generated = ellipsoid_equations
    generated_functions = AttitudeModel.generated_functions + ('reported',)
    parameters = _common_parameters() + (
        PhysicalParameter('semi_axes', RATTLEBACK_SEMI_AXES, 1e-6, 1e3,
                          '(a, b, c): semi-axes of the ellipsoid along the body axes (m)'),
        PhysicalParameter('com_offset', RATTLEBACK_COM_OFFSET, -1e3, 1e3,
                          'h: the ellipsoid centre lies h above the centre of mass (m)'),
    )
    state_names = RATTLEBACK.state_names
    input_names = ()

    @classmethod
    def consistency_problem(cls, values):
        a, b, c = values['semi_axes']
        if not abs(values['com_offset']) < c:
            return 'com_offset needs |h| < c: the centre of mass inside the body'
        return inertia_problem(values)

    def declared_values(self):
        return [self.mass, *self.inertia_per_mass, self.product_per_mass, self.gravity,
                *self.semi_axes, self.com_offset]

    @property
    def inertia_matrix(self) -> np.ndarray:
        """I about G in the body frame (kg m²)."""
        a, b, c = self.inertia_per_mass
        d = self.product_per_mass
        return self.mass * np.array([[a, d, 0.0], [d, b, 0.0], [0.0, 0.0, c]])

    @property
    def drawn_ellipsoid(self) -> tuple[tuple[float, float, float], float]:
        """(semi-axes, height of its centre above G) of the ellipsoid that draws the body."""
        return self.semi_axes, self.com_offset

    def contact_point(self, x) -> np.ndarray:
        """r: the contact point relative to G in the body frame (generated)."""
        return np.array(self._equations.reported(x)[:3])

    def height(self, x) -> float:
        """z_G = −γ · r: the height of the centre of mass above the plane (m)."""
        return float(self._equations.reported(x)[3])

    def centre_velocity(self, x) -> np.ndarray:
        """v_G = r × ω in the body frame (rolling)."""
        return np.array(self._equations.reported(x)[4:])

    def contact_velocity(self, x) -> np.ndarray:
        """The velocity of the material point of the body at the contact, v_G + ω × r (body
        frame): zero on the constraint, whatever the state."""
        *r, _, v1, v2, v3 = self._equations.reported(x)
        return np.array((v1, v2, v3)) + np.cross(np.asarray(x[4:7], dtype=float), r)

    @staticmethod
    def vertical(q) -> np.ndarray:
        """γ: the space z axis in body coordinates (the third row of the rotation)."""
        w, x, y, z = q[:4]
        return np.array((2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)))

    def yaw_rate(self, x) -> float:
        """γ · ω: the angular velocity about the vertical (rad/s)."""
        return float(self.vertical(x) @ np.asarray(x[4:7], dtype=float))

    def outputs(self, x) -> Outputs:
        """Odometry of G: position (x, y, z_G), the attitude q, the body twist (v_G, ω)."""
        *_, height, v1, v2, v3 = self._equations.reported(x)
        return Outputs(position=(float(x[7]), float(x[8]), float(height)),
                       orientation=rotations.normalised(tuple(float(v) for v in x[:4])),
                       linear_velocity=(float(v1), float(v2), float(v3)),
                       angular_velocity=tuple(float(v) for v in x[4:7]))


class ParaboloidRattleback(Rattleback):
    """The rattleback on a paraboloid; defaults: the osculating paraboloid at the bottom
    of the Kane–Levinson ellipsoid (κ1 = c/a², κ2 = c/b², d = c − h)."""

    name = 'rattleback_paraboloid'
    shape = 'paraboloid'
    declaration = RATTLEBACK_PARABOLOID
    generated = paraboloid_equations
    parameters = _common_parameters() + (
        PhysicalParameter('curvatures', tuple(p.default for p in
                                              RATTLEBACK_PARABOLOID.parameters[-3:-1]),
                          1e-6, 1e6, '(kappa_1, kappa_2): curvatures of the surface at its '
                          'vertex along the body axes 1, 2 (1/m)'),
        PhysicalParameter('vertex_depth', RATTLEBACK_PARABOLOID.parameters[-1].default, 0.0,
                          1e3, 'd: the vertex of the paraboloid lies d below the centre of '
                          'mass (m)'),
    )

    @classmethod
    def consistency_problem(cls, values):
        return inertia_problem(values)

    def declared_values(self):
        return [self.mass, *self.inertia_per_mass, self.product_per_mass, self.gravity,
                *self.curvatures, self.vertex_depth]

    @property
    def drawn_ellipsoid(self):
        """The ellipsoid with the same vertex and curvatures whose centre is d above G
        (semi-axes (√(2d/κ1), √(2d/κ2), 2d)): the Kane–Levinson ellipsoid by default."""
        d = self.vertex_depth
        return (math.sqrt(2 * d / self.curvatures[0]), math.sqrt(2 * d / self.curvatures[1]),
                2 * d), d

    def fault(self, x):
        gamma3 = self.vertical(x)[2]
        if gamma3 < MINIMUM_COS_TILT:
            angle = math.degrees(math.acos(max(gamma3, -1.0)))
            return (f'tipped over: the body axis 3 is {angle:.0f} deg from the vertical '
                    '(the paraboloid has no contact point there)')
        return None


SHAPES = {'ellipsoid': Rattleback, 'paraboloid': ParaboloidRattleback}
