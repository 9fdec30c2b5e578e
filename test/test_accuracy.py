"""Each simulator's shipped accuracy (README, "Integrators"): the published trajectory of
its shipped config (config/<simulator>.yaml, its integrator and tolerance or dt; no input)
over the demo horizon stays within the documented error of scipy's DOP853 at
rtol = atol = 1e-12 (bench/accuracy.py measures the whole table); a simulator that ships
DOP853 itself (the rattleback) is judged against scipy's at 1e-13, a reference ten times
tighter than it, so that the two runs' errors do not cancel."""

import numpy as np
import pytest

from nh_sim.simulation import ERROR_CONTROLLED
from shipped import HORIZON, REFERENCE_TOLERANCE, published, reference, shipped_simulation

VAKONOMIC = dict(principle='vakonomic', initial_state=[0.0, 0.0, 0.3, 0.0, 0.0, 0.0, 0.0])
# (simulator, parameters over the shipped ones, horizon, documented error): the largest
# deviation of any state variable at any publish instant
SHIPPED_ACCURACY = [
    ('disk_sim', {}, HORIZON, 1e-12),
    ('disk_sim', dict(mode='dynamic', initial_state=[0.0, 0.0, 0.0, 0.0, 1.0, 3.0]),
     HORIZON, 1e-11),
    ('sleigh_sim', {}, HORIZON, 2e-11),
    ('roller_racer_sim', {}, HORIZON, 3e-11),
    ('unicycle_rotor_sim', {}, HORIZON, 2e-10),
    ('cart_pendulum_sim', {}, HORIZON, 3e-10),
    ('satellite_sim', {}, HORIZON, 5e-11),
    ('falling_disk_sim', {}, HORIZON, 2e-10),
    ('knife_edge_sim', {}, HORIZON, 2e-11),
    ('knife_edge_sim', VAKONOMIC, HORIZON, 3.0),  # rk4: φ' off by 1.2 rad/s at 10 s
    ('toda_sim', {}, HORIZON, 3e-11),
    ('rigid_body_sim', {}, HORIZON, 2e-11),
    ('rattleback_sim', {}, HORIZON, 1e-6),  # dop853 at 1e-11 (issue 20: 1e-6 over 10 s)
    ('ball_sim', {}, HORIZON, 2e-12),
    ('heisenberg_sim', {}, HORIZON, 2e-13),
    ('bicycle_sim', {}, HORIZON, 3e-10),
]
# the reference's tolerance where 1e-12 is not tighter than the simulator's own DOP853
TIGHTER = {'rattleback_sim': 1e-13, 'ball_sim': 1e-13}


@pytest.mark.parametrize('executable, overrides, horizon, documented', SHIPPED_ACCURACY,
                         ids=[f'{c[0]}{"-" + "-".join(c[1]) if c[1] else ""}'
                              for c in SHIPPED_ACCURACY])
def test_the_shipped_config_is_within_its_documented_error(executable, overrides, horizon,
                                                           documented):
    sim, times, states = published(executable, horizon, **overrides)
    truth = reference(shipped_simulation(executable, **overrides), times,
                      TIGHTER.get(executable, REFERENCE_TOLERANCE))
    error = float(np.max(np.abs(states - truth)))
    print(f'{executable} {overrides or ""}: {sim.integrator} '
          f'{sim.tolerance if sim.integrator in ERROR_CONTROLLED else sim.dt}, largest error '
          f'over {horizon:g} s {error:.2e} (documented {documented:.0e})')
    assert sim.fault is None and error <= documented


ONE_MODEL = sorted({c[0] for c in SHIPPED_ACCURACY})


@pytest.mark.parametrize('executable', ONE_MODEL)
def test_every_integrator_runs_every_shipped_config_to_the_same_motion(executable):
    """rk4, dopri5 and dop853 (and dla where the model has it) over 1 s of each shipped
    config: no fault, and the same published motion within the coarsest's error (RK4 at
    1 ms: 1e-6; dla, of second order: 1e-4; the rattleback's rattling: 1e-3).
    heisenberg_sim's dopri5 was a fault at every step until its pair was written for its
    six-long state."""
    runs = {}
    for integrator in ('rk4', 'dopri5', 'dop853', 'dla'):
        try:
            sim, _, states = published(executable, 1.0, integrator=integrator,
                                       tolerance=[1e-10, 1e-10])
        except ValueError as error:  # dla: the model has no Lagrangian form
            assert integrator == 'dla' and 'dla integrator' in str(error), error
            continue
        assert sim.fault is None, (integrator, sim.fault)
        runs[integrator] = states
    for integrator, states in runs.items():
        bound = 1e-3 if executable == 'rattleback_sim' else 1e-4 if integrator == 'dla' \
            else 1e-6  # dla: second order, at dt = 1 ms
        assert np.max(np.abs(states - runs['dop853'])) <= bound, integrator
