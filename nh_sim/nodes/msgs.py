"""Conversions between model states/commands and ROS messages, and command checks.

Every check returns ``(value, None)`` for a good command or ``(None, reason)``
for a bad one; the node counts and logs the reason and keeps its state.
"""

from __future__ import annotations

import math
import struct
from typing import Sequence

import numpy as np
from builtin_interfaces.msg import Duration, Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import Pose, PoseArray
from nav_msgs.msg import Odometry
from rclpy.serialization import serialize_message
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from nh_sim.effort_plan import EffortPlan
from nh_sim.models.base import Outputs

TWIST_FIELDS = ('linear.x', 'linear.y', 'linear.z', 'angular.x', 'angular.y', 'angular.z')


def stamp_parts(seconds: float) -> tuple[int, int]:
    """(sec, nanosec) of a non-negative time in seconds, rounded to the nanosecond."""
    return divmod(int(round(seconds * 1e9)), 1_000_000_000)


def time_msg(seconds: float) -> Time:
    """A ``builtin_interfaces/Time`` for a non-negative time in seconds."""
    sec, nanosec = stamp_parts(seconds)
    return Time(sec=sec, nanosec=nanosec)


def pose_array(frame_id: str, stamp: Time, poses) -> PoseArray:
    """A ``geometry_msgs/PoseArray`` of planar poses (x, y, yaw) in ``frame_id``."""
    msg = PoseArray()
    msg.header.frame_id, msg.header.stamp = frame_id, stamp
    for x, y, yaw in poses:
        pose = Pose()
        pose.position.x, pose.position.y = float(x), float(y)
        pose.orientation.w, pose.orientation.z = math.cos(0.5 * yaw), math.sin(0.5 * yaw)
        msg.poses.append(pose)
    return msg


def twist_to_input(twist, fields: Sequence[str]):
    """The kinematic input vector from a ``geometry_msgs/Twist``.

    ``fields`` are the components the model realises; all six must be finite
    and every other component must be exactly zero.
    """
    values = {
        'linear.x': twist.linear.x, 'linear.y': twist.linear.y, 'linear.z': twist.linear.z,
        'angular.x': twist.angular.x, 'angular.y': twist.angular.y,
        'angular.z': twist.angular.z,
    }
    bad = [name for name in TWIST_FIELDS if not math.isfinite(values[name])]
    if bad:
        return None, f'non-finite cmd_vel component(s) {bad}'
    unrealisable = [name for name in TWIST_FIELDS if name not in fields and values[name] != 0.0]
    if unrealisable:
        return None, (f'cmd_vel component(s) {unrealisable} cannot be realised by this '
                      f'vehicle (only {list(fields)}); they must be zero')
    return np.array([values[name] for name in fields]), None


def efforts_to_input(data: Sequence[float], joints: Sequence[str]):
    """The effort vector from ``std_msgs/Float64MultiArray.data`` in the order ``joints``."""
    efforts = np.asarray(data, dtype=float)
    if efforts.shape != (len(joints),):
        return None, (f'effort_cmd needs {len(joints)} value(s) for {list(joints)}, '
                      f'got {efforts.size}')
    if not np.all(np.isfinite(efforts)):
        return None, 'non-finite effort_cmd value(s)'
    return efforts, None



MAX_PLAN_POINTS = 10_000  # an effort plan longer than this is refused


def plan_to_input(msg, joints: Sequence[str]):
    """The :class:`~nh_sim.effort_plan.EffortPlan` of a ``trajectory_msgs/JointTrajectory``
    on ``effort_plan``: ``joint_names`` the actuated ``joints`` in any order, every point
    with one finite effort per joint (its positions, velocities and accelerations are not
    used and must be empty), ``time_from_start`` non-negative and strictly increasing,
    the header stamp non-negative."""
    names = list(msg.joint_names)
    if sorted(names) != sorted(joints):
        return None, f'effort_plan joint_names must be {list(joints)} (any order), got {names}'
    if not 0 < len(msg.points) <= MAX_PLAN_POINTS:
        return None, f'effort_plan needs 1 to {MAX_PLAN_POINTS} points, got {len(msg.points)}'
    start = stamp_ns(msg)
    if start < 0:
        return None, 'effort_plan header stamp is negative'
    order = [names.index(name) for name in joints]
    offsets, efforts = [], []
    for k, point in enumerate(msg.points):
        if len(point.positions) or len(point.velocities) or len(point.accelerations):
            return None, f'effort_plan point {k} has positions, velocities or accelerations'
        if len(point.effort) != len(names):
            return None, (f'effort_plan point {k} needs {len(names)} effort(s), '
                          f'got {len(point.effort)}')
        offset = point.time_from_start.sec * 1_000_000_000 + point.time_from_start.nanosec
        if offset < 0 or (offsets and offset <= offsets[-1]):
            return None, (f'effort_plan point {k}: time_from_start must be non-negative and '
                          f'increasing')
        offsets.append(offset)
        efforts.append([point.effort[i] for i in order])
    efforts = np.array(efforts, dtype=float)
    if not np.all(np.isfinite(efforts)):
        return None, 'non-finite effort_plan value(s)'
    return EffortPlan(start, tuple(offsets), efforts), None


