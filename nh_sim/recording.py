"""MCAP recordings with the ROS 2 profile, written and read without rosbag2.

What ``recorder`` writes and ``./dev plot`` reads. The file follows the ROS 2
profile of the MCAP format registry, as rosbag2's MCAP storage does, so that
``ros2 bag info`` / ``ros2 bag play`` on a full ROS 2 installation and Foxglove
read it: header profile ``ros2``; one schema per message type, named
``pkg/msg/Type``, encoding ``ros2msg``, holding the type's ``.msg`` text followed
by every type it uses (a line of 80 ``=``, then ``MSG: pkg/Type`` and its text);
one channel per topic, message encoding ``cdr`` (the serialized bytes exactly as
received), with the publishers' QoS under ``offered_qos_profiles`` (rosbag2's YAML).
Each message's ``sequence`` is the publisher's sequence number when the middleware
gives one (the MCAP specification: "message counter assigned by publisher"; Fast DDS
does), so a gap in a one-publisher channel's sequence is a message that never reached
the recorder; otherwise it is the writer's own count of the file's messages.

No ROS node here: messages are serialized bytes in, and read back either as the
ROS message classes (when their Python packages are importable) or, for types that
are not installed, through mcap-ros2-support's schema-driven decoder.
"""

from __future__ import annotations

import dataclasses
import importlib
import os
import sys
from pathlib import Path
from typing import Iterator

PROFILE = 'ros2'
SCHEMA_ENCODING = 'ros2msg'
MESSAGE_ENCODING = 'cdr'
DEFINITION_SEPARATOR = '=' * 80
MAGIC = b'\x89MCAP0\r\n'  # the first and the last bytes of every complete MCAP file
ROS_DISTRO = 'jazzy'
SEQUENCE_MODULUS = 2 ** 32  # MCAP's Message.sequence is a uint32


class RecordingError(Exception):
    """A recording that cannot be read or written; the message is one line saying why."""


# --- message types ---------------------------------------------------------------

def message_class(type_name: str):
    """The Python class of ``pkg/msg/Type`` (``pkg/Type`` also accepted). A type name read
    from a recording is data: the package is imported only when it is an installed
    interface package that defines that message (its ``share/pkg/msg/Type.msg``, found
    without importing anything), so a name can never make an arbitrary module run."""
    package, _, name = type_name.replace('/msg/', '/').partition('/')
    if _msg_file(f'{package}/{name}') is None:
        raise RecordingError(f'message type {type_name} is not installed')
    try:
        return getattr(importlib.import_module(f'{package}.msg'), name)
    except (ImportError, AttributeError):
        raise RecordingError(f'message type {type_name} is not installed') from None


def _used_types(cls) -> list[str]:
    """``pkg/Type`` of every message type a field of ``cls`` is (or holds), in field order."""
    from rosidl_parser.definition import AbstractNestedType, NamespacedType
    used = []
    for slot in cls.SLOT_TYPES:
        while isinstance(slot, AbstractNestedType):
            slot = slot.value_type
        if isinstance(slot, NamespacedType):
            used.append(f'{slot.namespaces[0]}/{slot.name}')
    return used


def _msg_file(type_name: str) -> Path | None:
    """``share/pkg/msg/Type.msg`` of ``pkg/Type`` in an ament prefix (or this Python's
    prefix), or None; names that are not plain identifiers are never looked up."""
    package, _, name = type_name.partition('/')
    if not all(part.isidentifier() and part.isascii() and not part.startswith('_')
               for part in (package, name)):
        return None
    prefixes = [p for p in os.environ.get('AMENT_PREFIX_PATH', '').split(os.pathsep) if p]
    for prefix in prefixes + [sys.prefix]:
        path = Path(prefix, 'share', package, 'msg', f'{name}.msg')
        if path.is_file():
            return path
    return None


def _msg_file_text(type_name: str) -> str:
    """The text of ``share/pkg/msg/Type.msg`` in an ament prefix (or this Python's prefix)."""
    path = _msg_file(type_name)
    if path is None:
        raise RecordingError(f'no {type_name.replace("/", "/msg/")}.msg in AMENT_PREFIX_PATH '
                             f'or {sys.prefix}')
    return path.read_text()


def message_definition(type_name: str) -> str:
    """The ``ros2msg`` schema text of ``type_name`` (``pkg/msg/Type``), as rosbag2 writes it:
    its own ``.msg`` text, then each type it uses, depth first, once."""
    top = type_name.replace('/msg/', '/')
    parts, seen, pending = [_msg_file_text(top)], {top}, _used_types(message_class(top))
    while pending:
        used = pending.pop(0)
        if used in seen:
            continue
        seen.add(used)
        parts.append(f'{DEFINITION_SEPARATOR}\nMSG: {used}\n{_msg_file_text(used)}')
        pending = _used_types(message_class(used)) + pending
    return '\n'.join(part.rstrip('\n') for part in parts) + '\n'


