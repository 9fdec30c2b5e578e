"""Helpers for integration tests: a probe node and started executables.

Every wait is bounded, every process is started in its own process group and
stopped by that group, and nothing here outlives its test module.
"""

from __future__ import annotations

import math
import os
import signal
import subprocess
import sys
import tempfile
import time
import uuid
from collections import defaultdict
from pathlib import Path

import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rcl_interfaces.srv import DescribeParameters, GetParameters, ListParameters, SetParameters

# a deep queue: a probe slowed by a busy machine takes late rather than loses (a reliable
# writer's samples are acknowledged once in this queue, and the oldest give way when full)
QOS = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
IDEMPOTENT_SERVICES = (GetParameters, ListParameters, DescribeParameters, SetParameters)
ASK_AGAIN_AFTER = 5.0  # s without an answer to a parameter query or a reset
BIN = Path(sys.executable).parent
REPO = Path(__file__).resolve().parents[1]


class Probe:
    """A test node with its own executor: listen, publish, call, wait (bounded)."""

    def __init__(self, context) -> None:
        self.node = rclpy.create_node(f'probe_{uuid.uuid4().hex[:8]}', context=context)
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)
        self.inbox = defaultdict(list)
        self.subscriptions = {}
        self.clients = {}

    def listen(self, msg_type, topic: str) -> list:
        """Subscribe to ``topic``; messages go to the returned list as they arrive."""
        if topic not in self.subscriptions:
            self.subscriptions[topic] = self.node.create_subscription(
                msg_type, topic, self.inbox[topic].append, QOS)
        return self.inbox[topic]

    def record(self, msg_type, topic: str, numbered: bool = False) -> list:
        """Every message on ``topic`` from now on, in a list of its own: a reader queue of
        10000 (the inbox's 1000 is for waiting; this is for counting a whole run, so that a
        busy probe drops none). ``numbered``: (publisher's sequence number, message) pairs."""
        messages = []
        callback = messages.append if not numbered else \
            (lambda msg, info: messages.append((info['publication_sequence_number'], msg)))
        self.node.create_subscription(msg_type, topic, callback,
                                      QoSProfile(depth=10000,
                                                 reliability=ReliabilityPolicy.RELIABLE))
        return messages

    def publisher(self, msg_type, topic: str, timeout: float = 30.0):
        """A publisher on ``topic``, returned once a subscriber has matched."""
        pub = self.node.create_publisher(msg_type, topic, QOS)
        self.wait_for(lambda: pub.get_subscription_count() > 0, timeout,
                      f'a subscriber on {topic}')
        return pub

    def wait_for(self, condition, timeout: float, what: str, progress=None):
        """``condition()`` once it is true, spinning meanwhile; fails after ``timeout`` s.
        With ``progress`` (a function whose value changes while the awaited work advances,
        e.g. the newest stamp of a simulator), ``timeout`` bounds a stall instead: the wait
        fails only when that value stood still for ``timeout`` s (a busy machine is slow,
        not wrong; a hung loop still fails)."""
        deadline = time.monotonic() + timeout
        last = progress() if progress is not None else None
        while time.monotonic() < deadline:
            result = condition()
            if result:
                return result
            self.executor.spin_once(timeout_sec=0.02)
            if progress is not None and (now := progress()) != last:
                last, deadline = now, time.monotonic() + timeout
        stalled = ' (no progress)' if progress is not None else ''
        raise AssertionError(f'timed out after {timeout} s{stalled} waiting for {what}')

    def wait_messages(self, topic: str, count: int, timeout: float = 30.0) -> list:
        """Wait until ``count`` more messages than now have arrived on ``topic``."""
        box = self.inbox[topic]
        target = len(box) + count
        self.wait_for(lambda: len(box) >= target, timeout, f'{count} messages on {topic}')
        return box[target - count:]

    def wait_stamp(self, topic: str, newer_than: int, start: int = 0,
                   timeout: float = 30.0):
        """The first message on ``topic`` (from index ``start`` of its inbox on) stamped
        later than ``newer_than`` (ns, :func:`stamp_ns`)."""
        box = self.inbox[topic]
        position = start

        def found():
            nonlocal position
            for index in range(position, len(box)):
                if stamp_ns(box[index]) > newer_than:
                    return box[index]
            position = len(box)
            return None
        return self.wait_for(found, timeout, f'a message on {topic} stamped after '
                                             f'{newer_than * 1e-9:.9f} s')

    def step(self, node: str, topics, timeout: float = 30.0) -> dict:
        """``~/step`` the paused simulator ``node`` (its full name) one publish period and
        wait for that step's message on each of ``topics`` (listened to, their newest
        message seen): {topic: the message}. Certain whatever the transport drops: the
        step's stamp is newer than every one before, and a held simulator republishes its
        newest measurement (every publish period, at most 1 s), so a message lost on the
        way comes again. Stepping, then waiting for the step's messages before the next
        step, counts every stamp (a subscription queue never overflows)."""
        from std_srvs.srv import Trigger
        before = {topic: (len(self.inbox[topic]), newest_stamp(self.inbox[topic]))
                  for topic in topics}
        answer = self.call(Trigger, f'{node}/step', Trigger.Request(), timeout)
        assert answer.success, f'{node}/step: {answer.message}'
        return {topic: self.wait_stamp(topic, newest, start, timeout)
                for topic, (start, newest) in before.items()}

    def held(self, topic: str, count: int = 3, timeout: float = 30.0) -> int:
        """The stamp (ns) of a simulator holding still, proven by what it publishes: a held
        simulator (paused, or in lock-step waiting for a command) republishes its newest
        measurement every publish period, so the ``count`` next messages on ``topic`` must
        all carry the newest stamp seen before them (a simulator that moved on fails)."""
        newest = newest_stamp(self.inbox[topic])
        stamps = {stamp_ns(m) for m in self.wait_messages(topic, count, timeout)}
        assert stamps == {newest}, f'{topic} moved on from {newest} ns: {sorted(stamps)}'
        return newest

    def settled(self, topic: str, count: int = 3, timeout: float = 30.0) -> int:
        """The stamp (ns) at which a simulator told to hold came to rest: once ``count``
        messages in a row on ``topic`` carry one stamp, ``count`` more must carry it too."""
        box = self.inbox[topic]
        self.wait_for(lambda: len(box) >= count and len({stamp_ns(m) for m in box[-count:]})
                      == 1, timeout, f'{topic} to hold still')
        return self.held(topic, count, timeout)

    def spin_for(self, seconds: float) -> None:
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            self.executor.spin_once(timeout_sec=0.01)

    def _client(self, srv_type, name: str):
        """The probe's client of service ``name`` (created on first use, kept)."""
        key = (srv_type, name)
        if key not in self.clients:
            self.clients[key] = self.node.create_client(srv_type, name)
        return self.clients[key]

    def call(self, srv_type, name: str, request, timeout: float = 30.0):
        """The answer of service ``name`` (see :meth:`call_all`)."""
        return self.call_all(srv_type, {name: request}, timeout)[name]

    def call_all(self, srv_type, requests: dict, timeout: float = 30.0) -> dict:
        """The answers {name: response} of the services ``requests`` {name: request}, asked
        at once, within ``timeout`` s. A query of parameters (idempotent) still unanswered
        after a few seconds is asked again: a service can be ready before its response
        writer has matched this client's reader, and an answer sent then is lost (seen with
        20 nodes starting at once on a busy machine; a probe keeps its clients, so that it is
        a first call's risk only). So is a ``~/reset`` (a reset again is the same reset).
        Other requests (``~/step``) are sent once."""
        clients = {name: self._client(srv_type, name) for name in requests}
        again = srv_type in IDEMPOTENT_SERVICES or all(n.endswith('/reset') for n in requests)
        # ``timeout`` bounds a stall: many nodes starting at once on a loaded machine come
        # up (and answer) one by one, each late, none stuck
        self.wait_for(lambda: all(c.service_is_ready() for c in clients.values()),
                      timeout, f'services {sorted(clients)}',
                      progress=lambda: sum(c.service_is_ready() for c in clients.values()))
        futures = {name: [clients[name].call_async(r)] for name, r in requests.items()}
        asked = time.monotonic()

        def waiting() -> list[str]:
            return [n for n, fs in futures.items() if not any(f.done() for f in fs)]

        def answered() -> bool:
            nonlocal asked
            unanswered = waiting()
            if unanswered and again and time.monotonic() - asked >= ASK_AGAIN_AFTER:
                for name in unanswered:
                    futures[name].append(clients[name].call_async(requests[name]))
                asked = time.monotonic()
            return not unanswered
        try:
            self.wait_for(answered, timeout, 'the answers', progress=lambda: len(waiting()))
        except AssertionError as error:
            raise AssertionError(f'{error} of {sorted(waiting())}') from None
        return {name: next(f for f in fs if f.done()).result()
                for name, fs in futures.items()}

    def set_parameters(self, node_name: str, **values):
        """Set parameters of a remote node; returns the list of SetParametersResult."""
        request = SetParameters.Request(
            parameters=[Parameter(k, value=v).to_parameter_msg() for k, v in values.items()])
        return self.call(SetParameters, f'{node_name}/set_parameters', request).results

    def close(self) -> None:
        self.executor.shutdown(timeout_sec=1.0)
        self.node.destroy_node()


