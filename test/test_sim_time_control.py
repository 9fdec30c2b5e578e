"""Simulators under the controls of a run: use_sim_time, paused, ~/step, lock-step,
and the real_time_factor bounds (issue 9: one time model, paused and lock-step starts).

Each simulator here is started as a user starts it (console script, ``--ros-args``)
in its own namespace, once per module, and stopped by its process group.
"""

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Twist, Vector3
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from std_srvs.srv import Trigger

from rosutil import NodeProcess, diagnostics_of, run_to_exit, stamp_seconds, started

SIM_TIME = '/test_sim_time'
PAUSED = '/test_paused'
LOCKSTEP = '/test_lockstep'
PERIOD = 0.02  # s: the default publish period (50 Hz)
PERIOD_NS = 20_000_000


@pytest.fixture(scope='module')
def sims():
    processes = {
        SIM_TIME: started('disk_sim', SIM_TIME, use_sim_time=True),
        PAUSED: started('disk_sim', PAUSED, paused=True),
        LOCKSTEP: started('disk_sim', LOCKSTEP, lockstep=True, real_time_factor=0.0),
    }
    yield processes
    for process in processes.values():
        assert process.stop() == 0, process.output()


def newest_stamp(messages):
    return stamp_seconds(messages[-1]) if messages else None


def test_use_sim_time_on_the_simulator_runs_it_and_makes_it_the_clock(sims, probe):
    """Today: the simulator froze at t = 0 waiting for a /clock only it would publish."""
    odom = probe.listen(Odometry, f'{SIM_TIME}/odom')
    clock = probe.listen(Clock, '/clock')
    probe.wait_messages(f'{SIM_TIME}/odom', 30, timeout=15.0)
    stamps = np.array([stamp_seconds(m) for m in odom[-25:]])
    assert np.all(np.diff(stamps) > 0) and stamps[-1] > 0.2
    assert np.median(np.diff(stamps)) == pytest.approx(PERIOD, abs=1e-9)
    probe.wait_for(lambda: clock, 5.0, '/clock from the simulator (publish_clock defaults '
                   'to use_sim_time)')


def test_paused_keeps_topics_alive_with_the_last_stamp_and_steps_one_period(sims, probe):
    odom = probe.listen(Odometry, f'{PAUSED}/odom')
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    held = probe.wait_messages(f'{PAUSED}/odom', 5, timeout=15.0)
    assert {stamp_seconds(m) for m in held} == {0.0}, 'time stands still while paused'
    probe.wait_for(lambda: (diagnostics_of(diagnostics, PAUSED) or {}).get('run_state')
                   == 'paused', 5.0, 'run_state paused in diagnostics')
    answer = probe.call(Trigger, f'{PAUSED}/disk_sim/step', Trigger.Request())
    assert answer.success, answer.message
    probe.wait_for(lambda: newest_stamp(odom) == pytest.approx(PERIOD, abs=1e-12), 5.0,
                   'odom one publish period later')
    assert probe.held(f'{PAUSED}/odom', 5) == PERIOD_NS, 'one period, then still'
    assert probe.set_parameters(f'{PAUSED}/disk_sim', paused=False)[0].successful
    probe.wait_for(lambda: newest_stamp(odom) > 0.2, 5.0, 'time running again')
    refused = probe.call(Trigger, f'{PAUSED}/disk_sim/step', Trigger.Request())
    assert not refused.success and 'not paused' in refused.message
    assert probe.set_parameters(f'{PAUSED}/disk_sim', paused=True)[0].successful
    frozen = probe.settled(f'{PAUSED}/odom', 5)
    assert frozen > 0.2e9 and probe.held(f'{PAUSED}/odom', 5) == frozen


