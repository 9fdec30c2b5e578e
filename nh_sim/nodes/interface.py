"""What an executable declares: its parameters (with their descriptors), topics and
services, read from the node its entry point builds, without spinning it.

The docs' parameter and topic tables are generated from this (doc/_ext/nh_sim_docs.py),
and test/test_docs.py compares them with what a started node answers over its
parameter services. Nothing here is typed twice: the executables are setup.py's, the
node is the one ``nh_sim.main.<executable>()`` would spin, its parameters those its
specs declare (:mod:`nh_sim.nodes.parameters`).

The node is built in a context of its own, under the namespace ``/ns`` (so that
relative, private and absolute names can be told apart), with
``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST`` (the network rule: nothing of a docs build
leaves the host).
"""

from __future__ import annotations

import ast
import contextlib
import dataclasses
import os
import re
import tempfile
from pathlib import Path
from typing import Any

SETUP_PY = Path(__file__).resolve().parents[2] / 'setup.py'
NAMESPACE = '/ns'
TYPE_NAMES = {1: 'bool', 2: 'integer', 3: 'double', 4: 'string', 5: 'byte[]', 6: 'bool[]',
              7: 'integer[]', 8: 'double[]', 9: 'string[]'}
# a unit as the descriptions write it, in parentheses: "(s)", "(kg m^2)", "(m/s^2)"
UNIT = re.compile(r'\(((?:kg|m|s|Hz|rad|N)(?:[ /^]?(?:kg|m|s|Hz|rad|N|\d))*)[,)]')


@dataclasses.dataclass(frozen=True)
class ParameterInfo:
    """One declared parameter as ``ros2 param describe`` shows it."""

    name: str
    type: str
    default: Any
    description: str
    read_only: bool
    low: float | None = None
    high: float | None = None
    constraints: str = ''

    @property
    def unit(self) -> str:
        """The SI unit the description states in parentheses, or ''."""
        match = UNIT.search(self.description)
        return match.group(1) if match else ''


@dataclasses.dataclass(frozen=True)
class Endpoint:
    """A topic or service: its name as the node gives it (relative ``odom``, private
    ``~/reset`` or absolute ``/diagnostics``), its kind and its interface type."""

    name: str
    kind: str  # 'publisher', 'subscription' or 'service'
    type: str


@dataclasses.dataclass(frozen=True)
class Interface:
    executable: str
    parameters: tuple[ParameterInfo, ...]
    endpoints: tuple[Endpoint, ...]
    ros_parameters: tuple[str, ...]  # rclpy's own (use_sim_time, ...): every node has them


def executables(setup_py: Path = SETUP_PY) -> list[str]:
    """The console scripts of setup.py (its ``executables`` list), in its order."""
    for node in ast.walk(ast.parse(setup_py.read_text())):
        if isinstance(node, ast.Assign) and any(
                isinstance(t, ast.Name) and t.id == 'executables' for t in node.targets):
            return list(ast.literal_eval(node.value))
    raise LookupError(f'{setup_py}: no `executables = [...]` list')


def node_factory(executable: str):
    """The ``make_node(name)`` that ``nh_sim.main.<executable>()`` hands to ``run_node``."""
    from nh_sim import main
    captured = []
    run_node = main.run_node
    main.run_node = lambda name, make_node, args=None: captured.append(make_node) or 0
    try:
        getattr(main, executable)()
    finally:
        main.run_node = run_node
    if not captured:
        raise LookupError(f'nh_sim.main.{executable} does not start a node through run_node')
    return captured[0]


def _type_name(interface_type) -> str:
    module = interface_type.__module__.split('.')
    return f'{module[0]}/{module[1]}/{interface_type.__name__}'


def _relative(name: str, node_name: str) -> str:
    if name.startswith(f'{NAMESPACE}/{node_name}/'):
        return '~/' + name[len(NAMESPACE) + len(node_name) + 2:]
    if name.startswith(NAMESPACE + '/'):
        return name[len(NAMESPACE) + 1:]
    return name