def assert_declare(probe, expected: dict) -> None:
    """The parameter services of each running node {full name: rows} answer exactly its
    ``rows`` (:class:`nh_sim.nodes.interface.ParameterInfo` fields as dicts: name, type,
    default, description, read_only, low, high, constraints), in order; rclpy's own
    parameters aside. The nodes are asked at once."""
    from rclpy.parameter import parameter_value_to_python
    from nh_sim.nodes.interface import TYPE_NAMES
    listed = probe.call_all(ListParameters, {f'{node}/list_parameters': ListParameters.Request()
                                             for node in expected}, timeout=60.0)
    names = {node: [n for n in listed[f'{node}/list_parameters'].result.names
                    if n not in ('use_sim_time', 'start_type_description_service')]
             for node in expected}
    for node, rows in expected.items():
        assert names[node] == [row['name'] for row in rows], (node, names[node])
    described = probe.call_all(DescribeParameters, {
        f'{node}/describe_parameters': DescribeParameters.Request(names=names[node])
        for node in expected}, timeout=60.0)
    values = probe.call_all(GetParameters, {
        f'{node}/get_parameters': GetParameters.Request(names=names[node])
        for node in expected}, timeout=60.0)
    for node, rows in expected.items():
        for row, descriptor, value in zip(rows,
                                          described[f'{node}/describe_parameters'].descriptors,
                                          values[f'{node}/get_parameters'].values):
            ranges = descriptor.floating_point_range or descriptor.integer_range
            seen = {'type': TYPE_NAMES[descriptor.type], 'description': descriptor.description,
                    'read_only': descriptor.read_only,
                    'low': ranges[0].from_value if ranges else None,
                    'high': ranges[0].to_value if ranges else None,
                    'constraints': descriptor.additional_constraints}
            assert {k: row[k] for k in seen} == seen, (node, row['name'])
            python = parameter_value_to_python(value)
            assert same_value(row['default'], list(python) if value.type >= 5 else python), \
                (node, row['name'], row['default'])


