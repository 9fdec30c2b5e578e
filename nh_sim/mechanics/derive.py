"""The equations of a :class:`~nh_sim.mechanics.declaration.Declaration`, derived with sympy.

Development/test-time only (sympy is not a run-time dependency): the generated
modules (:mod:`nh_sim.mechanics.generate`) carry the results.

With q' = B(q) s on the constraints (B solves [A; S] B = [0; 1]), the
Lagrange–d'Alembert equations (Bloch (1.3.6)), d/dt ∂L/∂q' − ∂L/∂q = Q + Aᵀλ,
projected on the admissible velocities (the columns of B, Bᵀ Aᵀ = 0) give

    Mr(q) s' = b(q, s, u),   Mr = Bᵀ M B,
    b = Bᵀ (Σ u_i ∂w_i/∂q' − ∂𝓡/∂q' + ∂T/∂q − ∂V/∂q − (∂p/∂q) q' − M (∂(B s)/∂q) B s),

p = M q', all at q' = B s. Mr is symmetric positive definite, so Gaussian
elimination without pivoting solves it; the entries that vanish identically are
left out of the elimination.
"""

from __future__ import annotations

import dataclasses
import functools

import sympy as sp

from nh_sim.mechanics import expressions
from nh_sim.mechanics.declaration import Declaration


def simplified(expression, variables=()):
    """:func:`_simplified` with every exponential kept whole: sympy's ``cancel`` would
    split exp(a − b) into exp(a)·exp(−b), which overflows where a − b does not (the Toda
    lattice's exp(x_k − x_{k+1}) of particles far from the origin)."""
    expression = sp.sympify(expression)
    kept = {e: sp.Symbol(f'_exp{i}') for i, e in
            enumerate(sorted(expression.atoms(sp.exp), key=sp.default_sort_key))}
    if not kept:
        return _simplified(expression, variables)
    back = {symbol: e for e, symbol in kept.items()}
    return _simplified(expression.xreplace(kept), variables).xreplace(back)


def _simplified(expression, variables=()):
    """A compact form: sines and cosines of each angle a replaced by symbols (s_a, c_a),
    the rational function cancelled, numerator and denominator reduced modulo
    s_a² + c_a² = 1 (a unique normal form, so terms that cancel on the circle go) and
    written as a sum over the monomials in ``variables`` (speeds, inputs) with
    factored coefficients (functions of the angles and the parameters, e.g. the
    roller racer's (d1 cos φ + d2)³, which the generated code then computes once)."""
    expression = sp.expand_trig(sp.sympify(expression))
    angles = sorted({f.args[0] for f in expression.atoms(sp.sin, sp.cos)}, key=str)
    if any(not isinstance(a, sp.Symbol) for a in angles):
        return sp.factor_terms(sp.cancel(expression))
    pairs = {a: (sp.Symbol(f'sin_{a}'), sp.Symbol(f'cos_{a}')) for a in angles}
    polynomial = expression.xreplace({f(a): pairs[a][i] for a in angles
                                      for i, f in enumerate((sp.sin, sp.cos))})
    numerator, denominator = sp.fraction(sp.cancel(sp.together(polynomial)))
    generators = [g for pair in pairs.values() for g in pair]
    if angles:
        circle = [s**2 + c**2 - 1 for s, c in pairs.values()]
        numerator, denominator = (
            sp.reduced(sp.expand(part), circle, *generators)[1] if part.has(*generators)
            and part.is_polynomial(*generators) else part for part in (numerator, denominator))
    back = {g: f(a) for a in angles for g, f in zip(pairs[a], (sp.sin, sp.cos))}
    monomials = [g for g in variables if numerator.has(g)]

    def by_monomials(part, gens):
        terms = sp.Poly(part, *gens).terms()
        return sp.Add(*(sp.factor(coefficient) * sp.Mul(*(g**k for g, k in zip(gens, powers)))
                        for powers, coefficient in terms))

    def compact(part):
        """The factored form (each factor a sum over angle monomials) or the sum over
        angle monomials, whichever is shorter."""
        angles_used = [g for g in generators if part.has(g)]
        if not angles_used or not part.is_polynomial(*angles_used):  # abs, sign of an angle
            return sp.factor(part)

        def summed(factor):
            if isinstance(factor, sp.Pow):
                return summed(factor.base)**factor.exp
            return by_monomials(factor, angles_used) if factor.has(*angles_used) else factor

        factored = sp.Mul(*(summed(f) for f in sp.Mul.make_args(sp.factor(part))))
        return min((factored, by_monomials(part, angles_used)), key=sp.count_ops)

    def collected(part):
        if not monomials or not part.has(*monomials) or not part.is_polynomial(*monomials):
            return compact(part)  # also: abs or sign of a speed (Coulomb friction)
        terms = sp.Poly(part, *monomials).terms()
        return sp.Add(*(compact(coefficient) * sp.Mul(*(g**k for g, k in zip(monomials, powers)))
                        for powers, coefficient in terms))

    return (collected(numerator) / sp.factor(denominator)).xreplace(back)


