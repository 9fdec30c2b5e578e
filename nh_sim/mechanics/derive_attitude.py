"""The equations of an :class:`~nh_sim.mechanics.attitude.AttitudeDeclaration`, with sympy.

With the chart speeds s = S(q) v, the constraints A(q) v + b(q) = 0 fix
v = B(q) s + v₀(q), and Hamel's equations (Euler–Poincaré for an attitude) with the
multipliers projected out (Bᵀ Aᵀ = 0) are

    Bᵀ M B s' = Bᵀ (X[L] + C(v)ᵀ p + Q − ∂𝓡/∂v − D p),   p = ∂L/∂v at v = B s + v₀,

X_j the vector field of v_j (∂/∂q_j for an ordinary coordinate; ½ P ⊗ e_j, resp.
½ e_j ⊗ P, on the quaternion, R ê_j resp. ê_j R on R's entries), X[L] = (X_j L) at
fixed v, C(v)ᵀ p the term of the brackets [X_i, X_j] = c^k_ij X_k: p_Ω × Ω for body
velocities, ω × p_ω for spatial ones (c = ±ε), and D p = Σ v_j X_j p the derivative of
p(q, s) along the motion at fixed s. The expressions are derived in R's entries (so
that the generated code computes R once) and written in the quaternion at the end.

"energy" is vᵀ p − L = T₂ − T₀ + V: conserved by a time-independent system with
linear constraints; an affine constraint does work on it (the power of the reaction,
−λ·b), so for the ball on a turning plate it is the kinetic energy in the inertial
frame, which changes (the ball reports its conserved quantities itself). Along the
motion

    dE/dt = Σ u_i w_i − v·∂𝓡/∂v + F_c·v − ∂L/∂t,   F_c = Aᵀλ = M B s' + D p − (the forces),

and F_c·v = F_c·v₀ (Bᵀ F_c = 0): ``constraint_power`` is F_c·v₀ − ∂L/∂t, the power
of the constraints' reaction and of the explicit time (0 for linear, time-independent
constraints and Lagrangian). A ``timed`` declaration's expressions may use t; D p then
holds ∂p/∂t at fixed (q, s).
"""

from __future__ import annotations

import dataclasses
import functools

import sympy as sp

from nh_sim.mechanics.attitude import FRAMES, AttitudeDeclaration
from nh_sim.mechanics.derive import Equations, parser, solve_symmetric, written_out


def _product(p, q):
    """The Hamilton product p ⊗ q of sympy 4-tuples (w, x, y, z)."""
    pw, px, py, pz = p
    qw, qx, qy, qz = q
    return (pw * qw - px * qx - py * qy - pz * qz, pw * qx + px * qw + py * qz - pz * qy,
            pw * qy - px * qz + py * qw + pz * qx, pw * qz + px * qy - py * qx + pz * qw)


@dataclasses.dataclass
class AttitudeEquations:
    """What :func:`derive` finds (sympy); the names :class:`~nh_sim.mechanics.generate.Module`
    reads (q, state, inputs, parameters, velocity, accelerations, energy)."""

    declaration: AttitudeDeclaration
    q: list            # ordinary coordinates, then the quaternions' components
    velocities: list   # v: ordinary q', then the angular velocities
    speeds: list
    parameters: list
    inputs: list
    mass: sp.Matrix    # ∂²T/∂v²
    constraint: sp.Matrix  # A(q)
    affine: sp.Matrix  # b(q)
    chart: sp.Matrix   # S(q)
    on_chart: sp.Matrix  # v = B s + v₀
    velocity: list     # q' (the quaternion's rate from the angular velocity)
    reduced_mass: sp.Matrix
    reduced_force: sp.Matrix
    accelerations: list
    energy: object
    kinetic_energy: object = 0   # T on the chart
    input_power: object = 0      # Σ u_i w_i on the chart
    constraint_power: object = 0  # F_c·v₀ − ∂L/∂t on the chart (module docstring)
    reported: list = dataclasses.field(default_factory=list)  # the declaration's, on the chart

    @property
    def state(self) -> list:
        """q + speeds, in the declaration's ``state_names`` order."""
        chart = dict(zip(self.declaration.chart_names, self.q + self.speeds + self.clock))
        return [chart[name] for name in self.declaration.state_names]

    @property
    def clock(self) -> list:
        """[t] of a ``timed`` declaration (the state's last entry), else []."""
        return [sp.Symbol('t', real=True)] if self.declaration.timed else []

    @property
    def rates(self) -> list:
        """dx/dt of ``state``."""
        chart = dict(zip(self.declaration.chart_names,
                         Equations.rates.fget(self) + [sp.Integer(1)] * len(self.clock)))
        return [chart[name] for name in self.declaration.state_names]


