"""The compiled path (nh_sim.compiled, issue 29): the same trajectories as the interpreted
one, bitwise, for every shipped simulator; the same faults; a node stepping by machine
code publishes what an interpreted one does; no on-disk cache is ever loaded.

The rest of the suite runs interpreted (conftest sets ``NH_SIM_COMPILE=0``); this module
turns compiling on where it checks it. Skipped without numba (the ``fast`` extra).
"""

import math
import pickle
from pathlib import Path

import numpy as np
import pytest

from nh_sim.fleet import FleetSimulation
from nh_sim.main import SIMULATORS
from nh_sim.models import ChaplyginSleigh, VerticalDisk
from nh_sim.simulation import Simulation
from rosutil import REPO, NodeProcess, diagnostics_of, stop_all
from shipped import HORIZON, shipped_simulation, shipped_values

numba = pytest.importorskip('numba')

# the models whose steps are generated fused ones that steps_freely or a compiled pair
# covers (the others step interpreted either way: the hand-written rigid body, kinematic
# and shape modes)
COMPILED = {'ball_sim', 'cart_pendulum_sim', 'falling_disk_sim', 'knife_edge_sim',
            'rattleback_sim', 'satellite_sim', 'sleigh_sim', 'toda_sim', 'unicycle_rotor_sim'}
SINGLE = sorted(set(SIMULATORS) - {'fleet_sim', 'declared_sim'})


@pytest.fixture
def compiling(monkeypatch):
    monkeypatch.setenv('NH_SIM_COMPILE', '1')


def published_states(sim: Simulation, executable: str) -> np.ndarray:
    """The states at every publish instant over the demo horizon, stepped as the node
    steps (one ``advance`` a publish period)."""
    period = max(1, round(1.0 / (shipped_values(executable)['publish_rate'] * sim.dt)))
    states = []
    for _ in range(round(HORIZON / (period * sim.dt))):
        sim.advance(period)
        states.append(sim.state.copy())
    assert sim.fault is None, sim.fault
    return np.array(states)


@pytest.mark.parametrize('executable', SINGLE)
def test_every_shipped_demo_is_bitwise_the_same_compiled(compiling, executable):
    sim = shipped_simulation(executable).compile()
    if executable not in COMPILED:  # it steps interpreted either way: one path, no pair
        assert sim.stepping == 'interpreted'
        return
    assert sim.stepping == 'compiled'
    interpreted = published_states(shipped_simulation(executable), executable)
    compiled = published_states(sim, executable)
    assert np.array_equal(compiled, interpreted), \
        np.max(np.abs(compiled - interpreted) / np.maximum(np.abs(interpreted), 1e-300))


def compiled_in_the_background(sim: Simulation, executable: str, change=None) -> list:
    """(stepping, state) at each publish instant over the demo horizon of ``sim`` compiled
    in the background: five periods while it compiles (``change(sim)`` after the second),
    then, once the compile ended (waited for between two periods, as a node's ticks go on
    meanwhile), the rest."""
    period = max(1, round(1.0 / (shipped_values(executable)['publish_rate'] * sim.dt)))
    sim.compile(wait=False)
    rows = []
    for k in range(round(HORIZON / (period * sim.dt))):
        if k == 2 and change is not None:
            change(sim)
        if k == 5:
            while sim.stepping == 'compiling':
                sim._pending[1].wait(0.1)
        rows.append((sim.stepping, sim.state))
        sim.advance(period)
    return rows


@pytest.mark.parametrize('executable', ['sleigh_sim', 'cart_pendulum_sim', 'satellite_sim'])
def test_a_compile_in_the_background_is_taken_between_steps_bitwise_the_same(
        compiling, executable):
    """A simulator node compiles its steps in the background and steps interpreted
    meanwhile (Simulation.compile(wait=False)): the compiled steps are taken between two
    steps, the trajectory bitwise the interpreted one across the switch (the sleigh's
    dopri5 control carried on, the cart–pendulum's RK4 period loop, the satellite's
    projection in the loop)."""
    rows = compiled_in_the_background(shipped_simulation(executable), executable)
    steppings = [stepping for stepping, _ in rows]
    assert steppings[:5] == ['compiling'] * 5 and set(steppings[5:]) == {'compiled'}
    interpreted = published_states(shipped_simulation(executable), executable)
    assert np.array_equal(np.array([state for _, state in rows[1:]]), interpreted[:-1])


