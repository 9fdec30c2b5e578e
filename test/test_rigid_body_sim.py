"""rigid_body_sim over real topics (Bloch §1.10).

n = 3 from the shipped config (root namespace, where the config's key applies) beside
satellite_sim without its rotor (J1 = J2 = 0, rotor at rest in space: Euler's free
body with the same inertia): equal attitude and body rates at equal stamps, energy and
Manakov integrals conserved. n = 4 (``dimension``): no odometry, the energy on
/diagnostics conserved, the sized parameters. Started once for the module.
"""

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Odometry
from rcl_interfaces.srv import GetParameters
from scipy.spatial.transform import Rotation

from nh_sim.models import GeneralisedRigidBody
from rosutil import (REPO, NodeProcess, diagnostics_of, run_to_exit, stamp_seconds, started,
                     stop_all)

SATELLITE, FOUR = '/test_rb_satellite', '/test_rb_four'
LAMBDA = np.array([1.0, 2.0, 3.0])  # config/rigid_body_sim.yaml
INERTIA = np.array([5.0, 4.0, 3.0])  # I_1 = Λ_2 + Λ_3, ...
OMEGA0 = np.array([0.05, 4.0, 0.03]) / INERTIA  # m of the config over I


def four_state():
    rng = np.random.default_rng(4)
    q, r = np.linalg.qr(rng.normal(size=(4, 4)))
    q = q * np.sign(np.diag(r))
    if np.linalg.det(q) < 0:
        q[:, 0] = -q[:, 0]
    a = rng.normal(size=(4, 4))
    return [float(v) for v in np.concatenate([q.ravel(), (a - a.T).ravel()])]


@pytest.fixture(scope='module')
def sims():
    processes = {
        'three': NodeProcess('rigid_body_sim', '--params-file',
                             str(REPO / 'config/rigid_body_sim.yaml'),
                             '-p', 'real_time_factor:=5.0'),
        'satellite': started('satellite_sim', SATELLITE, real_time_factor=5.0,
                             inertia=INERTIA.tolist(), rotor_inertia=[0.0, 0.2],
                             initial_state=[1.0, 0.0, 0.0, 0.0, *OMEGA0.tolist(), 0.0,
                                            -float(OMEGA0[2])]),
        'four': started('rigid_body_sim', FOUR, dimension=4, initial_state=four_state()),
    }
    yield processes
    codes = dict(zip(processes, stop_all(processes.values())))
    assert all(code == 0 for code in codes.values()), codes


def hat(w):
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def state_of(odom):
    """(Q, M) from the attitude quaternion and the body rates (m = I ω)."""
    o, w = odom.pose.pose.orientation, odom.twist.twist.angular
    q = Rotation.from_quat([o.x, o.y, o.z, o.w]).as_matrix()
    omega = np.array([w.x, w.y, w.z])
    return np.concatenate([q.ravel(), hat(INERTIA * omega).ravel()])


def test_three_dimensions_on_odom_agree_with_the_satellite_without_rotor(sims, probe):
    ours = probe.listen(Odometry, '/odom')
    theirs = probe.listen(Odometry, f'{SATELLITE}/odom')

    def common():
        by_stamp = {stamp_seconds(m): m for m in theirs}
        pairs = [(m, by_stamp[stamp_seconds(m)]) for m in ours if stamp_seconds(m) in by_stamp]
        return len(pairs) > 100 and pairs
    # the two started at different moments: the later one reaches the stamps the earlier
    # one published since the probe subscribed, at the same rate
    common = probe.wait_for(common, 30.0, '100 equal stamps of both simulators',
                            progress=lambda: (len(ours), len(theirs)))
    worst = 0.0
    for a, b in common:
        qa, qb = (np.array([m.pose.pose.orientation.w, m.pose.pose.orientation.x,
                            m.pose.pose.orientation.y, m.pose.pose.orientation.z])
                  for m in (a, b))
        wa, wb = (np.array([m.twist.twist.angular.x, m.twist.twist.angular.y,
                            m.twist.twist.angular.z]) for m in (a, b))
        worst = max(worst, min(np.max(np.abs(qa - qb)), np.max(np.abs(qa + qb))),
                    np.max(np.abs(wa - wb)))
    horizon = stamp_seconds(common[-1][0])
    print(f'rigid_body_sim (n = 3) against satellite_sim without rotor, '
          f'{len(common)} stamps up to t={horizon:.1f} s: {worst:.1e}')
    # two discretisations (quaternion and rates of each model's own chart) of a spin near
    # the unstable middle axis: their rounding-level difference grows along the orbit
    # (in-process, dopri5 at 1e-12: 2e-14 at 30 s, 4e-11 at 60 s, 7e-10 at 300 s; the
    # module's nodes may be far on when this test runs on a loaded machine)
    assert worst < 1e-9 * max(1.0, horizon / 60.0) ** 2
    assert ours[-1].header.frame_id == 'odom' and ours[-1].child_frame_id == 'base_link'


