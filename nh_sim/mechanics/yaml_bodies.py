"""The rigid bodies of a system file: frames, points, bodies, rolling wheels, holonomic
constraints (:class:`~nh_sim.mechanics.bodies.BodiesDeclaration`), read without sympy.

A file with the section ``bodies`` declares its system as the drawing of
:mod:`nh_sim.mechanics.bodies` does, instead of by ``kinetic`` and ``constraints``::

    gravity: [0, 0, g]                    # ground components; the ground plane is normal to it
    frames:                               # in order: a parent before its children
      leaned: {parent: ground, rotations: [[z, yaw], [x, roll]]}
      fork: {parent: leaned, rotations: [[[sin(lam), 0, cos(lam)], steer]]}
    points:                               # base + offset (components along frame's axes)
      centre: {base: origin, offset: [x, y, -r], frame: ground}
    bodies:                               # inertia (xx, yy, zz, xy, yz, zx) about the mass centre
      disk: {frame: leaned, mass_centre: centre, mass: m, inertia: [A, B, A, 0, 0, 0]}
    wheels:                               # knife edges rolling without slip
      - {body: disk, centre: centre, axle: y, radius: r, dependent: pitch}
    holonomic: {z: z - h*cos(roll)}       # further f(q) = 0, each with the coordinate it fixes
    speeds: {roll_rate: roll_dot}         # the state's speeds: coordinates' rates
    steady:                               # steady motions to linearise about (optional)
      rolling: {speed: v, rates: {spin: v/r}, perturbed: [roll]}

Every expression goes through the whitelist of :mod:`nh_sim.mechanics.expressions`
(nothing in a file is run); every name is checked against the file's own frames,
points, bodies and coordinates here, in the file's order, and every refusal is a
:class:`~nh_sim.mechanics.yaml_system.SystemFileError` naming its line. The
expressions themselves are read with sympy by
:func:`nh_sim.mechanics.yaml_system.check` (masses positive and inertias positive
definite at the defaults, frames and points functions of the coordinates, the chart
regular).
"""

from __future__ import annotations

import yaml

from nh_sim.mechanics.bodies import AXES, GROUND, ORIGIN, Body, BodiesDeclaration, Frame, \
    Point, Steady, Wheel

KEYS = ('gravity', 'frames', 'points', 'bodies', 'wheels', 'holonomic', 'steady')
# the sections of an energy declaration, which the bodies replace (or do not offer)
REPLACED = ('kinetic', 'potential', 'dissipation', 'constraints', 'kinematic', 'prescribed',
            'attitudes', 'kept')
FRAME_KEYS = ('parent', 'rotations')
POINT_KEYS = ('base', 'offset', 'frame')
BODY_KEYS = ('frame', 'mass_centre', 'mass', 'inertia', 'inertia_frame')
WHEEL_KEYS = ('body', 'centre', 'axle', 'radius', 'dependent')
STEADY_KEYS = ('speed', 'rates', 'perturbed', 'coordinates')
INERTIA = ('xx', 'yy', 'zz', 'xy', 'yz', 'zx')
MAX_ENTRIES = 64  # frames, points, bodies, wheels: each a bounded share of the derivation
MAX_ROTATIONS = 8  # per frame


def _fields(reader, node, what, known, required):
    fields = {}
    for key, key_node, value in reader.mapping(node, what):
        if key not in known:
            reader.fail(key_node, f'unknown field {key!r} of {what} (known: {list(known)})')
        fields[key] = value
    for key in required:
        if key not in fields:
            reader.fail(node, f'{what} needs {key!r}')
    return fields


def _entries(reader, sections, key):
    """[(name, key node, value node)] of a mapping section, bounded, names usable."""
    if key not in sections:
        return []
    items = reader.mapping(sections[key][1], key)
    if len(items) > MAX_ENTRIES:
        reader.fail(sections[key][1], f'{key}: at most {MAX_ENTRIES} entries')
    for name, key_node, _ in items:
        reader.name(key_node, f'a name in {key}')
        if name in (GROUND, ORIGIN):
            reader.fail(key_node, f'{key}: {name!r} is the ground\'s own name')
        reader.lines[key, name] = key_node.start_mark.line + 1
    return items


