"""Write the derived equations of each declared system as a plain-Python module.

    python -m nh_sim.mechanics.generate          # rewrite nh_sim/models/generated/*.py
    python -m nh_sim.mechanics.generate --check  # exit 1 if a module differs

Every function of a generated module is a factory: it takes the parameter values
(in the declaration's order) and returns a closure, so parameter-only
subexpressions are computed once per model, not per call. Common subexpressions
come from sympy's ``cse``. The float functions use ``math`` (the single-vehicle
hot path), ``*_batch`` ones numpy (rows of an (n, N) batch). ``rk4_step`` is one
classical Runge–Kutta step with the four stages written out: a stage evaluates
only the subexpressions that depend on the state, the stage states are formed only
for the variables the rates read, and what depends on the parameters and the held
input alone is computed once per step.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import PythonCodePrinter

from nh_sim.mechanics.attitude import AttitudeDeclaration
from nh_sim.mechanics.derive_attitude import derive as derive_attitude
from nh_sim.mechanics.declaration import Declaration
from nh_sim.discrete_mechanics import NEWTON_ITERATIONS, NEWTON_TOLERANCE
from nh_sim.integrators import DOPRI5_A, DOPRI5_C, DOPRI5_E, dop853_tableau
from nh_sim.mechanics import prescribed
from nh_sim.mechanics.derive import Equations, derive, solve_symmetric
from nh_sim.mechanics.expressions import reserved

OUTPUT = Path(__file__).resolve().parents[1] / 'models' / 'generated'
DECLARATIONS_MODULE = 'nh_sim.mechanics.systems'
INDENT = '    '
MATH = ('acos', 'asin', 'atan', 'atan2', 'cos', 'cosh', 'exp', 'log', 'pi', 'sin', 'sinh', 'sqrt',
        'tan', 'tanh')  # the functions of the expressions (nh_sim.mechanics.expressions)


class FloatPrinter(PythonCodePrinter):
    """math functions by their bare names (imported by the module); small integer powers
    of a name as products (x*x*x is cheaper than x**3 on Python floats)."""

    def __init__(self):
        super().__init__({'fully_qualified_modules': False, 'standard': 'python3'})

    def _print_Pow(self, expr, rational=False):
        exponent = expr.exp
        if expr.base.is_Atom and exponent.is_Integer and 2 <= abs(exponent) <= 5:
            product = '*'.join([self._print(expr.base)] * abs(int(exponent)))
            return f'({product})' if exponent > 0 else f'(1/({product}))'
        return super()._print_Pow(expr, rational=rational)

    def _print_sign(self, expr):
        argument = self._print(expr.args[0])
        return f'(0.0 if {argument} == 0 else _copysign(1.0, {argument}))'

    def _print_DiracDelta(self, expr):
        """The derivative of sign (of abs, twice): 0 wherever it is defined."""
        return '0.0'


class BatchPrinter(NumPyPrinter):
    def __init__(self):
        super().__init__({'standard': 'python3'})

    _print_DiracDelta = FloatPrinter._print_DiracDelta


class Block:
    """Straight-line code for ``outputs``, each assignment at the level it needs.

    ``levels`` maps symbols to 0 (parameters: once per factory call), 1 (the held
    input: once per step) or 2 (the state: every evaluation); everything else is 0.
    Within an expression of level L every maximal subexpression of a lower level
    (and the lower-level terms of a sum or product, grouped) gets a name of its own,
    so that it is computed at its level; sympy's cse finds the shared rest."""

    def __init__(self, outputs, levels, prefix='_z'):
        self.levels = dict(levels)
        done = set(levels)
        names = sp.numbered_symbols(prefix)
        self._hoisted = {}
        self._names = names
        hoisted = [self._hoist(sp.sympify(e))[0] for e in outputs]
        definitions = list(self._hoisted.items())
        replacements, reduced = sp.cse([e for e, _ in definitions] + hoisted, symbols=names)
        assignments = list(replacements) + [(symbol, e) for (_, symbol), e
                                            in zip(definitions, reduced[:len(definitions)])]
        self.outputs = reduced[len(definitions):]
        self.assignments = []
        pending = assignments
        while pending:  # dependency order
            later = []
            for symbol, e in pending:
                if all(s in done for s in e.free_symbols if s in dict(pending)):
                    self.levels[symbol] = self.level(e)
                    self.assignments.append((symbol, e))
                    done.add(symbol)
                else:
                    later.append((symbol, e))
            pending = later
        self._drop_aliases()

    def _drop_aliases(self):
        """Names that stand for a single symbol or number are replaced by it."""
        alias = {}
        kept = []
        for symbol, e in self.assignments:
            e = e.xreplace(alias)
            if e.is_Atom:
                alias[symbol] = e
            else:
                kept.append((symbol, e))
        self.assignments = kept
        self.outputs = [sp.sympify(e).xreplace(alias) for e in self.outputs]

    def level(self, expression):
        return max((self.levels.get(s, 0) for s in expression.free_symbols), default=0)

    def _name(self, expression, level):
        """``expression`` (of ``level``) as a name of its own, or itself if an atom."""
        if expression.is_Atom or (expression.is_Mul and len(expression.args) == 2
                                  and expression.args[0] == -1 and expression.args[1].is_Atom):
            return expression
        if expression not in self._hoisted:
            self._hoisted[expression] = next(self._names)
            self.levels[self._hoisted[expression]] = level
        return self._hoisted[expression]

    def _hoist(self, expression):
        """(``expression`` with its lower-level parts named, its level). The level is
        carried up from the arguments, as :meth:`level` would find it from the free
        symbols (asking each subexpression for its free symbols again made this
        quadratic in the depth: most of a rattleback file's generation)."""
        if expression.is_Atom:
            return expression, self.levels.get(expression, 0)
        hoisted = [self._hoist(a) for a in expression.args]
        top = max((level for _, level in hoisted), default=0)
        if isinstance(expression, (sp.Add, sp.Mul)) and top > 0:
            low = [(a, level) for a, level in hoisted if level < top]
            args = [a for a, level in hoisted if level == top]
            if len(low) > 1:
                args.append(self._name(expression.func(*(a for a, _ in low)),
                                       max(level for _, level in low)))
            else:
                args += [self._name(a, level) for a, level in low]
        elif top > 0:
            args = [self._name(a, level) if level < top else a for a, level in hoisted]
        else:
            args = [a for a, _ in hoisted]
        return expression.func(*args), top

    def lines(self, printer, level, rename=None):
        rename = rename or {}
        return [f'{rename.get(s, s)} = {printer.doprint(e.xreplace(rename))}'
                for s, e in self.assignments if self.levels[s] == level]

    def used(self, symbols, level=None):
        """Which of ``symbols`` the code at ``level`` (all levels: None) reads."""
        pool = [e for s, e in self.assignments if level is None or self.levels[s] == level]
        pool += [e for e in self.outputs if level is None or self.level(e) == level]
        free = set().union(*(e.free_symbols for e in pool)) if pool else set()
        return [s for s in symbols if s in free]


