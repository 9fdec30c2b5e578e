"""A system declared by its user in a YAML file (``declared_sim``): read, checked, derived.

The file holds the fields of a :class:`~nh_sim.mechanics.declaration.Declaration`
(coordinates, parameters, energies, constraints, chart, inputs; Bloch §1.3) and
what the simulator publishes: which coordinates are the odometry pose (x, y, yaw)
and which are joints, and optionally the kinematic mode (each speed of the chart
as a function of the ``cmd_vel`` fields ``linear_x`` … ``angular_z``)::

    name: knife_edge
    coordinates: [x, y, phi]
    parameters:
      mass: {symbol: m, default: 1.0, range: [1.0e-6, 1.0e6], unit: kg}
    kinetic: m/2*(x_dot**2 + y_dot**2) + J/2*phi_dot**2
    constraints: [x_dot*sin(phi) - y_dot*cos(phi)]
    speeds: {v: x_dot*cos(phi) + y_dot*sin(phi), omega: phi_dot}
    odometry: {x: x, y: y, yaw: phi}

:func:`load` reads and checks the structure without sympy (names, counts,
references, numbers, and every expression's syntax through the whitelist of
:mod:`nh_sim.mechanics.expressions`: nothing in a file is ever evaluated);
:func:`compiled` returns the generated module (the code of
:mod:`nh_sim.mechanics.generate` plus the outputs and the kinematic speeds) from
the cache, or checks every expression with sympy (:func:`check`: unknown names,
constraints not linear in the velocities, a singular chart, ...), derives, and
writes it there. Every error is a :class:`SystemFileError` "file:line: reason".
sympy is needed only when the cache misses (the ``declared`` extra).
"""

from __future__ import annotations

import dataclasses
import hashlib
import logging
import os
import re
import secrets
import stat
import sys
import tempfile
import time
import types
from pathlib import Path

import yaml

from nh_sim.mechanics import expressions, yaml_bodies
from nh_sim.mechanics.attitude import FRAMES, Attitude, AttitudeDeclaration
from nh_sim.mechanics.bodies import BodiesDeclaration
from nh_sim.mechanics.declaration import Declaration, Parameter

TWIST_SYMBOLS = {'linear_x': 'linear.x', 'linear_y': 'linear.y', 'linear_z': 'linear.z',
                 'angular_x': 'angular.x', 'angular_y': 'angular.y',
                 'angular_z': 'angular.z'}  # the cmd_vel fields, as the kinematic map names them
POSE_FIELDS = ('x', 'y', 'yaw')
MODES = ('dynamic', 'kinematic', 'prescribed')
FUSED = ('rk4', 'dopri5', 'dop853')  # the integrators whose steps can be generated fused
KEYS = ('name', 'title', 'coordinates', 'parameters', 'kinetic', 'potential', 'dissipation',
        'constraints', 'speeds', 'inputs', 'definitions', 'odometry', 'joints', 'kinematic',
        'modes', 'prescribed', 'attitudes', 'kept', 'fused', *yaml_bodies.KEYS)
ATTITUDE_KEYS = ('frame', 'quaternion', 'matrix', 'body', 'spatial')
REQUIRED = ('coordinates', 'kinetic', 'speeds')
PARAMETER_KEYS = ('symbol', 'default', 'range', 'unit', 'meaning', 'note')


LOG = logging.getLogger('nh_sim.declared_sim')


class SystemFileError(ValueError):
    """A system file that cannot be simulated; the message is 'file:line: reason'."""

    @classmethod
    def at(cls, path, line: int, reason: str) -> 'SystemFileError':
        return cls(f'{path}:{line}: {reason}')


@dataclasses.dataclass(frozen=True)
class SystemFile:
    """A loaded system file: the declaration and the simulator's view of it."""

    path: str
    text: str
    declaration: Declaration
    pose: tuple[tuple[str, str, int], ...]  # (pose field x | y | yaw, coordinate, sign ±1)
    joints: tuple[tuple[str, str], ...]  # (joint name, coordinate)
    kinematic: tuple[tuple[str, str], ...]  # (speed, its value from the twist); () if none
    modes: tuple[str, ...]
    lines: dict  # (section, name or index) -> line of the file, for the errors

    @property
    def twist_fields(self) -> tuple[str, ...]:
        """The cmd_vel fields the kinematic map reads, in the order of TWIST_SYMBOLS."""
        used = set().union(*(identifiers(text) for _, text in self.kinematic))
        return tuple(field for symbol, field in TWIST_SYMBOLS.items() if symbol in used)

    def pose_of(self, at: dict, fields=POSE_FIELDS) -> list:
        """(value, rate) of each pose field, from ``at`` {coordinate: (value, rate)}: its
        coordinate's, negated where the file says ``-name`` (a frame with z down, as the
        bicycle's, published with z up: REP-103); (0, 0) for a field the file leaves out."""
        pose = {field: (coordinate, sign) for field, coordinate, sign in self.pose}
        return [(pose[f][1] * at[pose[f][0]][0], pose[f][1] * at[pose[f][0]][1])
                if f in pose else (0, 0) for f in fields]

    def line(self, section: str, key=None) -> int:
        return self.lines.get((section, key), self.lines.get((section, None), 1))

    def error(self, section: str, key, reason: str) -> SystemFileError:
        return SystemFileError.at(self.path, self.line(section, key), reason)


def identifiers(text: str) -> set[str]:
    return set(re.findall(r'[A-Za-z_]\w*', text))


# --- reading (no sympy) -----------------------------------------------------------

class _Reader:
    """Typed access to the composed YAML nodes; every refusal names its line."""

    def __init__(self, path: str) -> None:
        self.path = path
        self.lines = {}

    def fail(self, node, reason: str):
        raise SystemFileError.at(self.path, node.start_mark.line + 1, reason)

    def fail_at(self, section: str, key, reason: str):
        """Refused on the line recorded for (section, key), else the section's."""
        line = self.lines.get((section, key), self.lines.get((section, None), 1))
        raise SystemFileError.at(self.path, line, reason)

    def mapping(self, node, what: str) -> list[tuple[str, object, object]]:
        """[(key, key node, value node)], keys unique scalars."""
        if not isinstance(node, yaml.MappingNode):
            self.fail(node, f'{what} must be a mapping (name: value)')
        seen, items = set(), []
        for key_node, value_node in node.value:
            key = self.scalar(key_node, f'a key of {what}')
            if key in seen:
                self.fail(key_node, f'{key!r} is given twice in {what}')
            seen.add(key)
            items.append((key, key_node, value_node))
        return items

    def sequence(self, node, what: str) -> list:
        if not isinstance(node, yaml.SequenceNode):
            self.fail(node, f'{what} must be a list')
        return list(node.value)

    def scalar(self, node, what: str) -> str:
        if not isinstance(node, yaml.ScalarNode) or node.value == '' and node.tag.endswith('null'):
            self.fail(node, f'{what} must be a single value')
        return node.value

    def name(self, node, what: str) -> str:
        text = self.scalar(node, what)
        if not (text.isidentifier() and text.isascii()) or expressions.reserved(text):
            self.fail(node, f'{what} {text!r} is not a usable name: ASCII letters, digits and '
                      '_, not beginning with _ (reserved for the generated code), not a '
                      f'Python keyword nor a word of the expressions {list(expressions.WORDS)}')
        return text

    def number(self, node, what: str) -> float:
        text = self.scalar(node, what)
        try:
            value = float(text)
        except ValueError:
            self.fail(node, f'{what} must be a number, got {text!r}')
        if value != value or value in (float('inf'), float('-inf')):
            self.fail(node, f'{what} must be finite, got {text!r}')
        return value

    def expression(self, node, what: str, section: str, key) -> str:
        self.lines[section, key] = node.start_mark.line + 1
        text = ' '.join(self.scalar(node, what).split())
        try:
            expressions.parse(text)  # the whitelist, before anything else reads it
        except expressions.ExpressionError as error:
            self.fail(node, f'{what}: {error}')
        return text


