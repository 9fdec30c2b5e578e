"""The steady motions of a declaration of bodies, linearised at its parameters' defaults.

For each steady motion (a system file's section ``steady``, or a built-in declaration's
``steady``): M, C1, K0, K2 and F of M z'' + v C1 z' + (g K0 + v² K2) z = F u
(:func:`~nh_sim.mechanics.derive_bodies.linearise`, g the gravity's parameter), the
eigenvalues of (z, z') at speeds from LOW to HIGH, and the speeds between where the largest
real part changes sign (:class:`~nh_sim.models.steady_linear.SteadyLinear`)::

    python -m nh_sim.mechanics.steady systems/whipple_bicycle.yaml --speeds 0 10 11

Deriving takes sympy (the ``declared`` extra) and, for the bicycle, about 10 s.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from nh_sim.mechanics.bodies import BodiesDeclaration, Steady
from nh_sim.models.steady_linear import SteadyLinear


def linear_at_defaults(declaration: BodiesDeclaration, steady: Steady) -> SteadyLinear:
    """The linearisation of ``steady`` with every parameter at its default. The gravity
    is one parameter along z (times a number) or none (then K0 = 0)."""
    import sympy as sp

    from nh_sim.mechanics.derive_bodies import kinematics, linearise

    k = kinematics(declaration)
    found = set().union(*(e.free_symbols for e in k.gravity))
    if len(found) > 1:
        raise ValueError(f'{declaration.name}: the gravity must be one parameter (times a '
                         f'number) to split K = g K0 + v² K2, not {list(k.gravity)}')
    gravity = found.pop() if found else sp.Symbol('_no_gravity')
    defaults = {k.symbols[p.symbol]: sp.Float(p.default, 17) for p in declaration.parameters}
    linear = linearise(declaration, steady)
    matrices = [m.xreplace(defaults).evalf(17) for m in (*linear.split(gravity), linear.inputs)]
    left = sorted(str(s) for m in matrices for s in m.free_symbols)
    if left:
        raise ValueError(f'{declaration.name}: {steady.name}: the matrices still hold {left}')
    return SteadyLinear(*(np.array(m.tolist(), dtype=float) for m in matrices),
                        float(defaults.get(gravity, 0.0)))


def report(declaration: BodiesDeclaration, speeds) -> str:
    """The text :func:`main` prints."""
    lines = [declaration.title]
    for steady in declaration.steady:
        linear = linear_at_defaults(declaration, steady)
        lines += [f'\n{steady.name}: M z\'\' + {steady.speed} C1 z\' + (g K0 + {steady.speed}² '
                  f'K2) z = F u, z = {list(steady.perturbed)}, u = {list(declaration.input_names)}'
                  f', g = {linear.gravity}']
        for name in ('M', 'C1', 'K0', 'K2', 'F'):
            lines += [f'{name} =', np.array2string(getattr(linear, name), precision=14,
                                                    max_line_width=100)]
        lines.append(f'eigenvalues of (z, z\') against {steady.speed}:')
        for v in speeds:
            values = sorted(linear.eigenvalues(v), key=lambda e: (-e.real, e.imag))
            lines.append(f'  {v:8.4f}: ' + '  '.join(f'{e.real:+.6e}{e.imag:+.6e}j'
                                                    for e in values))
        changes = linear.sign_changes(speeds)
        lines.append('the largest real part changes sign at ' + (
            ', '.join(f'{v:.12g}' for v in changes) if changes else 'no speed between these'))
    return '\n'.join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog='python -m nh_sim.mechanics.steady',
                                     description=__doc__.split('\n\n')[1])
    parser.add_argument('system', help='a system file with bodies, or a built-in name')
    parser.add_argument('--speeds', nargs=3, type=float, default=(0.0, 10.0, 11),
                        metavar=('LOW', 'HIGH', 'COUNT'), help='the speeds of the table')
    args = parser.parse_args(argv)
    from nh_sim.mechanics.show import declaration_of
    from nh_sim.mechanics.yaml_system import SystemFileError
    try:
        declaration = declaration_of(args.system)
        if not getattr(declaration, 'steady', ()):
            raise ValueError(f'{args.system}: no steady motion declared (a bodies '
                             'declaration\'s section steady)')
        print(report(declaration, np.linspace(args.speeds[0], args.speeds[1],
                                              max(2, int(args.speeds[2])))))
    except (SystemFileError, ValueError) as error:
        print(f'steady: {error}', file=sys.stderr)
        return 2
    return 0


if __name__ == '__main__':
    sys.exit(main())