def _tuple(items):
    """Python source of a tuple of the printed ``items``."""
    return '(' + ', '.join(items) + (',)' if len(items) == 1 else ')')


def _unpack(name, symbols, used):
    targets = [str(s) if s in used else '_' for s in symbols]
    if not targets:
        return []
    if len(targets) == 1:
        return [f'{targets[0]}, = {name}'] if targets[0] != '_' else []
    return [f'{", ".join(targets)} = {name}'] if any(t != '_' for t in targets) else []


class Module:
    def __init__(self, declaration: Declaration, equations: Equations):
        self.declaration = declaration
        self.eq = equations
        self.parameter_names = [p.name for p in declaration.parameters]
        self.chunks = []

    def _signature(self, extra=()):
        return ', '.join([*self.parameter_names, *extra])

    def _bind_parameters(self, block):
        """The symbols of the text for the run-time names, where the code reads them."""
        used = {str(s) for s in block.used(self.eq.parameters)}
        return [f'{p.symbol} = {p.name}' for p in self.declaration.parameters
                if p.symbol != p.name and p.symbol in used]

    def closure(self, name, doc, arguments, outputs, returns, batch=False, extra=()):
        """def name(parameters): ... return a closure f(arguments) -> returns(outputs)."""
        printer = BatchPrinter() if batch else FloatPrinter()
        arguments = [(f'_{argument}', symbols) for argument, symbols in arguments]
        levels = {s: 2 for _, symbols in arguments for s in symbols}
        block = Block(outputs, levels)
        body = [f'def {name}({self._signature(extra)}):', f'{INDENT}"""{doc}"""']
        body += [INDENT + line for line in self._bind_parameters(block)]
        body += [INDENT + line for line in block.lines(printer, 0)]
        inner = [f'_zero = numpy.zeros(numpy.shape({arguments[0][0]}[0]))'] if batch else []
        used = set(block.used([s for _, symbols in arguments for s in symbols]))
        for argument, symbols in arguments:
            inner += _unpack(argument, symbols, used)
        inner += block.lines(printer, 2)
        printed = []
        for e in block.outputs:
            text = printer.doprint(e)
            if batch and block.level(e) < 2:
                text = f'{text} + _zero'
            printed.append(text)
        inner.append(f'return {returns(printed)}')
        signature = ', '.join(argument for argument, _ in arguments)
        body += [f'{INDENT}def {name}({signature}):'] + [2 * INDENT + line for line in inner]
        body.append(f'{INDENT}return {name}')
        self.chunks.append('\n'.join(body))

    def rk4(self, name, doc, accelerations):
        """The fused RK4 step of (q' = B s, s' = accelerations)."""
        printer = FloatPrinter()
        eq = self.eq
        state, inputs = eq.state, eq.inputs
        levels = {**{s: 2 for s in state}, **{u: 1 for u in inputs}}
        block = Block(list(eq.velocity) + list(accelerations), levels)
        varying = [block.level(e) == 2 for e in block.outputs]
        read = block.used(state)
        h, half = sp.Symbol('_dt'), sp.Symbol('_half')
        body = [f'def {name}({self._signature(["_dt"])}):', f'{INDENT}"""{doc}"""']
        body += [INDENT + line for line in self._bind_parameters(block)]
        body += [INDENT + line for line in block.lines(printer, 0)]
        body += [f'{INDENT}_half = 0.5 * _dt', f'{INDENT}_sixth = _dt / 6.0']
        inner = _unpack('_state', state, set(state))
        inner += _unpack('_inputs', inputs, set(block.used(inputs)))
        inner += block.lines(printer, 1)
        rates = [sp.Symbol(f'_k_{s}') for s in state]  # constant rates: computed once
        for i, (symbol, e) in enumerate(zip(rates, block.outputs)):
            if not varying[i] and e != 0:
                inner.append(f'{symbol} = {printer.doprint(e)}')
        stage_rates = []
        computed = {}  # value numbering across the stages: source -> the name holding it

        def assign(target, source):
            """target = source, unless an earlier stage computed the same value: the
            name that holds the value."""
            if source not in computed:
                computed[source] = target
                inner.append(f'{target} = {source}')
            return computed[source]

        for stage, step in enumerate((None, half, half, h), start=1):
            rename = {}
            if step is not None:
                previous = stage_rates[-1]
                for i, s in enumerate(state):
                    if s in read and block.outputs[i] != 0:
                        rename[s] = assign(sp.Symbol(f'_s{stage}_{s}'),
                                           f'{s} + {step} * {previous[i]}')
                stage_names = {z: sp.Symbol(f'{z}_{stage}') for z, _ in block.assignments
                               if block.levels[z] == 2}
            for z, e in block.assignments:
                if block.levels[z] == 2:
                    rename[z] = assign(stage_names[z] if step is not None else z,
                                       printer.doprint(e.xreplace(rename)))
            current = []
            for i, (s, e) in enumerate(zip(state, block.outputs)):
                if varying[i] and e.xreplace(rename).is_Symbol:  # a speed: no new name
                    current.append(e.xreplace(rename))
                elif varying[i]:
                    current.append(assign(sp.Symbol(f'_k{stage}_{s}'),
                                          printer.doprint(e.xreplace(rename))))
                else:
                    current.append(rates[i])
            stage_rates.append(current)
        final = []
        for i, s in enumerate(state):
            k1, k2, k3, k4 = (r[i] for r in stage_rates)
            if varying[i]:
                final.append(f'{s} + _sixth * ({k1} + 2.0 * ({k2} + {k3}) + {k4})')
            elif block.outputs[i] == 0:
                final.append(f'{s}')
            else:
                final.append(f'{s} + _dt * {k1}')
        # a tuple, not a list: numba compiles it unchanged (nh_sim.compiled)
        inner.append('return (' + (',\n' + 3 * INDENT).join(final)
                     + (',)' if len(final) == 1 else ')'))
        body += [f'{INDENT}def {name}(t, _state, _inputs):']
        body += [2 * INDENT + line for line in inner]
        body.append(f'{INDENT}return {name}')
        self.chunks.append('\n'.join(body))

    def dla(self):
        """The discrete Lagrange–d'Alembert step of nh_sim.discrete_mechanics, fused.

        start(state) -> (q, p = M q'); velocity(q, p) -> q' = B Mr⁻¹ Bᵀ p (M⁻¹ p projected
        M-orthogonally onto the constraints); step(q0, p0, u) -> (q1, p1): the same
        Newton iteration (frozen Jacobian [[−M/h, −A(q0)ᵀ], [A(q̄), 0]] of the first
        iterate, the same start, tolerance and iteration limit), its linear solves
        written out for the Jacobian's pattern of non-zeros. Forces: the inputs' and
        the dissipation's −∂𝓡/∂q' at (q̄, (q1 − q0)/h)."""
        eq = self.eq
        n, k = len(eq.q), eq.constraint.shape[0]
        printer = FloatPrinter()
        momenta = [sp.Symbol(f'_p_{c}') for c in eq.q]
        basis = eq.velocity.jacobian(eq.speeds)
        speeds = solve_symmetric(eq.reduced_mass, basis.T * sp.Matrix(momenta), lambda e: e)
        projected = basis * sp.Matrix(speeds)
        # velocity(q, p)
        self.closure('dla_velocity', 'q\' = B Mr⁻¹ Bᵀ p: M⁻¹ p projected M-orthogonally on '
                     'the constraints.', [('coordinates', eq.q), ('momenta', momenta)],
                     list(projected), lambda o: '[' + ', '.join(o) + ']')
        chart_momenta = eq.mass * eq.velocity
        self.closure('dla_start', '(q, p = M(q) q\') of the state.', [('state', eq.state)],
                     [*eq.q, *chart_momenta],
                     lambda o: f'[{", ".join(o[:n])}], [{", ".join(o[n:])}]')
        q0 = [sp.Symbol(f'_q0_{c}') for c in eq.q]
        q1 = [sp.Symbol(f'_q1_{c}') for c in eq.q]
        lam = [sp.Symbol(f'_lam{j}') for j in range(k)]
        h = sp.Symbol('_dt')
        mid = {c: (a + b) / 2 for c, a, b in zip(eq.q, q0, q1)}
        v = {c: (b - a) / h for c, a, b in zip(eq.q_dot, q0, q1)}
        at_mid = {**mid, **v}
        mass = eq.mass.xreplace(mid)
        vs = sp.Matrix([v[c] for c in eq.q_dot])
        forces = (eq.lagrangian_force + eq.input_forces + eq.dissipative_force).xreplace(at_mid)
        a0 = eq.constraint.xreplace(dict(zip(eq.q, q0)))
        a_mid = eq.constraint.xreplace(mid)
        step = sp.Matrix(q1) - sp.Matrix(q0)
        residual = [*(sp.Matrix(momenta) - mass * vs + h / 2 * forces
                      - (a0.T * sp.Matrix(lam) if k else sp.zeros(n, 1))), *(a_mid * step)]
        jacobian = sp.zeros(n + k, n + k)
        jacobian[:n, :n] = -mass / h
        if k:
            jacobian[:n, n:] = -a0.T
            jacobian[n:, :n] = a_mid
        pattern = [(a, b) for a in range(n + k) for b in range(n + k) if jacobian[a, b] != 0]
        p1 = mass * vs + h / 2 * forces
        levels = {**{s: 1 for s in (*q0, *momenta, *eq.inputs)}, **{s: 2 for s in (*q1, *lam)}}
        first = Block(list(projected.xreplace(dict(zip(eq.q, q0)))), {s: 1 for s in
                                                                      (*q0, *momenta)}, '_zv')
        blocks = {name: Block(outputs, levels, prefix) for name, outputs, prefix in (
            ('residual', residual, '_zr'),
            ('jacobian', [jacobian[a, b] for a, b in pattern], '_zj'),
            ('momentum', list(p1), '_zp'))}
        everything = [first, *blocks.values()]
        body = [f'def dla_step({self._signature(["_dt"])}):',
                f'{INDENT}"""step(q0, p0, inputs) -> (q1, p1): one DLA step of dt."""']
        parameters = set().union(*(set(b.used(eq.parameters)) for b in everything))
        body += [INDENT + f'{p.symbol} = {p.name}' for p in self.declaration.parameters
                 if p.symbol != p.name and sp.Symbol(p.symbol, real=True) in parameters]
        for block in everything:
            body += [INDENT + line for line in block.lines(printer, 0)]
        inner = _unpack('_q0', q0, set(q0)) + _unpack('_p0', momenta, set(momenta))
        inner += _unpack('_inputs', eq.inputs, set(eq.inputs))
        inner += first.lines(printer, 1)
        inner += [f'{c} = {a} + _dt * ({printer.doprint(e)})'
                  for c, a, e in zip(q1, q0, first.outputs)]
        inner += [f'{l} = 0.0' for l in lam]
        inner.append(f'_tolerance = {NEWTON_TOLERANCE!r} * (1 + _max('
                     + ', '.join(f'abs({p})' for p in momenta) + '))')
        for block in blocks.values():
            inner += block.lines(printer, 1)
        inner.append('_factored = False')
        loop = blocks['residual'].lines(printer, 2)
        loop += [f'_res{i} = {printer.doprint(e)}'
                 for i, e in enumerate(blocks['residual'].outputs)]
        loop.append('if _max(' + ', '.join(f'abs(_res{i})' for i in range(n + k))
                    + ') < _tolerance:')
        loop.append(INDENT + 'break')
        loop.append('if not _factored:')
        factor = blocks['jacobian'].lines(printer, 2)
        entries = {}
        for (a, b), e in zip(pattern, blocks['jacobian'].outputs):
            entries[a, b] = f'_jac{a}_{b}'
            factor.append(f'_jac{a}_{b} = {printer.doprint(e)}')
        lower = {}
        for i in range(n + k):  # elimination without pivoting, on the pattern
            for r in range(i + 1, n + k):
                if (r, i) not in entries:
                    continue
                lower[r, i] = f'_low{r}_{i}'
                factor.append(f'_low{r}_{i} = {entries[r, i]} / {entries[i, i]}')
                for c in range(i + 1, n + k):
                    if (i, c) in entries:
                        target = f'_jac{r}_{c}'
                        known = f' {entries[r, c]} -' if (r, c) in entries else ' -'
                        factor.append(f'{target} ={known} _low{r}_{i} * {entries[i, c]}')
                        entries[r, c] = target
        factor.append('_factored = True')
        loop += [INDENT + line for line in factor]
        solve = [f'_cor{i} = -_res{i}' for i in range(n + k)]
        for (r, i), name in sorted(lower.items(), key=lambda item: (item[0][1], item[0][0])):
            solve.append(f'_cor{r} -= {name} * _cor{i}')
        for i in reversed(range(n + k)):
            rest = ''.join(f' - {entries[i, c]} * _cor{c}' for c in range(i + 1, n + k)
                           if (i, c) in entries)
            solve.append(f'_cor{i} = (_cor{i}{rest}) / {entries[i, i]}' if rest
                         else f'_cor{i} = _cor{i} / {entries[i, i]}')
        solve += [f'{c} += _cor{i}' for i, c in enumerate(q1)]
        solve += [f'{l} += _cor{n + j}' for j, l in enumerate(lam)]
        loop += solve
        inner.append(f'for _ in _range({NEWTON_ITERATIONS}):')
        inner += [INDENT + line for line in loop]
        inner += blocks['momentum'].lines(printer, 2)
        inner.append('return [' + ', '.join(map(str, q1)) + '], ['
                     + ', '.join(printer.doprint(e) for e in blocks['momentum'].outputs) + ']')
        body.append(f'{INDENT}def dla_step(_q0, _p0, _inputs):')
        body += [2 * INDENT + line for line in inner]
        body.append(f'{INDENT}return dla_step')
        self.chunks.append('\n'.join(body))

    def build(self, origin: str | None = None) -> str:
        """The module's source; ``origin`` (a paragraph of the docstring) says where the
        declaration came from (default: the declared systems of this package)."""
        d, eq = self.declaration, self.eq
        x = ('state', eq.state)
        u = ('inputs', eq.inputs)
        self.closure('rates', 'dx/dt(x, u) of the reduced Lagrange–d\'Alembert equations, '
                     'on floats.', [x, u], eq.rates, _tuple)
        self.closure('rates_batch', 'rates on the rows of an (n, N) state batch.', [x, u],
                     eq.rates, _tuple, batch=True)
        self.rk4('rk4_step', 'step(t, state, inputs) -> the state after one RK4 step of dt, the '
                 'inputs held.',
                 eq.accelerations)
        embedded_pair(self, 'dopri5_pair', eq.accelerations)
        self.rk4('kinematic_rk4_step', 'One RK4 step of q\' = B(q) s with the speeds s '
                 'held (the kinematic motion).', [0] * len(eq.speeds))
        self.closure('energy', 'T + V on the chart.', [x], [eq.energy], lambda o: o[0])
        self.closure('dissipation', 'The power the dissipation takes, q\'·∂R/∂q\'.', [x],
                     [eq.dissipation_power], lambda o: o[0])
        k = len(eq.speeds)

        def reduced(printed):
            rows = [_tuple(printed[i * k:(i + 1) * k]) for i in range(k)]
            return f'{_tuple(rows)}, {_tuple(printed[k * k:])}'

        self.closure('reduced', '(Mr, b) of Mr(q) s\' = b(q, s, u), Mr row by row.',
                     [x, u], [*eq.reduced_mass, *eq.reduced_force], reduced)
        jx, ju = eq.linearisation()
        self._matrix_closure('linearisation', '(∂f/∂x, ∂f/∂u) of the rates at (x, u).',
                             [x, u], [jx, ju])
        q, q_dot = ('coordinates', eq.q), ('velocities', eq.q_dot)
        self.closure('configuration', '(q, q\') of the state x (q\' = B(q) s).', [x],
                     [*eq.q, *eq.velocity],
                     lambda o: f'numpy.array([{", ".join(o[:len(eq.q)])}], dtype=float), '
                               f'numpy.array([{", ".join(o[len(eq.q):])}], dtype=float)')
        self.closure('state_from', 'The state (q, s = S(q) q\') of (q, q\').', [q, q_dot],
                     [*eq.q, *(eq.chart * sp.Matrix(eq.q_dot))],
                     lambda o: f'numpy.array([{", ".join(o)}], dtype=float)')
        self._matrix_closure('mass_matrix', 'M(q) = ∂²T/∂q\'².', [q], [eq.mass])
        self._matrix_closure('constraint_matrix', 'A(q) of A(q) q\' = 0.', [q],
                             [eq.constraint])
        self._matrix_closure('velocity_force', '∂L/∂q = ½ q\'ᵀ ∂M/∂q q\' − ∇V.', [q, q_dot],
                             [eq.lagrangian_force], vector=True)
        self._matrix_closure('generalised_forces', 'Q(q, u) = Σ u_i ∂w_i/∂q\'.', [q, u],
                             [eq.input_forces], vector=True)
        self.dla()
        return self._source(origin)

    def _source(self, origin: str | None) -> str:
        """The module: its docstring, imports and the closures made so far."""
        d = self.declaration
        origin = origin or (f'Generated from the declaration {d.name!r} in {DECLARATIONS_MODULE}\n'
                            'by `python -m nh_sim.mechanics.generate`. Do not edit: '
                            'test/test_declared.py\nregenerates it and fails on any '
                            'difference.')
        header = (f'"""{d.title}.\n\n{origin}\n\n'
                  f'State {tuple(d.state_names)},\ninputs {tuple(d.input_names)}; each '
                  'function takes the parameters\n'
                  f'{tuple(self.parameter_names)} and returns a closure.\n"""\n\n'
                  '# flake8: noqa\n'
                  f'from math import {", ".join(MATH)}  # noqa: F401\n'
                  'from math import copysign as _copysign  # noqa: F401\n'
                  'from builtins import float as _float, max as _max, range as _range  # noqa\n\n'
                  'import numpy as _numpy  # noqa: F401\n')
        body = '\n\n\n'.join(self.chunks)
        # every name of the module's own begins with _ (nh_sim.mechanics.expressions.reserved)
        body = re.sub(r'\bnumpy\.', '_numpy.', body).replace('dtype=float', 'dtype=_float')
        return header + '\n\n' + body + '\n'

    def _matrix_closure(self, name, doc, arguments, matrices, vector=False):
        shapes = [m.shape for m in matrices]
        flat = [e for m in matrices for e in m]

        def returns(printed):
            out, start = [], 0
            for rows, cols in shapes:
                entries = printed[start:start + rows * cols]
                start += rows * cols
                if vector:
                    out.append('numpy.array([' + ', '.join(entries) + '], dtype=float)')
                elif rows == 0:
                    out.append(f'numpy.zeros((0, {cols}))')
                else:
                    out.append('numpy.array([' + ', '.join(
                        '[' + ', '.join(entries[r * cols:(r + 1) * cols]) + ']'
                        for r in range(rows)) + '], dtype=float)')
            return ', '.join(out)

        self.closure(name, doc, arguments, flat, returns)


