"""The knife edge on an inclined plane (Bloch §1.6), both principles of §1.3.

Lagrange–d'Alembert: the equations re-derived with sympy from (1.6.1)–(1.6.2), the
cycloid of the text from rest with φ'(0) = ω (the contact point never slides down),
energy conserved and balanced. Vakonomic: the equations re-derived with sympy from the
Euler–Lagrange equations of L_C = L − λ (x' sin φ − y' cos φ) and the constraint; with
p_x(0) = p_y(0) = 0 the motion equals the text's reduced system
φ'' = (m/J) g² sin²α sin φ cos φ t², x' = g sin α cos²φ t, y' = g sin α sin φ cos φ t,
integrated here independently (φ0 = 0 and φ0 ≠ 0): it slides monotonically downhill;
the constraint is preserved, initial data off it are refused. Then over topics.
"""

import math

import numpy as np
import pytest
import sympy as sp
from nav_msgs.msg import Odometry
from rcl_interfaces.srv import GetParameters
from scipy.integrate import solve_ivp
from std_srvs.srv import Empty

from lagrange_dalembert import LagrangeDalembert
from nh_sim.models import KnifeEdge, VakonomicKnifeEdge
from nh_sim.simulation import Simulation
from rosutil import run_to_exit, stamp_seconds, started, stop_all

OMEGA = 2.0
VAKONOMIC_INERTIA = 0.1  # J (kg m^2): m/J = 10 keeps φ' moderate over a few seconds
NS_NH, NS_VK = '/test_knife_nh', '/test_knife_vk'


def symbols():
    return sp.symbols('m J alpha g u_F u_tau')


def lagrangian(x, y, phi, xd, yd, phid):
    m, j, alpha, g, _, _ = symbols()
    return m / 2 * (xd**2 + yd**2) + j / 2 * phid**2 + m * g * x * sp.sin(alpha)  # (1.6.1)


def random_knife(model_class, rng):
    return model_class(mass=rng.uniform(0.5, 3), inertia=rng.uniform(0.01, 1),
                       slope=rng.uniform(-1.5, 1.5), gravity=rng.uniform(0, 20))


def test_lagrange_dalembert_equations_rederived():
    m, j, alpha, g, u_f, u_tau = symbols()
    q = sp.symbols('x y phi')
    qd = sp.symbols('xd yd phid')
    phi = q[2]
    forces = [u_f * sp.cos(phi), u_f * sp.sin(phi), u_tau]  # along the blade; about the normal
    solve = LagrangeDalembert(lagrangian(*q, *qd), q, qd,
                              [[sp.sin(phi), -sp.cos(phi), 0]], forces,  # (1.6.2)
                              symbols=(m, j, alpha, g, u_f, u_tau))
    rng = np.random.default_rng(5)
    for _ in range(50):
        model = random_knife(KnifeEdge, rng)
        state, u = rng.normal(size=5), rng.normal(size=2)
        c, s = math.cos(state[2]), math.sin(state[2])
        qd_value = [state[3] * c, state[3] * s, state[4]]
        qdd, _ = solve([*model.parameter_values.values(), *u], state[:3], qd_value)
        dx = model.rhs(state, u)
        assert dx[:3] == pytest.approx(qd_value, rel=1e-12, abs=1e-14)
        # v' = x'' cos φ + y'' sin φ + φ' (−x' sin φ + y' cos φ), the last term 0 on (1.6.2)
        assert dx[3] == pytest.approx(qdd[0] * c + qdd[1] * s, rel=1e-10, abs=1e-12)
        assert dx[4] == pytest.approx(qdd[2], rel=1e-10, abs=1e-12)


