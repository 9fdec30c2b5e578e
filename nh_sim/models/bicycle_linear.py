"""The Whipple bicycle linearised about upright straight running (Meijaard, Papadopoulos,
Ruina & Schwab 2007, Proc. R. Soc. A 463, eq. (3.9)): M q'' + v C1 q' + (g K0 + v² K2) q = f,
q = (roll φ, steer δ), f = (lean torque Tφ, steer torque Tδ).

The matrices come from the module generated from the four-body declaration
:data:`nh_sim.mechanics.systems.WHIPPLE_BICYCLE`
(``nh_sim/models/generated/whipple_bicycle_linear.py``). From them: the state matrix of
x = (φ, δ, φ', δ'), the eigenvalues against the speed, and the speeds where the weave
mode (an oscillation) and the capsize mode (a real one) cross into and out of stability.
Their crossings are the roots of the characteristic polynomial
det(M s² + v C1 s + g K0 + v² K2) = a4 s⁴ + a3 s³ + a2 s² + a1 s + a0: a real eigenvalue
crosses 0 where a0 = 0, a complex pair crosses the imaginary axis where the Hurwitz
determinant a1 a2 a3 − a0 a3² − a4 a1² vanishes; each is found by ``brentq`` in a bracket
where the largest real part of the eigenvalues changes sign.
"""

from __future__ import annotations

import math
from typing import Mapping

import numpy as np

from nh_sim.mechanics.systems import WHIPPLE_BICYCLE
from nh_sim.models.generated import whipple_bicycle_linear as _generated
from nh_sim.models.steady_linear import SteadyLinear

PARAMETERS = WHIPPLE_BICYCLE.parameters
DEFAULTS = {p.name: p.default for p in PARAMETERS}
# the bodies: (name, mass, inertia (xx, yy, zz, xz)); a wheel's zz is its xx
_BODIES = (
    ('rear wheel', 'rear_wheel_mass', ('rear_wheel_inertia_xx', 'rear_wheel_inertia_yy',
                                       'rear_wheel_inertia_xx', None)),
    ('rear frame', 'rear_frame_mass', ('rear_frame_inertia_xx', 'rear_frame_inertia_yy',
                                       'rear_frame_inertia_zz', 'rear_frame_inertia_xz')),
    ('front frame', 'front_frame_mass', ('front_frame_inertia_xx', 'front_frame_inertia_yy',
                                         'front_frame_inertia_zz', 'front_frame_inertia_xz')),
    ('front wheel', 'front_wheel_mass', ('front_wheel_inertia_xx', 'front_wheel_inertia_yy',
                                         'front_wheel_inertia_xx', None)),
)
TRIANGLE_TOLERANCE = 1e-12  # relative: a thin disk has Iyy = 2 Ixx, on the bound


def _symbol(name):
    return next(p.symbol for p in PARAMETERS if p.name == name)


def problem(values: Mapping[str, float]) -> str | None:
    """Why ``values`` (all of :data:`PARAMETERS` by name) is not a bicycle, or None."""
    for p in PARAMETERS:
        value = values[p.name]
        if isinstance(value, bool) or not isinstance(value, (int, float)) \
                or not math.isfinite(value):
            return f'{p.name} ({p.symbol}) must be a finite number, got {value!r}'
        if not p.low <= value <= p.high:
            return f'{p.name} ({p.symbol}) = {value} is outside [{p.low}, {p.high}]'
    for body, mass, inertia in _BODIES:
        if values[mass] <= 0:
            return f'the {body} mass {_symbol(mass)} = {values[mass]} kg is not positive'
        xx, yy, zz, xz = (values[n] if n else 0.0 for n in inertia)
        matrix = np.array([[xx, 0, xz], [0, yy, 0], [xz, 0, zz]], dtype=float)
        moments = np.linalg.eigvalsh(matrix)
        names = ', '.join(_symbol(n) for n in dict.fromkeys(n for n in inertia if n))
        if moments[0] <= 0:
            return (f'the {body} inertia ({names}) is not positive definite: principal '
                    f'moments {moments.tolist()}')
        if moments[0] + moments[1] < moments[2] * (1 - TRIANGLE_TOLERANCE):
            return (f'the {body} inertia ({names}) breaks the triangle inequality: principal '
                    f'moments {moments.tolist()}, the two smallest sum to less than the largest')
    w, r_rear, r_front = values['wheelbase'], values['rear_wheel_radius'], \
        values['front_wheel_radius']
    if r_rear <= 0 or r_front <= 0:
        return f'the wheel radii rR = {r_rear} m, rF = {r_front} m must be positive'
    if w < r_rear + r_front:
        return (f'the front wheel cannot touch the ground beside the rear one: the wheelbase '
                f'w = {w} m is less than rR + rF = {r_rear + r_front} m (the wheels overlap)')
    if abs(values['steer_axis_tilt']) >= 0.5 * math.pi:
        return f'the steer axis tilt λ = {values["steer_axis_tilt"]} rad is not within ±π/2'
    for body, z in (('rear frame', 'rear_frame_com_z'), ('front frame', 'front_frame_com_z')):
        if values[z] >= 0:
            return (f'the {body} mass centre is not above the ground: {_symbol(z)} = '
                    f'{values[z]} m (z points down)')
    return None


