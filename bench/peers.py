"""nh_sim's stepping beside its peers, on the same systems from the same states (issue 29).

For each system, 10 s of free motion from its shipped config's initial state, by:
- nh_sim, ``Simulation`` RK4 at 1 ms a publish period an ``advance`` (as the node steps),
  interpreted and compiled (nh_sim.compiled);
- sympy ``lambdify`` (``math``, ``cse=True``: without it the rattleback's expressions do
  not compile in 10 minutes) of the same derived equations (nh_sim.mechanics.derive) in an
  RK4 loop at 1 ms, both compiled by numba (``njit``; compiling excluded);
- where the shipped integrator is not RK4 (the rattleback's DOP853), nh_sim compiled
  with it, the shipped tolerance;
- PyDy 0.9.4 (the cart–pendulum only: the system written in sympy.physics.mechanics,
  ``KanesMethod``, the Cython right-hand side of ``generate_ode_function``) in an RK4
  loop at 1 ms on numpy arrays, the way a PyDy user steps it; skipped, with the
  reason, where PyDy or Cython does not import (a bench-only dependency: ``pip install
  pydy==0.9.4 cython``, a C compiler);
- scipy ``solve_ivp`` (DOP853, rtol = atol = 1e-10) on nh_sim's generated rates.
Each reports RK4 steps (or rate evaluations / 4, for solve_ivp) per CPU second, the least
time of 3 runs, and the final state's largest difference to nh_sim's interpreted RK4 (the
same method and step: rounding only, or solve_ivp's and RK4's errors).

    ./dev bench peers [cart_pendulum_sim|rattleback_sim ...]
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

DT, DURATION, PERIOD = 1e-3, 10.0, 20  # s, s, steps an advance (50 Hz)
STEPS = round(DURATION / DT)
REPEATS = 3
clock = time.process_time
DECLARATIONS = {'cart_pendulum_sim': 'CART_PENDULUM', 'rattleback_sim': 'RATTLEBACK'}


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
        for _ in range(round(DURATION / (period * sim.dt))):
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
        return loop(x0, p, STEPS)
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
    p, r, x0 = np.array(sim.model.declared_values()), np.zeros(1), sim.state

    def run():
        run.excluded = clock()
        x, t = x0.copy(), 0.0
        for _ in range(STEPS):
            k1 = rhs(x, t, r, p)
            k2 = rhs(x + 0.5 * DT * k1, t, r, p)
            k3 = rhs(x + 0.5 * DT * k2, t, r, p)
            k4 = rhs(x + DT * k3, t, r, p)
            x = x + DT / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        return x
    return run


def scipy_dop853(executable: str):
    sim = shipped_simulation(executable)
    rates, u, x0 = sim.model.rates, [0.0] * len(sim.command), sim.state.tolist()

    def run():
        run.excluded = clock()
        solution = solve_ivp(lambda t, x: rates(x.tolist(), u), (0.0, DURATION), x0,
                             method='DOP853', rtol=1e-10, atol=1e-10)
        run.evaluations = solution.nfev
        return sim.model.constrain('dynamic', DURATION, solution.y[:, -1], sim.command)
    return run


def main(argv) -> None:
    names = argv or list(DECLARATIONS)
    print(f'# {platform.node()} {platform.machine()}, Python {platform.python_version()}, '
          f'load average {os.getloadavg()[0]:.1f}; {DURATION:g} s of free motion, RK4 at '
          f'{DT * 1e3:g} ms unless said; CPU time, the least of {REPEATS}')
    print('| system | stepper | RK4 steps per CPU s | sim s per CPU s | final state: '
          'largest difference to nh_sim interpreted |')
    print('|---|---|---|---|---|')
    for name in names:
        integrator = shipped_simulation(name).integrator
        runs = [('nh_sim interpreted', nh_sim(name, False)),
                ('nh_sim compiled', nh_sim(name, True)),
                ('sympy lambdify (cse) + numba loop', lambda: lambdified(name))]
        if integrator != 'rk4':
            runs.append((f'nh_sim compiled, its shipped {integrator} (steps: not RK4)',
                         nh_sim(name, True, shipped=True)))
        if name == 'cart_pendulum_sim':
            runs.append(('PyDy 0.9.4, Cython rhs, RK4 loop', pydy_cart_pendulum))
        runs.append(('scipy solve_ivp DOP853 1e-10 (evaluations / 4)',
                     lambda: scipy_dop853(name)))
        reference = None
        for label, make in runs:
            try:
                run = make if label.startswith('nh_sim') else make()
            except ImportError as error:
                print(f'| {name} | {label} | skipped: {error} | | |', flush=True)
                continue
            seconds, final = timed_after_setup(run)
            steps = getattr(run, 'evaluations', 4 * STEPS) / 4
            reference = final if reference is None else reference
            rate = '' if 'not RK4' in label else f'{steps / seconds:,.0f}'
            print(f'| {name} | {label} | {rate} | {DURATION / seconds:,.0f} '
                  f'| {np.max(np.abs(final - reference)):.1e} |', flush=True)


if __name__ == '__main__':
    main(sys.argv[1:])
