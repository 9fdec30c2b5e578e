"""The equations of a declared system, readable: ``python -m nh_sim.mechanics.show``.

For a system file (``FILE.yaml``, a path or the name of a shipped example) or a built-in
declaration's name (``sleigh``, ``vertical_disk``, ...; ``--list`` lists them) it prints
what :func:`nh_sim.mechanics.derive.derive` derives: the constraints A(q) q' = 0, the
chart q' = B(q) s, the energy, the dissipated power and the reduced
Lagrange–d'Alembert equations s' = f(q, s, u), as sympy's LaTeX (``--latex``) or as
plain text (``--text``, the default)::

    python -m nh_sim.mechanics.show systems/knife_edge.yaml --latex
    python -m nh_sim.mechanics.show sleigh

A system file is loaded and checked by :mod:`nh_sim.mechanics.yaml_system` exactly as
``declared_sim`` does it (a malformed file: exit code 2 and the one line naming file and
line). The docs render the same :func:`rendered` equations of every declared system.
The derivation takes seconds (sympy); :func:`rendered` keeps its result in
``<cache>/equations`` (the cache of ``declared_sim``), keyed by the declaration and the
sources that derive and print it.
"""

from __future__ import annotations

import argparse
import dataclasses
import hashlib
import json
import sys
from pathlib import Path

from nh_sim.mechanics import systems
from nh_sim.mechanics.declaration import Declaration

BUILT_IN = {declaration.name: declaration for declaration in systems.ALL}
SOLVED_LENGTH = 400  # characters of s' = f(q, s, u) shown solved; longer: B^T M B s' = b only


@dataclasses.dataclass(frozen=True)
class Shown:
    """One system's equations: (what, [(left-hand side, right-hand side)]) groups, each
    side as LaTeX and as plain text."""

    title: str
    groups: tuple[tuple[str, tuple[tuple[str, str, str, str], ...]], ...]

    def latex(self) -> str:
        lines = [f'% {self.title}']
        for what, equations in self.groups:
            lines.append(f'% {what}')
            lines += [f'{left} = {right}' for left, right, _, _ in equations]
        return '\n'.join(lines)

    def text(self) -> str:
        lines = [self.title]
        for what, equations in self.groups:
            lines.append(f'\n{what}:')
            lines += [f'  {left} = {right}' for _, _, left, right in equations]
        return '\n'.join(lines)


def declaration_of(name: str) -> Declaration:
    """A built-in declaration by name, else the declaration of the system file ``name``
    (resolved as ``declared_sim`` resolves ``system_file``), loaded and checked."""
    if name in BUILT_IN:
        return BUILT_IN[name]
    from nh_sim.mechanics import yaml_system
    system = yaml_system.load(yaml_system.resolve(name))
    yaml_system.check(system)
    return system.declaration


def _names(equations) -> dict:
    """Display names: q_dot as q with a dot, u_wheel as u with the input's name."""
    import sympy as sp
    names = {}
    for symbol, coordinate in zip(equations.q_dot, equations.q):
        names[symbol] = r'\dot{%s}' % sp.latex(coordinate)
    for symbol, name in zip(equations.inputs, equations.declaration.input_names):
        names[symbol] = r'u_{\mathrm{%s}}' % name.replace('_', r'\_')
    return names


def _rate_name(speed, names) -> str:
    import sympy as sp
    shown = names.get(speed, sp.latex(speed))
    return shown.replace(r'\dot{', r'\ddot{', 1) if shown.startswith(r'\dot{') \
        else r'\dot{%s}' % shown


