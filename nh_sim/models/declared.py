"""Models whose equations are generated from a declaration (:mod:`nh_sim.mechanics`).

A :class:`DeclaredModel` names its declaration (:mod:`nh_sim.mechanics.systems`)
and the module generated from it (``nh_sim/models/generated/``); its physical
parameters are the declaration's, and construction binds the generated closures to
the parameter values, so a model with new values (``with_parameters``) carries
code for them. The generated code has no sympy in it.
"""

from __future__ import annotations

import types
from typing import ClassVar

import numpy as np

from nh_sim.compiled import compilable
from nh_sim.discrete_mechanics import LagrangianForm
from nh_sim.mechanics.declaration import Declaration
from nh_sim.models.base import Model, PhysicalParameter

# the generated factories of the parameters alone (the steppers take dt too)
GENERATED = ('rates', 'rates_batch', 'energy', 'dissipation', 'reduced', 'linearisation',
             'configuration', 'state_from', 'mass_matrix', 'constraint_matrix',
             'velocity_force', 'generalised_forces', 'dla_start', 'dla_velocity')


def declared_parameters(declaration: Declaration) -> tuple[PhysicalParameter, ...]:
    """The declaration's parameters as the model's (name, default, range, description)."""
    return tuple(PhysicalParameter(p.name, p.default, p.low, p.high, p.description)
                 for p in declaration.parameters)


class DeclaredModel(Model, LagrangianForm):
    """A model backed by generated equations; the state is the declaration's chart. Its
    LagrangianForm terms and fused DLA step are generated too, so every declared model
    offers the ``dla`` integrator in its dynamic mode."""

    declaration: ClassVar[Declaration]
    generated: ClassVar[types.ModuleType]
    generated_functions: ClassVar[tuple[str, ...]] = GENERATED  # those the module has

    def __init__(self, **values: float) -> None:
        super().__init__(**values)
        bound = self.declared_values()
        object.__setattr__(self, '_bound', tuple(bound))
        object.__setattr__(self, '_equations', types.SimpleNamespace(**{
            name: getattr(self.generated, name)(*bound) for name in self.generated_functions}))

    def declared_values(self) -> list[float]:
        """The values of the declaration's parameters, in its order."""
        return [getattr(self, p.name) for p in self.declaration.parameters]

    def rates(self, x, u):
        """The reduced Lagrange–d'Alembert equations (generated), on floats or batch rows."""
        if isinstance(x, np.ndarray) and x.ndim == 2:
            return self._equations.rates_batch(x, u)
        return self._equations.rates(x, u)

    def stepper(self, mode, dt):
        """The generated fused RK4 step: of the dynamic mode (:func:`compilable`), and of
        the kinematic mode (q' = B(q) s with the speeds s that realise the command,
        ``kinematic_state``)."""
        if mode == 'dynamic':
            return compilable(self.generated.rk4_step(*self._bound, float(dt)))
        if mode == 'kinematic':
            step = self.generated.kinematic_rk4_step(*self._bound, float(dt))
            return lambda t, x, v: step(t, self.kinematic_state(x, v).tolist(), v)
        return super().stepper(mode, dt)

    def pair(self, mode, rtol, atol, method='dopri5'):
        """The generated fused step of the embedded pair ``method`` in the dynamic mode
        (``dopri5_pair``, ``dop853_pair``: compilable) where the module has it; the
        generic one over ``rate_field`` otherwise."""
        if mode == 'dynamic' and hasattr(self.generated, f'{method}_pair'):
            return compilable(getattr(self.generated, f'{method}_pair')(
                *self._bound, float(rtol), float(atol)))
        return super().pair(mode, rtol, atol, method)

    def energy(self, x):
        """T + V on the constraints (generated)."""
        return self._equations.energy(x)

    def reduced_equations(self, x, u):
        """(Mr, b) of the reduced equations Mr(q) s' = b(q, s, u), Mr as rows (generated);
        b holds each input u_i with the coefficient Bᵀ ∂w_i/∂q'."""
        return self._equations.reduced(x, u)

    def linearisation(self, x, u):
        """(∂f/∂x, ∂f/∂u) of ``rates`` at (x, u), as arrays (generated)."""
        return self._equations.linearisation(x, u)

    # --- the discrete Lagrange–d'Alembert integrator and its terms (LagrangianForm) ---

    def has_lagrangian_form(self) -> bool:
        """The generated module carries the DLA terms (not an attitude declaration's)."""
        return hasattr(self.generated, 'dla_step')

    def discrete_integrator(self, dt):
        """The generated, fused DLA step: start, step and velocity of
        :class:`~nh_sim.discrete_mechanics.DiscreteLagrangeDalembert`, on float lists."""
        return types.SimpleNamespace(
            start=self._equations.dla_start, velocity=self._equations.dla_velocity,
            step=self.generated.dla_step(*self._bound, float(dt)))

    def configuration(self, x):
        return self._equations.configuration(x)

    def state_from(self, q, q_dot):
        return self._equations.state_from(q, q_dot)

    def mass_matrix(self, q):
        return self._equations.mass_matrix(q)

    def velocity_force(self, q, q_dot):
        return self._equations.velocity_force(q, q_dot)

    def constraint_matrix(self, q):
        return self._equations.constraint_matrix(q)

    def generalised_forces(self, q, u):
        return self._equations.generalised_forces(q, u)
