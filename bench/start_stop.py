"""Start and stop every executable many times: exit code 0 after SIGINT and SIGTERM.

Issue 23: shutdown that cannot hang or fail. Each cycle starts one executable as a
user does (its own process group, a namespace of its own, no flags but what it needs
to start), waits until its node is in the ROS graph, lets it run a random 0–0.3 s
(timers, takes and publications in flight), sends the signal to the group and waits
for the exit. A cycle passes when the code is 0 and nothing was printed to stderr
that looks like a failure (a traceback, an error log, "cannot start"). A refused
start (code 2) counts as such, not as a pass. Not part of the test suite (200 cycles ×
19 executables × 2 signals is about 4 hours of cycles in one stream; streams of
different executables in different domains run side by side); run as

    ./dev bench start_stop --cycles 200 [--executables disk_sim planner] [--signals INT]

in a private domain (the network rule: ``ROS_DOMAIN_ID``, discovery on localhost).
Prints one line per executable and signal, and every failing cycle's output.

``--together N`` (issue 32) stops many at once instead: N cycles, each starting every
chosen executable (18 by default: all but the recorder, which has its file to close)
in a namespace and process group of its own, waiting until all are in the graph, a
random 0–0.3 s, then SIGINT to every group at once; per cycle it prints the slowest
exit, and at the end the worst stop times with their exit codes, the count of stops
slower than main.SHUTDOWN_LIMIT from the signal, of hangs (no exit in 30 s: killed) and
of teardowns stuck in the middleware that the process bounded (its line naming the rcl
call, exit code 0; before that bound, faulthandler's exit code 1). It is
CPU-heavy (18 processes on this machine kind's 2 cores): run it under ``nice -n 10``::

    nice -n 10 ./dev bench start_stop --together 200
"""

from __future__ import annotations

import argparse
import os
import random
import re
import signal
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
os.environ.pop('ROS_STATIC_PEERS', None)

import rclpy  # noqa: E402
from rclpy.signals import SignalHandlerOptions  # noqa: E402

from nh_sim.main import SHUTDOWN_LIMIT  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
NEEDS = {  # what an executable needs to start at all (else it refuses, code 2)
    'declared_sim': ['-p', f'system_file:={REPO / "systems" / "knife_edge.yaml"}'],
}
FAILURE = re.compile(r'Traceback|\[ERROR\]|cannot start|Segmentation|Aborted|terminate called')
STUCK = 'teardown did not finish'  # the line of a teardown bounded by main.run_node


def executables() -> list[str]:
    text = (REPO / 'setup.py').read_text()
    return re.findall(r"'(\w+)'", text[text.index('executables = ['):text.index(']')])


def command(executable: str, ns: str, workdir: str) -> list[str]:
    """The command line that starts ``executable`` in namespace ``ns`` as a user does."""
    args = ['-r', f'__ns:=/{ns}', *NEEDS.get(executable, [])]
    if executable == 'recorder':
        args += ['-p', f'output:={workdir}/{ns}.mcap']
    return [str(BIN / executable), '--ros-args', *args]


def cycle(executable: str, sig: signal.Signals, index: int, probe, workdir: str,
          up_timeout: float = 60.0, exit_timeout: float = 20.0):
    """(outcome, output): outcome 'ok', 'refused', 'hang', 'not up' or 'code N'."""
    ns = f'start_stop_{os.getpid()}_{sig.name.lower()}_{index}'
    with tempfile.TemporaryFile(mode='w+') as log:
        process = subprocess.Popen(
            command(executable, ns, workdir), stdout=log, stderr=subprocess.STDOUT,
            stdin=subprocess.DEVNULL, start_new_session=True, cwd=workdir)
        deadline = time.monotonic() + up_timeout
        up = False
        while time.monotonic() < deadline and process.poll() is None:
            if (executable, f'/{ns}') in probe.get_node_names_and_namespaces():
                up = True
                break
            time.sleep(0.02)
        if up:
            time.sleep(random.uniform(0.0, 0.3))
        if process.poll() is None:
            os.killpg(process.pid, sig)
        try:
            code = process.wait(exit_timeout)
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()
            code = None
        log.seek(0)
        output = log.read()
    if code is None:
        return 'hang', output
    if code == 2:
        return 'refused', output
    if not up:
        return 'not up', output
    if code != 0:
        return f'code {code}', output
    if FAILURE.search(output):
        return 'failure printed', output
    return 'ok', output


def together(executables: list[str], index: int, probe, workdir: str,
             up_timeout: float = 120.0, exit_timeout: float = 30.0):
    """One cycle of ``--together``: every executable started, all in the graph, SIGINT
    to all at once. A list of (executable, outcome, seconds to exit, code, output) with
    outcome as :func:`cycle`'s, or 'stuck, bounded' (:data:`STUCK` said, code 0)."""
    logs, processes, names = {}, {}, {}
    try:
        return _together(executables, index, probe, workdir, up_timeout, exit_timeout,
                         logs, processes, names)
    finally:  # also on Ctrl-C: no process outlives its cycle
        for process in processes.values():
            if process.poll() is None:
                os.killpg(process.pid, signal.SIGKILL)
                process.wait()


