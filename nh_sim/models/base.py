"""The Model contract shared by every simulated system.

A model is an immutable object holding validated physical parameters and the
equations of one mechanical system. It knows nothing of ROS: the generic
simulator node (:mod:`nh_sim.nodes.sim_node`) turns any model into a node.

A model class declares:

* ``parameters`` -- the physical parameters, each a :class:`PhysicalParameter`
  with its SI unit in the description and its admissible range;
* ``state_names`` -- the order of the state vector ``x`` (and of the node's
  ``initial_state`` parameter);
* ``input_names`` -- the efforts of the dynamic mode, in the order of
  ``effort_cmd`` (the node's read-only ``actuated_joints``);
* ``joint_names`` -- the joints reported on ``joint_states``;
* ``twist_fields`` -- the ``geometry_msgs/Twist`` fields the kinematic mode can
  realise, in the order of the kinematic input vector ``v`` (empty: no
  kinematic mode);
* ``modes`` -- the modes the model supports;
* ``size_parameter`` (a family only) -- a whole number that shapes the state (the Toda
  lattice's ``particles``, the rigid body's ``dimension``): ``of_size(n)`` is the class
  for n, its class attributes from ``sized_attributes(n)``; the simulator reads it first.

and implements ``rhs(x, u)`` (dynamic mode), ``kinematic(x, v)`` and
``kinematic_state(x, v)`` (kinematic mode), ``energy(x)`` and ``outputs(x)``.
The simulator reaches a mode only through ``stepper`` (by default RK4 over
``rate_field``), ``rate_field``, ``command_names``,
``constrain``, ``fault`` and ``applied_efforts``, so a model with a mode of its
own (the roller racer's prescribed gait) overrides those.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from typing import ClassVar, Mapping

import numpy as np

from nh_sim.integrators import DEFAULT_TOLERANCE, PAIRS, rk4_step_floats


def cos(x):
    """math.cos for a number (the fast single-vehicle path), numpy's for a batch."""
    return math.cos(x) if isinstance(x, float) else np.cos(x)


def sin(x):
    return math.sin(x) if isinstance(x, float) else np.sin(x)


@dataclasses.dataclass(frozen=True)
class PhysicalParameter:
    """A physical parameter, a number or a fixed-size tuple of numbers, each in a range.

    ``description`` states the symbol of the text and the SI unit.
    """

    name: str
    default: float | tuple[float, ...]
    low: float
    high: float
    description: str

    @property
    def size(self) -> int | None:
        """None for a number, the length for a tuple."""
        return len(self.default) if isinstance(self.default, tuple) else None

    def problem(self, value: object) -> str | None:
        """Return why ``value`` is not admissible, or None if it is."""
        if self.size is not None:
            if isinstance(value, (str, bytes)) or not hasattr(value, '__len__') \
                    or len(value) != self.size:
                return f'{self.name} needs {self.size} numbers, got {value!r}'
            for element in value:
                reason = self._number_problem(element)
                if reason is not None:
                    return reason
            return None
        return self._number_problem(value)

    def _number_problem(self, value: object) -> str | None:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            return f'{self.name} must be a number, got {value!r}'
        if not math.isfinite(value):
            return f'{self.name} must be finite, got {value}'
        if not self.low <= value <= self.high:
            return f'{self.name} = {value} is outside [{self.low}, {self.high}]'
        return None

    def convert(self, value):
        """The value as stored on a model: a float or a tuple of floats."""
        return float(value) if self.size is None else tuple(float(v) for v in value)


