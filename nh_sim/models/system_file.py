"""A model of a system declared in a YAML file (:mod:`nh_sim.mechanics.yaml_system`).

:func:`model_class` loads the file, takes its generated module from the cache (or
derives it: sympy, the ``declared`` extra) and builds a
:class:`~nh_sim.models.declared.DeclaredModel` class at run time, so that the
generic simulator node serves it like a built-in system: the parameters, state,
inputs and equations of the declaration, the DLA integrator (the declaration is a
Lagrangian with linear constraints, Bloch §1.3, so its discrete
Lagrange–d'Alembert terms are generated too), the odometry pose and the joints the
file names, the kinematic mode if the file gives its speeds, and the prescribed mode
(:mod:`nh_sim.models.prescribed`) if it gives a gait.

The states are checked where the equations hold (:meth:`SystemFileModel.equations_problem`):
the chart matrix [A(q); S(q)], each row scaled to unit length, has a condition number
below :data:`CHART_CONDITION_LIMIT` (so the velocities q' = B(q) s keep 8 of the 16
digits of a float), the reduced mass matrix Bᵀ M B is positive definite (smallest
eigenvalue above :data:`MASS_EIGENVALUE_RATIO` × the largest) and the equations are
finite there. A start, a reset or an ``initial_state`` that fails is refused with the
reason and the numbers; a step that ends where one fails, that divides by zero (the
system file's line named where it is known), or whose energy grows by more than the
inputs can supply (:meth:`SystemFileModel.energy_problem`) is a fault.

A file with attitudes or the time t (Hamel's equations,
:mod:`nh_sim.mechanics.derive_attitude`) is a :class:`HamelFileModel`: the dynamic mode
only (RK4 or Dormand–Prince, the quaternions normalised after each step), its energy
E = vᵀp − L checked by the same bound with the power of the affine and time-dependent
constraints (F_c·v₀ − ∂L/∂t) added to the inputs'.

A file with bodies (:mod:`nh_sim.mechanics.yaml_bodies`) is a :class:`BodiesFileModel`:
the equations of :class:`~nh_sim.models.multibody.BodiesModel` (Dormand–Prince, the
dependent coordinates kept on the holonomic constraints by Newton), every parameter set
checked for bodies that are bodies (masses positive, inertias positive definite within
the triangle inequality) and wheels that reach the ground.
"""

from __future__ import annotations

import math
from typing import ClassVar

import numpy as np

from nh_sim.mechanics.attitude import AttitudeDeclaration
from nh_sim.mechanics.bodies import BodiesDeclaration
from nh_sim.mechanics.yaml_bodies import inertia_problem
from nh_sim.mechanics.yaml_system import SystemFile, compiled, load
from nh_sim.models.attitude import AttitudeModel
from nh_sim.models.base import Outputs, planar_outputs
from nh_sim.models.declared import GENERATED, DeclaredModel, declared_parameters
from nh_sim.models.multibody import BodiesModel, on_constraints
from nh_sim.models.prescribed import PrescribedMode

CHART_CONDITION_LIMIT = 1e8
MASS_EIGENVALUE_RATIO = 1e-12
# a step's energy may grow by the inputs' work plus this share of the kinetic energy
# (the integrators' own error per step is orders of magnitude smaller)
ENERGY_SLACK = 1e-2
# the generated closures of the checks (nh_sim.mechanics.yaml_system._health_closures)
HEALTH = ('chart_matrix', 'reduced_mass', 'energy_terms', 'divisors')


class EquationsFault(ArithmeticError):
    """A step that left the states where the declared equations hold."""