@functools.lru_cache(maxsize=None)
def _orthogonality(entries: tuple) -> sp.GroebnerBasis:
    """A Gröbner basis of RᵀR = RRᵀ = 𝟙 in R's entries (row by row), lexicographic:
    the normal form trades the first two rows for the third, so an expression that
    depends on the attitude only through the vertical's components (a body rolling on
    a horizontal plane) becomes one in those alone."""
    matrix = sp.Matrix(3, 3, entries)
    relations = [*(matrix.T * matrix - sp.eye(3)), *(matrix * matrix.T - sp.eye(3))]
    return sp.groebner(list(dict.fromkeys(sp.expand(r) for r in relations if r != 0)),
                       *entries, order='lex')


def on_rotations(expression, entries: tuple, speeds=()):
    """``expression`` reduced modulo R's orthogonality (:func:`_orthogonality`): equal to
    it on SO(3), and without the sums of products of R's entries that are constants
    there. Kept definitions (their applied functions, of R's entries, and the
    derivatives taken of them) stand aside as coefficients; a non-polynomial expression
    has its numerator and denominator reduced. The result is written as a sum over the
    monomials in ``speeds`` with the common factors of each coefficient taken out."""
    expression = sp.sympify(expression)
    if not expression.has(*entries):
        return expression
    aside = {a: sp.Symbol(f'_aside{i}', real=True) for i, a in enumerate(sorted(
        (a for a in expression.atoms(sp.Derivative, sp.Function) if a.has(*entries)),
        key=sp.default_sort_key))}  # names of their own (a declaration's never begin with _)
    numerator, denominator = sp.fraction(sp.together(expression.xreplace(aside)))
    basis = _orthogonality(entries)

    def reduced(part):
        if not part.has(*entries) or not part.is_polynomial(*entries):
            return part
        remainder = sp.reduced(sp.expand(part), basis.exprs, *entries, order='lex')[1]
        present = [g for g in speeds if remainder.has(g)]
        if not present:
            return remainder
        return sp.Add(*(sp.factor_terms(c) * sp.Mul(*(g**k for g, k in zip(present, powers)))
                        for powers, c in sp.Poly(remainder, *present).terms()))

    back = {dummy: atom for atom, dummy in aside.items()}
    return (reduced(numerator) / reduced(denominator)).xreplace(back)


def _rows(expressions, variables, what, name, affine_allowed):
    """(A, b) of expressions A v + b, refused if not affine (b = 0 unless allowed)."""
    matrix = sp.Matrix([[sp.diff(e, v) for v in variables] for e in expressions]) \
        if expressions else sp.zeros(0, len(variables))
    zero = {v: 0 for v in variables}
    offset = sp.Matrix([e.xreplace(zero) for e in expressions]) if expressions \
        else sp.zeros(0, 1)
    for i, e in enumerate(expressions):
        if sp.expand(e - (matrix[i, :] * sp.Matrix(variables))[0] - offset[i]) != 0:
            raise ValueError(f'{name}: {what} must be affine in the velocities')
        if not affine_allowed and sp.expand(offset[i]) != 0:
            raise ValueError(f'{name}: {what} must be linear in the velocities')
    return matrix, offset