def _vector(reader, node, what, section, key):
    components = reader.sequence(node, what)
    if len(components) != 3:
        reader.fail(node, f'{what} needs three components [x, y, z]')
    return tuple(reader.expression(c, what, section, key) for c in components)


def _known(reader, node, what, name, known, kind):
    if name not in known:
        reader.fail(node, f'{what}: {name!r} is not a {kind} declared before it '
                    f'(known: {list(known)})')


def declaration(reader, sections, name, title, coordinates, parameters, speeds, inputs,
                definitions) -> BodiesDeclaration:
    """The :class:`BodiesDeclaration` of a file with ``bodies`` (the other fields read
    by :func:`nh_sim.mechanics.yaml_system.load`)."""
    for key in REPLACED:
        if key in sections:
            reader.fail(sections[key][0], f'the section {key} is not available with bodies '
                        '(the energies and the rolling constraints follow from the bodies)')
    frames, points, bodies, wheels = [], [], [], []
    frame_names, point_names = [GROUND], [ORIGIN]
    for entry, _, node in _entries(reader, sections, 'frames'):
        what = f'frame {entry}'
        fields = _fields(reader, node, what, FRAME_KEYS, FRAME_KEYS)
        parent = reader.scalar(fields['parent'], f'the parent of {what}')
        _known(reader, fields['parent'], what, parent, frame_names, 'frame')
        rotations = reader.sequence(fields['rotations'], f'the rotations of {what}')
        if not 1 <= len(rotations) <= MAX_ROTATIONS:
            reader.fail(fields['rotations'], f'{what}: 1 to {MAX_ROTATIONS} rotations')
        turns = []
        for rotation in rotations:
            pair = reader.sequence(rotation, f'a rotation of {what} ([axis, angle])')
            if len(pair) != 2:
                reader.fail(rotation, f'a rotation of {what} is [axis, angle]')
            axis_node, angle_node = pair
            if isinstance(axis_node, yaml.SequenceNode):
                axis = _vector(reader, axis_node, f'an axis of {what}', 'frames', entry)
            else:
                axis = reader.scalar(axis_node, f'an axis of {what}')
                if axis not in AXES:
                    reader.fail(axis_node, f'an axis of {what} is one of {list(AXES)} or '
                                'three components [x, y, z], not ' + repr(axis))
            turns.append((axis, reader.expression(angle_node, f'an angle of {what}', 'frames',
                                                  entry)))
        frames.append(Frame(entry, parent, tuple(turns)))
        frame_names.append(entry)
    for entry, _, node in _entries(reader, sections, 'points'):
        what = f'point {entry}'
        fields = _fields(reader, node, what, POINT_KEYS, POINT_KEYS)
        base = reader.scalar(fields['base'], f'the base of {what}')
        _known(reader, fields['base'], what, base, point_names, 'point')
        frame = reader.scalar(fields['frame'], f'the frame of {what}')
        _known(reader, fields['frame'], what, frame, frame_names, 'frame')
        points.append(Point(entry, base, _vector(reader, fields['offset'], f'the offset of '
                                                 f'{what}', 'points', entry), frame))
        point_names.append(entry)
    if not reader.mapping(sections['bodies'][1], 'bodies'):
        reader.fail(sections['bodies'][1], 'bodies: at least one body is needed')
    for entry, _, node in _entries(reader, sections, 'bodies'):
        what = f'body {entry}'
        fields = _fields(reader, node, what, BODY_KEYS, BODY_KEYS[:4])
        named = {}
        for key, kind, known in (('frame', 'frame', frame_names),
                                 ('inertia_frame', 'frame', frame_names),
                                 ('mass_centre', 'point', point_names)):
            if key in fields:
                named[key] = reader.scalar(fields[key], f'the {key} of {what}')
                _known(reader, fields[key], what, named[key], known, kind)
        inertia = reader.sequence(fields['inertia'], f'the inertia of {what}')
        if len(inertia) != len(INERTIA):
            reader.fail(fields['inertia'], f'the inertia of {what} is six entries '
                        f'{list(INERTIA)} (the products as the inertia matrix\'s entries)')
        bodies.append(Body(entry, named['frame'], named['mass_centre'],
                           reader.expression(fields['mass'], f'the mass of {what}', 'bodies',
                                             entry),
                           tuple(reader.expression(e, f'the inertia of {what}', 'bodies', entry)
                                 for e in inertia), named.get('inertia_frame', '')))
    body_names = [b.name for b in bodies]
    dependent = []
    if 'wheels' in sections:
        listed = reader.sequence(sections['wheels'][1], 'wheels')
        if len(listed) > MAX_ENTRIES:
            reader.fail(sections['wheels'][1], f'wheels: at most {MAX_ENTRIES}')
        for i, node in enumerate(listed):
            what = f'wheel {i + 1}'
            reader.lines['wheels', i] = node.start_mark.line + 1
            fields = _fields(reader, node, what, WHEEL_KEYS, WHEEL_KEYS[:4])
            body = reader.scalar(fields['body'], f'the body of {what}')
            _known(reader, fields['body'], what, body, body_names, 'body')
            centre = reader.scalar(fields['centre'], f'the centre of {what}')
            _known(reader, fields['centre'], what, centre, point_names, 'point')
            axle = reader.scalar(fields['axle'], f'the axle of {what}')
            if axle not in AXES:
                reader.fail(fields['axle'], f'the axle of {what} is one of {list(AXES)} (an '
                            f'axis of its body\'s frame), not {axle!r}')
            held = ''
            if 'dependent' in fields:
                held = reader.scalar(fields['dependent'], f'the dependent coordinate of {what}')
                dependent.append((fields['dependent'], held))
            wheels.append(Wheel(body, centre, axle, reader.expression(
                fields['radius'], f'the radius of {what}', 'wheels', i), held))
    holonomic = []
    for entry, key_node, value in (reader.mapping(sections['holonomic'][1], 'holonomic')
                                   if 'holonomic' in sections else []):
        reader.lines['holonomic', entry] = key_node.start_mark.line + 1
        dependent.append((key_node, entry))
        holonomic.append((entry, reader.expression(value, f'the holonomic constraint on '
                                                   f'{entry}', 'holonomic', entry)))
    seen = []
    for node, coordinate in dependent:
        if coordinate not in coordinates:
            reader.fail(node, f'{coordinate!r} is not a coordinate {list(coordinates)}: a '
                        'holonomic constraint fixes one')
        if coordinate in seen:
            reader.fail(node, f'the coordinate {coordinate!r} is fixed by two constraints')
        seen.append(coordinate)
    gravity = ('0', '0', '0')
    if 'gravity' in sections:
        gravity = _vector(reader, sections['gravity'][1], 'the gravity', 'gravity', None)
    free = [f'{c}_dot' for c in coordinates if c not in seen]
    for speed, text in speeds:
        if text not in free:
            reader.fail_at('speeds', speed, f'the speed {speed} is {text!r}: with bodies each '
                           f'speed is the rate of a coordinate no constraint fixes, one of {free}')
    return BodiesDeclaration(
        name=name, title=title, coordinates=tuple(coordinates), parameters=tuple(parameters),
        frames=tuple(frames), points=tuple(points), bodies=tuple(bodies), speeds=speeds,
        gravity=gravity, wheels=tuple(wheels), holonomic=tuple(holonomic), inputs=inputs,
        definitions=definitions, steady=_steady(reader, sections, coordinates))


