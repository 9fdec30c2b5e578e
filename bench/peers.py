"""nh_sim's stepping beside its peers, on the same systems from the same states (issues 29, 31).

For each system, free motion from its shipped config's initial state (10 s; the Whipple
bicycle 2 s: 5 m/s, a 0.05 rad roll), by:
- nh_sim, ``Simulation`` RK4 at 1 ms a publish period an ``advance`` (as the node steps),
  interpreted and compiled (nh_sim.compiled); the bicycle's Simulation does not compile
  (bench stepping), so its compiled row is the RK4 loop below over its rates compiled by
  numba (``WhippleBicycle.compiled_rates``; compiling excluded);
- sympy ``lambdify`` (``math``, ``cse=True``: without it the rattleback's expressions do
  not compile in 10 minutes) of the same derived equations (nh_sim.mechanics.derive) in an
  RK4 loop at 1 ms, both compiled by numba (``njit``; compiling excluded); not the
  bicycle's (its rates are linear solves at run time, not closed forms);
- where the shipped integrator is not RK4 (the rattleback's DOP853), nh_sim compiled
  with it, the shipped tolerance;
- PyDy 0.9.4 (the cart–pendulum and the bicycle, each written in sympy.physics.mechanics
  apart from nh_sim's declaration, ``KanesMethod``, the Cython right-hand side of
  ``generate_ode_function``; the bicycle in bench/pydy_bicycle.py) in an RK4 loop at 1 ms
  on numpy arrays, the way a PyDy user steps it; skipped, with the reason, where PyDy or
  Cython does not import (a bench-only dependency: ``pip install pydy==0.9.4 cython``, a
  C compiler);
- scipy ``solve_ivp`` (DOP853, rtol = atol = 1e-10) on nh_sim's generated rates.
Each reports RK4 steps (or rate evaluations / 4, for solve_ivp) per CPU second, the least
time of 3 runs, and the final state's largest difference to nh_sim's interpreted RK4 (the
same method and step: rounding only, or solve_ivp's and RK4's errors). PyDy's bicycle is
an independent derivation of nh_sim's: its difference is the oracle, given below the
table component by component with its pitch's drift off the holonomic constraint.

    ./dev bench peers [cart_pendulum_sim|rattleback_sim|bicycle_sim ...]
"""

from __future__ import annotations

import math
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / 'test'))
from shipped import shipped_simulation  # noqa: E402

DT, PERIOD = 1e-3, 20  # s, steps an advance (50 Hz)
DURATIONS = {'cart_pendulum_sim': 10.0, 'rattleback_sim': 10.0, 'bicycle_sim': 2.0}  # s
REPEATS = 3
clock = time.process_time
DECLARATIONS = {'cart_pendulum_sim': 'CART_PENDULUM', 'rattleback_sim': 'RATTLEBACK'}


def steps(executable: str) -> int:
    """RK4 steps of DT over the system's duration."""
    return round(DURATIONS[executable] / DT)


def nh_sim(executable: str, compile_: bool, shipped: bool = False):
    """The run of ``Simulation`` RK4 at DT, or (``shipped``) of the shipped integrator."""
    os.environ['NH_SIM_COMPILE'] = '1' if compile_ else '0'

    def run():
        sim = shipped_simulation(executable) if shipped else \
            shipped_simulation(executable, integrator='rk4', dt=DT)
        period = PERIOD if not shipped else 1  # (error-controlled: dt is the period)
        if compile_:
            sim.compile()
        start = clock()
        for _ in range(round(DURATIONS[executable] / (period * sim.dt))):
            sim.advance(period)
        run.excluded = start  # (compiling: not timed)
        return sim.state
    return run


def timed_after_setup(run) -> tuple[float, np.ndarray]:
    """:func:`least` of ``run``, its set-up (``run.excluded``: the clock when stepping
    began) left out."""
    best, final = math.inf, None
    for _ in range(REPEATS):
        final = run()
        best = min(best, clock() - run.excluded)
    return best, np.asarray(final, dtype=float)


def equations(executable: str):
    """(state symbols, rates, parameter symbols, input symbols) derived as nh_sim's
    generator derives them."""
    from nh_sim.mechanics import systems
    from nh_sim.mechanics.attitude import AttitudeDeclaration
    from nh_sim.mechanics.derive import derive
    from nh_sim.mechanics.derive_attitude import derive as derive_attitude
    declaration = getattr(systems, DECLARATIONS[executable])
    eq = (derive_attitude if isinstance(declaration, AttitudeDeclaration) else derive)(
        declaration)
    return eq.state, list(eq.rates), eq.parameters, eq.inputs