class LinearBicycle(SteadyLinear):
    """The benchmark bicycle's linearised equations at one parameter set (validated); its
    state x = (φ, δ, φ', δ'), its inputs f = (Tφ, Tδ)."""

    def __init__(self, **values: float) -> None:
        unknown = sorted(set(values) - set(DEFAULTS))
        if unknown:
            raise ValueError(f'unknown parameter(s) {unknown} for the Whipple bicycle')
        self.parameters = {**DEFAULTS, **values}
        reason = problem(self.parameters)
        if reason is not None:
            raise ValueError(reason)
        m, c1, k0, k2, f = _generated.upright(**self.parameters)
        # the lean and steer torques (the pedal does no work here)
        super().__init__(m, c1, k0, k2, np.array(f, dtype=float)[:, :2],
                         self.parameters['gravity'])

    def characteristic(self, v: float) -> tuple[float, float, float, float, float]:
        """(a4, a3, a2, a1, a0) of det(M s² + v C1 s + g K0 + v² K2)."""
        m, c, k = self.M, v * self.C1, self.gravity * self.K0 + v * v * self.K2

        def mixed(p, q):  # the coefficient of det(P + Q) bilinear in P and Q
            return p[0, 0] * q[1, 1] + p[1, 1] * q[0, 0] - p[0, 1] * q[1, 0] - p[1, 0] * q[0, 1]
        return (np.linalg.det(m), mixed(m, c), mixed(m, k) + np.linalg.det(c), mixed(c, k),
                np.linalg.det(k))

    def hurwitz(self, v: float) -> float:
        a4, a3, a2, a1, a0 = self.characteristic(v)
        return a1 * a2 * a3 - a0 * a3 * a3 - a4 * a1 * a1

    def crossings(self, speeds=np.linspace(0.01, 10.0, 1000), xtol=1e-14):
        """[(speed, kind)]: where an eigenvalue's real part changes sign on ``speeds``,
        kind 'weave' (a complex pair) or 'capsize' (a real eigenvalue), refined by brentq."""
        from scipy.optimize import brentq  # here: importing scipy.optimize costs every start 0.5 s
        found = []
        for (a, fa), (b, fb) in self.brackets(speeds):
            near = self.eigenvalues(a if abs(fa) < abs(fb) else b)
            crossing = near[np.argmin(abs(near.real))]
            if abs(crossing.imag) > 0:
                found.append((brentq(self.hurwitz, a, b, xtol=xtol), 'weave'))
            else:
                found.append((brentq(lambda v: self.characteristic(v)[4], a, b, xtol=xtol),
                              'capsize'))
        return found

    def self_stable(self) -> tuple[float, float]:
        """(weave speed, capsize speed): the speeds between which every eigenvalue has a
        negative real part (Meijaard et al. 2007, §5)."""
        crossings = self.crossings()
        weave = [v for v, kind in crossings if kind == 'weave']
        capsize = [v for v, kind in crossings if kind == 'capsize']
        if not weave or not capsize:
            raise ValueError(f'no self-stable band below 10 m/s: crossings {crossings}')
        return weave[0], capsize[0]