def vakonomic_equations():
    """(x'', y'', φ'', λ') from the Euler–Lagrange equations of L_C, λ a variable without
    velocity, and the time derivative of the constraint (sympy, solved symbolically)."""
    m, j, alpha, g, u_f, u_tau = symbols()
    x, y, phi, xd, yd, phid, lam = sp.symbols('x y phi xd yd phid lam')
    accelerations = sp.symbols('xdd ydd phidd')
    lam_dot = sp.Symbol('lamd')
    q, qd = (x, y, phi), (xd, yd, phid)
    constraint = xd * sp.sin(phi) - yd * sp.cos(phi)
    l_c = lagrangian(*q, *qd) - lam * constraint

    def time_derivative(expression):
        return (sum(sp.diff(expression, a) * b for a, b in zip(q + qd, qd + accelerations))
                + sp.diff(expression, lam) * lam_dot)
    forces = [u_f * sp.cos(phi), u_f * sp.sin(phi), u_tau]
    equations = [time_derivative(sp.diff(l_c, v)) - sp.diff(l_c, c) - f
                 for c, v, f in zip(q, qd, forces)] + [time_derivative(constraint)]
    solution = sp.solve(equations, [*accelerations, lam_dot], dict=True)[0]
    arguments = (m, j, alpha, g, u_f, u_tau, x, y, phi, xd, yd, phid, lam)
    return sp.lambdify(arguments, [solution[a] for a in (*accelerations, lam_dot)])


def on_constraint(rng):
    state = rng.normal(size=7)
    speed = rng.normal()
    state[3], state[4] = speed * math.cos(state[2]), speed * math.sin(state[2])
    return state


def test_vakonomic_equations_rederived_from_the_constrained_lagrangian():
    derived = vakonomic_equations()
    rng = np.random.default_rng(6)
    for _ in range(50):
        model = random_knife(VakonomicKnifeEdge, rng)
        state, u = on_constraint(rng), rng.normal(size=2)
        expected = derived(*model.parameter_values.values(), *u, *state)
        dx = model.rhs(state, u)
        assert dx[:3] == pytest.approx(state[3:6], rel=1e-15)
        assert dx[3:] == pytest.approx(expected, rel=1e-10, abs=1e-12)


def cycloid(model, t, omega=OMEGA):
    """§1.6 from rest at the origin with φ(0) = 0, φ'(0) = ω."""
    ga = model.gravity * math.sin(model.slope)
    return (ga / (2 * omega**2) * np.sin(omega * t)**2,
            ga / (2 * omega**2) * (omega * t - 0.5 * np.sin(2 * omega * t)))


def test_nonholonomic_knife_edge_runs_on_the_cycloid_and_never_slides_down():
    model = KnifeEdge()
    times, states = Simulation(model, 'dynamic', 1e-3, [0, 0, 0, 0, OMEGA]).run(10.0, every=10)
    x, y = cycloid(model, times)
    error = max(np.max(np.abs(states[:, 0] - x)), np.max(np.abs(states[:, 1] - y)))
    print(f'knife edge (Lagrange-d\'Alembert): off the cycloid by {error:.1e} m')
    assert error < 1e-9
    ga = model.gravity * math.sin(model.slope)
    assert np.max(states[:, 0]) <= ga / (2 * OMEGA**2) + 1e-12  # never further down
    energies = [model.energy(s) for s in states]
    assert np.ptp(energies) < 1e-12 * max(1.0, abs(energies[0]))
    assert energies[0] == pytest.approx(0.5 * model.inertia * OMEGA**2)  # E(0) = ½ J ω²
    rng = np.random.default_rng(8)
    for _ in range(10):
        state, u = rng.normal(size=5), rng.normal(size=2)
        dx = model.rhs(state, u)
        eps = 1e-6
        rate = (model.energy(state + eps * dx) - model.energy(state - eps * dx)) / (2 * eps)
        assert rate == pytest.approx(u[0] * state[3] + u[1] * state[4], rel=1e-6, abs=1e-9)


def reduced_vakonomic(model, phi0, times):
    """The text's reduced system for p_x(0) = p_y(0) = 0, φ'(0) = 0, integrated with
    scipy: columns φ, x, y, x', y', λ at ``times``."""
    m, j = model.mass, model.inertia
    ga = model.gravity * math.sin(model.slope)

    def field(t, z):
        phi, _, _, _ = z
        return [z[1], m / j * ga**2 * math.sin(phi) * math.cos(phi) * t**2,
                ga * math.cos(phi)**2 * t, ga * math.sin(phi) * math.cos(phi) * t]
    solution = solve_ivp(field, (0.0, times[-1]), [phi0, 0.0, 0.0, 0.0], t_eval=times,
                         method='DOP853', rtol=1e-13, atol=1e-13)
    phi, _, x, y = solution.y
    return np.column_stack([phi, x, y, ga * np.cos(phi)**2 * times,
                            ga * np.sin(phi) * np.cos(phi) * times,
                            -m * ga * np.sin(phi) * times])