def lambdified(executable: str):
    """The RK4 loop over sympy's lambdify, both numba-compiled; compiled before timing."""
    import numba
    state, rates, parameters, inputs = equations(executable)
    sim = shipped_simulation(executable)
    values = [*sim.model.declared_values(), *([0.0] * len(inputs))]
    f = numba.njit(sp.lambdify([state, [*parameters, *inputs]], rates, 'math', cse=True))

    @numba.njit
    def loop(x, p, n):
        for _ in range(n):
            k1 = np.array(f(x, p))
            k2 = np.array(f(x + 0.5 * DT * k1, p))
            k3 = np.array(f(x + 0.5 * DT * k2, p))
            k4 = np.array(f(x + DT * k3, p))
            x = x + DT / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        return x

    x0, p = sim.state, np.array(values)
    loop(x0, p, 1)

    def run():
        run.excluded = clock()
        return loop(x0, p, steps(executable))
    return run


def rk4(f, x0, count: int, out=np.asarray):
    """The run of ``count`` RK4 steps of DT of x' = f(x) from x0 in a Python loop on numpy
    arrays (the way a PyDy user steps its right-hand side); ``out`` of the last state."""
    def run():
        run.excluded = clock()
        x = np.array(x0, dtype=float)
        for _ in range(count):
            k1 = f(x)
            k2 = f(x + 0.5 * DT * k1)
            k3 = f(x + 0.5 * DT * k2)
            k4 = f(x + DT * k3)
            x = x + DT / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        return out(x)
    return run


def pydy_cart_pendulum():
    """The cart–pendulum in sympy.physics.mechanics (the bob at (s + l sin φ, l cos φ),
    φ from the upright, as nh_sim's declaration, Bloch (1.9.23)), PyDy's Cython
    right-hand side, an RK4 loop on numpy arrays."""
    import sympy.physics.mechanics as me
    from pydy.codegen.ode_function_generators import generate_ode_function
    s, phi, u1, u2 = me.dynamicsymbols('s phi u1 u2')
    force = me.dynamicsymbols('F')
    M, m, l, g = sp.symbols('M m l g')
    N = me.ReferenceFrame('N')
    origin = me.Point('O')
    origin.set_vel(N, 0)
    cart = origin.locatenew('C', s * N.x)
    cart.set_vel(N, u1 * N.x)
    bob = cart.locatenew('P', l * (sp.sin(phi) * N.x + sp.cos(phi) * N.y))
    bob.set_vel(N, u1 * N.x + l * u2 * (sp.cos(phi) * N.x - sp.sin(phi) * N.y))
    kane = me.KanesMethod(N, q_ind=[s, phi], u_ind=[u1, u2],
                          kd_eqs=[s.diff() - u1, phi.diff() - u2])
    kane.kanes_equations([me.Particle('cart', cart, M), me.Particle('bob', bob, m)],
                         [(bob, -m * g * N.y), (cart, force * N.x)])
    rhs = generate_ode_function(kane.forcing_full, [s, phi], [u1, u2], [M, m, l, g],
                                mass_matrix=kane.mass_matrix_full, specifieds=[force],
                                generator='cython')
    sim = shipped_simulation('cart_pendulum_sim')
    p, r = np.array(sim.model.declared_values()), np.zeros(1)
    return rk4(lambda x: rhs(x, 0.0, r, p), sim.state, steps('cart_pendulum_sim'))


def bicycle_on_constraints(model):
    """nh_sim's bicycle state with its pitch on the holonomic constraint."""
    return lambda x: np.concatenate((model.coordinates(x), x[8:]))


def compiled_bicycle():
    """nh_sim's bicycle rates compiled by numba (compiled before timing) in :func:`rk4`."""
    os.environ['NH_SIM_COMPILE'] = '1'
    sim = shipped_simulation('bicycle_sim')
    rates, u = sim.model.compiled_rates(), np.zeros(3)
    rates(sim.state, u)
    return rk4(lambda x: rates(x, u), sim.state, steps('bicycle_sim'),
               out=bicycle_on_constraints(sim.model))


