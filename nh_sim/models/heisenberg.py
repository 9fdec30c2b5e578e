"""The Heisenberg system (Bloch, Nonholonomic Mechanics and Control, §1.8).

A unit mass in R³, L = ½ (x'² + y'² + z'²), with the constraint (1.8.1)
z' = y x' − x y' and the forces u1, u2 along x and y: (1.8.2)
q'' = u1 X1 + u2 X2 + λ W, W = (−y, x, 1). Eliminating λ gives (1.8.3),

    (1 + x² + y²) x'' = (1 + x²) u1 + x y u2,
    (1 + x² + y²) y'' = (1 + y²) u2 + x y u1,
    (1 + x² + y²) z'' = y u1 − x u2,

generated from the declaration ``HEISENBERG`` (the chart (x, y, z, x', y'); the state
here carries z' = y x' − x y' too, set from the constraint after every step, and
z'' = y x'' − x y'' is the constraint differentiated). The kinematic mode is
(1.8.6)–(1.8.8), x' = u1, y' = u2, z' = y u1 − x u2, with (u1, u2) = cmd_vel's
(linear.x, linear.y).
"""

from __future__ import annotations

import numpy as np

from nh_sim.mechanics.systems import HEISENBERG
from nh_sim.models.base import Outputs
from nh_sim.models.declared import DeclaredModel, declared_parameters
from nh_sim.models.generated import heisenberg as generated

IDENTITY = (1.0, 0.0, 0.0, 0.0)
CONSTRAINT_TOLERANCE = 1e-9  # m/s, relative to max(1, |(x', y', z')|)


def vertical_rate(x, y, x_rate, y_rate):
    """z' = y x' − x y' of (1.8.1)."""
    return y * x_rate - x * y_rate


class HeisenbergSystem(DeclaredModel):
    """State [x, y, z, x_dot, y_dot, z_dot]; efforts [u1, u2] (dynamic), cmd_vel
    (linear.x, linear.y) = (x', y') (kinematic)."""

    default_integrator = 'dopri5'  # bench/accuracy.py: 6.2e-14 in 0.6 ms (RK4: 5.1e-13 in 3.3)

    name = 'heisenberg'
    declaration = HEISENBERG
    generated = generated
    parameters = declared_parameters(HEISENBERG)
    state_names = HEISENBERG.state_names + ('z_dot',)
    input_names = HEISENBERG.input_names
    twist_fields = ('linear.x', 'linear.y')
    modes = ('kinematic', 'dynamic')

    @staticmethod
    def chart(x) -> list:
        """The declaration's chart (x, y, z, x', y') of a state."""
        return [float(v) for v in x[:5]]

    @staticmethod
    def completed(chart) -> list:
        """The state of a chart point: z' from the constraint (1.8.1)."""
        return [*chart, vertical_rate(chart[0], chart[1], chart[3], chart[4])]

    def state_problem(self, x):
        reason = super().state_problem(x)
        if reason is None:
            residual = x[5] - vertical_rate(*x[:2], *x[3:5])
            if not abs(residual) <= CONSTRAINT_TOLERANCE * max(1.0, float(np.max(np.abs(x[3:])))):
                return (f'the velocity must satisfy the constraint z_dot = y x_dot - x y_dot '
                        f'(1.8.1); z_dot - (y x_dot - x y_dot) = {residual:.3g} m/s')
        return reason

    def rates(self, x, u):
        """(1.8.3) (generated) and z'' = y x'' − x y''."""
        rates = self._equations.rates(self.chart(x), u)
        return (*rates, vertical_rate(x[0], x[1], rates[3], rates[4]))

    def kinematic_rates(self, x, v):
        """(1.8.6)–(1.8.8); the velocities are the command's (z' = y u1 − x u2 is
        constant: its rate u2 u1 − u1 u2 vanishes)."""
        u1, u2 = v
        return (u1, u2, vertical_rate(x[0], x[1], u1, u2), 0.0, 0.0, 0.0)

    def kinematic_state(self, x, v):
        u1, u2 = (float(c) for c in v)
        return np.array(self.completed([*self.chart(x)[:3], u1, u2]))

    def has_lagrangian_form(self) -> bool:
        """No DLA: the state carries z' beside the chart's speeds (the DLA terms are the
        chart's, five long)."""
        return False

    def stepper(self, mode, dt):
        """The generated fused RK4 step on the chart, z' completed from the constraint."""
        if mode == 'dynamic':
            step = self.generated.rk4_step(float(dt))
            return lambda t, x, u: self.completed(step(t, self.chart(x), u))
        step = self.generated.kinematic_rk4_step(float(dt))
        return lambda t, x, v: self.completed(step(t, self.kinematic_state(x, v)[:5].tolist(), v))

    def pair(self, mode, rtol, atol, method='dopri5'):
        """The generated fused Dormand–Prince 5(4) step on the chart, z' completed from the
        constraint (its rate from the constraint differentiated); the generic pairs over
        the state's rates otherwise."""
        if mode != 'dynamic' or method != 'dopri5':
            return super().pair(mode, rtol, atol, method)
        on_chart = self.generated.dopri5_pair(float(rtol), float(atol))

        def pair(t, x, u, h, k1):
            new, rate, error = on_chart(t, self.chart(x), u, h, list(k1[:5]))
            return (self.completed(new),
                    [*rate, vertical_rate(new[0], new[1], rate[3], rate[4])], error)
        return pair

    def constrain(self, mode, t, x, command):
        if mode == 'kinematic':
            return self.kinematic_state(x, command)
        return np.array(self.completed(self.chart(x)))

    def energy(self, x):
        """½ (x'² + y'² + z'²) on the constraint (generated)."""
        return self._equations.energy(self.chart(x))

    def outputs(self, x) -> Outputs:
        """The point (x, y, z), identity orientation, its velocity (x', y', z')."""
        return Outputs(position=(float(x[0]), float(x[1]), float(x[2])), orientation=IDENTITY,
                       linear_velocity=(float(x[3]), float(x[4]), float(x[5])),
                       angular_velocity=(0.0, 0.0, 0.0))
