"""The kinematic car pulling N on-axle trailers (Murray & Sastry, IEEE TAC 38(5), 1993,
§IV-B; Sørdalen, ICRA 1993; Laumond's *Robot Motion Planning and Control*, ch. 1).

Body 0 is the car (:mod:`nh_sim.models.car`), its rear-axle midpoint p_0 = (x, y) and
heading θ_0 = θ. Trailer i is hitched at the axle midpoint p_{i−1} of the body before it
(on-axle hitching) and rolls on one axle at p_i = p_{i−1} − d (cos θ_i, sin θ_i), d the
hitch-to-axle length. Its axle cannot slip sideways, (−sin θ_i, cos θ_i) · p_i' = 0, so

    θ_i' = (v_{i−1} / d) sin(θ_{i−1} − θ_i),   v_i = v_{i−1} cos(θ_{i−1} − θ_i),

with v_0 = v and v_i the forward speed of axle i. The state carries the hitch angles
β_i = θ_{i−1} − θ_i (the joints ``hitch_i``), β_i' = θ_{i−1}' − θ_i'. A hitch angle
reaching ``max_hitch_angle`` is a jack-knife: a fault that ``~/reset`` clears.

The number of trailers is the family's size (``trailers``, 0 … 10, default 2); the
inputs are the car's in either form (:data:`STEERING_INPUTS`).
"""

from __future__ import annotations

import dataclasses
import math

from nh_sim.models.base import PhysicalParameter, SizeParameter
from nh_sim.models.car import CAR_JOINTS, CAR_STATE, Car, SteeringRateCar

TRAILERS = SizeParameter('trailers', 2, 0, 10, 'N: the number of on-axle trailers')


def hitch_names(trailers: int) -> tuple[str, ...]:
    return tuple(f'hitch_{i}' for i in range(1, trailers + 1))


class Trailers:
    """What the car with N trailers adds to a car of either input form."""

    pose_array_topic = 'trailer_poses'  # geometry_msgs/PoseArray, odom frame: axle 1 … N
    parameters = Car.parameters + (
        PhysicalParameter('trailer_length', 0.4, 1e-3, 100.0,
                          'd: hitch (the axle midpoint of the body before) to the '
                          "trailer's axle midpoint (m)"),
        PhysicalParameter('max_hitch_angle', 1.2, 0.01, 3.0,
                          'the jack-knife limit of every hitch angle |beta_i| (rad)'),
    )

    @classmethod
    def sized_attributes(cls, size):
        return {'state_names': CAR_STATE + hitch_names(size),
                'joint_names': CAR_JOINTS + hitch_names(size)}

    def headings(self, x) -> list[float]:
        """θ_0 … θ_N: the car's heading, then each trailer's."""
        headings = [x[2]]
        for beta in x[len(CAR_STATE):]:
            headings.append(headings[-1] - beta)
        return headings

    def axles(self, x) -> list[tuple[float, float, float]]:
        """(x_i, y_i, θ_i) of every axle midpoint: the car's rear axle, then the trailers'."""
        headings = self.headings(x)
        poses = [(x[0], x[1], headings[0])]
        for theta in headings[1:]:
            px, py, _ = poses[-1]
            d = self.trailer_length
            poses.append((px - d * math.cos(theta), py - d * math.sin(theta), theta))
        return poses

    def hitch_rates(self, x, speed: float) -> list[float]:
        """β_i' = θ_{i−1}' − θ_i' with θ_i' = (v_{i−1}/d) sin β_i, v_i = v_{i−1} cos β_i."""
        turn = speed * math.tan(x[3]) / self.wheelbase  # θ_0'
        rates = []
        for beta in x[len(CAR_STATE):]:
            trailer_turn = speed * math.sin(beta) / self.trailer_length
            rates.append(turn - trailer_turn)
            turn, speed = trailer_turn, speed * math.cos(beta)
        return rates

    def car_rates(self, x, speed, phi_rate):
        return (*super().car_rates(x, speed, phi_rate), *self.hitch_rates(x, speed))

    def jackknife(self, x) -> int | None:
        """The first trailer (1 … N) whose hitch angle is at its limit, or None."""
        for i, beta in enumerate(x[len(CAR_STATE):], start=1):
            if not abs(beta) < self.max_hitch_angle:
                return i
        return None

    def fault(self, x):
        i = self.jackknife(x)
        if i is None:
            return None
        return (f'trailer {i} jack-knifed: |hitch_{i}| = {abs(x[len(CAR_STATE) + i - 1]):.6g} '
                f'rad reached max_hitch_angle {self.max_hitch_angle}')

    def state_problem(self, x):
        reason = super().state_problem(x)
        if reason is None and self.jackknife(x) is not None:
            return self.fault(x)
        return reason

    def outputs(self, x):
        """The car's outputs, the hitch angles and their rates appended; the trailers' axle
        midpoints and headings as ``poses`` (``trailer_poses``)."""
        car = super().outputs(x)
        rates = self.hitch_rates(x, float(x[4]))
        return dataclasses.replace(
            car, joint_positions=car.joint_positions + tuple(float(b) for b in x[len(CAR_STATE):]),
            joint_velocities=car.joint_velocities + tuple(rates),
            poses=tuple(tuple(float(v) for v in pose) for pose in self.axles(x)[1:]))


class CarWithTrailers(Trailers, Car):
    """The car of ``cmd_vel`` = (speed, yaw rate) pulling ``trailers`` trailers."""

    name = 'trailer'
    size_parameter = TRAILERS  # each class a family of its own (Model.of_size)
    size = TRAILERS.default
    state_names = CAR_STATE + hitch_names(size)
    joint_names = CAR_JOINTS + hitch_names(size)


class SteeringRateCarWithTrailers(Trailers, SteeringRateCar):
    """The car of ``cmd_vel`` = (speed, steering rate) pulling ``trailers`` trailers."""

    name = 'trailer_steering_rate'
    size_parameter = TRAILERS
    size = TRAILERS.default
    state_names = CAR_STATE + hitch_names(size)
    joint_names = CAR_JOINTS + hitch_names(size)


STEERING_INPUTS = {model.steering_input: model
                   for model in (CarWithTrailers, SteeringRateCarWithTrailers)}
