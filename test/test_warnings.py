"""Input that does nothing is said once, naming the fix, then kept in /diagnostics: each
node started as a user starts it (console script, shipped config, a slip of the user's).

- a command on the topic the mode does not use (sleigh_sim dynamic: cmd_vel; disk_sim
  kinematic: effort_cmd), sent many times, logs one warning;
- an override the node does not have (``-p mas:=2.0``) says the nearest name, in a
  simulator and in a controller (the check is the shared start-up's);
- a run-time set of a parameter the node does not have is refused naming it;
- a ``-p`` list mixing integers and floats is taken as doubles (rcl alone refuses it);
- a gain given while its margin sets it (``-p kappa:=40.0`` with the shipped
  ``kappa_margin: 2.0``) says that it is not used and how to give it;
- a controller beside another plant's simulator (the stabiliser's cart config beside
  satellite_sim) names the ``system`` whose joints it sees and its shipped pairing.
"""

import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Twist
from rcl_interfaces.srv import GetParameters
from std_msgs.msg import Float64MultiArray

from nh_sim.nodes.parameters import mixed_lists_as_doubles, unknown_parameter
from rosutil import REPO, NodeProcess, diagnostics_of, stop_all

NS = '/test_warnings'
SLEIGH_TWIST = ('cmd_vel ignored: mode is dynamic; start with -p mode:=kinematic or send '
                'effort_cmd')
DISK_EFFORT = ('effort_cmd ignored: mode is kinematic; start with -p mode:=dynamic or send '
               'cmd_vel')
MASS = "unknown parameter 'mas' (did you mean 'mass'?)"
SPEED = "unknown parameter 'max_sped' (did you mean 'max_speed'?)"
SPACES = {'sleigh_sim': 's', 'disk_sim': 'd', 'planner': 'p', 'satellite_sim': 't',
          'stabiliser': 't'}  # each node's namespace under NS


def as_users_start(executable, *slip):
    """``executable`` in its namespace under NS, from its shipped config, with ``slip``."""
    return NodeProcess(executable, '-r', f'__ns:={NS}/{SPACES[executable]}', '--params-file',
                       str(REPO / 'config' / f'{executable}.yaml'), *slip)


@pytest.fixture(scope='module')
def started(module_probe):
    """sleigh_sim, disk_sim, the planner, and the satellite beside the cart's stabiliser: as
    users start them, from their shipped configs, with a slip each."""
    processes = {
        'sleigh_sim': as_users_start('sleigh_sim', '-p', 'mas:=2.0',
                                     '-p', 'initial_state:=[0, 0, 0, -0.5, 1]'),
        'disk_sim': as_users_start('disk_sim'),
        'planner': as_users_start('planner', '-p', 'max_sped:=1.0'),
        'satellite_sim': as_users_start('satellite_sim'),
        'stabiliser': as_users_start('stabiliser', '-p', 'kappa:=40.0'),
    }
    diagnostics = module_probe.listen(DiagnosticArray, '/diagnostics')
    try:
        module_probe.wait_for(
            lambda: all(diagnostics_of(diagnostics, f'{NS}/{SPACES[e]}/{e}: ') for e in processes)
            or not all(p.running() for p in processes.values()), 60.0,
            'diagnostics from the five nodes')
        assert all(p.running() for p in processes.values()), \
            {e: p.output()[-1500:] for e, p in processes.items()}
        yield processes, diagnostics
    finally:
        stop_all(processes.values())


def warned(probe, diagnostics, node, text):
    """The node's diagnostics once their ``warnings`` say ``text``."""
    return probe.wait_for(lambda: (d := diagnostics_of(diagnostics, node)) is not None
                          and text in d['warnings'] and d, 20.0, f'{node}: {text!r}')


