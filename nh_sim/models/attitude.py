"""Models generated from a declaration with attitudes (:mod:`nh_sim.mechanics.attitude`).

The generated fused RK4 step advances the state (for a module generated without fused
steps, the generic RK4 and pairs over its generated rates); ``constrain`` then projects each
attitude quaternion back onto the unit sphere (the flow keeps |P| = 1, the projection
removes the integrator's O(dt⁵) drift of a step).
"""

from __future__ import annotations

import math

import numpy as np

from nh_sim.compiled import compilable
from nh_sim.integrators import PAIRS, rk4_step_floats
from nh_sim.models.declared import DeclaredModel

ATTITUDE_TOLERANCE = 1e-6  # | |P| − 1 | of a state given to the simulator


def unit_quaternion(start: int):
    """project(x) -> the float tuple x with its quaternion x[start:start + 4] normalised
    (compilable: numba compiles it unchanged)."""
    end = start + 4  # (slice bounds numba takes as constants: names, not expressions)

    def project(x):
        w, a, b, c = x[start], x[start + 1], x[start + 2], x[start + 3]
        scale = 1.0 / math.sqrt(w * w + a * a + b * b + c * c)
        return x[:start] + (w * scale, a * scale, b * scale, c * scale) + x[end:]
    return compilable(project)


class AttitudeModel(DeclaredModel):
    """A :class:`~nh_sim.models.declared.DeclaredModel` whose declaration has attitudes."""

    generated_functions = ('rates', 'rates_batch', 'energy')

    def default_state(self):
        state = np.zeros(len(self.state_names))
        for part in self.declaration.quaternion_slices():
            state[part.start] = 1.0
        return state

    def _float_field(self):
        """f(t, x, u) of the dynamic mode on float lists: the generated closure itself (no
        batch dispatch: what the generic steps of a module without fused ones call)."""
        rates = self._equations.rates
        return lambda t, x, u: rates(x, u)

    def stepper(self, mode, dt):
        if mode == 'dynamic' and hasattr(self.generated, 'rk4_step'):
            return compilable(self.generated.rk4_step(*self._bound, float(dt)))
        if mode == 'dynamic':  # a module generated without fused steps: RK4 over its rates
            field, dt = self._float_field(), float(dt)
            return lambda t, x, u: rk4_step_floats(field, t, x, u, dt)
        return super().stepper(mode, dt)

    def pair(self, mode, rtol, atol, method='dopri5'):
        """The generated fused pair where the module has it (the declaration's ``fused``);
        a generic pair over the generated rates otherwise."""
        if mode == 'dynamic' and not hasattr(self.generated, f'{method}_pair'):
            return PAIRS[method](self._float_field(), rtol, atol)
        return super().pair(mode, rtol, atol, method)

    def __init__(self, **values: float) -> None:
        super().__init__(**values)
        object.__setattr__(self, '_projections', tuple(
            unit_quaternion(part.start) for part in self.declaration.quaternion_slices()))

    def constrain(self, mode, t, x, command):
        """The state with each quaternion normalised, as a tuple of floats (the hot path)."""
        state = tuple(x) if type(x) in (list, tuple) else tuple(float(v) for v in x)
        for project in self._projections:
            state = project(state)
        return state

    def projection(self, mode):
        """The normalisation of a single attitude's quaternion and the generated rates
        (several attitudes: None, normalised in Python)."""
        if mode != 'dynamic' or len(self._projections) != 1 \
                or type(self).constrain is not AttitudeModel.constrain:
            return None
        return self._projections[0], compilable(self._equations.rates)

    def state_problem(self, x):
        reason = super().state_problem(x)
        if reason is None and any(not abs(np.linalg.norm(x[part]) - 1.0) < ATTITUDE_TOLERANCE
                                  for part in self.declaration.quaternion_slices()):
            return 'an attitude quaternion (w, x, y, z) must have unit norm'
        return reason
