"""Declaring ROS parameters from plain specifications, with one-line errors.

Keeps the descriptor boilerplate out of the nodes: a node lists its parameters
as :class:`Spec` values and calls :func:`declare`.

Parameters are accepted as people type them: an integer where a double is meant
(``-p mass:=2``, ``ros2 param set /disk_sim mass 2``) and an integer list where a
double array is meant (``initial_state:=[0, 0, 0, 0, 0, 0]``) are taken as doubles,
at start-up and at run time, and then checked against the ranges like any double.
Nothing else changes type: a bool is never a number, a string is refused. A ``-p``
list that mixes integers and floats (``initial_state:=[0, 0, 2.0]``), which rcl refuses
before any node sees it ("Sequence should be of same type"), is passed on as doubles
(:func:`mixed_lists_as_doubles`); in a params file such a list still fails in rcl.

A name the node does not have is said, with the nearest one the node has: an override
at start-up (:func:`unknown_overrides`, logged once and kept for ``/diagnostics``) and a
run-time set (refused, :func:`unknown_parameter`).
"""

from __future__ import annotations

import dataclasses
import difflib
import re
import weakref
from typing import Any, Callable

from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
from rclpy.exceptions import (InvalidParameterTypeException,
                              InvalidParameterValueException)
from rclpy.node import Node
from rclpy.parameter import Parameter

YAML_BOOL_WORDS = {False: 'off', True: 'on'}

# the integer type a user types, and the double type it stands for
AS_DOUBLE = {Parameter.Type.INTEGER: Parameter.Type.DOUBLE,
             Parameter.Type.INTEGER_ARRAY: Parameter.Type.DOUBLE_ARRAY}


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
    check: Callable[[Any], str | None] | None = None

    def descriptor(self) -> ParameterDescriptor:
        descriptor = ParameterDescriptor(description=self.description, read_only=self.read_only)
        if self.low is not None and isinstance(self.default, int):
            descriptor.integer_range = [
                IntegerRange(from_value=int(self.low), to_value=int(self.high), step=1)]
        elif self.low is not None:
            descriptor.floating_point_range = [
                FloatingPointRange(from_value=float(self.low), to_value=float(self.high))]
        if self.choices:
            descriptor.additional_constraints = 'one of: ' + ', '.join(self.choices)
            # YAML 1.1 reads a bare off/on as a bool: accept it and store the word
            descriptor.dynamic_typing = bool(set(self.choices) & set(YAML_BOOL_WORDS.values()))
        return descriptor

    def problem(self, value: Any) -> str | None:
        """Checks a descriptor cannot express: choices, and ``check`` (array sizes...)."""
        if self.choices and value not in self.choices:
            hint = " (YAML reads a bare off as false: write 'off')" \
                if isinstance(value, bool) else ''
            return f'{value!r} is not one of {list(self.choices)}{hint}'
        return self.check(value) if self.check is not None else None


def as_double(parameter: Parameter, declared: Parameter.Type) -> Parameter:
    """``parameter`` as a double (array) when it is an integer (array) and ``declared``
    is that double type; otherwise ``parameter`` itself."""
    if AS_DOUBLE.get(parameter.type_) != declared:
        return parameter
    value = parameter.value
    double = float(value) if declared == Parameter.Type.DOUBLE else [float(v) for v in value]
    return Parameter(parameter.name, declared, double)


_ACCEPTING_INTEGERS = weakref.WeakSet()


def accept_integers(node: Node) -> None:
    """Run-time sets of ``node`` take an integer (array) for a declared double (array)."""
    if node in _ACCEPTING_INTEGERS:
        return
    _ACCEPTING_INTEGERS.add(node)

    def coerce(parameters: list[Parameter]) -> list[Parameter]:
        declared = {name: node.get_parameter(name).type_
                    for name in {p.name for p in parameters} if node.has_parameter(name)}
        return [as_double(p, declared[p.name]) if p.name in declared else p
                for p in parameters]
    node.add_pre_set_parameters_callback(coerce)


