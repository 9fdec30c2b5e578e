"""Region of attraction of the cart–pendulum laws at the same effort limit.

For each effort limit, the largest initial angle φ0 (from rest, s0 = 0) from
which the pendulum is caught (|φ| < 0.01 rad and |s| < 0.05 m after 20 s), found by
bisection, for the controlled Lagrangian (``full``, the stabiliser's defaults)
and the LQR baseline, sampled at 100 Hz as the stabiliser node runs. The last
column is the ratio controlled-Lagrangian / LQR (the reference of the run).

    ./dev bench region_of_attraction
"""

from __future__ import annotations

import math
import platform
import time

from nh_sim.control.closed_loop import run_closed_loop
from nh_sim.models import CartPendulum
from nh_sim.nodes.stabiliser_node import SPECS, make_law

DEFAULTS = {spec.name: spec.default for spec in SPECS}


def caught(model, law, phi0, limit) -> bool:
    _, states, _ = run_closed_loop(model, law, [0.0, phi0, 0.0, 0.0], 20.0, dt=2e-3,
                                   max_effort=limit, every=100)
    s, phi = states[-1, 0], math.remainder(states[-1, 1], 2 * math.pi)
    return abs(phi) < 0.01 and abs(s) < 0.05


def largest_caught(model, law, limit, high=1.5, steps=10) -> float:
    low = 0.0
    for _ in range(steps):
        middle = 0.5 * (low + high)
        low, high = (middle, high) if caught(model, law, middle, limit) else (low, middle)
    return low


def main() -> None:
    model = CartPendulum()
    laws = {name: make_law(model, DEFAULTS | {'system': 'cart_pendulum', 'law': name})
            for name in ('full', 'lqr')}
    print(f'# {platform.node()} {platform.processor() or platform.machine()}, '
          f'Python {platform.python_version()}')
    print(f'# cart_mass {model.cart_mass} kg, pendulum_mass {model.pendulum_mass} kg, '
          f'length {model.length} m; full: kappa {DEFAULTS["kappa"]}, rho {DEFAULTS["rho"]}, '
          f'epsilon {DEFAULTS["epsilon"]}, damping {DEFAULTS["damping"]} '
          f'(domain |phi| < {laws["full"].max_angle:.3f} rad)')
    print('| max effort (N) | controlled Lagrangian phi0 (rad) | LQR phi0 (rad) | ratio |')
    print('|---|---|---|---|')
    start = time.perf_counter()
    for limit in (2.0, 5.0, 10.0, 20.0, 50.0):
        full = largest_caught(model, laws['full'], limit)
        lqr = largest_caught(model, laws['lqr'], limit)
        print(f'| {limit:g} | {full:.3f} | {lqr:.3f} | {full / lqr:.2f} |')
    print(f'# {time.perf_counter() - start:.1f} s')


if __name__ == '__main__':
    main()
