"""toda_sim over real topics: joint_states particle_k, no odometry, the oracles of §1.13.

One lattice of 4 from the shipped config (as fast as possible, in the root namespace,
where the config's key applies) and one of 6 given by ``particles``, started once for
the module.
"""

import numpy as np
import pytest
from rcl_interfaces.srv import GetParameters
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray

from nh_sim.models import TodaLattice
from rosutil import REPO, NodeProcess, run_to_exit, stamp_seconds, started, stop_all

FOUR, SIX = '', '/test_toda_six'  # the config's key toda_sim is the root node /toda_sim
LOCKSTEP = '/test_toda_lockstep'
SIX_X0 = [-5.0, -3.0, -1.0, 1.0, 3.0, 5.0, 1.0, 0.6, 0.2, -0.2, -0.6, -1.0]


def started_with_config(**parameters):
    args = ['--params-file', str(REPO / 'config/toda_sim.yaml')]
    for name, value in parameters.items():
        args += ['-p', f'{name}:={value}']
    return NodeProcess('toda_sim', *args)


@pytest.fixture(scope='module')
def sims():
    processes = {
        'four': started_with_config(real_time_factor=0.0),
        'six': started('toda_sim', SIX, particles=6, initial_state=SIX_X0,
                       real_time_factor=5.0),
        'lockstep': started('toda_sim', LOCKSTEP, lockstep=True, particles=3),
    }
    yield processes
    codes = dict(zip(processes, stop_all(processes.values())))
    assert all(code == 0 for code in codes.values()), codes


def state_of(message):
    return np.array(list(message.position) + list(message.velocity))


def test_joint_states_carry_the_particles_and_there_is_no_odometry(sims, probe):
    joints = probe.listen(JointState, f'{SIX}/joint_states')
    probe.wait_messages(f'{SIX}/joint_states', 20, timeout=20.0)
    assert joints[-1].name == [f'particle_{k}' for k in range(1, 7)]
    assert list(joints[-1].effort) == [0.0] * 6
    topics = dict(probe.node.get_topic_names_and_types())
    assert f'{SIX}/joint_states' in topics
    assert f'{SIX}/odom' not in topics and f'{SIX}/ground_truth' not in topics
    request = GetParameters.Request(names=['particles', 'state_names'])
    values = probe.call(GetParameters, f'{SIX}/toda_sim/get_parameters', request).values
    assert values[0].integer_value == 6
    assert list(values[1].string_array_value) == list(TodaLattice.of_size(6).state_names)
    result = probe.set_parameters(f'{SIX}/toda_sim', particles=5)[0]
    assert not result.successful  # read-only


def test_energy_and_spectrum_conserved_over_topics(sims, probe):
    model = TodaLattice.of_size(6)()
    joints = probe.listen(JointState, f'{SIX}/joint_states')
    received = probe.wait_messages(f'{SIX}/joint_states', 100, timeout=30.0)
    spectrum = np.linalg.eigvalsh(model.lax_pair(SIX_X0)[0])
    energy = model.energy(SIX_X0)
    worst_spectrum = max(np.max(np.abs(np.linalg.eigvalsh(model.lax_pair(state_of(m))[0])
                                       - spectrum)) for m in received)
    worst_energy = max(abs(model.energy(state_of(m)) - energy) for m in received)
    print(f'over topics: spectrum of L {worst_spectrum:.1e}, H {worst_energy:.1e}')
    assert worst_spectrum < 1e-9 and worst_energy < 1e-9
    assert len({stamp_seconds(m) for m in joints}) > 50


def test_the_shipped_lattice_scatters_at_minus_twice_the_eigenvalues(sims, probe):
    model = TodaLattice()
    joints = probe.listen(JointState, f'{FOUR}/joint_states')
    x0 = [-2.0, -0.5, 0.5, 2.0, 1.5, 0.3, -0.2, -1.0]  # config/toda_sim.yaml
    prediction = np.sort(-2 * np.linalg.eigvalsh(model.lax_pair(x0)[0]))
    late = probe.wait_for(lambda: joints and stamp_seconds(joints[-1]) >= 40.0
                          and joints[-1], 30.0, 'simulation time 40 s',
                          progress=lambda: len(joints))
    error = np.max(np.abs(np.array(late.velocity) - prediction))
    print(f'over topics: velocities at t={stamp_seconds(late):.2f} s vs -2 eig L(0): '
          f'{error:.1e}')
    assert error < 1e-10
    assert np.all(np.diff(late.position) > 0)


def test_a_bad_size_ends_the_node_with_a_one_line_reason():
    code, output = run_to_exit('toda_sim', '-p', 'particles:=1')
    assert code == 2 and "invalid parameter 'particles'" in output
    code, output = run_to_exit('toda_sim', '-p', 'particles:=3',
                               '-p', 'initial_state:=[0.0, 1.0]')
    assert code == 2 and "invalid parameter 'initial_state'" in output


def test_lockstep_advances_one_period_per_empty_effort_command(sims, probe):
    """No inputs: effort_cmd [] is the (only) well-formed command, and in lock-step it
    releases exactly one publish period (0.02 s)."""
    joints = probe.listen(JointState, f'{LOCKSTEP}/joint_states')
    pub = probe.publisher(Float64MultiArray, f'{LOCKSTEP}/effort_cmd')
    latest = lambda: max(stamp_seconds(m) for m in joints)  # noqa: E731
    topic = f'{LOCKSTEP}/joint_states'
    probe.wait_for(lambda: joints, 15.0, 'the waiting lattice')
    assert probe.held(topic) == 0  # waiting for the first command
    for k in range(1, 6):
        pub.publish(Float64MultiArray(data=[]))
        probe.wait_for(lambda: latest() >= 0.02 * k - 1e-9, 10.0, f'period {k}')
    assert probe.held(topic) == 100_000_000
    # wrong length: refused, releases nothing; the good one after it (same publisher,
    # reliable: taken in order) releases exactly one period
    pub.publish(Float64MultiArray(data=[1.0]))
    pub.publish(Float64MultiArray(data=[]))
    probe.wait_for(lambda: latest() >= 0.12 - 1e-9, 10.0, 'the period after the refusal')
    assert probe.held(topic) == 120_000_000 and sims['lockstep'].running()
