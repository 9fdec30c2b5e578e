"""The generated parts of the nh_sim docs: nothing here is typed twice.

Directives (in MyST: ```` ```{nh-parameters} disk_sim ```` ...):

``nh-parameters EXECUTABLE`` (option ``:set: name=value ...``)
    the table of every parameter the executable's node declares, read from the node
    its entry point builds (:mod:`nh_sim.nodes.interface`): name, type, default, range,
    unit, read-only, description; ``:set:`` builds it with those ``-p`` overrides.
``nh-topics EXECUTABLE`` (option ``:set:``)
    its topics and services, from the same node.
``nh-executables``
    every executable of setup.py with a link to its page.
``nh-equations SYSTEM``
    the equations of a declared system (a built-in name or a system file), as
    :mod:`nh_sim.mechanics.show` renders them with sympy's LaTeX printer.
``nh-declared-systems``
    ``nh-equations`` of every built-in declaration and every file in systems/.
``nh-system-file-error``
    a malformed system file (the content) and the one line its loading gives.
``nh-gallery``
    every figure of ``./dev gallery`` with what it shows (gallery.py's docstring).

Role ``{param}`name``` on an executable's page: the parameter, which must exist (a
description of a parameter that does not is a build warning, i.e. an error with -W).

Every executable of setup.py must have its page ``doc/executables/<name>.md`` (and every
page there an executable): the build stops naming the one that has none. The tables
are also written to ``_static/nh_sim_interface.json`` (what test/test_docs.py compares
with the parameters a started node describes).
"""

from __future__ import annotations

import json
from pathlib import Path

from docutils import nodes
from docutils.parsers.rst import Directive, directives
from sphinx import addnodes
from sphinx.errors import ExtensionError
from sphinx.util import logging

from nh_sim.nodes import interface as nodes_interface

REPO = Path(__file__).resolve().parents[2]
PAGES = REPO / 'doc' / 'executables'
logger = logging.getLogger(__name__)
_INTERFACES = {}
_MODE_ENDPOINTS = {}


def settings(text: str) -> dict[str, str]:
    """``name=value name2=value2`` as a dict."""
    return dict(item.split('=', 1) for item in text.split())


def interface_of(executable: str, overrides: dict[str, str]):
    key = (executable, tuple(sorted(overrides.items())))
    if key not in _INTERFACES:
        _INTERFACES[key] = nodes_interface.interface(executable, overrides)
    return _INTERFACES[key]


def mode_endpoints(executable: str, overrides: dict[str, str], mode: str):
    """The endpoints of ``executable`` in another ``mode`` (for the topic tables only: the
    parameter tables, and the variants test_docs starts, are those of the pages)."""
    key = (executable, tuple(sorted(overrides.items())), mode)
    if key not in _MODE_ENDPOINTS:
        _MODE_ENDPOINTS[key] = nodes_interface.interface(
            executable, overrides | {'mode': mode}).endpoints
    return _MODE_ENDPOINTS[key]


def key_text(executable: str, overrides: dict[str, str]) -> str:
    return ' '.join([executable, *(f'{k}={v}' for k, v in sorted(overrides.items()))])


def _table(header: list[str], rows: list[list], widths: list[int]) -> nodes.table:
    table = nodes.table(classes=['nh-sim-table'])
    group = nodes.tgroup(cols=len(header))
    table += group
    for width in widths:
        group += nodes.colspec(colwidth=width)
    head = nodes.thead()
    group += head
    body = nodes.tbody()
    group += body
    for cells, part in [(header, head)] + [(row, body) for row in rows]:
        row_node = nodes.row()
        for cell in cells:
            entry = nodes.entry()
            if isinstance(cell, nodes.Node):
                entry += nodes.paragraph('', '', cell)
            else:
                entry += nodes.paragraph(text=str(cell))
            row_node += entry
        part += row_node
    return table


def _value(value) -> nodes.literal:
    if isinstance(value, str):
        return nodes.literal(text=repr(value) if value == '' else value)
    if isinstance(value, bool):
        return nodes.literal(text=str(value).lower())
    if isinstance(value, list):
        return nodes.literal(text='[' + ', '.join(str(_value(v).astext()) for v in value) + ']')
    return nodes.literal(text=f'{value:g}' if isinstance(value, float) else str(value))


def _range(parameter) -> str:
    if parameter.low is None:
        return parameter.constraints.replace('one of: ', '')
    return f'[{_value(parameter.low).astext()}, {_value(parameter.high).astext()}]'


class _NodeDirective(Directive):
    required_arguments = 1
    option_spec = {'set': directives.unchanged}

    def interface(self):
        executable = self.arguments[0]
        overrides = settings(self.options.get('set', ''))
        env = self.state.document.settings.env
        try:
            found = interface_of(executable, overrides)
        except Exception as error:  # noqa: BLE001 -- reported where the directive is
            raise self.error(f'{key_text(executable, overrides)}: cannot build the node: '
                             f'{type(error).__name__}: {error}') from None
        env.nh_sim_used = getattr(env, 'nh_sim_used', {})
        env.nh_sim_used.setdefault(env.docname, set()).add((executable, tuple(overrides.items())))
        return found


