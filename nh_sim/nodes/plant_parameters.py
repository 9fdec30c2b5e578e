"""How a controller finds its plant: the physical parameters of the simulator node.

A model-based controller (stabiliser, gait planner, effort planner) needs the plant's
physical parameters. They are read from the node that simulates it, ``plant_node``
(default: the simulator executable's default node name, resolved in the controller's
own namespace, so a namespaced pair needs no flags), through the standard parameter
services (``rcl_interfaces/srv/GetParameters``, by rclpy's
:class:`~rclpy.parameter_client.AsyncParameterClient`, asynchronously: a request that
is not answered within :data:`ANSWER_TIMEOUT` of steady time is dropped and asked
again, so no callback ever blocks), and followed on ``/parameter_events`` (the events of
that node only). The controller's own plant parameters are the fallback: with
``plant_source: own``, or while no plant node answers (a real robot; said so).

A controller asks (:meth:`PlantParameters.ask`) whenever a goal or a measurement comes
and no plant values are known yet, and takes what came (:meth:`PlantParameters.take`) at
a defined instant: the next measurement stamp. Until the first answer it does not command
(while not :attr:`PlantParameters.ready`), so a simulator in lock-step waits (its stamps
stand still): acting on its own values for a plant that differs swung the cart–pendulum to
0.62 rad where the simulator's answer holds it to 0.559 from the start's 0.5 rad. A
free-running plant does not wait: once the stamps went on :data:`STAMP_PATIENCE` without
the answer, the controller acts on its own values until it comes (said so). A plant node silent for :data:`ANSWER_TIMEOUT` and not in
the graph (or silent for :data:`PRESENT_TIMEOUT`) is taken as absent and the own values are
used (said so). What must wait for the plant (the gait
planner's goal) is handed on by ``on_ready`` as soon as the answer came or the node was
silent for :data:`ANSWER_TIMEOUT`.
:meth:`PlantParameters.report` is what
``/diagnostics`` says: ``plant_source`` (``from /<node>``, ``own``, ``own (no answer
from /<node>)``, ``waiting for /<node>``) and ``plant_parameters``, the values in force.
"""

from __future__ import annotations

import time

from rclpy.parameter import parameter_value_to_python
from rclpy.parameter_client import AsyncParameterClient

from nh_sim.nodes.parameters import Spec

ANSWER_TIMEOUT = 1.0  # s of steady time: a plant node silent this long is absent (for now)
STAMP_PATIENCE = 0.1  # s of stamp time: a plant that runs on this long without the answer
#                       is free-running; the controller acts on its own values meanwhile
PRESENT_TIMEOUT = 10.0  # s of steady time: the same for a node in the graph (its services
#                         can be found seconds after its topics on a loaded machine)
SOURCES = ('node', 'own')


def plant_specs(model_class) -> list[Spec]:
    """The two parameters that say where the parameters of a ``model_class`` plant come
    from; ``plant_node`` defaults to its simulator's default node name."""
    return [
        Spec('plant_node', f'{model_class.name}_sim', 'the simulator node whose physical '
             'parameters are the plant (a relative name is in this node\'s namespace)',
             read_only=True),
        Spec('plant_source', 'node', 'node: the plant parameters of plant_node, followed on '
             '/parameter_events (this node\'s own while it does not answer); own: this '
             'node\'s own plant parameters', read_only=True, choices=SOURCES),
    ]


def _python(value):
    """A parameter value as the controller's model takes it (numbers as floats)."""
    value = parameter_value_to_python(value)
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value)
    if hasattr(value, '__len__') and not isinstance(value, str):
        return [float(v) for v in value]
    return value


