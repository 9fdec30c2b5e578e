"""The docs' figures (doc/figures/), computed with the models (no ROS): ``./dev gallery``.

doc/figures/sleigh_phase_portrait.png  Fig. 1.7.2: (v, ω) curves are ellipse arcs; the
                                       positive v axis attracts
doc/figures/sleigh_trajectory.png      Fig. 1.7.3: the blade point's path
doc/figures/roller_racer_gait.png      the path under the gait φ = 0.5 sin 2t, with and
                                       without wheel drag
doc/figures/unicycle_fall.png          the tilt of the unicycle falling from near upright,
                                       and staying up when rolling fast enough
doc/figures/cart_pendulum_laws.png     pendulum angle and cart position under each stabiliser
                                       law from phi0 = 0.5 rad (sampled at 100 Hz, as the node)
doc/figures/satellite_spin.png         middle-axis spin with and without the rotor law
doc/figures/unicycle_rotor_laws.png    the unicycle with rotor from tilt 0.1 rad at half the
                                       critical wheel rate: tilt held by each stabiliser law
                                       (rotor rate bounded for full and lqr), fallen with none
doc/figures/falling_disk.png           the falling disk's tilt from near upright below and above
                                       the critical spin, and contact paths of steady and
                                       perturbed circular rolling
doc/figures/knife_edge_paths.png       the knife edge on the slope from rest: the
                                       Lagrange-d'Alembert cycloid beside the vakonomic slide
doc/figures/toda_scattering.png        the Toda lattice of config/toda_sim.yaml: the particles
                                       meet and scatter; the velocities tend to -2 eig L(0)
doc/figures/manakov_integrals.png      the rigid body on SO(4): M moves, the Manakov integrals
                                       stay flat
doc/figures/effort_planner.png         the planner in effort mode: the disk and the sleigh in
                                       dynamic mode driven to (1.0, 0.5, 0.6) by computed torque
                                       on the Heisenberg plan, beside the plan; their efforts over
                                       time
doc/figures/gait_planner.png           the gait planner: the roller racer (wheel_damping 0.1) from
                                       rest to (1.0, 0.3) and two other goals, the gait chosen each
                                       cycle (offset, amplitude, frequency), the handlebar and speed
doc/figures/rattleback_reversal.png    the Kane-Levinson rattleback: the spin of -5 rad/s reverses
                                       (the yaw rate changes sign), +5 rad/s not within 15 s; the
                                       energy stays flat
doc/figures/heisenberg_planner.png     the planner (plant: heisenberg) drives the dynamic Heisenberg
                                       system (1.8.3) from rest to three goals: (x, y) and z over time
doc/figures/rolling_ball.png           the homogeneous ball on plates turning at 0.5, 1, 2 rad/s (its
                                       centre circles at alpha = k² Ω̃/(a² + k²)); the Chaplygin
                                       ball's integrals over 60 s (RK4, dt 1 ms)
doc/figures/bicycle_eigenvalues.png    the benchmark bicycle (Meijaard et al. 2007, Fig. 3): the
                                       real and imaginary parts of the eigenvalues of its
                                       linearisation, generated from the four-body declaration,
                                       against the speed; self-stable between the weave and
                                       capsize speeds
doc/figures/bicycle_ride.png           the nonlinear benchmark bicycle (bicycle_sim's model) pushed
                                       sideways (roll rate 0.5 rad/s) at 5 m/s rides on upright on
                                       a new heading; at 3 m/s it weaves and falls, held there by
                                       the stabiliser's steer torque; roll, steer and the rear
                                       contact's path
doc/figures/car_parking.png            the planner (plant: car) parks car_sim's car 0.5 m sideways and
                                       reaches two other goals by Murray-Sastry sinusoids through the
                                       chained form (commands held 20 ms); the steering angle and
                                       rate of the parking within their limits
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from nh_sim.control.chained import CarSteering, Limits, Status
from nh_sim.control.closed_loop import run_closed_loop, run_sampled
from nh_sim.control.gait import GaitSteering
from nh_sim.control.steering import Settings, plan_vehicle
from nh_sim.control.tracking import PLANTS, drive_to_goal
from nh_sim.models import (CartPendulum, ChaplyginSleigh, FallingDisk, GeneralisedRigidBody,
                           KnifeEdge, RollerRacer, SatelliteRotor, TodaLattice, UnicycleRotor,
                           VakonomicKnifeEdge)
from nh_sim.models.bicycle import WhippleBicycle
from nh_sim.models.bicycle_linear import LinearBicycle
from nh_sim.models.car import SteeringRateCar
from nh_sim.models.rattleback import Rattleback
from nh_sim.models.rolling_ball import RollingBall
from nh_sim.nodes.stabiliser_node import SPECS as STABILISER_SPECS, make_law
from nh_sim.simulation import Simulation


def labelled(axes, xlabel: str, ylabel: str, title: str | None = None,
             legend: bool = False) -> None:
    axes.set_xlabel(xlabel)
    axes.set_ylabel(ylabel)
    if title:
        axes.set_title(title)
    if legend:
        axes.legend()


def saved(plt, figure, path: Path) -> None:
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    plt.close(figure)


def sleigh_figures(plt, out: Path) -> None:
    sleigh = ChaplyginSleigh()
    figure, axes = plt.subplots(figsize=(6, 5))
    for v0, w0 in [(-1, 0.2), (-0.8, 1.5), (-0.3, 2.5), (0.2, -2.5), (-0.6, -2), (0.0, 3.0),
                   (-1, -0.3)]:
        _, states = Simulation(sleigh, 'dynamic', 2e-3, [0, 0, 0, v0, w0]).run(40.0, every=10)
        axes.plot(states[:, 3], states[:, 4], color='C0')
        axes.plot(states[0, 3], states[0, 4], 'o', color='C0', markersize=3)
    axes.axhline(0, color='0.5', linewidth=0.8)
    labelled(axes, 'v (m/s)', 'omega (rad/s)', 'Chaplygin sleigh phase portrait (Fig. 1.7.2)')
    saved(plt, figure, out / 'sleigh_phase_portrait.png')
    figure, axes = plt.subplots(figsize=(6, 5))
    _, states = Simulation(sleigh, 'dynamic', 2e-3, [0, 0, 0, -0.5, 1.5]).run(20.0, every=10)
    axes.plot(states[:, 0], states[:, 1])
    axes.set_aspect('equal')
    labelled(axes, 'x (m)', 'y (m)',
             'Chaplygin sleigh trajectory (Fig. 1.7.3), v0 = -0.5, omega0 = 1.5')
    saved(plt, figure, out / 'sleigh_trajectory.png')


def roller_racer_figure(plt, out: Path) -> None:
    figure, (path_axes, speed_axes) = plt.subplots(2, 1, figsize=(7, 6))
    for damping in (0.0, 0.1):
        racer = RollerRacer(wheel_damping=damping)
        times, states = Simulation(racer, 'shape', 2e-3, np.zeros(6)).run(30.0, every=10)
        label = f'wheel_damping = {damping} N s/m'
        path_axes.plot(states[:, 0], states[:, 1], label=label)
        speed_axes.plot(times, states[:, 4], label=label)
    labelled(path_axes, 'x (m)', 'y (m)',
             'Roller racer under the gait phi = 0.5 sin(2t), 30 s from rest', legend=True)
    labelled(speed_axes, 't (s)', 'forward speed v (m/s)')
    saved(plt, figure, out / 'roller_racer_gait.png')


def unicycle_figure(plt, out: Path) -> None:
    unicycle = UnicycleRotor()
    figure, axes = plt.subplots(figsize=(7, 4))
    critical = unicycle.critical_wheel_rate
    for factor in (0.0, 0.8, 1.5):
        x0 = np.zeros(10)
        x0[0], x0[8] = 0.05, factor * critical
        times, states = Simulation(unicycle, 'dynamic', 1e-3, x0).run(6.0, every=10)
        axes.plot(times, states[:, 0], label=f"wheel rate {factor} x critical")
    axes.axhline(np.pi / 2, color='0.5', linestyle=':', label='on the ground')
    labelled(axes, 't (s)', 'tilt theta (rad)',
             'Unicycle with rotor: tilt from 0.05 rad, no control', legend=True)
    saved(plt, figure, out / 'unicycle_fall.png')


def stabiliser_defaults(system: str, law: str) -> dict:
    return {spec.name: spec.default for spec in STABILISER_SPECS} | {'system': system,
                                                                      'law': law}


def cart_pendulum_figure(plt, out: Path) -> None:
    model = CartPendulum()
    figure, (angle_axes, cart_axes) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for law_name in ('kinetic', 'full', 'lqr', 'off'):
        law = make_law(model, stabiliser_defaults('cart_pendulum', law_name))
        times, states, _ = run_closed_loop(model, law, [0.0, 0.5, 0.0, 0.0], 20.0,
                                           max_effort=50.0)
        angle_axes.plot(times, np.clip(states[:, 1], -1.0, 1.0), label=law_name)
        cart_axes.plot(times, np.clip(states[:, 0], -2.0, 2.0), label=law_name)
    angle_axes.set_ylabel('phi (rad, clipped at 1)')
    angle_axes.set_title('Cart-pendulum from phi0 = 0.5 rad: stabiliser laws')
    angle_axes.legend()
    cart_axes.set_ylabel('s (m, clipped at 2)')
    cart_axes.set_xlabel('t (s)')
    saved(plt, figure, out / 'cart_pendulum_laws.png')


def satellite_figure(plt, out: Path) -> None:
    model = SatelliteRotor()
    figure, axes = plt.subplots(figsize=(7, 4))
    for law_name in ('kinetic', 'off'):
        law = make_law(model, stabiliser_defaults('satellite', law_name))
        times, states, _ = run_closed_loop(model, law, [1, 0, 0, 0, 0.01, 1.0, 0.01, 0, 0],
                                           60.0, every=50)
        momenta = np.array([model.momenta(x)[:3] for x in states])
        angle = np.degrees(np.arccos(np.abs(momenta[:, 1]) / np.linalg.norm(momenta, axis=1)))
        axes.plot(times, angle, label=f'law {law_name}')
    labelled(axes, 't (s)', 'angle of Pi from the middle axis (deg)',
             'Satellite spinning about its middle axis, 0.01 rad/s perturbation', legend=True)
    saved(plt, figure, out / 'satellite_spin.png')


def unicycle_rotor_figure(plt, out: Path) -> None:
    model = UnicycleRotor()
    figure, (tilt_axes, rotor_axes) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    x0 = np.zeros(10)
    x0[0], x0[8] = 0.1, 0.5 * model.critical_wheel_rate
    for law_name in ('kinetic', 'full', 'lqr', 'off'):
        law = make_law(model, stabiliser_defaults('unicycle_rotor', law_name))
        times, states, _ = run_closed_loop(model, law, x0, 60.0, max_effort=50.0, every=20)
        tilt_axes.plot(times, states[:, 0], label=law_name)
        rotor_axes.plot(times, np.clip(states[:, 7], -50.0, 50.0), label=law_name)
    tilt_axes.axhline(-0.1 / 3, color='0.5', linestyle=':', label='steady circle -theta0/3')
    labelled(tilt_axes, '', 'tilt theta (rad)',
             'Unicycle with rotor from 0.1 rad, wheel at half the critical rate')
    tilt_axes.legend(loc='center right')
    labelled(rotor_axes, 't (s)', "rotor rate chi' (rad/s, clipped at 50)")
    saved(plt, figure, out / 'unicycle_rotor_laws.png')


def falling_disk_figure(plt, out: Path) -> None:
    disk = FallingDisk()
    figure, (tilt_axes, path_axes) = plt.subplots(1, 2, figsize=(11, 4.5))
    critical = disk.critical_spin
    for factor in (0.0, 0.95, 1.05, 2.0):
        x0 = [0.0, 0.0, 0.01, 0.0, 0.0, 0.0, 0.0, factor * critical]
        times, states = Simulation(disk, 'dynamic', 1e-3, x0).run(8.0, every=10)
        tilt_axes.plot(times, states[:, 2], label=f"spin {factor} x critical")
    tilt_axes.axhline(np.pi / 2, color='0.5', linestyle=':', label='on the ground')
    labelled(tilt_axes, 't (s)', 'tilt theta (rad)',
             'Falling disk from tilt 0.01 rad (critical spin sqrt(g/3R))', legend=True)
    tilt, heading_rate = 0.3, 2.0
    spin = disk.steady_circle_spin(tilt, heading_rate)
    for label, x0 in (('steady circle', [0.0, 0.0, tilt, 0.0, 0.0, 0.0, heading_rate, spin]),
                      ('spin 1.1 x steady', [0.0, 0.0, tilt, 0.0, 0.0, 0.0, heading_rate,
                                             1.1 * spin])):
        _, states = Simulation(disk, 'dynamic', 1e-3, x0).run(6.0, every=10)
        path_axes.plot(states[:, 0], states[:, 1], label=label)
    path_axes.set_aspect('equal')
    labelled(path_axes, 'x (m)', 'y (m)',
             f'Contact point, tilt {tilt} rad, heading rate {heading_rate} rad/s',
             legend=True)
    saved(plt, figure, out / 'falling_disk.png')


def knife_edge_figure(plt, out: Path) -> None:
    figure, (nonholonomic_axes, vakonomic_axes) = plt.subplots(1, 2, figsize=(11, 4.5),
                                                                sharey=True)
    nonholonomic, vakonomic = KnifeEdge(), VakonomicKnifeEdge(inertia=0.1)
    for omega in (2.0, 3.0):
        _, states = Simulation(nonholonomic, 'dynamic', 1e-3, [0, 0, 0, 0, omega]).run(
            8.0, every=10)
        nonholonomic_axes.plot(states[:, 1], states[:, 0], label=f"phi'(0) = {omega} rad/s")
    for phi0 in (0.0, 0.3):
        _, states = Simulation(vakonomic, 'dynamic', 1e-3, [0, 0, phi0, 0, 0, 0, 0]).run(
            1.5, every=10)
        vakonomic_axes.plot(states[:, 1], states[:, 0], label=f'phi(0) = {phi0} rad')
    nonholonomic_axes.invert_yaxis()  # down the slope is down
    labelled(nonholonomic_axes, 'y, across the slope (m)', 'x, down the slope (m)',
             "Lagrange-d'Alembert: a cycloid, never down", legend=True)
    labelled(vakonomic_axes, 'y, across the slope (m)', '',
             'Vakonomic, p(0) = 0: slides down the slope', legend=True)
    figure.suptitle(f'Knife edge from rest on a slope of {nonholonomic.slope} rad (Bloch §1.6)')
    saved(plt, figure, out / 'knife_edge_paths.png')


def toda_figure(plt, out: Path) -> None:
    model = TodaLattice()
    x0 = [-2.0, -0.5, 0.5, 2.0, 1.5, 0.3, -0.2, -1.0]  # config/toda_sim.yaml
    times, states = Simulation(model, 'dynamic', 1e-3, x0).run(20.0, every=20)
    limits = -2 * np.linalg.eigvalsh(model.lax_pair(x0)[0])
    figure, (position_axes, velocity_axes) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    n = model.size
    for k in range(n):
        position_axes.plot(times, states[:, k], label=f'particle {k + 1}')
        velocity_axes.plot(times, states[:, n + k], color=f'C{k}')
    for limit in limits:
        velocity_axes.axhline(limit, color='0.5', linestyle=':', linewidth=1)
    labelled(position_axes, '', 'x_k', 'Toda lattice (1.13.1): the particles scatter',
             legend=True)
    labelled(velocity_axes, 't', 'y_k (dotted: -2 x eigenvalues of L(0))')
    saved(plt, figure, out / 'toda_scattering.png')


def manakov_figure(plt, out: Path) -> None:
    n = 4
    model = GeneralisedRigidBody.of_size(n)()
    upper = [(i, j) for i in range(n) for j in range(i + 1, n)]
    m0 = np.zeros((n, n))
    for k, (i, j) in enumerate(upper):
        m0[i, j], m0[j, i] = 0.5 + 0.3 * k, -(0.5 + 0.3 * k)
    x0 = np.concatenate([np.eye(n).ravel(), m0.ravel()])
    times, states = Simulation(model, 'dynamic', 1e-3, x0).run(60.0, every=100)
    start = model.manakov_integrals(x0)
    drifts = {key: [(model.manakov_integrals(x)[key] - value) / abs(value) for x in states]
              for key, value in start.items()}
    figure, (momentum_axes, integral_axes) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for i, j in upper:
        momentum_axes.plot(times, states[:, n * n + n * i + j], label=f'M_{i + 1}_{j + 1}')
    labelled(momentum_axes, '', 'M_ij', 'Rigid body on SO(4), Lambda = diag(1, 2, 3, 4)')
    momentum_axes.legend(ncol=3, fontsize='small')
    for (k, j), drift in drifts.items():
        integral_axes.plot(times, drift, label=f'lambda^{j} of tr (M + lambda Lambda^2)^{k}')
    integral_axes.set_ylim(-1e-11, 1e-11)
    labelled(integral_axes, 't', 'relative change', 'Manakov integrals (1.10.6)', legend=True)
    saved(plt, figure, out / 'manakov_integrals.png')


def effort_planner_figure(plt, out: Path) -> None:
    goal = (1.0, 0.5, 0.6)
    plan = plan_vehicle(np.zeros(3), goal, Settings().horizon)
    figure, (path_axes, effort_axes) = plt.subplots(1, 2, figsize=(11, 4.5))
    reference = plan.poses(np.linspace(0.0, plan.duration, 200))
    path_axes.plot(reference[:, 0], reference[:, 1], 'k--', label='Heisenberg plan (reference)')
    for colour, plant in zip(('C0', 'C1'), ('disk', 'sleigh')):
        cls = PLANTS[plant]
        tracking, times, states, efforts = drive_to_goal(cls(), goal)
        position, heading = tracking.peak_tracking_error
        path_axes.plot(states[:, 0], states[:, 1], color=colour, linewidth=3, alpha=0.5,
                       label=f'{plant}: tracking error <= {1e3 * position:.1f} mm, '
                             f'{1e3 * heading:.1f} mrad')
        names = cls.input_names
        for k, style in enumerate(('-', ':')):
            effort_axes.step(times[:-1], efforts[:, k], style, where='post', color=colour,
                             label=f'{plant} {names[k]}')
    path_axes.plot(*goal[:2], 'k*', markersize=10)
    path_axes.set_aspect('equal')
    labelled(path_axes, 'x (m)', 'y (m)', 'Effort-driven vehicles to a goal', legend=True)
    effort_axes.set_yscale('symlog', linthresh=1e-2)  # the plan starts and ends moving:
    labelled(effort_axes, 't (s)', 'effort (N m, N; symlog)',  # one-hold start and stop
             'Computed torque on the plan (v, omega)', legend=True)
    saved(plt, figure, out / 'effort_planner.png')


class Chosen:
    """A steering whose chosen cycles are kept: (start, gait, state) each."""

    def __init__(self, steering) -> None:
        self.steering, self.cycles = steering, []

    def on_measurement(self, stamp, state):
        effort = self.steering.on_measurement(stamp, state)
        ref = self.steering.reference
        if ref is not None and (not self.cycles or self.cycles[-1][0] != ref.start):
            self.cycles.append((ref.start, ref.gait, self.steering.state))
        return effort


def heisenberg_figure(plt, out: Path) -> None:
    """The dynamic Heisenberg system (1.8.3) steered by the effort planner: (x, y) and z."""
    figure, (path_axes, height_axes) = plt.subplots(1, 2, figsize=(11, 4.5))
    model = PLANTS['heisenberg']()
    for colour, goal in zip(('C0', 'C1', 'C2'), ((0.0, 0.0, 0.5), (1.0, 0.5, 0.6),
                                                 (-0.5, 0.8, -0.3))):
        tracking, times, states, _ = drive_to_goal(model, goal)
        error = math.dist(states[-1, :3], goal)
        path_axes.plot(states[:, 0], states[:, 1], color=colour,
                       label=f'to {goal}: {1e3 * error:.1f} mm off')
        path_axes.plot(*goal[:2], '*', color=colour, markersize=10)
        height_axes.plot(times, states[:, 2], color=colour, label=f'z, goal {goal[2]}')
        height_axes.axhline(goal[2], color=colour, linestyle=':')
    path_axes.set_aspect('equal')
    labelled(path_axes, 'x (m)', 'y (m)', 'Dynamic Heisenberg system (1.8.3) to a goal',
             legend=True)
    labelled(height_axes, 't (s)', 'z (m)', "z: z' = y x' - x y' (1.8.1)",
             legend=True)
    saved(plt, figure, out / 'heisenberg_planner.png')


def gait_planner_figure(plt, out: Path) -> None:
    racer = RollerRacer(wheel_damping=0.1)
    figure, axes = plt.subplots(2, 2, figsize=(11, 7))
    path_axes, gait_axes, handlebar_axes, speed_axes = axes.ravel()
    for colour, goal in zip(('C0', 'C1', 'C2'), ((1.0, 0.3), (2.0, 0.5), (1.5, -0.5))):
        steering = GaitSteering(racer)
        steering.set_goal(goal)
        chosen = Chosen(steering)
        times, states, _ = run_sampled(racer, chosen.on_measurement, 60.0, period=0.02,
                                       every=20)
        miss = np.hypot(*(states[-1, :2] - goal))
        label = f'goal {goal}: {steering.state}, {1e3 * miss:.1f} mm off'
        path_axes.plot(states[:, 0], states[:, 1], color=colour, label=label)
        path_axes.plot(*goal, '*', color=colour, markersize=10)
        starts = np.array([c[0] for c in chosen.cycles])
        gait_axes.step(starts, [c[1].offset for c in chosen.cycles], where='post',
                       color=colour, label=f'{goal} offset')
        gait_axes.step(starts, [c[1].amplitude for c in chosen.cycles], ':', where='post',
                       color=colour, label=f'{goal} amplitude')
        handlebar_axes.plot(times, states[:, 3], color=colour, linewidth=0.8)
        speed_axes.plot(times, states[:, 4], color=colour)
        if goal == (1.0, 0.3):
            gait_axes.step(starts, [c[1].frequency / 10 for c in chosen.cycles], '--',
                           where='post', color='0.4', label=f'{goal} frequency / 10 (rad/s)')
    path_axes.set_aspect('equal')
    labelled(path_axes, 'x (m)', 'y (m)', 'Roller racer steered by its gait, from rest',
             legend=True)
    labelled(gait_axes, 't (s)', 'rad', 'The gait chosen each cycle')
    gait_axes.legend(fontsize=7, loc='upper right')
    labelled(handlebar_axes, 't (s)', 'handlebar phi (rad)')
    labelled(speed_axes, 't (s)', 'forward speed v (m/s)', 'Coasting on drag to the goal')
    saved(plt, figure, out / 'gait_planner.png')


def rattleback_figure(plt, out: Path) -> None:
    rattleback = Rattleback()
    figure, (rate_axes, energy_axes) = plt.subplots(1, 2, figsize=(11, 4.5))
    for spin in (-5.0, 5.0):
        tilt = 0.01  # about the long axis, as config/rattleback_sim.yaml
        x0 = [np.cos(tilt / 2), np.sin(tilt / 2), 0.0, 0.0, 0.0, 0.0, spin, 0.0, 0.0]
        times, states = Simulation(rattleback, 'dynamic', 1e-3, x0).run(15.0, every=10)
        rate_axes.plot(times, [rattleback.yaw_rate(x) for x in states],
                       label=f'spin {spin:+.0f} rad/s')
        energies = np.array([rattleback.energy(x) for x in states])
        energy_axes.plot(times, energies / energies[0] - 1, label=f'spin {spin:+.0f} rad/s')
    rate_axes.axhline(0.0, color='0.5', linestyle=':')
    labelled(rate_axes, 't (s)', 'yaw rate (rad/s)',
             'Rattleback (Kane-Levinson), tilt 0.01 rad', legend=True)
    labelled(energy_axes, 't (s)', 'E/E(0) - 1', 'Energy (RK4, dt 1 ms)', legend=True)
    saved(plt, figure, out / 'rattleback_reversal.png')


def ball_figure(plt, out: Path) -> None:
    figure, (path_axes, drift_axes) = plt.subplots(1, 2, figsize=(11, 4.5))
    a, k2 = 0.5, 0.1  # a solid ball: k² = 2a²/5
    for rate in (0.5, 1.0, 2.0):
        ball = RollingBall(radius=a, inertia=(k2,) * 3, plate_rate=rate)
        # at (0.3, 0), rolling at 0.1 m/s along y relative to the inertial frame
        w = np.array([0.0, 0.1 - rate * 0.3])  # ṙ − Ω̃ e₃ × r
        x0 = [0.3, 0.0, 1.0, 0.0, 0.0, 0.0, -w[1] / a, w[0] / a, 0.0]
        _, states = Simulation(ball, 'dynamic', 1e-3, x0).run(60.0, every=20)
        path_axes.plot(states[:, 0], states[:, 1],
                       label=f'plate {rate:g} rad/s: alpha = {k2 * rate / (a * a + k2):.3f}')
    path_axes.plot([0.0], [0.0], 'k+')
    path_axes.set_aspect('equal')
    labelled(path_axes, 'x (m)', 'y (m)', 'Homogeneous ball on a turning plate, 60 s',
             legend=True)
    ball = RollingBall(mass=1.0, radius=0.1, inertia=(0.003, 0.004, 0.005))
    times, states = Simulation(ball, 'dynamic', 1e-3,
                               [0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 2.0, 1.0, 5.0]).run(60.0, every=20)
    integrals = [ball.conserved(x) for x in states]
    for name in ('spin_momentum', 'contact_momentum_x', 'plate_frame_energy'):
        values = np.array([i[name] for i in integrals])
        drift_axes.plot(times, values / values[0] - 1, label=name)
    labelled(drift_axes, 't (s)', 'relative change', 'Chaplygin ball: integrals (RK4, dt 1 ms)',
             legend=True)
    saved(plt, figure, out / 'rolling_ball.png')


def bicycle_figure(plt, out: Path) -> None:
    bicycle = LinearBicycle()
    weave, capsize = bicycle.self_stable()
    speeds = np.linspace(0.0, 10.0, 501)
    values = np.array([np.sort_complex(bicycle.eigenvalues(v)) for v in speeds])
    figure, axes = plt.subplots(figsize=(7, 5))
    axes.plot(speeds, values.real, 'k.', markersize=2)
    oscillating = np.where(values.imag != 0, np.abs(values.imag), np.nan)
    axes.plot(speeds, oscillating, '.', color='tab:blue', markersize=2)
    axes.plot([], [], 'k.', label='real part')
    axes.plot([], [], '.', color='tab:blue', label='|imaginary part|')
    axes.axvspan(weave, capsize, color='tab:green', alpha=0.15,
                 label=f'self-stable: {weave:.3f} < v < {capsize:.3f} m/s')
    axes.axhline(0.0, color='0.5', linewidth=0.8)
    axes.set_ylim(-10, 10)
    labelled(axes, 'forward speed v (m/s)', 'eigenvalue (1/s)',
             'Benchmark bicycle: roll and steer eigenvalues', legend=True)
    saved(plt, figure, out / 'bicycle_eigenvalues.png')


def bicycle_ride_figure(plt, out: Path) -> None:
    bicycle = WhippleBicycle()
    law = make_law(bicycle, stabiliser_defaults('bicycle', 'lqr') | bicycle.parameter_values)
    figure, (roll_axes, steer_axes, path_axes) = plt.subplots(1, 3, figsize=(15, 4.5))
    for speed, controlled, style in ((5.0, False, 'tab:green'), (3.0, False, 'tab:red'),
                                     (3.0, True, 'tab:blue')):
        x0 = np.zeros(len(bicycle.state_names))
        x0[8], x0[10] = 0.5, speed / bicycle.rear_wheel_radius  # a push: roll rate 0.5 rad/s
        sim = Simulation(bicycle, 'dynamic', 0.02, x0, 'dopri5', (1e-9, 1e-9))
        times, states = [0.0], [sim.state]
        while sim.time < 10.0 - 1e-9 and sim.fault is None:
            if controlled:
                sim.command = law(sim.state)
            sim.step()
            times.append(sim.time)
            states.append(sim.state)
        states = np.array(states)
        label = f'{speed:g} m/s' + (', stabiliser (lqr)' if controlled else ', free') + (
            f': {sim.fault.split(":")[0]} at {sim.time:.1f} s' if sim.fault else '')
        roll_axes.plot(times, states[:, 3], color=style, label=label)
        steer_axes.plot(times, states[:, 5], color=style, label=label)
        path_axes.plot(states[:, 0], -states[:, 1], color=style, label=label)
    labelled(roll_axes, 't (s)', 'roll (rad)', 'Whipple bicycle pushed sideways', legend=True)
    steer_axes.set_ylim(-0.6, 0.6)  # falling, the free front frame spins round (-7 rad)
    labelled(steer_axes, 't (s)', 'steer (rad)', 'Steer')
    path_axes.set_aspect('equal')
    labelled(path_axes, 'x (m)', 'y (m, left)', 'Rear contact path')
    saved(plt, figure, out / 'bicycle_ride.png')
def car_parking_figure(plt, out: Path) -> None:
    """The car's chained-form steering (nh_sim.control.chained.CarSteering) driving
    car_sim's steering-rate car in its Simulation, as the planner node drives it."""
    car = SteeringRateCar()
    limits = Limits(car.wheelbase, car.max_steering_angle, car.max_steering_rate, 1.0)
    figure, (path_axes, steer_axes) = plt.subplots(1, 2, figsize=(11, 4.5))
    for colour, goal in zip(('C0', 'C1', 'C2'), ((0.0, 0.5, 0.0), (1.0, -0.6, 0.5),
                                                 (-0.8, 0.3, -0.4))):
        sim = Simulation(car, 'kinematic', 1e-3)
        steering = CarSteering(limits, 0.02)
        steering.set_goal(goal, 0.0, sim.state[:4])
        times, states = [0.0], [sim.state]
        while steering.status is Status.MOVING:
            sim.command = steering.command(sim.time, sim.state[:4])
            for _ in range(20):
                sim.step()
                times.append(sim.time)
                states.append(sim.state)
        states = np.array(states)
        error = steering.errors(states[-1, :4])[0]
        path_axes.plot(states[:, 0], states[:, 1], color=colour,
                       label=f'to {goal}: {1e3 * error:.2f} mm off')
        path_axes.plot(*goal[:2], '*', color=colour, markersize=10)
        if goal == (0.0, 0.5, 0.0):
            steer_axes.plot(times, states[:, 3], color=colour, label='steering angle (rad)')
            steer_axes.plot(times, states[:, 5], color=colour, linestyle='--',
                            label='steering rate (rad/s)')
    for limit, style in ((car.max_steering_angle, ':'), (car.max_steering_rate, '-.')):
        for sign in (1, -1):
            steer_axes.axhline(sign * limit, color='grey', linestyle=style)
    path_axes.set_aspect('equal')
    labelled(path_axes, 'x (m)', 'y (m)', 'Car (rear axle) by Murray-Sastry sinusoids',
             legend=True)
    labelled(steer_axes, 't (s)', '', 'Parking 0.5 m sideways: steering within its limits',
             legend=True)
    saved(plt, figure, out / 'car_parking.png')


FIGURES = [sleigh_figures, roller_racer_figure, unicycle_figure, cart_pendulum_figure,
           satellite_figure, unicycle_rotor_figure, falling_disk_figure, knife_edge_figure,
           toda_figure, manakov_figure, effort_planner_figure, gait_planner_figure,
           rattleback_figure, heisenberg_figure, ball_figure, bicycle_figure,
           bicycle_ride_figure, car_parking_figure]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--out', default='doc/figures')
    args = parser.parse_args(argv)
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    for figure in FIGURES:
        figure(plt, out)
    print(f'figures written to {out}/')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