class SystemFileModel(DeclaredModel):
    """The contract of a declared model, with the outputs and the kinematic speeds of
    the system file (generated closures ``outputs`` and ``kinematic_speeds``)."""

    system: ClassVar[SystemFile]

    def __init__(self, **values: float) -> None:
        super().__init__(**values)
        object.__setattr__(self, '_outputs', self.generated.outputs(*self._bound))
        for name in HEALTH:
            object.__setattr__(self, f'_{name}', getattr(self.generated, name)(*self._bound))
        object.__setattr__(self, '_kinematic_speeds',
                           self.generated.kinematic_speeds(*self._bound)
                           if 'kinematic' in self.modes else None)

    @classmethod
    def consistency_problem(cls, values):
        """Parameters for which an expression of the file is undefined (acos of a
        number above 1, a division by a parameter at 0, ...): the generated closures
        cannot be made."""
        bound = [float(values[p.name]) for p in cls.declaration.parameters]
        steppers = ('rk4_step', 'kinematic_rk4_step', 'dla_step')
        try:
            for name in (*GENERATED, *HEALTH, 'outputs', 'kinematic_speeds', *steppers):
                if hasattr(cls.generated, name):
                    getattr(cls.generated, name)(*bound, *([0.01] if name in steppers else []))
        except (ArithmeticError, ValueError) as error:
            shown = ', '.join(f'{p.name} = {v:g}' for p, v in zip(cls.declaration.parameters,
                                                                  bound))
            return (f'{cls.system.path}: with {shown} an expression of the file is undefined '
                    f'({type(error).__name__}: {error})')
        return None

    # --- the states where the equations hold ------------------------------------------

    def state_problem(self, x):
        """Also: the chart regular, the reduced mass positive definite and the equations
        finite at ``x`` (:meth:`equations_problem`)."""
        reason = super().state_problem(x)
        if reason is not None:
            return reason
        reason = self.equations_problem(x)
        if reason is None:
            try:
                rates = self.rates(list(map(float, x)), [0.0] * len(self.input_names))
            except (ArithmeticError, ValueError) as error:
                return self.division_problem(x, error)
            if not all(map(math.isfinite, rates)):
                return 'the equations are not finite at this state'
        return reason

    def fault(self, x):
        """After each step: the same checks, by a cheaper route where it can decide
        (a chart whose |det| exceeds n^(n/2)/limit × the product of its row lengths has a
        condition number below the limit with its rows scaled to unit length)."""
        n = len(self.declaration.coordinates)
        q = x[:n]
        try:
            chart = self._chart_matrix(q)
            eigenvalues = np.linalg.eigvalsh(self._reduced_mass(q))
            lengths = np.sqrt((chart * chart).sum(axis=1))
            if abs(np.linalg.det(chart)) > lengths.prod() * n**(n / 2) / CHART_CONDITION_LIMIT \
                    and eigenvalues[0] > MASS_EIGENVALUE_RATIO * abs(eigenvalues[-1]):
                return None
        except (ArithmeticError, ValueError, np.linalg.LinAlgError):
            pass
        return self.equations_problem(x)

    def equations_problem(self, x) -> str | None:
        """Why the chart or the reduced mass matrix fails at ``x`` (with the numbers), or
        None."""
        n = len(self.declaration.coordinates)
        q = [float(v) for v in x[:n]]
        system = self.system
        at = ', '.join(f'{c} = {v:.6g}' for c, v in zip(self.declaration.coordinates, q))
        try:
            chart = self._chart_matrix(q)
            mass = self._reduced_mass(q)
        except (ArithmeticError, ValueError) as error:
            return self.division_problem(x, error, equations=False)
        lengths = np.linalg.norm(chart, axis=1) if np.all(np.isfinite(chart)) else None
        condition = np.inf if lengths is None or not np.all(lengths > 0) else \
            np.linalg.cond(chart / lengths[:, None])
        if not condition < CHART_CONDITION_LIMIT:
            return (f'{system.path}:{system.line("speeds")}: the chart is singular at {at}: '
                    f'[A; S] (rows of unit length) has the condition number {condition:.3g}, '
                    f'not below {CHART_CONDITION_LIMIT:.0e}; the speeds and the constraints '
                    'do not determine the velocities here')
        eigenvalues = np.linalg.eigvalsh(mass) if np.all(np.isfinite(mass)) else None
        if eigenvalues is None or not eigenvalues[0] > MASS_EIGENVALUE_RATIO * abs(
                eigenvalues[-1]):
            shown = 'not finite' if eigenvalues is None else \
                '[' + ', '.join(f'{e:.3g}' for e in eigenvalues) + ']'
            return (f'{system.path}:{system.line("kinetic")}: the reduced mass matrix Bᵀ M B '
                    f'is not positive definite at {at} (eigenvalues {shown}, the smallest not '
                    f'above {MASS_EIGENVALUE_RATIO:.0e} × the largest): a speed without '
                    'inertia here')
        return None

    def division_problem(self, x, error, equations=True) -> str:
        """The reason for an ``error`` (a division by zero, a value outside a function's
        domain) met at the state ``x``: the lines of the file whose divisors vanish."""
        if equations:
            reason = self.equations_problem(x)
            if reason is not None:
                return reason
        named = []
        try:
            q, q_dot = self._equations.configuration(list(map(float, x)))
            values = self._divisors(list(q), list(q_dot))
            named = [f'{self.system.path}:{line}: {what} divides by {divisor} = 0 here'
                     for (line, what, divisor), value in zip(self.generated.DIVISORS, values)
                     if abs(value) <= 1e-12]
        except (ArithmeticError, ValueError):
            pass
        return '; '.join(named) or f'{type(error).__name__} ({error}) at this state'

    def energy_problem(self, before, after, inputs, dt) -> str | None:
        """Why the step from ``before`` to ``after`` (``inputs`` held over ``dt``) gained
        more energy than the inputs can supply, or None (:func:`energy_problem`)."""
        return energy_problem(self._energy_terms, before, after, inputs, dt)

    def stepper(self, mode, dt):
        """The generated step, with its divisions named and (dynamic mode) its energy
        checked (:meth:`energy_problem`)."""
        step = super().stepper(mode, dt)
        dynamic = mode == 'dynamic'

        def checked(t, x, u):
            try:
                new = step(t, x, u)
            except (ZeroDivisionError, ValueError) as error:
                raise type(error)(self.division_problem(x, error)) from None
            reason = self.energy_problem(x, new, u, dt) if dynamic and all(
                map(math.isfinite, new)) else None
            if reason is not None:
                raise EquationsFault(reason)
            return new
        return checked

    def discrete_integrator(self, dt):
        """The DLA step, its energy checked as :meth:`stepper`'s."""
        integrator = super().discrete_integrator(dt)
        step = integrator.step

        def checked(q0, p0, inputs):
            q1, p1 = step(q0, p0, inputs)
            before = self.state_from(q0, integrator.velocity(q0, p0))
            after = self.state_from(q1, integrator.velocity(q1, p1))
            if np.all(np.isfinite(after)):
                reason = self.energy_problem(before.tolist(), after.tolist(), inputs, dt)
                if reason is not None:
                    raise EquationsFault(reason)
            return q1, p1
        integrator.step = checked
        return integrator

    def kinematic_state(self, x, v):
        """The state with its speeds set to those that realise the twist ``v``."""
        state = np.array(x, dtype=float)
        n = len(self.declaration.coordinates)
        state[n:] = self._kinematic_speeds(state.tolist(), v)
        return state

    def kinematic_rates(self, x, v):
        """q' = B(q) s with the speeds s of ``v``, held (their rates are 0)."""
        n = len(self.declaration.coordinates)
        rates = self.rates(self.kinematic_state(x, v).tolist(), [0.0] * len(self.input_names))
        return (*rates[:n], *(0.0,) * (len(rates) - n))

    def outputs(self, x) -> Outputs:
        px, py, yaw, forward, lateral, yaw_rate, *joints = self._outputs(x)
        k = len(self.joint_names)
        return planar_outputs(px, py, yaw, forward, lateral, yaw_rate,
                              joint_positions=joints[:k], joint_velocities=joints[k:])


