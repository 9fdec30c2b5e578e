"""Planning time, final error and cost for random goals: optimal vs sinusoids.

For ``--goals`` random goals (x, y in [−2, 2] m, yaw in [−π, π), from the origin,
T = 5 s) each strategy is timed over planning (steering.plan from the vehicle's
Heisenberg coordinates) and the unicycle (1.8.9) is integrated open loop with the
mapped controls (RK4, dt = 10 ms): the final pose error and the steering cost.
The last columns are ratios sinusoids / optimal measured in the same run.

    ./dev bench planning [--goals 1000]
"""

from __future__ import annotations

import argparse
import math
import platform
import time

import numpy as np

from nh_sim.control import steering
from nh_sim.integrators import rk4_step_floats

HORIZON, DT = 5.0, 0.01


def drive(plan, pose):
    """RK4 over each smooth piece of the plan (the sinusoids switch at T/2)."""
    q = list(pose)
    for begin, end in zip(plan.breakpoints[:-1], plan.breakpoints[1:]):
        def unicycle(t, q, _, lo=begin, hi=end):
            u = plan.controls(min(max(t, lo), hi - 1e-12))
            speed, turn = steering.vehicle_velocities(u, *q)
            return speed * math.cos(q[2]), speed * math.sin(q[2]), turn
        steps = int(round((end - begin) / DT))
        for k in range(steps):
            q = rk4_step_floats(unicycle, begin + k * DT, q, None, DT)
    return q


def run(strategy, goals):
    times, errors, costs = [], [], []
    start_h = steering.vehicle_to_heisenberg(0.0, 0.0, 0.0)
    for x, y, yaw in goals:
        began = time.perf_counter()
        plan = steering.plan(start_h, steering.vehicle_to_heisenberg(x, y, yaw), HORIZON,
                             strategy)
        times.append(time.perf_counter() - began)
        final = drive(plan, (0.0, 0.0, 0.0))
        errors.append(max(math.hypot(final[0] - x, final[1] - y), abs(final[2] - yaw)))
        costs.append(plan.cost())
    return np.array(times), np.array(errors), np.array(costs)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--goals', type=int, default=1000)
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    goals = np.column_stack([rng.uniform(-2, 2, args.goals), rng.uniform(-2, 2, args.goals),
                             rng.uniform(-math.pi, math.pi, args.goals)])
    results = {s: run(s, goals) for s in steering.STRATEGIES}
    print(f'# {platform.node()} {platform.machine()}, Python {platform.python_version()}; '
          f'{args.goals} goals, T = {HORIZON} s, open loop, RK4 dt = {DT} s')
    print('| strategy | planning time p50 (us) | p99 (us) | final error p50 | max '
          '| cost p50 | time / optimal | cost / optimal (median) |')
    print('|---|---|---|---|---|---|---|---|')
    optimal_times, _, optimal_costs = results['optimal']
    for strategy, (times, errors, costs) in results.items():
        print(f'| {strategy} | {np.median(times) * 1e6:.0f} | {np.percentile(times, 99) * 1e6:.0f}'
              f' | {np.median(errors):.1e} | {np.max(errors):.1e} | {np.median(costs):.3f} | '
              f'{np.median(times) / np.median(optimal_times):.2f} | '
              f'{np.median(costs / optimal_costs):.2f} |')


if __name__ == '__main__':
    main()
