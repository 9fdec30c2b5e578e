"""Controllers know their plant (issue 21): the physical parameters come from the simulator.

Over topics, no controller is given a plant flag: every plant parameter below is set on the
simulator only, at start-up or at run time, and the controller reads it from the simulator
node (GetParameters, /parameter_events; nh_sim/nodes/plant_parameters.py). The simulators
run in lock-step as fast as the loop closes, so every run is deterministic and takes
seconds. Then the fallback (no plant node: the own parameters, said so), and, without ROS,
the lateness measure and the gait's handlebar prediction for answers that act late.
"""

import math

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray

from nh_sim.control.gait import GaitSettings, GaitSteering
from nh_sim.models import RollerRacer, UnicycleRotor
from nh_sim.nodes import msgs
from nh_sim.nodes.lateness import WINDOW, Lateness
from nh_sim.simulation import Simulation
from rosutil import NodeProcess, diagnostics_of, goal_msg, stamp_seconds, started, wait_answer

FAST = dict(lockstep=True, real_time_factor=0.0)


def report(probe, diagnostics, name: str, condition=lambda r: True, timeout: float = 30.0,
           what: str = 'a report'):
    """The newest diagnostics of ``name`` once ``condition`` holds for it."""
    return probe.wait_for(lambda: (lambda r: r if r and condition(r) else None)(
        diagnostics_of(diagnostics, name)), timeout, f'{what} of {name}')


def test_gait_planner_with_no_flags_reads_the_drag_and_steers(module_probe, processes):
    """The issue's new user: roller_racer_sim dynamic with wheel_damping 0.1 beside a
    gait_planner with no flags (its own wheel_damping is 0: it would refuse every goal).
    The goal is taken and steered to; that the racer then arrives with the plant read from
    the simulator is test_gait_planner.py's shipped pair (config/gait_planner.yaml has no
    plant), and ROS-free test_gait.py."""
    ns = '/plant_gait'
    odom = module_probe.listen(Odometry, f'{ns}/odom')
    efforts = module_probe.listen(Float64MultiArray, f'{ns}/effort_cmd')
    diagnostics = module_probe.listen(DiagnosticArray, '/diagnostics')
    processes.append(started('gait_planner', ns))
    processes.append(started('roller_racer_sim', ns, mode='dynamic', wheel_damping=0.1,
                             **FAST))
    module_probe.wait_for(lambda: odom, 30.0, 'odometry')
    # the goal once the planner holds the simulator's plant (on a loaded machine its
    # parameter services can be found after its odometry: on its own drag-free plant the
    # planner refuses the goal)
    report(module_probe, diagnostics, f'{ns}/gait_planner',
           lambda r: r.get('plant_source') == f'from {ns}/roller_racer_sim', 60.0,
           'the simulator\'s plant')
    module_probe.publisher(PoseStamped, f'{ns}/goal_pose', 30.0).publish(goal_msg(1.0, 0.3))
    module_probe.wait_for(lambda: len(efforts) > 50 and stamp_seconds(odom[-1]) > 1.0, 60.0,
                          'the gait under way')
    steering = report(module_probe, diagnostics, f'{ns}/gait_planner',
                      lambda r: r['cycles'] != '0')
    assert steering['state'] == 'steering' and steering['rejected_goals'] == '0', steering
    assert steering['plant_source'] == f'from {ns}/roller_racer_sim', steering
    assert 'wheel_damping=0.1 ' in steering['plant_parameters'] + ' '
    assert max(abs(e.data[0]) for e in efforts) > 0.0


