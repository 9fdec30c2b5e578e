"""The energies, constraints and steady-motion linearisation of a
:class:`~nh_sim.mechanics.bodies.BodiesDeclaration`, derived with sympy.physics.mechanics.

Development/test-time only, as :mod:`nh_sim.mechanics.derive`. :class:`Kinematics`
builds the frames (``ReferenceFrame.orient_axis`` along each rotation sequence, the
angular velocity Σ θ_k' a_k of its axes a_k), the points (positions in ground
components, velocities ∂r/∂q q'), the bodies (T = Σ ½ m v_G² + ½ ω·I·ω),
V = −Σ m g·r_G, and each wheel's contact: the rim point P = C + r d, d the unit vector
of the wheel plane along the gravity n (d = (n − (n·a) a)/√(1 − (n·a)²), a the axle),
its height f(q) = n·r_P − 0 and the velocity of the material point there,
v_C + ω × (r d), whose two components along the plane are the no-slip rows.

:func:`linearise` linearises the Lagrange–d'Alembert equations
E(q, q', q'') = d/dt ∂T/∂q' − ∂T/∂q + ∂V/∂q − Q = Cᵀ λ, C(q) q' = 0 (the no-slip rows
and the holonomic gradients ∂f/∂q) about a steady motion q = q₀ + w t, along which E
and C do not change (w moves only coordinates they do not depend on). There
E(q₀, w, 0) = C₀ᵀ λ₀ (the steady contact forces), and with B(q) the admissible velocities
(C B = 0) the perturbation of Bᵀ(E − Q) = 0 is

    B₀ᵀ [M₀ δq'' + E_q' δq' + (E_q − Λ) δq − Q_u δu] = 0,   Λ = ∂(Cᵀ λ₀)/∂q

(δBᵀ E₀ = −B₀ᵀ δCᵀ λ₀ since δC B₀ + C₀ δB = 0), with the perturbations admissible:
f_q δq = 0 fixes the dependent coordinates, C₀ δq' + D δq = 0 and C₀ δq'' + D δq' = 0,
D = ∂(C w)/∂q, the dependent rates. E_q' = (∂M/∂q·w) + J − Jᵀ with J = ∂(M w)/∂q, and
E_q = ∂/∂q [(∂(M w)/∂q) w − ∂T(q, w)/∂q + ∂V/∂q]; (∂(M w)/∂q) w and ∂M/∂q·w vanish,
since T does not depend on the coordinates w moves. Everything is evaluated at q₀ right
after it is differentiated, so the sizes stay those of the kinematics.
"""

from __future__ import annotations

import dataclasses
import functools
import random

import sympy as sp
from sympy.physics import mechanics as me

from nh_sim.mechanics.bodies import AXES, GROUND, ORIGIN, BodiesDeclaration, Steady
from nh_sim.mechanics.derive import parser


