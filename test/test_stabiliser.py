"""stabiliser + cart_pendulum_sim / satellite_sim over real topics.

Each test starts its own simulator(s) and stabiliser(s) and stops them. The
simulators are reset once the stabiliser is publishing, so the motion starts
from the initial state with the feedback already in the loop. A stabiliser that
acts runs on the simulator's clock (publish_clock / use_sim_time, as the README
prescribes), so a loaded machine slows both alike; only one simulator at a time
publishes /clock.
"""

import math

import numpy as np
import pytest
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray
from std_srvs.srv import Empty

from rosutil import started, stamp_seconds


@pytest.fixture
def processes():
    running = []
    yield running
    codes = [p.stop() for p in running]
    assert all(code == 0 for code in codes), [p.output()[-2000:] for p in running]


def start_pair(processes, probe, namespace, sim, law, sim_parameters, stabiliser_parameters):
    processes.append(started(sim, namespace, **sim_parameters))
    processes.append(started('stabiliser', namespace, law=law, **stabiliser_parameters))
    probe.listen(Float64MultiArray, f'{namespace}/effort_cmd')
    probe.wait_messages(f'{namespace}/effort_cmd', 3, timeout=20.0)


def test_cart_pendulum_caught_by_the_full_law_and_falls_without(processes, probe):
    """The loop is closed at 5 % of real time (discovery takes a while and the upright
    pendulum falls in tenths of a second), then the simulator is set to real time."""
    full, off = '/test_cart_full', '/test_cart_off'
    joints = {ns: probe.listen(JointState, f'{ns}/joint_states') for ns in (full, off)}
    efforts = probe.listen(Float64MultiArray, f'{full}/effort_cmd')
    processes.append(started('stabiliser', full, law='full', use_sim_time=True))
    processes.append(started('cart_pendulum_sim', full, initial_state=[0.0, 0.5, 0.0, 0.0],
                             publish_rate=100.0, publish_clock=True, real_time_factor=0.05))
    probe.wait_for(lambda: any(e.data[0] != 0.0 for e in efforts), 30.0, 'the law acting')
    assert probe.set_parameters(f'{full}/cart_pendulum_sim',
                                real_time_factor=1.0)[0].successful
    processes.append(started('stabiliser', off, law='off'))
    processes.append(started('cart_pendulum_sim', off, initial_state=[0.0, 0.5, 0.0, 0.0]))
    probe.wait_for(lambda: all(joints[ns] and stamp_seconds(joints[ns][-1]) >= 20.0
                               for ns in (full, off)), 60.0, '20 s of simulation')
    caught = [j for j in joints[full] if stamp_seconds(j) <= 20.0]
    assert max(abs(j.position[1]) for j in caught) < 0.76  # never left the law's domain
    s, phi = caught[-1].position
    assert abs(phi) < 0.01 and abs(s) < 0.02, (s, phi)
    assert max(abs(j.position[1]) for j in joints[off]) > 1.0
    assert all(j.effort[0] == 0.0 for j in joints[off])


def test_stabiliser_refuses_bad_gains_and_acts_on_nothing_stale(processes, probe):
    namespace = '/test_stabiliser_params'
    processes.append(started('stabiliser', namespace))
    efforts = probe.listen(Float64MultiArray, f'{namespace}/effort_cmd')
    probe.wait_messages(f'{namespace}/effort_cmd', 5)
    assert all(list(e.data) == [0.0] for e in efforts)  # no measurement: zero effort
    assert 'not acting: no joint_states yet' in processes[0].output()
    result = probe.set_parameters(f'{namespace}/stabiliser', kappa=5.0)[0]
    assert not result.successful and 'kappa' in result.reason
    result = probe.set_parameters(f'{namespace}/stabiliser', law='sliding')[0]
    assert not result.successful
    assert probe.set_parameters(f'{namespace}/stabiliser', law='lqr')[0].successful


def middle_axis_deviation(odom):
    """Angle (deg) between the body's axis 2 in the inertial frame and the inertial y axis."""
    q = odom.pose.pose.orientation
    axis = np.array([2 * (q.x * q.y - q.w * q.z), 1 - 2 * (q.x**2 + q.z**2),
                     2 * (q.y * q.z + q.w * q.x)])
    return math.degrees(math.acos(min(1.0, abs(axis[1]) / np.linalg.norm(axis))))


@pytest.mark.parametrize('law, stays', [('kinetic', True), ('off', False)])
def test_satellite_middle_axis_spin(processes, probe, law, stays):
    namespace = f'/test_satellite_{law}'
    start_pair(processes, probe, namespace, 'satellite_sim', law,
               dict(real_time_factor=4.0, publish_clock=True,
                    initial_state=[1.0, 0.0, 0.0, 0.0, 0.01, 1.0, 0.01, 0.0, 0.0]),
               dict(system='satellite', use_sim_time=True))
    odom = probe.listen(Odometry, f'{namespace}/odom')
    probe.call(Empty, f'{namespace}/satellite_sim/reset', Empty.Request())
    start = stamp_seconds(probe.wait_messages(f'{namespace}/odom', 1)[0])
    probe.wait_for(lambda: stamp_seconds(odom[-1]) - start >= 60.0, 40.0, '60 s of simulation')
    worst = max(middle_axis_deviation(o) for o in odom if stamp_seconds(o) >= start)
    assert (worst < 5.0) if stays else (worst > 45.0), worst


def test_stabiliser_acts_only_on_fresh_finite_in_domain_measurements(processes, probe):
    namespace = '/test_stabiliser_inputs'
    processes.append(started('stabiliser', namespace, law='full'))
    efforts = probe.listen(Float64MultiArray, f'{namespace}/effort_cmd')
    pub = probe.publisher(JointState, f'{namespace}/joint_states')

    def feed(phi, seconds=0.4):
        msg = JointState(name=['cart', 'pendulum'], position=[0.0, phi], velocity=[0.0, 0.0])
        for _ in range(int(seconds / 0.02)):
            pub.publish(msg)
            probe.spin_for(0.02)
        return efforts[-1].data[0]

    assert feed(0.3) != 0.0  # in the domain: acts
    assert feed(math.nan) == 0.0
    assert feed(1.0) == 0.0  # |phi| > 0.762 rad: outside the domain of the law
    assert feed(0.3) != 0.0
    probe.spin_for(1.0)  # > measurement_timeout (0.5 s)
    assert efforts[-1].data[0] == 0.0
    output = processes[0].output()
    for reason in ('non-finite measurement', 'outside the domain', 'is stale'):
        assert reason in output, reason
