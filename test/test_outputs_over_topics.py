"""Markers, ground truth and noisy odometry over real topics (issue 12, items 3 and 4).

Every simulator publishes its shapes on ``markers`` (odom frame, simulation-time
stamps shared with odom, at marker_rate); ``ground_truth`` is the exact state, equal to
an in-process noiseless :class:`~nh_sim.simulation.Simulation`, while ``odom`` carries
the noise of ``twist_noise_stddev``, repeatable with ``noise_seed``. The statistics
over 10 000 samples are in test/test_odometry_noise.py; here a shorter run checks the
node's wiring of the same module.
"""

import math

import numpy as np
import pytest
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState
from visualization_msgs.msg import Marker, MarkerArray

from nh_sim.main import SIMULATORS
from nh_sim.models import VerticalDisk
from nh_sim.simulation import Simulation
from nh_sim.visuals import shapes
from rosutil import stamp_seconds, started

NS = '/test_outputs'
KINDS = {'cylinder': Marker.CYLINDER, 'cube': Marker.CUBE, 'sphere': Marker.SPHERE,
         'line': Marker.LINE_LIST}
FREE_DISK = [0.1, -0.2, 0.3, 0.0, 0.7, 3.0]  # rolling and turning, no efforts
SIGMA = [0.05, 0.02, 0.0, 0.0, 0.0, 0.1]


def by_stamp(messages):
    return {stamp_seconds(m): m for m in messages}


def pose_twist(odom):
    p, q, t = odom.pose.pose.position, odom.pose.pose.orientation, odom.twist.twist
    return np.array([p.x, p.y, p.z, q.w, q.x, q.y, q.z, t.linear.x, t.linear.y, t.linear.z,
                     t.angular.x, t.angular.y, t.angular.z])


def yaw(odom):
    q = odom.pose.pose.orientation
    return 2.0 * math.atan2(q.z, q.w)


@pytest.mark.parametrize('executable', sorted(SIMULATORS))
def test_markers_show_the_state_in_the_odom_frame_at_simulation_time(executable, probe):
    model = SIMULATORS[executable]()
    ns = f'{NS}/markers_{executable}'
    process = started(executable, ns)
    try:
        markers = probe.listen(MarkerArray, f'{ns}/markers')
        # the stamps of odom, or of joint_states for a system without a pose
        odom = probe.listen(*((Odometry, f'{ns}/odom') if model.has_pose()
                              else (JointState, f'{ns}/joint_states')))
        probe.wait_messages(f'{ns}/markers', 4, timeout=20.0)
        stamps = [stamp_seconds(array.markers[0]) for array in markers]
        probe.wait_for(lambda: odom and stamp_seconds(odom[-1]) >= stamps[-1], 10.0,
                       'the odom of the last markers')
        odom_stamps = {stamp_seconds(m) for m in odom}
        seen = [t for t in stamps if t >= min(odom_stamps)]  # while both were subscribed
        # the stamps of odom (simulation time), whatever the transport dropped: some are
        # odom's, all on its publish grid (50 Hz), 0.1 s apart or a multiple (marker_rate 10 Hz)
        assert seen and set(seen) & odom_stamps, (seen, sorted(odom_stamps))
        assert np.allclose(np.array(stamps) * 50, np.round(np.array(stamps) * 50), atol=1e-6)
        gaps = np.diff(stamps[1:]) / 0.1
        assert np.all(gaps > 0.5) and np.allclose(gaps, np.round(gaps), atol=1e-6), stamps
        reference = Simulation.as_node(model, model.modes[0])  # the node's free motion
        for array in markers:
            reference.run(stamp_seconds(array.markers[0]) - reference.time)
            expected = shapes(model, reference.state)  # most stay at rest; a lattice spreads
            assert [(m.ns, m.id, m.type) for m in array.markers] == \
                [(s.name, i, KINDS[s.kind]) for i, s in enumerate(expected)]
            for marker, shape in zip(array.markers, expected):
                assert marker.header.frame_id == 'odom' and marker.action == Marker.ADD
                assert stamp_seconds(marker) == stamp_seconds(array.markers[0])
                pose = marker.pose
                got = [pose.position.x, pose.position.y, pose.position.z, pose.orientation.w,
                       pose.orientation.x, pose.orientation.y, pose.orientation.z,
                       marker.scale.x, marker.scale.y, marker.scale.z,
                       *[c for p in marker.points for c in (p.x, p.y, p.z)]]
                want = [*shape.position, *shape.orientation, *shape.scale,
                        *[c for p in shape.points for c in p]]
                np.testing.assert_allclose(got, want, rtol=0, atol=1e-12)
        if executable == 'disk_sim':
            assert probe.set_parameters(f'{ns}/disk_sim', publish_markers=False)[0].successful
            probe.wait_for(lambda: markers[-1].markers[0].action == Marker.DELETEALL, 5.0,
                           'the markers deleted')
            count = len(markers)
            probe.wait_messages(f'{ns}/odom', 20)
            assert len(markers) == count
    finally:
        assert process.stop() == 0, process.output()


