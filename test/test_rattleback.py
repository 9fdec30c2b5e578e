"""The rattleback (Bloch §1.12): nh_sim.models.rattleback and rattleback_sim.

Oracles: the equations against an independent Newton–Euler solve in the space frame
(constraint force as an unknown, the contact point's rate by finite differences);
the contact point on the surface with the normal −γ; energy conserved with
fourth-order convergence of the RK4 drift; the rolling constraint along a trajectory
(finite-difference velocity of G = q (r × ω) q*); the Kane–Levinson spin reversal
(−5 rad/s reverses in about 4 s, +5 rad/s not within 15 s: the ideal model reverses
it too, at about 22 s); then the shipped config over topics.
"""

import math

import numpy as np
import pytest
from nav_msgs.msg import Odometry
from scipy.spatial.transform import Rotation

from nh_sim.models.rattleback import ParaboloidRattleback, Rattleback
from nh_sim.simulation import Simulation
from rosutil import NodeProcess, shipped_parameters, stamp_seconds

NS = '/test_rattleback'
SHIPPED = shipped_parameters('rattleback_sim')
MODELS = (Rattleback(), ParaboloidRattleback())


def spinning(spin, tilt=0.01):
    """Tilted by ``tilt`` about the long axis 1, spinning at ``spin`` about the vertical."""
    return [math.cos(tilt / 2), math.sin(tilt / 2), 0.0, 0.0, 0.0, 0.0, spin, 0.0, 0.0]


def matrix(q):
    return Rotation.from_quat(np.roll(np.asarray(q[:4]) / np.linalg.norm(q[:4]), -1)).as_matrix()


def random_state(rng):
    """A random attitude tilted up to 0.6 rad, random rates and position."""
    axis = rng.normal(size=3)
    axis[2] = 0.0
    tilt = Rotation.from_rotvec(rng.uniform(0, 0.6) * axis / np.linalg.norm(axis))
    attitude = tilt * Rotation.from_euler('z', rng.uniform(-math.pi, math.pi))
    return np.concatenate([np.roll(attitude.as_quat(), 1), rng.normal(0, 3, 3),
                           rng.normal(size=2)])


def random_model(rng, model_class):
    a, b = rng.uniform(1e-4, 2e-3, 2)
    inertia = {'inertia_per_mass': (a, b, 0.9 * (a + b)),
               'product_per_mass': rng.uniform(-5e-5, 5e-5), 'mass': rng.uniform(0.2, 3)}
    if model_class is Rattleback:
        return Rattleback(**inertia, semi_axes=tuple(rng.uniform(0.02, 0.3, 3)),
                          com_offset=rng.uniform(-0.01, 0.01))
    return ParaboloidRattleback(**inertia, curvatures=tuple(rng.uniform(0.3, 30, 2)),
                                vertex_depth=rng.uniform(0.001, 0.05))


def contact_in_space(model, q):
    """ρ = q r q*: G to the contact point in the space frame (the model's r)."""
    return matrix(q) @ model.contact_point([*q[:4], 0.0, 0.0, 0.0, 0.0, 0.0])


def newton_euler_rates(model, x, eps=1e-6):
    """(ω'_space, a_G) from m a_G = F − m g e_z, d/dt(I_s ω) = ρ × F and the rolling
    constraint v_G = −ω × ρ differentiated in time: 9 linear equations in
    (ω', a_G, F), ρ' by a central difference along the rotation."""
    rot = matrix(x)
    omega = rot @ x[4:7]
    inertia = rot @ model.inertia_matrix @ rot.T
    rho = contact_in_space(model, x)

    def rho_at(h):
        turned = Rotation.from_rotvec(h * omega) * Rotation.from_matrix(rot)
        return contact_in_space(model, np.roll(turned.as_quat(), 1))
    rho_dot = (rho_at(eps) - rho_at(-eps)) / (2 * eps)
    skew = lambda v: np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])  # noqa: E731
    m, g, zero, one = model.mass, model.gravity, np.zeros((3, 3)), np.eye(3)
    system = np.block([[zero, m * one, -one],            # m a_G − F = −m g e_z
                       [inertia, zero, -skew(rho)],      # I_s ω' − ρ × F = −ω × I_s ω
                       [-skew(rho), one, zero]])         # a_G + ω' × ρ = −ω × ρ'
    rhs = np.concatenate([[0, 0, -m * g], -np.cross(omega, inertia @ omega),
                          -np.cross(omega, rho_dot)])
    solution = np.linalg.solve(system, rhs)
    return solution[:3], solution[3:6]