def test_a_parameter_change_while_compiling_compiles_the_new_model(compiling):
    """A model changed while its steps compile in the background (a node's parameter
    change) is stepped interpreted at once and compiled anew: the earlier compile, of the
    earlier parameters, is never taken."""
    def heavier(sim):
        sim.model = ChaplyginSleigh(mass=2.5)
    rows = compiled_in_the_background(shipped_simulation('sleigh_sim'), 'sleigh_sim', heavier)
    assert rows[-1][0] == 'compiled'
    reference = shipped_simulation('sleigh_sim')
    period = max(1, round(1.0 / (shipped_values('sleigh_sim')['publish_rate'] * reference.dt)))
    states = []
    for k in range(len(rows) - 1):
        if k == 2:
            heavier(reference)
        reference.advance(period)
        states.append(reference.state)
    assert np.array_equal(np.array([state for _, state in rows[1:]]), np.array(states))
    assert not np.array_equal(np.array(states), published_states(
        shipped_simulation('sleigh_sim'), 'sleigh_sim')[:-1])  # (the change shows)


def test_nh_sim_compile_0_keeps_the_interpreted_steps(monkeypatch):
    monkeypatch.setenv('NH_SIM_COMPILE', '0')
    sim = shipped_simulation('sleigh_sim').compile()
    assert sim.stepping == 'interpreted'


@pytest.mark.parametrize('integrator', ['rk4', 'dopri5'])
def test_a_blow_up_is_the_same_fault_compiled(compiling, integrator):
    """A state that overflows within a few steps (the sleigh's ω² at ω = 1e154): the
    compiled step that ends non-finite is taken again interpreted, so the fault, the
    frozen state and the step it happens at are the interpreted ones."""
    results = []
    for compile_ in (False, True):
        sim = Simulation(ChaplyginSleigh(), 'dynamic', 0.02 if integrator == 'dopri5'
                         else 0.001, [0.0, 0.0, 0.0, 1.0, 1e154], integrator, (1e-3, 1e-3))
        if compile_:
            sim.compile()
            assert sim.stepping == 'compiled'
        for _ in range(50):
            sim.advance(5)
        results.append((sim.fault, sim.state.tolist(), sim.steps))
    assert results[0][0] is not None and results[0] == results[1]


@pytest.mark.parametrize('model', [VerticalDisk(), ChaplyginSleigh()],
                         ids=lambda model: type(model).__name__)
def test_a_fleet_steps_bitwise_the_same_compiled(compiling, model):
    """fleet_sim's batch (FleetSimulation, a period of steps in one call): 40 vehicles
    from random states under random efforts, one of them overflowing within the run
    (frozen, the others going on), compiled and interpreted."""
    rng = np.random.default_rng(3)
    starts = rng.normal(size=(40, len(model.state_names)))
    efforts = rng.normal(size=(len(model.input_names), 40))
    starts[7, -1], efforts[-1, 7] = 1e154, 1e308  # the sleigh's ω², the disk's θ' overflow
    runs = []
    for compile_ in (False, True):
        fleet = FleetSimulation(model, 'dynamic', 1e-3, starts)
        fleet.commands = efforts.copy()
        if compile_:
            assert fleet.compile().stepping == 'compiled'
        states = []
        for _ in range(25):
            fleet.advance(20)
            states.append(fleet.states.copy())
        runs.append((np.array(states), fleet.faults))
    (interpreted, faults), (compiled, compiled_faults) = runs
    assert faults == compiled_faults and sum(f is not None for f in faults) == 1
    assert np.array_equal(compiled, interpreted)
    assert not np.array_equal(interpreted[0], interpreted[-1])


def payload(marker):
    """Pickled bytes whose loading creates the file ``marker`` (as a planted cache would
    run its code)."""
    class Plant:
        def __reduce__(self):
            return open, (str(marker), 'w')
    return pickle.dumps(Plant())


def dispatchers(sim: Simulation) -> list:
    """The compiled functions ``sim`` steps by."""
    control = getattr(sim, '_control', None)
    found = [sim._steps, sim._stepper, getattr(control, '_pair', None),
             getattr(control, '_cover', None)]
    return [f for f in found if isinstance(f, numba.core.registry.CPUDispatcher)]