def _parameter(reader: _Reader, name: str, node) -> Parameter:
    fields = {}
    for key, key_node, value in reader.mapping(node, f'parameter {name}'):
        if key not in PARAMETER_KEYS:
            reader.fail(key_node, f'unknown field {key!r} of parameter {name} '
                        f'(known: {list(PARAMETER_KEYS)})')
        fields[key] = (key_node, value)
    for key in ('default', 'range', 'unit'):
        if key not in fields:
            reader.fail(node, f'parameter {name} needs {key!r}')
    default = reader.number(fields['default'][1], f'the default of {name}')
    bounds = reader.sequence(fields['range'][1], f'the range of {name}')
    if len(bounds) != 2:
        reader.fail(fields['range'][1], f'the range of {name} needs two numbers [low, high]')
    low, high = (reader.number(b, f'the range of {name}') for b in bounds)
    if not low <= default <= high:
        reader.fail(fields['default'][1], f'the default of {name}, {default}, is outside '
                    f'its range [{low}, {high}]')
    symbol = reader.name(fields['symbol'][1], f'the symbol of {name}') \
        if 'symbol' in fields else name
    meaning, note = (reader.scalar(fields[key][1], f'the {key} of {name}') if key in fields
                     else fallback for key, fallback in (('meaning', name), ('note', '')))
    return Parameter(name, symbol, default, low, high,
                     reader.scalar(fields['unit'][1], f'the unit of {name}'), meaning, note)


def _attitude(reader: _Reader, node, index: int) -> Attitude:
    """One entry of ``attitudes``: its frame and names (defaults those of
    :class:`~nh_sim.mechanics.attitude.Attitude`)."""
    fields, default = {}, Attitude()
    for key, key_node, value in reader.mapping(node, f'attitude {index + 1}'):
        if key not in ATTITUDE_KEYS:
            reader.fail(key_node, f'unknown field {key!r} of attitude {index + 1} '
                        f'(known: {list(ATTITUDE_KEYS)})')
        if key == 'frame':
            frame = reader.scalar(value, 'the frame')
            if frame not in FRAMES:
                reader.fail(value, f'the frame of attitude {index + 1} is one of '
                            f'{list(FRAMES)}, not {frame!r}')
            fields[key] = frame
        elif key == 'matrix':
            fields[key] = reader.name(value, 'the rotation matrix\'s name')
        else:
            names = reader.sequence(value, f'the {key} names of attitude {index + 1}')
            size = len(getattr(default, key))
            if len(names) != size:
                reader.fail(value, f'the {key} names of attitude {index + 1} are {size} '
                            'names')
            fields[key] = tuple(reader.name(n, f'a {key} name') for n in names)
    return Attitude(**fields)


def _kept(reader: _Reader, sections, definitions) -> tuple[str, ...]:
    """The names of ``kept``: definitions kept whole through the derivation
    (:class:`~nh_sim.mechanics.attitude.AttitudeDeclaration`)."""
    if 'kept' not in sections:
        return ()
    defined = {name for name, _ in definitions}
    kept = []
    for node in reader.sequence(sections['kept'][1], 'kept'):
        name = reader.name(node, 'a kept definition')
        if name not in defined:
            reader.fail(node, f'kept: {name!r} is not a definition of this file')
        kept.append(name)
    return tuple(kept)


def _fused(reader: _Reader, sections) -> tuple[str, ...]:
    """The integrators of ``fused`` whose steps are generated fused (default RK4 and
    dopri5: :class:`~nh_sim.mechanics.attitude.AttitudeDeclaration`), each named once."""
    if 'fused' not in sections:
        return AttitudeDeclaration.fused
    fused = []
    for node in reader.sequence(sections['fused'][1], 'fused'):
        method = reader.name(node, 'an integrator')
        if method not in FUSED or method in fused:
            reader.fail(node, f'fused: {method!r} is not one of {list(FUSED)} named once')
        fused.append(method)
    return tuple(fused)


def _uses_time(texts) -> bool:
    return any(expressions.TIME in identifiers(text) for text in texts)


