"""The car's planners side by side: Murray–Sastry sinusoids (nh_sim.control.chained) and
flat plans (nh_sim.control.flat_trailers with no trailer: the rear axle's path one
polynomial, straight at both ends) against OMPL's Reeds–Shepp shortest paths and its
KPIECE1 control planner.

For ``--goals`` random goals from the origin (x, y in [−2, 2] m, heading in [−1, 1] rad,
the steering straight at both ends) of car_sim's shipped car (wheelbase 0.3 m, steering
limit 0.6 rad, steering rate 3 rad/s) at 1 m/s at most, each planner is timed and its
path measured: the length against the Reeds–Shepp length at the turning radius the
steering limit allows (l / tan φ_max: the shortest path of a car that may reverse, the
geometric optimum), the peak steering angle and steering rate. The sinusoids' plan is
then driven in car_sim's own Simulation (the steering-rate car, RK4 at 1 ms) by
CarSteering, one command held over each 20 ms period as the planner node holds it, to
1 mm and 1 mrad: the final error and the corrections taken (the flat plans likewise by
TrailerSteering; a goal they refuse, one gear having no room for it, is counted and left
out of their columns). Reeds–Shepp paths and the
control planner's piecewise-constant steering jump (an infinite steering rate), so no
rate-limited car follows them exactly: their errors are their own (zero for
Reeds–Shepp; KPIECE1's distance to the goal state in SE(2) within its time budget).

Over topics (``--topics`` N, the first N goals; 0: none): the shipped pair of
test/test_car_planner.py, car_sim (config/car_sim.yaml, steering_input steering_rate) in
lock-step, or free-running at ``--topics-rtf``, and the planner (config/planner_car.yaml),
started by the bench in their own process groups and stopped by them at the end, each
goal sent relative to where the car came to rest after the one before (the planner is
SE(2)-invariant); the error is the car's at rest on car_sim's own odometry and
joint_states, beside the in-process error of the same goals (the table's last two
columns; the network rule holds: ./dev keeps discovery on this host, the domain is
ROS_DOMAIN_ID).

    ./dev bench car_planning [--goals 100] [--control-time 0.5] [--topics 10]
                             [--topics-rtf 0]

needs OMPL 2 (``pip install -e '.[bench]'``: the ``ompl`` wheel).
"""

from __future__ import annotations

import argparse
import math
import platform
import sys
import time
from pathlib import Path

import numpy as np

from nh_sim.control.chained import CarSteering, Limits, PlanRefused, Status, plan_car
from nh_sim.control.flat_trailers import TrailerSteering, plan_trailers
from nh_sim.control.steering import pose_from_frame, wrap
from nh_sim.models.car import SteeringRateCar
from nh_sim.simulation import Simulation

CAR = SteeringRateCar()
LIMITS = Limits(CAR.wheelbase, CAR.max_steering_angle, CAR.max_steering_rate, max_speed=1.0)
PERIOD, TOLERANCE = 0.02, (1e-3, 1e-3)
TURNING_RADIUS = CAR.wheelbase / math.tan(CAR.max_steering_angle)


def goals(count: int, seed: int = 30):
    rng = np.random.default_rng(seed)
    return [(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-1, 1)) for _ in range(count)]


def driven(steering, goal):
    """(final error m, corrections) of ``steering`` driving car_sim's Simulation to ``goal``."""
    x0 = np.zeros(len(CAR.state_names))
    sim = Simulation(CAR, 'kinematic', 1e-3, x0)
    steering.set_goal(goal, 0.0, x0[:4])
    while steering.status is Status.MOVING and sim.time < 300.0:
        sim.command = steering.command(sim.time, sim.state[:4])
        for _ in range(round(PERIOD / sim.dt)):
            sim.step()
    position, heading, _ = steering.errors(sim.state[:4])
    return max(position, heading), steering.corrections


def sinusoids(goal):
    """(planning time s, length, peak |φ|, peak |φ'|, final error m, corrections)."""
    start = time.perf_counter()
    plan = plan_car((0.0, 0.0, 0.0, 0.0), goal, LIMITS, PERIOD)
    planning = time.perf_counter() - start
    _, states, inputs = plan.samples()
    return (planning, plan.length(), np.max(np.abs(states[:, 3])),
            np.max(np.abs(inputs[:, 1])), *driven(CarSteering(LIMITS, PERIOD, TOLERANCE), goal))


