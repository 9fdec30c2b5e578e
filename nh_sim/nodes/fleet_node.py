"""fleet_sim: N vehicles of one model in one process, stepped as one batched array.

Parameters ``model`` (``disk`` | ``sleigh``) and ``vehicles`` (namespaces,
e.g. [robot1, robot2]) are read first; every vehicle then has its topics under
its namespace exactly as ``disk_sim -r __ns:=/robotK`` would (``robotK/odom``,
``robotK/joint_states``, ``robotK/cmd_vel`` or ``robotK/effort_cmd``) and its own
``robotK.initial_state`` (default: ``initial_state``); ``~/reset`` resets them all
(no per-vehicle services: every entity costs each executor wait, see bench/fleet.py).
All the common parameters of the simulators apply to the whole fleet. Several
fleet_sim processes on several hosts in one ROS domain make a larger fleet: DDS does
the distribution.
"""

from __future__ import annotations

import numpy as np

from nh_sim.fleet import FleetSimulation
from nh_sim.models import ChaplyginSleigh, VerticalDisk
from nh_sim.nodes.guarded import GuardedNode
from nh_sim.nodes.parameters import ParameterError, Spec, declare
from nh_sim.nodes.sim_node import SimNode

FLEET_MODELS = {model.name: model for model in (VerticalDisk, ChaplyginSleigh)}


class FleetNode(SimNode):
    """A :class:`SimNode` whose simulation is a :class:`FleetSimulation`."""

    def __init__(self, node_name: str = 'fleet_sim', **node_kwargs) -> None:
        GuardedNode.__init__(self, node_name, **node_kwargs)
        first = declare(self, [
            Spec('model', 'disk', 'the model of every vehicle', read_only=True,
                 choices=tuple(FLEET_MODELS)),
            Spec('vehicles', ['robot1'], 'the namespaces of the vehicles', read_only=True),
        ])
        names = [name.strip('/') for name in first['vehicles']]
        if not names or '' in names or len(set(names)) != len(names):
            raise ParameterError('vehicles', f'needs distinct non-empty names, got {names}')
        self._names = names
        self._prefixes = tuple(f'{name}/' for name in names)
        self._setup(FLEET_MODELS[first['model']])

    def _initial_state_of(self, name: str):
        parameter = f'{name}.initial_state'
        if self.has_parameter(parameter):
            return self.get_parameter(parameter).value
        state = declare(self, [Spec(parameter, list(self._initial_state),
                                    f'initial state of {name} (state_names order)')])[parameter]
        problem = self._problem({parameter: state})
        if problem is not None:
            raise ParameterError(*problem)
        return state

    def _problem(self, values: dict) -> tuple[str, str] | None:
        """Also each vehicle's ``<name>.initial_state``, checked when it is set."""
        for name in getattr(self, '_names', ()):
            parameter = f'{name}.initial_state'
            if parameter in values:
                reason = self._model_class().state_problem(
                    np.asarray(values[parameter], dtype=float))
                if reason is not None:
                    return parameter, reason
        return super()._problem(values)

    integrator = 'rk4'  # the batched FleetSimulation steps with RK4 only

    def _build_simulation(self, values):
        if values['integrator'] != 'rk4':
            raise ParameterError('integrator', 'fleet_sim steps with rk4 only')
        sim = FleetSimulation(self._model, self._mode, self._dt,
                              [self._initial_state_of(name) for name in self._names]).compile()
        if sim.compile_problem is not None:  # (nh_sim.compiled)
            self.get_logger().warning(f'stepping interpreted: numba cannot compile the '
                                      f'steps ({sim.compile_problem})')
        return sim

    @property
    def sim_time(self) -> float:
        return self._sim.time

    def _set_command(self, index: int, command) -> None:
        self._sim.commands[:, index] = command

    def _fault(self):
        faults = [f'{name}: {fault}' for name, fault in zip(self._names, self._sim.faults)
                  if fault is not None]
        return '; '.join(faults) if faults else None

    def _vehicle_outputs(self):
        sim = self._sim
        return [(vehicle, sim.state(i), self._model.outputs(sim.state(i)),
                 sim.applied_efforts(i)) for i, vehicle in enumerate(self._vehicles)]

    def _reset(self) -> None:
        for i, name in enumerate(self._names):
            self._sim.reset(i, self._initial_state_of(name))

    def _extra_diagnostics(self) -> dict:
        return {'vehicles': str(len(self._names))}