def embedded_pair(module: Module, name: str, accelerations, method: str = 'dopri5') -> None:
    """pair(t, state, inputs, h, rates) -> (new, rates at new, error norm): one step of h of
    the Dormand–Prince 5(4) pair (nh_sim.integrators.DOPRI5_A, DOPRI5_E) or, ``method=
    'dop853'``, of the 8(5,3) one (nh_sim.integrators.dop853_tableau) of
    (q' = B s, s' = accelerations) from the rates at the state (FSAL), its stages
    inline as in :meth:`Module.rk4` (a stage evaluates only the state-dependent
    subexpressions, stage states only for the variables the rates read, what depends on
    the held input alone once per step), and the error norm of the factory's (rtol,
    atol): the RMS one of :func:`nh_sim.integrators.error_norm` (dopri5), DOP853's of
    :func:`nh_sim.integrators.dop853_pair_floats` (the rates the held input fixes have
    no error: left out of both sums). The same source runs interpreted and compiled
    (nh_sim.compiled), the same arithmetic in the same order."""
    if method == 'dopri5':
        c, a, errors, title = DOPRI5_C, DOPRI5_A, (DOPRI5_E,), 'Dormand–Prince 5(4)'
    else:
        c, a, e5, e3 = dop853_tableau()
        errors, title = (e5, e3), 'DOP853'
    last = len(a)  # the stage of the new state (its rate: the next step's first), from 1
    printer = FloatPrinter()
    eq = module.eq
    state, inputs = eq.state, eq.inputs
    block = Block(list(eq.velocity) + list(accelerations),
                  {**{s: 2 for s in state}, **{u: 1 for u in inputs}})
    varying = [block.level(e) == 2 for e in block.outputs]
    read = set(block.used(state))
    body = [f'def {name}({module._signature(["_rtol", "_atol"])}):',
            f'{INDENT}"""{name}(t, state, inputs, h, rates) -> (new, rates at new, error '
            f'norm): one {title} step of h."""']
    body += [INDENT + line for line in module._bind_parameters(block)]
    body += [INDENT + line for line in block.lines(printer, 0)]
    inner = _unpack('_state', state, set(state))
    inner += _unpack('_inputs', inputs, set(block.used(inputs)))
    inner += _unpack('_rates', [sp.Symbol(f'_k1_{s}') for s in state], {
        sp.Symbol(f'_k1_{s}') for s, v in zip(state, varying) if v})
    inner += block.lines(printer, 1)
    constant = {}  # rates that the held input and the parameters fix: once per step
    for s, e, v in zip(state, block.outputs, varying):
        if not v:
            constant[s] = printer.doprint(e)
            if e != 0:
                inner.append(f'_k_{s} = {constant[s]}')
    stage_rates = [[sp.Symbol(f'_k1_{s}') if v else None for s, v in zip(state, varying)]]

    def combination(weights, i):
        terms = [f'{w!r} * {k[i]}' for w, k in zip(weights, stage_rates) if w]
        return ' + '.join(terms)

    for stage in range(2, last + 1):
        weights = a[stage - 1]
        rename = {}
        for i, s in enumerate(state):
            if s in read and block.outputs[i] != 0:
                target = sp.Symbol(f'_s{stage}_{s}' if stage < last else f'_new_{s}')
                if varying[i]:
                    inner.append(f'{target} = {s} + _h * ({combination(weights, i)})')
                else:
                    inner.append(f'{target} = {s} + {c[stage - 1]!r} * _h * _k_{s}')
                rename[s] = target
        for z, e in block.assignments:
            if block.levels[z] == 2:
                rename[z] = sp.Symbol(f'{z}_{stage}')
                inner.append(f'{rename[z]} = {printer.doprint(e.xreplace(rename))}')
        current = []
        for i, (s, e) in enumerate(zip(state, block.outputs)):
            if not varying[i]:
                current.append(None)
            elif e.xreplace(rename).is_Symbol:  # a speed: its stage value, no new name
                current.append(e.xreplace(rename))
            else:
                current.append(sp.Symbol(f'_k{stage}_{s}'))
                inner.append(f'{current[-1]} = {printer.doprint(e.xreplace(rename))}')
        stage_rates.append(current)
    new, rates_new = [], []
    for i, s in enumerate(state):
        if s in read and block.outputs[i] != 0:
            new.append(f'_new_{s}')
        elif block.outputs[i] == 0:
            new.append(str(s))
        else:  # not read by the rates: the new solution written here
            name_ = f'_new_{s}'
            inner.append(f'{name_} = {s} + _h * ({combination(a[last - 1], i)})'
                         if varying[i] else f'{name_} = {s} + _h * _k_{s}')
            new.append(name_)
        rates_new.append(str(stage_rates[-1][i]) if varying[i] else
                         (f'_k_{s}' if block.outputs[i] != 0 else '0.0'))
    if method == 'dopri5':
        inner.append('_total = 0.0')
        for i, s in enumerate(state):
            if varying[i]:
                inner.append(f'_e_{s} = _h * ({combination(DOPRI5_E, i)})')
                inner.append(f'_scaled = _e_{s} / (_atol + _rtol * _max(abs({s}), '
                             f'abs({new[i]})))')
                inner.append('_total += _scaled * _scaled')
        norm = f'sqrt(_total / {len(state)})'
    else:  # |h| ‖e5‖² / √((‖e5‖² + 0.01 ‖e3‖²) n), 0 where both vanish
        inner += ['_high = 0.0', '_low = 0.0']
        for i, s in enumerate(state):
            if varying[i]:
                inner.append(f'_scale = _atol + _rtol * _max(abs({s}), abs({new[i]}))')
                inner.append(f'_e5 = ({combination(e5, i)}) / _scale')
                inner.append(f'_e3 = ({combination(e3, i)}) / _scale')
                inner += ['_high += _e5 * _e5', '_low += _e3 * _e3']
        norm = (f'(0.0 if _high == 0.0 and _low == 0.0 else '
                f'abs(_h) * _high / sqrt((_high + 0.01 * _low) * {len(state)}))')
    inner.append(f'return {_tuple(new)}, {_tuple(rates_new)}, {norm}')
    body += [f'{INDENT}def {name}(_t, _state, _inputs, _h, _rates):']
    body += [2 * INDENT + line for line in inner]
    body.append(f'{INDENT}return {name}')
    module.chunks.append('\n'.join(body))


