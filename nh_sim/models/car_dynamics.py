"""The car's dynamic mode (car_sim ``mode: dynamic``): masses and efforts.

The bicycle model of :mod:`nh_sim.models.car` with masses, declared like the sleigh
(``CAR`` in :mod:`nh_sim.mechanics.systems`): the body of mass m and yaw inertia I about
its centre of mass, b ahead of the rear-axle midpoint on the car's axis, and the steered
front axle, of inertia J about its steering axis, turning at θ' + φ' (the wheels are
massless). Both axles roll without slipping,

    y' cos θ − x' sin θ = 0,   y' cos(θ + φ) − x' sin(θ + φ) + l θ' cos φ = 0,

so that on the chart (v, φ') the motion is the kinematic car's, x' = v cos θ,
y' = v sin θ, θ' = ω = v tan φ / l. The efforts (``effort_cmd``) are the drive force F at
the rear axle along the heading (N) and the steering torque τ between the body and the
front axle (N m). The reduced Lagrange–d'Alembert equations (generated) are, with
K = I + m b² and T = tan φ,

    m v' + (T / l) ((K + J) ω' + J φ'') = F,    J (ω' + φ'') = τ,
    ω' = (T v' + (1 + T²) v φ') / l:

the front axle's absolute yaw rate ω + φ' changes only by τ, the body's centre of mass
enters through K alone (its centripetal term m b ω² is balanced by the front axle's
lateral force), and the energy E = ½ (m v² + K ω² + J (ω + φ')²) changes by the work of
the efforts, E' = F v + τ φ'. test/test_car_dynamics.py re-derives the equations
independently and checks these facts along runs.

The steering stops at ±``max_steering_angle`` as the roller racer's handlebar does: a
plastic impact that keeps the momentum conjugate to v, v⁺ = v⁻ + (Mr12/Mr11) φ'⁻, φ'⁺ = 0.
``max_steering_rate`` and the servo (``steering_time_constant``) belong to the kinematic
mode; the efforts are not limited. The wheels' rolling angles follow the kinematic mode's
rates (:meth:`~nh_sim.models.car.Car.wheel_rates`).
"""

from __future__ import annotations

import math
import types

import numpy as np

from nh_sim.mechanics.systems import CAR
from nh_sim.models.car import Car, SteeringRateCar
from nh_sim.models.declared import declared_parameters
from nh_sim.models.generated import car as generated

NO_EFFORT = (0.0, 0.0)


class Dynamics:
    """What the dynamic mode adds to a car of either input form."""

    parameters = Car.parameters + tuple(p for p in declared_parameters(CAR)
                                        if p.name != 'wheelbase')
    input_names = CAR.input_names
    modes = ('kinematic', 'dynamic')

    def __init__(self, **values: float) -> None:
        super().__init__(**values)
        bound = [getattr(self, p.name) for p in CAR.parameters]
        object.__setattr__(self, '_equations', types.SimpleNamespace(
            **{name: getattr(generated, name)(*bound) for name in ('rates', 'energy', 'reduced')}))

    def rates(self, x, u):
        """The generated rates of (x, y, θ, φ, v, φ'), then the wheels' rolling rates."""
        return (*self._equations.rates(x[:6], u), *self.wheel_rates(x[3], x[4]))

    def energy(self, x):
        """½ (m v² + K ω² + J (ω + φ')²) (J) (generated)."""
        return self._equations.energy(x[:6])

    def reduced_equations(self, x, u):
        """(Mr, b) of Mr s' = b on the chart (v, φ') (generated)."""
        return self._equations.reduced(x[:6], u)

    def constrain(self, mode, t, x, command):
        """Dynamic: the steering stop at ±max_steering_angle (a plastic impact)."""
        if mode != 'dynamic':
            return super().constrain(mode, t, x, command)
        limit = self.max_steering_angle
        if abs(x[3]) <= limit:  # the every-step case: one look at the state
            return x
        state = np.array(x, dtype=float)
        side = math.copysign(1.0, state[3])
        state[3] = side * limit
        if state[5] * side > 0:  # still turning into the stop
            (m11, m12), _ = self.reduced_equations(state, NO_EFFORT)[0]
            state[4] += m12 / m11 * state[5]
            state[5] = 0.0
        return state

    def clipped(self, mode, command):
        """The efforts are taken as they come; the kinematic commands as the car's."""
        return (command, None) if mode == 'dynamic' else super().clipped(mode, command)


class DynamicCar(Dynamics, Car):
    """car_sim's car, ``cmd_vel`` = (speed, yaw rate) in kinematic mode, ``effort_cmd`` =
    (drive force, steering torque) in dynamic mode; state ``CAR_STATE``."""


class DynamicSteeringRateCar(Dynamics, SteeringRateCar):
    """car_sim's car, ``cmd_vel`` = (speed, steering rate) in kinematic mode, the efforts in
    dynamic mode."""


STEERING_INPUTS = {model.steering_input: model for model in (DynamicCar, DynamicSteeringRateCar)}
