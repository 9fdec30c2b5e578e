"""The generated module of a declaration with attitudes (:mod:`nh_sim.mechanics.attitude`).

The same closures as the other declared systems where they mean the same thing: the
rates (floats and batches), the fused steps the declaration's ``fused`` names (the RK4
step, the Dormand–Prince 5(4) pair ``dopri5_pair``, the 8(5,3) pair ``dop853_pair``) and
the energy vᵀp − L; the declaration's ``reported`` definitions (closure ``reported``).
The discrete Lagrange–d'Alembert step, the kinematic mode and the terms in (q, q') are
not generated: the velocities of an attitude are not the derivatives of its coordinates.
"""

from __future__ import annotations

import types

from nh_sim.mechanics.generate import Module, _tuple, embedded_pair


class AttitudeModule(Module):
    def build(self, origin: str | None = None) -> str:
        eq = self.eq
        x, u = ('state', eq.state), ('inputs', eq.inputs)
        self.closure('rates', 'dx/dt(x, u) of the reduced Hamel (Euler–Poincaré) equations, '
                     'on floats; the quaternion\'s rate keeps its norm.', [x, u], eq.rates,
                     _tuple)
        self.closure('rates_batch', 'rates on the rows of an (n, N) state batch.', [x, u],
                     eq.rates, _tuple, batch=True)
        fused = self.declaration.fused
        # the fused steps of x' = rates(x, u) in the state's order (which may interleave
        # coordinates and speeds): Module.rk4 and embedded_pair read the rates as the
        # "velocity"
        self.eq = types.SimpleNamespace(state=eq.state, inputs=eq.inputs,
                                        velocity=eq.rates, parameters=eq.parameters)
        if 'rk4' in fused:
            self.rk4('rk4_step', 'step(t, state, inputs) -> the state after one RK4 step of '
                     'dt, the inputs held (the quaternion is not normalised here).', [])
        for method in ('dopri5', 'dop853'):  # the fused embedded pairs
            if method in fused:
                embedded_pair(self, f'{method}_pair', [], method)
        self.eq = eq
        self.closure('energy', 'vᵀ ∂L/∂v − L = T₂ − T₀ + V on the chart.', [x], [eq.energy],
                     lambda o: o[0])
        if eq.reported:
            names = ', '.join(self.declaration.reported)
            self.closure('reported', f'({names}) at the state.', [x], eq.reported, _tuple)
        return self._source(origin)