def flat(goal):
    """The same of a flat plan, or None where it is refused."""
    start = time.perf_counter()
    try:
        plan = plan_trailers((0.0, 0.0, 0.0, 0.0), (), goal, 0, 1.0, LIMITS, 1.0, PERIOD)
    except PlanRefused:
        return None
    planning = time.perf_counter() - start
    times = np.linspace(0.0, plan.duration, 2000)
    inputs = np.array([plan.inputs(t) for t in times])
    steer = max(abs(plan.state(t)[3]) for t in times[::10])
    return (planning, float(np.trapezoid(np.abs(inputs[:, 0]), times)), steer,
            np.max(np.abs(inputs[:, 1])),
            *driven(TrailerSteering(LIMITS, PERIOD, 0, 1.0, 1.0, TOLERANCE), goal))


def over_topics(goals, rtf: float):
    """[(final error m: the larger of position and heading, steering at rest rad,
    corrections)] of the planner node steering car_sim to each goal over topics, in
    lock-step (``rtf`` 0) or free-running at real-time factor ``rtf``, each goal relative
    to the rest before it."""
    import rclpy
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / 'test'))
    from rosutil import Probe
    from test_car_planner import Pair
    rclpy.init()
    probe = Probe(rclpy.get_default_context())
    try:
        pair = Pair(probe, lockstep=not rtf, planner_first=True)
        try:
            if rtf:
                probe.set_parameters(f'{pair.ns}/{pair.simulator}', real_time_factor=rtf)
            results = []
            for goal in goals:
                target = pose_from_frame(pair.pose(), goal)
                answer, (x, y, heading, steer), _ = pair.drive_to(target)
                error = max(math.hypot(x - target[0], y - target[1]),
                            abs(wrap(heading - target[2])))
                results.append((error if answer['state'] == 'arrived' else math.nan,
                                abs(steer), int(answer['corrections'])))
            return results
        finally:
            pair.stop()
    finally:
        probe.close()
        rclpy.shutdown()


class Ompl:
    """OMPL's Reeds–Shepp space and a KPIECE1 control planner of the car in SE(2)
    (controls: speed and steering angle, held over 0.1 … 1 s)."""

    def __init__(self, control_time: float) -> None:
        from ompl import base, control, util
        util.setLogLevel(util.LOG_WARN)
        self.base, self.control, self.control_time = base, control, control_time
        self.reeds_shepp = base.ReedsSheppStateSpace(TURNING_RADIUS)

    def pose(self, space, pose):
        state = space.allocState()
        state.setX(pose[0])
        state.setY(pose[1])
        state.setYaw(pose[2])
        return state

    def reeds_shepp_length(self, goal):
        start = time.perf_counter()
        length = self.reeds_shepp.distance(self.pose(self.reeds_shepp, (0.0, 0.0, 0.0)),
                                           self.pose(self.reeds_shepp, goal))
        return time.perf_counter() - start, length

    def kpiece(self, goal):
        """(planning time, length, peak |φ|, final distance to the goal in SE(2))."""
        base, control = self.base, self.control
        space = base.SE2StateSpace()
        bounds = base.RealVectorBounds(2)
        bounds.setLow(-5.0)
        bounds.setHigh(5.0)
        space.setBounds(bounds)
        controls = control.RealVectorControlSpace(space, 2)
        limits = base.RealVectorBounds(2)
        limits.setLow(0, -LIMITS.max_speed)
        limits.setHigh(0, LIMITS.max_speed)
        limits.setLow(1, -CAR.max_steering_angle)
        limits.setHigh(1, CAR.max_steering_angle)
        controls.setBounds(limits)
        setup = control.SimpleSetup(controls)
        setup.setStateValidityChecker(lambda state: space.satisfiesBounds(state))
        setup.setStatePropagator(self._propagate)
        information = setup.getSpaceInformation()
        information.setPropagationStepSize(0.1)
        information.setMinMaxControlDuration(1, 10)
        setup.setStartAndGoalStates(self.pose(space, (0.0, 0.0, 0.0)), self.pose(space, goal),
                                    0.05)
        start = time.perf_counter()
        setup.solve(self.control_time)
        planning = time.perf_counter() - start
        path = setup.getSolutionPath()
        length = sum(abs(path.getControl(i)[0]) * path.getControlDuration(i)
                     for i in range(path.getControlCount()))
        steer = max(abs(path.getControl(i)[1]) for i in range(path.getControlCount()))
        end = path.getState(path.getStateCount() - 1)
        error = math.hypot(end.getX() - goal[0], end.getY() - goal[1])
        return planning, length, steer, error

    @staticmethod
    def _propagate(state, control, duration, result):
        """The car's exact flow under a constant speed and steering angle: an arc of
        curvature tan φ / l (a line at φ = 0)."""
        x, y, heading = state.getX(), state.getY(), state.getYaw()
        speed, steer = control[0], control[1]
        turn = speed * math.tan(steer) / CAR.wheelbase
        if abs(turn) < 1e-12:
            x += speed * duration * math.cos(heading)
            y += speed * duration * math.sin(heading)
        else:
            radius = speed / turn
            x += radius * (math.sin(heading + turn * duration) - math.sin(heading))
            y -= radius * (math.cos(heading + turn * duration) - math.cos(heading))
            heading += turn * duration
        result.setX(x)
        result.setY(y)
        result.setYaw(heading)


