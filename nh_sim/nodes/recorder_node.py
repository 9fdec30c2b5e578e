"""The recorder: chosen topics into an MCAP file with the ROS 2 profile, without rosbag2.

Parameters (read-only): ``topics`` (names, relative ones under the node's
namespace), ``types`` (empty: each topic's type is discovered from the graph;
otherwise one ``pkg/msg/Type`` per topic) and ``output`` (the file; an existing file
is refused). A topic whose publishers are not there yet is looked for every
``DISCOVERY_PERIOD`` and recorded from when it appears (a warning names the topics
still missing after ``MISSING_WARNING_AFTER``). Messages are recorded as the bytes
received (CDR), with log time = the node clock at receipt (simulation time under
``use_sim_time``) and publish time = the publisher's source timestamp. SIGINT or
SIGTERM closes the file cleanly. The file format is :mod:`nh_sim.recording`'s.
"""

from __future__ import annotations

import time
from importlib.metadata import version
from pathlib import Path

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rclpy._rclpy_pybind11 import RCLError
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from nh_sim import recording
from nh_sim.nodes import msgs
from nh_sim.nodes.guarded import GuardedNode
from nh_sim.nodes.parameters import ParameterError, Spec, declare

DISCOVERY_PERIOD = 0.1        # s (wall time) between looks at the graph for missing topics
MISSING_WARNING_AFTER = 5.0   # s (wall time)
DEPTH = 100                   # the recorder's subscription queue
SEQUENCE_UNSUPPORTED = 2 ** 64 - 1  # RMW_MESSAGE_INFO_SEQUENCE_NUMBER_UNSUPPORTED
DIAGNOSTICS_QOS = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)

SPECS = [
    Spec('topics', ['odom', 'joint_states', 'cmd_vel', 'effort_cmd'],
         'topics to record (relative names are under the node namespace)', read_only=True),
    Spec('types', [''], 'one message type (pkg/msg/Type) per topic, an empty one (or no '
         'list) discovered from the graph', read_only=True),
    Spec('output', 'recording.mcap', 'the MCAP file to write (must not exist)',
         read_only=True),
]


def subscription_qos(offered) -> QoSProfile:
    """A QoS that matches every offered publisher QoS (as rosbag2 adapts it)."""
    reliable = all(q.reliability == ReliabilityPolicy.RELIABLE for q in offered)
    latched = bool(offered) and all(q.durability == DurabilityPolicy.TRANSIENT_LOCAL
                                    for q in offered)
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=DEPTH,
                      reliability=ReliabilityPolicy.RELIABLE if reliable
                      else ReliabilityPolicy.BEST_EFFORT,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL if latched
                      else DurabilityPolicy.VOLATILE)