def _steady(reader, sections, coordinates) -> tuple[Steady, ...]:
    """The section ``steady``: each motion's speed (a name of its own), the rates of the
    coordinates it moves (expressions of the speed and the parameters, checked by
    :func:`check`), the perturbed coordinates and the coordinates it holds away from 0."""
    motions = []
    for entry, _, node in _entries(reader, sections, 'steady'):
        what = f'steady motion {entry}'
        fields = _fields(reader, node, what, STEADY_KEYS, STEADY_KEYS[:3])
        speed = reader.name(fields['speed'], f'the speed of {what}')

        def mapping(key):
            result = []
            for coordinate, key_node, value in (reader.mapping(fields[key], f'the {key} of '
                                                               f'{what}') if key in fields else []):
                _known(reader, key_node, f'the {key} of {what}', coordinate, coordinates,
                       'coordinate')
                result.append((coordinate, reader.expression(
                    value, f'the {key} of {what}: {coordinate}', 'steady', entry)))
            return tuple(result)

        perturbed = []
        for item in reader.sequence(fields['perturbed'], f'the perturbed coordinates of {what}'):
            coordinate = reader.scalar(item, f'a perturbed coordinate of {what}')
            _known(reader, item, f'the perturbed coordinates of {what}', coordinate,
                   [c for c in coordinates if c not in perturbed], 'coordinate (once)')
            perturbed.append(coordinate)
        if not perturbed:
            reader.fail(fields['perturbed'], f'{what}: at least one perturbed coordinate')
        motions.append(Steady(entry, speed, mapping('rates'), tuple(perturbed),
                              mapping('coordinates')))
    return tuple(motions)


