"""The kinematic car, rear-axle reference (DESIGN.md §7; Murray & Sastry, IEEE TAC 38(5),
1993, §IV; Laumond's *Robot Motion Planning and Control*, ch. 1).

The rear-axle midpoint (x, y), the heading θ and the steering angle φ of a bicycle
(single-track) model of wheelbase l. Both axles roll without slipping: the rear axle
moves along θ, the front axle midpoint along θ + φ. With the forward speed v of the
rear axle and the steering rate ω these no-slip constraints give

    x' = v cos θ,   y' = v sin θ,   θ' = (v / l) tan φ,   φ' = ω,

so that under a constant φ the rear axle runs on a circle of radius l / tan φ.

Ackermann geometry of the four wheels (track t, wheel radius R): every wheel's axle
points at the turning centre, the point at l / tan φ to the left of the rear axle, so
with T = tan φ the front wheel at the lateral offset s (left +t/2, right −t/2) steers by

    δ_s = atan2(l T, l − s T),     δ_s' = l² (1 + T²) φ' / ((l − s T)² + l² T²),

and the wheels roll at (a wheel's speed at its centre over R)

    rear:  v (1 − s T / l) / R,      front:  v √((1 − s T / l)² + T²) / R,

the formulas of ros2_controllers' Ackermann steering controller (its wheel speeds
Ws (R_turn ± t/2)/R_turn and its angles atan2(2 l sin φ, 2 l cos φ ∓ t sin φ)). The inner
front wheel turns past 90° where l = (t/2) tan φ: the steering limit must stay below.

The inputs come in two forms, chosen at start-up (:data:`STEERING_INPUTS`):

* ``yaw_rate`` (:class:`Car`): ``cmd_vel`` as ROS users send it to car-like robots and as
  ros2_controllers' bicycle and Ackermann steering controllers read it: linear.x the speed
  v, angular.z the yaw rate r, turned into the steering angle it needs,
  φ* = atan(l r / v) (φ* = 0 for v = r = 0; a yaw rate at standstill asks for full lock).
  φ* is clipped to the steering limit; the steering servo follows it,
  φ' = (φ* − φ)/τ within the steering-rate limit. Once there, the rear axle runs on the
  circle of radius v / r.
* ``steering_rate`` (:class:`SteeringRateCar`): the chained form's two inputs, v and the
  steering rate ω = φ' (cmd_vel angular.z), clipped to the steering-rate limit; the
  steering stops at ±φ_max.

The state also carries v and φ' (set from the command: the twist and the joint
velocities of the outputs) and the four wheels' rolling angles. A command past a limit
is clipped and the limit named (:meth:`Car.clipped`); a state past the steering limit is
refused. car_sim's dynamic mode (masses, efforts) is :mod:`nh_sim.models.car_dynamics`.
"""

from __future__ import annotations

import math

import numpy as np

from nh_sim.mechanics.systems import CAR
from nh_sim.models.base import Model, Outputs, PhysicalParameter, planar_outputs
from nh_sim.models.declared import declared_parameters

WHEELS = ('rear_left_wheel', 'rear_right_wheel', 'front_left_wheel', 'front_right_wheel')
CAR_STATE = ('x', 'y', 'theta', 'phi', 'v', 'phi_dot') + WHEELS
CAR_JOINTS = ('steering', 'front_left_steering', 'front_right_steering') + WHEELS
INNER_WHEEL_MARGIN = 0.05  # the inner front wheel's l − (t/2) tan φ_max ≥ this × l
STEERING_TOLERANCE = 1e-9  # rad: a state's |φ| may exceed φ_max by this (rounding)
_WHEELBASE = next(p for p in declared_parameters(CAR) if p.name == 'wheelbase')


def clip(value: float, limit: float) -> float:
    return min(max(value, -limit), limit)