@dataclasses.dataclass
class Equations:
    """Everything derived from one declaration (sympy expressions)."""

    declaration: Declaration
    q: list            # coordinates
    q_dot: list        # their velocities
    speeds: list       # the chart's speeds s (state variables)
    parameters: list   # parameter symbols
    inputs: list       # input symbols u_i
    mass: sp.Matrix    # M(q)
    constraint: sp.Matrix  # A(q)
    chart: sp.Matrix   # S(q): s = S q'
    velocity: sp.Matrix    # q' = B(q) s
    reduced_mass: sp.Matrix  # Mr(q) = Bᵀ M B
    reduced_force: sp.Matrix  # b(q, s, u)
    accelerations: list  # s' (Mr solved)
    energy: object     # T + V on the chart
    dissipation_power: object  # q'·∂𝓡/∂q' on the chart (2𝓡 for a quadratic 𝓡)
    lagrangian_force: sp.Matrix  # ∂L/∂q = ½ q'ᵀ ∂M/∂q q' − ∇V, in (q, q')
    input_forces: sp.Matrix  # Q(q, u) = Σ u_i ∂w_i/∂q'
    dissipative_force: sp.Matrix  # −∂𝓡/∂q', in (q, q')

    @property
    def state(self) -> list:
        return self.q + self.speeds

    @property
    def rates(self) -> list:
        """dx/dt of the state (q, s)."""
        return list(self.velocity) + list(self.accelerations)

    def linearisation(self):
        """(∂f/∂x, ∂f/∂u) of the rates f(x, u)."""
        rates = sp.Matrix(self.rates)
        inputs = rates.jacobian(self.inputs) if self.inputs else sp.zeros(len(rates), 0)
        return rates.jacobian(self.state), inputs


def parser(declaration: Declaration, extra=(), kept=None, real=True):
    """parse(text, what) -> expression over the declaration's names and ``extra`` ones
    (real symbols; without assumptions if not ``real``: sympy derives faster without),
    read by :mod:`nh_sim.mechanics.expressions` (no text reaches sympy's parser);
    :class:`~nh_sim.mechanics.expressions.ExpressionError` names what is refused.
    The definitions named in the declaration's ``kept`` stand for functions of their
    arguments (the symbols they use, but the parameters): ``kept`` (a dict) receives
    each applied function with its expression, for :func:`written_out`."""
    known = {}
    for text in (*declaration.coordinates, *declaration.velocities,
                 *(p.symbol for p in declaration.parameters),
                 *(name for name, _ in declaration.speeds),
                 *(f'u_{name}' for name in declaration.input_names), *extra):
        known[text] = sp.Symbol(text, real=True) if real else sp.Symbol(text)
    names = dict(known)

    def parse(text: str, what: str):
        try:
            return expressions.read(text, names)
        except expressions.ExpressionError as error:
            raise expressions.ExpressionError(f'{what}: {error}') from None

    parameters = {known[p.symbol] for p in declaration.parameters}
    kept = {} if kept is None else kept
    for name, text in declaration.definitions:
        names[name] = parse(text, f'definition {name}')
        if name in getattr(declaration, 'kept', ()):
            function = sp.Function(name)(*sorted(names[name].free_symbols - parameters,
                                                 key=str))
            kept[function] = names[name]
            names[name] = function
    return parse, known


def written_out(expression, kept: dict):
    """``expression`` with the kept definitions of ``kept`` (:func:`parser`), their
    applied functions and the derivatives the derivation took of them, written out:
    the generated code's common-subexpression elimination then computes each once."""
    expression = sp.sympify(expression)
    for _ in range(2 * len(kept) + 1):  # a kept definition may use the earlier ones
        derivatives = {d: sp.diff(kept[d.expr], *d.variables)
                       for d in expression.atoms(sp.Derivative) if d.expr in kept}
        if derivatives:  # first: their written-out forms may hold derivatives of others
            expression = expression.xreplace(derivatives)
            continue
        functions = {f: kept[f] for f in expression.atoms(sp.Function) if f in kept}
        if not functions:
            return expression
        expression = expression.xreplace(functions)
    raise ValueError('kept definitions that use each other in a loop')


def cleared(matrix: sp.Matrix, right: sp.Matrix, tidy):
    """Each row of (matrix | right) times the common denominator of its entries (the
    solution is the same; the entries become polynomials, cheaper to evaluate)."""
    rows, sides = [], []
    for i in range(matrix.shape[0]):
        entries = [*matrix[i, :], right[i]]
        denominator = sp.lcm([sp.fraction(sp.together(e))[1] for e in entries])
        rows.append([tidy(e * denominator) for e in entries[:-1]])
        sides.append(tidy(entries[-1] * denominator))
    return sp.Matrix(rows), sp.Matrix(sides)


