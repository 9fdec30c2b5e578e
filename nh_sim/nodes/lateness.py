"""How late a controller's answers are, measured on the stamps it sees.

A controller answers a measurement of stamp s; the next stamp it sees, s', came while it
was computing (its subscriptions keep only the newest message), so s' − s is the stamp
time its answer took to go out, in whole publish periods. The smallest such gap is the
publish period itself (an answer in time); the excess of a gap over it is the
**lateness** of that answer: the stamp time for which the plant ran on the previous
command. It is 0 in lock-step and for a controller that keeps up, and grows with the
wall time an answer takes × the simulator's real-time factor. A controller is **not
keeping up** when the mean lateness of its last :data:`WINDOW` answers exceeds its bound:
one slow answer (a cycle's choice, a hiccup of the machine) is a disturbance its feedback
absorbs, a run of them is a delay in the loop.

An answer that is an effort plan (:mod:`nh_sim.effort_plan`) of horizon h defines the
effort up to h after its stamp, so a late answer after it is late only by what the plan
did not cover: answer a (lateness L_a) comes into force L_{a-1} + L_a after the last point
of plan a − 1 was due less h_{a-1}, its **uncovered** lateness max(0, L_{a-1} + L_a −
h_{a-1}) (L_a itself after an answer that was no plan). Keeping up is judged on that.
"""

from __future__ import annotations

import math
from collections import deque

WINDOW = 10  # answers


class Lateness:
    """The lateness of the last answer, its peak, and whether it exceeds ``bound`` (s)."""

    def __init__(self, bound: float) -> None:
        self.bound = bound
        self.period = math.inf   # the smallest gap seen (s of stamp time)
        self.last = 0.0          # the lateness of the last answer measured (s)
        self.peak = 0.0
        self.late_answers = 0    # answers later than bound (uncovered)
        self._recent = deque(maxlen=WINDOW)
        self._uncovered = deque(maxlen=WINDOW)
        self._answered = None    # the stamp answered last, until the next one is seen (ns)
        self._horizon = 0.0      # the horizon of that answer's plan (s; 0: no plan)
        self._before = (0.0, 0.0)  # (lateness, plan horizon) of the answer measured before

    def answered(self, stamp_ns: int, horizon: float = 0.0) -> None:
        """An answer to ``stamp_ns`` went out: a plan of ``horizon`` (s), 0 for an effort."""
        self._answered, self._horizon = stamp_ns, horizon

    def restart(self) -> None:
        """A new run (an older stamp): gaps are measured afresh."""
        self._answered = None

    def seen(self, stamp_ns: int) -> float:
        """A measurement of ``stamp_ns`` came: the lateness of the answer before it (s)."""
        if self._answered is not None and stamp_ns > self._answered:
            gap = (stamp_ns - self._answered) * 1e-9
            self.period = min(self.period, gap)
            self.last = gap - self.period
            self.peak = max(self.peak, self.last)
            lateness, horizon = self._before
            uncovered = max(0.0, lateness + self.last - horizon) if horizon else self.last
            self.late_answers += uncovered > self.bound
            self._recent.append(self.last)
            self._uncovered.append(uncovered)
            self._before = (self.last, self._horizon)
            self._answered = None
        return self.last

    @property
    def mean(self) -> float:
        """The mean lateness of the last :data:`WINDOW` answers (s)."""
        return sum(self._recent) / len(self._recent) if self._recent else 0.0

    @property
    def recent_peak(self) -> float:
        """The largest lateness of the last :data:`WINDOW` answers (s)."""
        return max(self._recent, default=0.0)

    @property
    def uncovered(self) -> float:
        """The mean uncovered lateness of the last :data:`WINDOW` answers (s)."""
        return sum(self._uncovered) / len(self._uncovered) if self._uncovered else 0.0

    @property
    def recent_uncovered_peak(self) -> float:
        """The largest uncovered lateness of the last :data:`WINDOW` answers (s)."""
        return max(self._uncovered, default=0.0)

    def plan_points(self, horizon: float) -> int:
        """The points of an effort plan of ``horizon`` (s) to answer with, one per publish
        period: 1 (an effort) for no horizon, or before any answer of the run came late
        (lock-step, a controller that keeps up)."""
        if horizon <= 0 or not self.peak or not math.isfinite(self.period):
            return 1
        return 1 + math.ceil(horizon / self.period - 1e-9)

    @property
    def in_flight(self) -> int:
        """Publish periods a plan sent now is expected to come into force late: the recent
        peak lateness (:func:`~nh_sim.control.closed_loop.predict_plan`)."""
        return math.ceil(self.recent_peak / self.period - 1e-6) if self.recent_peak else 0

    @property
    def delay(self) -> float:
        """The estimated stamp time from a measurement to its answer's effect (s): the mean
        lateness and half a period (a gap is whole periods), 0 while answers are in time."""
        return self.mean + self.period / 2 if self.mean > 0.0 else 0.0

    @property
    def keeping_up(self) -> bool:
        return self.uncovered <= self.bound

    def report(self) -> dict[str, str]:
        """The diagnostics' key/values."""
        return {'lateness': f'{self.last:.6g}', 'mean_lateness': f'{self.mean:.6g}',
                'peak_lateness': f'{self.peak:.6g}',
                'mean_uncovered_lateness': f'{self.uncovered:.6g}',
                'late_answers': str(self.late_answers), 'max_lateness': f'{self.bound:g}',
                'keeping_up': str(self.keeping_up)}
