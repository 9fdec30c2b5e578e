"""stabiliser over real topics: with the simulators, and driven stamp by stamp by a probe.

The stabiliser is event-driven (README): it answers every joint_states (satellite:
every odom + joint_states pair) with a new stamp exactly once, computed with the stamp
as "now". The probe therefore plays a lockstep simulator for most tests: it publishes a
measurement at a stamp of its choosing and waits for the one answer, so those tests do
not depend on wall time at all. The stabilisers the probe drives are started once for
the module and reused; each test sets the parameters it needs.
"""

import math
import re
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray
from std_srvs.srv import Empty

from nh_sim.control.closed_loop import feedback
from nh_sim.control.energy_shaping import GainError
from nh_sim.models import CartPendulum, SatelliteRotor, UnicycleRotor
from nh_sim.nodes.stabiliser_node import SPECS, make_law
from nh_sim.simulation import Simulation
from rcl_interfaces.srv import GetParameters, SetParametersAtomically
from rclpy.parameter import Parameter
from rosutil import (REPO, NodeProcess, diagnostics_of, run_to_exit, shipped_parameters,
                     stamp_seconds, started, stop_all)

DEFAULTS = {spec.name: spec.default for spec in SPECS}
CART = CartPendulum()
PERIOD_NS = 10_000_000  # the probe's publish period: 100 Hz of stamp time
CART_NS, SATELLITE_NS = '/test_stabiliser_cart', '/test_stabiliser_satellite'
UNHEARD_NS = '/test_stabiliser_unheard'  # nobody subscribes its effort_cmd at first
# Simulated spans over topics, each the shortest that shows the result, found with the
# loops without ROS (nh_sim.control.closed_loop.run_closed_loop, the same laws and periods):
CART_SPAN = 5.0  # s: |phi| < 3e-3 rad under the full law; without it past 1 rad at 0.3 s
SATELLITE_SPAN = 12.0  # s: damped law worst 1.9 deg (1.93 over 30 s); off 89.9 deg by 10 s
UNICYCLE_SPAN = 6.0  # s: tilt < 0.1 rad, the rotor rate settled to 4e-5 rad/s by 5 s;
#                      without the law past 1 rad at 0.64 s (its largest, 1.2 rad, by then)


def time_of(ns: int) -> Time:
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def expected_effort(state, **values):
    """The effort the node must send for ``state``: the law of the parameters, sampled."""
    values = DEFAULTS | {'system': 'cart_pendulum'} | values
    return feedback(make_law(CART, values), np.array(state, dtype=float),
                    values['max_effort'])[0]


@pytest.fixture(scope='module')
def probe(module_probe):
    """One probe for the module: the driven stabilisers outlive single tests."""
    return module_probe


@pytest.fixture(scope='module')
def driven(probe):
    """A cart-pendulum and a satellite stabiliser the probe drives (use_sim_time with no
    /clock anywhere: an event-driven node needs none), and one nobody hears at first."""
    processes = {CART_NS: started('stabiliser', CART_NS, use_sim_time=True),
                 SATELLITE_NS: started('stabiliser', SATELLITE_NS, system='satellite',
                                       law='kinetic', use_sim_time=True),
                 UNHEARD_NS: started('stabiliser', UNHEARD_NS)}
    drivers = {CART_NS: Driver(probe, CART_NS, ('joint_states',)),
               SATELLITE_NS: Driver(probe, SATELLITE_NS, ('odom', 'joint_states'))}
    yield drivers, processes
    codes = dict(zip(processes, stop_all(processes.values())))
    assert all(code == 0 for code in codes.values()), \
        {ns: p.output()[-3000:] for ns, p in processes.items()}


class Driver:
    """Plays the simulator of one stabiliser: measurements at chosen stamps, one by one."""

    def __init__(self, probe, namespace, topics) -> None:
        self.probe, self.namespace = probe, namespace
        self.efforts = probe.listen(Float64MultiArray, f'{namespace}/effort_cmd')
        self.diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
        self.pubs = {topic: probe.publisher(JointState if topic == 'joint_states' else Odometry,
                                            f'{namespace}/{topic}', timeout=30.0)
                     for topic in topics}
        self.stamp = 0  # ns; every test goes on from the last stamp

    def publish(self, messages: dict, stamp: int) -> None:
        for topic, msg in messages.items():
            msg.header.stamp = time_of(stamp)
            self.pubs[topic].publish(msg)

    def answer(self, messages: dict, stamp: int | None = None) -> float:
        """Publish ``messages`` at ``stamp`` (default: one period after the last) and wait
        for the one answer, republishing the same stamp every 0.5 s as a waiting lockstep
        simulator does (so an answer sent before the probe was matched is sent again)."""
        self.stamp = self.stamp + PERIOD_NS if stamp is None else stamp
        count = len(self.efforts)
        for _ in range(40):
            self.publish(messages, self.stamp)
            try:
                self.probe.wait_for(lambda: len(self.efforts) > count, 0.5, 'an answer')
                break
            except AssertionError:
                continue
        else:
            raise AssertionError(f'no answer from {self.namespace} at {self.stamp} ns')
        assert len(self.efforts) == count + 1, 'one answer per stamp'
        return self.efforts[-1].data[0]

    def status(self) -> dict:
        """The diagnostics of this stabiliser, fresh: published after its answer to the
        last stamp (its ``last_stamp``; a report received after the answer may have been
        published before it: topics are not ordered with each other)."""
        count = len(self.diagnostics)
        name = f'{self.namespace}/stabiliser: '  # exactly this node ('' is the root namespace)
        answered = f'{self.stamp * 1e-9:.9f}'

        def fresh():
            newest = diagnostics_of(
                [DiagnosticArray(status=[s for s in array.status if s.name.startswith(name)])
                 for array in self.diagnostics[count:]], name)
            return newest if newest and (self.stamp == 0 or newest['last_stamp'] == answered) \
                else None
        return self.probe.wait_for(fresh, 10.0, f'diagnostics of {self.namespace}/stabiliser '
                                                f'after its answer to {answered} s')

    def set(self, **values):
        """Set parameters (one by one, in order); the first refusal, else the last result."""
        results = self.probe.set_parameters(f'{self.namespace}/stabiliser', **values)
        return next((r for r in results if not r.successful), results[-1])