@pytest.mark.parametrize('phi0', [0.0, 0.3])
def test_vakonomic_knife_edge_slides_down_as_the_text_says(phi0):
    model = VakonomicKnifeEdge(inertia=VAKONOMIC_INERTIA)
    times, states = Simulation(model, 'dynamic', 1e-3, [0, 0, phi0, 0, 0, 0, 0]).run(
        3.0, every=10)
    expected = reduced_vakonomic(model, phi0, times)
    got = states[:, [2, 0, 1, 3, 4, 6]]
    scale = np.maximum(1.0, np.max(np.abs(expected), axis=0))
    error = np.max(np.abs(got - expected) / scale)
    print(f'vakonomic knife edge, phi0 = {phi0}: scaled difference from the reduced '
          f'system {error:.1e}')
    assert error < 1e-6  # RK4 at dt = 1 ms on φ' growing like t³ (4th order: 16x per halving)
    assert np.all(np.diff(states[:, 0]) >= 0) and states[-1, 0] > 1.0  # downhill, steadily
    momenta = np.array([model.momenta(s) for s in states])
    ga = model.gravity * math.sin(model.slope)
    assert momenta[:, 0] == pytest.approx(model.mass * ga * times, abs=1e-7)
    assert momenta[:, 1] == pytest.approx(0.0, abs=1e-7)
    drift = max(abs(model.constraint(s)) for s in states)
    energies = [model.energy(s) for s in states]
    print(f'  constraint drift {drift:.1e} m/s, energy drift {np.ptp(energies):.1e} J')
    assert drift < 1e-7 and np.ptp(energies) < 1e-6 * max(1.0, np.max(np.abs(energies)))


def test_vakonomic_motion_differs_from_the_nonholonomic_one():
    """From the same rest state φ0 = 0.3 the mechanics slides along the blade, the
    vakonomic motion differently (the contrast of §1.3)."""
    nonholonomic = KnifeEdge(inertia=VAKONOMIC_INERTIA)
    vakonomic = VakonomicKnifeEdge(inertia=VAKONOMIC_INERTIA)
    _, a = Simulation(nonholonomic, 'dynamic', 1e-3, [0, 0, 0.3, 0, 0]).run(2.0, every=100)
    _, b = Simulation(vakonomic, 'dynamic', 1e-3, [0, 0, 0.3, 0, 0, 0, 0]).run(2.0, every=100)
    assert np.max(np.abs(a[:, 2] - 0.3)) == 0.0  # J φ'' = 0: the heading stays
    assert np.max(np.abs(b[:, 2] - 0.3)) > 0.1   # vakonomic: the blade turns


def test_vakonomic_initial_data_off_the_constraint_are_refused():
    model = VakonomicKnifeEdge()
    reason = model.state_problem(np.array([0, 0, 0.0, 0, 1.0, 0, 0]))
    assert reason is not None and 'constraint' in reason
    assert model.state_problem(np.array([0, 0, 0.5, math.cos(0.5), math.sin(0.5), 0, 0])) \
        is None
    with pytest.raises(ValueError, match='constraint'):
        Simulation(model, 'dynamic', 1e-3, [0, 0, 0.0, 0, 1.0, 0, 0])


# --- over topics ------------------------------------------------------------------

@pytest.fixture(scope='module')
def knife_sims():
    processes = {
        'nh': started('knife_edge_sim', NS_NH, real_time_factor=5.0,
                      initial_state=[0.0, 0.0, 0.0, 0.0, OMEGA]),
        'vk': started('knife_edge_sim', NS_VK, real_time_factor=5.0, principle='vakonomic',
                      inertia=VAKONOMIC_INERTIA,
                      initial_state=[0.0, 0.0, 0.3, 0.0, 0.0, 0.0, 0.0]),
    }
    yield processes
    codes = dict(zip(processes, stop_all(processes.values())))
    assert all(code == 0 for code in codes.values()), codes


def parameter(probe, node, name):
    request = GetParameters.Request(names=[name])
    value = probe.call(GetParameters, f'{node}/get_parameters', request).values[0]
    return value.string_value or list(value.string_array_value)


def yaw(odom):
    q = odom.pose.pose.orientation
    return 2.0 * math.atan2(q.z, q.w)