# --- checking (sympy) -----------------------------------------------------------------

def check(system) -> None:
    """Every expression of a file with bodies read with sympy against the declared names
    (its line named): frames, points, wheels, the holonomic constraints functions of the
    coordinates and the parameters, masses, inertias, radii and the gravity of the
    parameters alone; at the defaults every mass positive and every inertia positive
    definite, its principal moments within the triangle inequality; the kinematics
    derived (:class:`~nh_sim.mechanics.derive_bodies.Kinematics`); and the dependent
    coordinates found by Newton from the coordinates at 0 (where the simulator starts)."""
    import numpy as np
    import sympy as sp

    from nh_sim.mechanics.derive import parser
    from nh_sim.mechanics.derive_bodies import Kinematics

    d = system.declaration
    parse, symbols = parser(d, extra=[m.speed for m in d.steady], real=False)
    q = {symbols[c] for c in d.coordinates}
    q_dot = {symbols[v] for v in d.velocities}
    parameters = {symbols[p.symbol] for p in d.parameters}
    defaults = {symbols[p.symbol]: sp.Float(p.default) for p in d.parameters}
    allowed = {'configuration': (q | parameters, 'the coordinates and the parameters'),
               'constant': (parameters, 'the parameters alone'),
               'input': (q | q_dot | parameters, 'the coordinates, the velocities and the '
                         'parameters'),
               **{('speed', m.speed): (parameters | {symbols[m.speed]},
                                       f'the parameters and its speed {m.speed}')
                  for m in d.steady}}
    texts = [*(('frames', f.name, f'frame {f.name}', 'configuration', t) for f in d.frames
               for axis, angle in f.rotations
               for t in ((angle,) + (axis if not isinstance(axis, str) else ()))),
             *(('points', p.name, f'point {p.name}', 'configuration', t) for p in d.points
               for t in p.offset),
             *(('bodies', b.name, f'the mass of body {b.name}', 'constant', b.mass)
               for b in d.bodies),
             *(('bodies', b.name, f'the inertia of body {b.name}', 'constant', t)
               for b in d.bodies for t in b.inertia),
             *(('wheels', i, f'the radius of wheel {i + 1}', 'constant', w.radius)
               for i, w in enumerate(d.wheels)),
             *(('holonomic', n, f'the holonomic constraint on {n}', 'configuration', t)
               for n, t in d.holonomic),
             *(('gravity', None, 'the gravity', 'constant', t) for t in d.gravity),
             *(('inputs', n, f'the input {n}', 'input', t) for n, t in d.inputs),
             *(('steady', m.name, f'the steady motion {m.name} ({c})', ('speed', m.speed), t)
               for m in d.steady for c, t in (*m.rates, *m.coordinates))]
    values = {}
    for section, key, what, kind, text in texts:
        try:
            expression = parse(text, what)
        except Exception as error:  # noqa: BLE001 -- whatever reading the text raises
            from nh_sim.mechanics.yaml_system import _reason
            raise system.error(section, key, _reason(error)) from None
        names, shown = allowed[kind]
        used = sorted(str(s) for s in expression.free_symbols - names)
        if used:
            raise system.error(section, key, f'{what} uses {used}: write it in {shown}')
        if kind == 'constant':
            values[what, text] = complex(expression.xreplace(defaults).evalf())
    for b in d.bodies:
        mass = values[f'the mass of body {b.name}', b.mass]
        xx, yy, zz, xy, yz, zx = (values[f'the inertia of body {b.name}', t] for t in b.inertia)
        inertia = np.array([[xx, xy, zx], [xy, yy, yz], [zx, yz, zz]])
        reason = inertia_problem(b.name, mass, inertia)
        if reason is not None:
            raise system.error('bodies', b.name, f'at the defaults, {reason}')
    try:
        k = Kinematics(d)
    except ValueError as error:
        text = str(error).split(': ', 1)[-1]
        section = 'wheels' if 'wheel' in text else 'bodies'
        raise system.error(section, None, text) from None
    if k.holonomic:
        residuals = sp.Matrix([f for _, f in k.holonomic]).xreplace(defaults)
        held = [symbols[name] for name, _ in k.holonomic]
        at = {c: 0.0 for c in q}
        jacobian = residuals.jacobian(held)
        reason = None
        for _ in range(30):
            f = np.array(residuals.xreplace(at).evalf(), dtype=complex).ravel()
            j = np.array(jacobian.xreplace(at).evalf(), dtype=complex)
            if not np.all(np.isfinite(f)) or np.any(np.abs(f.imag) > 0) \
                    or abs(np.linalg.det(j)) < 1e-12:
                reason = 'the constraints have no regular root there'
                break
            step = np.linalg.solve(j.real, f.real)
            for s, dq in zip(held, step):
                at[s] -= dq
            if np.max(np.abs(step)) < 1e-12:
                break
        else:
            reason = 'Newton\'s iteration does not converge'
        if reason is not None:
            raise system.error('wheels' if d.wheels else 'holonomic', None,
                               f'at the defaults with the free coordinates at 0, the '
                               f'dependent coordinates {list(d.dependent)} cannot be found '
                               f'({reason}): a wheel cannot touch the ground')


TRIANGLE_TOLERANCE = 1e-9  # relative: a thin disk's moments are equal to the rounding


def inertia_problem(body: str, mass, inertia) -> str | None:
    """Why (mass, inertia matrix about the mass centre) is not a rigid body's, or None:
    a mass that is not positive, an inertia not symmetric positive definite, principal
    moments breaking the triangle inequality (I₁ + I₂ ≥ I₃)."""
    import numpy as np

    mass, inertia = complex(mass), np.asarray(inertia, dtype=complex)
    if mass.imag != 0 or np.any(inertia.imag != 0) or not np.all(np.isfinite(inertia)):
        return f'the body {body} has a mass or an inertia that is not a real number'
    if not mass.real > 0:
        return f'the mass of body {body}, {mass.real:g}, is not positive'
    moments = np.linalg.eigvalsh(inertia.real)
    if not moments[0] > 0:
        return (f'the inertia of body {body} is not positive definite: principal moments '
                f'{[float(f"{m:.6g}") for m in moments]}')
    if moments[0] + moments[1] < moments[2] * (1 - TRIANGLE_TOLERANCE):
        return (f'the inertia of body {body} breaks the triangle inequality: principal '
                f'moments {[float(f"{m:.6g}") for m in moments]}')
    return None
