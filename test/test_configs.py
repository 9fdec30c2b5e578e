"""Every config YAML loads into its executable: known names, valid values, console script."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from nh_sim.main import SIMULATORS
from nh_sim.nodes.sim_node import common_specs

CONFIG = Path(__file__).resolve().parents[1] / 'config'


@pytest.mark.parametrize('executable', sorted(SIMULATORS))
def test_config_matches_the_declared_parameters(executable):
    model_class = SIMULATORS[executable]
    document = yaml.safe_load((CONFIG / f'{executable}.yaml').read_text())
    assert list(document) == [executable]
    values = document[executable]['ros__parameters']
    specs = {spec.name: spec for spec in common_specs(model_class)}
    assert set(values) <= set(specs), set(values) - set(specs)
    for name, value in values.items():
        assert type(value) is type(specs[name].default), name  # ROS typing is strict
        assert specs[name].problem(value) is None, name
    model = model_class(**{p.name: values[p.name] for p in model_class.parameters
                           if p.name in values})
    assert model.state_problem(np.array(values['initial_state'], dtype=float)) is None


def test_every_simulator_is_a_console_script():
    from importlib.metadata import entry_points
    scripts = {e.name for e in entry_points(group='console_scripts') if e.value.startswith('nh_sim')}
    assert set(SIMULATORS) <= scripts