def load(path, reserved_parameters=()) -> SystemFile:
    """Read and check the structure of the system file ``path`` (no sympy).

    ``reserved_parameters``: run-time names a parameter may not take (the simulator's
    own parameters)."""
    path = str(path)
    try:
        text = Path(path).read_text()
    except OSError as error:
        raise SystemFileError(f'{path}: cannot read the system file ({error.strerror})') \
            from None
    try:
        root = yaml.compose(text)
    except yaml.YAMLError as error:
        mark = getattr(error, 'problem_mark', None) or getattr(error, 'context_mark', None)
        line = mark.line + 1 if mark is not None else 1
        reason = getattr(error, 'problem', None) or str(error)
        raise SystemFileError.at(path, line, f'not valid YAML: {reason}') from None
    except RecursionError:  # the composer recurses once per level of nesting
        raise SystemFileError.at(path, 1, 'the YAML is nested too deeply to be a system '
                                 'file') from None
    reader = _Reader(path)
    if root is None:
        raise SystemFileError.at(path, 1, 'the file is empty')
    sections = {}
    for key, key_node, value in reader.mapping(root, 'the system file'):
        if key not in KEYS:
            reader.fail(key_node, f'unknown key {key!r} (known: {", ".join(KEYS)})')
        sections[key] = (key_node, value)
        reader.lines[key, None] = key_node.start_mark.line + 1
    bodies = 'bodies' in sections
    for key in yaml_bodies.KEYS:
        if key in sections and not bodies:
            reader.fail(sections[key][0], f'the section {key} needs the section bodies')
    for key in REQUIRED if not bodies else ('coordinates', 'speeds'):
        if key not in sections:
            raise SystemFileError.at(path, 1, f'the system file needs {key!r}')

    def items(key, what):
        return reader.mapping(sections[key][1], what) if key in sections else []

    def expression(key, default='0'):
        if key not in sections:
            return default
        return reader.expression(sections[key][1], f'{key}', key, None)

    name = reader.name(sections['name'][1], 'the name') if 'name' in sections \
        else re.sub(r'\W', '_', Path(path).stem)
    title = reader.scalar(sections['title'][1], 'the title') if 'title' in sections \
        else f'{name}, declared in {Path(path).name}'
    if '\\' in title or '"""' in title:  # it opens the generated module's docstring
        reader.fail(sections['title'][1], 'the title may not hold a backslash or """')
    coordinates = []
    for node in reader.sequence(sections['coordinates'][1], 'coordinates'):
        coordinates.append(reader.name(node, 'a coordinate'))
        reader.lines['coordinates', coordinates[-1]] = node.start_mark.line + 1
    if not coordinates and 'attitudes' not in sections:
        reader.fail(sections['coordinates'][1], 'at least one coordinate (or an attitude) is '
                    'needed')
    parameters = []
    for key, key_node, value in items('parameters', 'parameters'):
        reader.name(key_node, 'a parameter')
        if key in reserved_parameters:
            reader.fail(key_node, f'the parameter name {key!r} is the simulator\'s own')
        parameters.append(_parameter(reader, key, value))
        reader.lines['parameters', key] = key_node.start_mark.line + 1

    def named_expressions(key, what):
        result = []
        for entry, key_node, value in items(key, key):
            reader.name(key_node, what)
            result.append((entry, reader.expression(value, f'{what} {entry}', key, entry)))
            reader.lines[key, entry] = key_node.start_mark.line + 1
        return tuple(result)

    constraints = []
    if 'constraints' in sections:
        for i, node in enumerate(reader.sequence(sections['constraints'][1], 'constraints')):
            constraints.append(reader.expression(node, 'a constraint', 'constraints', i))
    speeds = named_expressions('speeds', 'a speed')
    inputs = named_expressions('inputs', 'an input')
    definitions = named_expressions('definitions', 'a definition')
    fields = dict(
        name=name, title=title, coordinates=tuple(coordinates), parameters=tuple(parameters),
        kinetic=expression('kinetic'), speeds=speeds, potential=expression('potential'),
        constraints=tuple(constraints), inputs=inputs,
        dissipation=expression('dissipation'), definitions=definitions)
    attitudes = tuple(_attitude(reader, node, i) for i, node in enumerate(
        reader.sequence(sections['attitudes'][1], 'attitudes'))) if 'attitudes' in sections \
        else ()
    timed = _uses_time([fields['kinetic'], fields['potential'], fields['dissipation'],
                        *constraints, *(t for _, t in (*speeds, *inputs, *definitions))])
    if bodies:  # rigid bodies (nh_sim.mechanics.derive_bodies)
        declaration = yaml_bodies.declaration(
            reader, sections, name, title, coordinates, parameters, speeds, inputs, definitions)
    elif attitudes or timed:  # Hamel's equations (nh_sim.mechanics.derive_attitude)
        for key in ('kinematic', 'prescribed'):
            if key in sections:
                reader.fail(sections[key][0], f'the section {key} is not available with '
                            'attitudes or the time t in the mechanics')
        declaration = AttitudeDeclaration(**fields, attitudes=attitudes, timed=timed,
                                          kept=_kept(reader, sections, definitions),
                                          fused=_fused(reader, sections))
    else:
        if 'kept' in sections:
            reader.fail(sections['kept'][0], 'the section kept needs attitudes or the time '
                        't in the mechanics (Hamel\'s equations keep definitions whole)')
        if 'fused' in sections:
            reader.fail(sections['fused'][0], 'the section fused needs attitudes or the time '
                        't in the mechanics (the others always have fused RK4 and dopri5 steps)')
        declaration = Declaration(**fields, prescribed=_prescribed(
            path, reader, named_expressions, coordinates, speeds, inputs))

    def coordinate_map(key, what, allowed=None, signed=False):
        result = []
        for entry, key_node, value in items(key, key):
            if allowed is not None and entry not in allowed:
                reader.fail(key_node, f'unknown {what} {entry!r} (known: {list(allowed)})')
            if allowed is None:
                reader.name(key_node, what)
            coordinate = reader.scalar(value, f'the coordinate of {what} {entry}')
            sign = -1 if signed and coordinate.startswith('-') else 1
            coordinate = coordinate[1:] if sign < 0 else coordinate
            if coordinate not in coordinates:
                reader.fail(value, f'{what} {entry}: {coordinate!r} is not a coordinate '
                            f'{coordinates}' + (', or one negated (-name)' if signed else ''))
            result.append((entry, coordinate) + ((sign,) if signed else ()))
        return tuple(result)

    pose = coordinate_map('odometry', 'pose field', ('x', 'y') if attitudes else POSE_FIELDS,
                          signed=True)
    joints = coordinate_map('joints', 'joint')
    kinematic = named_expressions('kinematic', 'a kinematic speed')
    speed_names = [s for s, _ in speeds]
    for entry, _ in kinematic:
        if entry not in speed_names:
            raise SystemFileError.at(path, reader.lines['kinematic', entry],
                                     f'{entry!r} is not a speed of the chart {speed_names}')
    if kinematic and len(kinematic) != len(speeds):
        missing = [s for s in speed_names if s not in dict(kinematic)]
        raise SystemFileError.at(path, reader.lines['kinematic', None],
                                 f'the kinematic mode must set every speed; missing {missing}')
    if 'modes' in sections:
        modes = []
        for node in reader.sequence(sections['modes'][1], 'modes'):
            mode = reader.scalar(node, 'a mode')
            if mode not in MODES or mode in modes:
                reader.fail(node, f'{mode!r} is not one of {list(MODES)} (once each)')
            if mode == 'kinematic' and not kinematic:
                reader.fail(node, 'the kinematic mode needs the section kinematic')
            if mode == 'prescribed' and not getattr(declaration, 'prescribed', ()):
                reader.fail(node, 'the prescribed mode needs the section prescribed')
            modes.append(mode)
        if not modes:
            reader.fail(sections['modes'][1], 'at least one mode is needed')
    else:
        modes = ['dynamic', 'kinematic'] if kinematic else ['dynamic']
        modes += ['prescribed'] if getattr(declaration, 'prescribed', ()) else []
    system = SystemFile(path, text, declaration, pose, joints, kinematic, tuple(modes),
                        dict(reader.lines))
    _check_names(system)
    velocities = len(declaration.velocities)
    kind, one = ('velocities', 'velocity') if attitudes else ('coordinates', 'coordinate')
    counted = ''
    if bodies:  # two no-slip rows per wheel and the holonomic constraints
        constraints = [None] * (2 * len(declaration.wheels) + len(declaration.dependent))
        counted = ' (two per wheel, one per dependent coordinate)'
    if len(constraints) + len(speeds) != velocities:
        raise system.error('speeds', None,
                           f'{len(constraints)} constraints{counted} and {len(speeds)} speeds for '
                           f'{velocities} {kind}: a chart needs one speed per '
                           f'{one} that the constraints leave free')
    return system


