"""The shipped simulator configs (config/<executable>.yaml) as in-process simulations, and
their trajectories against a tight-tolerance reference, without ROS: what
test/test_accuracy.py checks and bench/accuracy.py measures."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml
from scipy.integrate import solve_ivp

from nh_sim.main import SIMULATORS
from nh_sim.nodes.chosen_model_node import CHOICES
from nh_sim.simulation import Simulation

REPO = Path(__file__).resolve().parents[1]
HORIZON = 10.0  # s: the demo horizon every shipped config is judged over
REFERENCE_TOLERANCE = 1e-12  # DOP853's rtol and atol for the reference


def config(executable: str) -> dict:
    document = yaml.safe_load((REPO / 'config' / f'{executable}.yaml').read_text())
    return document[f'/**/{executable}']['ros__parameters']


def model_of(executable: str, values: dict):
    model_class = SIMULATORS[executable]
    if executable in CHOICES:
        selector, models = CHOICES[executable]
        model_class = models[values.get(selector.name, selector.default)]
    if model_class.size_parameter is not None:
        size = model_class.size_parameter
        model_class = model_class.of_size(values.get(size.name, size.default))
    return model_class(**{p.name: values[p.name] for p in model_class.parameters
                          if p.name in values})


def shipped_values(executable: str, **overrides) -> dict:
    """The node's parameters of the shipped config, ``overrides`` on top."""
    return {'publish_rate': 50.0, **config(executable), **overrides}


def shipped_simulation(executable: str, **overrides) -> Simulation:
    """The simulation the node runs with its shipped config (``overrides``: parameters)."""
    values = shipped_values(executable, **overrides)
    model = model_of(executable, values)
    return Simulation.as_node(model, values.get('mode', model.modes[0]),
                              values.get('initial_state'),
                              integrator=values.get('integrator'), dt=values.get('dt', 0.001),
                              publish_rate=values['publish_rate'],
                              tolerance=values.get('tolerance'))


def published(executable: str, horizon: float = HORIZON, **overrides):
    """(simulation, times, states) at every publish instant of the shipped config up to
    ``horizon``."""
    sim = shipped_simulation(executable, **overrides)
    every = max(1, round(1.0 / (shipped_values(executable, **overrides)['publish_rate']
                                * sim.dt)))
    return (sim, *sim.run(horizon, every))


def reference(sim: Simulation, times, tolerance: float = REFERENCE_TOLERANCE) -> np.ndarray:
    """The states at ``times`` from sim's initial state under its (held) command, by
    scipy's DOP853 at rtol = atol = ``tolerance`` (default 1e-12), the model's constrain
    applied at the end (for the attitude's norm, a kinematic mode's velocities)."""
    model, mode, command = sim.model, sim.mode, sim.command
    field = model.vector_field(mode)
    solution = solve_ivp(lambda t, x: field(t, x, command), (times[0], times[-1]),
                         sim.state, method='DOP853', t_eval=times, rtol=tolerance,
                         atol=tolerance)
    return np.array([model.constrain(mode, t, x, command)
                     for t, x in zip(times, solution.y.T)])
