"""The stabiliser holds bicycle_sim free-running at 1× real time (no lock-step) from a
0.1 rad roll at 2 and at 8 m/s, outside the self-stable band, or says why it cannot.

Free-running, an answer comes into force as late as the stabiliser is (its lateness, in
simulation time); the law holds while that stays below its delay margin (0.08 s at
2 m/s, 0.92 s at 8 m/s at 50 Hz: nh_sim.control.delay_margin, reported in
/diagnostics at ``bicycle_speed``). Oracle: after 8 s the roll is below 1e-3 rad, unless
the stabiliser reported in /diagnostics that it was falling behind (an answer of its last
ten later than half the margin, a WARN; their mean above the margin, an ERROR) or an
answer later than the margin (its peak_lateness): on a
loaded machine that is the measured reason, printed with the lateness. A bicycle lost
while every answer came within the margin fails.
"""

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from sensor_msgs.msg import JointState

from nh_sim.models.bicycle import WhippleBicycle
from rosutil import REPO, NodeProcess, diagnostics_of, recent_diagnostics, stamp_seconds

RUNS = {2.0: '/test_free_bicycle_slow', 8.0: '/test_free_bicycle_fast'}
HORIZON = 10.0  # s of stamps


@pytest.fixture(scope='module')
def pairs():
    """A stabiliser (its delay margin at the run's speed) and a paused, free-running
    bicycle_sim at 1× in each namespace."""
    processes = []
    for speed, ns in RUNS.items():
        x0 = np.zeros(11)
        x0[3], x0[10] = 0.1, speed / WhippleBicycle().rear_wheel_radius
        processes += [NodeProcess('stabiliser', '--params-file',
                                  str(REPO / 'config/stabiliser_bicycle.yaml'), '-r',
                                  f'__ns:={ns}', '-p', f'bicycle_speed:={speed}'),
                      NodeProcess('bicycle_sim', '--params-file',
                                  str(REPO / 'config/bicycle_sim.yaml'), '-r', f'__ns:={ns}',
                                  '-p', 'lockstep:=false', '-p', 'real_time_factor:=1.0',
                                  '-p', 'paused:=true', '-p', f'initial_state:={x0.tolist()}')]
    yield processes
    codes = [p.stop() for p in processes]
    assert all(code == 0 for code in codes), [p.output()[-2000:] for p in processes]


def test_the_stabiliser_holds_the_free_running_bicycle_or_says_it_falls_behind(pairs, probe):
    diagnostics = probe.record(DiagnosticArray, '/diagnostics')
    joints = {}
    for ns in RUNS.values():
        joints[ns] = probe.record(JointState, f'{ns}/joint_states')
        probe.wait_for(lambda: (r := diagnostics_of(diagnostics, f'{ns}/stabiliser'))
                       and r['plant_source'].startswith('from'), 120.0,
                       f'the plant of {ns}')  # the loop measured, not the start-up
    for ns in RUNS.values():
        assert probe.set_parameters(f'{ns}/bicycle_sim', paused=False)[0].successful
    for speed, ns in RUNS.items():
        probe.wait_for(lambda: joints[ns] and stamp_seconds(joints[ns][-1]) >= HORIZON,
                       120.0, f'{HORIZON} s of {ns}', progress=lambda: len(joints[ns]))
        seen = len(diagnostics)
        report = probe.wait_for(lambda: diagnostics_of(diagnostics[seen:], f'{ns}/stabiliser'),
                                30.0, f'a report of {ns} after the run')
        times = np.array([stamp_seconds(j) for j in joints[ns]])
        roll = np.array([j.position[3] for j in joints[ns]])
        late = float(np.max(np.abs(roll[times >= HORIZON - 2.0])))
        behind = [r['_message'] for r in recent_diagnostics(diagnostics, f'{ns}/stabiliser',
                                                            len(diagnostics))
                  if 'falling behind' in r['_message']]
        print(f'{ns} ({speed} m/s, free-running at 1x): |roll| after {HORIZON - 2:.0f} s up '
              f'to {late:.1e} rad; lateness mean {report["mean_lateness"]} s, peak '
              f'{report["peak_lateness"]} s, {report["late_answers"]} late answers, delay '
              f'margin {report["delay_margin"]} s; falling behind reported '
              f'{len(behind)} times{": " + behind[0] if behind else ""}')
        # a single answer later than the margin can lose it too (seen at 2 m/s with three
        # test workers on 2 cores: one answer 0.2 s late, margin 0.08 s, the mean 0.02 s):
        # the stabiliser reports its peak lateness beside its margin
        past_margin = report['delay_margin'] != 'none' \
            and float(report['peak_lateness']) > float(report['delay_margin'])
        assert late < 1e-3 or behind or past_margin, (
            f'{ns}: lost (|roll| {late:.3g} rad) while every answer of the stabiliser came '
            'within its delay margin')
