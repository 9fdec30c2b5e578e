"""What falling_disk_sim and unicycle_rotor_sim publish is the geometry of §1.5's Lagrangian.

From the published frames alone (the odom pose and body twist, the joints, the
markers) the wheel's centre of mass and body frame are rebuilt along a free
trajectory; the kinetic energy ½ m |c'|² + ½ ωᵀ diag(J, I, J) ω (+ ½ C (rotor rate)²)
plus m g c_z computed from that reconstruction must equal the package's energy at the
state the messages carry (1e-8 relative). A disk drawn leaning the wrong way, or a
spin turning the wrong way, changes c' and fails it (4.19 J instead of 3.58 J on the
falling disk's steady circle at θ = 0.3). The same frames must show the centre R sin θ to the left of
the heading, the wheel rolling without slipping, and a positive wheel rate rolling
forwards.
"""

import math

import numpy as np
import pytest
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState
from visualization_msgs.msg import MarkerArray

from nh_sim.models import FallingDisk, UnicycleRotor
from rosutil import stamp_seconds, started, stop_all

NS = '/test_rolling_geometry'
DISK, UNICYCLE = FallingDisk(), UnicycleRotor()
# wobbling and turning, well above the critical wheel rate
DISK_X0 = [0.1, -0.2, 0.25, 0.4, 0.3, 0.6, 1.5, 9.0]
UNICYCLE_X0 = [0.2, 0.1, 0.3, 0.4, 0.1, -0.2, 0.5, 1.5, 9.0, 1.2]
TRIPLES = 40  # (odom, joint_states, markers) at one stamp each


@pytest.fixture(scope='module')
def rolling_sims():
    common = dict(real_time_factor=1.0, marker_rate=50.0)
    processes = {
        'disk': started('falling_disk_sim', f'{NS}/disk', initial_state=DISK_X0, **common),
        'unicycle': started('unicycle_rotor_sim', f'{NS}/unicycle', initial_state=UNICYCLE_X0,
                            **common),
    }
    yield processes
    codes = dict(zip(processes, stop_all(processes.values())))
    assert all(code == 0 for code in codes.values()), codes


def published(probe, ns):
    """``TRIPLES`` (odom, joint_states, markers) of one stamp each, as a user receives them."""
    odom = probe.listen(Odometry, f'{ns}/odom')
    joints = probe.listen(JointState, f'{ns}/joint_states')
    markers = probe.listen(MarkerArray, f'{ns}/markers')

    def triples():
        by_odom = {stamp_seconds(o): o for o in odom}
        by_joints = {stamp_seconds(j): j for j in joints}
        return [(by_odom[t], by_joints[t], m) for m in markers
                if (t := stamp_seconds(m.markers[0])) in by_odom and t in by_joints]
    return probe.wait_for(lambda: len(found := triples()) >= TRIPLES and found, 30.0,
                          f'{TRIPLES} stamps of odom, joint_states and markers on {ns}')


def matrix(q):
    """Rotation matrix of a geometry_msgs quaternion."""
    w, x, y, z = q.w, q.x, q.y, q.z
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def vector(v):
    return np.array([v.x, v.y, v.z])


def wheel_energy(model, frame, p_dot, frame_rate, psi_dot):
    """(½ m |c'|² + ½ ωᵀ diag(J, I, J) ω + m g c_z, velocity of the wheel's point at the
    contact) of a wheel whose frame (columns x, y, z) has its contact point moving at p'
    and turns at ``frame_rate``, the wheel turning at ψ' about the frame's y."""
    ex, ey, ez = frame.T
    arm = model.radius * ez  # from the contact point to the centre
    centre_dot = p_dot + np.cross(frame_rate, arm)
    wheel_rate = frame_rate + psi_dot * ey
    energy = 0.5 * model.mass * centre_dot @ centre_dot + 0.5 * (
        model.inertia_diameter * ((wheel_rate @ ex)**2 + (wheel_rate @ ez)**2)
        + model.inertia_axle * (wheel_rate @ ey)**2) + model.mass * model.gravity * arm[2]
    return energy, centre_dot - np.cross(wheel_rate, arm)


