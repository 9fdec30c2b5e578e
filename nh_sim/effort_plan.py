"""Effort plans: the efforts of the coming instants, stamped, each applied at its instant.

A controller that answers the measurement of stamp s late (beside a simulator that runs
free, faster than real time, on a loaded machine: :mod:`nh_sim.nodes.lateness`) leaves
the plant on its previous effort for as long as it is late: an answer cannot act at an
instant that has passed. An effort plan says instead what the effort is to be at each of
the instants s + t_k to come (t_0 = 0 < t_1 < …): the controller's own answers at its
next measurements, predicted over its model of the plant
(:func:`nh_sim.control.closed_loop.predict_answers`). The simulator applies point k from
the first of its publish instants at or after s + t_k, whenever the plan came — a plan
that arrives late starts at the point of the instant it arrives at — and holds the last
point after the end, until the next plan or command (and ``cmd_vel_timeout`` after the
end of the plan). Over topics a plan is a ``trajectory_msgs/JointTrajectory`` on
``effort_plan`` (header stamp s, ``points[k].effort`` at ``time_from_start`` t_k; ROS 2
control's trajectory message, its efforts only).
"""

from __future__ import annotations

import bisect
import dataclasses

import numpy as np

TOLERANCE_NS = 1  # a point at s + t_k acts at a publish instant at most this much before it


@dataclasses.dataclass(frozen=True)
class EffortPlan:
    """Efforts ``efforts[k]`` (one row per point, one column per input) from the instant
    ``start_ns + offsets_ns[k]`` (integer nanoseconds of simulation time) on."""

    start_ns: int
    offsets_ns: tuple[int, ...]
    efforts: np.ndarray

    def index_at(self, now_ns: int) -> int:
        """The point in force at ``now_ns``: the last one due by then (the first one
        before the plan's start)."""
        return max(0, bisect.bisect_right(self.offsets_ns,
                                          now_ns - self.start_ns + TOLERANCE_NS) - 1)

    def at(self, now_ns: int) -> np.ndarray:
        return self.efforts[self.index_at(now_ns)]

    @property
    def end_ns(self) -> int:
        """The instant of the last point."""
        return self.start_ns + self.offsets_ns[-1]