def test_cart_pendulum_set_on_the_simulator_only_is_caught_and_followed(module_probe,
                                                                        processes):
    """The shipped pair with length 0.8 and cart_mass 2.0 on the simulator only: the full
    law designed for that plant catches the pendulum (kappa 40: M/m = 20 is the matching
    bound the shipped kappa 20 sits on, refused); its own plant (1 kg, 0.5 m) loses it.
    At run time the simulator's length changes: the diagnostics of the next stamp show it,
    and the pendulum stays caught; a pendulum mass that breaks the matching condition
    stops the law (zero efforts, the reason in diagnostics)."""
    ns = '/plant_cart'
    joints = module_probe.listen(JointState, f'{ns}/joint_states')
    efforts = module_probe.listen(Float64MultiArray, f'{ns}/effort_cmd')
    diagnostics = module_probe.listen(DiagnosticArray, '/diagnostics')
    processes.append(NodeProcess('stabiliser', '-r', f'__ns:={ns}', '--params-file',
                                 'config/stabiliser.yaml', '-p', 'kappa:=40.0'))
    processes.append(NodeProcess('cart_pendulum_sim', '-r', f'__ns:={ns}', '--params-file',
                                 'config/cart_pendulum_sim.yaml', '-p', 'length:=0.8',
                                 '-p', 'cart_mass:=2.0', '-p', 'real_time_factor:=0.0',
                                 '-p', 'publish_rate:=50.0'))
    name = f'{ns}/stabiliser'
    module_probe.wait_for(lambda: joints and stamp_seconds(joints[-1]) >= 8.0, 60.0,
                          '8 s of simulation')
    # a report of the run (at real_time_factor 0, 8 s of simulation can pass between two
    # reports, and the newest may still be from before the plant's parameters came)
    first = report(module_probe, diagnostics, name, lambda r: r['acting'] == 'True',
                   what='acting')
    assert first['plant_source'] == f'from {ns}/cart_pendulum_sim', first
    assert first['plant_parameters'] == 'cart_mass=2 pendulum_mass=0.1 length=0.8 gravity=9.81'
    # no command until the simulator's parameters arrive (the simulator in lock-step waits):
    # the law of the true plant from the first period swings it to 0.559 rad from the start
    # at 0.5 (acting on its own plant first swung it to 0.62), held near upright after
    worst = max(abs(j.position[1]) for j in joints)
    assert worst < 0.57 and abs(joints[-1].position[1]) < 0.03, (worst, joints[-1].position)

    changed_at = stamp_seconds(joints[-1])
    assert module_probe.set_parameters(f'{ns}/cart_pendulum_sim', length=0.6)[0].successful
    seen = len(diagnostics)  # the second report from now on is one period after the change
    module_probe.wait_for(lambda: sum(1 for d in diagnostics[seen:] if diagnostics_of([d], name))
                          >= 2, 10.0, 'two reports after the change')
    taken = diagnostics_of(diagnostics[seen:], name)
    assert 'length=0.6' in taken['plant_parameters'] and taken['acting'] == 'True', taken
    module_probe.wait_for(lambda: stamp_seconds(joints[-1]) >= changed_at + 3.0, 60.0,
                          '3 s more')
    assert max(abs(j.position[1]) for j in joints if stamp_seconds(j) > changed_at) < 0.05

    assert module_probe.set_parameters(f'{ns}/cart_pendulum_sim',
                                       pendulum_mass=0.04)[0].successful  # M/m = 50 > 40
    refused = report(module_probe, diagnostics, name, lambda r: 'invalid' in r['reason'],
                     what='the law stopped')
    assert 'kappa' in refused['reason'] and refused['acting'] == 'False', refused
    # efforts sent before the stop may still be on their way behind the report: from the
    # first zero answer on, every answer is zero
    count = len(efforts)

    def first_zero():
        return next((k for k in range(count, len(efforts)) if efforts[k].data[0] == 0.0), None)
    module_probe.wait_for(lambda: (k := first_zero()) is not None and len(efforts) > k + 5,
                          30.0, 'zero answers after the stop')
    assert all(e.data[0] == 0.0 for e in efforts[first_zero():])


def test_unicycle_with_a_heavier_rotor_on_the_simulator_only_is_held(module_probe,
                                                                     processes):
    """unicycle_rotor_sim with rotor_inertia 0.03 (the stabiliser's own: 0.01), from 0.1
    rad at half the critical wheel rate: config/stabiliser_unicycle.yaml holds it."""
    ns = '/plant_unicycle'
    model = UnicycleRotor()
    x0 = [0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5 * model.critical_wheel_rate, 0.0]
    joints = module_probe.listen(JointState, f'{ns}/joint_states')
    diagnostics = module_probe.listen(DiagnosticArray, '/diagnostics')
    processes.append(NodeProcess('stabiliser', '-r', f'__ns:={ns}', '--params-file',
                                 'config/stabiliser_unicycle.yaml'))
    processes.append(started('unicycle_rotor_sim', ns, rotor_inertia=0.03, mode='dynamic',
                             initial_state=x0, **FAST))
    module_probe.wait_for(lambda: joints and stamp_seconds(joints[-1]) >= 10.0, 90.0,
                          '10 s of simulation')
    held = report(module_probe, diagnostics, f'{ns}/stabiliser',
                  lambda r: r['acting'] == 'True', what='acting')  # a report of the run
    assert 'rotor_inertia=0.03' in held['plant_parameters'], held
    tilt = np.array([j.position[2] for j in joints])
    print(f'unicycle, rotor_inertia 0.03 read from the simulator: max |theta| '
          f'{np.max(np.abs(tilt)):.4f}, at 10 s {tilt[-1]:.4f} rad')
    assert np.max(np.abs(tilt)) < 0.2 and abs(tilt[-1]) < 0.06


def test_effort_planner_drives_a_sleigh_made_heavier_at_run_time(module_probe, processes):
    """sleigh_sim (dynamic) whose mass is changed to 3 kg at run time: the effort planner
    takes it at the next stamp (diagnostics) and arrives within 5 mm."""
    ns = '/plant_sleigh'
    odom = module_probe.listen(Odometry, f'{ns}/odom')
    diagnostics = module_probe.listen(DiagnosticArray, '/diagnostics')
    processes.append(started('planner', ns, actuation='effort', plant='sleigh'))
    processes.append(started('sleigh_sim', ns, mode='dynamic', **FAST))
    name = f'{ns}/planner'
    report(module_probe, diagnostics, name,
           lambda r: r['plant_source'] == f'from {ns}/sleigh_sim' and odom, what='the plant')
    assert module_probe.set_parameters(f'{ns}/sleigh_sim', mass=3.0)[0].successful
    report(module_probe, diagnostics, name, lambda r: 'mass=3 ' in r['plant_parameters'],
           what='the new mass')
    goal = goal_msg(1.0, 0.5, 0.6)
    module_probe.publisher(PoseStamped, f'{ns}/goal_pose').publish(goal)
    done = wait_answer(module_probe, diagnostics, name, goal, ('arrived', 'failed', 'refused'),
                       60.0, 'arrival')
    assert done['state'] == 'arrived', done
    assert float(done['final_position_error']) < 5e-3, done


