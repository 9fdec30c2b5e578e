"""Simulators whose model is chosen at start-up by one read-only parameter.

``knife_edge_sim``'s ``principle`` (``lagrange_dalembert`` | ``vakonomic``: the state
``[x, y, phi, v, phi_dot]`` or ``[x, y, phi, x_dot, y_dot, phi_dot, lambda]``), the same
of ``disk_sim`` (``[x, y, phi, theta, phi_dot, theta_dot]`` or ``[x, y, phi, theta,
x_dot, y_dot, phi_dot, theta_dot, mu_1, mu_2]``) and
``rattleback_sim``'s ``shape`` (``ellipsoid`` | ``paraboloid``, each with its own
parameters) and ``car_sim``'s and ``trailer_sim``'s ``steering_input`` (``yaw_rate`` |
``steering_rate``: what cmd_vel's angular.z is) are read first and choose the model class; everything else is the generic
simulator's (:class:`~nh_sim.nodes.sim_node.SimNode`), and the choice is reported in
``/diagnostics``.
"""

from __future__ import annotations

from nh_sim.models import car, car_dynamics, knife_edge, trailer, vertical_disk
from nh_sim.models.rattleback import SHAPES
from nh_sim.nodes.guarded import GuardedNode
from nh_sim.nodes.parameters import Spec, declare
from nh_sim.nodes.sim_node import SimNode

PRINCIPLE = Spec('principle', 'lagrange_dalembert', 'the equations of motion: '
                 'lagrange_dalembert (dynamic nonholonomic, the mechanics) or vakonomic '
                 '(variational nonholonomic, the multipliers are states)',
                 read_only=True, choices=tuple(knife_edge.PRINCIPLES))
SHAPE = Spec('shape', 'ellipsoid', 'the surface of the body: ellipsoid (semi_axes, '
             'com_offset) or paraboloid (curvatures, vertex_depth)',
             read_only=True, choices=tuple(SHAPES))
STEERING_INPUT = Spec('steering_input', 'yaw_rate', "what cmd_vel's angular.z is: yaw_rate "
                      '(rad/s, turned into the steering angle atan(wheelbase r / v), as '
                      "ros2_controllers' steering controllers do) or steering_rate (rad/s: "
                      "phi', the chained form's second input)",
                      read_only=True, choices=tuple(car.STEERING_INPUTS))
CHOICES = {'knife_edge_sim': (PRINCIPLE, knife_edge.PRINCIPLES),
           'disk_sim': (PRINCIPLE, vertical_disk.PRINCIPLES),
           'rattleback_sim': (SHAPE, SHAPES),
           'car_sim': (STEERING_INPUT, car_dynamics.STEERING_INPUTS),
           'trailer_sim': (STEERING_INPUT, trailer.STEERING_INPUTS)}


class ChosenModelNode(SimNode):
    """A :class:`SimNode` of the model that the parameter ``choice`` names."""

    def __init__(self, choice: Spec, models: dict, node_name: str, **node_kwargs) -> None:
        GuardedNode.__init__(self, node_name, **node_kwargs)
        self._choice = (choice.name, declare(self, [choice])[choice.name])
        self._setup(models[self._choice[1]])

    def _extra_diagnostics(self) -> dict:
        return super()._extra_diagnostics() | dict([self._choice])