def offered_qos_yaml(profiles) -> str:
    """rosbag2's ``offered_qos_profiles`` YAML of rclpy QoS profiles (enums as numbers)."""
    def duration(value) -> str:
        sec, nsec = divmod(value.nanoseconds, 10**9)
        return f'\n    sec: {sec}\n    nsec: {nsec}'
    return ''.join(
        f'- history: {int(q.history)}\n  depth: {q.depth}\n'
        f'  reliability: {int(q.reliability)}\n  durability: {int(q.durability)}\n'
        f'  deadline:{duration(q.deadline)}\n  lifespan:{duration(q.lifespan)}\n'
        f'  liveliness: {int(q.liveliness)}\n'
        f'  liveliness_lease_duration:{duration(q.liveliness_lease_duration)}\n'
        f'  avoid_ros_namespace_conventions: '
        f'{str(q.avoid_ros_namespace_conventions).lower()}\n'
        for q in profiles)


# --- writing -------------------------------------------------------------------

class Writer:
    """An MCAP file being written: topics are added as they become known, then messages."""

    def __init__(self, path: str | Path, library: str) -> None:
        from mcap.writer import Writer as McapWriter
        self.path = Path(path)
        self._stream = open(self.path, 'wb')
        self._mcap = McapWriter(self._stream)
        self._mcap.start(profile=PROFILE, library=library)
        self._mcap.add_metadata('rosbag2', {'ROS_DISTRO': ROS_DISTRO})
        self._schemas: dict[str, int] = {}
        self.message_count = 0

    def add_topic(self, topic: str, type_name: str, offered_qos_profiles: str = '') -> int:
        """Register ``topic`` of ``type_name``; returns its channel id for :meth:`write`."""
        if type_name not in self._schemas:
            self._schemas[type_name] = self._mcap.register_schema(
                type_name, SCHEMA_ENCODING, message_definition(type_name).encode())
        return self._mcap.register_channel(
            topic, MESSAGE_ENCODING, self._schemas[type_name],
            {'offered_qos_profiles': offered_qos_profiles})

    def write(self, channel: int, data: bytes, log_time: int, publish_time: int,
              sequence: int | None = None) -> None:
        """One serialized (CDR) message; times in nanoseconds; ``sequence`` the
        publisher's sequence number (kept modulo 2**32, MCAP's field), None for the
        file's own count."""
        self.message_count += 1
        number = self.message_count if sequence is None else sequence
        self._mcap.add_message(channel, log_time, bytes(data), publish_time,
                               number % SEQUENCE_MODULUS)

    def close(self) -> None:
        """Write the summary and the footer (a file without them reads as truncated)."""
        if not self._stream.closed:
            self._mcap.finish()
            self._stream.close()


# --- reading -------------------------------------------------------------------

@dataclasses.dataclass(frozen=True)
class Recorded:
    """One recorded message: its topic and type, the times (ns), its sequence number
    (see :class:`Writer`) and the message itself."""

    topic: str
    type_name: str
    log_time: int
    publish_time: int
    sequence: int
    message: object


def _decoder(schema, fallback):
    """bytes -> message for ``schema``: the installed ROS class, else the schema's decoder."""
    try:
        cls = message_class(schema.name)
    except RecordingError:
        return fallback.decoder_for(MESSAGE_ENCODING, schema)
    from rclpy.serialization import deserialize_message
    return lambda data: deserialize_message(data, cls)


def read(path: str | Path, topics: list[str] | None = None) -> Iterator[Recorded]:
    """The messages of the recording at ``path`` (on ``topics``, default all), in log-time
    order. Raises :class:`RecordingError` (one line) for a missing, foreign or truncated
    file -- before the first message, for a file not closed by its writer."""
    from mcap.exceptions import McapError
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory
    path = Path(path)
    try:
        stream = open(path, 'rb')
    except OSError as error:
        raise RecordingError(f'{path}: {error.strerror}') from None
    with stream:
        head = stream.read(len(MAGIC))
        if not MAGIC.startswith(head):
            raise RecordingError(f'{path}: not an MCAP file')
        size = stream.seek(0, os.SEEK_END)
        stream.seek(max(0, size - len(MAGIC)))
        if size < 2 * len(MAGIC) or stream.read() != MAGIC:
            raise RecordingError(f'{path}: truncated (no MCAP footer at its end: the writer '
                                 f'did not close it, e.g. it was killed)')
        stream.seek(0)
        try:
            reader = make_reader(stream)
            summary = reader.get_summary()
            if summary is None:
                raise RecordingError(f'{path}: no summary section (not closed by its writer?)')
            if reader.get_header().profile != PROFILE:
                raise RecordingError(f'{path}: profile {reader.get_header().profile!r}, '
                                     f'not {PROFILE!r}')
            fallback = DecoderFactory()
            decoders = {}
            for schema, channel, message in reader.iter_messages(topics, log_time_order=True):
                if schema.id not in decoders:
                    decoders[schema.id] = _decoder(schema, fallback)
                yield Recorded(channel.topic, schema.name, message.log_time,
                               message.publish_time, message.sequence,
                               decoders[schema.id](message.data))
        except RecordingError:
            raise
        except (McapError, EOFError, ValueError, KeyError, OSError) as error:
            raise RecordingError(f'{path}: damaged MCAP file ({type(error).__name__}: '
                                 f'{error})') from None