@pytest.mark.parametrize('model_class', [Rattleback, ParaboloidRattleback])
def test_equations_agree_with_newton_euler_in_the_space_frame(model_class):
    rng = np.random.default_rng(11)
    worst = 0.0
    for k in range(40):
        model = model_class() if k == 0 else random_model(rng, model_class)
        x = random_state(rng)
        omega_dot_space, _ = newton_euler_rates(model, x)
        rot = matrix(x)
        omega_dot_body = rot.T @ omega_dot_space  # ω' in the body = Rᵀ ω'_s (ω × ω = 0)
        dx = model.rhs(x, [])
        scale = max(1.0, np.max(np.abs(omega_dot_body)))
        error = np.max(np.abs(dx[4:7] - omega_dot_body)) / scale
        worst = max(worst, error)
        assert error < 1e-6, (k, dx[4:7], omega_dot_body)
        # the attitude: q' = ½ q ⊗ (0, ω)
        w, v = x[0], x[1:4]
        assert dx[0] == pytest.approx(-0.5 * v @ x[4:7], abs=1e-12)
        assert dx[1:4] == pytest.approx(0.5 * (w * x[4:7] + np.cross(v, x[4:7])), abs=1e-12)
    print(f'{model_class.__name__}: largest scaled difference from Newton-Euler {worst:.1e}')


def on_surface(model, r):
    """(the surface's implicit function, its gradient) at r (body frame)."""
    if isinstance(model, ParaboloidRattleback):
        k1, k2 = model.curvatures
        return (0.5 * (k1 * r[0]**2 + k2 * r[1]**2) - model.vertex_depth - r[2],
                np.array([k1 * r[0], k2 * r[1], -1.0]))
    p = r - [0.0, 0.0, model.com_offset]
    g = np.array(model.semi_axes) ** 2
    return p @ (p / g) - 1.0, 2 * p / g


@pytest.mark.parametrize('model_class', [Rattleback, ParaboloidRattleback])
def test_the_contact_point_is_on_the_surface_with_the_normal_down(model_class):
    rng = np.random.default_rng(5)
    for _ in range(50):
        model = random_model(rng, model_class)
        x = random_state(rng)
        r, gamma = model.contact_point(x), matrix(x)[2]
        level, gradient = on_surface(model, r)
        assert level == pytest.approx(0.0, abs=1e-12)
        assert gradient / np.linalg.norm(gradient) == pytest.approx(-gamma, abs=1e-12)
        assert model.height(x) == pytest.approx(-gamma @ r, abs=1e-15)
        assert model.centre_velocity(x) == pytest.approx(np.cross(r, x[4:7]), abs=1e-14)


def test_the_defaults_are_the_kane_levinson_body_and_the_paraboloid_osculates_it():
    ellipsoid, paraboloid = MODELS
    assert ellipsoid.semi_axes == (0.2, 0.03, 0.02) and ellipsoid.com_offset == 0.01
    assert ellipsoid.inertia_per_mass == (2e-4, 16e-4, 17e-4)
    assert ellipsoid.product_per_mass == -0.2e-4
    upright = spinning(0.0, 0.0)
    assert ellipsoid.contact_point(upright) == pytest.approx(paraboloid.contact_point(upright),
                                                             abs=1e-15)
    # the same contact point and curvatures at the bottom: the same equations upright
    rng = np.random.default_rng(2)
    for _ in range(5):
        upright[4:7] = rng.normal(0, 3, 3)
        assert ellipsoid.rates(upright, []) == pytest.approx(paraboloid.rates(upright, []),
                                                             rel=1e-12, abs=1e-12)
    assert ellipsoid.height(spinning(0.0, 0.0)) == pytest.approx(0.01)


def energy_drift(model, x0, dt, duration):
    _, states = Simulation(model, 'dynamic', dt, x0).run(duration, every=round(0.01 / dt))
    energies = np.array([model.energy(x) for x in states])
    return np.max(np.abs(energies - energies[0])) / abs(energies[0])