def _parameter(node, name: str) -> ParameterInfo:
    descriptor = node.describe_parameter(name)
    value = node.get_parameter(name).value
    ranges = descriptor.floating_point_range or descriptor.integer_range
    low, high = (ranges[0].from_value, ranges[0].to_value) if ranges else (None, None)
    return ParameterInfo(name, TYPE_NAMES.get(descriptor.type, str(descriptor.type)),
                         list(value) if isinstance(value, (list, tuple)) or
                         hasattr(value, 'tolist') else value,
                         descriptor.description, descriptor.read_only, low, high,
                         descriptor.additional_constraints)


PRIVATE_DOMAIN_OFFSET = 116  # the tests' and ./dev's domains are 1-100: these 117-216


def private_domain() -> int:
    """A ROS domain beside this process's own (``ROS_DOMAIN_ID``), for nodes nobody is to
    discover: Fast DDS takes domains 0-232 on one machine."""
    own = os.environ.get('ROS_DOMAIN_ID', '0')
    return ((int(own) if own.isdigit() else 0) + PRIVATE_DOMAIN_OFFSET) % 233


@contextlib.contextmanager
def _started(overrides: dict[str, str], ros_args=()):
    """rclpy's default context, initialised as ``--ros-args`` would (the entry points
    build their node in it), and shut down afterwards. Its domain is one of its own
    (:func:`private_domain`): the nodes built here are never spun, and nothing else
    should discover them (a participant destroyed while another one in the process or
    beside it is discovering it once hung Fast DDS 2.14's ``set_listener`` for good: seen
    in test_user_starts, with the probe's participant in the same process). Stepping is
    not compiled for them (``NH_SIM_COMPILE=0`` meanwhile): a node never spun needs no
    machine code, and compiling took half of a docs build."""
    import rclpy
    os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    args = ['nh_sim', '--ros-args', '--log-level', 'warn', '-r', f'__ns:={NAMESPACE}']
    for name, value in overrides.items():
        args += ['-p', f'{name}:={value}']
    rclpy.init(args=[*args, *ros_args], domain_id=private_domain())
    compiling = os.environ.get('NH_SIM_COMPILE')  # after init: a refused init leaves it be
    os.environ['NH_SIM_COMPILE'] = '0'
    try:
        yield
    finally:
        rclpy.try_shutdown()
        if compiling is None:
            del os.environ['NH_SIM_COMPILE']
        else:
            os.environ['NH_SIM_COMPILE'] = compiling


def _endpoints(node, node_name: str) -> list[Endpoint]:
    found = [Endpoint(_relative(p.topic_name, node_name), 'publisher', _type_name(p.msg_type))
             for p in node.publishers]
    found += [Endpoint(_relative(s.topic_name, node_name), 'subscription',
                       _type_name(s.msg_type)) for s in node.subscriptions
              if s not in getattr(node, 'warning_subscriptions', ())]
    found += [Endpoint(_relative(s.srv_name, node_name), 'service', _type_name(s.srv_type))
              for s in node.services]
    return found


def _declared(node, node_name: str):
    names = node.list_parameters([], 0).names
    return names, _endpoints(node, node_name)


def interface(executable: str, overrides: dict[str, str] | None = None,
              ros_args=()) -> Interface:
    """Build ``executable``'s node (with ``-p name:=value`` ``overrides`` and further
    ``--ros-args`` arguments ``ros_args``) and read back what it declared; the node is
    destroyed again and never spun. Raises what the node's start would (e.g.
    :class:`~nh_sim.nodes.parameters.ParameterError`)."""
    from rclpy.node import Node
    make_node = node_factory(executable)
    cwd = os.getcwd()
    with _started(overrides or {}, ros_args), tempfile.TemporaryDirectory() as scratch:
        bare = Node('bare')  # what every rclpy node declares by itself
        own_parameters, own_endpoints = _declared(bare, 'bare')
        os.chdir(scratch)  # a node that writes a file (the recorder) writes it here
        node = None
        try:
            node = make_node(executable)
            names, endpoints = _declared(node, executable)
            parameters = tuple(_parameter(node, n) for n in names if n not in own_parameters)
        finally:
            if node is not None:
                node.destroy_node()
            bare.destroy_node()  # the last: the context's participant goes once, here
            os.chdir(cwd)
    return Interface(executable, parameters,
                     tuple(e for e in endpoints if e not in own_endpoints),
                     tuple(n for n in names if n in own_parameters))
