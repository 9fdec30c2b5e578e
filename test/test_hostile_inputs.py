"""Named regressions of issue 9: inputs that used to kill a simulator now become
faults that ~/reset clears, or refusals; the node keeps serving.

Each row of the issue's table that concerns a simulator has a test here; every
simulator is started once for the module, in its own namespace.
"""

import math

import pytest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray
from std_srvs.srv import Empty

from nh_sim.main import SIMULATORS
from rosutil import diagnostics_of, stamp_seconds, started

HUGE_EFFORT_SIMS = ['disk_sim', 'sleigh_sim', 'cart_pendulum_sim', 'roller_racer_sim']
NS = '/test_hostile'


def namespace(executable):
    return f'{NS}/{executable}'


@pytest.fixture(scope='module')
def sims():
    processes = {name: started(name, namespace(name), mode='dynamic', real_time_factor=2.0)
                 for name in HUGE_EFFORT_SIMS}
    processes['fleet_sim'] = started('fleet_sim', namespace('fleet_sim'), vehicles='[a, b]')
    yield processes
    for process in processes.values():
        assert process.stop() == 0, process.output()


def measurement_topic(executable):
    """The topic that carries the state (the sleigh has no joints)."""
    return ((Odometry, 'odom') if not SIMULATORS[executable].joint_names
            else (JointState, 'joint_states'))


def status(probe, diagnostics, executable):
    return diagnostics_of(diagnostics, f'{namespace(executable)}/{executable}') or {}


def wait_level(probe, diagnostics, executable, level, timeout=10.0):
    return probe.wait_for(
        lambda: status(probe, diagnostics, executable).get('_level') == level
        and status(probe, diagnostics, executable), timeout,
        f'{executable} diagnostics at level {level!r}')


def send_efforts(probe, executable, efforts, diagnostics, periods=None):
    """Publish ``efforts`` once per measurement for ``periods`` measurements, or until a
    fault is reported (then return that diagnostic status)."""
    pub = probe.publisher(Float64MultiArray, f'{namespace(executable)}/effort_cmd')
    message = Float64MultiArray(data=efforts)
    if periods is None:
        return probe.wait_for(
            lambda: pub.publish(message) or probe.spin_for(0.02)
            or (status(probe, diagnostics, executable).get('_level') == DiagnosticStatus.ERROR
                and status(probe, diagnostics, executable)),
            15.0, f'{executable} to report the fault')
    topic = published_measurements(probe, executable)
    for _ in range(periods):
        pub.publish(message)
        probe.wait_messages(topic, 1)
    return None


def published_measurements(probe, executable):
    """The measurement topic of ``executable``, listened to."""
    msg_type, topic = measurement_topic(executable)
    probe.listen(msg_type, f'{namespace(executable)}/{topic}')
    return f'{namespace(executable)}/{topic}'


def reset_and_check_alive(probe, sims, executable, diagnostics):
    """~/reset clears the fault; the state is finite and time moves on."""
    msg_type, topic = measurement_topic(executable)
    box = probe.listen(msg_type, f'{namespace(executable)}/{topic}')
    probe.call(Empty, f'{namespace(executable)}/{executable}/reset', Empty.Request())
    wait_level(probe, diagnostics, executable, DiagnosticStatus.OK)
    before = probe.wait_messages(f'{namespace(executable)}/{topic}', 3)[-1]
    after = probe.wait_messages(f'{namespace(executable)}/{topic}', 5)[-1]
    assert stamp_seconds(after) > stamp_seconds(before)
    values = (list(after.position) + list(after.velocity)) if msg_type is JointState else \
        [after.pose.pose.position.x, after.twist.twist.linear.x]
    assert all(math.isfinite(v) for v in values)
    assert sims[executable].running()
    assert box


@pytest.mark.parametrize('executable', HUGE_EFFORT_SIMS)
def test_a_huge_effort_is_a_fault_not_a_death(sims, probe, executable):
    """Today: one effort_cmd of 1e308 killed 4 of the 6 simulators (math.cos(inf),
    OverflowError in x**2 inside an RK4 stage)."""
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    size = len(SIMULATORS[executable].input_names)
    fault = send_efforts(probe, executable, [1e308] * size, diagnostics)
    assert 'integration stopped' in fault['_message'], fault
    assert sims[executable].running()
    reset_and_check_alive(probe, sims, executable, diagnostics)


def test_sleigh_in_range_torque_for_a_while_does_not_kill_it(sims, probe):
    """Today: sleigh torque 1e4 N m for 0.3 s killed it."""
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    send_efforts(probe, 'sleigh_sim', [0.0, 1e4], diagnostics, periods=15)
    probe.wait_messages(published_measurements(probe, 'sleigh_sim'), 25)  # and on it goes
    assert sims['sleigh_sim'].running()
    reset_and_check_alive(probe, sims, 'sleigh_sim', diagnostics)


def test_sleigh_huge_initial_speed_then_reset(sims, probe):
    """Today: initial_state v = 2000 m/s, then ~/reset, killed the sleigh."""
    node = f'{namespace("sleigh_sim")}/sleigh_sim'
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    assert probe.set_parameters(node, initial_state=[0.0, 0.0, 0.0, 2000.0, 1.0])[0].successful
    probe.call(Empty, f'{node}/reset', Empty.Request())
    probe.wait_messages(published_measurements(probe, 'sleigh_sim'), 25)  # and on it goes
    assert sims['sleigh_sim'].running()
    assert probe.set_parameters(node, initial_state=[0.0] * 5)[0].successful
    reset_and_check_alive(probe, sims, 'sleigh_sim', diagnostics)


def test_cart_with_a_tiny_mass_does_not_kill_it(sims, probe):
    """Today: cart_mass:=1e-5 (in range) made the steps overflow and killed the node."""
    node = f'{namespace("cart_pendulum_sim")}/cart_pendulum_sim'
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    assert probe.set_parameters(node, cart_mass=1e-5,
                                initial_state=[0.0, 1.0, 0.0, 5.0])[0].successful
    probe.call(Empty, f'{node}/reset', Empty.Request())
    send_efforts(probe, 'cart_pendulum_sim', [50.0], diagnostics, periods=25)
    assert sims['cart_pendulum_sim'].running()
    assert probe.set_parameters(node, cart_mass=1.0, initial_state=[0.0] * 4)[0].successful
    reset_and_check_alive(probe, sims, 'cart_pendulum_sim', diagnostics)


def test_fleet_refuses_a_bad_vehicle_initial_state_and_resets_fine(sims, probe):
    """Today: a.initial_state [1.0] was accepted and the next ~/reset killed the fleet."""
    node = f'{namespace("fleet_sim")}/fleet_sim'
    result = probe.set_parameters(node, **{'a.initial_state': [1.0]})[0]
    assert not result.successful and 'a.initial_state' in result.reason
    good = [1.0, 2.0, 0.0, 0.0, 0.0, 0.0]
    assert probe.set_parameters(node, **{'a.initial_state': good})[0].successful
    odom = probe.listen(Odometry, f'{namespace("fleet_sim")}/a/odom')
    probe.call(Empty, f'{node}/reset', Empty.Request())
    probe.wait_for(lambda: odom and odom[-1].pose.pose.position.x == 1.0, 10.0,
                   'vehicle a at its new initial state')
    assert sims['fleet_sim'].running()