def pydy_bicycle():
    """The bicycle of bench/pydy_bicycle.py (PyDy's Cython right-hand side) in
    :func:`rk4` from the shipped state, mapped to and from nh_sim's; its ``note``: the
    differences to nh_sim at the start (the rates) and at the end, component by
    component, and its integrated pitch off the constraint."""
    import pydy_bicycle as pb
    from nh_sim.mechanics.systems import WHIPPLE_BICYCLE
    from nh_sim.models.bicycle_pitch import PitchSolver
    sim = shipped_simulation('bicycle_sim')
    model = sim.model
    rhs = pb.rhs()
    benchmark = {q.symbol: getattr(model, q.name) for q in WHIPPLE_BICYCLE.parameters}
    p, dtk = np.array(pb.moore_constants(benchmark)), pb.against_dtk(benchmark)
    x0 = pb.from_nh_sim(model, sim.state)
    start = pb.to_nh_sim(rhs(x0, 0.0, p), 0.0) - np.array(model.rates(sim.state, (0,) * 3))
    # (copied: this form of PyDy's rhs, with coordinate_derivatives, returns the one array
    # it allocated when generated, overwritten at every call; kept as k1 … k4 they would
    # all be the last, and RK4 a first-order method: 5e-4 rad off after 2 s)
    run = rk4(lambda x: rhs(x, 0.0, p).copy(), x0, steps('bicycle_sim'),
              out=lambda x: pb.to_nh_sim(x, model.steer_axis_tilt))

    constants = 'not checked (no dtk)' if dtk is None else f'{dtk:.1e} from dtk\'s'

    def note(final, reference):
        off = np.abs(final - reference)
        drift = final[4] - model.coordinates(final)[4]
        height, _ = PitchSolver(**model.parameter_values).residual(final[3], final[5], final[4])
        return (f'bicycle_sim, PyDy against nh_sim interpreted: rates at the start '
                f'{np.max(np.abs(start)):.1e} apart (largest); after '
                f'{DURATIONS["bicycle_sim"]:g} s roll {off[3]:.1e} rad, steer {off[5]:.1e} rad, '
                f'yaw {off[2]:.1e} rad, rear contact ({off[0]:.1e}, {off[1]:.1e}) m, speeds '
                f'{np.max(off[8:]):.1e} rad/s; its pitch, integrated, {drift:.1e} rad off '
                f'the constraint (the front contact {height:.1e} m from the ground); its '
                f'constants from Table 1 {constants} (DynamicistToolKit\'s conversion)')
    run.note = note
    return run


def scipy_dop853(executable: str):
    sim = shipped_simulation(executable)
    rates, u, x0 = sim.model.rates, [0.0] * len(sim.command), sim.state.tolist()

    def run():
        run.excluded = clock()
        duration = DURATIONS[executable]
        solution = solve_ivp(lambda t, x: rates(x.tolist(), u), (0.0, duration), x0,
                             method='DOP853', rtol=1e-10, atol=1e-10)
        run.evaluations = solution.nfev
        return sim.model.constrain('dynamic', duration, solution.y[:, -1], sim.command)
    return run


def main(argv) -> None:
    names = argv or list(DURATIONS)
    print(f'# {platform.node()} {platform.machine()}, Python {platform.python_version()}, '
          f'load average {os.getloadavg()[0]:.1f}; free motion (s: '
          f'{", ".join(f"{n} {d:g}" for n, d in DURATIONS.items() if n in names)}), RK4 at '
          f'{DT * 1e3:g} ms unless said; CPU time, the least of {REPEATS}')
    print('| system | stepper | RK4 steps per CPU s | sim s per CPU s | final state: '
          'largest difference to nh_sim interpreted |')
    print('|---|---|---|---|---|')
    notes = []
    for name in names:
        integrator = shipped_simulation(name).integrator
        runs = [('nh_sim interpreted', lambda: nh_sim(name, False))]
        if name == 'bicycle_sim':  # (its Simulation steps interpreted)
            runs.append(('nh_sim compiled rates (numba), RK4 loop', compiled_bicycle))
        else:
            runs += [('nh_sim compiled', lambda: nh_sim(name, True)),
                     ('sympy lambdify (cse) + numba loop', lambda: lambdified(name))]
        if integrator != 'rk4':
            compiles = name != 'bicycle_sim'
            runs.append((f'nh_sim {"compiled" if compiles else "interpreted"}, its shipped '
                         f'{integrator} (steps: not RK4)',
                         lambda: nh_sim(name, compiles, shipped=True)))
        pydy = {'cart_pendulum_sim': pydy_cart_pendulum, 'bicycle_sim': pydy_bicycle}
        if name in pydy:
            runs.append(('PyDy 0.9.4, Cython rhs, RK4 loop', pydy[name]))
        runs.append(('scipy solve_ivp DOP853 1e-10 (evaluations / 4)',
                     lambda: scipy_dop853(name)))
        reference = None
        for label, make in runs:
            try:
                run = make()
            except ImportError as error:
                print(f'| {name} | {label} | skipped: {error} | | |', flush=True)
                continue
            seconds, final = timed_after_setup(run)
            count = getattr(run, 'evaluations', 4 * steps(name)) / 4
            reference = final if reference is None else reference
            rate = '' if 'not RK4' in label else f'{count / seconds:,.0f}'
            print(f'| {name} | {label} | {rate} | {DURATIONS[name] / seconds:,.0f} '
                  f'| {np.max(np.abs(final - reference)):.1e} |', flush=True)
            if hasattr(run, 'note'):
                notes.append(run.note(final, reference))
    for note in notes:
        print(f'\n{note}')


if __name__ == '__main__':
    main(sys.argv[1:])