def test_without_a_plant_node_the_own_parameters_are_used_and_said(module_probe, processes):
    """A stabiliser whose plant node does not exist (a real robot) answers on its own
    parameters (at once: a free-running plant must not wait), and once the node has been
    silent for a second says that it is absent; with plant_source own it does not ask."""
    absent, own = '/plant_absent', '/plant_own'
    diagnostics = module_probe.listen(DiagnosticArray, '/diagnostics')
    efforts = {ns: module_probe.listen(Float64MultiArray, f'{ns}/effort_cmd')
               for ns in (absent, own)}
    processes.append(started('stabiliser', absent))
    processes.append(started('stabiliser', own, plant_source='own'))
    publishers = {ns: module_probe.publisher(JointState, f'{ns}/joint_states', 30.0)
                  for ns in (absent, own)}
    for ns in (absent, own):
        for k in range(1000):  # a new stamp until answered (the probe may not hear the first)
            msg = JointState(name=['cart', 'pendulum'], position=[0.0, 0.1],
                             velocity=[0.0, 0.0])
            msg.header.stamp = msgs.time_msg(0.01 * k)
            publishers[ns].publish(msg)
            try:
                module_probe.wait_for(lambda: efforts[ns], 0.2, 'an answer')
                break
            except AssertionError:
                continue
        assert efforts[ns] and efforts[ns][-1].data[0] != 0.0
    said = report(module_probe, diagnostics, f'{absent}/stabiliser',
                  lambda r: r['plant_source'].startswith('own ('), what='the node given up')
    assert said['acting'] == 'True', said
    assert said['plant_source'] == f'own (no answer from {absent}/cart_pendulum_sim)', said
    assert said['plant_parameters'] == 'cart_mass=1 pendulum_mass=0.1 length=0.5 gravity=9.81'
    assert report(module_probe, diagnostics, f'{own}/stabiliser',
                  lambda r: r['acting'] == 'True')['plant_source'] == 'own'


# --- without ROS ---------------------------------------------------------------------------

def test_lateness_is_the_gap_beyond_the_publish_period_and_its_mean_decides():
    lateness = Lateness(bound=0.03)
    period = 20_000_000  # ns
    for k in range(20):  # in time: each answer's next stamp is one period on
        lateness.answered(k * period)
        lateness.seen((k + 1) * period)
    assert lateness.last == 0.0 and lateness.keeping_up and lateness.delay == 0.0
    lateness.answered(20 * period)
    lateness.seen(25 * period)  # one answer four periods late: a disturbance
    assert lateness.last == pytest.approx(0.08) and lateness.peak == pytest.approx(0.08)
    assert lateness.keeping_up  # the mean of the last WINDOW answers: 0.008 s
    stamp = 25 * period
    for _ in range(WINDOW):  # a run of them: not keeping up
        lateness.answered(stamp)
        stamp += 4 * period
        lateness.seen(stamp)
    assert not lateness.keeping_up and lateness.mean == pytest.approx(0.06)
    assert lateness.delay == pytest.approx(0.07)  # and half a period


def gait_run_with_delay(periods: int, compensated: bool, duration: float = 70.0):
    """The racer from rest to (1.0, 0.3), every answer taking effect ``periods`` publish
    periods (20 ms) after its measurement; (state, miss)."""
    racer = RollerRacer(wheel_damping=0.1)
    steering = GaitSteering(racer, GaitSettings())
    steering.set_goal((1.0, 0.3))
    sim = Simulation(racer, 'dynamic', 1e-3)
    in_flight = []
    for k in range(int(round(duration / 1e-3))):
        if k % 20 == 0:
            in_flight.append(steering.on_measurement(
                sim.time, sim.state, delay=periods * 0.02 if compensated else 0.0))
            if len(in_flight) > periods:
                effort = in_flight.pop(0)
                if effort is not None:
                    sim.command = np.array([effort])
        sim.step()
    return steering.state, math.hypot(sim.state[0] - 1.0, sim.state[1] - 0.3)


def test_answers_that_act_late_reach_the_goal_when_the_handlebar_is_predicted():
    """The cause of the issue's 4x run: a torque acting 60 ms after its measurement
    destabilises the handlebar loop and the racer goes the wrong way (measured: 2.3 m from
    the goal after 70 s; 22 m at 100 ms); the torque for the handlebar predicted at the
    instant it acts (the answers in flight) reaches the goal even 160 ms late."""
    state, miss = gait_run_with_delay(8, compensated=True, duration=50.0)
    assert state == 'arrived' and miss < 0.02, (state, miss)