def _prescribed(path, reader: _Reader, named_expressions, coordinates, speeds, inputs):
    """The section ``prescribed`` (coordinate: its function of t), checked for its
    structure: coordinates whose velocities are speeds, one input each
    (:func:`nh_sim.mechanics.prescribed.problem`). The expressions are read by
    :func:`check`."""
    from nh_sim.mechanics import prescribed

    gait = named_expressions('prescribed', 'a prescribed coordinate')
    reason = prescribed.problem(coordinates, speeds, inputs, gait) if gait else None
    if reason is not None:
        raise SystemFileError.at(path, reader.lines['prescribed', reason[0]], reason[1])
    return gait


def _check_gait(system: SystemFile) -> None:
    """The gait's expressions: functions of t and the parameters (sympy)."""
    from nh_sim.mechanics import prescribed

    d = system.declaration
    for coordinate, text in d.prescribed:
        try:
            prescribed.gait_expression(d, coordinate, text)
        except Exception as error:  # noqa: BLE001 -- whatever reading the text raises
            reason = str(error).split(': ', 1)[-1] if isinstance(error, ValueError) \
                else _reason(error)
            raise system.error('prescribed', coordinate, reason) from None


def _check_names(system: SystemFile) -> None:
    """Every name stands for one thing; a speed named like a velocity is that velocity."""
    d = system.declaration
    seen = {}

    def claim(name, section, key):
        if name in seen:
            raise system.error(section, key, f'{name!r} is already {seen[name]}')
        seen[name] = f'a name in {section} (line {system.line(section, key)})'

    for c in d.coordinates:
        claim(c, 'coordinates', c)
    for c, v in zip(d.coordinates, d.velocities):
        claim(v, 'coordinates', c)
    for a in getattr(d, 'attitudes', ()):
        for name in (*a.quaternion, *a.entries, *a.body, *a.spatial):
            claim(name, 'attitudes', None)
    for p in d.parameters:
        claim(p.symbol, 'parameters', p.name)
    for name, text in d.speeds:
        if name in d.velocities:
            if text != name:
                raise system.error('speeds', name, f'the speed {name!r} is named like the '
                                   f'velocity {name!r}, so it must be declared as {name}')
        else:
            claim(name, 'speeds', name)
    for name, _ in d.inputs:
        claim(f'u_{name}', 'inputs', name)
    for name, _ in d.definitions:
        claim(name, 'definitions', name)
    for motion in getattr(d, 'steady', ()):  # steady motions may share their speed's name
        if not seen.get(motion.speed, '').startswith('a name in steady'):
            claim(motion.speed, 'steady', motion.name)
    for p in d.parameters:  # the generated factories take the run-time names as arguments
        if p.name != p.symbol and p.name in seen:
            raise system.error('parameters', p.name, f'the parameter name {p.name!r} is '
                               f'already {seen[p.name]}')
    for symbol in TWIST_SYMBOLS:
        if symbol in seen:
            raise SystemFileError(f'{system.path}: {symbol!r} ({seen[symbol]}) is reserved '
                                  'for the cmd_vel field it names')
    joint_names = [j for j, _ in system.joints]
    if len(set(joint_names)) != len(joint_names):
        raise system.error('joints', None, 'joint names must be unique')


# --- checking and deriving (sympy) -------------------------------------------------

def _sympy():
    try:
        import sympy
    except ImportError:
        return None
    return sympy


