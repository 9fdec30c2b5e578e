"""The docs: the Sphinx site builds with warnings as errors, its examples run, and its
generated tables are what the running nodes declare.

One build per session (``docs``, the slow part: it builds every executable's node once
and derives the declared systems' equations, cached). The tables it renders are also
written as _static/nh_sim_interface.json: each is what its node built here declares (its
-p settings parsed as a command line's), and the started executables' parameter services
(ListParameters, DescribeParameters, GetParameters) answer exactly the rows of an
in-process build (test_user_starts).
"""

from __future__ import annotations

import json
import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from nh_sim.nodes import interface
from rosutil import REPO, same_value

DOC = REPO / 'doc'
EXAMPLES = sorted((REPO / 'examples').glob('*.py'))
TYPE_NAMES = interface.TYPE_NAMES


@pytest.fixture(scope='session')
def docs(tmp_path_factory):
    """(the built site, the tables it rendered), from one sphinx-build -W run."""
    out = tmp_path_factory.mktemp('docs') / 'html'
    build = subprocess.run([sys.executable, '-m', 'sphinx', '-E', '-W', '--keep-going', '-q',
                            '-b', 'html', str(DOC), str(out)],
                           capture_output=True, text=True, timeout=900, cwd=REPO)
    assert build.returncode == 0, build.stderr[-5000:]
    return out, json.loads((out / '_static' / 'nh_sim_interface.json').read_text())


def test_the_site_builds_without_warnings_with_a_page_per_executable(docs):
    out, tables = docs
    for executable in interface.executables():
        assert (out / 'executables' / f'{executable}.html').exists(), executable
        assert any(t['executable'] == executable for t in tables.values()), executable
    for page in ('index', 'getting_started', 'interface', 'api', 'mechanics/systems',
                 'mechanics/errors', 'checks', 'benchmarks'):
        assert (out / f'{page}.html').exists(), page
    assert 'id="nh_sim.simulation.Simulation"' in (out / 'api.html').read_text()  # autodoc


CHROMIUM = shutil.which('chromium') or shutil.which('chromium-browser')
BROWSER_TIMEOUT = 300.0  # s: one headless page load, on a loaded 2-core machine


def rendered_dom(page: Path) -> str:
    """``page``'s DOM after its scripts ran, as headless Chromium renders it offline (no
    network: nothing reached beyond the file; a profile of its own, removed)."""
    import tempfile
    with tempfile.TemporaryDirectory() as profile:
        result = subprocess.run(
            # MathJax typesets in timer-driven chunks: a headless page counts as hidden and
            # its timers are throttled (the equations page took over 250 s on a loaded
            # machine, 224 s without throttling there; seconds on a quiet one)
            [CHROMIUM, '--headless', '--no-sandbox', '--disable-gpu',
             '--disable-background-timer-throttling', '--disable-renderer-backgrounding',
             '--disable-backgrounding-occluded-windows',
             '--disable-background-networking', '--disable-component-update',
             '--disable-sync', '--no-first-run', '--proxy-server=127.0.0.1:9',
             f'--user-data-dir={profile}', '--dump-dom', page.as_uri()],
            capture_output=True, text=True, timeout=BROWSER_TIMEOUT)
    assert result.returncode == 0, result.stderr[-2000:]
    return result.stdout


@pytest.mark.skipif(CHROMIUM is None and os.environ.get('CI') != 'true',
                    reason='no chromium (apt-get install chromium; .ci/run installs it)')
def test_the_sites_math_renders_offline_in_a_browser(docs):
    """A page of the site with math (the declaration tutorial, doc/mechanics/tutorial.md),
    opened from the file in headless Chromium with every connection refused: MathJax
    (bundled, sphinx-mathjax-offline) turns the LaTeX into its output elements
    (mjx-container). A MathJax fetched from a CDN leaves the raw \\(...\\) text. Every page
    loads the one bundle; the equations page (118 elements) took 10 s of a browser on an
    idle machine against 1.6 s for this one. In CI chromium must be there (.ci/run installs
    it): this test is never skipped there."""
    assert CHROMIUM is not None, 'CI=true and no chromium: .ci/run installs it'
    out, _ = docs
    page = out / 'mechanics' / 'tutorial.html'
    math = page.read_text().count('class="math notranslate nohighlight"')
    dom = rendered_dom(page)
    rendered = dom.count('<mjx-container')
    print(f'{page.name}: {rendered} of {math} math elements rendered by MathJax')
    assert math >= 5 and rendered > 0, dom[:2000]


def test_every_parameter_has_a_description_and_a_type(docs):
    _, tables = docs
    bare = [(key, p['name']) for key, t in tables.items() for p in t['parameters']
            if not p['description'].strip() or p['type'] not in TYPE_NAMES.values()]
    assert not bare, bare


def test_every_declared_system_has_its_equations_on_a_page(docs):
    out, _ = docs
    from nh_sim.mechanics import show
    page = (out / 'mechanics' / 'systems.html').read_text()
    names = list(show.BUILT_IN) + [f'systems/{p.name}' for p in (REPO / 'systems').glob('*.yaml')]
    for name in names:
        assert f'id="system-{name.replace("/", "-").replace(".", "-").replace("_", "-")}"' \
            in page, name
    assert page.count('\\begin{aligned}') >= 3 * len(names)


