"""Conversions between model states/commands and ROS messages, and command checks.

Every check returns ``(value, None)`` for a good command or ``(None, reason)``
for a bad one; the node counts and logs the reason and keeps its state.
"""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState

from nh_sim.models.base import Outputs

TWIST_FIELDS = ('linear.x', 'linear.y', 'linear.z', 'angular.x', 'angular.y', 'angular.z')


def time_msg(seconds: float) -> Time:
    """A ``builtin_interfaces/Time`` for a non-negative time in seconds."""
    nanoseconds = int(round(seconds * 1e9))
    return Time(sec=nanoseconds // 1_000_000_000, nanosec=nanoseconds % 1_000_000_000)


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


def odometry_template(frame_id: str, child_frame_id: str,
                      pose_covariance_diagonal: Sequence[float],
                      twist_covariance_diagonal: Sequence[float]) -> Odometry:
    """An Odometry with the parts that rarely change: frames and covariances."""
    msg = Odometry()
    msg.header.frame_id = frame_id
    msg.child_frame_id = child_frame_id
    msg.pose.covariance = _diagonal_covariance(pose_covariance_diagonal)
    msg.twist.covariance = _diagonal_covariance(twist_covariance_diagonal)
    return msg


def fill_odometry(msg: Odometry, outputs: Outputs, stamp: Time) -> None:
    """Write the stamp, pose and twist of ``outputs`` into ``msg`` (reused every publish)."""
    msg.header.stamp = stamp
    pose = msg.pose.pose
    pose.position.x, pose.position.y, pose.position.z = outputs.position
    (pose.orientation.w, pose.orientation.x,
     pose.orientation.y, pose.orientation.z) = outputs.orientation
    twist = msg.twist.twist
    twist.linear.x, twist.linear.y, twist.linear.z = outputs.linear_velocity
    twist.angular.x, twist.angular.y, twist.angular.z = outputs.angular_velocity


def joint_state(outputs: Outputs, efforts: Sequence[float], names: Sequence[str],
                stamp: Time, msg: JointState | None = None) -> JointState:
    """``sensor_msgs/JointState`` of ``outputs``; fills ``msg`` when given (reuse)."""
    if msg is None:
        msg = JointState()
        msg.name = list(names)
    msg.header.stamp = stamp
    msg.position = list(outputs.joint_positions)
    msg.velocity = list(outputs.joint_velocities)
    msg.effort = list(efforts)
    return msg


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
