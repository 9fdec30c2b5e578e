"""Stepping cost of every model against its floor, against the hand-written
equations it replaced, and against scipy's solve_ivp.

For each model, 20 s of free motion at dt = 1 ms:
- ``Simulation.step`` (what the node runs), in steps per second;
- before: ``Simulation.step`` of today's hand-written model (test/oracles.py),
  which steps by RK4 over its ``rates`` (the default ``Model.stepper``);
- the floor: the model's fused RK4 step (generated, every stage inline) called in a
  bare loop on a list -- a hand-inlined plain-Python RK4 of the same equations;
  for the disk also an RK4 written inline here by hand;
- scipy ``solve_ivp`` RK45 and DOP853 at the loosest tolerance that reaches the
  final error of our RK4 (against a DOP853 reference at rtol 1e-13);
- ``Simulation.step`` with ``integrator='dopri5'`` (the error-controlled pair, fused for
  the declared models), each step an interval of 20 ms (a publish period at 50 Hz): at
  the loosest tolerance that reaches our RK4's final error, and at the default tolerance
  (its final error), as CPU time against RK4's ``Simulation.step`` over the same 20 s;
- for the disk and the sleigh, a discrete Lagrange--d'Alembert step against an RK4
  step (both ``Simulation.step``, with the generated terms);
- compiled against interpreted (nh_sim.compiled, numba): RK4 at 1 ms, 20 steps (a
  publish period at 50 Hz) an ``advance``, and one ``step`` at a time, each compiled
  and interpreted (``--compiled``: this table alone);
- the Whipple bicycle (``--bicycle``: this table alone): one evaluation of its rates
  (the 13 × 13 solve of nh_sim.models.multibody and the pitch's Newton) interpreted and
  compiled (``compiled_rates``, numba, from the same source), in µs, numba's compile
  time, and the real-time factor of 10 s of bicycle_sim's simulation in-process (its
  Dormand–Prince at the shipped tolerance, 50 Hz publish periods) over each.
Every time is this process's CPU time, the least of 5 interleaved runs, printed as
a ratio to one measured in the same run.

    ./dev bench stepping [--compiled | --bicycle] [ModelClass ...]   # all, or only these
"""

from __future__ import annotations

import math
import platform
import sys
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

from nh_sim.models import (CartPendulum, ChaplyginSleigh, RollerRacer, SatelliteRotor,
                           UnicycleRotor, VerticalDisk)
from nh_sim.integrators import DEFAULT_TOLERANCE
from nh_sim.models.rigid_body import GeneralisedRigidBody, MatrixRigidBody
from nh_sim.models.toda import LongTodaLattice
from nh_sim.models.rattleback import Rattleback
from nh_sim.models.rolling_ball import RollingBall
from nh_sim.models.toda import TodaLattice
from nh_sim.simulation import Simulation

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / 'test'))
import oracles  # noqa: E402  (today's hand-written equations)

DT, DURATION = 1e-3, 20.0
STEPS = int(DURATION / DT)
REPEATS = 5  # each time is the least of this many interleaved runs (the machine is shared)
clock = time.process_time  # CPU time of this process: other load on the machine drops out
CASES = [  # (model, today's hand-written model, initial state)
    (VerticalDisk(), oracles.HandVerticalDisk(), [0, 0, 0, 0, 1.0, 3.0]),
    (ChaplyginSleigh(), oracles.HandChaplyginSleigh(), [0, 0, 0, -0.5, 1.5]),
    (RollerRacer(), oracles.HandRollerRacer(), [0, 0, 0, -0.2, 1.0, 0.2]),
    (UnicycleRotor(), oracles.HandUnicycleRotor(), [0.02, 0, 0, 0, 0, 0, 0, 0, 6.6, 0]),
    (CartPendulum(), oracles.HandCartPendulum(), [0, 2.5, 0.3, 1.0]),
    (SatelliteRotor(), oracles.HandSatelliteRotor(), [1, 0, 0, 0, 0.3, -0.2, 0.5, 0, 0.7]),
    (RollingBall(inertia=(0.003, 0.004, 0.005)), RollingBall(inertia=(0.003, 0.004, 0.005)),
     [0, 0, 1, 0, 0, 0, 2.0, 1.0, 5.0]),  # new: no hand-written model before it
    # config/rigid_body_sim.yaml; before: the matrix equations (1.10.2), numpy RK4 + polar
    (GeneralisedRigidBody(), MatrixRigidBody(),
     [1, 0, 0, 0, 1, 0, 0, 0, 1, 0, -0.03, 4.0, 0.03, 0, -0.05, -4.0, 0.05, 0]),
    (TodaLattice(), LongTodaLattice(), [-2.0, -0.5, 0.5, 2.0, 1.5, 0.3, -0.2, -1.0]),
    # config/rattleback_sim.yaml: the spin of -5 rad/s that reverses
    (Rattleback(), oracles.HandRattleback(),
     [0.9999875, 0.0049999792, 0.0, 0.0, 0.0, 0.0, -5.0, 0.0, 0.0]),
]