def test_the_tables_are_what_the_nodes_build(docs):
    """Every rendered table is what its executable's node, built here with the page's -p
    settings, declares. It is built as a started one is: its settings parsed from
    ``-p NAME:=VALUE`` arguments by rcl, as a command line's are (interface._started), and
    test_user_starts asks started executables for the rows of their in-process builds."""
    _, tables = docs
    for key, table in tables.items():
        built = interface.interface(table['executable'], table['overrides'])
        rows = [{k: v for k, v in row.items() if k != 'unit'} for row in table['parameters']]
        assert [r['name'] for r in rows] == [p.name for p in built.parameters], key
        for row, parameter in zip(rows, built.parameters):
            assert same_value(row['default'], parameter.default), (key, row['name'])
            assert {k: v for k, v in row.items() if k != 'default'} == \
                {k: v for k, v in vars(parameter).items() if k != 'default'}, (key, row['name'])


@pytest.mark.parametrize('script', EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_every_example_runs(script):
    run = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                         timeout=300, cwd=REPO)
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-3000:]


def test_show_prints_the_equations_of_a_file_and_of_a_built_in_name(capsys, tmp_path,
                                                                     monkeypatch):
    from nh_sim.mechanics import show
    monkeypatch.setenv('XDG_CACHE_HOME', str(tmp_path))  # derived here, not from a cache
    assert show.main([str(REPO / 'systems' / 'knife_edge.yaml'), '--latex']) == 0
    latex = capsys.readouterr().out
    assert r'\dot{v} = \frac{g m \sin{\left(\alpha \right)} \cos{\left(\phi \right)}' in latex
    assert r'\dot{x} \sin{\left(\phi \right)} - \dot{y} \cos{\left(\phi \right)} = 0' in latex
    assert show.main(['sleigh', '--text']) == 0
    text = capsys.readouterr().out
    assert "omega' = (-a*m*omega*v + u_yaw_torque)/(I + a**2*m)" in text
    assert list(tmp_path.glob('nh_sim/equations/*.json'))  # cached for the next call
    bad = tmp_path / 'bad.yaml'
    bad.write_text('coordinates: [x]\nkinetic: x_dot**3\nspeeds: {v: x_dot}\n')
    assert show.main([str(bad)]) == 2
    assert f'{bad}:2:' in capsys.readouterr().err


def _extension():
    sys.path.insert(0, str(DOC / '_ext'))
    try:
        import nh_sim_docs
    finally:
        sys.path.remove(str(DOC / '_ext'))
    return nh_sim_docs


def test_a_new_executable_without_a_page_stops_the_build_naming_it(monkeypatch):
    nh_sim_docs = _extension()
    from sphinx.errors import ExtensionError
    executables = interface.executables() + ['pageless_sim']  # a name no page has
    monkeypatch.setattr(nh_sim_docs.nodes_interface, 'executables', lambda: executables)
    with pytest.raises(ExtensionError,
                       match=r'executable pageless_sim .*doc/executables/pageless_sim.md'):
        nh_sim_docs.check_pages(None)


def test_a_described_parameter_that_does_not_exist_is_a_build_warning(monkeypatch):
    """{param}`name` in a page: a name the page's executable does not declare warns (and
    -W makes the warning an error); a declared one does not."""
    nh_sim_docs = _extension()
    warnings = []
    monkeypatch.setattr(nh_sim_docs.logger, 'warning',
                        lambda text, location=None: warnings.append((text, location)))
    env = type('Env', (), {})()
    env.nh_sim_used = {}
    env.nh_sim_params = [('executables/sleigh_sim', 'blade_offset', 3),
                         ('executables/sleigh_sim', 'blade_angle', 7)]
    nh_sim_docs.check_params(None, env)
    assert [location for _, location in warnings] == [('executables/sleigh_sim', 7)], warnings
    assert 'blade_angle' in warnings[0][0]


def test_the_front_page_links_every_executable_to_its_page_with_its_title():
    """README's table of executables: one row per executable, its page's title as the line
    (a new executable needs its row; a retitled page, its row changed)."""
    readme = (REPO / 'README.md').read_text()
    for executable in interface.executables():
        page = DOC / 'executables' / f'{executable}.md'
        title = page.read_text().split('\n', 1)[0].split(': ', 1)[1] if page.exists() else '?'
        row = f'| [`{executable}`](doc/executables/{executable}.md) | {title} |'
        assert row in readme.split('\n'), f'README.md needs the row {row}'


def test_every_figure_is_in_the_gallery_and_on_the_front_page():
    figures = sorted(p.name for p in (DOC / 'figures').glob('*.png'))
    assert sorted(name for name, _ in _extension().gallery_figures()) == figures
    readme = (REPO / 'README.md').read_text()
    assert [f for f in figures if f'(doc/figures/{f})' not in readme] == []