class RecorderNode(GuardedNode):
    """Writes the messages of ``topics`` to ``output`` as they arrive."""

    takes_message_info = True  # the publisher's source timestamp and sequence number

    def __init__(self, node_name: str = 'recorder', **node_kwargs) -> None:
        super().__init__(node_name, **node_kwargs)
        self._writer = None
        values = declare(self, SPECS)
        try:
            names = [self.resolve_topic_name(t) for t in values['topics']]
        except RCLError as error:  # the message says which rule the name breaks
            raise ParameterError('topics', str(error).split(', at ')[0]) from None
        types = [] if values['types'] == [''] else values['types']
        if not names or len(set(names)) != len(names):
            raise ParameterError('topics', f'needs distinct topic names, got {names}')
        if types and len(types) != len(names):
            raise ParameterError('types', f'needs one type per topic ({len(names)}) or none')
        self._given = {name: type_name for name, type_name in zip(names, types) if type_name}
        for type_name in self._given.values():
            try:
                recording.message_definition(type_name)
            except recording.RecordingError as error:
                raise ParameterError('types', str(error)) from None
        output = Path(values['output']).expanduser()
        if output.exists():
            raise ParameterError('output', f'{output} exists (choose another path)')
        try:
            self._writer = recording.Writer(
                output, f'nh_sim recorder {version("nh_sim")}; mcap {version("mcap")}')
        except OSError as error:
            raise ParameterError('output', f'{output}: {error.strerror}') from None
        self._missing = list(names)
        self._started = time.monotonic()
        self._warned_missing = False
        self._recorded = {}
        self._channels: dict[str, int] = {}
        self._last_sequence: dict[str, int] = {}
        self.messages_lost = 0
        self._discovery_timer = self.create_steady_timer(DISCOVERY_PERIOD, self._discover)
        self._diagnostics_pub = self.create_publisher(DiagnosticArray, '/diagnostics',
                                                      DIAGNOSTICS_QOS)
        self.create_steady_timer(1.0, self._publish_diagnostics)
        self.get_logger().info(f'recording {names} to {output}')
        self._discover()

    def _discover(self) -> None:
        """Subscribe to each missing topic whose type is given or seen in the graph."""
        graph = dict(self.get_topic_names_and_types())
        for topic in list(self._missing):
            offered = [info.qos_profile for info in self.get_publishers_info_by_topic(topic)]
            type_name = self._given.get(topic) or (graph.get(topic) or [None])[0]
            if type_name is None or (topic not in self._given and not offered):
                continue
            if len(graph.get(topic, [])) > 1:
                self.get_logger().warning(f'{topic} has types {graph[topic]}: '
                                          f'recording {type_name}')
            self._missing.remove(topic)
            try:
                channel = self._writer.add_topic(topic, type_name,
                                                 recording.offered_qos_yaml(offered))
            except recording.RecordingError as error:
                self.get_logger().error(f'not recording {topic}: {error}')
                continue
            self._channels[topic] = channel
            self._recorded[topic] = self.create_subscription(
                recording.message_class(type_name), topic,
                lambda data, info, topic=topic: self._record(topic, data, info),
                subscription_qos(offered), raw=True)
            self.get_logger().info(f'recording {topic} ({type_name})')
        if not self._missing:
            self._discovery_timer.cancel()
        elif not self._warned_missing and \
                time.monotonic() - self._started > MISSING_WARNING_AFTER:
            self._warned_missing = True
            self.get_logger().warning(f'no publisher yet on {self._missing}; still looking')

    def _record(self, topic: str, data: bytes, info: dict) -> None:
        log_time = self.get_clock().now().nanoseconds
        sequence = info.get('publication_sequence_number', SEQUENCE_UNSUPPORTED)
        if sequence == SEQUENCE_UNSUPPORTED:
            sequence = None
        else:
            self._count_lost(topic, sequence)
        self._writer.write(self._channels[topic], data, log_time, info.get('source_timestamp', log_time),
                           sequence)

    def _count_lost(self, topic: str, sequence: int) -> None:
        """Add the messages skipped before ``sequence`` on ``topic`` to the lost ones,
        when one publisher numbers the topic (several interleave their numbers)."""
        last = self._last_sequence.get(topic)
        self._last_sequence[topic] = sequence
        if last is not None and sequence > last + 1 and self.count_publishers(topic) == 1:
            self.messages_lost += sequence - last - 1

    def _publish_diagnostics(self) -> None:
        status = DiagnosticStatus(
            name=f'{self.get_fully_qualified_name()}: recorder',
            level=DiagnosticStatus.WARN if self._missing else DiagnosticStatus.OK,
            message=f'waiting for {self._missing}' if self._missing else 'recording')
        values = {'output': str(self._writer.path),
                  'messages': str(self._writer.message_count),
                  'messages_lost': str(self.messages_lost),
                  'topics': ' '.join(self._recorded),
                  'callback_exceptions': str(self.callback_exception_count),
                  'warnings': self.warning_text}
        stamp = self.get_clock().now().to_msg()
        self._diagnostics_pub.publish(msgs.diagnostic_array(status, values, stamp))

    def destroy_node(self) -> None:
        """Close the file (summary and footer) before the node goes."""
        if self._writer is not None:
            self._writer.close()
            # after a signal the context is gone, and with it the logger's /rosout
            print(f'recorder: {self._writer.message_count} messages written to '
                  f'{self._writer.path}', flush=True)
        super().destroy_node()
