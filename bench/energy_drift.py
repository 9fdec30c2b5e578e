"""Energy error of RK4 and the discrete Lagrange–d'Alembert integrator (DLA).

1. The nonholonomic particle (McLachlan & Perlmutter 2006): q = (x, y, z),
   L = ½|q'|² − ½|q|², constraint z' = y x'; h = 0.1, 20 000 steps.
2. Free motion of the Chaplygin sleigh and the vertical disk models, ``--steps``
   steps (default 10⁶) at dt = 1 ms.
Every row gives the largest relative energy error over the run and the cost of
a DLA step as a ratio to an RK4 step measured in the same run.

    ./dev bench energy_drift [--steps N]
"""

from __future__ import annotations

import argparse
import platform
import time

import numpy as np

from nh_sim.discrete_mechanics import DiscreteLagrangeDalembert, LagrangianForm
from nh_sim.integrators import rk4_step
from nh_sim.models import ChaplyginSleigh, VerticalDisk
from nh_sim.simulation import Simulation


class NonholonomicParticle(LagrangianForm):
    """L = ½|q'|² − ½|q|² with z' = y x' (Bloch; McLachlan & Perlmutter 2006)."""

    def configuration(self, x):
        return x[:3], x[3:]

    def state_from(self, q, q_dot):
        return np.concatenate([q, q_dot])

    def mass_matrix(self, q):
        return np.eye(3)

    def velocity_force(self, q, q_dot):
        return -np.asarray(q)

    def constraint_matrix(self, q):
        return np.array([[-q[1], 0.0, 1.0]])

    def generalised_forces(self, q, u):
        return np.zeros(3)

    def rhs(self, t, x, u):
        """q'' = −q + Aᵀλ with λ from A q'' + (dA/dt) q' = 0."""
        q, v = x[:3], x[3:]
        a = np.array([-q[1], 0.0, 1.0])
        lam = (a @ q + v[1] * v[0]) / (a @ a)
        return np.concatenate([v, -q + lam * a])

    @staticmethod
    def energy(x):
        return 0.5 * (x[3:] @ x[3:] + x[:3] @ x[:3])


def particle_rows(steps: int, h: float):
    particle = NonholonomicParticle()
    x0 = np.array([0.5, 0.5, 0.0, 0.8, 0.0, 0.4])  # z' = y x' holds
    energy0 = particle.energy(x0)
    x, worst_rk4 = x0.copy(), 0.0
    start = time.perf_counter()
    for _ in range(steps):
        x = rk4_step(particle.rhs, 0.0, x, None, h)
        worst_rk4 = max(worst_rk4, abs(particle.energy(x) / energy0 - 1))
    rk4_cost = (time.perf_counter() - start) / steps
    dla = DiscreteLagrangeDalembert(particle, h)
    q, p = dla.start(x0)
    worst_dla = 0.0
    start = time.perf_counter()
    for _ in range(steps):
        q, p = dla.step(q, p, None)
        worst_dla = max(worst_dla, abs(particle.energy(np.concatenate([q, p])) / energy0 - 1))
    dla_cost = (time.perf_counter() - start) / steps
    return ('nonholonomic particle', h, steps, worst_rk4, worst_dla, dla_cost / rk4_cost)


def model_row(name, model, x0, steps, dt=1e-3):
    errors, costs = {}, {}
    for integrator in ('rk4', 'dla'):
        sim = Simulation(model, 'dynamic', dt, x0, integrator)
        energy0 = model.energy(sim.state)
        worst, start = 0.0, time.perf_counter()
        for k in range(steps):
            sim.step()
            if k % 100 == 0:
                worst = max(worst, abs(model.energy(sim.state) / energy0 - 1))
        costs[integrator] = (time.perf_counter() - start) / steps
        errors[integrator] = worst
    return (name, dt, steps, errors['rk4'], errors['dla'], costs['dla'] / costs['rk4'])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--steps', type=int, default=1_000_000)
    args = parser.parse_args()
    print(f'# {platform.node()} {platform.machine()}, Python {platform.python_version()}')
    print('| system | h (s) | steps | RK4 max rel. energy error | DLA max rel. energy error '
          '| DLA step cost / RK4 step cost |')
    print('|---|---|---|---|---|---|')
    rows = [particle_rows(20_000, 0.1),
            model_row('Chaplygin sleigh (free)', ChaplyginSleigh(), [0, 0, 0, -0.5, 1.5],
                      args.steps),
            model_row('vertical disk (free)', VerticalDisk(), [0, 0, 0, 0, 1.0, 3.0],
                      args.steps)]
    for name, h, steps, rk4, dla, ratio in rows:
        print(f'| {name} | {h:g} | {steps} | {rk4:.2e} | {dla:.2e} | {ratio:.1f} |')


if __name__ == '__main__':
    main()