def test_a_planted_numba_cache_is_never_loaded(compiling, monkeypatch, tmp_path):
    """Compiled code is never read from disk: a pickle planted where numba's cache would
    look for each compiled function (NUMBA_CACHE_DIR, numba's own index name for it) is
    not loaded, and no cache is written. The same plant does run under ``cache=True``
    (the positive control: the attack is real)."""
    from numba.core import config
    from numba.core.caching import FunctionCache
    monkeypatch.setattr(config, 'CACHE_DIR', str(tmp_path / 'numba'))
    marker = tmp_path / 'loaded'
    for executable in ('sleigh_sim', 'cart_pendulum_sim'):  # dopri5; rk4
        functions = dispatchers(shipped_simulation(executable).compile())
        assert len(functions) == 2
        for function in functions:
            index = Path(FunctionCache(function.py_func)._cache_file._index_path)
            index.parent.mkdir(parents=True, exist_ok=True)
            index.write_bytes(payload(marker))
        planted = sorted((tmp_path / 'numba').rglob('*'))
        sim = shipped_simulation(executable).compile()
        start = sim.state.copy()
        sim.advance(100)
        assert not marker.exists(), 'a planted cache was loaded'
        assert sorted((tmp_path / 'numba').rglob('*')) == planted  # nothing written
        assert not np.array_equal(sim.state, start)
    steps = sim._steps  # the cart–pendulum's period loop, cached as numba would
    numba.njit(cache=True)(steps.py_func)(0, sim.dt, tuple(start), sim._inputs, 1)
    assert marker.exists()


@pytest.fixture(scope='module')
def sleighs():
    """Two paused sleigh_sim nodes from the shipped config (dopri5: the compiled pair and
    loop over an interval), one stepping compiled, one interpreted (one pair: the fixed
    steps' loop compiled is the in-process tests' above, the node's path is the same)."""
    import os
    processes, before = {}, os.environ['NH_SIM_COMPILE']
    for stepping, flag in (('compiled', '1'), ('interpreted', '0')):
        os.environ['NH_SIM_COMPILE'] = flag  # inherited by the process only
        try:
            processes[stepping] = NodeProcess(
                'sleigh_sim', '--params-file', str(REPO / 'config/sleigh_sim.yaml'),
                '-r', f'__ns:=/test_{stepping}', '-p', 'paused:=true')
        finally:
            os.environ['NH_SIM_COMPILE'] = before
    yield processes
    codes = stop_all(processes.values())
    assert codes == [0] * len(codes), codes


def test_a_node_stepping_compiled_publishes_what_an_interpreted_one_does(sleighs, probe):
    from diagnostic_msgs.msg import DiagnosticArray
    from nav_msgs.msg import Odometry
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    published = {}
    for stepping in ('compiled', 'interpreted'):
        process, ns = sleighs[stepping], f'/test_{stepping}'
        topics = [f'{ns}/odom']  # (the sleigh has no joints)
        probe.listen(Odometry, topics[0])
        probe.wait_for(lambda: (diagnostics_of(diagnostics, f'{ns}/') or {}).get('stepping')
                       == stepping or not process.running(), 120,
                       f'{ns} stepping {stepping}')  # (compiled: after the background compile)
        assert process.running(), process.output()
        published[stepping] = {}
        for _ in range(25):
            odom, = probe.step(f'{ns}/sleigh_sim', topics).values()
            published[stepping][odom.header.stamp.sec, odom.header.stamp.nanosec] = (
                *[getattr(odom.pose.pose.position, a) for a in 'xyz'],
                *[getattr(odom.pose.pose.orientation, a) for a in 'wxyz'],
                *[getattr(odom.twist.twist.linear, a) for a in 'xyz'],
                *[getattr(odom.twist.twist.angular, a) for a in 'xyz'])
    compiled, interpreted = published['compiled'], published['interpreted']
    stamps = sorted(set(compiled) & set(interpreted))  # (the first step's message may
    assert len(stamps) >= 24                           # be the one before it)
    assert all(math.isfinite(v) for row in compiled.values() for v in row)
    assert len({compiled[s] for s in stamps}) == len(stamps)  # it moves: a new state a step
    assert [compiled[s] for s in stamps] == [interpreted[s] for s in stamps]