def plan_msg(joints: Sequence[str], start_ns: int, offsets_ns, efforts) -> JointTrajectory:
    """The ``trajectory_msgs/JointTrajectory`` of a plan (:func:`plan_to_input`'s inverse)."""
    msg = JointTrajectory(joint_names=list(joints))
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(start_ns, 1_000_000_000)
    for offset, effort in zip(offsets_ns, efforts):
        sec, nanosec = divmod(int(offset), 1_000_000_000)
        msg.points.append(JointTrajectoryPoint(
            effort=[float(u) for u in effort], time_from_start=Duration(sec=sec, nanosec=nanosec)))
    return msg

class Serialised:
    """A message serialised once (CDR) whose header stamp and float64 fields are then
    written in place: what rclpy publishes for a message, without converting the message
    every time (rclpy publishes ``bytes`` as a serialised message; bench/node_speed.py
    measures the difference). Each group of fields is contiguous in the CDR (a
    ``geometry_msgs/Pose``, a ``float64[]``); its offset is found once by serialising
    the template with distinct sentinel values in it."""

    def __init__(self, msg, stamp_of, groups) -> None:
        """``stamp_of(msg)`` is the ``builtin_interfaces/Time`` to patch; ``groups`` are
        (name, number of doubles, setter(msg, values)) in any order."""
        stamp = stamp_of(msg)
        stamp.sec, stamp.nanosec = _SENTINEL_STAMP
        sentinels = iter(range(sum(n for _, n, _ in groups)))
        values = {name: [_sentinel(next(sentinels)) for _ in range(n)]
                  for name, n, _ in groups}
        for name, _, setter in groups:
            setter(msg, values[name])
        data = bytearray(serialize_message(msg))
        if data[1] != 1:  # the encapsulation says the CDR is little-endian
            raise RuntimeError('serialize_message did not write little-endian CDR')
        self._data = data
        self._stamp_at = _offset(data, _STAMP.pack(*_SENTINEL_STAMP))
        self._groups = {name: (struct.Struct(f'<{n}d'), _offset(
            data, struct.pack(f'<{n}d', *values[name]))) for name, n, _ in groups}

    def fill(self, stamp: tuple[int, int], **values) -> bytes:
        """The message's bytes with ``stamp`` (sec, nanosec) and the groups in ``values``
        (others keep their last values)."""
        data = self._data
        _STAMP.pack_into(data, self._stamp_at, *stamp)
        for name, group in values.items():
            layout, at = self._groups[name]
            layout.pack_into(data, at, *group)
        return bytes(data)


_STAMP = struct.Struct('<iI')
_SENTINEL_STAMP = (0x5EC0DE01, 0x1AB0DE02)


def _sentinel(k: int) -> float:
    """The k-th sentinel double (k < 4000): its bytes end in 85 70, not UTF-8 after the
    ASCII byte before them, so no string field (frame id, joint name) can contain one;
    nor the stamp's 01 de c0 5e (c0 is never UTF-8)."""
    return math.ldexp(1.0 + (k + 1) / 4096 + 1 / 3, 777)


def _offset(data: bytearray, pattern: bytes) -> int:
    if data.count(pattern) != 1:
        raise RuntimeError('a sentinel of a serialised template is not unique')
    return data.find(pattern)


def _set_pose(msg: Odometry, values) -> None:
    pose = msg.pose.pose
    pose.position.x, pose.position.y, pose.position.z = values[:3]
    pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w = values[3:]


