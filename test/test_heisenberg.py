"""The Heisenberg system (Bloch §1.8): heisenberg_sim and the planner's plant: heisenberg.

The dynamic equations against (1.8.3) written here, and (1.8.3) itself against
(1.8.2) (q'' = u1 X1 + u2 X2 + λ W with W = (−y, x, 1), λ eliminated by the
differentiated constraint (1.8.1) z' = y x' − x y'); the kinematic mode against the
closed form of (1.8.6)–(1.8.8) under a constant command; energy balance and the
constraint. Over topics (paused, ~/step): the published odometry equals the
in-process simulation. The effort planner steers the dynamic system to (0, 0, a) and
to general goals within 1 cm, ROS-free and over topics in lock-step.
"""

import math

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry
from std_msgs.msg import Float64MultiArray
from std_srvs.srv import Trigger

from nh_sim.control.tracking import drive_to_goal
from nh_sim.models import HeisenbergSystem
from nh_sim.simulation import Simulation
from rosutil import diagnostics_of, goal_msg, stamp_seconds, started, stop_all, wait_answer

MODEL = HeisenbergSystem()
GOALS = [(0.0, 0.0, 0.5), (0.0, 0.0, -0.3), (1.0, 0.5, 0.6), (-0.5, 0.8, -0.3)]
TOLERANCE = 0.01  # m: the issue's


def text_accelerations(x, y, u1, u2):
    """(x'', y'', z'') of (1.8.3)."""
    r = 1 + x**2 + y**2
    return ((1 + x**2) * u1 + x * y * u2) / r, ((1 + y**2) * u2 + x * y * u1) / r, \
        (y * u1 - x * u2) / r


def on_constraint(x, y, z, x_dot, y_dot):
    return [x, y, z, x_dot, y_dot, y * x_dot - x * y_dot]


def test_the_text_equations_follow_from_1_8_2():
    """(1.8.3) solves q'' = u1 X1 + u2 X2 + λ W with the constraint differentiated,
    z'' = y x'' − x y'' (the x' y' terms cancel), λ = z''."""
    rng = np.random.default_rng(1)
    for _ in range(100):
        x, y, u1, u2 = rng.uniform(-3, 3, 4)
        ax, ay, az = text_accelerations(x, y, u1, u2)
        lam = az
        assert ax == pytest.approx(u1 - lam * y, abs=1e-12)
        assert ay == pytest.approx(u2 + lam * x, abs=1e-12)
        assert az == pytest.approx(y * ax - x * ay, abs=1e-12)


def test_dynamic_equations_are_the_text_1_8_3():
    rng = np.random.default_rng(2)
    worst = 0.0
    for _ in range(1000):
        state = on_constraint(*rng.uniform(-5, 5, 5))
        u = rng.uniform(-5, 5, 2)
        rates = MODEL.rates(state, u)
        assert rates[:3] == pytest.approx(state[3:], abs=0)
        expected = text_accelerations(state[0], state[1], *u)
        worst = max(worst, max(abs(a - b) / max(1.0, abs(b)) for a, b in zip(rates[3:], expected)))
    print(f'dynamic Heisenberg against (1.8.3): worst relative difference {worst:.1e}')
    assert worst <= 1e-12


def test_kinematic_mode_is_the_closed_form_of_1_8_6_to_1_8_8():
    """Constant (u1, u2): x = x0 + u1 t, y = y0 + u2 t, z = z0 + (y0 u1 − x0 u2) t."""
    x0, u = [0.3, -0.4, 0.2, 0.0, 0.0, 0.0], (0.7, -0.5)
    sim = Simulation(MODEL, 'kinematic', 1e-3, x0)
    sim.command = np.array(u)
    sim.run(2.0)
    t = sim.time
    expected = [x0[0] + u[0] * t, x0[1] + u[1] * t, x0[2] + (x0[1] * u[0] - x0[0] * u[1]) * t,
                u[0], u[1], (x0[1] + u[1] * t) * u[0] - (x0[0] + u[0] * t) * u[1]]
    np.testing.assert_allclose(sim.state, expected, rtol=0, atol=1e-12)


def test_energy_balance_and_the_constraint_in_dynamic_mode():
    x0 = on_constraint(0.2, -0.1, 0.0, 0.5, 0.3)
    free = Simulation(MODEL, 'dynamic', 1e-3, x0)
    free.run(5.0)
    assert MODEL.energy(free.state) == pytest.approx(MODEL.energy(x0), rel=1e-10)
    assert MODEL.energy(x0) == pytest.approx(0.5 * (0.25 + 0.09 + x0[5]**2), rel=1e-15)
    pushed = Simulation(MODEL, 'dynamic', 1e-3, x0)
    pushed.command = np.array([0.4, -0.2])
    work = 0.0
    for _ in range(2000):
        before = pushed.state
        pushed.step()
        work += 0.4 * (pushed.state[0] - before[0]) - 0.2 * (pushed.state[1] - before[1])
        s = pushed.state
        assert s[5] == s[1] * s[3] - s[0] * s[4]  # z' set from (1.8.1)
    assert MODEL.energy(pushed.state) - MODEL.energy(x0) == pytest.approx(work, rel=1e-9)


def test_a_state_off_the_constraint_is_refused():
    assert 'z_dot = y x_dot - x y_dot' in MODEL.state_problem(np.array([1.0, 0, 0, 0, 1.0, 0]))
    assert MODEL.state_problem(np.array(on_constraint(1.0, 2.0, 3.0, 0.5, -0.5))) is None