def generate(declaration: Declaration, extra=None, origin: str | None = None) -> str:
    """The source of the module generated from ``declaration``; ``extra(module)`` may add
    closures of its own (:meth:`Module.closure`), ``origin`` is passed to :meth:`Module.build`."""
    names = [*declaration.coordinates, *(p.symbol for p in declaration.parameters),
             *(p.name for p in declaration.parameters), *declaration.state_names,
             *(f'u_{name}' for name in declaration.input_names)]
    clock = ('t',) if getattr(declaration, 'timed', False) else ()  # a timed state's t
    clashes = sorted({n for n in names if reserved(n) and n not in clock})
    if clashes:
        raise ValueError(f'{declaration.name}: the names {clashes} are reserved by the '
                         'generated code')
    if declaration.prescribed:
        prescribed.gait_expressions(declaration)  # a gait that cannot be one: before deriving
    if isinstance(declaration, AttitudeDeclaration):
        from nh_sim.mechanics.generate_attitude import AttitudeModule
        module = AttitudeModule(declaration, derive_attitude(declaration))
    else:
        module = Module(declaration, derive(declaration))
    if declaration.prescribed:
        prescribed.add_gait(module)
        prescribed.add_prescribed(module)
    if extra is not None:
        extra(module)
    return module.build(origin)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--check', action='store_true',
                        help='compare instead of writing; exit 1 on any difference')
    arguments = parser.parse_args(argv)
    from nh_sim.mechanics import generate_bodies, vakonomic
    from nh_sim.mechanics.systems import ALL, BODIES, VAKONOMIC
    sources = [(OUTPUT / f'{d.name}.py', lambda d=d: generate(d)) for d in ALL]
    sources += [(OUTPUT / f'{d.name}{vakonomic.SUFFIX}.py',
                 lambda d=d, m=m: vakonomic.generate(d, m)) for d, m in VAKONOMIC]
    sources += [(OUTPUT / f'{d.name}{generate_bodies.SUFFIX}.py',
                 lambda d=d: generate_bodies.generate(d)) for d in BODIES]
    sources += [(OUTPUT / f'{d.name}{generate_bodies.MOTION_SUFFIX}.py',
                 lambda d=d: generate_bodies.generate_motion(d)) for d in BODIES]
    different = []
    for path, source in sources:
        text = source()
        if arguments.check:
            if not path.exists() or path.read_text() != text:
                different.append(str(path))
        else:
            path.write_text(text)
    for path in different:
        print(f'{path} differs from its declaration; run python -m nh_sim.mechanics.generate')
    return 1 if different else 0


if __name__ == '__main__':
    sys.exit(main())