class Kinematics:
    """The sympy kinematics of a declaration: frames, point positions, bodies, contacts."""

    def __init__(self, declaration: BodiesDeclaration):
        self.declaration = d = declaration
        speeds = [s.speed for s in d.steady]
        self.parse, symbols = parser(d, extra=speeds, real=False)
        self.q = [symbols[c] for c in d.coordinates]
        self.q_dot = [symbols[v] for v in d.velocities]
        self.parameters = [symbols[p.symbol] for p in d.parameters]
        self.inputs = [symbols[f'u_{name}'] for name in d.input_names]
        self.symbols = symbols
        self.ground = me.ReferenceFrame(GROUND)
        self.frames = {GROUND: self.ground}
        self.omega = {GROUND: me.Vector(0)}
        for frame in d.frames:
            self._frame(frame)
        self.positions = {ORIGIN: sp.zeros(3, 1)}
        for point in d.points:
            offset = [self.parse(e, f'point {point.name}') for e in point.offset]
            axes = self._frame_named(point.frame, f'point {point.name}')
            vector = sum((c * getattr(axes, a) for c, a in zip(offset, AXES)), me.Vector(0))
            base = self._position(point.base, f'point {point.name}')
            self.positions[point.name] = base + vector.to_matrix(self.ground)
        self.gravity = sp.Matrix([self.parse(e, 'the gravity') for e in d.gravity])
        self.body_terms = [self._body_terms(body) for body in d.bodies]
        self.kinetic = (sp.Matrix(self.q_dot).T * self.momentum(self.q_dot))[0] / 2
        self.potential = -sp.Add(*(self.parse(b.mass, f'body {b.name}: its mass')
                                   * (self.gravity.T * self.positions[b.mass_centre])[0]
                                   for b in d.bodies))
        rows, heights = [], []
        for wheel in d.wheels:
            height, slip = self._contact(wheel)
            rows += slip
            if wheel.dependent:
                heights.append((wheel.dependent, height))
            elif not self._vanishes(height):
                raise ValueError(f'{d.name}: the wheel of {wheel.body} leaves the ground '
                                 'as the coordinates move: name the coordinate its contact '
                                 'fixes (dependent)')
        heights += [(name, self.parse(text, f'the holonomic constraint on {name}'))
                    for name, text in d.holonomic]
        unknown = [name for name, _ in heights if name not in d.coordinates]
        if unknown:
            raise ValueError(f'{d.name}: {unknown} are not coordinates')
        self.holonomic = heights
        gradients = [[sp.diff(f, c) for c in self.q] for _, f in heights]
        self.slip = sp.Matrix(rows) if rows else sp.zeros(0, len(self.q))
        self.constraint = self.slip.col_join(sp.Matrix(gradients)) if gradients else self.slip

    def _frame_named(self, name, what):
        if name not in self.frames:
            raise ValueError(f'{self.declaration.name}: {what}: no frame {name!r}')
        return self.frames[name]

    def _position(self, name, what):
        if name not in self.positions:
            raise ValueError(f'{self.declaration.name}: {what}: no point {name!r} before it')
        return self.positions[name]

    def rate(self, expression):
        """d/dt of a function of the coordinates: Σ ∂e/∂q_i q_i'."""
        return sum((sp.diff(expression, c) * v for c, v in zip(self.q, self.q_dot)), 0)

    def _frame(self, frame):
        current = self._frame_named(frame.parent, f'frame {frame.name}')
        omega = self.omega[frame.parent]
        for k, (axis, text) in enumerate(frame.rotations):
            angle = self.parse(text, f'frame {frame.name}: an angle')
            if isinstance(axis, str):
                if axis not in AXES:
                    raise ValueError(f'{self.declaration.name}: frame {frame.name}: the axis '
                                     f'{axis!r} is not one of {AXES}')
                vector = getattr(current, axis)
            else:
                vector = sum((self.parse(c, f'frame {frame.name}: an axis') * getattr(current, a)
                              for c, a in zip(axis, AXES)), me.Vector(0))
            last = k == len(frame.rotations) - 1
            turned = me.ReferenceFrame(frame.name if last else f'{frame.name}_{k}')
            turned.orient_axis(current, vector, angle)
            omega = omega + self.rate(angle) * vector
            current = turned
        current.set_ang_vel(self.ground, omega)
        self.frames[frame.name] = current
        self.omega[frame.name] = omega

    def velocity(self, position):
        """Ground components of the velocity of a point at ``position`` (ground components)."""
        return position.jacobian(self.q) * sp.Matrix(self.q_dot)

    def _body_terms(self, body):
        """(m, ∂v_G/∂q', ∂ω/∂q', I): v_G in ground components, ω in the components of the
        inertia's frame, so that T = ½ m v_G·v_G + ½ ω·I·ω."""
        what = f'body {body.name}'
        self._frame_named(body.frame, what)
        axes = self._frame_named(body.inertia_frame or body.frame, what)
        translation = self._position(body.mass_centre, what).jacobian(self.q)
        xx, yy, zz, xy, yz, zx = (self.parse(e, f'{what}: its inertia') for e in body.inertia)
        inertia = sp.Matrix([[xx, xy, zx], [xy, yy, yz], [zx, yz, zz]])
        rotation = self.omega[body.frame].to_matrix(axes).jacobian(self.q_dot)
        return self.parse(body.mass, f'{what}: its mass'), translation, rotation, inertia

    def inertia_forces(self):
        """h(q, q') of M(q) q'' + h = Q: the generalised inertia forces at q'' = 0 and ∂V/∂q.

        Body by body (Kane's form of d/dt ∂T/∂q' − ∂T/∂q): m Jvᵀ (J̇v q') for the mass
        centre and Jωᵀ (I (J̇ω q') + Ω × I ω) for the rotation, ω = Jω q' in the
        components of the frame F that the inertia is constant in, Ω that frame's angular
        velocity (ω itself when F is the body's frame), J̇ q' = Σ_j ∂(J q')/∂q_j q_j'."""
        rates = sp.Matrix(self.q_dot)
        force = sp.Matrix([sp.diff(self.potential, c) for c in self.q])
        for body, (m, jv, jw, inertia) in zip(self.declaration.bodies, self.body_terms):
            axes = self.frames[body.inertia_frame or body.frame]
            velocity, omega = jv * rates, jw * rates
            frame_rate = self.omega[body.inertia_frame or body.frame].to_matrix(axes)
            momentum = inertia * omega
            force += m * jv.T * (velocity.jacobian(self.q) * rates)
            force += jw.T * (inertia * (omega.jacobian(self.q) * rates)
                             + frame_rate.cross(momentum))
        return force

    def momentum(self, rates):
        """M(q) q' at q' = ``rates`` (columns of them): Σ m Jvᵀ Jv q' + Jωᵀ I Jω q'."""
        rates = sp.Matrix(rates)
        return sum((m * jv.T * (jv * rates) + jw.T * (inertia * (jw * rates))
                    for m, jv, jw, inertia in self.body_terms), sp.zeros(len(self.q), rates.shape[1]))

    def _contact(self, wheel):
        """(height of the contact point, its two no-slip rows A_i(q))."""
        what = f'the wheel of {wheel.body}'
        body = {b.name: b for b in self.declaration.bodies}.get(wheel.body)
        if body is None:
            raise ValueError(f'{self.declaration.name}: {what}: no such body')
        if wheel.axle not in AXES:
            raise ValueError(f'{self.declaration.name}: {what}: the axle {wheel.axle!r} is not '
                             f'one of {AXES}')
        if any(e != 0 for e in self.gravity[:2]) or self.gravity[2] == 0:
            raise ValueError(f'{self.declaration.name}: a wheel needs the gravity along z')
        sign = sp.sign(self.gravity[2].xreplace(self.defaults()))
        frame = self.frames[body.frame]
        axle = getattr(frame, wheel.axle).to_matrix(self.ground)
        down = sp.Matrix([0, 0, sign])
        along = (down.T * axle)[0]
        radius = self.parse(wheel.radius, f'{what}: its radius')
        offset = radius * (down - along * axle) / sp.sqrt(1 - along**2)
        centre = self._position(wheel.centre, what)
        contact = centre + offset
        omega = self.omega[body.frame].to_matrix(self.ground)
        material = self.velocity(centre) + omega.cross(offset)
        rows = [[sp.diff(material[i], v) for v in self.q_dot] for i in (0, 1)]
        return sign * contact[2], rows

    def defaults(self):
        """The parameters' symbols at their default values."""
        return {self.symbols[p.symbol]: p.default for p in self.declaration.parameters}

    def _vanishes(self, expression, samples=5):
        """Whether a function of the coordinates and parameters is 0 (at random points)."""
        rng = random.Random(0)
        for _ in range(samples):
            point = {**self.defaults(), **{c: rng.uniform(-1, 1) for c in self.q}}
            if abs(complex(expression.xreplace(point).evalf())) > 1e-12:
                return False
        return True