def check(system: SystemFile) -> None:
    """Every expression read with sympy against the declared names, and the mechanics
    checked at random points: T quadratic and positive on the constraints, V free of
    the velocities, constraints, speeds and input velocities linear in the velocities
    (no velocity-free term), the chart [A; S] regular, the kinematic speeds free of the
    velocities. Raises :class:`SystemFileError` naming the line."""
    import numpy as np
    import sympy as sp

    from nh_sim.mechanics.derive import parser

    d = system.declaration
    names = [*(('coordinates', c, c) for c in d.coordinates),
             *(('parameters', p.name, n) for p in d.parameters for n in (p.name, p.symbol)),
             *(('speeds', s, s) for s, _ in d.speeds),
             *(('inputs', i, f'u_{i}') for i in d.input_names),
             *(('definitions', n, n) for n, _ in d.definitions)]
    for section, key, name in names:  # (where, its key in the file, the name in the code)
        if expressions.reserved(name) or name in TWIST_SYMBOLS:
            raise system.error(section, key, f'the name {name!r} is reserved (names beginning '
                               'with _, the words of the expressions, the cmd_vel fields); '
                               'choose another')
    if isinstance(d, AttitudeDeclaration):
        _check_hamel(system)
        return
    if isinstance(d, BodiesDeclaration):
        yaml_bodies.check(system)
        return

    definitions = dict(d.definitions)
    try:
        parse, symbols = parser(d)
    except Exception as error:  # noqa: BLE001 -- whatever reading the text raises: one line
        failing = next((n for n in definitions if f'definition {n}:' in str(error)), None)
        raise system.error('definitions', failing, _reason(error)) from None
    kinematic_parse, _ = parser(d, extra=tuple(TWIST_SYMBOLS))

    q_dot = [symbols[v] for v in d.velocities]
    speed_symbols = [symbols[s] for s, _ in d.speeds]
    # the mechanics is written in (q, q'): the chart's own speeds and the inputs u_i are
    # symbols of the derivation, not of the text
    foreign = {symbols[s] for s, _ in d.speeds if s not in d.velocities} | {
        symbols[f'u_{name}'] for name in d.input_names}
    rng = np.random.default_rng(0)

    def read(text, section, key, what, reading=parse, refused=foreign,
             names='the coordinates, the velocities and the parameters'):
        try:
            expression = reading(text, what)
        except Exception as error:  # noqa: BLE001 -- as above
            raise system.error(section, key, _reason(error)) from None
        used = sorted(str(s) for s in expression.free_symbols & set(refused))
        if used:
            raise system.error(section, key, f'{what} uses {used}: write it in {names}')
        return expression

    def point(expressions):
        values = set().union(*(sp.sympify(e).free_symbols for e in expressions))
        return {s: sp.Float(rng.uniform(0.3, 1.3) * rng.choice((-1, 1))) for s in values}

    def value_at(expressions, at):
        """The values at ``at`` (complex), or None where one is not a finite number."""
        try:
            values = np.array([complex(sp.sympify(e).xreplace(at).evalf()) for e in expressions])
        except (TypeError, ValueError, ArithmeticError):
            return None
        return values if np.all(np.isfinite(values)) else None

    def vanishes(expression) -> bool:
        """Zero at three random points (where it is defined)."""
        expression = sp.sympify(expression)
        if expression == 0:
            return True
        for _ in range(3):
            value = value_at([expression], point([expression]))
            if value is not None and abs(value[0]) > 1e-9:
                return False
        return True

    kinetic = read(d.kinetic, 'kinetic', None, 'the kinetic energy')
    mass = sp.hessian(kinetic, q_dot)
    if not vanishes(kinetic - (sp.Matrix(q_dot).T * mass * sp.Matrix(q_dot))[0] / 2) \
            or any(entry.has(*q_dot) for entry in mass):
        raise system.error('kinetic', None, 'the kinetic energy is not quadratic in the '
                           f'velocities {list(d.velocities)}')
    potential = read(d.potential, 'potential', None, 'the potential energy')
    if potential.has(*q_dot):
        raise system.error('potential', None, 'the potential energy depends on the velocities')
    rayleigh = read(d.dissipation, 'dissipation', None, 'the dissipation function')
    defaults = {symbols[p.symbol]: sp.Float(p.default) for p in d.parameters}
    if rayleigh != 0:
        _check_dissipation(system, rayleigh, q_dot, [symbols[c] for c in d.coordinates],
                           defaults, rng)

    def linear_rows(entries, section, what):
        rows = []
        for key, text in entries:
            e = read(text, section, key, what)
            row = [sp.diff(e, v) for v in q_dot]
            curved = [f'{a}*{b}' for i, a in enumerate(q_dot) for b in q_dot[i:]
                      if not vanishes(sp.diff(row[q_dot.index(a)], b))]
            if curved:
                raise system.error(section, key, f'{what} is not linear in the velocities '
                                   f'(its second derivative by {curved[0]} is not 0)')
            if not vanishes(e.xreplace({v: 0 for v in q_dot})):
                raise system.error(section, key, f'{what} is not linear in the velocities '
                                   '(it has a term free of the velocities)')
            rows.append(row)
        return rows

    _check_gait(system)
    constraints = linear_rows(list(enumerate(d.constraints)), 'constraints', 'a constraint')
    chart = linear_rows(list(d.speeds), 'speeds', 'a speed')
    linear_rows(list(d.inputs), 'inputs', 'an input\'s velocity')
    for key, text in system.kinematic:
        read(text, 'kinematic', key, f'the kinematic speed {key}', kinematic_parse,
             refused={*foreign, *q_dot, *speed_symbols},
             names=f'the coordinates, the parameters and the cmd_vel fields {list(TWIST_SYMBOLS)}')

    stacked = sp.Matrix(constraints + chart)
    n = len(d.coordinates)
    for _ in range(5):
        at = {**point(list(stacked) + list(mass)), **defaults}
        a, m = value_at(stacked, at), value_at(mass, at)
        if a is None or m is None:
            continue
        a, m = a.reshape(n, n), m.reshape(n, n)
        singular = np.linalg.svd(a, compute_uv=False)
        if singular[-1] > 1e-9 * max(singular[0], 1e-300):
            break
    else:
        raise system.error('speeds', None, 'the chart is singular: the speeds and the '
                           'constraints do not determine the velocities (det [A; S] = 0)')
    k = len(constraints)
    basis = np.linalg.inv(a)[:, k:]
    reduced = basis.conj().T @ m @ basis
    if np.min(np.linalg.eigvalsh((reduced + reduced.conj().T) / 2)) <= 1e-12 * np.max(
            np.abs(reduced)):
        raise system.error('kinetic', None, 'the kinetic energy is not positive on the '
                           'velocities the constraints allow (a speed without inertia)')


def _hamel_parser(d: AttitudeDeclaration):
    """parse(text, what) over the names of a declaration with attitudes or the time (as
    :func:`nh_sim.mechanics.derive_attitude.derive` reads them), and its symbols."""
    from nh_sim.mechanics.derive import parser

    definitions = tuple(x for a in d.attitudes for x in a.definitions())
    return parser(dataclasses.replace(d, definitions=definitions + d.definitions),
                  extra=d.quaternions + tuple(e for a in d.attitudes for e in a.entries)
                  + ((expressions.TIME,) if d.timed else ()))


def _check_hamel(system: SystemFile) -> None:
    """The checks of a file with attitudes or the time t: every expression read against
    the names (its line named), the derivation's refusals (constraints and speeds affine
    resp. linear in the velocities, T of degree ≤ 2, a regular chart) on their section's
    line, and the reduced mass Bᵀ M B positive definite at random states."""
    import numpy as np
    import sympy as sp

    from nh_sim.mechanics import derive_attitude

    d = system.declaration
    try:
        parse, symbols = _hamel_parser(d)
    except Exception as error:  # noqa: BLE001 -- whatever reading the text raises: one line
        failing = next((n for n, _ in d.definitions if f'definition {n}:' in str(error)), None)
        raise system.error('definitions', failing, _reason(error)) from None
    foreign = {symbols[s] for s, _ in d.speeds if s not in d.velocities} | {
        symbols[f'u_{name}'] for name in d.input_names}
    texts = [('kinetic', None, 'the kinetic energy', d.kinetic),
             ('potential', None, 'the potential energy', d.potential),
             ('dissipation', None, 'the dissipation function', d.dissipation),
             *(('constraints', i, 'a constraint', t) for i, t in enumerate(d.constraints)),
             *(('speeds', n, f'the speed {n}', t) for n, t in d.speeds),
             *(('inputs', n, f'the input {n}', t) for n, t in d.inputs)]
    for section, key, what, text in texts:
        try:
            expression = parse(text, what)
        except Exception as error:  # noqa: BLE001 -- as above
            raise system.error(section, key, _reason(error)) from None
        used = sorted(str(s) for s in expression.free_symbols & foreign)
        if used:
            raise system.error(section, key, f'{what} uses {used}: write it in the '
                               'coordinates, the velocities and the parameters')
    sections = (('a kept definition', 'kept'), ('a constraint', 'constraints'),
                ('a speed', 'speeds'), ('kinetic', 'kinetic'),
                ('potential', 'potential'), ('input', 'inputs'), ('order', 'speeds'))
    try:
        eq = derive_attitude.derive(d)
    except ValueError as error:
        text = str(error).split(': ', 1)[-1]
        section = next((s for words, s in sections if words in text), 'speeds')
        if 'det' in text or 'invertible' in text:
            text = ('the chart is singular: the speeds and the constraints do not determine '
                    'the velocities')
        raise system.error(section, None, text) from None
    rng = np.random.default_rng(0)
    defaults = {symbols[p.symbol]: p.default for p in d.parameters}
    for _ in range(5):
        state = rng.uniform(-1.0, 1.0, len(eq.state))
        for part in d.quaternion_slices():
            state[part] /= np.linalg.norm(state[part])
        at = {**{s: sp.Float(v) for s, v in zip(eq.state, state)}, **{
            s: sp.Float(v) for s, v in defaults.items()}}
        try:
            matrix = np.array(eq.reduced_mass.xreplace(at).evalf(), dtype=float)
        except (TypeError, ArithmeticError, ValueError):
            continue
        if np.all(np.isfinite(matrix)) and np.linalg.eigvalsh(matrix)[0] <= 1e-12 * np.max(
                np.abs(matrix)):
            raise system.error('kinetic', None, 'the kinetic energy is not positive on the '
                               'velocities the constraints allow (a speed without inertia)')


