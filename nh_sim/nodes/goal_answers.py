"""Which goal a controller's status answers (doc/interface.md, "Statuses name their goal").

A controller publishes its state on ``/diagnostics`` again and again (on every change and
once a second): a client that sends a goal and takes the first ``arrived`` it sees can read
the answer to the goal before. So every ``goal_pose`` a controller receives gets the next
sequence number (1, 2, ...; taken or refused alike), and its status carries, beside the
state:

* ``goal_sequence``, ``goal_stamp``: the number and the header stamp of the goal the state
  answers (the one taken last; 0 and '' before any);
* ``refused_goal_sequence``, ``refused_goal_stamp``, ``refused_goal_reason``: the last goal
  refused at the door (malformed, in another frame), which left the goal in force as it was.

A client stamps its goals (as RViz's "2D Goal Pose" does, with the clock's now) and waits
for a status whose ``goal_stamp`` (or ``refused_goal_stamp``) is its own; the sequence
number tells goals of one stamp apart. Stamps are written exactly, ``sec.nanosec`` with
nine digits of nanoseconds.
"""

from __future__ import annotations

import dataclasses


def stamp_text(stamp) -> str:
    """A ``builtin_interfaces/Time`` written exactly: ``sec.nanosec`` (nine digits)."""
    return f'{stamp.sec}.{stamp.nanosec:09d}'


@dataclasses.dataclass(frozen=True)
class GoalIdentity:
    """One received goal: its sequence number and header stamp (:func:`stamp_text`)."""

    sequence: int = 0
    stamp: str = ''


class GoalAnswers:
    """The identities a controller's status names: the goal its state answers and the last
    goal it refused at the door."""

    def __init__(self) -> None:
        self.received = 0
        self.answering = GoalIdentity()
        self.refused = GoalIdentity()
        self.refused_reason = ''

    def receive(self, msg) -> GoalIdentity:
        """A ``goal_pose`` came: its identity (the next sequence number, its stamp)."""
        self.received += 1
        return GoalIdentity(self.received, stamp_text(msg.header.stamp))

    def take(self, goal: GoalIdentity) -> None:
        """The state from now on answers ``goal``."""
        self.answering = goal

    def refuse(self, goal: GoalIdentity, reason: str) -> None:
        """``goal`` was refused without replacing the goal in force."""
        self.refused, self.refused_reason = goal, reason

    def report(self) -> dict[str, str]:
        """The status's key/values."""
        return {'goal_sequence': str(self.answering.sequence),
                'goal_stamp': self.answering.stamp,
                'refused_goal_sequence': str(self.refused.sequence),
                'refused_goal_stamp': self.refused.stamp,
                'refused_goal_reason': self.refused_reason}
