"""The generated modules of a :class:`~nh_sim.mechanics.bodies.BodiesDeclaration`.

``<name>_linear.py`` (:func:`generate`): for each steady motion, a function of the
parameters that returns (M, C1, K0, K2, F) of its linearisation
M z'' + v C1 z' + (g K0 + v² K2) z = F u (:func:`derive_bodies.linearise`), g the gravity's magnitude (a parameter), the common subexpressions written once; and the
closure ``holonomic`` of the holonomic constraints (their residuals and Jacobian in the
dependent coordinates, for a Newton solve at run time).

``<name>.py`` (:func:`generate_motion`): the nonlinear equations
M(q) q'' + h(q, q') = Q(q) u + Cᵀ λ, C(q) q' = 0, as closures of the parameters that a
model solves numerically at run time (:mod:`nh_sim.models.bicycle`): ``constraint_matrix``
C (the no-slip rows, then the holonomic gradients), ``dynamics`` (M, h, the drift
Ċ q' = Σ_j ∂(C q')/∂q_j q_j' of the acceleration constraint C q'' + Ċ q' = 0),
``input_matrix`` (∂w_i/∂q', row i of input i), ``energy`` T + V and ``drawing`` (the
declared points and each wheel's axle, ground components); the holonomic constraints
are the linear module's ``holonomic``.

A system file's module (:func:`generate_file`, :mod:`nh_sim.mechanics.yaml_system`) is
the nonlinear one with ``holonomic`` and ``body_inertias`` (each body's mass and inertia
entries, so that a model checks them at any parameter values) in it.

Written by ``python -m nh_sim.mechanics.generate`` to ``nh_sim/models/generated/``.
"""

from __future__ import annotations

import types

import sympy as sp

from nh_sim.mechanics.bodies import BodiesDeclaration
from nh_sim.mechanics.derive_bodies import kinematics, linearise
from nh_sim.mechanics.generate import INDENT, MATH, Block, FloatPrinter, Module, _tuple

SUFFIX = '_linear'
MOTION_SUFFIX = ''


def _matrix(printed, shape):
    rows, cols = shape
    return _tuple([_tuple(printed[r * cols:(r + 1) * cols]) for r in range(rows)])


def _steady_function(module: Module, steady) -> str:
    declaration = module.declaration
    k = kinematics(declaration)
    gravity = k.gravity[2]
    if not isinstance(gravity, sp.Symbol):
        raise ValueError(f'{declaration.name}: the gravity must be a parameter along z')
    linear = linearise(declaration, steady)
    matrices = (*linear.split(gravity), linear.inputs)
    block = Block([e for m in matrices for e in m], {})
    printer = FloatPrinter()
    doc = (f'(M, C1, K0, K2, F) at {steady.name!r}: M z\'\' + {steady.speed} C1 z\' + '
           f'({gravity} K0 + {steady.speed}² K2) z = F u, z = {tuple(steady.perturbed)}, '
           f'u = {declaration.input_names}.')
    lines = [f'def {steady.name}({module._signature()}):', f'{INDENT}"""{doc}"""']
    lines += [INDENT + line for line in module._bind_parameters(block)]
    lines += [INDENT + line for line in block.lines(printer, 0)]
    printed = [printer.doprint(e) for e in block.outputs]
    out, start = [], 0
    for m in matrices:
        out.append(_matrix(printed[start:start + len(m)], m.shape))
        start += len(m)
    lines.append(f'{INDENT}return {", ".join(out)}')
    return '\n'.join(lines)


def _holonomic(module: Module) -> None:
    """The closure holonomic(q) -> (f(q), ∂f/∂q_d): the constraints' residuals and their
    Jacobian in the dependent coordinates q_d, row by row (Newton's iteration matrix)."""
    k = kinematics(module.declaration)
    residuals = [f for _, f in k.holonomic]
    dependent = [k.symbols[name] for name, _ in k.holonomic]
    jacobian = sp.Matrix(residuals).jacobian(dependent)
    count = len(residuals)

    def returns(printed):
        return f'{_tuple(printed[:count])}, {_matrix(printed[count:], jacobian.shape)}'

    module.closure('holonomic', f'(f(q), ∂f/∂{tuple(module.declaration.dependent)}) of the '
                   'holonomic constraints f(q) = 0 at the coordinates q.',
                   [('coordinates', k.q)], [*residuals, *jacobian], returns)


def generate(declaration: BodiesDeclaration) -> str:
    """The module's source."""
    k = kinematics(declaration)
    module = Module(declaration, types.SimpleNamespace(parameters=k.parameters))
    module.chunks += [_steady_function(module, steady) for steady in declaration.steady]
    if k.holonomic:
        _holonomic(module)
    header = (f'"""{declaration.title}: linearised, and its holonomic constraints.\n\n'
              f'Generated from the declaration {declaration.name!r} in nh_sim.mechanics.systems\n'
              'by `python -m nh_sim.mechanics.generate`. Do not edit: '
              'test/test_bicycle_linear.py\nregenerates it and fails on any difference.\n\n'
              f'Each function takes the parameters {tuple(module.parameter_names)}.\n'
              '"""\n\n# flake8: noqa\n'
              f'from math import {", ".join(MATH)}  # noqa: F401\n')
    return header + '\n\n' + '\n\n\n'.join(module.chunks) + '\n'