def declare(node: Node, specs: list[Spec]) -> dict[str, Any]:
    """Declare every spec on ``node`` and return the values (overrides applied).

    Integer overrides of double (array) parameters are taken as doubles, here and in
    later run-time sets (:func:`accept_integers`). Raises :class:`ParameterError`
    naming the first invalid parameter.
    """
    accept_integers(node)
    # rclpy (Jazzy) has no public accessor for the start-up overrides: coerce them in place
    overrides = node._parameter_overrides
    values = {}
    for spec in specs:
        if spec.name in overrides:
            overrides[spec.name] = as_double(
                overrides[spec.name], Parameter.Type.from_parameter_value(spec.default))
        try:
            value = node.declare_parameter(spec.name, spec.default, spec.descriptor()).value
        except InvalidParameterTypeException as error:
            raise ParameterError(spec.name, f'wrong type ({error}); expected the type of '
                                 f'the default {spec.default!r}') from None
        except InvalidParameterValueException as error:
            admissible = f'admissible [{spec.low}, {spec.high}]; ' if spec.low is not None else ''
            raise ParameterError(spec.name, admissible + str(error)) from None
        if isinstance(value, bool) and YAML_BOOL_WORDS[value] in spec.choices:
            value = YAML_BOOL_WORDS[value]
            node.set_parameters([Parameter(spec.name, value=value)])
        reason = spec.problem(value)
        if reason is not None:
            raise ParameterError(spec.name, reason)
        values[spec.name] = value
    return values


def refusal(specs: list[Spec], parameters) -> str | None:
    """Why a set-parameters request must be refused by the specs' own checks, or None."""
    by_name = {spec.name: spec for spec in specs}
    for parameter in parameters:
        spec = by_name.get(parameter.name)
        reason = spec.problem(parameter.value) if spec is not None else None
        if reason is not None:
            return f'{parameter.name}: {reason}'
    return None


def physical_specs(model_class) -> list[Spec]:
    """The model class's physical parameters as specs: the simulator's names and defaults."""
    return [Spec(p.name, float(p.default) if p.size is None else [float(v) for v in p.default],
                 p.description, *((p.low, p.high) if p.size is None else (None, None)))
            for p in model_class.parameters]


def unknown_parameter(name: str, known) -> str:
    """'unknown parameter 'mas' (did you mean 'mass'?)': ``name`` is not among ``known``."""
    near = difflib.get_close_matches(name, sorted(known), n=1, cutoff=0.6)
    hint = f" (did you mean '{near[0]}'?)" if near else ' (ros2 param list shows the names)'
    return f"unknown parameter '{name}'{hint}"


def unknown_overrides(node: Node) -> list[str]:
    """What :func:`unknown_parameter` says of each start-up override (``-p``, params file)
    that names no parameter ``node`` declared: rclpy ignores those silently. Call it once
    the node has declared everything."""
    # rclpy (Jazzy) has no public accessor for the start-up overrides (as in declare())
    known = node.list_parameters([], 0).names
    return [unknown_parameter(name, known) for name in node._parameter_overrides
            if not node.has_parameter(name)]


# one -p value that is a flow list of numbers, some integers, some not
_NUMBER = r'\s*[-+]?(?:\d+\.?\d*(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?)\s*'
_NUMBER_LIST = re.compile(rf'\[(?:{_NUMBER},)*{_NUMBER}\]')
_INTEGER = re.compile(r'\s*[-+]?\d+\s*')


def mixed_lists_as_doubles(args: list[str]) -> list[str]:
    """``args`` with each ``-p name:=[...]`` list of numbers that mixes integers and floats
    written as floats (``[0, 2.0]`` → ``[0.0, 2.0]``): rcl refuses a mixed list before
    the node could take its integers as doubles. Everything else is left as it is."""
    out = list(args)
    for i in range(1, len(out)):
        name, sep, value = out[i].partition(':=')
        if out[i - 1] not in ('-p', '--param') or not sep or not _NUMBER_LIST.fullmatch(value):
            continue
        items = value.strip()[1:-1].split(',')
        integers = [bool(_INTEGER.fullmatch(item)) for item in items]
        if any(integers) and not all(integers):
            out[i] = f'{name}:=[{", ".join(repr(float(item)) for item in items)}]'
    return out
