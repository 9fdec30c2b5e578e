"""Every executable started the ways users start it: with no flags, and with its shipped
config file and use_sim_time:=true (the shipped files set publish_clock, so the
simulators are the clock of every node started with them). Each must come up, publish its
status on /diagnostics, and stop cleanly on Ctrl-C (exit 0). Started with no flags, each
answers its parameter services with exactly the rows its node declares when built
in-process (the rows of its docs page: test_docs).

The executables of one way are started together, each in a namespace of its own
(the shipped files are keyed /**/<executable>, so they apply there too), from a
temporary working directory (the recorder writes its default file there).
"""

import pytest
from diagnostic_msgs.msg import DiagnosticArray

from nh_sim.main import SIMULATORS
from nh_sim.nodes import interface
from rosutil import REPO, NodeProcess, assert_declare, diagnostics_of, stop_all

EXECUTABLES = sorted(SIMULATORS) + ['fleet_sim', 'planner', 'stabiliser', 'recorder',
                                    'declared_sim', 'gait_planner']
REQUIRED = {'declared_sim': ['-p', 'system_file:=vertical_disk.yaml']}  # no default system
WAYS = {
    'no flags': lambda executable: [],
    'shipped config on sim time': lambda executable: [
        '--params-file', str(REPO / 'config' / f'{executable}.yaml'), '-p', 'use_sim_time:=true'],
}


@pytest.mark.parametrize('way', WAYS)
def test_every_executable_starts_as_users_start_it(module_probe, tmp_path, way):
    diagnostics = module_probe.listen(DiagnosticArray, '/diagnostics')
    namespace = {e: f'/test_start_{way.replace(" ", "_")}_{e}' for e in EXECUTABLES}
    declared = {f'{namespace[e]}/{e}': [vars(p) for p in interface.interface(e).parameters]
                for e in EXECUTABLES if e not in REQUIRED} if way == 'no flags' else {}
    processes = {e: NodeProcess(e, '-r', f'__ns:={namespace[e]}', *WAYS[way](e), cwd=tmp_path)
                 for e in EXECUTABLES}
    try:
        if way == 'no flags':  # a declared system needs its file: one line, exit 2
            refused = processes.pop('declared_sim')
            try:
                refused.process.wait(30)
            finally:
                code = refused.stop()
            assert code == 2 and 'system_file' in refused.output(), refused.output()
        module_probe.wait_for(
            lambda: all(diagnostics_of(diagnostics, f'{namespace[e]}/') for e in processes)
            or not all(p.running() for p in processes.values()), 60.0,
            f'diagnostics from every executable started with {way}')
        exited = {e: p.process.returncode for e, p in processes.items() if not p.running()}
        assert not exited, {e: processes[e].output()[-1500:] for e in exited}
        silent = [e for e in processes if not diagnostics_of(diagnostics, f'{namespace[e]}/')]
        assert not silent, {e: processes[e].output()[-1500:] for e in silent}
        warned = {e: w for e in processes  # a shipped file names only what the node has
                  if (w := diagnostics_of(diagnostics, f'{namespace[e]}/')['warnings'])}
        assert not warned, warned
        assert_declare(module_probe, declared)  # built before the processes took the CPU
    finally:
        codes = dict(zip(processes, stop_all(processes.values())))
    failed = {e: (code, processes[e].output()[-2500:]) for e, code in codes.items() if code}
    assert not failed, failed