def _check_dissipation(system, rayleigh, q_dot, q, defaults, rng) -> None:
    """The Rayleigh function takes energy, never gives it: at random states (the
    parameters at their defaults) its Hessian in the velocities is positive
    semi-definite and its power q'·∂𝓡/∂q' is not negative; else refused at a point
    where it fails."""
    import numpy as np
    import sympy as sp

    hessian = sp.hessian(rayleigh, q_dot)
    power = sum(sp.diff(rayleigh, v) * v for v in q_dot)
    for _ in range(8):
        at = {**{s: sp.Float(rng.uniform(-2.0, 2.0)) for s in (*q, *q_dot)}, **defaults}
        try:
            matrix = np.array(hessian.xreplace(at).evalf(), dtype=float)
            taken = float(power.xreplace(at).evalf())
        except (TypeError, ValueError, ArithmeticError):
            continue
        if not np.all(np.isfinite(matrix)):
            continue
        lowest = np.linalg.eigvalsh((matrix + matrix.T) / 2)[0]
        scale = max(1.0, float(np.max(np.abs(matrix))))
        if lowest < -1e-9 * scale or taken < -1e-9 * scale:
            shown = ', '.join(f'{s} = {float(v):.3g}' for s, v in at.items() if s not in defaults)
            raise system.error('dissipation', None, 'the dissipation function is not '
                               'positive semi-definite in the velocities: at '
                               f'{shown} its Hessian has the eigenvalue {lowest:.3g} and its '
                               f'power q\'·∂R/∂q\' is {taken:.3g} (it would pump energy in)')


def _reason(error) -> str:
    text = ' '.join(str(error).split())
    if isinstance(error, expressions.ExpressionError):
        return text
    return f'cannot read the expression ({type(error).__name__}: {text})'


def source(system: SystemFile, origin: str) -> str:
    """The generated module: :func:`nh_sim.mechanics.generate.generate` plus ``outputs``
    (pose, body twist, joint positions and velocities) and ``kinematic_speeds``; with
    bodies, :func:`nh_sim.mechanics.generate_bodies.generate_file`."""
    import sympy as sp

    from nh_sim.mechanics.derive import parser, simplified
    from nh_sim.mechanics.generate import generate

    d = system.declaration
    if isinstance(d, BodiesDeclaration):
        from nh_sim.mechanics.generate_bodies import generate_file
        return generate_file(d, origin)

    def extra(module):
        eq = module.eq
        if isinstance(d, AttitudeDeclaration):
            _hamel_closures(system, module)
            if d.attitudes:
                return
        tidy = lambda e: simplified(e, eq.speeds)  # noqa: E731
        at = {c: (q, rate) for c, q, rate in zip(d.coordinates, eq.q, eq.velocity)}
        x, y, yaw = system.pose_of(at)
        c, s = sp.cos(yaw[0]), sp.sin(yaw[0])
        twist = [x[1] * c + y[1] * s, -x[1] * s + y[1] * c, yaw[1]]  # body frame
        joints = [at[coordinate] for _, coordinate in system.joints]
        outputs = [x[0], y[0], yaw[0], *twist, *(j[0] for j in joints), *(j[1] for j in joints)]
        module.closure('outputs', '(x, y, yaw, forward, lateral and yaw rate of the body, the '
                       'joint positions, the joint velocities) of the state.',
                       [('state', eq.state)], [tidy(e) for e in outputs],
                       lambda o: '(' + ', '.join(o) + ',)')
        if system.kinematic:
            parse, _ = parser(d, extra=tuple(TWIST_SYMBOLS))
            fields = [sp.Symbol(symbol, real=True) for symbol, field in TWIST_SYMBOLS.items()
                      if field in system.twist_fields]
            given = dict(system.kinematic)
            speeds = [parse(given[name], name) for name, _ in d.speeds]
            module.closure('kinematic_speeds', 'The speeds that realise the cmd_vel fields '
                           f'{list(system.twist_fields)}.', [('state', eq.state),
                                                            ('twist', fields)],
                           speeds, lambda o: '[' + ', '.join(o) + ']')
        if not isinstance(d, AttitudeDeclaration):
            _health_closures(system, module)

    return generate(d, extra=extra, origin=origin)


def _hamel_closures(system: SystemFile, module) -> None:
    """What a model of a file with attitudes or the time reads besides the equations
    (:class:`nh_sim.models.system_file.HamelFileModel`): ``energy_terms`` (T, E − T, the
    power Σ u_i w_i + F_c·v₀ − ∂L/∂t of the inputs, the constraints and the time) and,
    with attitudes, ``outputs``: the pose (x, y of the odometry map, the first attitude's
    quaternion), the body twist (Rᵀ ṙ, Ω) and the joints."""
    import sympy as sp

    eq, d = module.eq, system.declaration
    x, u = ('state', eq.state), ('inputs', eq.inputs)
    module.closure('energy_terms', '(T, E − T, the power of the inputs, the constraints and '
                   'the time) on the chart.', [x, u],
                   [eq.kinetic_energy, eq.energy - eq.kinetic_energy,
                    eq.input_power + eq.constraint_power], lambda o: '(' + ', '.join(o) + ')')
    if not d.attitudes:
        return
    attitude = d.attitudes[0]
    quaternion = eq.q[len(d.coordinates):len(d.coordinates) + 4]
    matrix = sp.Matrix(3, 3, attitude.matrix_of(quaternion))
    on_quaternion = {sp.Symbol(e, real=True): value for a, start in zip(
        d.attitudes, range(len(d.coordinates), len(eq.q), 4)) for e, value in zip(
        a.entries, a.matrix_of(eq.q[start:start + 4]))}
    velocity = dict(zip(eq.velocities, (e.xreplace(on_quaternion) for e in eq.on_chart)))
    at = {c: (q, rate) for c, q, rate in zip(d.coordinates, eq.q, eq.velocity)}
    position = system.pose_of(at, ('x', 'y'))
    angular = sp.Matrix([velocity[sp.Symbol(n, real=True)] for n in attitude.velocities])
    if attitude.frame == 'spatial':
        angular = matrix.T * angular
    linear = matrix.T * sp.Matrix([position[0][1], position[1][1], 0])
    joints = [at[coordinate] for _, coordinate in system.joints]
    outputs = [position[0][0], position[1][0], *quaternion, *linear, *angular,
               *(j[0] for j in joints), *(j[1] for j in joints)]
    module.closure('outputs', '(x, y, the first attitude\'s quaternion, the body twist '
                   'Rᵀ ṙ and Ω, the joint positions, the joint velocities) of the state.',
                   [x], outputs, lambda o: '(' + ', '.join(o) + ',)')


