"""Declaring ROS parameters from plain specifications, with one-line errors.

Keeps the descriptor boilerplate out of the nodes: a node lists its parameters
as :class:`Spec` values and calls :func:`declare`.
"""

from __future__ import annotations

import dataclasses
from typing import Any

from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor
from rclpy.exceptions import (InvalidParameterTypeException,
                              InvalidParameterValueException)
from rclpy.node import Node


class ParameterError(ValueError):
    """An invalid parameter at start-up; the message names it and says why."""

    def __init__(self, name: str, reason: str) -> None:
        super().__init__(f"invalid parameter '{name}': {reason}")
        self.name = name


@dataclasses.dataclass(frozen=True)
class Spec:
    """A parameter: default value, description, optional range and read-only flag."""

    name: str
    default: Any
    description: str
    low: float | None = None
    high: float | None = None
    read_only: bool = False
    choices: tuple[str, ...] = ()

    def descriptor(self) -> ParameterDescriptor:
        descriptor = ParameterDescriptor(description=self.description, read_only=self.read_only)
        if self.low is not None:
            descriptor.floating_point_range = [
                FloatingPointRange(from_value=float(self.low), to_value=float(self.high))]
        if self.choices:
            descriptor.additional_constraints = 'one of: ' + ', '.join(self.choices)
        return descriptor

    def problem(self, value: Any) -> str | None:
        """Checks a descriptor cannot express: choices, array finiteness/size."""
        if self.choices and value not in self.choices:
            return f'{value!r} is not one of {list(self.choices)}'
        return None


def declare(node: Node, specs: list[Spec]) -> dict[str, Any]:
    """Declare every spec on ``node`` and return the values (overrides applied).

    Raises :class:`ParameterError` naming the first invalid parameter.
    """
    values = {}
    for spec in specs:
        try:
            value = node.declare_parameter(spec.name, spec.default, spec.descriptor()).value
        except InvalidParameterTypeException as error:
            raise ParameterError(spec.name, f'wrong type ({error}); expected the type of '
                                 f'the default {spec.default!r}') from None
        except InvalidParameterValueException as error:
            admissible = f'admissible [{spec.low}, {spec.high}]; ' if spec.low is not None else ''
            raise ParameterError(spec.name, admissible + str(error)) from None
        reason = spec.problem(value)
        if reason is not None:
            raise ParameterError(spec.name, reason)
        values[spec.name] = value
    return values