class PlantParameters:
    """The physical parameters ``names`` of a controller's plant, from ``plant_node`` or
    the controller's ``own`` values (see the module docstring)."""

    def __init__(self, node, names, own: dict, plant_node: str, source: str,
                 on_ready=lambda: None) -> None:
        self.names = list(names)
        self.own = {name: own[name] for name in self.names}
        self.values = dict(self.own)  # in force (taken at a measurement)
        self.source = 'own'           # of the values in force
        self._node = node
        self._from_node = None        # the node's values as last heard (None: not yet)
        self._taken = None            # the node values taken last
        self._future = None
        self._asked_at = None         # steady time of the pending request
        self._silent_since = None     # steady time of the first unanswered request
        self._stamps = None           # (first, newest) measurement stamp asked with (s)
        self._heard_since_request = set()
        self._on_ready = on_ready
        self._give_up_timer = None
        self.remote = None
        if source == 'node':
            namespace = node.get_namespace().rstrip('/')
            self.remote = plant_node if plant_node.startswith('/') \
                else f'{namespace}/{plant_node}'
            self._client = AsyncParameterClient(node, self.remote)
            self._client.on_parameter_event(self._on_event)
            self._request()

    # --- asking and hearing ---------------------------------------------------------

    @property
    def known(self) -> bool:
        """Whether the plant node's values have been heard."""
        return self._from_node is not None

    @property
    def ready(self) -> bool:
        """Whether a controller may act on :attr:`values`: own values by choice, the node's,
        the node silent for :data:`ANSWER_TIMEOUT` (the own values, said so), or the
        measurement stamps gone on for :data:`STAMP_PATIENCE` since the first
        (:meth:`ask` with a stamp: a free-running plant does not wait for the answer)."""
        return self.remote is None or self.known or self._gave_up() or self._impatient()

    def _impatient(self) -> bool:
        return self._stamps is not None and self._stamps[1] - self._stamps[0] >= STAMP_PATIENCE

    def _gave_up(self) -> bool:
        """Silent for :data:`ANSWER_TIMEOUT` and not in the graph, or for
        :data:`PRESENT_TIMEOUT` (a node of that name that does not answer)."""
        if self._silent_since is None:
            return False
        silent = time.monotonic() - self._silent_since
        return silent >= PRESENT_TIMEOUT or silent >= ANSWER_TIMEOUT and not self._in_graph()

    def _in_graph(self) -> bool:
        namespace, _, name = self.remote.rpartition('/')
        return (name, namespace or '/') in self._node.get_node_names_and_namespaces()

    def ask(self, stamp: float | None = None) -> None:
        """A goal or a measurement (of ``stamp``, s) came: ask the plant node for the
        parameters unless they are known or being asked. The node is absent when still
        silent :data:`ANSWER_TIMEOUT` after the first of these."""
        if self.remote is None or self.known:
            return
        if stamp is not None:
            first = stamp if self._stamps is None or stamp < self._stamps[0] \
                else self._stamps[0]
            self._stamps = (first, stamp)
        if self._silent_since is None:
            self._silent_since = time.monotonic()
            self._give_up_timer = self._node.create_steady_timer(ANSWER_TIMEOUT,
                                                                 self._on_silence)
        self._request()

    def _on_silence(self) -> None:
        if self.known or self._gave_up():
            self._node.destroy_timer(self._give_up_timer)
        if not self.known and self._gave_up():
            self._on_ready()

    def _request(self) -> None:
        now = time.monotonic()
        if self._future is not None:
            if now - self._asked_at < ANSWER_TIMEOUT:
                return
            self._future.cancel()  # unanswered: dropped, asked again
            self._future = None
        if not self._client.services_are_ready():
            return
        self._heard_since_request = set()
        self._asked_at = now
        self._future = self._client.get_parameters(self.names, self._on_answer)

    def _on_answer(self, future) -> None:
        if future is not self._future or future.cancelled():
            return
        self._future = None
        answer = future.result()
        if answer is None or len(answer.values) != len(self.names):
            return
        values = dict(zip(self.names, (_python(v) for v in answer.values)))
        if any(value is None for value in values.values()):
            return  # not this plant's parameters (a node of another kind)
        heard, first = self._from_node or {}, self._from_node is None
        self._from_node = values | {n: heard[n] for n in self._heard_since_request
                                    if n in heard}
        if first:
            self._on_ready()

    def _on_event(self, event) -> None:
        if event.node != self.remote:
            return
        changed = {p.name: _python(p.value) for p in (*event.new_parameters,
                                                      *event.changed_parameters)
                   if p.name in self.names}
        if not changed:
            return
        self._heard_since_request |= set(changed)
        if self._from_node is None:
            if set(changed) != set(self.names):
                return  # a part: the rest comes with the answer to the request
            self._from_node = changed
            self._on_ready()
            return
        self._from_node = self._from_node | changed

    # --- taking ---------------------------------------------------------------------

    @property
    def pending(self) -> bool:
        """Whether the plant node's values changed since the last :meth:`take`."""
        return self.known and self._from_node != self._taken

    def take(self) -> dict | None:
        """At a measurement: the plant node's values to use from now on when they changed
        since the last take, else None."""
        if self.pending:
            self._taken = dict(self._from_node)
            self.values, self.source = dict(self._from_node), f'from {self.remote}'
            return self.values
        return None

    def set_own(self, values: dict) -> None:
        """New own values (a run-time set of the controller's parameters): in force at once
        where the own values are (they are the fallback otherwise)."""
        self.own |= {name: values[name] for name in self.names if name in values}
        if self.source == 'own':
            self.values = dict(self.own)

    def describe_change(self, before: dict) -> str:
        """The change from ``before`` to the values in force, as one log line's text."""
        changes = [f'{name} {before[name]:g} -> {self.values[name]:g}'
                   if isinstance(self.values[name], float) else
                   f'{name} {before[name]} -> {self.values[name]}'
                   for name in self.names if before[name] != self.values[name]]
        return f'plant {self.source}: ' + (', '.join(changes) or 'as assumed')

    def report(self) -> dict[str, str]:
        """``plant_source`` and ``plant_parameters`` for ``/diagnostics``."""
        if self.source != 'own':
            source = self.source
        elif self.remote is None:
            source = 'own'
        elif self._gave_up():
            source = f'own (no answer from {self.remote})'
        elif self._impatient():
            source = f'own (free-running, until {self.remote} answers)'
        else:
            source = f'waiting for {self.remote}'
        values = ' '.join(f'{name}={_text(self.values[name])}' for name in self.names)
        return {'plant_source': source, 'plant_parameters': values}


def _text(value) -> str:
    if isinstance(value, list):
        return '[' + ', '.join(f'{v:.9g}' for v in value) + ']'
    return f'{value:.9g}'