def test_a_command_on_the_unused_topic_warns_once(module_probe, started):
    processes, diagnostics = started
    publishers = [(module_probe.publisher(msg_type, f'{NS}/{ns}/{topic}'), msg)
                  for ns in ('s', 'd') for topic, msg_type, msg in (
                      ('cmd_vel', Twist, Twist()),
                      ('effort_cmd', Float64MultiArray, Float64MultiArray(data=[0.0, 0.0])))]
    for _ in range(20):
        for publisher, msg in publishers:
            publisher.publish(msg)
    warned(module_probe, diagnostics, f'{NS}/s/sleigh_sim', SLEIGH_TWIST)
    warned(module_probe, diagnostics, f'{NS}/d/disk_sim', DISK_EFFORT)
    for _ in range(20):  # and no more lines, however many come
        for publisher, msg in publishers:
            publisher.publish(msg)
    module_probe.wait_messages('/diagnostics', 4)
    assert processes['sleigh_sim'].output().count(SLEIGH_TWIST) == 1
    assert processes['disk_sim'].output().count(DISK_EFFORT) == 1
    # the commands the mode takes are untouched: sleigh_sim took its effort_cmd
    assert int(diagnostics_of(diagnostics, f'{NS}/s/sleigh_sim')['accepted_commands']) > 0


def test_an_unknown_override_says_the_nearest_name(module_probe, started):
    processes, diagnostics = started
    warned(module_probe, diagnostics, f'{NS}/s/sleigh_sim', MASS)
    warned(module_probe, diagnostics, f'{NS}/p/planner', SPEED)
    assert processes['sleigh_sim'].output().count(MASS) == 1


def test_setting_an_unknown_parameter_is_refused_by_name(module_probe, started):
    result, = module_probe.set_parameters(f'{NS}/s/sleigh_sim', mas=2.0)
    assert not result.successful and result.reason == MASS
    result, = module_probe.set_parameters(f'{NS}/s/sleigh_sim', mass=2)  # still taken
    assert result.successful, result.reason


def test_a_controller_beside_another_plant_names_the_system_that_fits(module_probe, started):
    _, diagnostics = started
    status = module_probe.wait_for(
        lambda: (d := diagnostics_of(diagnostics, f'{NS}/t/stabiliser')) is not None
        and 'lacks' in d['_message'] and d, 20.0, 'the stabiliser not acting on the satellite')
    assert ("joint_states lacks the joint(s) ['cart', 'pendulum'] of the plant: these are the "
            "joints of system satellite; start with -p system:=satellite or --params-file "
            "config/stabiliser_satellite.yaml") in status['_message'], status


def test_a_gain_its_margin_overrules_says_so(module_probe, started):
    processes, diagnostics = started
    text = ('kappa ignored: kappa is not used while kappa_margin is 2 (it makes kappa 2 times '
            'its bound, following the plant): give kappa with kappa_margin 0 '
            '(-p kappa_margin:=0.0)')
    warned(module_probe, diagnostics, f'{NS}/t/stabiliser', text)
    assert processes['stabiliser'].output().count(text) == 1


def test_a_mixed_integer_and_float_list_is_taken_as_doubles(module_probe, started):
    answer = module_probe.call(GetParameters, f'{NS}/s/sleigh_sim/get_parameters',
                               GetParameters.Request(names=['initial_state']))
    assert list(answer.values[0].double_array_value) == [0.0, 0.0, 0.0, -0.5, 1.0]


def test_only_mixed_number_lists_change():
    args = ['--ros-args', '-p', 'a:=[0, 0, 2.0]', '-p', 'b:=[0, 1]', '-p', 'c:=[1.5, 2e3]',
            '-p', "d:=['x', 1, 2.0]", '-r', 'e:=[0, 2.0]', '-p', 'f:=-1']
    assert mixed_lists_as_doubles(args) == [
        '--ros-args', '-p', 'a:=[0.0, 0.0, 2.0]', *args[3:]]
    assert unknown_parameter('zzz', ['mass']) == \
        "unknown parameter 'zzz' (ros2 param list shows the names)"