@functools.lru_cache(maxsize=None)
def derive(declaration: AttitudeDeclaration) -> AttitudeEquations:
    """The reduced equations of ``declaration`` (see the module's docstring)."""
    name = declaration.name
    for attitude in declaration.attitudes:
        if attitude.frame not in FRAMES:
            raise ValueError(f'{name}: an attitude\'s frame is one of {FRAMES}')
    definitions = tuple(d for a in declaration.attitudes for d in a.definitions())
    kept = {}
    parse, symbols = parser(
        dataclasses.replace(declaration, definitions=definitions + declaration.definitions),
        extra=declaration.quaternions + tuple(e for a in declaration.attitudes
                                              for e in a.entries)
        + (('t',) if declaration.timed else ()), kept=kept)
    names = {d for d, _ in declaration.definitions}
    for what, listed in (('kept', declaration.kept), ('reported', declaration.reported)):
        if not set(listed) <= names:
            raise ValueError(f'{name}: {what} names {sorted(set(listed) - names)}, which are '
                             'not definitions')
    ordinary = [symbols[c] for c in declaration.coordinates]
    quaternions = [[symbols[c] for c in a.quaternion] for a in declaration.attitudes]
    q = ordinary + [c for quaternion in quaternions for c in quaternion]
    v = [symbols[c] for c in declaration.velocities]
    speeds = [symbols[s] for s, _ in declaration.speeds]
    parameters = [symbols[p.symbol] for p in declaration.parameters]
    inputs = [symbols[f'u_{i}'] for i in declaration.input_names]
    n, at_rest = len(v), {velocity: 0 for velocity in v}
    for function in kept:
        if function.has(*v, *speeds):
            raise ValueError(f'{name}: a kept definition ({function.func}) must not depend on '
                             'the velocities')

    kinetic = sp.expand(parse(declaration.kinetic, 'the kinetic energy'))
    potential = parse(declaration.potential, 'the potential energy')
    rayleigh = parse(declaration.dissipation, 'the dissipation function')
    if potential.has(*v):
        raise ValueError(f'{name}: the potential energy must not depend on the velocities')
    mass = sp.hessian(kinetic, v)
    linear = sp.Matrix([sp.diff(kinetic, velocity) for velocity in v]).xreplace(at_rest)
    rest = kinetic.xreplace(at_rest)
    if any(entry.has(*v) for entry in mass) or sp.expand(
            kinetic - (sp.Matrix(v).T * mass * sp.Matrix(v))[0] / 2
            - (linear.T * sp.Matrix(v))[0] - rest) != 0:
        raise ValueError(f'{name}: the kinetic energy must be of degree at most 2 in the '
                         'velocities')
    constraint, affine = _rows([parse(t, 'a constraint') for t in declaration.constraints],
                               v, 'a constraint', name, True)
    chart, _ = _rows([parse(t, 'a speed') for _, t in declaration.speeds], v, 'a speed',
                     name, False)
    works, _ = _rows([parse(t, 'an input\'s velocity') for _, t in declaration.inputs], v,
                     'an input\'s velocity', name, False)
    if sorted(declaration.state_names) != sorted(declaration.chart_names):
        raise ValueError(f'{name}: order must name each of {declaration.chart_names} once')
    if constraint.shape[0] + chart.shape[0] != n:
        raise ValueError(f'{name}: {constraint.shape[0]} constraints and {chart.shape[0]} '
                         f'speeds for {n} velocities')

    stacked = constraint.col_join(chart)
    on_chart = (stacked.LUsolve(sp.Matrix([*(-affine), *speeds]))).applyfunc(sp.cancel)
    chart_values = dict(zip(v, on_chart))
    basis = on_chart.jacobian(speeds)

    # the vector fields X_j of the velocities, as derivations of expressions in q
    fields = [{c: sp.Integer(1)} for c in ordinary]
    brackets = []  # (the attitude's velocity symbols, ε sign) of each attitude
    on_quaternion = {}  # R's entries as the quaternion's polynomials (the last step)
    for attitude, quaternion in zip(declaration.attitudes, quaternions):
        first = len(fields)
        entries = [symbols[e] for e in attitude.entries]
        on_quaternion.update(zip(entries, attitude.matrix_of(quaternion)))
        matrix = sp.Matrix(3, 3, entries)
        for j in range(3):
            axis = [sp.Integer(0)] * 4
            axis[j + 1] = sp.Rational(1, 2)
            generator = sp.Matrix(3, 3, lambda r, c: sp.LeviCivita(r, j, c))  # ê_j
            if attitude.frame == 'body':  # ½ P ⊗ e_j, R ê_j
                rate, turned = _product(quaternion, axis), matrix * generator
            else:  # ½ e_j ⊗ P, ê_j R
                rate, turned = _product(axis, quaternion), generator * matrix
            fields.append({**dict(zip(quaternion, rate)), **dict(zip(entries, turned))})
        brackets.append((range(first, first + 3), 1 if attitude.frame == 'body' else -1))

    def along(expression, j):
        return sum((sp.diff(expression, c) * k for c, k in fields[j].items()), sp.Integer(0))

    lagrangian = kinetic - potential
    momentum = sp.Matrix([sp.diff(kinetic, velocity) for velocity in v])
    force = sp.Matrix([along(lagrangian, j) for j in range(n)])
    for indices, sign in brackets:  # C(v)ᵀ p: sign (p × v) on the attitude's block
        i, j, k = indices
        p_, w_ = (momentum[i], momentum[j], momentum[k]), (v[i], v[j], v[k])
        cross = (p_[1] * w_[2] - p_[2] * w_[1], p_[2] * w_[0] - p_[0] * w_[2],
                 p_[0] * w_[1] - p_[1] * w_[0])
        for index, entry in zip(indices, cross):
            force[index] += sign * entry
    force += works.T * sp.Matrix(inputs) if inputs else sp.zeros(n, 1)
    force -= sp.Matrix([sp.diff(rayleigh, velocity) for velocity in v])
    force = force.xreplace(chart_values)
    chart_momentum = momentum.xreplace(chart_values)
    clock = [symbols['t']] if declaration.timed else []
    transport = sp.Matrix([sum((chart_values[v[j]] * along(entry, j) for j in range(n)),
                               sp.Integer(0)) + sum((sp.diff(entry, c) for c in clock),
                                                    sp.Integer(0)) for entry in chart_momentum])
    all_entries = [tuple(symbols[e] for e in a.entries) for a in declaration.attitudes]

    def orthogonal(expression):
        for entries in all_entries:
            expression = on_rotations(expression, entries, speeds)
        return expression

    reduced_mass = (basis.T * mass * basis).applyfunc(orthogonal)
    reduced_force = (basis.T * (force - transport)).applyfunc(orthogonal)
    accelerations = solve_symmetric(reduced_mass, reduced_force, lambda e: e)

    velocity = [chart_values[symbols[f'{c}_dot']] for c in declaration.coordinates]
    for (indices, _), quaternion in zip(brackets, quaternions):
        velocity += [sum((chart_values[v[j]] * fields[j][c] for j in indices), sp.Integer(0))
                     for c in quaternion]
    energy = ((sp.Matrix(v).T * momentum)[0] - lagrangian).xreplace(chart_values)
    kinetic_energy = kinetic.xreplace(chart_values)
    input_power = (sp.Matrix(v).T * works.T * sp.Matrix(inputs))[0].xreplace(chart_values) \
        if inputs else sp.Integer(0)
    reaction = mass.xreplace(chart_values) * basis * sp.Matrix(accelerations) + transport \
        - force  # F_c = Aᵀλ
    offset = on_chart.xreplace({s: 0 for s in speeds})  # v₀
    constraint_power = (reaction.T * offset)[0] - sum(
        (sp.diff(lagrangian, c) for c in clock), sp.Integer(0)).xreplace(chart_values)

    def of_quaternion(expressions):
        return [written_out(e, kept).xreplace(on_quaternion) for e in expressions]

    reported = [orthogonal(parse(r, f'reported {r}').xreplace(chart_values))
                for r in declaration.reported]
    velocity, accelerations, reported, (energy, kinetic_energy, input_power,
                                        constraint_power) = (
        of_quaternion(e) for e in (velocity, accelerations, reported,
                                   [energy, kinetic_energy, input_power, constraint_power]))
    reduced_mass, reduced_force = (sp.Matrix(m.shape[0], m.shape[1], of_quaternion(m))
                                   for m in (reduced_mass, reduced_force))
    return AttitudeEquations(declaration, q, v, speeds, parameters, inputs, mass, constraint,
                             affine, chart, on_chart, velocity, reduced_mass,
                             reduced_force, accelerations, energy, kinetic_energy,
                             input_power, constraint_power, reported)