@pytest.fixture
def cart(driven):
    """The driven cart-pendulum stabiliser with the default law, gains and rate (no hold)."""
    driver = driven[0][CART_NS]
    assert driver.set(**{name: DEFAULTS[name] for name in (
        'control_rate', 'max_effort', 'kappa', 'kappa_margin', 'rho', 'epsilon', 'damping',
        'law')}).successful
    return driver


def joints(s=0.0, phi=0.3, s_dot=0.0, phi_dot=0.0, **fields):
    msg = dict(name=['cart', 'pendulum'], position=[s, phi], velocity=[s_dot, phi_dot]) | fields
    return {'joint_states': JointState(**msg)}


def test_every_new_stamp_is_answered_once_and_a_repeated_one_never(cart):
    assert cart.answer(joints(phi=0.3)) == pytest.approx(expected_effort([0, 0.3, 0, 0]))
    first = cart.stamp
    count = len(cart.efforts)
    cart.publish(joints(phi=-0.3), first)  # a repeated stamp (a paused simulator)
    cart.publish(joints(phi=-0.3), first)
    second = cart.answer(joints(phi=0.2))
    third = cart.answer(joints(phi=0.1))
    assert [e.data[0] for e in cart.efforts[count:]] == [second, third]
    assert second == pytest.approx(expected_effort([0, 0.2, 0, 0]))
    assert third == pytest.approx(expected_effort([0, 0.1, 0, 0]))
    status = cart.status()
    assert status['acting'] == 'True' and status['law'] == 'full'
    assert float(status['last_stamp']) == pytest.approx(cart.stamp * 1e-9)
    assert float(status['last_effort']) == pytest.approx(third)