def same_value(a, b) -> bool:
    """Parameter values equal (floats to 1e-12 relative, lists entry by entry)."""
    if isinstance(a, list):
        return len(a) == len(b) and all(same_value(x, y) for x, y in zip(a, b))
    if isinstance(a, float) or isinstance(b, float):
        return math.isclose(a, b, rel_tol=1e-12, abs_tol=0.0)
    return a == b


def diagnostics_of(messages, name_part: str) -> dict | None:
    """The key/values of the newest diagnostic status whose name contains ``name_part``."""
    newest = recent_diagnostics(messages, name_part, 1)
    return newest[0] if newest else None


def recent_diagnostics(messages, name_part: str, count: int) -> list[dict]:
    """The key/values of the ``count`` newest diagnostic statuses whose name contains
    ``name_part``, newest first (fewer if fewer came)."""
    found = []
    for array in reversed(messages):
        for status in array.status:
            if name_part in status.name:
                found.append({kv.key: kv.value for kv in status.values} | {
                    '_level': status.level, '_message': status.message})
                if len(found) == count:
                    return found
    return found


def answer_to(messages, name_part: str, goal) -> dict | None:
    """The key/values of the newest status whose name contains ``name_part`` and that
    answers the goal_pose ``goal``: its ``goal_stamp`` (the state answers it) or
    ``refused_goal_stamp`` (refused at the door) is the goal's stamp
    (:mod:`nh_sim.nodes.goal_answers`). None while no status names it: a status about the
    goal before is never taken for its answer."""
    from nh_sim.nodes.goal_answers import stamp_text
    stamp = stamp_text(goal.header.stamp)
    for array in reversed(messages):
        for status in array.status:
            if name_part in status.name:
                values = {kv.key: kv.value for kv in status.values}
                if stamp in (values.get('goal_stamp'), values.get('refused_goal_stamp')):
                    return values | {'_level': status.level, '_message': status.message,
                                     '_stamp': array.header.stamp}
    return None


def wait_answer(probe, messages, name_part: str, goal, states, timeout: float, what: str,
                progress=None) -> dict:
    """Wait until the answer to the goal_pose ``goal`` (:func:`answer_to`) is in one of
    ``states``; that status."""
    def answered():
        answer = answer_to(messages, name_part, goal)
        return answer if answer is not None and answer.get('state') in states else None
    return probe.wait_for(answered, timeout, what, progress=progress)


