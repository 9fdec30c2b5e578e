"""ball_sim over real topics (Bloch §1.9): the homogeneous ball under constant forces in
lock-step against (1.9.13), and the shipped Chaplygin ball's integrals on /diagnostics,
kept through a run-time change of plate_rate. Started once for the module.
"""

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Odometry
from std_msgs.msg import Float64MultiArray
from std_srvs.srv import Empty

from rosutil import REPO, NodeProcess, diagnostics_of, stamp_seconds, started, stop_all

LOCKSTEP, SHIPPED = '/test_ball_lockstep', '/test_ball_shipped'
MASS, RADIUS, K2 = 2.0, 0.1, 0.004  # a solid ball: k² = 2a²/5
START = [0.1, -0.2, 1.0, 0.0, 0.0, 0.0, 2.0, -1.0, 3.0]  # identity attitude: ω = Ω
FORCE = [0.3, -0.2]
RESEND_AFTER, RESENDS = 5.0, 4  # s a period may take before its command is sent again
INTEGRALS = ('spin_momentum', 'contact_momentum_x', 'contact_momentum_y',
             'contact_momentum_z', 'plate_frame_energy')


@pytest.fixture(scope='module')
def sims():
    processes = {
        'lockstep': started('ball_sim', LOCKSTEP, lockstep=True, real_time_factor=0.0,
                            mass=MASS, radius=RADIUS,
                            inertia=[MASS * K2] * 3, initial_state=START,
                            cmd_vel_timeout=1000.0),
        'shipped': NodeProcess('ball_sim', '--params-file', str(REPO / 'config/ball_sim.yaml'),
                               '-r', f'__ns:={SHIPPED}', '-p', 'real_time_factor:=5.0'),
    }
    yield processes
    codes = dict(zip(processes, stop_all(processes.values())))
    assert all(code == 0 for code in codes.values()), codes


def test_constant_forces_move_the_homogeneous_ball_as_1_9_13(sims, probe):
    """250 periods (5 s) of constant forces, one effort_cmd per period: every odometry
    position within 1e-9 m of x0 + v0 t + ½ a²/(a²+k²) (u/m) t², at z = a."""
    odom = probe.listen(Odometry, f'{LOCKSTEP}/odom')
    pub = probe.publisher(Float64MultiArray, f'{LOCKSTEP}/effort_cmd')
    probe.wait_for(lambda: odom, 15.0, 'the waiting ball')
    latest = lambda: max(stamp_seconds(m) for m in odom)  # noqa: E731
    periods, resent = 250, 0
    for k in range(1, periods + 1):
        pub.publish(Float64MultiArray(data=FORCE))
        # once a period: the command is sent again only when the ball still holds the
        # period before after RESEND_AFTER s (a command it took releases its period within
        # milliseconds; one a loaded machine delayed that long is the rare case, and a
        # second release would show in the final stamp asserted below)
        for attempt in range(RESENDS + 1):
            try:
                probe.wait_for(lambda: latest() >= 0.02 * k - 1e-9, RESEND_AFTER, f'period {k}')
                break
            except AssertionError:
                if attempt == RESENDS:
                    raise
                resent += 1
                pub.publish(Float64MultiArray(data=FORCE))
    omega = np.array(START[6:9])
    v0 = RADIUS * np.array([omega[1], -omega[0]])  # ṙ = ω × a e₃
    gain = RADIUS**2 / (RADIUS**2 + K2) * np.array(FORCE) / MASS
    worst = 0.0
    for message in odom:
        t = stamp_seconds(message)
        p = message.pose.pose.position
        expected = np.array(START[:2]) + v0 * t + 0.5 * gain * t * t
        worst = max(worst, np.max(np.abs([p.x - expected[0], p.y - expected[1]])))
        assert p.z == pytest.approx(RADIUS)
    print(f'over topics, {latest():.2f} s of constant force: {worst:.1e} m from (1.9.13); '
          f'{resent} command(s) sent again')
    assert latest() == pytest.approx(0.02 * periods) and worst < 1e-9


def integrals(probe, diagnostics, since=0, after=0.0):
    """(sim_time, the integrals, the energy) of a /diagnostics status of the shipped ball
    received as message ``since`` or later, at a simulation time past ``after``."""
    def status():
        found = diagnostics_of(diagnostics[since:], f'{SHIPPED}/ball_sim')
        return found if found and float(found['sim_time']) > after else None
    found = probe.wait_for(status, 30.0, f'diagnostics after t = {after}')
    return float(found['sim_time']), np.array([float(found[n]) for n in INTEGRALS]), \
        float(found['energy'])


def test_the_chaplygin_ball_keeps_its_integrals_on_diagnostics(sims, probe):
    """The shipped inhomogeneous ball, free: c (1.9.6), K and the energy on /diagnostics
    (12 significant digits) do not change over 5 s; a new plate_rate keeps K
    (the plate's impulse acts at the contact point) and c, and K stays kept on the
    turning plate while the inertial energy changes."""
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    # from the config's state now, whatever ran before: how far the ball rolls before the
    # plate turns (and so how fast it then spins) must not depend on the machine's load
    probe.call(Empty, f'{SHIPPED}/ball_sim/reset', Empty.Request())
    t0, first, energy = integrals(probe, diagnostics, since=len(diagnostics))
    assert first[-1] == pytest.approx(energy, rel=1e-8)  # fixed plane: E_plate = T (9 digits)
    t1, later, _ = integrals(probe, diagnostics, after=t0 + 5.0)
    print(f'over topics, {t1 - t0:.1f} s: integrals within '
          f'{np.max(np.abs(later - first) / np.abs(first)):.1e} relative')
    assert np.allclose(later, first, rtol=1e-10, atol=0)
    assert probe.set_parameters(f'{SHIPPED}/ball_sim', plate_rate=0.2)[0].successful
    _, turning, _ = integrals(probe, diagnostics, since=len(diagnostics))
    # K and c kept through the change; then from the config's state on the turning plate
    # (the ball spins up as it rolls there, and the integrator's error with it: judged
    # from a reset, not from wherever the load let the ball roll to before the change)
    probe.call(Empty, f'{SHIPPED}/ball_sim/reset', Empty.Request())
    integrals(probe, diagnostics, since=len(diagnostics))  # may still be from before it
    t2, restarted, energy2 = integrals(probe, diagnostics, since=len(diagnostics))
    _, turned, energy3 = integrals(probe, diagnostics, after=t2 + 5.0)
    print(f'a new plate rate: K and c within {np.max(np.abs(turning[:4] / first[:4] - 1)):.1e}, '
          f'then {np.max(np.abs(turned / restarted - 1)):.1e} relative')
    assert np.allclose(turning[:4], first[:4], rtol=1e-9, atol=0)
    assert np.allclose(turned, restarted, rtol=1e-9, atol=0)
    assert abs(energy3 - energy2) > 1e-6 * energy2