def test_nonholonomic_knife_edge_over_topics(knife_sims, probe):
    node = f'{NS_NH}/knife_edge_sim'
    odom = probe.listen(Odometry, f'{NS_NH}/odom')
    assert parameter(probe, node, 'principle') == 'lagrange_dalembert'
    assert parameter(probe, node, 'state_names') == ['x', 'y', 'phi', 'v', 'phi_dot']
    probe.wait_for(lambda: odom and stamp_seconds(odom[-1]) > 4.0, 20.0, '4 s of motion',
                   progress=lambda: len(odom))
    model = KnifeEdge()
    times = np.array([stamp_seconds(m) for m in odom])
    x, y = cycloid(model, times)
    assert [m.pose.pose.position.x for m in odom] == pytest.approx(x, abs=1e-9)
    assert [m.pose.pose.position.y for m in odom] == pytest.approx(y, abs=1e-9)
    assert max(m.pose.pose.position.x for m in odom) <= \
        model.gravity * math.sin(model.slope) / (2 * OMEGA**2) + 1e-12
    for m in odom:
        assert m.twist.twist.linear.y == 0.0 and m.twist.twist.angular.z == OMEGA
    result = probe.set_parameters(node, principle='vakonomic')[0]
    assert not result.successful  # read-only


def test_vakonomic_knife_edge_over_topics(knife_sims, probe):
    node = f'{NS_VK}/knife_edge_sim'
    odom = probe.listen(Odometry, f'{NS_VK}/odom')
    assert parameter(probe, node, 'principle') == 'vakonomic'
    assert parameter(probe, node, 'state_names') == \
        ['x', 'y', 'phi', 'x_dot', 'y_dot', 'phi_dot', 'lambda']
    probe.wait_for(lambda: odom, 10.0, 'odom')  # subscribed before the reset's publish
    before = stamp_seconds(odom[-1])  # the start's state (at rest at 0) is older than this
    probe.call(Empty, f'{node}/reset', Empty.Request())  # the state restarts, the clock not

    def reset_index():
        found = [k for k, m in enumerate(odom) if stamp_seconds(m) >= before
                 and m.pose.pose.position.x == 0.0 and m.pose.pose.position.y == 0.0
                 and m.twist.twist.linear.x == 0.0]
        return found[-1] if found else None
    probe.wait_for(lambda: reset_index() is not None, 10.0, 'the reset state')
    t0 = stamp_seconds(odom[reset_index()])
    probe.wait_for(lambda: stamp_seconds(odom[-1]) > t0 + 2.5, 20.0, '2.5 s of sliding',
                   progress=lambda: len(odom))
    messages = [m for m in odom[reset_index():] if stamp_seconds(m) <= t0 + 2.5]
    times = np.array([stamp_seconds(m) for m in messages]) - t0
    expected = reduced_vakonomic(VakonomicKnifeEdge(inertia=VAKONOMIC_INERTIA), 0.3, times)
    phi, x, y, x_dot, y_dot = expected[:, :5].T
    got_x = np.array([m.pose.pose.position.x for m in messages])
    assert got_x == pytest.approx(x, abs=1e-6)
    assert [m.pose.pose.position.y for m in messages] == pytest.approx(y, abs=1e-6)
    turn = np.array([yaw(m) for m in messages]) - phi
    assert np.max(np.abs(np.angle(np.exp(1j * turn)))) < 1e-6
    forward = x_dot * np.cos(phi) + y_dot * np.sin(phi)
    assert [m.twist.twist.linear.x for m in messages] == pytest.approx(forward, abs=1e-5)
    assert np.all(np.diff(got_x) >= 0) and got_x[-1] > 1.0  # slides down the slope
    refused = probe.set_parameters(node, initial_state=[0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0])[0]
    assert not refused.successful and 'constraint' in refused.reason
    assert knife_sims['vk'].running()


def test_a_bad_principle_or_initial_state_ends_the_start_with_a_reason():
    code, output = run_to_exit('knife_edge_sim', '-p', 'principle:=variational')
    assert code == 2 and 'principle' in output
    code, output = run_to_exit('knife_edge_sim', '-p', 'principle:=vakonomic',
                               '-p', 'initial_state:=[0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]')
    assert code == 2 and 'constraint' in output