def _together(executables, index, probe, workdir, up_timeout, exit_timeout, logs,
              processes, names):
    for executable in executables:
        names[executable] = f'together_{os.getpid()}_{index}_{executable}'
        logs[executable] = tempfile.TemporaryFile(mode='w+')
        processes[executable] = subprocess.Popen(
            command(executable, names[executable], workdir), stdout=logs[executable],
            stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, start_new_session=True,
            cwd=workdir)
    wanted = {(executable, f'/{names[executable]}') for executable in executables}
    deadline = time.monotonic() + up_timeout
    up = False
    while time.monotonic() < deadline and all(p.poll() is None for p in processes.values()):
        if wanted <= set(probe.get_node_names_and_namespaces()):
            up = True
            break
        time.sleep(0.05)
    if up:
        time.sleep(random.uniform(0.0, 0.3))
    signalled = time.monotonic()
    for process in processes.values():
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGINT)
    exited = {}
    while len(exited) < len(processes) and time.monotonic() < signalled + exit_timeout:
        for executable, process in processes.items():
            if executable not in exited and process.poll() is not None:
                exited[executable] = time.monotonic() - signalled
        time.sleep(0.01)
    results = []
    for executable, process in processes.items():
        if executable not in exited:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()
        logs[executable].seek(0)
        output = logs[executable].read()
        logs[executable].close()
        seconds, code = exited.get(executable), process.returncode
        if seconds is None:
            outcome = 'hang'
        elif code == 0 and STUCK in output:
            outcome = 'stuck, bounded'
        elif code == 2:
            outcome = 'refused'
        elif not up:
            outcome = 'not up'
        elif code != 0:
            outcome = f'code {code}'
        elif FAILURE.search(output):
            outcome = 'failure printed'
        else:
            outcome = 'ok'
        results.append((executable, outcome, seconds, None if seconds is None else code,
                        output))
    return results


def run_together(options, probe, workdir: str) -> int:
    """``--together``: the cycles, one line each, then the worst stops and the counts."""
    executables = [e for e in options.executables if e != 'recorder'][:18]
    outcomes, stops, failed, done = Counter(), [], 0, 0
    start = time.monotonic()
    for index in range(options.together):
        try:
            results = together(executables, index, probe, workdir)
        except KeyboardInterrupt:  # Ctrl-C: the table of the cycles done
            print(f'interrupted in cycle {index}', flush=True)
            break
        done += 1
        for executable, outcome, seconds, code, output in results:
            outcomes[outcome] += 1
            stops.append((float('inf') if seconds is None else seconds, executable, index,
                          code))
            if outcome != 'ok':
                failed += 1
                print(f'--- cycle {index} {executable}: {outcome} after {seconds} s\n'
                      f'{output[-3000:]}', flush=True)
        slowest = max(results, key=lambda r: float('inf') if r[2] is None else r[2])
        print(f'cycle {index}: {len(results)} stopped, slowest {slowest[0]} '
              f'{slowest[2] if slowest[2] is None else round(slowest[2], 2)} s '
              f'(code {slowest[3]}); so far {dict(outcomes)}', flush=True)
    times = sorted(s[0] for s in stops)
    print(f'\n{done} cycles of {len(executables)} executables stopped at once '
          f'(SIGINT) in {time.monotonic() - start:.0f} s: {dict(outcomes)}; stop time median '
          f'{times[len(times) // 2]:.2f} s, 99th percentile {times[int(0.99 * len(times))]:.2f} s'
          f'; over {SHUTDOWN_LIMIT:g} s: {sum(t > SHUTDOWN_LIMIT for t in times)}; hangs '
          f'(killed after 30 s): {outcomes["hang"]}; stuck and bounded: '
          f'{outcomes["stuck, bounded"]}')
    print('| stop time (s) | executable | cycle | exit code |\n|---|---|---|---|')
    for seconds, executable, index, code in sorted(stops, reverse=True)[:10]:
        print(f'| {seconds:.2f} | {executable} | {index} | {code} |')
    return 1 if failed else 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--cycles', type=int, default=20)
    parser.add_argument('--executables', nargs='*', default=executables())
    parser.add_argument('--signals', nargs='*', default=['INT', 'TERM'])
    parser.add_argument('--together', type=int, default=0, metavar='N',
                        help='N cycles of 18 executables stopped at once (SIGINT)')
    options = parser.parse_args()
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)  # Ctrl-C: KeyboardInterrupt
    probe = rclpy.create_node(f'start_stop_probe_{os.getpid()}')
    failed = 0
    try:
        with tempfile.TemporaryDirectory() as workdir:
            if options.together:
                return run_together(options, probe, workdir)
            for executable in options.executables:
                for name in options.signals:
                    sig = signal.Signals[f'SIG{name}']
                    outcomes = Counter()
                    start = time.monotonic()
                    for index in range(options.cycles):
                        outcome, output = cycle(executable, sig, index, probe, workdir)
                        outcomes[outcome] += 1
                        if outcome != 'ok':
                            failed += 1
                            print(f'--- {executable} SIG{name} cycle {index}: {outcome}\n'
                                  f'{output[-3000:]}', flush=True)
                        if (index + 1) % 50 == 0 and index + 1 < options.cycles:
                            print(f'  {executable} SIG{name} after {index + 1} cycles: '
                                  f'{dict(outcomes)}', flush=True)
                    print(f'{executable:20s} SIG{name:4s} {options.cycles} cycles in '
                          f'{time.monotonic() - start:6.1f} s: {dict(outcomes)}', flush=True)
    finally:
        probe.destroy_node()
        rclpy.try_shutdown()
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