# --- over topics -----------------------------------------------------------------------


@pytest.mark.parametrize('mode', ['dynamic', 'kinematic'])
def test_over_topics_paused_and_stepped_equal_the_simulation(probe, mode):
    ns = f'/test_heisenberg_{mode}'
    x0 = on_constraint(0.3, -0.2, 0.1, 0.4, 0.5)
    process = started('heisenberg_sim', ns, mode=mode, paused=True, cmd_vel_timeout=0.0,
                      initial_state=x0)
    odom = probe.record(Odometry, f'{ns}/odom')
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    try:
        probe.wait_for(lambda: odom or not process.running(), 30.0, 'odom')
        if mode == 'dynamic':
            command, topic = Float64MultiArray(data=[0.3, -0.6]), 'effort_cmd'
            values = [0.3, -0.6]
        else:
            command, topic = Twist(), 'cmd_vel'
            command.linear.x, command.linear.y = 0.7, -0.4
            values = [0.7, -0.4]
        probe.publisher(type(command), f'{ns}/{topic}').publish(command)
        probe.wait_for(lambda: (diagnostics_of(diagnostics, f'{ns}/') or {})
                       .get('accepted_commands') == '1', 10.0, 'the command accepted')
        for _ in range(25):
            answer = probe.call(Trigger, f'{ns}/heisenberg_sim/step', Trigger.Request())
            assert answer.success, answer.message
        probe.wait_for(lambda: stamp_seconds(odom[-1]) >= 0.5 - 1e-9, 10.0, 'the last step')
    finally:
        assert process.stop() == 0, process.output()[-2000:]
    reference = Simulation(MODEL, mode, 1e-3, x0)
    reference.command = np.array(values)
    by_stamp = {stamp_seconds(m): m for m in odom}
    checked = 0
    for stamp in sorted(by_stamp):
        reference.run(stamp - reference.time)
        msg = by_stamp[stamp]
        p, q, v = msg.pose.pose.position, msg.pose.pose.orientation, msg.twist.twist.linear
        assert (q.w, q.x, q.y, q.z) == (1.0, 0.0, 0.0, 0.0)
        assert msg.twist.twist.angular.z == 0.0
        np.testing.assert_allclose([p.x, p.y, p.z, v.x, v.y, v.z], reference.state,
                                   rtol=0, atol=1e-9)
        checked += 1
    assert checked >= 20 and sorted(by_stamp)[-1] == pytest.approx(0.5, abs=1e-9)


# --- the planner's plant: heisenberg -----------------------------------------------------

@pytest.mark.parametrize('goal', GOALS)
def test_the_effort_planner_steers_the_dynamic_system_to_the_goal(goal):
    tracking, times, states, efforts = drive_to_goal(MODEL, goal)
    final = states[-1]
    error = math.dist(final[:3], goal)
    print(f'heisenberg to {goal}: error {error:.2e} m, arrived at {times[-1]:.2f} s, peak '
          f'tracking error {tracking.peak_tracking_error[0]:.2e} m, integral |u|^2 dt '
          f'{tracking.effort_integral:.4g}, peak |u| {tracking.peak_effort:.4g}, corrections '
          f'{tracking.steering.corrections}')
    assert tracking.steering.state == 'arrived' and error <= TOLERANCE
    assert max(abs(v) for v in final[3:]) < 1e-9  # at rest
    assert list(efforts[-1]) == [0.0, 0.0]


def test_over_topics_in_lockstep_the_planner_steers_heisenberg_sim(probe):
    ns, goal = '/test_heisenberg_planner', (1.0, 0.5, 0.6)
    _, times, states, _ = drive_to_goal(MODEL, goal)  # lock-step is this sampled loop
    odom = probe.record(Odometry, f'{ns}/odom')
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    processes = [started('heisenberg_sim', ns, mode='dynamic', lockstep=True,
                         real_time_factor=0.0),
                 started('planner', ns, actuation='effort', plant='heisenberg')]
    try:
        pub = probe.publisher(PoseStamped, f'{ns}/goal_pose', timeout=20.0)
        probe.wait_for(lambda: odom and probe.node.count_publishers(f'{ns}/effort_cmd') > 0,
                       20.0, 'odometry and the planner')
        msg = goal_msg(goal[0], goal[1])
        msg.pose.position.z = goal[2]
        pub.publish(msg)
        status = wait_answer(probe, diagnostics, f'{ns}/planner', msg, ('arrived', 'failed'),
                             60.0, 'the planner to finish')
        # the last zero effort releases one more period: its odometry ends the run
        probe.wait_for(lambda: stamp_seconds(odom[-1]) >= times[-1] - 1e-9, 10.0, 'the end')
    finally:
        codes = stop_all(processes)
    assert codes == [0, 0], [p.output()[-2000:] for p in processes]
    assert status['state'] == 'arrived' and status['plant'] == 'heisenberg', status
    final = odom[-1].pose.pose.position
    assert math.dist((final.x, final.y, final.z), goal) <= TOLERANCE
    assert (final.x, final.y, final.z) == pytest.approx(states[-1][:3], abs=1e-6)
    assert stamp_seconds(odom[-1]) == pytest.approx(times[-1], abs=1e-9)