def percentiles(values, what='{:.3g}'):
    values = np.asarray(values, dtype=float)
    return ' / '.join(what.format(np.percentile(values, q)) for q in (50, 90, 100))


def arrived_errors(errors) -> str:
    """The percentiles of the goals arrived at (nan: not arrived), and how many."""
    arrived = errors[np.isfinite(errors)]
    text = percentiles(arrived, '{:.1e}') if len(arrived) else '-'
    return text if len(arrived) == len(errors) else \
        f'{text} ({len(arrived)} of {len(errors)} arrived)'


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--goals', type=int, default=100)
    parser.add_argument('--control-time', type=float, default=0.5,
                        help="KPIECE1's time budget per goal (s)")
    parser.add_argument('--topics', type=int, default=10,
                        help='the first N goals also reached over topics (0: none)')
    parser.add_argument('--topics-rtf', type=float, default=0.0,
                        help="over topics car_sim's real-time factor (0: lock-step)")
    args = parser.parse_args()
    ompl = Ompl(args.control_time)
    rows = {'sinusoids': [], 'flat': [], 'reeds_shepp': [], 'kpiece1': []}
    flat_refused, both = 0, []  # both: the sinusoids' length ratio where flat plans exist
    for goal in goals(args.goals):
        rs_time, rs_length = ompl.reeds_shepp_length(goal)
        for name, planner in (('sinusoids', sinusoids), ('flat', flat)):
            found = planner(goal)
            if found is None:
                flat_refused += 1
                continue
            if name == 'flat':
                both.append(rows['sinusoids'][-1][1])
            planning, length, steer, rate, error, corrections = found
            rows[name].append((planning, length / rs_length, steer, rate, error, corrections))
        rows['reeds_shepp'].append((rs_time, 1.0, CAR.max_steering_angle, math.inf, 0.0, 0))
        k_time, k_length, k_steer, k_error = ompl.kpiece(goal)
        rows['kpiece1'].append((k_time, k_length / rs_length, k_steer, math.inf, k_error, 0))
    topics = over_topics(goals(args.goals)[:args.topics], args.topics_rtf) if args.topics \
        else []
    pacing = f'free-running at rtf {args.topics_rtf:g}' if args.topics_rtf else 'in lock-step'
    print(f'{args.goals} random goals, {platform.python_implementation()} '
          f'{platform.python_version()}; columns: p50 / p90 / max; over topics: car_sim '
          f'{pacing}, the first {len(topics)} goals')
    print('| planner | planning time (ms) | length / Reeds-Shepp | peak steering (rad) | '
          'peak steering rate (rad/s) | final error (m) | corrections | final error over '
          'topics (m) | corrections over topics |')
    print('|---|---|---|---|---|---|---|---|---|')
    for name, values in rows.items():
        values = np.array(values, dtype=float)
        rate = percentiles(values[:, 3]) if np.all(np.isfinite(values[:, 3])) else \
            'unbounded (steps)'
        reached = np.array(topics, dtype=float) if name == 'sinusoids' and topics else None
        print(f'| {name} | {percentiles(values[:, 0] * 1e3)} | {percentiles(values[:, 1])} | '
              f'{percentiles(values[:, 2])} | {rate} | {percentiles(values[:, 4], "{:.1e}")} | '
              f'{percentiles(values[:, 5], "{:.0f}")} | '
              + ('- | - |' if reached is None else
                 f'{arrived_errors(reached[:, 0])} | {percentiles(reached[:, 2], "{:.0f}")} |'))
    ratios = np.array(rows['sinusoids'])[:, 1]
    print(f'flat plans refused {flat_refused} of the {args.goals} goals (one gear, no room); '
          f'on the {len(both)} they reach the sinusoids are {percentiles(both)} × Reeds-Shepp')
    print(f'sinusoids longer than Reeds-Shepp in {np.mean(ratios > 1) * 100:.0f} % of the goals; '
          f'shorter than KPIECE1 in '
          f'{np.mean(ratios < np.array(rows["kpiece1"])[:, 1]) * 100:.0f} %')
    if topics:
        print('over topics: steering at rest '
              f'{percentiles(np.array(topics)[:, 1], "{:.1e}")} rad')

if __name__ == '__main__':
    main()
