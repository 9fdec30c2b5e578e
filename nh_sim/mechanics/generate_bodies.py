"""The generated module of a :class:`~nh_sim.mechanics.bodies.BodiesDeclaration`'s steady
motions: for each, a function of the parameters that returns (M, C1, K0, K2, F) of its
linearisation M z'' + v C1 z' + (g K0 + v² K2) z = F u (:func:`derive_bodies.linearise`),
g the gravity's magnitude (a parameter), the common subexpressions written once.

Written by ``python -m nh_sim.mechanics.generate`` to
``nh_sim/models/generated/<name>_linear.py``.
"""

from __future__ import annotations

import sympy as sp

from nh_sim.mechanics.bodies import BodiesDeclaration
from nh_sim.mechanics.derive_bodies import kinematics, linearise
from nh_sim.mechanics.generate import INDENT, MATH, Block, FloatPrinter, _tuple

SUFFIX = '_linear'


def _matrix(printed, shape):
    rows, cols = shape
    return _tuple([_tuple(printed[r * cols:(r + 1) * cols]) for r in range(rows)])


def _steady_function(declaration: BodiesDeclaration, steady) -> str:
    k = kinematics(declaration)
    gravity = k.gravity[2]
    if not isinstance(gravity, sp.Symbol):
        raise ValueError(f'{declaration.name}: the gravity must be a parameter along z')
    linear = linearise(declaration, steady)
    matrices = (*linear.split(gravity), linear.inputs)
    block = Block([e for m in matrices for e in m], {})
    printer = FloatPrinter()
    used = {str(s) for s in block.used(k.parameters)}
    names = ', '.join(p.name for p in declaration.parameters)
    doc = (f'(M, C1, K0, K2, F) at {steady.name!r}: M z\'\' + {steady.speed} C1 z\' + '
           f'({gravity} K0 + {steady.speed}² K2) z = F u, z = {tuple(steady.perturbed)}, '
           f'u = {declaration.input_names}.')
    lines = [f'def {steady.name}({names}):', f'{INDENT}"""{doc}"""']
    lines += [f'{INDENT}{p.symbol} = {p.name}' for p in declaration.parameters
              if p.symbol != p.name and p.symbol in used]
    lines += [INDENT + line for line in block.lines(printer, 0)]
    printed = [printer.doprint(e) for e in block.outputs]
    out, start = [], 0
    for m in matrices:
        out.append(_matrix(printed[start:start + len(m)], m.shape))
        start += len(m)
    lines.append(f'{INDENT}return {", ".join(out)}')
    return '\n'.join(lines)


def generate(declaration: BodiesDeclaration) -> str:
    """The module's source."""
    header = (f'"""{declaration.title}: linearised.\n\n'
              f'Generated from the declaration {declaration.name!r} in nh_sim.mechanics.systems\n'
              'by `python -m nh_sim.mechanics.generate`. Do not edit: '
              'test/test_bicycle_linear.py\nregenerates it and fails on any difference.\n\n'
              f'Each function takes the parameters {tuple(p.name for p in declaration.parameters)}.\n'
              '"""\n\n# flake8: noqa\n'
              f'from math import {", ".join(MATH)}  # noqa: F401\n')
    return header + '\n\n' + '\n\n\n'.join(
        _steady_function(declaration, steady) for steady in declaration.steady) + '\n'