def _health_closures(system: SystemFile, module) -> None:
    """What the model checks the states with (:mod:`nh_sim.models.system_file`): the
    chart matrix [A; S] and the reduced mass matrix at q, (T, V, the inputs' power
    Σ u_i w_i) on the chart, and the divisors of the file's expressions at (q, q')
    with ``DIVISORS``: (line, what, divisor) of each, to name a division by zero."""
    import sympy as sp

    from nh_sim.mechanics.derive import parser

    eq, d = module.eq, system.declaration
    coordinates = ('coordinates', eq.q)
    module._matrix_closure('chart_matrix', '[A(q); S(q)]: the constraints and the speeds.',
                           [coordinates], [eq.constraint.col_join(eq.chart)])
    module._matrix_closure('reduced_mass', 'Mr(q) = Bᵀ M B.', [coordinates],
                           [eq.reduced_mass])
    kinetic = (eq.velocity.T * eq.mass * eq.velocity)[0] / 2
    power = (eq.input_forces.T * eq.velocity)[0] if eq.inputs else sp.Integer(0)
    module.closure('energy_terms', '(T, V, Σ u_i w_i) on the chart.',
                   [('state', eq.state), ('inputs', eq.inputs)],
                   [kinetic, eq.energy - kinetic, power], lambda o: '(' + ', '.join(o) + ')')
    parse, _ = parser(d, extra=tuple(TWIST_SYMBOLS))
    texts = [('kinetic', None, 'the kinetic energy', d.kinetic),
             ('potential', None, 'the potential energy', d.potential),
             ('dissipation', None, 'the dissipation function', d.dissipation),
             *(('constraints', i, f'constraint {i + 1}', t) for i, t in enumerate(d.constraints)),
             *(('speeds', n, f'the speed {n}', t) for n, t in d.speeds),
             *(('inputs', n, f'the input {n}', t) for n, t in d.inputs),
             *(('definitions', n, f'the definition {n}', t) for n, t in d.definitions)]
    divisors = []
    for section, key, what, text in texts:
        for divisor in _divisors(parse(text, what)):
            if divisor.free_symbols <= set(eq.q) | set(eq.q_dot) and not divisor.is_Number:
                divisors.append((system.line(section, key), what, divisor))
    divisors = list({(line, str(e)): (line, what, e) for line, what, e in divisors}.values())
    module.closure('divisors', 'The divisors of the expressions of the file at (q, q\').',
                   [coordinates, ('velocities', eq.q_dot)], [e for *_, e in divisors] or [0],
                   lambda o: '(' + ', '.join(o) + ',)')
    module.chunks.append('DIVISORS = ' + repr(tuple((line, what, str(e))
                                                    for line, what, e in divisors)))


def _divisors(expression) -> list:
    """What the expression or its derivatives divide by: the bases of negative or
    fractional powers, the arguments of log, 1 − x² of asin/acos, x² + y² of atan2,
    cos of tan."""
    import sympy as sp

    found = []
    for node in sp.preorder_traversal(expression):
        if node.is_Pow and node.exp.is_Number and (node.exp < 0 or not node.exp.is_Integer):
            found.append(node.base)
        elif isinstance(node, sp.log):
            found.append(node.args[0])
        elif isinstance(node, (sp.asin, sp.acos)):
            found.append(1 - node.args[0]**2)
        elif isinstance(node, sp.atan2):
            found.append(node.args[0]**2 + node.args[1]**2)
        elif isinstance(node, sp.tan):
            found.append(sp.cos(node.args[0]))
    return found


# --- the cache ----------------------------------------------------------------------

def cache_directory() -> Path:
    """$XDG_CACHE_HOME/nh_sim, else ~/.cache/nh_sim."""
    base = os.environ.get('XDG_CACHE_HOME') or os.path.join(os.path.expanduser('~'), '.cache')
    return Path(base) / 'nh_sim'


def cache_key(system: SystemFile) -> str:
    """sha256 of the file's content, the nh_sim version and the generator's own source
    (a changed derivation is a new key)."""
    from importlib import metadata
    try:
        version = metadata.version('nh_sim')
    except metadata.PackageNotFoundError:
        version = 'unknown'
    digest = hashlib.sha256(system.text.encode())
    digest.update(version.encode())
    here = Path(__file__).resolve().parent
    for name in ('attitude.py', 'bodies.py', 'declaration.py', 'derive.py',
                 'derive_attitude.py', 'derive_bodies.py', 'expressions.py', 'generate.py',
                 'generate_attitude.py', 'generate_bodies.py', 'prescribed.py',
                 'yaml_bodies.py', 'yaml_system.py'):
        digest.update((here / name).read_bytes())
    return digest.hexdigest()


def compiled(system: SystemFile, directory: Path | None = None, log=None):
    """The generated module of ``system``: imported from the cache, or checked, derived,
    generated and written there first. Its attribute ``derived`` says which.

    A cache entry is imported only when it can only have been written by this user
    through this function (:class:`_PrivateCache`): anything else is derived again,
    with a warning on ``log`` (a logger: ``info``/``warning``; default: this module's)."""
    log = log or LOG
    directory = Path(directory) if directory is not None else cache_directory()
    key = cache_key(system)
    name = f'{system.declaration.name}_{key[:20]}'
    cache = _PrivateCache.opened(directory, log)
    try:
        if cache is not None:
            text, problem = cache.read(name, key)
            if text is not None:
                return _imported(text, cache.path / f'{name}.py', key, derived=False)
            if problem is not None:
                log.warning(f'{system.path}: the cached module {cache.path / name}.py is '
                            f'not used ({problem}); deriving again')
        if _sympy() is None:
            raise SystemFileError(f'{system.path}: deriving its equations needs sympy, which '
                                  'is not installed: pip install "nh_sim[declared]"')
        check(system)  # a malformed file: one line, nothing logged before it
        d = system.declaration
        held = f'{len(d.wheels)} wheels' if isinstance(d, BodiesDeclaration) else \
            f'{len(d.constraints)} constraints'
        log.info(f'{system.path}: deriving {d.name} ({len(d.coordinates)} coordinates '
                 f'{list(d.coordinates)}, {held}) ...')
        started = time.monotonic()
        shown = system.path.replace('\\', '/').replace('"""', "'''")  # inside a docstring
        origin = (f'Generated by declared_sim from {shown}\n(sha256 of the file, '
                  f'nh_sim and its generator: {key}).\nA cache: derived again when any of '
                  'them changes.')
        text = source(system, origin)
        if cache is None:
            cache = _PrivateCache.temporary(log)
        path = cache.write(name, key, text)
        log.info(f'{system.path}: derived {d.name} in {time.monotonic() - started:.1f} s; '
                 f'cached in {path}')
        return _imported(text, path, key, derived=True)
    finally:
        if cache is not None:
            cache.close()


