"""The gait planner's cost: the cycle map against simulating the cycle, and the time a
cycle's choice takes against the time it has.

For ``--gaits`` random gaits (a in [0.1, 0.5], Ω in [1, 6] rad/s, φ0 in [−0.5, 0.5]) of
the default racer with wheel_damping 0.1: the cycle map (nh_sim.control.gait.cycle_of,
32 RK4 steps on the affine speed equation) is timed against the simulator stepping the
same cycle in shape mode at dt = 1 ms (the reference, in the same run), with the largest
difference of the end speed. Then the closed loop of the README (rest to (1.0, 0.3), 60 s,
measurements every 20 ms): the time of each answer of GaitSteering, the cycle-start
answers (a choice) against the 20 ms between measurements and the cycle they start.

    ./dev bench gait [--gaits 200]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from nh_sim.control.closed_loop import run_sampled
from nh_sim.control.gait import Gait, GaitSteering, cycle_of
from nh_sim.models import RollerRacer
from nh_sim.simulation import Simulation


class Timed:
    """GaitSteering with each answer timed; (seconds, a new cycle began) per answer."""

    def __init__(self, steering) -> None:
        self.steering, self.answers = steering, []

    def on_measurement(self, stamp, state):
        cycles = self.steering.cycles
        began = time.perf_counter()
        effort = self.steering.on_measurement(stamp, state)
        self.answers.append((time.perf_counter() - began, self.steering.cycles != cycles))
        return effort


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--gaits', type=int, default=200)
    args = parser.parse_args()
    rng = np.random.default_rng(1)
    racer = RollerRacer(wheel_damping=0.1)
    maps, sims, errors = [], [], []
    for _ in range(args.gaits):
        gait = Gait(rng.uniform(0.1, 0.5), rng.uniform(1, 6), rng.uniform(-0.5, 0.5))
        v0 = rng.uniform(0, 0.1)
        began = time.perf_counter()
        cycle = cycle_of(racer, gait)
        maps.append(time.perf_counter() - began)
        model = racer.with_parameters(gait_amplitude=gait.amplitude,
                                      gait_frequency=gait.frequency, gait_offset=gait.offset)
        steps = int(round(gait.period / 1e-3))
        sim = Simulation(model, 'shape', gait.period / steps, [0, 0, 0, gait.offset, v0, 0])
        began = time.perf_counter()
        for _ in range(steps):
            sim.step()
        sims.append(time.perf_counter() - began)
        errors.append(abs(cycle.end(v0) - sim.state[4]))
    maps, sims = np.array(maps), np.array(sims)
    print('| | median (ms) | max (ms) | simulated cycle / map (median ratio) | '
          'largest end-speed difference (m/s) |')
    print('|---|---|---|---|---|')
    print(f'| cycle map | {1e3 * np.median(maps):.2f} | {1e3 * maps.max():.2f} | '
          f'{np.median(sims / maps):.1f} | {max(errors):.1e} |')
    print(f'| simulator, shape mode, dt 1 ms | {1e3 * np.median(sims):.1f} | '
          f'{1e3 * sims.max():.1f} | 1 | |')
    steering = GaitSteering(racer)
    steering.set_goal((1.0, 0.3))
    timed = Timed(steering)
    run_sampled(racer, timed.on_measurement, 60.0, period=0.02, every=20)
    answers = np.array([t for t, _ in timed.answers])
    choices = np.array([t for t, new in timed.answers if new])
    print()
    print('| answers of GaitSteering (rest to (1.0, 0.3)) | count | median (ms) | max (ms) | '
          'max / 20 ms measurement period | max / shortest cycle |')
    print('|---|---|---|---|---|---|')
    shortest = 2 * np.pi / steering.settings.max_gait_frequency
    for name, values in (('every answer', answers), ('a cycle chosen', choices),
                         ('within a cycle', answers[[not new for _, new in timed.answers]])):
        print(f'| {name} | {len(values)} | {1e3 * np.median(values):.3f} | '
              f'{1e3 * values.max():.2f} | {values.max() / 0.02:.2f} | '
              f'{values.max() / shortest:.3f} |')


if __name__ == '__main__':
    main()
