"""A controller's answers as effort plans on ``effort_plan`` (:mod:`nh_sim.effort_plan`):
when to send one, the plan itself (:func:`~nh_sim.control.closed_loop.predict_plan`) and
the plan sent last, which the next one keeps in flight. Shared by the stabiliser and the
gait planner; doc/plant.md, Effort plans."""

from __future__ import annotations

from trajectory_msgs.msg import JointTrajectory

from nh_sim.control.closed_loop import predict_plan
from nh_sim.nodes import msgs
from nh_sim.nodes.lateness import Lateness
from nh_sim.nodes.sim_node import QOS


class PlanAnswers:
    """Effort plans of the inputs ``input_names``, their horizon from ``lateness``."""

    def __init__(self, node, input_names, lateness: Lateness) -> None:
        self._publisher = node.create_publisher(JointTrajectory, 'effort_plan', QOS)
        self._names, self._lateness = tuple(input_names), lateness
        self._sent = None  # (stamp in ns, efforts): the answer sent last, if it was a plan
        self.count = 0     # plans sent

    def points(self, horizon: float) -> int:
        """Points of the answer due now: 1 (an effort) unless :meth:`Lateness.plan_points`
        asks for a plan and the plant subscribes ``effort_plan``."""
        points = self._lateness.plan_points(horizon)
        return points if points > 1 and self._publisher.get_subscription_count() else 1

    def send(self, model, answer, state, stamp: int, points: int):
        """Publish the plan answering ``state`` of ``stamp`` (``answer(stamp_ns, state)``
        the controller's answer); (its efforts, its horizon in s)."""
        period_ns = round(self._lateness.period * 1e9)
        efforts = predict_plan(model, answer, state, stamp, period_ns, points, self._sent,
                               self._lateness.in_flight)
        self._publisher.publish(msgs.plan_msg(self._names, stamp,
                                              [k * period_ns for k in range(points)], efforts))
        self.count += 1
        self._sent = (stamp, efforts)
        return efforts, (points - 1) * period_ns * 1e-9

    def heard(self) -> bool:
        return self._publisher.get_subscription_count() > 0

    def forget(self) -> None:
        """The answer sent was an effort, or a new run began: no plan is in flight."""
        self._sent = None