@functools.lru_cache(maxsize=None)
def kinematics(declaration: BodiesDeclaration) -> Kinematics:
    return Kinematics(declaration)


@dataclasses.dataclass
class Linearisation:
    """M z'' + C z' + K z = F u in the perturbed coordinates z at a steady motion; C is
    v C1 and K is g K0 + v² K2 when the speed is v (``speed``) and g scales the gravity."""

    steady: Steady
    speed: sp.Symbol
    mass: sp.Matrix
    damping: sp.Matrix
    stiffness: sp.Matrix
    inputs: sp.Matrix

    def split(self, gravity: sp.Symbol):
        """(M, C1, K0, K2): C = v C1, K = g K0 + v² K2."""
        v = self.speed
        at_rest = {v: 0}
        c1 = self.damping.diff(v).xreplace(at_rest)
        k0 = self.stiffness.xreplace(at_rest).diff(gravity)
        k2 = (self.stiffness.diff(v, 2) / 2).xreplace(at_rest)
        return self.mass, c1, k0, k2


def linearise(declaration: BodiesDeclaration, steady: Steady) -> Linearisation:
    """The linearised equations of ``declaration`` about ``steady`` (module docstring)."""
    k = kinematics(declaration)
    q, q_dot, n = k.q, k.q_dot, len(k.q)
    index = {c: i for i, c in enumerate(declaration.coordinates)}
    speed = k.symbols[steady.speed]
    point = {c: 0 for c in q}
    point.update({k.symbols[c]: k.parse(e, f'{steady.name}: {c}') for c, e in steady.coordinates})

    def at(e):
        return e.xreplace(point) if isinstance(e, sp.MatrixBase) else sp.sympify(e).xreplace(point)

    independent = []
    for name, text in declaration.speeds:
        rate = k.parse(text, f'the speed {name}')
        if rate not in q_dot:
            raise ValueError(f'{declaration.name}: the speed {name} must be a coordinate\'s '
                             'rate to linearise')
        independent.append(q_dot.index(rate))
    dependent = [i for i in range(n) if i not in independent]
    constraint = k.constraint
    if constraint.shape[0] != len(dependent):
        raise ValueError(f'{declaration.name}: {constraint.shape[0]} constraints and '
                         f'{len(independent)} speeds for {n} coordinates')
    c0 = at(constraint)
    c_i, c_d = c0[:, independent], c0[:, dependent]
    solve = c_d.LUsolve

    # the steady rates w: the given independent ones, the dependent from C₀ w = 0
    given = dict.fromkeys(independent, sp.Integer(0))
    for name, text in steady.rates:
        given[index[name]] = k.parse(text, f'{steady.name}: the rate of {name}')
    w = sp.zeros(n, 1)
    for i in independent:
        w[i] = given[i]
    rest = -solve(c_i * sp.Matrix([given[i] for i in independent]))
    for j, i in enumerate(dependent):
        w[i] = sp.simplify(rest[j])
    on_w = dict(zip(q_dot, w))
    moving = [q[i] for i in range(n) if w[i] != 0]
    kinetic = k.kinetic
    if any(kinetic.has(c) or constraint.has(c) or k.potential.has(c) for c in moving):
        raise ValueError(f'{declaration.name}: {steady.name} moves coordinates the equations '
                         'depend on: not a steady motion')

    # T does not depend on the coordinates that w moves, so (∂p/∂q) w = 0 and
    # E(q, w, 0) = −∂T(q, w)/∂q + ∂V/∂q
    momentum_w = k.momentum(w)  # M(q) w
    kinetic_w = (w.T * momentum_w)[0] / 2
    mass = at(k.momentum(sp.eye(n)))
    steady_force = sp.Matrix([sp.diff(k.potential - kinetic_w, c) for c in q])
    jac = at(momentum_w.jacobian(q))
    e_rate = jac - jac.T  # ∂E/∂q'
    e_position = at(steady_force.jacobian(q))  # ∂E/∂q
    steady_force = at(steady_force)  # E₀

    # the steady constraint forces: C_dᵀ λ₀ = E₀ on the dependent rows, the rest checked
    multipliers = c_d.T.LUsolve(steady_force[dependent, :])
    placeholders = sp.symbols(f'_lambda0:{constraint.shape[0]}')
    weighted = constraint.T * sp.Matrix(placeholders)
    reaction = at(weighted.jacobian(q)).xreplace(dict(zip(placeholders, multipliers)))
    drift = at((constraint * w).jacobian(q))  # D

    # admissible perturbations: δq = P ζ, δq' = B σ + W δq, δq'' = B σ' + W δq'
    held = [index[name] for name, _ in k.holonomic]
    free = [i for i in range(n) if i not in held]
    holonomic_rows = c0[k.slip.shape[0]:, :]
    fixed = -holonomic_rows[:, held].LUsolve(holonomic_rows[:, free]) if held \
        else sp.zeros(0, len(free))
    p = sp.zeros(n, len(free))
    for j, i in enumerate(free):
        p[i, j] = 1
    for r, i in enumerate(held):
        p[i, :] = fixed[r, :]
    basis = sp.zeros(n, len(independent))
    for j, i in enumerate(independent):
        basis[i, j] = 1
    b_dependent = -solve(c_i)
    lift = sp.zeros(n, n)
    lift_dependent = -solve(drift)
    for r, i in enumerate(dependent):
        basis[i, :] = b_dependent[r, :]
        lift[i, :] = lift_dependent[r, :]
    stiffness_q = e_position - reaction
    mass_r = basis.T * mass * basis
    damping_r = basis.T * (mass * lift * basis + e_rate * basis)
    stiffness_r = basis.T * (mass * lift * lift * p + e_rate * lift * p + stiffness_q * p)
    works = sp.Matrix([[sp.diff(k.parse(t, f'the input {name}'), v) for v in q_dot]
                       for name, t in declaration.inputs]) if declaration.inputs \
        else sp.zeros(0, n)
    inputs_r = basis.T * at(works.T)

    rows = [independent.index(index[c]) for c in steady.perturbed]
    columns = [free.index(index[c]) for c in steady.perturbed]
    numbers = {**k.defaults(), speed: 1.7}  # the checks: at the defaults, a generic speed
    _check_zero(steady_force[independent, :] - c_i.T * multipliers, numbers,
                f'{declaration.name}: {steady.name} is not a steady motion without forces')
    for matrix, inside in ((mass_r, rows), (damping_r, rows), (stiffness_r, columns)):
        others = [j for j in range(matrix.shape[1]) if j not in inside]
        _check_zero(matrix[rows, others], numbers, f'{declaration.name}: at {steady.name} '
                    f'the perturbed coordinates {steady.perturbed} are coupled to the others')
    return Linearisation(steady, speed, mass_r[rows, rows], damping_r[rows, rows],
                         stiffness_r[rows, columns], inputs_r[rows, :])


def _check_zero(matrix, numbers, reason, tolerance=1e-9):
    values = [float(e.xreplace(numbers)) for e in matrix]
    if any(abs(e) > tolerance for e in values):
        raise ValueError(f'{reason}: {values}')