def test_energy_is_conserved_to_the_accuracy_of_rk4():
    for model in MODELS:
        x0 = spinning(-5.0)  # through the reversal: the strongest rattling
        coarse, fine = (energy_drift(model, x0, dt, 6.0) for dt in (1e-3, 5e-4))
        print(f'{model.name}: energy drift over 6 s {coarse:.1e} (dt 1 ms), {fine:.1e} (0.5 ms)')
        assert fine < 1e-5 and coarse / fine > 12  # fourth order: 16
    assert energy_drift(MODELS[0], spinning(5.0), 1e-3, 6.0) < 1e-7


def test_the_contact_point_does_not_slide_along_a_trajectory():
    for model in MODELS:
        x0 = spinning(-5.0)
        x0[4] = 0.5  # and rocking about the long axis
        dt = 2.5e-4
        _, states = Simulation(model, 'dynamic', dt, x0).run(1.0)
        positions = np.array([[x[7], x[8], model.height(x)] for x in states])
        velocity = (positions[2:] - positions[:-2]) / (2 * dt)
        for x, v in zip(states[1:-1:100], velocity[::100]):
            assert np.max(np.abs(model.contact_velocity(x))) < 1e-15
            # the material contact point at rest: v_G = −ω × ρ in space
            rho = contact_in_space(model, x)
            expected = -np.cross(matrix(x) @ x[4:7], rho)
            assert v == pytest.approx(expected, abs=1e-5)


def yaw_rates(model, spin, duration):
    times, states = Simulation(model, 'dynamic', 1e-3, spinning(spin)).run(duration, every=10)
    return np.asarray(times), np.array([model.yaw_rate(x) for x in states])


@pytest.mark.parametrize('model', MODELS, ids=lambda m: m.name)
def test_a_negative_spin_reverses_and_a_positive_one_does_not(model):
    times, rates = yaw_rates(model, -5.0, 8.0)
    reversal = times[np.argmax(rates > 0)]
    print(f'{model.name}: -5 rad/s reverses at t = {reversal:.2f} s, up to {rates.max():.2f}')
    assert rates[0] == pytest.approx(-5.0, rel=1e-3) and 1.0 < reversal < 6.0
    assert rates.max() > 2.0
    times, rates = yaw_rates(model, 5.0, 15.0)
    assert np.all(rates > 0.5)


# --- over topics ------------------------------------------------------------------

def space_yaw_rate(odom):
    """The vertical component of ω: q applied to the body rates of the twist."""
    q = odom.pose.pose.orientation
    w = odom.twist.twist.angular
    return (matrix([q.w, q.x, q.y, q.z]) @ [w.x, w.y, w.z])[2]


def test_the_shipped_spin_reverses_in_the_odom_yaw_rate(probe):
    assert SHIPPED['initial_state'][6] == -5.0
    odom = probe.listen(Odometry, f'{NS}/odom')
    # the shipped file applies in the test's namespace (its key is /**/rattleback_sim)
    sim = NodeProcess('rattleback_sim', '--params-file', 'config/rattleback_sim.yaml',
                      '-r', f'__ns:={NS}',
                      '-p', 'real_time_factor:=0.0', '-p', 'paused:=true')
    try:
        probe.wait_for(lambda: odom, 20.0, 'odom of the paused simulator at t = 0')
        assert stamp_seconds(odom[-1]) == 0.0
        assert probe.set_parameters(f'{NS}/rattleback_sim', paused=False)[0].successful
        probe.wait_for(lambda: odom and stamp_seconds(odom[-1]) >= 7.0, 30.0,
                       '7 s of simulation time', progress=lambda: len(odom))
    finally:
        assert sim.stop() == 0, sim.output()[-3000:]
    assert odom[-1].child_frame_id and odom[-1].header.frame_id
    early = [space_yaw_rate(o) for o in odom if stamp_seconds(o) < 1.0]
    late = [space_yaw_rate(o) for o in odom if 5.0 < stamp_seconds(o) < 7.0]
    assert early and max(early) < -4.0
    assert late and max(late) > 2.0
    first = next(stamp_seconds(o) for o in odom if space_yaw_rate(o) > 0)
    reference = Rattleback(**{p.name: SHIPPED[p.name] for p in Rattleback.parameters})
    times, rates = Simulation.as_node(reference, 'dynamic', SHIPPED['initial_state'],
                                      integrator=SHIPPED['integrator'],
                                      tolerance=SHIPPED['tolerance']).run(7.0)
    expected = times[np.argmax(np.array([reference.yaw_rate(x) for x in rates]) > 0)]
    assert first == pytest.approx(expected, abs=0.03)  # one publish period at 50 Hz