def derived(declaration: Declaration) -> Shown:
    """Derive ``declaration`` (sympy) and print its equations."""
    import sympy as sp

    from nh_sim.mechanics.attitude import AttitudeDeclaration
    from nh_sim.mechanics.bodies import BodiesDeclaration
    if isinstance(declaration, AttitudeDeclaration):
        return attitude_derived(declaration)
    if isinstance(declaration, BodiesDeclaration):
        return bodies_derived(declaration)

    from nh_sim.mechanics.derive import derive
    e = derive(declaration)
    names = _names(e)

    def tex(expression) -> str:
        return sp.latex(expression, symbol_names=names)

    def pair(left_tex, left_text, expression):
        return (left_tex, tex(expression), left_text, sp.sstr(expression))

    dots = [r'\dot{%s}' % sp.latex(c) for c in e.q]
    groups = []
    if e.constraint.shape[0]:
        groups.append(('constraints A(q) q\' = 0', tuple(
            pair(tex((e.constraint[i, :] * sp.Matrix(e.q_dot))[0]), sp.sstr(
                (e.constraint[i, :] * sp.Matrix(e.q_dot))[0]), sp.Integer(0))
            for i in range(e.constraint.shape[0]))))
    groups.append(('the chart: q\' = B(q) s', tuple(
        pair(dot, str(v), value) for dot, v, value in zip(dots, e.q_dot, e.velocity))))
    groups.append(('energy', (pair('E', 'E', e.energy),)))
    if e.dissipation_power != 0:
        groups.append(('dissipated power', (pair('P', 'P', e.dissipation_power),)))
    rates = [sp.Symbol(f"{speed}'") for speed in e.speeds]  # s', shown with a dot
    names.update({rate: _rate_name(speed, names) for rate, speed in zip(rates, e.speeds)})
    groups.append(("reduced Lagrange-d'Alembert equations: B^T M B s' = b(q, s, u)", tuple(
        pair(tex(left), sp.sstr(left), e.reduced_force[i])
        for i, left in enumerate(e.reduced_mass * sp.Matrix(rates)))))
    if all(len(sp.sstr(rate)) <= SOLVED_LENGTH for rate in e.accelerations):
        groups.append(("solved: s' = f(q, s, u)", tuple(
            pair(_rate_name(speed, names), f"{speed}'", rate)
            for speed, rate in zip(e.speeds, e.accelerations))))
    return Shown(declaration.title, tuple(groups))


def attitude_derived(declaration) -> Shown:
    """:func:`derived` of an :class:`~nh_sim.mechanics.attitude.AttitudeDeclaration`: the
    constraints A(q) v + b(q) = 0, q' from the angular velocities, the energy and the
    reduced (Hamel) equations of :mod:`nh_sim.mechanics.derive_attitude`; long expressions
    are left out."""
    import sympy as sp

    from nh_sim.mechanics import derive_attitude

    e = derive_attitude.derive(declaration)

    def pair(left, right):
        return (sp.latex(left), sp.latex(right), sp.sstr(left), sp.sstr(right))

    def short(expression):
        return len(sp.sstr(expression)) <= 4 * SOLVED_LENGTH

    groups = []
    if e.constraint.shape[0]:
        rows = e.constraint * sp.Matrix(e.velocities) + e.affine
        groups.append(("constraints A(q) v + b(q) = 0",
                       tuple(pair(row, sp.Integer(0)) for row in rows)))
    groups.append(("q' from the velocities (the quaternion's rate from the angular velocity)",
                   tuple(pair(sp.Symbol(f'{c}_dot'), v) for c, v in zip(e.q, e.velocity))))
    energy = min((e.energy, sp.expand(e.energy)), key=lambda x: len(sp.sstr(x)))
    groups.append(('energy', (pair(sp.Symbol('E'), energy),)))
    rates = sp.Matrix([sp.Symbol(f'{speed}_dot') for speed in e.speeds])
    left = e.reduced_mass * rates
    if all(short(left[i]) and short(e.reduced_force[i]) for i in range(len(e.speeds))):
        groups.append(("reduced (Hamel) equations: B^T M B s' = b(q, s, u)",
                       tuple(pair(left[i], e.reduced_force[i])
                             for i in range(len(e.speeds)))))
    else:
        groups.append(("solved: s' = f(q, s, u), where short", tuple(
            pair(rate, a) for rate, a in zip(rates, e.accelerations) if short(a))
            or (pair(sp.Symbol('s_dot'), sp.Symbol('(long)')),)))
    return Shown(declaration.title, tuple(groups))