class _PrivateCache:
    """A cache directory only this user can write, read and written through file
    descriptors (no symbolic link followed, no path looked up twice).

    The proof that an entry is the module this function generated: the directory is
    owned by this user and private (0700; made so if it is this user's), so no other
    user can create, replace or rename anything in it; the module and its record are
    regular files owned by this user and writable by nobody else (0600); the record
    holds the full cache key and the sha256 of the module's text, written after the
    module, and the text imported is the very bytes whose sha256 was checked. A file
    planted under the right name by anyone else, one made group- or other-writable,
    or one whose text differs from its record (tampered with, truncated, a stray
    copy) is not imported."""

    def __init__(self, path: Path, descriptor: int) -> None:
        self.path, self._fd = path, descriptor

    def close(self) -> None:
        os.close(self._fd)

    @classmethod
    def opened(cls, directory: Path, log) -> '_PrivateCache | None':
        """The cache in ``directory`` (created 0700), or None (with a warning) when it
        is not this user's private directory."""
        try:
            directory.parent.mkdir(parents=True, exist_ok=True)
            try:
                os.mkdir(directory, 0o700)
            except FileExistsError:
                pass
            descriptor = os.open(directory, os.O_RDONLY | os.O_DIRECTORY | os.O_NOFOLLOW)
        except OSError as error:
            log.warning(f'the cache {directory} cannot be used ({error.strerror}); deriving '
                        'into a private temporary directory')
            return None
        status = os.fstat(descriptor)
        if status.st_uid != os.getuid():
            os.close(descriptor)
            log.warning(f'the cache {directory} belongs to another user; deriving into a '
                        'private temporary directory')
            return None
        if stat.S_IMODE(status.st_mode) & 0o077:
            os.fchmod(descriptor, 0o700)
        return cls(directory, descriptor)

    @classmethod
    def temporary(cls, log) -> '_PrivateCache':
        path = Path(tempfile.mkdtemp(prefix='nh_sim_'))  # 0700, this user's
        return cls(path, os.open(path, os.O_RDONLY | os.O_DIRECTORY | os.O_NOFOLLOW))

    def _private_bytes(self, file: str) -> bytes:
        """The content of ``file``, if it is this user's own regular file that nobody
        else can write; OSError otherwise."""
        descriptor = os.open(file, os.O_RDONLY | os.O_NOFOLLOW, dir_fd=self._fd)
        with os.fdopen(descriptor, 'rb') as handle:
            status = os.fstat(handle.fileno())
            if not stat.S_ISREG(status.st_mode):
                raise OSError(0, 'not a regular file')
            if status.st_uid != os.getuid():
                raise OSError(0, 'owned by another user')
            if status.st_mode & 0o022:
                raise OSError(0, 'writable by group or others')
            return handle.read()

    def read(self, name: str, key: str) -> tuple[str | None, str | None]:
        """(the module's text, None) when the entry is proven, else (None, why not;
        None when there is no entry)."""
        try:
            text = self._private_bytes(f'{name}.py')
        except FileNotFoundError:
            return None, None
        except OSError as error:
            return None, f'the module: {error.strerror}'
        try:
            record = self._private_bytes(f'{name}.sha256').decode().split()
        except (OSError, UnicodeDecodeError) as error:
            return None, f'its record: {getattr(error, "strerror", None) or error}'
        if record != [key, hashlib.sha256(text).hexdigest()]:
            return None, 'its text is not the one recorded when it was written'
        return text.decode(), None

    def write(self, name: str, key: str, text: str) -> Path:
        """The module and then its record, each written whole under a temporary name
        (0600) and renamed into place (atomic: two starts at once both see whole files)."""
        data = text.encode()
        for file, content in ((f'{name}.py', data),
                              (f'{name}.sha256', f'{key} {hashlib.sha256(data).hexdigest()}\n'
                               .encode())):
            temporary = f'.{file}.{os.getpid()}.{secrets.token_hex(4)}.tmp'
            try:
                descriptor = os.open(temporary, os.O_WRONLY | os.O_CREAT | os.O_EXCL
                                     | os.O_NOFOLLOW, 0o600, dir_fd=self._fd)
                with os.fdopen(descriptor, 'wb') as handle:
                    handle.write(content)
                os.replace(temporary, file, src_dir_fd=self._fd, dst_dir_fd=self._fd)
            except OSError as error:
                raise SystemFileError(f'cannot write the cache {self.path} '
                                      f'({error.strerror}); set XDG_CACHE_HOME') from None
        return self.path / f'{name}.py'


def _imported(text: str, path: Path, key: str, derived: bool):
    """The module of the generated ``text`` (already proven: see :class:`_PrivateCache`);
    compiled from that text, not read again from ``path`` (which names it in tracebacks)."""
    name = f'nh_sim_declared_{key[:20]}'
    module = types.ModuleType(name)
    module.__file__ = str(path)
    exec(compile(text, str(path), 'exec'), module.__dict__)  # noqa: S102 -- generated code
    sys.modules.setdefault(name, module)
    module.derived = derived
    return module


def resolve(path: str, share_directories=None) -> Path:
    """``path`` as given (absolute or relative to the current directory), else among the
    examples: share/nh_sim/systems of the ament index (colcon), of sys.prefix (pip), then
    systems/ of the source checkout (an editable install). Raises
    :class:`SystemFileError` naming every place searched when it is in none."""
    given = Path(path).expanduser()
    if given.is_absolute() or given.exists():
        return given
    if share_directories is None:
        share_directories = []
        try:
            from ament_index_python.packages import get_package_share_directory
            share_directories.append(Path(get_package_share_directory('nh_sim')) / 'systems')
        except Exception:  # noqa: BLE001 -- not installed with colcon, or no ament index
            pass
        share_directories.append(Path(sys.prefix) / 'share' / 'nh_sim' / 'systems')
        share_directories.append(Path(__file__).resolve().parents[2] / 'systems')
    for directory in share_directories:
        if (Path(directory) / given).exists():
            return Path(directory) / given
    searched = [Path.cwd() / given] + [Path(directory) / given
                                       for directory in share_directories]
    raise SystemFileError(f'{path}: no such system file; searched '
                          + ', '.join(str(place) for place in dict.fromkeys(searched)))