def test_lockstep_advances_one_period_per_command_and_waits_otherwise(sims, probe):
    odom = probe.listen(Odometry, f'{LOCKSTEP}/odom')
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    pub = probe.publisher(Twist, f'{LOCKSTEP}/cmd_vel')
    probe.wait_messages(f'{LOCKSTEP}/odom', 3, timeout=15.0)
    start = newest_stamp(odom)
    assert probe.held(f'{LOCKSTEP}/odom') == round(start * 1e9), \
        'no command: waiting (real_time_factor 0 too)'
    probe.wait_for(lambda: (diagnostics_of(diagnostics, LOCKSTEP) or {}).get('run_state')
                   == 'waiting_for_command', 5.0, 'run_state waiting_for_command')
    command = Twist()
    command.linear.x, command.angular.z = 0.5, 0.25
    answers = 40
    for k in range(1, answers + 1):  # a controller that answers every measurement
        pub.publish(command)
        probe.wait_for(lambda k=k: newest_stamp(odom) >= start + k * PERIOD - 1e-9, 5.0,
                       f'measurement {k}')
    assert probe.held(f'{LOCKSTEP}/odom') * 1e-9 == pytest.approx(start + answers * PERIOD,
                                                                   abs=1e-9)
    distance = odom[-1].pose.pose.position.x
    assert distance == pytest.approx(0.5 * answers * PERIOD, rel=0.2)  # turning a little


def test_a_tiny_real_time_factor_is_refused_and_the_node_lives(sims, probe):
    """Today: real_time_factor 1e-13 (in range) raised in the callback and killed the node."""
    node = f'{SIM_TIME}/disk_sim'
    probe.listen(Odometry, f'{SIM_TIME}/odom')
    result = probe.set_parameters(node, real_time_factor=1e-13)[0]
    assert not result.successful and 'real_time_factor' in result.reason
    assert probe.set_parameters(node, real_time_factor=2.0)[0].successful
    assert probe.set_parameters(node, real_time_factor=1.0)[0].successful
    probe.wait_messages(f'{SIM_TIME}/odom', 5)
    assert sims[SIM_TIME].running()


@pytest.mark.parametrize('args, needle', [
    (['-p', 'real_time_factor:=1e-13'], "'real_time_factor'"),
    (['--params-file', '/nonexistent/disk_sim.yaml'], 'cannot start'),
])
def test_any_start_up_failure_exits_2_with_one_line(args, needle):
    code, output = run_to_exit('disk_sim', *args)
    assert code == 2, output
    lines = [line for line in output.splitlines() if line.startswith('disk_sim: ')]
    assert len(lines) == 1 and needle in lines[0], output
    assert 'Traceback' not in output


def test_a_shipped_config_applies_under_a_namespace(probe):
    """The files' key is /**/<executable>: -r __ns:=/robot1 --params-file keeps their
    values (with a plain key they were silently ignored under a namespace)."""
    from rcl_interfaces.srv import GetParameters
    process = NodeProcess('disk_sim', '-r', '__ns:=/test_namespaced_config',
                          '--params-file', 'config/disk_sim.yaml')
    try:
        values = probe.call(GetParameters, '/test_namespaced_config/disk_sim/get_parameters',
                            GetParameters.Request(names=['publish_clock'])).values
        assert values[0].bool_value is True  # the file's value; the default is false
    finally:
        assert process.stop() == 0, process.output()


def test_lockstep_at_full_speed_takes_one_waiting_command_per_period(probe):
    """Commands queued while a lock-step simulator runs at real_time_factor 0 each act for
    exactly one period, in order (the node takes them itself between the periods of a
    tick, one a publish instant, as the executor would deliver them). In-process: the
    simulator in the probe's executor."""
    from rclpy.parameter import Parameter

    from nh_sim.models import VerticalDisk
    from nh_sim.nodes.sim_node import SimNode
    from nh_sim.pacing import RunState
    node = SimNode(VerticalDisk, 'disk_sim', context=probe.node.context,
                   namespace='/test_take_commands', parameter_overrides=[
                       Parameter('lockstep', value=True),
                       Parameter('real_time_factor', value=0.0),
                       Parameter('cmd_vel_timeout', value=0.0)])
    probe.executor.add_node(node)
    try:
        pub = probe.publisher(Twist, '/test_take_commands/cmd_vel')
        speeds = (0.5, -0.25, 2.0)
        for speed in speeds:
            pub.publish(Twist(linear=Vector3(x=speed)))
        probe.wait_for(lambda: node._sim.steps == len(speeds), 20.0, 'three periods')
        probe.spin_for(0.1)  # no fourth period without a fourth command
        assert node._sim.steps == len(speeds)
        assert node._pacer.state(node._sim.steps) is RunState.WAITING
        assert node._sim.state[0] == pytest.approx(PERIOD * sum(speeds), abs=1e-12)
        assert node._sim.command[0] == speeds[-1]
    finally:
        probe.executor.remove_node(node)
        node.destroy_node()
