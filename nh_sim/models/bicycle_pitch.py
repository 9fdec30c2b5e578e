"""The Whipple bicycle's pitch at a roll and steer: the root of its holonomic constraint.

The front wheel touches the ground: the height f(q) of its contact point (the rim point
lowest along the gravity) is 0. That fixes the rear frame's pitch θ given the roll φ and
the steer δ; it is solved by Newton's iteration θ ← θ − f/(∂f/∂θ) on the residual and the
Jacobian generated from the declaration
(:data:`nh_sim.mechanics.systems.WHIPPLE_BICYCLE`, the closure ``holonomic`` of
``nh_sim/models/generated/whipple_bicycle_linear.py``), to the rounding of f, so that the
nonlinear model keeps the constraint exactly rather than only its derivative.
:func:`newton` is written for Python and numba alike (the compiled rates of
:meth:`nh_sim.models.bicycle.WhippleBicycle.compiled_coordinates`).
"""

from __future__ import annotations

import math

from nh_sim.models.bicycle_linear import DEFAULTS, problem
from nh_sim.models.generated import whipple_bicycle_linear as _generated

ITERATIONS = 30
STEP_TOLERANCE = 1e-13  # rad: Newton converges quadratically, so the next step is ~1e-26


class PitchSolver:
    """pitch(roll, steer, guess) at one (validated) parameter set."""

    def __init__(self, **values: float) -> None:
        parameters = {**DEFAULTS, **values}
        reason = problem(parameters)
        if reason is not None:
            raise ValueError(reason)
        self._constraint = _generated.holonomic(**parameters)
        self._newton = newton(self._constraint)

    def residual(self, roll: float, steer: float, pitch: float) -> tuple[float, float]:
        """(f, ∂f/∂θ): the front contact's height (m, z down) and its pitch derivative."""
        (height,), ((slope,),) = self._constraint((0.0, 0.0, 0.0, roll, pitch, steer, 0.0, 0.0))
        return height, slope

    def pitch(self, roll: float, steer: float, guess: float = 0.0) -> float:
        """θ with f(φ, θ, δ) = 0, from ``guess`` (the last step's pitch at run time)."""
        pitch = self._newton(roll, steer, guess)
        if math.isnan(pitch):
            raise ValueError(f'the front wheel cannot touch the ground at roll {roll} rad, '
                             f'steer {steer} rad: no pitch found from {guess} rad')
        return pitch


def newton(constraint):
    """pitch(roll, steer, guess): Newton's iteration θ ← θ − f/(∂f/∂θ) on the generated
    ``constraint`` from ``guess`` to a step of at most STEP_TOLERANCE; NaN if it does not
    get there in ITERATIONS (or meets a flat or non-finite residual)."""
    def pitch(roll, steer, guess):
        value = guess
        for _ in range(ITERATIONS):
            (height,), ((slope,),) = constraint((0.0, 0.0, 0.0, roll, value, steer, 0.0, 0.0))
            if slope == 0.0 or not abs(height) < math.inf:
                break
            step = height / slope
            value -= step
            if abs(step) <= STEP_TOLERANCE:
                return value
        return math.nan
    return pitch