class NodeProcess:
    """An executable of this package run as a user would, in its own process group."""

    def __init__(self, executable: str, *ros_args: str, cwd: Path = REPO) -> None:
        self.log = tempfile.NamedTemporaryFile(prefix=f'{executable}_', suffix='.log',
                                               delete=False)
        self.process = subprocess.Popen(
            [str(BIN / executable), '--ros-args', *ros_args],
            stdout=self.log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
            start_new_session=True, cwd=cwd)
        self._final_output = None
        self._interrupted = False

    def running(self) -> bool:
        return self.process.poll() is None

    def output(self) -> str:
        if self._final_output is not None:
            return self._final_output
        return Path(self.log.name).read_text(errors='replace')

    def interrupt(self) -> None:
        """SIGINT to the group (Ctrl-C) once, if it still runs; :meth:`stop` waits for the
        exit."""
        if not self._interrupted and self.process.poll() is None:
            os.killpg(self.process.pid, signal.SIGINT)
            self._interrupted = True

    def stop(self, timeout: float = 30.0) -> int:
        """SIGINT to the group (:meth:`interrupt`); if it does not exit in ``timeout``,
        SIGABRT (the executables' faulthandler writes every thread's stack to the output:
        where it hung), then SIGKILL. The exit code."""
        self.interrupt()
        try:
            self.process.wait(timeout)
        except subprocess.TimeoutExpired:
            os.killpg(self.process.pid, signal.SIGABRT)
            try:
                self.process.wait(5.0)
            except subprocess.TimeoutExpired:
                os.killpg(self.process.pid, signal.SIGKILL)
                self.process.wait(timeout)
        if not self.log.closed:
            self.log.close()
            self._final_output = self.output()
            os.unlink(self.log.name)
        return self.process.returncode


def stop_all(processes) -> list[int]:
    """Stop ``processes`` (NodeProcess) together: SIGINT to each, then each waited for
    (:meth:`NodeProcess.stop`); their exit codes, in order. Together, not one after the
    other: stopped one by one, 22 executables took 32 s and twice the CPU (every node
    still running rediscovers the graph at each departure), together 3 s. A node stuck
    in Fast DDS's participant deletion (eProsima/Fast-DDS#6513, rarer with many nodes
    stopped at once since teardown runs outside the GIL) exits after at most 10 s with the
    code it would have had (doc/interface.md)."""
    processes = list(processes)
    for process in processes:
        process.interrupt()
    return [process.stop() for process in processes]


def run_to_exit(executable: str, *ros_args: str, timeout: float = 30.0, cwd=None):
    """Run an executable that is expected to exit by itself (in ``cwd``, default this
    process's); (returncode, output)."""
    process = subprocess.Popen([str(BIN / executable), '--ros-args', *ros_args],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               stdin=subprocess.DEVNULL, start_new_session=True, text=True,
                               cwd=cwd)
    try:
        output, _ = process.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        output, _ = process.communicate()
        raise AssertionError(f'{executable} did not exit within {timeout} s:\n{output}')
    return process.returncode, output


def started(executable: str, namespace: str, **parameters):
    """Start ``executable`` under ``namespace`` with ``-p name:=value`` parameters."""
    args = ['-r', f'__ns:={namespace}']
    for name, value in parameters.items():
        text = str(value).lower() if isinstance(value, bool) else str(value)
        args += ['-p', f'{name}:={text}']
    return NodeProcess(executable, *args)


_last_goal_stamp = 0


def goal_msg(x, y, yaw=0.0, frame='odom', quaternion=None):
    """A goal_pose as RViz sends it: (x, y) and the heading ``yaw`` (or ``quaternion``
    (x, y, z, w) as given) in ``frame``, stamped with the wall clock's now (later than
    every goal made before: its stamp names it in the controller's answer, see
    :func:`answer_to`)."""
    global _last_goal_stamp
    from geometry_msgs.msg import PoseStamped
    msg = PoseStamped()
    _last_goal_stamp = max(time.time_ns(), _last_goal_stamp + 1)
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(_last_goal_stamp, 1_000_000_000)
    msg.header.frame_id = frame
    msg.pose.position.x, msg.pose.position.y = x, y
    q = msg.pose.orientation
    q.x, q.y, q.z, q.w = quaternion or (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))
    return msg


def stamp_seconds(msg) -> float:
    return msg.header.stamp.sec + 1e-9 * msg.header.stamp.nanosec


def stamp_ns(msg) -> int:
    """The header stamp in integer nanoseconds (exact: for comparing stamps)."""
    return msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec


def newest_stamp(messages) -> int:
    """The stamp (ns) of the newest of ``messages`` (one publisher's, in order), -1 if none."""
    return stamp_ns(messages[-1]) if messages else -1


def shipped_parameters(executable: str, file: str | None = None) -> dict:
    """The ``ros__parameters`` of config/<file or executable>.yaml, whose one key is the
    wildcard ``/**/<executable>`` (the file applies in any namespace)."""
    import yaml
    document = yaml.safe_load((REPO / 'config' / f'{file or executable}.yaml').read_text())
    assert list(document) == [f'/**/{executable}'], list(document)
    return document[f'/**/{executable}']['ros__parameters']