def test_one_seed_repeats_the_noise_and_ground_truth_is_the_noiseless_run(probe):
    """Paused and stepped 100 publish periods (each step's messages awaited: all 100
    stamps of every run compared)."""
    runs = {name: started('disk_sim', f'{NS}/{name}', mode='dynamic', paused=True,
                          initial_state=FREE_DISK, twist_noise_stddev=SIGMA, noise_seed=seed)
            for name, seed in (('first', 42), ('second', 42), ('other', 43))}
    try:
        odom = {name: probe.listen(Odometry, f'{NS}/{name}/odom') for name in runs}
        truth = {name: probe.listen(Odometry, f'{NS}/{name}/ground_truth') for name in runs}
        for name in runs:
            topics = [f'{NS}/{name}/odom', f'{NS}/{name}/ground_truth']
            probe.wait_for(lambda: odom[name] and truth[name], 30.0, f'{name} publishing')
            for _ in range(100):
                probe.step(f'{NS}/{name}/disk_sim', topics)
    finally:
        for process in runs.values():
            assert process.stop() == 0, process.output()
    first, second, other = (by_stamp(odom[name]) for name in ('first', 'second', 'other'))
    common = sorted(set(first) & set(second) & set(other))
    assert len(common) == 101  # the start and every step
    for t in common:
        assert np.array_equal(pose_twist(first[t]), pose_twist(second[t]))
        assert np.array_equal(first[t].pose.covariance, second[t].pose.covariance)
    assert not any(np.array_equal(pose_twist(first[t]), pose_twist(other[t])) for t in common)
    # ground truth: the noiseless in-process simulation at every stamp
    model = VerticalDisk()
    for name in runs:
        reference = Simulation.as_node(model, 'dynamic', FREE_DISK)
        for t, message in sorted(by_stamp(truth[name]).items()):
            reference.run(t - reference.time)
            assert reference.time == pytest.approx(t, abs=1e-9)
            outputs = model.outputs(reference.state)
            expected = [*outputs.position, *outputs.orientation, *outputs.linear_velocity,
                        *outputs.angular_velocity]
            np.testing.assert_allclose(pose_twist(message), expected, rtol=0, atol=1e-9)
    noisy = by_stamp(odom['first'])
    exact = by_stamp(truth['first'])
    assert max(abs(pose_twist(noisy[t])[0] - pose_twist(exact[t])[0])
               for t in set(noisy) & set(exact)) > 1e-4  # odom drifted away from the truth


