"""What a goal or an odometry message must be for a planner to take it (the planner, the
car planner and the gait planner check theirs here): a finite pose within
:data:`POSITION_BOUND`, a quaternion with a yaw, the odometry's frame. Plain functions on
message fields, without the steering's imports (the gait planner's start needs no
scipy.optimize).
"""

from __future__ import annotations

import math

import numpy as np
from geometry_msgs.msg import PoseStamped

POSITION_BOUND = 1e6   # m: goals and odometry with |x| or |y| beyond are refused


def yaw_of(q) -> float | str:
    """The yaw of a quaternion message, normalised first; or (a str) why it has none.

    Scaled by its largest component before the norm, so no square overflows.
    """
    components = np.array([q.w, q.x, q.y, q.z], dtype=float)
    if not np.all(np.isfinite(components)):
        return 'non-finite orientation'
    largest = np.max(np.abs(components))
    if largest == 0.0:
        return 'zero orientation quaternion'
    scaled = components / largest
    w, x, y, z = scaled / np.linalg.norm(scaled)
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def pose_problem(x: float, y: float, yaw) -> str | None:
    if isinstance(yaw, str):
        return yaw
    if not (math.isfinite(x) and math.isfinite(y)):
        return 'non-finite position'
    if max(abs(x), abs(y)) > POSITION_BOUND:
        return f'position ({x:.6g}, {y:.6g}) beyond |x|, |y| <= {POSITION_BOUND:g} m'
    return None


def point_problem(x: float, y: float, z: float) -> str | None:
    """Why (x, y, z) cannot be a pose of the Heisenberg system, or None."""
    if not all(math.isfinite(v) for v in (x, y, z)):
        return 'non-finite position'
    if max(abs(x), abs(y), abs(z)) > POSITION_BOUND:
        return f'position ({x:.6g}, {y:.6g}, {z:.6g}) beyond {POSITION_BOUND:g} m'
    return None


def goal_problem(msg: PoseStamped, frame_id: str, yaw=0.0) -> str | None:
    """Why the goal_pose ``msg`` (with ``yaw``, :func:`yaw_of` its orientation where that
    counts) cannot be taken: a :func:`pose_problem`, or a frame other than ``frame_id``."""
    position = msg.pose.position
    problem = pose_problem(position.x, position.y, yaw)
    if problem is None and msg.header.frame_id != frame_id:
        problem = f"frame '{msg.header.frame_id}': goals must be in '{frame_id}'"
    return problem