def solve_symmetric(matrix: sp.Matrix, right: sp.Matrix, tidy) -> list:
    """matrix⁻¹ right by elimination without pivoting (the rows of a symmetric positive
    definite matrix scaled by positive factors), skipping zero entries; the eliminated
    matrix entries are tidied (the right side stays a chain of steps)."""
    a = [[matrix[i, j] for j in range(matrix.shape[1])] for i in range(matrix.shape[0])]
    b = list(right)
    k = len(b)
    for i in range(k):
        for j in range(i + 1, k):
            if a[j][i] == 0:
                continue
            factor = a[j][i] / a[i][i]
            a[j] = [tidy(a[j][c] - factor * a[i][c]) if c > i else 0 for c in range(k)]
            b[j] = b[j] - factor * b[i]
    solution = [0] * k
    for i in reversed(range(k)):
        rest = sum((a[i][c] * solution[c] for c in range(i + 1, k) if a[i][c] != 0), 0)
        solution[i] = (b[i] - rest) / a[i][i]
    return solution


@functools.lru_cache(maxsize=None)
def derive(declaration: Declaration) -> Equations:
    parse, symbols = parser(declaration)
    q = [symbols[c] for c in declaration.coordinates]
    q_dot = [symbols[v] for v in declaration.velocities]
    speeds = [symbols[name] for name, _ in declaration.speeds]
    parameters = [symbols[p.symbol] for p in declaration.parameters]
    inputs = [symbols[f'u_{name}'] for name in declaration.input_names]
    n = len(q)
    tidy = functools.partial(simplified, variables=list(dict.fromkeys([*speeds, *q_dot, *inputs])))

    kinetic = parse(declaration.kinetic, 'the kinetic energy')
    potential = parse(declaration.potential, 'the potential energy')
    rayleigh = parse(declaration.dissipation, 'the dissipation function')
    mass = sp.hessian(kinetic, q_dot).applyfunc(simplified)
    if simplified(kinetic - (sp.Matrix(q_dot).T * mass * sp.Matrix(q_dot))[0] / 2) != 0:
        raise ValueError(f'{declaration.name}: the kinetic energy is not quadratic in q\'')

    def rows(texts, what):
        expressions = [parse(text, what) for text in texts]
        matrix = sp.Matrix([[sp.diff(e, v) for v in q_dot] for e in expressions]) \
            if expressions else sp.zeros(0, n)
        if any(simplified(e - (matrix[i, :] * sp.Matrix(q_dot))[0]) != 0
               for i, e in enumerate(expressions)):
            raise ValueError(f'{declaration.name}: {what} must be linear in q\'')
        return matrix.applyfunc(simplified)

    constraint = rows(declaration.constraints, 'a constraint')
    chart = rows([text for _, text in declaration.speeds], 'a speed')
    if constraint.shape[0] + chart.shape[0] != n:
        raise ValueError(f'{declaration.name}: {constraint.shape[0]} constraints and '
                         f'{chart.shape[0]} speeds for {n} coordinates')
    works = rows([text for _, text in declaration.inputs], 'an input\'s velocity')
    if any(entry.has(*q_dot) for entry in works):
        raise ValueError(f'{declaration.name}: an input\'s velocity must be linear in q\'')

    stacked = constraint.col_join(chart)
    velocity = (stacked.inv(method='LU')[:, constraint.shape[0]:] * sp.Matrix(speeds))
    velocity = velocity.applyfunc(tidy)
    basis = velocity.jacobian(speeds)
    on_chart = dict(zip(q_dot, velocity))

    input_forces = works.T * sp.Matrix(inputs) if inputs else sp.zeros(n, 1)
    momentum = mass * sp.Matrix(q_dot)
    lagrangian_force = sp.Matrix([sp.diff(kinetic - potential, c) for c in q]) \
        .applyfunc(tidy)
    dissipative_force = -sp.Matrix([sp.diff(rayleigh, v) for v in q_dot])
    generalised = (input_forces + dissipative_force + lagrangian_force
                   - momentum.jacobian(q) * sp.Matrix(q_dot))
    generalised = generalised.xreplace(on_chart)
    drift = mass * velocity.jacobian(q) * velocity
    reduced_mass = (basis.T * mass * basis).applyfunc(simplified)
    reduced_force = (basis.T * (generalised - drift)).applyfunc(tidy)
    scaled_mass, scaled_force = cleared(reduced_mass, reduced_force, tidy)
    accelerations = solve_symmetric(scaled_mass, scaled_force, tidy)

    energy = tidy((kinetic + potential).xreplace(on_chart))
    power = sum(sp.diff(rayleigh, v) * v for v in q_dot)
    dissipation_power = tidy(sp.sympify(power).xreplace(on_chart))
    return Equations(declaration, q, q_dot, speeds, parameters, inputs, mass, constraint,
                     chart, velocity, reduced_mass, reduced_force, accelerations, energy,
                     dissipation_power, lagrangian_force, input_forces,
                     dissipative_force.applyfunc(tidy))