class Car(Model):
    """Kinematic car, ``cmd_vel`` = (speed, yaw rate); state ``CAR_STATE``."""

    name = 'car'
    parameters = (
        _WHEELBASE,  # the dynamic mode's declaration has it (nh_sim.models.car_dynamics)
        PhysicalParameter('track', 0.25, 0.0, 100.0,
                          't: distance between the left and right wheels of an axle (m)'),
        PhysicalParameter('wheel_radius', 0.05, 1e-4, 10.0, 'R: wheel radius (m)'),
        PhysicalParameter('max_steering_angle', 0.6, 1e-3, 1.5,
                          'phi_max: the limit of the (bicycle) steering angle |phi| (rad)'),
        PhysicalParameter('max_steering_rate', 3.0, 1e-3, 100.0,
                          "the limit of the steering rate |phi'| (rad/s)"),
        PhysicalParameter('steering_time_constant', 0.05, 1e-3, 10.0,
                          'tau: the steering servo of yaw-rate commands, '
                          "phi' = (phi* - phi)/tau within max_steering_rate (s)"),
    )
    state_names = CAR_STATE
    joint_names = CAR_JOINTS
    twist_fields = ('linear.x', 'angular.z')
    modes = ('kinematic',)
    steering_input = 'yaw_rate'

    @classmethod
    def consistency_problem(cls, values):
        inner = values['wheelbase'] - 0.5 * values['track'] * math.tan(values['max_steering_angle'])
        if inner < INNER_WHEEL_MARGIN * values['wheelbase']:
            return (f'max_steering_angle {values["max_steering_angle"]} turns the inner front '
                    f'wheel past 90 degrees (needs wheelbase - track/2 tan(max_steering_angle) '
                    f'>= {INNER_WHEEL_MARGIN} wheelbase)')
        return None

    def state_problem(self, x):
        reason = super().state_problem(x)
        if reason is None and abs(x[3]) > self.max_steering_angle + STEERING_TOLERANCE:
            return (f'the steering angle phi = {x[3]:.6g} rad is past max_steering_angle '
                    f'{self.max_steering_angle}')
        return reason

    # --- steering --------------------------------------------------------------

    def steering_target(self, speed: float, yaw_rate: float) -> float:
        """φ* = atan(l r / v) (ros2_controllers' convert_twist_to_steering_angle), within
        ±φ_max: 0 for v = r = 0, full lock for a yaw rate at standstill."""
        if speed == 0.0:
            return 0.0 if yaw_rate == 0.0 else math.copysign(self.max_steering_angle, yaw_rate)
        return clip(math.atan(self.wheelbase * yaw_rate / speed), self.max_steering_angle)

    def drive(self, x, command) -> tuple[float, float]:
        """(v, φ') at the state ``x`` under ``command``: the steering servo."""
        speed, yaw_rate = command
        error = self.steering_target(speed, yaw_rate) - x[3]
        return speed, clip(error / self.steering_time_constant, self.max_steering_rate)

    def clipped(self, mode, command):
        """(the command realised, the limit that clipped it or None): a yaw rate needing
        more than φ_max is the yaw rate of φ_max (at standstill: kept, it steers to full
        lock)."""
        speed, yaw_rate = (float(c) for c in command)
        if speed == 0.0:
            return command, ('max_steering_angle' if yaw_rate != 0.0 else None)
        limit = abs(speed) * math.tan(self.max_steering_angle) / self.wheelbase
        if abs(yaw_rate) <= limit:
            return command, None
        return np.array([speed, math.copysign(limit, yaw_rate)]), 'max_steering_angle'

    # --- kinematics --------------------------------------------------------------

    def wheel_rates(self, phi: float, speed: float) -> tuple[float, ...]:
        """The rolling rates of ``WHEELS`` (rad/s) at the steering angle φ and speed v."""
        l, half, r = self.wheelbase, 0.5 * self.track, self.wheel_radius
        tangent = math.tan(phi)
        left, right = 1.0 - half * tangent / l, 1.0 + half * tangent / l
        return (speed * left / r, speed * right / r,
                speed * math.hypot(left, tangent) / r, speed * math.hypot(right, tangent) / r)

    def front_steering(self, phi: float, phi_rate: float) -> tuple[float, float, float, float]:
        """(δ_left, δ_right, δ_left', δ_right') of the Ackermann front wheels."""
        l, half = self.wheelbase, 0.5 * self.track
        tangent = math.tan(phi)
        angles, rates = [], []
        for side in (half, -half):
            along = l - side * tangent
            angles.append(math.atan2(l * tangent, along))
            rates.append(l * l * (1.0 + tangent * tangent) * phi_rate
                         / (along * along + (l * tangent) ** 2))
        return (*angles, *rates)

    def car_rates(self, x, speed: float, phi_rate: float) -> tuple:
        """The rates of ``CAR_STATE`` under (v, φ'): the no-slip kinematics above."""
        theta, phi = x[2], x[3]
        return (speed * math.cos(theta), speed * math.sin(theta),
                speed * math.tan(phi) / self.wheelbase, phi_rate, 0.0, 0.0,
                *self.wheel_rates(phi, speed))

    def kinematic_rates(self, x, v):
        return self.car_rates(x, *self.drive(x, v))

    def kinematic_state(self, x, v):
        """φ within ±φ_max (the steering's stop), v and φ' from the command."""
        state = np.array(x, dtype=float)
        state[3] = clip(state[3], self.max_steering_angle)
        state[4], state[5] = self.drive(state, v)
        return state

    def energy(self, x):
        """No masses in the kinematic car: no energy (reported nan)."""
        return float('nan')

    def outputs(self, x) -> Outputs:
        """Pose and twist of the rear axle; the joints ``CAR_JOINTS``."""
        px, py, theta, phi, speed, phi_rate = (float(v) for v in x[:6])
        left, right, left_rate, right_rate = self.front_steering(phi, phi_rate)
        return planar_outputs(px, py, theta, speed, 0.0,
                              speed * math.tan(phi) / self.wheelbase,
                              joint_positions=(phi, left, right, *x[6:10]),
                              joint_velocities=(phi_rate, left_rate, right_rate,
                                                *self.wheel_rates(phi, speed)))


class SteeringRateCar(Car):
    """Kinematic car, ``cmd_vel`` = (speed, steering rate): the chained form's inputs."""

    name = 'car_steering_rate'
    steering_input = 'steering_rate'

    def drive(self, x, command):
        """(v, ω), ω stopped at the steering limit (pushing past ±φ_max)."""
        speed, rate = command
        rate = clip(rate, self.max_steering_rate)
        if (x[3] >= self.max_steering_angle and rate > 0.0) \
                or (x[3] <= -self.max_steering_angle and rate < 0.0):
            rate = 0.0
        return speed, rate

    def clipped(self, mode, command):
        """A steering rate past max_steering_rate is that limit."""
        speed, rate = (float(c) for c in command)
        if abs(rate) <= self.max_steering_rate:
            return command, None
        return np.array([speed, math.copysign(self.max_steering_rate, rate)]), 'max_steering_rate'


STEERING_INPUTS = {model.steering_input: model for model in (Car, SteeringRateCar)}