def bodies_derived(declaration) -> Shown:
    """:func:`derived` of a :class:`~nh_sim.mechanics.bodies.BodiesDeclaration`: each
    body's mass centre r_G (ground components), the holonomic constraints f(q) = 0, the
    wheels' no-slip rows C(q) q' = 0 and the potential energy V of
    :mod:`nh_sim.mechanics.derive_bodies`; an expression longer than a few lines is named
    (long), not written out (the equations are M q'' + h = Q u + Cᵀ λ, generated)."""
    import sympy as sp

    from nh_sim.mechanics.derive_bodies import kinematics

    k = kinematics(declaration)
    names = {v: r'\dot{%s}' % sp.latex(c) for c, v in zip(k.q, k.q_dot)}

    w = sp.Wild('w')

    def pair(left, right):
        right = (sp.Integer(0) + right).replace(sp.sin(w)**2 + sp.cos(w)**2, 1)  # unit axes
        long = len(sp.sstr(right)) > 4 * SOLVED_LENGTH
        right = sp.Symbol('(long)') if long else right
        return (sp.latex(left, symbol_names=names), sp.latex(right, symbol_names=names),
                sp.sstr(left), sp.sstr(right))

    groups = [('mass centres r_G (ground components)', tuple(
        pair(sp.Symbol(f'r_{b.name}_{axis}'), k.positions[b.mass_centre][i])
        for b in declaration.bodies for i, axis in enumerate('xyz')))]
    if k.holonomic:
        groups.append(('holonomic constraints f(q) = 0 (the dependent coordinate named)',
                       tuple(pair(sp.Symbol(f'f_{name}'), f) for name, f in k.holonomic)))
    if k.slip.shape[0]:
        rows = k.slip * sp.Matrix(k.q_dot)
        groups.append(("rolling without slip: C(q) q' = 0, the contact's velocity along the "
                       'ground', tuple(pair(sp.Symbol(f'C_{i + 1}'), row)
                                       for i, row in enumerate(rows))))
    groups.append(('potential energy', (pair(sp.Symbol('V'), k.potential),)))
    return Shown(declaration.title, tuple(groups))


def _key(declaration: Declaration) -> str:
    here = Path(__file__).resolve().parent
    digest = hashlib.sha256(repr(declaration).encode())
    for name in ('derive.py', 'derive_attitude.py', 'derive_bodies.py', 'show.py'):
        digest.update((here / name).read_bytes())
    return digest.hexdigest()[:24]


def rendered(declaration: Declaration, directory: Path | None = None) -> Shown:
    """:func:`derived`, from the cache when it holds this declaration's equations."""
    from nh_sim.mechanics.yaml_system import cache_directory
    directory = Path(directory) if directory is not None else cache_directory() / 'equations'
    path = directory / f'{declaration.name}_{_key(declaration)}.json'
    try:
        data = json.loads(path.read_text())
        return Shown(data['title'], tuple((what, tuple(tuple(e) for e in equations))
                                          for what, equations in data['groups']))
    except (OSError, ValueError, KeyError, TypeError):
        pass
    shown = derived(declaration)
    try:
        directory.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(dataclasses.asdict(shown)))
    except OSError:
        pass  # an unwritable cache only costs the derivation next time
    return shown


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog='python -m nh_sim.mechanics.show',
                                     description=__doc__.split('\n\n')[1])
    parser.add_argument('system', nargs='?', help='a system file, or a built-in name')
    form = parser.add_mutually_exclusive_group()
    form.add_argument('--latex', action='store_true', help="sympy's LaTeX, one per line")
    form.add_argument('--text', action='store_true', help='plain text (the default)')
    parser.add_argument('--list', action='store_true', help='list the built-in names')
    args = parser.parse_args(argv)
    if args.list or args.system is None:
        print('\n'.join(f'{name}: {d.title}' for name, d in BUILT_IN.items()))
        return 0
    from nh_sim.mechanics.yaml_system import SystemFileError
    try:
        shown = rendered(declaration_of(args.system))
    except SystemFileError as error:
        print(f'show: {error}', file=sys.stderr)
        return 2
    print(shown.latex() if args.latex else shown.text())
    return 0


if __name__ == '__main__':
    sys.exit(main())
