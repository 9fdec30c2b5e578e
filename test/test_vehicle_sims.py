"""sleigh_sim, roller_racer_sim and unicycle_rotor_sim over real topics.

Free-motion oracles observed through odom/joint_states, a rejected bad command,
reset, and the unicycle's fall reported in diagnostics.
"""

import math

import pytest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray
from std_srvs.srv import Empty

from nh_sim.models import ChaplyginSleigh, RollerRacer, UnicycleRotor
from rosutil import diagnostics_of, stamp_seconds, started, stop_all

SLEIGH_NS, SHAPE_NS, RACER_NS, UNI_NS = ('/test_sleigh', '/test_racer_shape',
                                         '/test_racer_dynamic', '/test_unicycle')
SLEIGH_X0 = [0.0, 0.0, 0.0, -0.5, 1.5]
UNI_X0 = [0.02, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 6.6, 0.0]


@pytest.fixture(scope='module')
def sims():
    processes = {
        'sleigh': started('sleigh_sim', SLEIGH_NS, initial_state=SLEIGH_X0),
        'shape': started('roller_racer_sim', SHAPE_NS, mode='shape'),
        'racer': started('roller_racer_sim', RACER_NS, mode='dynamic'),
        'unicycle': started('unicycle_rotor_sim', UNI_NS, initial_state=UNI_X0),
    }
    yield processes
    codes = dict(zip(processes, stop_all(processes.values())))
    assert all(code == 0 for code in codes.values()), codes


def test_sleigh_free_motion_is_the_tanh_sech_solution(sims, probe):
    odom = probe.listen(Odometry, f'{SLEIGH_NS}/odom')
    probe.call(Empty, f'{SLEIGH_NS}/sleigh_sim/reset', Empty.Request())
    probe.wait_messages(f'{SLEIGH_NS}/odom', 50)
    sleigh = ChaplyginSleigh()
    v0, w0 = SLEIGH_X0[3:]
    energy = sleigh.energy(SLEIGH_X0)
    big_v = math.sqrt(2 * energy / sleigh.mass)
    big_w = math.sqrt(2 * energy / sleigh.inertia_about_blade)
    c0 = math.atanh(v0 / big_v)
    reset_index = max(i for i, m in enumerate(odom)
                      if m.twist.twist.linear.x == v0 and m.twist.twist.angular.z == w0)
    t0 = stamp_seconds(odom[reset_index])
    for m in odom[reset_index:]:
        phase = sleigh.k * big_v * (stamp_seconds(m) - t0) + c0
        assert m.twist.twist.linear.x == pytest.approx(big_v * math.tanh(phase), abs=1e-9)
        assert m.twist.twist.angular.z == pytest.approx(big_w / math.cosh(phase), abs=1e-9)
    topics = dict(probe.node.get_topic_names_and_types())
    assert f'{SLEIGH_NS}/joint_states' not in topics  # the sleigh has no joints


def test_sleigh_rejects_a_wrong_sized_effort(sims, probe):
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    pub = probe.publisher(Float64MultiArray, f'{SLEIGH_NS}/effort_cmd')
    pub.publish(Float64MultiArray(data=[1.0, 2.0, 3.0]))
    probe.wait_for(lambda: (diagnostics_of(diagnostics, SLEIGH_NS) or {}).get(
        'rejected_effort_cmd') == '1', 5.0, 'the rejection in diagnostics')
    assert sims['sleigh'].running()


def test_roller_racer_follows_the_gait_and_reports_its_torque(sims, probe):
    joints = probe.listen(JointState, f'{SHAPE_NS}/joint_states')
    odom = probe.listen(Odometry, f'{SHAPE_NS}/odom')
    probe.wait_messages(f'{SHAPE_NS}/joint_states', 40)
    racer = RollerRacer()
    for j in joints:
        t = stamp_seconds(j)  # no reset: mode time is simulation time
        phi, phi_dot, _ = racer.gait(t)
        assert j.name == ['handlebar']
        assert j.position[0] == pytest.approx(phi, abs=1e-12)
        assert j.velocity[0] == pytest.approx(phi_dot, abs=1e-12)
    assert any(abs(j.effort[0]) > 1e-6 for j in joints)
    assert odom[-1].twist.twist.linear.y == 0.0


def test_roller_racer_dynamic_effort_moves_the_handlebar_and_bad_ones_are_rejected(sims, probe):
    joints = probe.listen(JointState, f'{RACER_NS}/joint_states')
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    pub = probe.publisher(Float64MultiArray, f'{RACER_NS}/effort_cmd')
    probe.wait_for(lambda: pub.publish(Float64MultiArray(data=[0.01])) or
                   probe.spin_for(0.05) or (joints and joints[-1].effort[0] == 0.01),
                   10.0, 'the handlebar torque to take effect')
    pub.publish(Float64MultiArray(data=[0.01, 0.02]))
    pub.publish(Float64MultiArray(data=[math.inf]))
    probe.wait_messages(f'{RACER_NS}/joint_states', 5)  # well within cmd_vel_timeout
    assert joints[-1].effort[0] == 0.01 and joints[-1].velocity[0] != 0.0
    probe.wait_for(lambda: (diagnostics_of(diagnostics, RACER_NS) or {}).get(
        'rejected_effort_cmd') == '2', 5.0, 'two rejections in diagnostics')


def test_unicycle_rolls_upright_then_falls_after_reset(sims, probe):
    odom = probe.listen(Odometry, f'{UNI_NS}/odom')
    joints = probe.listen(JointState, f'{UNI_NS}/joint_states')
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    probe.wait_messages(f'{UNI_NS}/odom', 50)
    tilts = [j.position[2] for j in joints]
    assert joints[-1].name == ['wheel', 'rotor', 'tilt']
    assert max(abs(t) for t in tilts) < 0.1  # above the critical wheel rate: stays up
    q = odom[-1].pose.pose.orientation
    assert math.hypot(q.w, q.x, q.y, q.z) == pytest.approx(1.0)
    same_time = {stamp_seconds(j): j for j in joints}
    pairs = [(o, same_time[stamp_seconds(o)]) for o in odom if stamp_seconds(o) in same_time]
    assert pairs
    for o, j in pairs:  # the contact point rolls forwards at R psi'
        assert o.twist.twist.linear.x == pytest.approx(UnicycleRotor().radius * j.velocity[0],
                                                       rel=1e-12)
    at_rest = [0.05] + [0.0] * 9
    results = probe.set_parameters(f'{UNI_NS}/unicycle_rotor_sim', initial_state=at_rest)
    assert results[0].successful
    probe.call(Empty, f'{UNI_NS}/unicycle_rotor_sim/reset', Empty.Request())
    status = probe.wait_for(lambda: (diagnostics_of(diagnostics, UNI_NS) or {}).get(
        '_level') == DiagnosticStatus.ERROR and diagnostics_of(diagnostics, UNI_NS),
        10.0, 'the fall reported in diagnostics')
    assert 'fell over' in status['_message']
    frozen = probe.wait_messages(f'{UNI_NS}/joint_states', 3)
    assert frozen[0].position == frozen[-1].position and abs(frozen[-1].position[2]) > 1.5
    assert sims['unicycle'].running() and 'fell over' in sims['unicycle'].output()


def test_dla_integrator_is_refused_where_the_model_has_no_lagrangian_form():
    from rosutil import run_to_exit
    code, output = run_to_exit('satellite_sim', '-p', 'integrator:=dla')
    assert code == 2 and "invalid parameter 'integrator'" in output