class ParametersDirective(_NodeDirective):
    def run(self):
        found = self.interface()
        rows = []
        for p in found.parameters:
            if not p.description.strip():
                logger.warning(f'{found.executable}: parameter {p.name!r} has no description',
                               location=self.state.document.current_source)
            name = nodes.literal(text=p.name, ids=[nodes.make_id(f'param-{p.name}')])
            rows.append([name, p.type, _value(p.default), _range(p), p.unit,
                         'yes' if p.read_only else '', p.description])
        ros = ', '.join(found.ros_parameters)
        note = nodes.paragraph(text=f'Every ROS 2 node also has {ros} (rclpy\'s own). '
                               'Read-only parameters are set at start-up only.')
        return [_table(['parameter', 'type', 'default', 'range', 'unit', 'read-only',
                        'description'], rows, [14, 6, 10, 10, 6, 5, 40]), note]


KINDS = {'publisher': 'publishes', 'subscription': 'subscribes', 'service': 'service'}


class TopicsDirective(_NodeDirective):
    """The topics and services; of each mode when the node has several (``mode``'s
    choices, each mode's node built), with the modes that have each one."""

    def run(self):
        found = self.interface()
        overrides = settings(self.options.get('set', ''))
        mode = next((p for p in found.parameters if p.name == 'mode'), None)
        modes = [m.strip() for m in mode.constraints.replace('one of: ', '').split(',')] \
            if mode is not None and 'mode' not in overrides else []
        by_mode = {m: mode_endpoints(found.executable, overrides, m)
                   if m != mode.default else found.endpoints for m in modes}
        endpoints = sorted(dict.fromkeys(e for m in modes for e in by_mode[m]),
                           key=lambda e: list(KINDS).index(e.kind)) \
            if len(modes) > 1 else list(found.endpoints)
        own = [e for e in endpoints if e.name.startswith(f'{found.executable}/')]
        rows = []
        for e in endpoints:
            if e in own:
                continue
            rows.append([nodes.literal(text=e.name), KINDS[e.kind], nodes.literal(text=e.type)])
            if len(modes) > 1:
                having = [m for m in modes if e in by_mode[m]]
                rows[-1].append('every' if having == modes else ', '.join(having))
        note = nodes.paragraph(text='Names without a leading / are relative to the node\'s '
                               'namespace (-r __ns:=/robot1), ~/ to the node. Also the '
                               'parameter services of every node: ' +
                               ', '.join(sorted({e.name.split('/')[-1] for e in own})) + '.')
        if len(modes) > 1:
            note += nodes.Text(' A command on the topic of another mode is ignored and said '
                               'once, naming the fix (the log, and warnings in /diagnostics).')
            return [_table(['name', 'kind', 'type', 'mode'], rows, [20, 10, 30, 10]), note]
        return [_table(['name', 'kind', 'type'], rows, [20, 10, 30]), note]


class ExecutablesDirective(Directive):
    def run(self):
        rows = []
        for executable in nodes_interface.executables():
            link = addnodes.pending_xref('', refdomain='std', reftype='doc',
                                         reftarget=f'/executables/{executable}',
                                         refexplicit=False, refwarn=True)
            link += nodes.inline(text=executable)
            rows.append([nodes.literal(text=executable), link])
        return [_table(['executable', 'page'], rows, [15, 50])]


def _equations(name: str, state) -> list[nodes.Node]:
    from nh_sim.mechanics import show
    target = name if name in show.BUILT_IN else str(REPO / name)
    shown = show.rendered(show.declaration_of(target))
    result = [nodes.paragraph('', '', nodes.strong(text=shown.title))]
    for what, equations in shown.groups:
        result.append(nodes.paragraph(text=what))
        latex = '\\begin{aligned}\n' + ' \\\\\n'.join(
            f'{left} &= {right}' for left, right, _, _ in equations) + '\n\\end{aligned}'
        result.append(nodes.math_block(latex, latex, nowrap=False, number=None,
                                       docname=state.document.settings.env.docname))
    return result


class EquationsDirective(Directive):
    required_arguments = 1

    def run(self):
        return _equations(self.arguments[0], self.state)


class DeclaredSystemsDirective(Directive):
    def run(self):
        from nh_sim.mechanics import show
        result = []
        names = list(show.BUILT_IN) + sorted(
            str(p.relative_to(REPO)) for p in (REPO / 'systems').glob('*.yaml'))
        for name in names:
            section_id = nodes.make_id(f'system-{name}')
            result.append(nodes.rubric(text=name if name in show.BUILT_IN
                                       else f'{name} (system file)', ids=[section_id]))
            result += _equations(name, self.state)
        return result


def param_role(name, rawtext, text, lineno, inliner, options=None, content=None):
    env = inliner.document.settings.env
    env.nh_sim_params = getattr(env, 'nh_sim_params', [])
    env.nh_sim_params.append((env.docname, text, lineno))
    return [nodes.literal(rawtext, text, classes=['nh-sim-param'])], []