def test_noisy_odom_statistics_dead_reckoning_covariances_and_run_time_changes(probe):
    ns = f'{NS}/noise'
    sigma = [0.1, 0.0, 0.0, 0.0, 0.0, 0.2]
    process = started('disk_sim', ns, real_time_factor=5.0, twist_noise_stddev=sigma,
                      noise_seed=1, initial_state=[0.5, 0.2, 0.3, 0.0, 0.0, 0.0])
    node = f'{ns}/disk_sim'
    try:
        odom = probe.listen(Odometry, f'{ns}/odom')
        truth = probe.listen(Odometry, f'{ns}/ground_truth')
        probe.wait_messages(f'{ns}/odom', 400, timeout=40.0)
        samples = sorted(by_stamp(odom).items())
        # the vehicle stands still: the twist is the noise alone
        vx = np.array([m.twist.twist.linear.x for _, m in samples])
        wz = np.array([m.twist.twist.angular.z for _, m in samples])
        n = len(samples)
        for values, s in ((vx, sigma[0]), (wz, sigma[5])):
            assert abs(values.mean()) < 5 * s / math.sqrt(n)
            assert values.std(ddof=1) == pytest.approx(s, rel=5 / math.sqrt(2 * n))
        assert all(m.twist.twist.linear.y == 0.0 for _, m in samples)
        # the pose is the SE(2) arc of each published noisy twist over the period
        periods = [(a, b) for a, b in zip(samples, samples[1:])
                   if b[0] - a[0] == pytest.approx(0.02, abs=1e-9)]  # none lost between
        assert len(periods) > n / 2
        for (t0, before), (t1, now) in periods:
            turn = now.twist.twist.angular.z * (t1 - t0)
            radius = now.twist.twist.linear.x / now.twist.twist.angular.z
            along, across = radius * math.sin(turn), radius * (1 - math.cos(turn))
            heading = yaw(before)
            assert now.pose.pose.position.x == pytest.approx(
                before.pose.pose.position.x + math.cos(heading) * along
                - math.sin(heading) * across, abs=1e-9)
            assert now.pose.pose.position.y == pytest.approx(
                before.pose.pose.position.y + math.sin(heading) * along
                + math.cos(heading) * across, abs=1e-9)
        last = samples[-1][1]
        assert np.diag(np.reshape(last.twist.covariance, (6, 6))) == pytest.approx(
            [0.01, 0.001, 0.001, 0.001, 0.001, 0.04])
        pose_variance = np.diag(np.reshape(last.pose.covariance, (6, 6)))
        assert pose_variance[5] > 0.01 and pose_variance[0] + pose_variance[1] > 0.002
        # the truth stands still at the initial pose
        assert {(m.pose.pose.position.x, m.pose.pose.position.y, m.twist.twist.linear.x)
                for m in truth} == {(0.5, 0.2, 0.0)}
        # run-time: refused values, then the noise switched off: odom is the truth
        for bad in ([0.1] * 5, [-0.1] + [0.0] * 5, [math.nan] + [0.0] * 5):
            result = probe.set_parameters(node, twist_noise_stddev=bad)[0]
            assert not result.successful and 'twist_noise_stddev' in result.reason
        assert not probe.set_parameters(node, noise_seed=-2)[0].successful
        assert probe.set_parameters(node, twist_noise_stddev=[0.0] * 6)[0].successful
        since = len(odom)

        def truth_again():  # ten odom in a row that are the truth at their stamps (messages
            # published before the change may still be on their way), among those whose
            # ground truth has come (at 5x real time the one topic can run behind the other)
            exact = by_stamp(truth)
            tail = [m for m in odom[since:] if stamp_seconds(m) in exact][-10:]
            return len(tail) == 10 and all(np.array_equal(
                pose_twist(m), pose_twist(exact[stamp_seconds(m)])) for m in tail) and tail
        for message in probe.wait_for(truth_again, 30.0, 'odom to be the truth'):
            assert list(message.twist.covariance) == list(
                by_stamp(truth)[stamp_seconds(message)].twist.covariance)
    finally:
        assert process.stop() == 0, process.output()


def test_fleet_vehicles_have_markers_and_ground_truth(probe):
    process = started('fleet_sim', f'{NS}/fleet', vehicles='[a, b]',
                      **{'b.initial_state': '[1.0, 2.0, 0.0, 0.0, 0.0, 0.0]'})
    try:
        markers = probe.listen(MarkerArray, f'{NS}/fleet/b/markers')
        truth = probe.listen(Odometry, f'{NS}/fleet/b/ground_truth')
        odom = probe.listen(Odometry, f'{NS}/fleet/b/odom')
        probe.listen(MarkerArray, f'{NS}/fleet/a/markers')
        probe.wait_messages(f'{NS}/fleet/b/markers', 3, timeout=20.0)
        probe.wait_messages(f'{NS}/fleet/a/markers', 3)
        probe.wait_messages(f'{NS}/fleet/b/ground_truth', 3)
        wheel = markers[-1].markers[0]
        assert (wheel.ns, wheel.header.frame_id) == ('wheel', 'odom')
        assert (wheel.pose.position.x, wheel.pose.position.y) == (1.0, 2.0)
        exact = by_stamp(truth)
        common = [m for m in odom if stamp_seconds(m) in exact]
        assert common and all(np.array_equal(pose_twist(m), pose_twist(exact[stamp_seconds(m)]))
                              for m in common)
    finally:
        assert process.stop() == 0, process.output()