def test_pip_puts_the_executables_where_the_docs_say(tmp_path):
    """A plain pip install (no dependencies: only nh_sim's own files, from a copy of the
    sources, as pip builds in the tree) puts every console script in <prefix>/bin and the
    shipped files in <prefix>/share/nh_sim; the editable install ./dev made has them in
    the venv's bin. Neither a plain nor an editable install prints a setuptools warning."""
    source, prefix = tmp_path / 'nh_sim', tmp_path / 'prefix'
    shutil.copytree(REPO, source, ignore=shutil.ignore_patterns(
        '.*', 'build', 'install', 'log', '_build', '*.egg-info', '__pycache__'))
    for editable in ('-e', None):
        # --ignore-installed: beside, never in place of, the editable install this venv runs
        run = subprocess.run([sys.executable, '-m', 'pip', 'install', '--quiet', '--no-deps',
                              '--ignore-installed', '--prefix', str(prefix),
                              *filter(None, [editable]), str(source)],
                             capture_output=True, text=True, timeout=300, cwd=tmp_path)
        assert run.returncode == 0, run.stderr[-3000:]
        warned = [line for line in (run.stdout + run.stderr).splitlines()
                  if re.search('setuptools|BuildBackendWarning|Deprecat', line)]
        assert not warned, (editable, warned)
    for executable in interface.executables():
        assert (prefix / 'bin' / executable).exists(), executable
        assert (Path(sys.executable).parent / executable).exists(), executable
    shipped = prefix / 'share' / 'nh_sim'
    assert {p.name for p in (REPO / 'config').glob('*.yaml')} == \
        {p.name for p in (shipped / 'config').glob('*.yaml')}
    assert (shipped / 'systems' / 'knife_edge.yaml').exists()


def command_lines():
    """(page, words) of every line of the docs' bash blocks (continuations joined, comments,
    leading VAR=value assignments and a trailing & dropped)."""
    for page in sorted(DOC.rglob('*.md')):
        if '_build' in page.parts:
            continue
        for block in re.findall(r'```bash\n(.*?)```', page.read_text(), flags=re.S):
            for line in block.replace('\\\n', ' ').split('\n'):
                words = shlex.split(line, comments=True)
                while words and re.match(r'^[A-Z_]+=', words[0]):
                    words.pop(0)
                if words and words[-1] == '&':
                    words.pop()
                if words:
                    yield str(page.relative_to(DOC)), words


def _absolute(argument: str) -> str:
    """A repository-relative path in a --ros-args argument made absolute (the node is
    built in a scratch directory)."""
    head, _, tail = argument.rpartition(':=')
    target = tail if head else argument
    if (REPO / target).is_file():
        return f'{head}:={REPO / target}' if head else str(REPO / target)
    return argument


def test_every_start_line_of_the_docs_starts_its_node():
    """Each `./dev run EXECUTABLE --ros-args ...` of the docs builds its node with those
    arguments (in-process, as its entry point does: a bad parameter raises what would end
    the process with code 2). Starts with the executable's own shipped config are
    test_user_starts.py's."""
    starts = {(page, tuple(w[2:])) for page, w in command_lines()
              if w[:2] == ['./dev', 'run'] and w[2] in interface.executables()}
    assert len(starts) > 20
    for page, (executable, _, *args) in sorted(starts):
        if args == ['--params-file', f'config/{executable}.yaml']:
            continue
        try:
            interface.interface(executable, ros_args=[_absolute(a) for a in args])
        except Exception as error:  # noqa: BLE001 -- named with its page
            raise AssertionError(f'{page}: {executable} {" ".join(args)}: {error}') from None


def test_every_ros2_line_of_the_docs_names_what_the_node_has(docs):
    """`ros2 param set /NODE NAME VALUE`: a parameter of that executable, not read-only;
    `ros2 topic pub TOPIC TYPE`: a topic some node subscribes with that type; `ros2
    service call /NODE/SERVICE TYPE`: a service of that executable."""
    _, tables = docs
    params, subscribed, services = {}, set(), set()
    for table in tables.values():
        for p in table['parameters']:
            params.setdefault(table['executable'], {})[p['name']] = p
        for e in table['endpoints']:
            if e['kind'] == 'subscription':
                subscribed.add((e['name'].rsplit('/', 1)[-1], e['type']))
            if e['kind'] == 'service':
                services.add((table['executable'], e['name'], e['type']))
    checked = 0
    for page, words in command_lines():
        if words[:3] == ['ros2', 'param', 'set']:
            node, name = words[3].strip('/'), words[4]
            assert name in params.get(node, {}), (page, words)
            assert not params[node][name]['read_only'], (page, words)
        elif words[:3] == ['ros2', 'topic', 'pub']:
            topic, msg_type = [w for w in words[3:] if not w.startswith('-')][1:3] \
                if words[3] == '--rate' else [w for w in words[3:] if not w.startswith('-')][:2]
            assert (topic.rsplit('/', 1)[-1], msg_type) in subscribed, (page, words)
        elif words[:3] == ['ros2', 'service', 'call']:
            node, service = words[3].strip('/').split('/', 1)
            assert (node, f'~/{service}', words[4]) in services, (page, words)
        else:
            continue
        checked += 1
    assert checked > 10