def _set_twist(msg: Odometry, values) -> None:
    twist = msg.twist.twist
    twist.linear.x, twist.linear.y, twist.linear.z = values[:3]
    twist.angular.x, twist.angular.y, twist.angular.z = values[3:]


class OdometryBytes:
    """``nav_msgs/Odometry`` in ``frame_id`` / ``child_frame_id``, serialised once; each
    publish writes the stamp, pose and body twist (and covariances, when given)."""

    def __init__(self, frame_id: str, child_frame_id: str,
                 pose_covariance_diagonal: Sequence[float],
                 twist_covariance_diagonal: Sequence[float]) -> None:
        msg = Odometry()
        msg.header.frame_id = frame_id
        msg.child_frame_id = child_frame_id
        self._cdr = Serialised(msg, lambda m: m.header.stamp, (
            ('pose', 7, _set_pose), ('twist', 6, _set_twist),
            ('pose_covariance', 36, lambda m, v: setattr(m.pose, 'covariance', v)),
            ('twist_covariance', 36, lambda m, v: setattr(m.twist, 'covariance', v))))
        self._cdr.fill((0, 0), pose_covariance=_diagonal_covariance(pose_covariance_diagonal),
                       twist_covariance=_diagonal_covariance(twist_covariance_diagonal))

    def fill(self, outputs: Outputs, stamp: tuple[int, int], covariances=None) -> bytes:
        """The bytes of the odometry of ``outputs`` at ``stamp`` (sec, nanosec); with
        ``covariances`` (pose, twist: 36 values each) those too, from then on."""
        w, x, y, z = outputs.orientation
        pose = (*outputs.position, x, y, z, w)
        twist = (*outputs.linear_velocity, *outputs.angular_velocity)
        if covariances is None:
            return self._cdr.fill(stamp, pose=pose, twist=twist)
        return self._cdr.fill(stamp, pose=pose, twist=twist, pose_covariance=covariances[0],
                              twist_covariance=covariances[1])


class JointStateBytes:
    """``sensor_msgs/JointState`` of the joints ``names``, serialised once; each publish
    writes the stamp, positions, velocities and efforts."""

    def __init__(self, names: Sequence[str]) -> None:
        n = len(names)
        self._cdr = Serialised(JointState(name=list(names)), lambda m: m.header.stamp, (
            ('position', n, lambda m, v: setattr(m, 'position', v)),
            ('velocity', n, lambda m, v: setattr(m, 'velocity', v)),
            ('effort', n, lambda m, v: setattr(m, 'effort', v))))

    def fill(self, outputs: Outputs, efforts: Sequence[float], stamp: tuple[int, int]) -> bytes:
        return self._cdr.fill(stamp, position=outputs.joint_positions,
                              velocity=outputs.joint_velocities, effort=efforts)


def clock_bytes() -> Serialised:
    """``rosgraph_msgs/Clock`` serialised once: ``fill(stamp)`` gives its bytes."""
    return Serialised(Clock(), lambda m: m.clock, ())


def _diagonal_covariance(diagonal: Sequence[float]) -> np.ndarray:
    covariance = np.zeros(36)
    covariance[::7] = diagonal
    return covariance


def diagnostic_array(status: DiagnosticStatus, values: dict, stamp: Time) -> DiagnosticArray:
    """``status`` with ``values`` (str to str) as its key/values, alone in an array stamped
    ``stamp``: what every node publishes on /diagnostics."""
    status.values = [KeyValue(key=k, value=v) for k, v in values.items()]
    array = DiagnosticArray(status=[status])
    array.header.stamp = stamp
    return array


def stamp_ns(msg) -> int:
    """The header stamp of ``msg`` in integer nanoseconds."""
    return msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec


def joint_values(msg: JointState, names) -> tuple[list | None, str | None]:
    """([(position, velocity) of each joint in ``names``], None) or (None, why not)."""
    if not len(msg.position) == len(msg.velocity) == len(msg.name):
        return None, (f'joint_states needs one position and one velocity per name '
                      f'({len(msg.name)} names, {len(msg.position)} positions, '
                      f'{len(msg.velocity)} velocities)')
    joints = dict(zip(msg.name, zip(msg.position, msg.velocity)))
    missing = [name for name in names if name not in joints]
    if missing:
        return None, f'joint_states lacks the joint(s) {missing} of the plant'
    return [joints[name] for name in names], None