def _rows(shape):
    """returns(printed) of a matrix closure: its rows as tuples."""
    return lambda printed: _matrix(printed, shape)


def _motion_module(declaration: BodiesDeclaration) -> Module:
    """The closures of the nonlinear module (module docstring)."""
    k = kinematics(declaration)
    module = Module(declaration, types.SimpleNamespace(parameters=k.parameters))
    q, q_dot = ('coordinates', k.q), ('velocities', k.q_dot)
    n, rates = len(k.q), sp.Matrix(k.q_dot)
    constraint = k.constraint
    module.closure('constraint_matrix', 'C(q) of C(q) q\' = 0, row by row: the no-slip rows '
                   'of each wheel, then the holonomic constraints\' gradients.', [q],
                   list(constraint), _rows(constraint.shape))
    mass = k.momentum(sp.eye(n))
    drift = (constraint * rates).jacobian(k.q) * rates
    force = k.inertia_forces()

    def dynamics(printed):
        return (f'{_matrix(printed[:n * n], (n, n))}, {_tuple(printed[n * n:n * n + n])}, '
                f'{_tuple(printed[n * n + n:])}')

    module.closure('dynamics', '(M(q), h(q, q\'), Ċ q\') of M q\'\' + h = Q u + Cᵀ λ and '
                   'C q\'\' + Ċ q\' = 0.', [q, q_dot], [*mass, *force, *drift], dynamics)
    works = sp.Matrix([[sp.diff(k.parse(t, f'the input {name}'), v) for v in k.q_dot]
                       for name, t in declaration.inputs])
    module.closure('input_matrix', f'∂w_i/∂q\' of the inputs {declaration.input_names}, row '
                   'by row: Q u = Σ u_i ∂w_i/∂q\'.', [q], list(works), _rows(works.shape))
    module.closure('energy', 'T + V at (q, q\').', [q, q_dot], [k.kinetic + k.potential],
                   lambda printed: printed[0])
    names = [p.name for p in declaration.points]
    axles = [getattr(k.frames[b.frame], w.axle).to_matrix(k.ground)
             for w in declaration.wheels for b in declaration.bodies if b.name == w.body]
    vectors = [k.positions[name] for name in names] + axles
    module.closure('drawing', f'The ground components of the points {tuple(names)}, then of '
                   'the wheels\' axles, as tuples.', [q], [e for v in vectors for e in v],
                   _rows((len(vectors), 3)))
    return module


def generate_motion(declaration: BodiesDeclaration) -> str:
    """The source of the nonlinear module (module docstring)."""
    module = _motion_module(declaration)
    header = (f'"""{declaration.title}: its nonlinear equations.\n\n'
              f'Generated from the declaration {declaration.name!r} in nh_sim.mechanics.systems\n'
              'by `python -m nh_sim.mechanics.generate`. Do not edit: test/test_bicycle.py\n'
              'regenerates it and fails on any difference.\n\n'
              f'Coordinates {tuple(declaration.coordinates)}; each function takes the '
              f'parameters\n{tuple(module.parameter_names)} and returns a closure.\n'
              '"""\n\n# flake8: noqa\n'
              f'from math import {", ".join(MATH)}  # noqa: F401\n')
    return header + '\n\n' + '\n\n\n'.join(module.chunks) + '\n'


def generate_file(declaration: BodiesDeclaration, origin: str) -> str:
    """The source of a system file's module: the nonlinear closures, ``holonomic`` (if it
    has holonomic constraints) and ``body_inertias``; ``origin`` opens its docstring."""
    k = kinematics(declaration)
    module = _motion_module(declaration)
    if k.holonomic:
        _holonomic(module)
    entries = [e for b in declaration.bodies for e in (
        k.parse(b.mass, f'body {b.name}: its mass'),
        *(k.parse(i, f'body {b.name}: its inertia') for i in b.inertia))]
    module.closure('body_inertias', '(mass, xx, yy, zz, xy, yz, zx) of each body '
                   f'{tuple(b.name for b in declaration.bodies)}, as tuples.', [], entries,
                   _rows((len(declaration.bodies), 7)))
    header = (f'"""{origin}\n\n{declaration.title}: its nonlinear equations.\n"""\n\n'
              '# flake8: noqa\n'
              f'from math import {", ".join(MATH)}  # noqa: F401\n')
    return header + '\n\n' + '\n\n\n'.join(module.chunks) + '\n'