def floor_seconds(model, x0, steps):
    """The model's RK4 step (fused, for declared models) in a bare loop on a list."""
    step, u = model.stepper('dynamic', DT), [0.0] * len(model.input_names)
    x = [float(v) for v in x0]
    start = clock()
    for _ in range(steps):
        x = step(0.0, x, u)
    return clock() - start


def disk_fully_inline_seconds(disk, x0, steps):
    """The disk with its right-hand side (1.4.4)–(1.4.5) inline too."""
    r, h = disk.radius, DT
    px, py, phi, theta, phi_dot, theta_dot = (float(v) for v in x0)
    start = clock()
    for _ in range(steps):  # with u = 0 the rates of φ', θ' vanish
        k1 = (r * theta_dot * math.cos(phi), r * theta_dot * math.sin(phi))
        p2 = phi + 0.5 * h * phi_dot
        k2 = (r * theta_dot * math.cos(p2), r * theta_dot * math.sin(p2))
        k4p = phi + h * phi_dot
        k4 = (r * theta_dot * math.cos(k4p), r * theta_dot * math.sin(k4p))
        px += h / 6 * (k1[0] + 4 * k2[0] + k4[0])
        py += h / 6 * (k1[1] + 4 * k2[1] + k4[1])
        phi += h * phi_dot
        theta += h * theta_dot
    return clock() - start


def simulation_seconds(model, x0, steps, integrator='rk4'):
    sim = Simulation(model, 'dynamic', DT, x0, integrator)
    start = clock()
    for _ in range(steps):
        sim.step()
    return clock() - start, sim.state


PUBLISH_PERIOD = 0.02


def dopri5_seconds(model, x0, tolerance):
    """(CPU s, final state) of 20 s of Simulation.step with dopri5, 20 ms intervals."""
    best, final = math.inf, None
    for _ in range(REPEATS):
        sim = Simulation(model, 'dynamic', PUBLISH_PERIOD, x0, 'dopri5', tolerance)
        start = clock()
        for _ in range(int(round(DURATION / PUBLISH_PERIOD))):
            sim.step()
        best, final = min(best, clock() - start), sim.state
    return best, final


def dopri5_row(model, x0, target_error, reference):
    """(loosest tolerance reaching target_error, its seconds), (default's error, seconds)."""
    loosest = (math.nan, math.nan)
    for exponent in range(5, 14):
        tolerance = 10.0**-exponent
        seconds, final = dopri5_seconds(model, x0, (tolerance, tolerance))
        if np.max(np.abs(final - reference)) <= max(target_error, 1e-12):
            loosest = (tolerance, seconds)
            break
    seconds, final = dopri5_seconds(model, x0, DEFAULT_TOLERANCE)
    return loosest, (float(np.max(np.abs(final - reference))), seconds)