def test_energy_and_manakov_integrals_conserved_over_topics(sims, probe):
    model = GeneralisedRigidBody(lambda_diagonal=tuple(LAMBDA))
    probe.listen(Odometry, '/odom')
    received = probe.wait_messages('/odom', 200, timeout=30.0)
    x0 = np.concatenate([np.eye(3).ravel(), hat(INERTIA * OMEGA0).ravel()])
    integrals, energy = model.manakov_integrals(x0), model.energy(x0)
    drift = max(max(abs(model.manakov_integrals(state_of(m))[k] - v) for k, v in
                    integrals.items()) for m in received)
    energy_drift = max(abs(model.energy(state_of(m)) - energy) for m in received)
    print(f'over topics: Manakov integrals {drift:.1e}, energy {energy_drift:.1e}')
    assert drift < 1e-9 and energy_drift < 1e-9


def test_four_dimensions_have_no_pose_and_conserve_energy(sims, probe):
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    model = GeneralisedRigidBody.of_size(4)()
    energy = model.energy(four_state())
    first = probe.wait_for(lambda: diagnostics_of(diagnostics, f'{FOUR}/rigid_body_sim'),
                           15.0, 'diagnostics of the 4-dimensional body')
    probe.wait_for(lambda: float(diagnostics_of(diagnostics, f'{FOUR}/rigid_body_sim')
                                 ['sim_time']) > float(first['sim_time']) + 0.5, 15.0,
                   'later diagnostics')
    for status in (first, diagnostics_of(diagnostics, f'{FOUR}/rigid_body_sim')):
        assert float(status['energy']) == pytest.approx(energy, rel=1e-8)
    topics = dict(probe.node.get_topic_names_and_types())
    assert f'{FOUR}/odom' not in topics and f'{FOUR}/joint_states' not in topics
    node = f'{FOUR}/rigid_body_sim'
    request = GetParameters.Request(names=['dimension', 'state_names', 'lambda_diagonal'])
    values = probe.call(GetParameters, f'{node}/get_parameters', request).values
    assert values[0].integer_value == 4
    assert list(values[1].string_array_value) == list(model.state_names)
    assert list(values[2].double_array_value) == [1.0, 2.0, 3.0, 4.0]
    for bad in ([1.0, 2.0, 3.0], [-1.0, 0.5, 2.0, 3.0]):
        result = probe.set_parameters(node, lambda_diagonal=bad)[0]
        assert not result.successful and 'lambda_diagonal' in result.reason
    assert not probe.set_parameters(node, dimension=3)[0].successful  # read-only
    assert sims['four'].running()


def test_bad_dimensions_and_states_end_the_node_with_a_one_line_reason():
    code, output = run_to_exit('rigid_body_sim', '-p', 'dimension:=9')
    assert code == 2 and "invalid parameter 'dimension'" in output
    not_skew = [1.0, 0.0, 0.0, 1.0, 0.5, 0.0, 0.0, 0.0]  # n = 2: Q = I, M_1_2 = 0.5 alone
    code, output = run_to_exit('rigid_body_sim', '-p', 'dimension:=2',
                               '-p', f'initial_state:={not_skew}')
    assert code == 2 and "invalid parameter 'initial_state'" in output and 'skew' in output