@dataclasses.dataclass(frozen=True)
class Outputs:
    """What a simulator publishes about one state.

    The pose is the reference point's position in the odometry frame and the
    orientation as a unit quaternion (w, x, y, z); the twist is expressed in
    the body frame (REP-105 ``base_link``); the joints follow ``joint_names``.
    A system without a pose (particles on a line) leaves the pose and twist None:
    its simulator publishes no ``odom`` (see :meth:`Model.has_pose`). ``poses`` are the
    planar poses of the model's other bodies (a car's trailers), published on the model's
    ``pose_array_topic``.
    """

    position: tuple[float, float, float] | None = None
    orientation: tuple[float, float, float, float] | None = None
    linear_velocity: tuple[float, float, float] | None = None
    angular_velocity: tuple[float, float, float] | None = None
    joint_positions: tuple[float, ...] = ()
    joint_velocities: tuple[float, ...] = ()
    poses: tuple[tuple[float, float, float], ...] = ()  # other bodies' (x, y, yaw)


def planar_outputs(x: float, y: float, yaw: float, forward: float, lateral: float,
                   yaw_rate: float, joint_positions=(), joint_velocities=()) -> Outputs:
    """Outputs of a vehicle moving in the plane (SE(2)): pose and body twist."""
    half = 0.5 * yaw
    return Outputs(
        position=(float(x), float(y), 0.0),
        orientation=(math.cos(half), 0.0, 0.0, math.sin(half)),
        linear_velocity=(float(forward), float(lateral), 0.0),
        angular_velocity=(0.0, 0.0, float(yaw_rate)),
        joint_positions=tuple(float(q) for q in joint_positions),
        joint_velocities=tuple(float(q) for q in joint_velocities),
    )


@dataclasses.dataclass(frozen=True)
class SizeParameter:
    """A whole number that shapes the state (the Toda lattice's particles, the rigid
    body's dimension n): read once, before the model class is chosen
    (:meth:`Model.of_size`), and never changed while a simulator runs."""

    name: str
    default: int
    low: int
    high: int
    description: str

    def problem(self, value: object) -> str | None:
        if isinstance(value, bool) or not isinstance(value, int):
            return f'{self.name} must be a whole number, got {value!r}'
        if not self.low <= value <= self.high:
            return f'{self.name} = {value} is outside [{self.low}, {self.high}]'
        return None


@functools.cache
def _class_of_size(family: type, size: int) -> type:
    return type(f'{family.__name__}{size}', (family,),
                {'size': size, '__module__': family.__module__,
                 **family.sized_attributes(size)})