def solve_ivp_row(model, x0, target_error, reference):
    u = np.zeros(len(model.input_names))
    def field(t, x):
        return model.rhs(x, u)
    result = {}
    for method in ('RK45', 'DOP853'):
        for exponent in range(3, 14):
            tolerance = 10.0**-exponent
            start = clock()
            solution = solve_ivp(field, (0, DURATION), x0, method=method, rtol=tolerance,
                                 atol=tolerance)
            seconds = clock() - start
            if np.max(np.abs(solution.y[:, -1] - reference)) <= max(target_error, 1e-12):
                result[method] = (seconds, tolerance)
                break
        else:
            result[method] = (math.nan, math.nan)
    return result


def stepping_seconds(sim, x0, period):
    """CPU s of 20 s of ``sim`` (RK4 at 1 ms) from x0, ``period`` steps an ``advance``."""
    sim.reset(x0)
    start = clock()
    for _ in range(STEPS // period):
        sim.advance(period)
    return clock() - start


def compiled_table(cases) -> None:
    import os
    os.environ.setdefault('NH_SIM_COMPILE', '1')
    print('| model | stepping | interpreted, advance(20) (steps/s) | compiled, advance(20) '
          '(steps/s) | compiled / interpreted | interpreted, step (steps/s) | compiled, '
          'step (steps/s) | compiled / interpreted |')
    print('|---|---|---|---|---|---|---|---|')
    for model, _, x0 in cases:
        x0 = np.array(x0, dtype=float)
        sims = {False: Simulation(model, 'dynamic', DT, x0),
                True: Simulation(model, 'dynamic', DT, x0).compile()}  # (compiled once)
        best = {}
        for _ in range(REPEATS):
            for key in ((False, 20), (True, 20), (False, 1), (True, 1)):
                best[key] = min(best.get(key, math.inf),
                                stepping_seconds(sims[key[0]], x0, key[1]))
        stepping = sims[True].stepping
        rate = {key: STEPS / seconds for key, seconds in best.items()}
        print(f'| {type(model).__name__} | {stepping} | {rate[False, 20]:,.0f} | '
              f'{rate[True, 20]:,.0f} | {rate[True, 20] / rate[False, 20]:.1f} | '
              f'{rate[False, 1]:,.0f} | {rate[True, 1]:,.0f} | '
              f'{rate[True, 1] / rate[False, 1]:.1f} |', flush=True)


def bicycle_table() -> None:
    """The Whipple bicycle interpreted and compiled (module docstring)."""
    import os
    os.environ.setdefault('NH_SIM_COMPILE', '1')
    from nh_sim.models.bicycle import WhippleBicycle
    shipped = (1e-10, 1e-10)  # the tolerance of config/bicycle_sim.yaml
    interpreted, fast = WhippleBicycle(), WhippleBicycle()
    start = clock()
    rates = fast.compiled_rates()
    x0 = fast.default_state()
    x0[3], x0[5] = 0.05, 0.02
    u = np.zeros(3)
    rates(x0, u)  # compiled here (arrays) and at the first step (the state's tuple)
    rates(tuple(x0.tolist()), u)
    compiling = clock() - start
    object.__setattr__(fast, '_rates', rates)

    def per_evaluation(model, count):
        start = clock()
        for _ in range(count):
            model.rates(x0, u)
        return (clock() - start) / count

    def real_time_factor(model):
        sim = Simulation.as_node(model, 'dynamic', x0, tolerance=shipped)
        start = clock()
        sim.run(10.0)
        assert sim.fault is None, sim.fault
        return 10.0 / (clock() - start)
    evaluation = {model: min(per_evaluation(model, 300 if model is interpreted else 3000)
                             for _ in range(REPEATS)) for model in (interpreted, fast)}
    factor = {model: max(real_time_factor(model) for _ in range(3))
              for model in (interpreted, fast)}
    print(f'numba compiles the bicycle\'s rates in {compiling:.1f} s of CPU')
    print('| WhippleBicycle | rates (µs an evaluation) | real-time factor (10 s, dopri5 '
          'at the shipped tolerance) |')
    print('|---|---|---|')
    for name, model in (('interpreted', interpreted), ('compiled rates', fast)):
        print(f'| {name} | {evaluation[model] * 1e6:.1f} | {factor[model]:.0f} |')
    print(f'| compiled / interpreted | {evaluation[interpreted] / evaluation[fast]:.1f}× '
          f'faster | {factor[fast] / factor[interpreted]:.1f}× |', flush=True)


def main(argv) -> None:
    if '--bicycle' in argv:
        return bicycle_table()
    only_compiled = '--compiled' in argv
    argv = [name for name in argv if name != '--compiled']
    cases = [case for case in CASES if not argv or type(case[0]).__name__ in argv]
    if only_compiled:
        return compiled_table(cases)
    print(f'# {platform.node()} {platform.machine()}, Python {platform.python_version()}, '
          f'numpy {np.__version__}; 20 s of free motion at dt = 1 ms')
    print('| model | Simulation.step (steps/s) | before (steps/s) | speed-up | floor (steps/s) '
          '| Simulation.step / floor | RK4 final error | solve_ivp RK45 / Simulation.step '
          '(rtol) | DOP853 / Simulation.step (rtol) | dopri5 / Simulation.step (tolerance) '
          f'| dopri5 at {DEFAULT_TOLERANCE[0]:.0e}: error, time / Simulation.step |')
    print('|---|---|---|---|---|---|---|---|---|---|---|')
    for model, hand, x0 in cases:
        x0 = np.array(x0, dtype=float)
        floor = ours = before = math.inf
        for _ in range(REPEATS):
            floor = min(floor, floor_seconds(model, x0, STEPS))
            seconds, final = simulation_seconds(model, x0, STEPS)
            ours = min(ours, seconds)
            before = min(before, simulation_seconds(hand, x0, STEPS)[0])
        reference = solve_ivp(lambda t, x: model.rhs(x, np.zeros(len(model.input_names))),
                              (0, DURATION), x0, method='DOP853', rtol=1e-13,
                              atol=1e-13).y[:, -1]
        error = float(np.max(np.abs(final - reference)))
        ivp = solve_ivp_row(model, x0, error, reference)
        (tolerance, loosest), (default_error, default) = dopri5_row(model, x0, error, reference)
        print(f'| {type(model).__name__} | {STEPS / ours:,.0f} | {STEPS / before:,.0f} | '
              f'{before / ours:.2f} | {STEPS / floor:,.0f} | {ours / floor:.2f} | '
              f'{error:.1e} | {ivp["RK45"][0] / ours:.2f} ({ivp["RK45"][1]:.0e}) | '
              f'{ivp["DOP853"][0] / ours:.2f} ({ivp["DOP853"][1]:.0e}) | '
              f'{loosest / ours:.2f} ({tolerance:.0e}) | {default_error:.1e}, '
              f'{default / ours:.2f} |', flush=True)
        if isinstance(model, VerticalDisk):
            inline = min(disk_fully_inline_seconds(model, x0, STEPS) for _ in range(REPEATS))
            print(f'| VerticalDisk, RK4 inline by hand | {STEPS / ours:,.0f} | | | '
                  f'{STEPS / inline:,.0f} | {ours / inline:.2f} | | | | | |')
    print()
    print('| model | DLA step (steps/s) | RK4 step (steps/s) | DLA / RK4 |')
    print('|---|---|---|---|')
    for model, _, x0 in [case for case in CASES[:2] if case in cases]:
        steps, dla, rk4 = STEPS // 10, math.inf, math.inf
        for _ in range(REPEATS):
            dla = min(dla, simulation_seconds(model, np.array(x0, dtype=float), steps, 'dla')[0])
            rk4 = min(rk4, simulation_seconds(model, np.array(x0, dtype=float), steps)[0])
        print(f'| {type(model).__name__} | {steps / dla:,.0f} | {steps / rk4:,.0f} | '
              f'{dla / rk4:.1f} |')
    print()
    compiled_table(cases)


if __name__ == '__main__':
    main(sys.argv[1:])