def reconstruction(model, odom, joints, markers):
    """(centre, body-frame quantities, energy) of the wheel rebuilt from the messages:
    the odom frame F (origin at the contact point p) has the heading as x, the axle as y,
    z from p to the centre c = p + R z; the wheel turns by ψ about y, the rotor (if any)
    by χ about −x, as the tilt. Velocities from the odom twist (F's) and the joint rates."""
    r = model.radius
    joint = dict(zip(joints.name, zip(joints.position, joints.velocity)))
    shapes = {m.ns: m for m in markers.markers}
    frame = matrix(odom.pose.pose.orientation)
    ex, ey, ez = frame.T
    p = vector(odom.pose.pose.position)
    p_dot = frame @ vector(odom.twist.twist.linear)
    frame_rate = frame @ vector(odom.twist.twist.angular)
    (psi, psi_dot), (theta, theta_dot) = joint['wheel'], joint['tilt']
    centre = p + r * ez
    # the markers draw the same frame: the wheel's centre and axle, the spoke at ψ
    assert vector(shapes['wheel'].pose.position) == pytest.approx(centre, abs=1e-9)
    assert matrix(shapes['wheel'].pose.orientation)[:, 2] == pytest.approx(ey, abs=1e-9)
    start, end = (vector(point) for point in shapes['spoke'].points)
    assert (end - start) / r == pytest.approx(math.cos(psi) * ez + math.sin(psi) * ex, abs=1e-9)
    # the tilt as the Lagrangian has it: centre R sin θ to the left, R cos θ up
    heading = np.array([ex[0], ex[1], 0.0]) / math.hypot(ex[0], ex[1])
    left = np.cross([0.0, 0.0, 1.0], heading)
    assert ex[2] == pytest.approx(0.0, abs=1e-12)
    assert centre - p == pytest.approx(
        r * (math.sin(theta) * left + [0.0, 0.0, math.cos(theta)]), abs=1e-9)
    # rolling without slipping: the wheel's point at p is at rest; ψ' > 0 rolls forwards
    kinetic, slip = wheel_energy(model, frame, p_dot, frame_rate, psi_dot)
    assert slip == pytest.approx(0, abs=1e-9)
    assert p_dot @ heading == pytest.approx(r * psi_dot, rel=1e-12, abs=1e-12)
    if 'rotor' in joint:
        chi, chi_dot = joint['rotor']
        bar = math.cos(chi) * ey - math.sin(chi) * ez  # turned by χ about −x
        assert matrix(shapes['rotor'].pose.orientation)[:, 1] == pytest.approx(bar, abs=1e-9)
        kinetic += 0.5 * model.rotor_inertia * (frame_rate @ ex - chi_dot)**2
    energy = kinetic
    phi = math.atan2(heading[1], heading[0])
    phi_dot = frame_rate[2]  # the heading rate: the frame's rate about the vertical
    return dict(p=p, theta=theta, theta_dot=theta_dot, psi=psi, psi_dot=psi_dot, phi=phi,
                phi_dot=phi_dot, joint=joint, energy=energy)


def package_energy(model, rebuilt):
    """The model's own energy at the state the messages carry, in ``state_names`` order."""
    x, y = rebuilt['p'][:2]
    values = dict(x=x, y=y, theta=rebuilt['theta'], phi=rebuilt['phi'], psi=rebuilt['psi'],
                  theta_dot=rebuilt['theta_dot'], phi_dot=rebuilt['phi_dot'],
                  psi_dot=rebuilt['psi_dot'])
    if 'rotor' in rebuilt['joint']:
        values['chi'], values['chi_dot'] = rebuilt['joint']['rotor']
    return model.energy(np.array([values[name] for name in model.state_names]))


@pytest.mark.parametrize('name, model', [('disk', DISK), ('unicycle', UNICYCLE)])
def test_the_published_frames_carry_the_energy_of_the_lagrangian(rolling_sims, probe,
                                                                 name, model):
    worst, tilts = 0.0, []
    for odom, joints, markers in published(probe, f'{NS}/{name}'):
        rebuilt = reconstruction(model, odom, joints, markers)
        expected = package_energy(model, rebuilt)
        worst = max(worst, abs(rebuilt['energy'] - expected) / abs(expected))
        tilts.append(rebuilt['theta'])
    print(f'{name}: energy from the published frames within {worst:.1e} of the model\'s')
    assert worst < 1e-8
    assert np.ptp(tilts) > 1e-3  # it wobbles: the test sees tilt rates, not a still disk


def test_a_disk_leaning_the_other_way_would_fail():
    """The same energy with the centre mirrored to the right of the heading (what was
    published before) on the steady circle at tilt 0.3: off by far more than the tolerance."""
    tilt, rate = 0.3, 2.0
    spin = DISK.steady_circle_spin(tilt, rate)
    x = np.array([0, 0, tilt, 0, 0, 0, rate, spin])
    c, s = math.cos(tilt), math.sin(tilt)
    right_lean = np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])  # about +x by θ
    energy, _ = wheel_energy(DISK, right_lean, np.array([DISK.radius * spin, 0.0, 0.0]),
                             np.array([0.0, 0.0, rate]), spin)
    left_lean = right_lean.T
    assert wheel_energy(DISK, left_lean, np.array([DISK.radius * spin, 0.0, 0.0]),
                        np.array([0.0, 0.0, rate]), spin)[0] == pytest.approx(DISK.energy(x),
                                                                           rel=1e-12)
    assert abs(energy - DISK.energy(x)) > 0.1