def energy_problem(terms, before, after, inputs, dt) -> str | None:
    """Why a step gained more energy than was supplied, or None. ``terms(x, u)`` is
    (T, E − T, P): the bound is E(after) − E(before) ≤ dt·max(P(before), P(after), 0)
    + ENERGY_SLACK·max(T) + 1e-9·max|E| + 1e-12 J, P the power of the inputs Σ u_i w_i
    (and of affine or time-dependent constraints, F_c·v₀ − ∂L/∂t; the dissipation only
    takes energy: its function is checked positive semi-definite)."""
    t0, v0, p0 = terms(before, inputs)
    t1, v1, p1 = terms(after, inputs)
    e0, e1 = t0 + v0, t1 + v1
    supplied = dt * max(p0, p1, 0.0)
    allowed = supplied + ENERGY_SLACK * max(t0, t1) + 1e-9 * max(abs(e0), abs(e1)) + 1e-12
    if e1 - e0 > allowed:
        return (f'the energy grew by {e1 - e0:.3g} J in one step (from {e0:.6g} J), more '
                f'than the inputs and the constraints can supply ({supplied:.3g} J): the '
                'motion is not the declared one (a singular chart or a step too long)')
    return None


class HamelFileModel(AttitudeModel):
    """A system file with attitudes or the time t (module docstring): the generated
    equations, ``energy_terms`` and (with attitudes) ``outputs``; the time t, if any, is
    the state's last entry."""

    system: ClassVar[SystemFile]

    def __init__(self, **values: float) -> None:
        super().__init__(**values)
        object.__setattr__(self, '_energy_terms', self.generated.energy_terms(*self._bound))
        object.__setattr__(self, '_outputs', self.generated.outputs(*self._bound))

    def stepper(self, mode, dt):
        """The generated RK4 step, its energy checked (:func:`energy_problem`)."""
        step = super().stepper(mode, dt)

        def checked(t, x, u):
            new = step(t, x, u)
            reason = energy_problem(self._energy_terms, x, new, u, dt) if all(
                map(math.isfinite, new)) else None
            if reason is not None:
                raise EquationsFault(reason)
            return new
        return checked

    def outputs(self, x) -> Outputs:
        if not self.declaration.attitudes:
            return SystemFileModel.outputs(self, x)
        px, py, w, qx, qy, qz, vx, vy, vz, ox, oy, oz, *joints = self._outputs(x)
        k = len(self.joint_names)
        norm = math.sqrt(w * w + qx * qx + qy * qy + qz * qz)
        return Outputs(position=(float(px), float(py), 0.0),
                       orientation=tuple(float(v / norm) for v in (w, qx, qy, qz)),
                       linear_velocity=(float(vx), float(vy), float(vz)),
                       angular_velocity=(float(ox), float(oy), float(oz)),
                       joint_positions=tuple(map(float, joints[:k])),
                       joint_velocities=tuple(map(float, joints[k:])))