class Model:
    """Base class: parameter validation and the shape of the contract."""

    name: ClassVar[str] = ''
    parameters: ClassVar[tuple[PhysicalParameter, ...]] = ()
    state_names: ClassVar[tuple[str, ...]] = ()
    input_names: ClassVar[tuple[str, ...]] = ()
    joint_names: ClassVar[tuple[str, ...]] = ()
    twist_fields: ClassVar[tuple[str, ...]] = ()
    pose_array_topic: ClassVar[str | None] = None  # a PoseArray of Outputs.poses, if any
    modes: ClassVar[tuple[str, ...]] = ('dynamic',)
    batchable: ClassVar[bool] = False  # rhs/kinematic/constrain accept (n, N) state batches
    # the simulator's default integrator (nh_sim.simulation.INTEGRATORS), chosen by
    # measurement (bench/accuracy.py, README "Integrators")
    default_integrator: ClassVar[str] = 'rk4'
    default_tolerance: ClassVar[tuple[float, float]] = DEFAULT_TOLERANCE  # of dopri5
    # a family of models whose state size depends on a whole number (None: one size);
    # ``size`` is the value of this class, the family's class has the default
    size_parameter: ClassVar[SizeParameter | None] = None
    size: ClassVar[int | None] = None

    @classmethod
    def sized_attributes(cls, size: int) -> dict:
        """The class attributes (state_names, joint_names, ...) of the family at ``size``."""
        raise NotImplementedError

    @classmethod
    def of_size(cls, size: int) -> type['Model']:
        """The model class of this family for ``size``: one class per size, made once;
        the family's own class for its default size."""
        family = next(c for c in cls.__mro__ if 'size_parameter' in vars(c))
        reason = family.size_parameter.problem(size)
        if reason is not None:
            raise ValueError(reason)
        return family if size == family.size else _class_of_size(family, size)

    @classmethod
    def has_pose(cls) -> bool:
        """Whether the outputs carry a pose and twist (odometry); a lattice of
        particles on a line has none."""
        model = cls()
        return model.outputs(model.default_state()).position is not None

    def __init__(self, **values: float) -> None:
        known = {p.name for p in self.parameters}
        unknown = sorted(set(values) - known)
        if unknown:
            raise ValueError(f'unknown parameter(s) {unknown} for {type(self).__name__}')
        merged = {p.name: p.default for p in self.parameters}
        merged.update(values)
        reason = self.problem(merged)
        if reason is not None:
            raise ValueError(reason)
        for parameter in self.parameters:
            object.__setattr__(self, parameter.name, parameter.convert(merged[parameter.name]))

    def __setattr__(self, key, value):
        raise AttributeError(f'{type(self).__name__} is immutable; use with_parameters()')

    @classmethod
    def problem(cls, values: Mapping[str, float]) -> str | None:
        """Return why the parameter set ``values`` is not admissible, or None."""
        for parameter in cls.parameters:
            reason = parameter.problem(values[parameter.name])
            if reason is not None:
                return reason
        return cls.consistency_problem(values)

    @classmethod
    def consistency_problem(cls, values: Mapping[str, float]) -> str | None:
        """Relations between parameters (e.g. I1 > I2 > I3); none by default."""
        return None

    @property
    def parameter_values(self) -> dict[str, float]:
        return {p.name: getattr(self, p.name) for p in self.parameters}

    def with_parameters(self, **changes: float) -> 'Model':
        """A copy with some parameters changed (validated like the constructor)."""
        return type(self)(**{**self.parameter_values, **changes})

    def default_state(self) -> np.ndarray:
        """The state the simulator starts from unless ``initial_state`` is given."""
        return np.zeros(len(self.state_names))

    def state_problem(self, x: np.ndarray) -> str | None:
        """Why the state ``x`` cannot be simulated (wrong size, non-finite), or None."""
        if len(x) != len(self.state_names):
            return (f'a state has {len(self.state_names)} values '
                    f'{list(self.state_names)}, got {len(x)}')
        if not np.all(np.isfinite(x)):
            return 'a state must be finite'
        return None

    def rates(self, x, u) -> tuple:
        """Dynamic mode: dx/dt under the efforts ``u`` (order ``input_names``), as a tuple.

        Written with :func:`cos`/:func:`sin` so that it runs on plain floats (the
        simulator's hot path: per-step numpy calls on 6-element arrays cost more than
        the arithmetic) and on rows of an (n, N) batch alike."""
        raise NotImplementedError

    def carried_state(self, previous: 'Model', x):
        """The state this model continues from when it replaces ``previous`` (the same
        system with other parameters) at the state ``x``: ``x`` itself by default."""
        return x

    def conserved(self, x) -> dict[str, float]:
        """The integrals of the motion besides the energy that ``/diagnostics`` reports
        (name: value); none by default."""
        return {}

    def rhs(self, x, u) -> np.ndarray:
        """``rates`` as an array."""
        return np.array(self.rates(x, u))

    def kinematic_rates(self, x, v) -> tuple:
        """Kinematic mode: dx/dt under the velocity inputs ``v`` (order ``twist_fields``)."""
        raise NotImplementedError

    def kinematic(self, x, v) -> np.ndarray:
        return np.array(self.kinematic_rates(x, v))

    def kinematic_state(self, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        """The state ``x`` with its velocity coordinates set to realise ``v``."""
        raise NotImplementedError

    # --- what the generic simulator asks of every model, per mode ---------------

    def rate_field(self, mode: str):
        """f(t, x, command) -> tuple of ``mode``; t is the time since the mode (re)started."""
        if mode == 'dynamic':
            return lambda t, x, u: self.rates(x, u)
        if mode == 'kinematic':
            return lambda t, x, v: self.kinematic_rates(x, v)
        raise ValueError(f'{type(self).__name__} has no mode {mode!r}')

    def stepper(self, mode: str, dt: float):
        """step(t, x, command) -> the state after one RK4 step of ``dt`` in ``mode``, on
        plain float lists (the simulator's hot path). This default runs
        :func:`~nh_sim.integrators.rk4_step_floats` over ``rate_field``; declared
        models return a generated fused step."""
        field, dt = self.rate_field(mode), float(dt)
        return lambda t, x, command: rk4_step_floats(field, t, x, command, dt)

    def pair(self, mode: str, rtol: float, atol: float, method: str = 'dopri5'):
        """pair(t, x, command, h, k1) -> (new, rate at new, error norm): one step of
        ``mode`` on float lists by the Dormand–Prince 5(4) pair
        (:func:`~nh_sim.integrators.dopri5_pair_floats`) or, ``method='dop853'``, the
        8(5,3) one (:func:`~nh_sim.integrators.dop853_pair_floats`), over ``rate_field``;
        declared models return a generated fused 5(4) pair."""
        return PAIRS[method](self.rate_field(mode), rtol, atol)

    def projection(self, mode: str):
        """(project(x) -> state, rates(x, u)), compilable (:mod:`nh_sim.compiled`), where
        ``constrain`` in ``mode`` is ``project`` (a function of the state alone, on float
        tuples) and ``rates`` the rate field there: the simulation then projects within
        its compiled loops (nh_sim.integrators), the same arithmetic as ``constrain``
        between them. None (this default): ``constrain`` acts in Python."""
        return None

    def vector_field(self, mode: str):
        """``rate_field`` returning arrays (for array states and batches)."""
        field = self.rate_field(mode)
        return lambda t, x, u: np.array(field(t, x, u))

    def command_names(self, mode: str) -> tuple[str, ...]:
        """The command vector of ``mode``: efforts, Twist fields, or none."""
        return {'dynamic': self.input_names, 'kinematic': self.twist_fields}.get(mode, ())

    def constrain(self, mode: str, t: float, x: np.ndarray, command: np.ndarray) -> np.ndarray:
        """The state after a step ending at mode time ``t`` (and at start, t = 0):
        kinematic velocities set, joint limits enforced, prescribed shapes imposed."""
        return self.kinematic_state(x, command) if mode == 'kinematic' else x

    def clipped(self, mode: str, command: np.ndarray) -> tuple[np.ndarray, str | None]:
        """(the command of ``mode`` the model realises, the name of the limit that clipped
        it, or None): a command past a limit (the car's steering angle) is taken at the
        limit, and the simulator counts which limit on ``/diagnostics``. Unclipped by
        default."""
        return command, None

    def fault(self, x: np.ndarray) -> str | None:
        """Why the simulation cannot go on from ``x`` (e.g. a fall), or None."""
        return None

    def applied_efforts(self, mode: str, t: float, x: np.ndarray,
                        command: np.ndarray) -> tuple[float, ...]:
        """The effort on each joint of ``joint_names`` (none in kinematic mode)."""
        if mode != 'dynamic':
            return (0.0,) * len(self.joint_names)
        index = {name: i for i, name in enumerate(self.input_names)}
        return tuple(float(command[index[j]]) if j in index else 0.0 for j in self.joint_names)

    def energy(self, x: np.ndarray) -> float:
        raise NotImplementedError

    def outputs(self, x: np.ndarray) -> Outputs:
        raise NotImplementedError


class AttitudeState:
    """A mixin for models whose state begins with the attitude quaternion
    (q_w, q_x, q_y, q_z), body to fixed frame: it is kept on SO(3) by renormalising
    after every step (as the text's rigid bodies need no more), and a state must start
    with a unit quaternion."""

    def constrain(self, mode, t, x, command):
        state = np.array(x, dtype=float)
        state[:4] /= math.sqrt(state[:4] @ state[:4])
        return state

    def state_problem(self, x):
        reason = super().state_problem(x)
        if reason is None and not abs(np.linalg.norm(x[:4]) - 1.0) < 1e-6:
            return 'the attitude quaternion (q_w, q_x, q_y, q_z) must have unit norm'
        return reason