def lockstep_run(driver, model, x0, measure, duration: float, period_ns: int = PERIOD_NS):
    """The probe as a lockstep simulator of ``model``: publish the measurement
    ``measure(state)``, wait for the answer, step one period under it; (states, efforts).
    From stamp 0, so a second run is a restarted simulator."""
    sim = Simulation(model, 'dynamic', 1e-3, x0)
    states, efforts = [], []
    for k in range(round(duration / (period_ns * 1e-9))):
        states.append(sim.state.copy())
        efforts.append(driver.answer(measure(sim.state), stamp=k * period_ns))
        sim.command = np.array([efforts[-1]])
        for _ in range(period_ns // 1_000_000):
            sim.step()
    return np.array(states), efforts


def test_in_lockstep_the_answers_advance_time_and_catch_the_pendulum(cart):
    """From phi0 = 0.5 with no wall clock anywhere; two runs are bitwise identical."""
    def run(duration):
        return lockstep_run(cart, CART, [0.0, 0.5, 0.0, 0.0], lambda x: joints(*x), duration)
    states, efforts = run(CART_SPAN)
    law = make_law(CART, DEFAULTS | {'system': 'cart_pendulum'})
    worst, (s, phi) = np.max(np.abs(states[:, 1])), states[-1, :2]
    print(f'lockstep from phi0 = 0.5: max |phi| {worst:.4f} rad, at {CART_SPAN} s |phi| '
          f'{abs(phi):.2e} rad, |s| {abs(s):.2e} m')
    assert worst < law.max_angle and abs(phi) < 0.01 and abs(s) < 0.02, (worst, s, phi)
    assert run(2.0)[1] == efforts[:200]


def test_an_answer_nobody_heard_is_sent_again_when_the_stamp_comes_again(driven, probe):
    """A lockstep simulator may hear the stabiliser only after its first answer; it
    republishes the measurement, and that stamp must then be answered (once)."""
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    joint_pub = probe.publisher(JointState, f'{UNHEARD_NS}/joint_states', timeout=30.0)
    status = probe.wait_for(lambda: diagnostics_of(diagnostics, UNHEARD_NS), 5.0, 'diagnostics')
    assert status['acting'] == 'False' and status['reason'] == 'no joint_states yet'
    assert status['answered_stamps'] == '0'
    stamp, measurement = 5 * PERIOD_NS, joints(phi=0.3)['joint_states']
    measurement.header.stamp = time_of(stamp)
    joint_pub.publish(measurement)
    probe.wait_for(lambda: (diagnostics_of(diagnostics, UNHEARD_NS) or {}).get('last_stamp')
                   == f'{stamp * 1e-9:.9f}', 10.0, 'the unheard answer')
    efforts = probe.listen(Float64MultiArray, f'{UNHEARD_NS}/effort_cmd')
    for _ in range(20):  # as a waiting lockstep simulator: republish until answered
        joint_pub.publish(measurement)
        probe.spin_for(0.5)
        if efforts:
            break
    assert [e.data[0] for e in efforts] == [pytest.approx(expected_effort([0, 0.3, 0, 0]))]
    joint_pub.publish(measurement)  # heard now: a repeat is not answered
    measurement.header.stamp = time_of(stamp + PERIOD_NS)
    measurement.position = [0.0, 0.2]
    joint_pub.publish(measurement)
    probe.wait_for(lambda: len(efforts) >= 2, 10.0, 'the answer to the next stamp')
    assert [e.data[0] for e in efforts[:2]] == pytest.approx(
        [expected_effort([0, 0.3, 0, 0]), expected_effort([0, 0.2, 0, 0])])


def recomputed(cart, count: int) -> list[bool]:
    """Feed ``count`` stamps with a state that changes at each; True where the answer is
    a new evaluation of the law (not the held effort)."""
    flags = []
    for k in range(count):
        state = [0.0, 0.3 - 0.01 * k, 0.0, 0.0]
        flags.append(cart.answer(joints(phi=state[1])) == pytest.approx(expected_effort(state)))
    return flags


@pytest.mark.parametrize('rate', [20.0, 30.0, 100.0, 7.0])
def test_control_rate_is_a_zero_order_hold_in_stamp_time_changeable_at_run_time(cart, rate):
    assert cart.set(control_rate=rate).successful
    flags = recomputed(cart, 16)
    # the rule, independently: evaluate at stamp t iff t >= last evaluation + 1/rate - 1 ns
    expected, last = [], None
    for k in range(16):
        t = k * PERIOD_NS * 1e-9
        expected.append(last is None or t >= last + 1.0 / rate - 1e-9)
        last = t if expected[-1] else last
    assert flags == expected
    assert cart.status()['control_rate'] == f'{rate:g}'


def test_the_hold_ends_at_one_period_less_one_nanosecond(cart):
    """Stamps are rounded to integer nanoseconds: 1 ns short of a period still counts."""
    flags, start = [], cart.stamp + PERIOD_NS
    for k, stamp in enumerate((start, start + PERIOD_NS - 1, start + 2 * PERIOD_NS - 3,
                               start + 2 * PERIOD_NS)):
        state = [0.0, 0.3 - 0.01 * k, 0.0, 0.0]
        answer = cart.answer(joints(phi=state[1]), stamp=stamp)
        flags.append(answer == pytest.approx(expected_effort(state)))
    assert flags == [True, True, False, True]


def test_a_stamp_going_back_is_a_new_run_and_drops_the_hold(cart):
    assert cart.set(control_rate=2.0).successful  # hold 0.5 s
    assert cart.answer(joints(phi=0.3)) == pytest.approx(expected_effort([0, 0.3, 0, 0]))
    held = cart.answer(joints(phi=0.2))
    assert held == pytest.approx(expected_effort([0, 0.3, 0, 0]))
    restarted = cart.answer(joints(phi=0.2), stamp=0)  # a restarted simulator
    assert restarted == pytest.approx(expected_effort([0, 0.2, 0, 0]))
    assert cart.answer(joints(phi=0.1)) == restarted  # the new run's hold
    cart.stamp = 10 * 10**9  # later tests go on from here


def test_kappa_as_a_margin_over_its_bound_follows_the_plant(cart):
    """Issue 32: kappa_margin 2 is κ = 2 M/m on every plant: 20 for the default cart
    (M/m = 10), 40 once the cart is 2 kg, where the explicit κ = 20 is refused."""
    try:
        assert cart.set(kappa_margin=2.0).successful
        answer = cart.answer(joints(phi=0.2))
        assert cart.status()['gains_in_force'] == 'kappa=20'
        assert answer == pytest.approx(expected_effort([0, 0.2, 0, 0], kappa=20.0))
        assert cart.set(cart_mass=2.0).successful
        answer = cart.answer(joints(phi=0.2))
        assert cart.status()['gains_in_force'] == 'kappa=40'
        law = make_law(CartPendulum(cart_mass=2.0), DEFAULTS | {'kappa': 40.0})
        assert answer == pytest.approx(feedback(law, np.array([0, 0.2, 0, 0]), 50.0)[0])
        refused = cart.set(kappa_margin=0.0)
        assert not refused.successful and 'must exceed' in refused.reason, refused
        assert 'must be 0 (off) or > 1' in cart.set(kappa_margin=1.0).reason
        # an explicit kappa while the margin is on would do nothing: refused, naming the fix
        refused = cart.set(kappa=50.0)
        assert not refused.successful and refused.reason == (
            'kappa is not used while kappa_margin is 2 (it makes kappa 2 times its bound, '
            'following the plant): give kappa with kappa_margin 0 (-p kappa_margin:=0.0)')
        both = SetParametersAtomically.Request(parameters=[  # both at once: taken
            Parameter('kappa', value=50.0).to_parameter_msg(),
            Parameter('kappa_margin', value=0.0).to_parameter_msg()])
        assert cart.probe.call(SetParametersAtomically,
                               f'{cart.namespace}/stabiliser/set_parameters_atomically',
                               both).result.successful
        assert cart.status()['gains_in_force'] == 'kappa=50'
    finally:
        assert cart.set(cart_mass=1.0, kappa_margin=0.0).successful


@pytest.mark.parametrize('gap, late, level, said', [
    (21, 12, DiagnosticStatus.ERROR,
     r'falling behind: 0\.21? s late, the law cannot hold \(delay margin 0\.1 s\)'),
    (8, 1, DiagnosticStatus.WARN, r'falling behind: answers up to 0\.0[78] s late, over half '
     r'the delay margin 0\.1 s: the law may not hold'),
], ids=['past the margin: an error', 'past half of it: a warning'])
def test_answers_late_past_the_delay_margin_or_half_of_it_are_said_at_once(cart, gap, late,
                                                                           level, said):
    """Issue 32: a stabiliser falling behind says so before the pendulum is lost. The full
    law's delay margin is 0.1 s at 100 Hz (test/test_delay_margin.py: lost two periods past
    it). Twelve measurements 0.21 s apart (answers 0.2 s late) are past it: an ERROR naming
    the lateness and the margin, published with the answer that crossed it. One answer
    0.07 s late, past half of it (a varying delay loses a loop before a constant one of the
    margin does), is a WARN, before the mean of the last ten comes near the margin. In time
    again, each clears. (0.2 or 0.21 s, 0.07 or 0.08: an earlier test's stamps 3 ns apart
    may have set the smallest gap.) It starts in time: the node is the module's, and an
    earlier test's stamps may have left a late answer in the last ten (a 10 s jump ahead:
    mean 1.0 s, an ERROR before this test's first late answer; seed 488797761)."""
    for _ in range(12):  # the period, and the last ten in time
        cart.answer(joints(phi=0.01))
    status = cart.status()
    assert status['delay_margin'] == '0.1' and status['_level'] == DiagnosticStatus.OK, status
    for _ in range(late):
        cart.answer(joints(phi=0.01), stamp=cart.stamp + gap * PERIOD_NS)
    status = cart.status()
    assert status['_level'] == level and re.search(said, status['_message']), status
    for _ in range(12):
        cart.answer(joints(phi=0.01))
    status = cart.status()
    assert status['_level'] != DiagnosticStatus.ERROR and 'falling' not in status['_message']


@pytest.mark.parametrize('bad, why', [
    (joints(phi=math.nan), 'must be finite'),
    (joints(s_dot=math.inf), 'must be finite'),
    (joints(phi_dot=1e300), 'non-finite effort'),  # the law overflows
    (joints(phi=1.0), 'outside the domain'),
    (joints(name=['cart']), 'one position and one velocity per name'),
    (joints(name=['cart', 'wheel']), "lacks the joint(s) ['pendulum']"),
    (joints(velocity=[]), 'one position and one velocity per name'),
    (joints(position=[0.0, 0.1, 0.2]), 'one position and one velocity per name'),
])
def test_hostile_joint_states_get_a_zero_answer_and_the_node_goes_on(cart, driven, bad, why):
    assert cart.answer(joints(phi=0.3)) != 0.0
    assert cart.answer(bad) == 0.0
    status = cart.status()
    assert status['acting'] == 'False' and why in status['reason'], status
    assert status['callback_exceptions'] == '0'
    assert cart.answer(joints(phi=0.3)) != 0.0  # acts again at once
    assert driven[1][CART_NS].running()


def satellite(q=(1.0, 0.0, 0.0, 0.0), w=(0.01, 1.0, 0.01), rotor=(0.0, 0.0)):
    odom = Odometry()
    o, r = odom.pose.pose.orientation, odom.twist.twist.angular
    o.w, o.x, o.y, o.z = q
    r.x, r.y, r.z = w
    return {'odom': odom,
            'joint_states': JointState(name=['rotor'], position=[rotor[0]],
                                       velocity=[rotor[1]])}


def test_satellite_answers_each_odom_joint_states_pair_and_refuses_odd_ones(driven):
    sat = driven[0][SATELLITE_NS]
    model = SatelliteRotor()
    law = make_law(model, DEFAULTS | {'system': 'satellite', 'law': 'kinetic'})
    x = np.array([1.0, 0, 0, 0, 0.3, 1.0, 0.01, 0, 0])
    assert sat.answer(satellite(w=(0.3, 1.0, 0.01))) == pytest.approx(law(x))
    for bad, why in ((satellite(q=(1.0, 1.0, 0.0, 0.0)), 'unit norm'),
                     (satellite(q=(0.0, 0.0, 0.0, 0.0)), 'unit norm'),
                     (satellite(q=(math.nan, 0.0, 0.0, 0.0)), 'finite'),
                     (satellite(w=(0.0, math.inf, 0.0)), 'finite'),
                     (satellite(rotor=(0.0, math.nan)), 'finite'),
                     (satellite() | {'joint_states': JointState(name=['rotor'])},
                      'one position and one velocity')):
        assert sat.answer(bad) == 0.0
        status = sat.status()
        assert status['acting'] == 'False' and why in status['reason'], (why, status)
    # odom alone at newer stamps: paired with a joint_states older than
    # measurement_timeout (0.5 s) it is answered with zero
    pair = satellite(w=(0.3, 1.0, 0.01))
    sat.answer(pair)
    count = len(sat.efforts)
    for k in range(1, 51):
        sat.publish({'odom': pair['odom']}, sat.stamp + k * PERIOD_NS)
    sat.stamp += 50 * PERIOD_NS
    assert sat.answer({'odom': pair['odom']}) == 0.0  # 0.51 s
    assert len(sat.efforts) == count + 1  # nothing for stamps within the timeout
    assert 'older than odom' in sat.status()['reason']
    sat.answer(pair)  # zero if its odom comes first (its joint_states partner is stale)
    assert sat.answer(pair) == pytest.approx(law(x))
    assert sat.status()['callback_exceptions'] == '0'


def test_gains_and_laws_refused_at_run_time_keep_the_old_values(cart):
    for values, name in ((dict(kappa=5.0), 'kappa'), (dict(rho=0.1), 'rho'),
                         (dict(epsilon=0.5), 'epsilon'), (dict(damping=0.0), 'damping'),
                         (dict(law='sliding'), 'law'), (dict(pendulum_mass=-1.0), 'pendulum')):
        result = cart.set(**values)
        assert not result.successful and name in result.reason, (values, result.reason)
    state = [0.1, 0.3, 0.2, -0.1]
    s, phi, s_dot, phi_dot = state
    assert cart.answer(joints(s, phi, s_dot, phi_dot)) == pytest.approx(expected_effort(state))
    # a law switch is validated like the gains: kinetic does not use rho, full does
    assert cart.set(law='kinetic', rho=0.5).successful
    result = cart.set(law='full')
    assert not result.successful and 'rho' in result.reason
    assert cart.answer(joints(s, phi, s_dot, phi_dot)) == pytest.approx(
        expected_effort(state, law='kinetic', rho=0.5))
    assert cart.set(rho=-0.1).successful and cart.set(law='full').successful
    assert cart.set(law='off').successful
    assert cart.answer(joints(s, phi, s_dot, phi_dot)) == 0.0
    assert cart.status()['reason'] == 'law off'
    assert cart.set(law='full').successful
    assert cart.answer(joints(s, phi, s_dot, phi_dot)) == pytest.approx(expected_effort(state))


def test_make_law_names_the_parameter_that_does_not_stabilise():
    for system, values, name in (('cart_pendulum', dict(law='full', epsilon=1.0), 'epsilon'),
                                 ('cart_pendulum', dict(law='kinetic', kappa=1.0), 'kappa'),
                                 ('satellite', dict(law='kinetic', rotor_gain=0.5), 'rotor_gain'),
                                 ('satellite', dict(law='full', damping=0.0), 'damping'),
                                 ('unicycle_rotor', dict(law='kinetic', tilt_gain=2.0),
                                  'tilt_gain'),
                                 ('unicycle_rotor', dict(law='full', rotor_rate_gain=-0.025),
                                  'rotor_rate_gain')):
        model = {'cart_pendulum': CART, 'satellite': SatelliteRotor(),
                 'unicycle_rotor': UnicycleRotor()}[system]
        with pytest.raises(GainError) as refused:
            make_law(model, DEFAULTS | {'system': system} | values)
        assert refused.value.name == name
    assert make_law(CART, DEFAULTS | {'law': 'lqr', 'damping': 0.0, 'rho': 1.0}) is not None


def test_gains_refused_at_start_up_end_the_node_with_one_line():
    cases = [(['-p', 'rho:=0.1'], 'rho'), (['-p', 'epsilon:=0.2'], 'epsilon'),
             (['-p', 'damping:=0.0'], 'damping'), (['-p', 'kappa:=5.0'], 'kappa'),
             (['-p', 'system:=satellite', '-p', 'rotor_gain:=0.2'], 'rotor_gain'),
             (['-p', 'system:=satellite', '-p', 'law:=full', '-p', 'damping:=0.0'],
              'damping')]
    with ThreadPoolExecutor(len(cases)) as pool:
        results = list(pool.map(lambda case: run_to_exit('stabiliser', *case[0]), cases))
    for (arguments, name), (code, output) in zip(cases, results):
        lines = output.strip().splitlines()
        assert code == 2 and len(lines) == 1, (arguments, output)
        assert lines[0].startswith(f"stabiliser: invalid parameter '{name}': "), output


def test_the_shipped_config_starts_a_stabiliser_that_answers(probe):
    """As a user starts it: ``stabiliser --ros-args --params-file config/stabiliser.yaml``
    (root namespace: the file names the node ``stabiliser``)."""
    process = NodeProcess('stabiliser', '--params-file', 'config/stabiliser.yaml')
    try:
        shipped = Driver(probe, '', ('joint_states',))
        effort = shipped.answer(joints(phi=0.2))
        values = probe.call(GetParameters, '/stabiliser/get_parameters',
                            GetParameters.Request(names=['use_sim_time', 'law'])).values
        assert [values[0].bool_value, values[1].string_value] == [True, 'full']  # loaded
        assert effort == pytest.approx(expected_effort([0, 0.2, 0, 0]))
    finally:
        assert process.stop() == 0, process.output()


def test_the_shipped_unicycle_config_answers_wheel_and_rotor_torques(probe):
    """``stabiliser --ros-args --params-file config/stabiliser_unicycle.yaml``: one
    joint_states (wheel, rotor, tilt) gets [u_psi, u_chi] of the full law."""
    process = NodeProcess('stabiliser', '--params-file', 'config/stabiliser_unicycle.yaml')
    try:
        shipped = Driver(probe, '', ('joint_states',))
        state = dict(name=['tilt', 'wheel', 'rotor'], position=[0.1, 3.0, 0.5],
                     velocity=[-0.2, 1.0, 4.0])
        shipped.answer({'joint_states': JointState(**state)})
        law = make_law(UnicycleRotor(), DEFAULTS | {'system': 'unicycle_rotor'})
        x = np.array([0.1, 0.5, 3.0, 0, 0, 0, -0.2, 4.0, 1.0, 0])
        assert list(shipped.efforts[-1].data) == pytest.approx(list(law(x)))
        assert shipped.answer({'joint_states': JointState(name=['wheel'])}) == 0.0
        assert list(shipped.efforts[-1].data) == [0.0, 0.0]
        assert 'one position and one velocity' in shipped.status()['reason']
    finally:
        assert process.stop() == 0, process.output()



def wait_first(probe, msg_type, topic: str, timeout: float) -> None:
    """Wait for a message on ``topic``, then stop listening (a busy probe lags)."""
    box = []
    subscription = probe.node.create_subscription(msg_type, topic, box.append, 10)
    try:
        probe.wait_for(lambda: box, timeout, f'a message on {topic}')
    finally:
        probe.node.destroy_subscription(subscription)


def shipped(file: str) -> list[str]:
    """The ``--params-file`` arguments of config/<file>.yaml."""
    return ['--params-file', str(REPO / 'config' / f'{file}.yaml')]


def start_pair(namespace, law, sim_parameters, stabiliser_parameters, sim='cart_pendulum_sim'):
    return [started('stabiliser', namespace, law=law, use_sim_time=True,
                    **stabiliser_parameters),
            started(sim, namespace, **sim_parameters)]


def test_cart_pendulum_caught_by_the_full_law_and_falls_without(processes, probe):
    """The simulators run in lock-step, as the shipped config does (a free-running
    100 Hz loop on a machine loaded by other work sees measurement delays of tens of
    milliseconds, and the sampled loop then loses the pendulum: seen at load 5-7 on
    2 cores). The loop is closed at 2 % of real time; once the stabiliser acts and the
    probe hears the simulators they are reset to phi0 = 0.5 and set to 5x real time, and
    the motion is judged from the reset on (at real_time_factor 0 the four processes and
    the probe's backlog took the CPU: in one busy run every later test of the module went
    unanswered)."""
    full, off = '/test_cart_full', '/test_cart_off'
    measured = {ns: probe.record(JointState, f'{ns}/joint_states') for ns in (full, off)}
    efforts = probe.listen(Float64MultiArray, f'{full}/effort_cmd')
    start = dict(initial_state=[0.0, 0.5, 0.0, 0.0], publish_rate=100.0,
                 real_time_factor=0.02, lockstep=True)
    processes.append(started('stabiliser', full, law='full', use_sim_time=True))
    processes.append(started('stabiliser', off, law='off'))
    for ns in (full, off):
        probe.wait_for(lambda: probe.node.count_subscribers(f'{ns}/joint_states') > 0, 30.0,
                       f'the stabiliser of {ns}')
    processes.append(started('cart_pendulum_sim', full, publish_clock=True, **start))
    processes.append(started('cart_pendulum_sim', off, **start))
    probe.wait_for(lambda: measured[off] and any(e.data[0] != 0.0 for e in efforts), 30.0,
                   'the law acting')
    since = {}
    for ns in (full, off):
        since[ns] = len(measured[ns])
        probe.call(Empty, f'{ns}/cart_pendulum_sim/reset', Empty.Request())
        assert probe.set_parameters(f'{ns}/cart_pendulum_sim',
                                    real_time_factor=5.0)[0].successful
    runs = {}
    for ns in (full, off):
        probe.wait_for(lambda: any(list(j.position) == [0.0, 0.5]
                                   for j in measured[ns][since[ns]:]), 10.0, f'{ns} reset')
        first = next(i for i in range(since[ns], len(measured[ns]))
                     if list(measured[ns][i].position) == [0.0, 0.5])
        t0 = stamp_seconds(measured[ns][first])
        probe.wait_for(lambda: stamp_seconds(measured[ns][-1]) >= t0 + CART_SPAN, 30.0,
                       f'{CART_SPAN} s of simulation of {ns}', progress=lambda: len(measured[ns]))
        runs[ns] = [j for j in measured[ns][first:] if stamp_seconds(j) <= t0 + CART_SPAN]
    worst = max(abs(j.position[1]) for j in runs[full])
    s, phi = runs[full][-1].position
    print(f'cart-pendulum from phi0 = 0.5: max |phi| {worst:.4f} rad, at {CART_SPAN} s '
          f'|phi| {abs(phi):.2e} rad, |s| {abs(s):.2e} m')
    law = make_law(CART, DEFAULTS | {'system': 'cart_pendulum'})
    assert worst < law.max_angle  # never left the law's domain
    assert abs(phi) < 0.01 and abs(s) < 0.02, (s, phi)
    assert max(abs(j.position[1]) for j in runs[off]) > 1.0
    assert all(j.effort[0] == 0.0 for j in runs[off])


def test_satellite_middle_axis_spin_in_lockstep_held_by_the_rotor_law(driven):
    """The undamped rotor law is only Lyapunov stable: a delay of a few periods lets the
    spin drift (over a free-running simulator at 4 x real time with a load of 6 on 2
    cores: 4 to 12 deg). In lockstep there is no delay: SATELLITE_SPAN at 50 Hz, as the
    sampled loop without transport gives (1.54 deg over 30 s)."""
    sat = driven[0][SATELLITE_NS]
    model = SatelliteRotor()
    states, _ = lockstep_run(
        sat, model, [1.0, 0.0, 0.0, 0.0, 0.01, 1.0, 0.01, 0.0, 0.0],
        lambda x: satellite(q=x[:4], w=x[4:7], rotor=x[7:9]), SATELLITE_SPAN,
        period_ns=20_000_000)
    worst = max(axis_deviation(model, x) for x in states)
    print(f'satellite in lockstep, rotor law: worst deviation {worst:.2f} deg')
    assert worst < 5.0


def axis_deviation(model, x):
    """Angle (deg) between the body angular momentum and the body's middle axis."""
    momentum = np.array(model.momenta(x)[:3])
    return math.degrees(math.acos(min(1.0, abs(momentum[1]) / np.linalg.norm(momentum))))


def middle_axis_deviation(odom):
    """Angle (deg) between the body's axis 2 in the inertial frame and the inertial y axis."""
    q = odom.pose.pose.orientation
    axis = np.array([2 * (q.x * q.y - q.w * q.z), 1 - 2 * (q.x**2 + q.z**2),
                     2 * (q.y * q.z + q.w * q.x)])
    return math.degrees(math.acos(min(1.0, abs(axis[1]) / np.linalg.norm(axis))))


def test_satellite_middle_axis_spin_held_by_the_damped_rotor_law_and_lost_without(processes,
                                                                                   probe):
    """The simulators in lock-step at up to 4 x real time (free-running, a machine loaded
    by other work delayed the measurements enough to reach 7 degrees). The held pair is
    started as users start it: stabiliser with config/stabiliser_satellite.yaml beside
    satellite_sim with config/satellite_sim.yaml (lock-step and 4 x real time added).
    Once both stabilisers answer, the simulators are reset and SATELLITE_SPAN of simulation time
    from the reset message on are judged."""
    laws = {'/test_satellite_full': 'full', '/test_satellite_off': 'off'}
    initial = shipped_parameters('satellite_sim')['initial_state']
    odom = {ns: probe.record(Odometry, f'{ns}/odom') for ns in laws}
    full, off = laws
    processes.extend([
        NodeProcess('stabiliser', '-r', f'__ns:={full}', *shipped('stabiliser_satellite')),
        NodeProcess('satellite_sim', '-r', f'__ns:={full}', *shipped('satellite_sim'),
                    '-p', 'real_time_factor:=4.0', '-p', 'lockstep:=true')])
    processes.extend(start_pair(off, 'off', dict(real_time_factor=4.0, lockstep=True,
                                                 initial_state=initial),
                                dict(system='satellite'), sim='satellite_sim'))

    def is_initial(o):
        q, w = o.pose.pose.orientation, o.twist.twist.angular
        return [q.w, q.x, q.y, q.z, w.x, w.y, w.z] == initial[:7]
    runs = {}
    for ns in laws:
        wait_first(probe, Float64MultiArray, f'{ns}/effort_cmd', 30.0)
        since = len(odom[ns])
        probe.call(Empty, f'{ns}/satellite_sim/reset', Empty.Request())
        probe.wait_for(lambda: any(is_initial(o) for o in odom[ns][since:]), 10.0,
                       f'{ns} reset')
        runs[ns] = next(i for i in range(since, len(odom[ns])) if is_initial(odom[ns][i]))
    for ns, first in runs.items():
        t0 = stamp_seconds(odom[ns][first])
        probe.wait_for(lambda: stamp_seconds(odom[ns][-1]) >= t0 + SATELLITE_SPAN, 30.0,
                       f'{SATELLITE_SPAN} s of simulation of {ns}', progress=lambda: len(odom[ns]))
        runs[ns] = [o for o in odom[ns][first:] if stamp_seconds(o) <= t0 + SATELLITE_SPAN]
    worst = {ns: max(middle_axis_deviation(o) for o in run) for ns, run in runs.items()}
    print(f'satellite: worst deviation from the middle axis {worst}')
    assert worst['/test_satellite_full'] < 5.0 and worst['/test_satellite_off'] > 45.0, worst


def test_unicycle_kept_upright_in_lockstep_by_the_default_law_and_falls_without(processes,
                                                                                  probe):
    """From tilt 0.1 rad at half the critical wheel rate, unicycle_rotor_sim in lockstep
    as fast as possible (deterministic): the default law (full) keeps |θ| < 0.2 rad for
    UNICYCLE_SPAN of simulation with the rotor rate bounded, and answers two efforts
    [u_psi, u_chi]; with law off (zeros answered) it falls: past 1 rad within UNICYCLE_SPAN
    (the free disk's reduced orbits are periodic (Vierkandt): from here it swings out to
    1.2 rad and back, short of the ground at pi/2 - 0.02 where the simulator would stop)."""
    model = UnicycleRotor()
    x0 = [0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5 * model.critical_wheel_rate, 0.0]
    laws = {'/test_unicycle_full': 'full', '/test_unicycle_off': 'off'}
    measured = {ns: probe.record(JointState, f'{ns}/joint_states') for ns in laws}
    efforts = probe.record(Float64MultiArray, '/test_unicycle_full/effort_cmd')
    for ns, law in laws.items():
        processes.append(started('stabiliser', ns, system='unicycle_rotor', law=law,
                                 use_sim_time=True))
    for ns in laws:
        probe.wait_for(lambda: probe.node.count_subscribers(f'{ns}/joint_states') > 1, 30.0,
                       f'the stabiliser of {ns}')
        processes.append(started('unicycle_rotor_sim', ns, lockstep=True, real_time_factor=0.0,
                                 publish_rate=100.0, initial_state=x0, paused=True))
    for ns in laws:  # the probe hears each from its first step on (it falls within 0.64 s)
        probe.wait_for(lambda: measured[ns], 30.0, f'the paused simulator of {ns}')
    for ns in laws:
        assert probe.set_parameters(f'{ns}/unicycle_rotor_sim', paused=False)[0].successful
    full, off = measured['/test_unicycle_full'], measured['/test_unicycle_off']
    probe.wait_for(lambda: full and stamp_seconds(full[-1]) >= UNICYCLE_SPAN, 30.0,
                   f'{UNICYCLE_SPAN} s of simulation under the full law',
                   progress=lambda: len(full))
    probe.wait_for(lambda: off and stamp_seconds(off[-1]) >= UNICYCLE_SPAN, 30.0,
                   f'{UNICYCLE_SPAN} s without law', progress=lambda: len(off))
    fallen = max(abs(j.position[2]) for j in off if stamp_seconds(j) <= UNICYCLE_SPAN)
    run = [j for j in full if stamp_seconds(j) <= UNICYCLE_SPAN]
    tilt = np.array([j.position[2] for j in run])
    rotor_rate = np.array([j.velocity[1] for j in run])
    print(f'unicycle over topics, law full: max |theta| {np.max(np.abs(tilt)):.4f} rad, '
          f'at {UNICYCLE_SPAN} s theta {tilt[-1]:.5f} rad, max |rotor rate| '
          f'{np.max(np.abs(rotor_rate)):.3f} rad/s (at {UNICYCLE_SPAN} s '
          f'{rotor_rate[-1]:.3f}); {len(run)} stamps')
    assert np.max(np.abs(tilt)) < 0.2 and np.max(np.abs(rotor_rate)) < 20.0
    assert abs(rotor_rate[-1] - rotor_rate[-100]) < 0.05  # settled: no spin-up
    assert all(len(e.data) == 2 for e in efforts) and any(e.data[1] != 0.0 for e in efforts)
    print(f'law off: max |theta| {fallen:.3f} rad within {UNICYCLE_SPAN} s')
    assert fallen > 1.0