def check_params(app, env):
    """Every {param} names a parameter of an executable its page documents."""
    used = getattr(env, 'nh_sim_used', {})
    for docname, name, lineno in getattr(env, 'nh_sim_params', []):
        variants = set(used.get(docname, ()))
        if docname.startswith('executables/') and not variants:
            variants.add((docname.split('/', 1)[1], ()))
        known = {p.name for executable, overrides in variants
                 for p in interface_of(executable, dict(overrides)).parameters}
        if name not in known:
            logger.warning(f'{{param}}`{name}`: no such parameter of '
                           f'{sorted({v[0] for v in variants}) or "any executable"}',
                           location=(docname, lineno))


def escaped(app, what, name, obj, options, lines):
    """The docstrings write |x| for a norm and a lone * for a product: plain text to
    reStructuredText (not substitutions, not emphasis); ``literals`` stay as they are."""
    import re
    for i, line in enumerate(lines):
        parts = re.split(r'(``.*?``|`[^`]*`_?)', line)
        lines[i] = ''.join(part if part.startswith('`') else
                           re.sub(r'(?<!\*)\*(?![*\s])', r'\\*',
                                  part.replace('|', r'\|'))
                           for part in parts)


def check_pages(app):
    """One page per executable: the build stops naming an executable without one."""
    executables = nodes_interface.executables()
    pages = {p.stem for p in PAGES.glob('*.md')} - {'index'}
    missing = [e for e in executables if e not in pages]
    if missing:
        raise ExtensionError(
            f'executable {", ".join(missing)} of setup.py has no page: write '
            f'doc/executables/{missing[0]}.md (a copy of doc/executables/disk_sim.md is a '
            'start; the tables are generated by ```{nh-parameters} NAME``` and '
            '```{nh-topics} NAME```)')
    extra = sorted(pages - set(executables))
    if extra:
        raise ExtensionError(f'doc/executables/{extra[0]}.md documents no executable of '
                             'setup.py')


def write_interfaces(app, exception):
    if exception is not None or app.builder.format != 'html':
        return
    data = {key_text(executable, dict(overrides)): {
        'executable': executable, 'overrides': dict(overrides),
        'parameters': [dict(vars(p), unit=p.unit) for p in found.parameters],
        'endpoints': [vars(e) for e in found.endpoints],
    } for (executable, overrides), found in _INTERFACES.items()}
    path = Path(app.outdir) / '_static' / 'nh_sim_interface.json'
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data, indent=1, sort_keys=True))


class SystemFileErrorDirective(Directive):
    """A malformed system file (the content) and the one line its loading gives."""

    has_content = True

    def run(self):
        import tempfile

        from nh_sim.mechanics import yaml_system
        text = '\n'.join(self.content) + '\n'
        with tempfile.TemporaryDirectory() as scratch:
            path = Path(scratch) / 'bad.yaml'
            path.write_text(text)
            try:
                yaml_system.check(yaml_system.load(path))
            except yaml_system.SystemFileError as error:
                message = str(error).replace(str(path), 'bad.yaml')
            else:
                raise self.error('this system file loads without an error')
        shown = nodes.literal_block(text, text, language='yaml')
        result = nodes.literal_block('', f'declared_sim: {message}')
        return [shown, nodes.paragraph(text='declared_sim ends with exit code 2 and:'), result]


def gallery_figures() -> list[tuple[str, str]]:
    """(file name, what it shows) of every figure, from nh_sim/demos/gallery.py's docstring."""
    import re

    import nh_sim.demos.gallery as gallery
    figures = []
    for line in gallery.__doc__.split('\n'):
        match = re.match(r'^doc/figures/(\S+\.png)\s+(.*)$', line)
        if match:
            figures.append([match.group(1), match.group(2)])
        elif figures and line.startswith(' ') and line.strip():
            figures[-1][1] += ' ' + line.strip()
    return [tuple(f) for f in figures]


class GalleryDirective(Directive):
    """Every figure of ./dev gallery with what it shows."""

    def run(self):
        result = []
        for name, what in gallery_figures():
            result.append(nodes.rubric(text=name[:-4], ids=[nodes.make_id(f'figure-{name}')]))
            result.append(nodes.paragraph(text=what))
            result.append(nodes.image(uri=f'figures/{name}', alt=name[:-4]))
        return result


def setup(app):
    app.add_directive('nh-parameters', ParametersDirective)
    app.add_directive('nh-topics', TopicsDirective)
    app.add_directive('nh-executables', ExecutablesDirective)
    app.add_directive('nh-equations', EquationsDirective)
    app.add_directive('nh-declared-systems', DeclaredSystemsDirective)
    app.add_directive('nh-system-file-error', SystemFileErrorDirective)
    app.add_directive('nh-gallery', GalleryDirective)
    app.add_role('param', param_role)
    app.connect('builder-inited', check_pages)
    app.connect('autodoc-process-docstring', escaped)
    app.connect('env-check-consistency', check_params)
    app.connect('build-finished', write_interfaces)
    return {'version': '1', 'parallel_read_safe': False, 'env_version': 1}
