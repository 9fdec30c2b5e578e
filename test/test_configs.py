"""Every config YAML loads into its executable: known names, valid values, console script."""

import numpy as np
import pytest

from nh_sim.main import SIMULATORS
from nh_sim.nodes.chosen_model_node import CHOICES  # models chosen by a parameter read first
from nh_sim.nodes.sim_node import common_specs
from rosutil import shipped_parameters


@pytest.mark.parametrize('executable', sorted(SIMULATORS))
def test_config_matches_the_declared_parameters(executable):
    model_class = SIMULATORS[executable]
    values = shipped_parameters(executable)
    selector = ()
    if executable in CHOICES:
        selector, models = CHOICES[executable]
        model_class = models[values.get(selector.name, selector.default)]
        selector = (selector,)
    specs = {spec.name: spec for spec in [*selector, *common_specs(model_class)]}
    assert set(values) <= set(specs), set(values) - set(specs)
    for name, value in values.items():
        assert type(value) is type(specs[name].default), name  # ROS typing is strict
        assert specs[name].problem(value) is None, name
    model = model_class(**{p.name: values[p.name] for p in model_class.parameters
                           if p.name in values})
    assert model.state_problem(np.array(values['initial_state'], dtype=float)) is None


def test_every_simulator_is_a_console_script():
    from importlib.metadata import entry_points
    scripts = {e.name for e in entry_points(group='console_scripts')
               if e.value.startswith('nh_sim')}
    assert set(SIMULATORS) <= scripts


@pytest.mark.parametrize('executable', ['planner', 'stabiliser', 'gait_planner'])
def test_controller_configs_name_declared_parameters(executable):
    from nh_sim.models import CartPendulum
    from nh_sim.nodes import gait_planner_node, planner_node, stabiliser_node
    from nh_sim.nodes.plant_parameters import plant_specs
    specs = {'planner': planner_node.SPECS, 'stabiliser': stabiliser_node.SPECS,
             'gait_planner': gait_planner_node.SPECS + gait_planner_node.PLANT_SPECS}[executable]
    specs = specs + plant_specs(CartPendulum)
    values = shipped_parameters(executable)
    known = {s.name: s for s in specs} | {p.name: None for p in CartPendulum.parameters
                                          if executable != 'gait_planner'}
    assert set(values) - {'use_sim_time'} <= set(known)
    for name, value in values.items():
        spec = known.get(name)
        if spec is not None:
            assert type(value) is type(spec.default) and spec.problem(value) is None, name


@pytest.mark.parametrize('executable, file', [('gait_planner', 'gait_planner'),
                                             ('stabiliser', 'stabiliser'),
                                             ('stabiliser', 'stabiliser_unicycle'),
                                             ('stabiliser', 'stabiliser_satellite'),
                                             ('stabiliser', 'stabiliser_bicycle'),
                                             ('planner', 'planner_heisenberg')])
def test_controller_configs_hold_no_copy_of_the_plant(executable, file):
    """The plant is written once, in the simulator's config: the controllers read it from
    the simulator node (plant_source: node)."""
    from nh_sim.models import CartPendulum, HeisenbergSystem, SatelliteRotor, UnicycleRotor
    from nh_sim.models.bicycle import WhippleBicycle
    from nh_sim.nodes.gait_planner_node import PLANT_SPECS
    values = shipped_parameters(executable, file)
    plant = {p.name for model in (CartPendulum, HeisenbergSystem, SatelliteRotor,
                                  UnicycleRotor, WhippleBicycle) for p in model.parameters} | {
        s.name for s in PLANT_SPECS}
    assert not set(values) & plant and values['plant_source'] == 'node', set(values) & plant


def test_the_gait_pair_simulator_config_has_drag():
    """config/roller_racer_gait.yaml: the plant the gait planner reads has drag."""
    from nh_sim.models import RollerRacer
    sim = shipped_parameters('roller_racer_sim', 'roller_racer_gait')
    specs = {spec.name: spec for spec in common_specs(RollerRacer)}
    assert set(sim) <= set(specs) and sim['mode'] == 'dynamic'
    assert all(type(v) is type(specs[k].default) and specs[k].problem(v) is None
               for k, v in sim.items())
    assert sim['wheel_damping'] > 0


def test_fleet_config_names_declared_parameters():
    from nh_sim.nodes.fleet_node import FLEET_MODELS
    values = shipped_parameters('fleet_sim')
    model_class = FLEET_MODELS[values['model']]
    specs = {spec.name: spec for spec in common_specs(model_class)}
    for vehicle in values['vehicles']:
        if vehicle in values:  # per-vehicle block: only initial_state
            assert set(values[vehicle]) == {'initial_state'}
            assert model_class().state_problem(
                np.array(values[vehicle]['initial_state'], dtype=float)) is None
    rest = {k: v for k, v in values.items() if k not in values['vehicles']}
    assert set(rest) - {'model', 'vehicles'} <= set(specs)