class BodiesFileModel(BodiesModel):
    """A system file with bodies (module docstring): the odometry pose and the joints
    the file names, from the coordinates and their rates."""

    system: ClassVar[SystemFile]

    @classmethod
    def consistency_problem(cls, values):
        """A body that is not one (:func:`~nh_sim.mechanics.yaml_bodies.inertia_problem`)
        or dependent coordinates that cannot be found from the coordinates at 0."""
        bound = {p.name: float(values[p.name]) for p in cls.declaration.parameters}
        try:
            bodies = cls.generated.body_inertias(**bound)()
            for body, (mass, xx, yy, zz, xy, yz, zx) in zip(cls.declaration.bodies, bodies):
                reason = inertia_problem(body.name, mass, [[xx, xy, zx], [xy, yy, yz],
                                                          [zx, yz, zz]])
                if reason is not None:
                    return f'{cls.system.path}: {reason}'
            if cls.declaration.dependent:
                on_constraints(cls.generated.holonomic(**bound), cls.declaration,
                               [0.0] * len(cls.declaration.coordinates))
        except (ArithmeticError, ValueError) as error:
            return f'{cls.system.path}: at these parameters, {error}'
        return None

    def fault(self, x):
        """A state where the equations do not hold (no root of the holonomic
        constraints, a singular chart) or that is not finite."""
        try:
            q = self.coordinates(x)
            self.velocities(q, np.asarray(x[self._n:], dtype=float))
        except (ArithmeticError, ValueError, np.linalg.LinAlgError) as error:
            return str(error)
        return None

    def outputs(self, x) -> Outputs:
        n = self._n
        q = self.coordinates(x)
        q_dot, _ = self.velocities(q, np.asarray(x[n:], dtype=float))
        at = {c: (q[i], q_dot[i]) for i, c in enumerate(self.declaration.coordinates)}
        (px, vx), (py, vy), (yaw, yaw_rate) = self.system.pose_of(at)
        c, s = math.cos(yaw), math.sin(yaw)
        joints = [at[coordinate] for _, coordinate in self.system.joints]
        return planar_outputs(px, py, yaw, c * vx + s * vy, -s * vx + c * vy, yaw_rate,
                              joint_positions=[j[0] for j in joints],
                              joint_velocities=[j[1] for j in joints])


def model_class(path, reserved_parameters=(), cache_directory=None,
                log=None) -> type[SystemFileModel]:
    """The model class of the system file ``path`` (its generated module cached; a
    derivation and an unusable cache entry are reported on ``log``)."""
    system = load(path, reserved_parameters)
    generated = compiled(system, cache_directory, log)
    d = system.declaration
    bases = (PrescribedMode, SystemFileModel) if getattr(d, 'prescribed', ()) \
        else (SystemFileModel,)
    if isinstance(d, AttitudeDeclaration):
        bases = (HamelFileModel,)
    if isinstance(d, BodiesDeclaration):
        bases = (BodiesFileModel,)
    return type(f'Declared_{d.name}', bases, dict(
        __doc__=d.title, name=f'declared:{d.name}', system=system, declaration=d,
        generated=generated, parameters=declared_parameters(d), state_names=d.state_names,
        input_names=d.input_names, joint_names=tuple(j for j, _ in system.joints),
        twist_fields=system.twist_fields, modes=system.modes))
