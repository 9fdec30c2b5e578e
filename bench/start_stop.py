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

REPO = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
NEEDS = {  # what an executable needs to start at all (else it refuses, code 2)
    'declared_sim': ['-p', f'system_file:={REPO / "systems" / "knife_edge.yaml"}'],
}
FAILURE = re.compile(r'Traceback|\[ERROR\]|cannot start|Segmentation|Aborted|terminate called')


def executables() -> list[str]:
    text = (REPO / 'setup.py').read_text()
    return re.findall(r"'(\w+)'", text[text.index('executables = ['):text.index(']')])


def cycle(executable: str, sig: signal.Signals, index: int, probe, workdir: str,
          up_timeout: float = 60.0, exit_timeout: float = 20.0):
    """(outcome, output): outcome 'ok', 'refused', 'hang', 'not up' or 'code N'."""
    ns = f'start_stop_{os.getpid()}_{sig.name.lower()}_{index}'
    with tempfile.TemporaryFile(mode='w+') as log:
        args = ['-r', f'__ns:=/{ns}', *NEEDS.get(executable, [])]
        if executable == 'recorder':
            args += ['-p', f'output:={workdir}/{ns}.mcap']
        process = subprocess.Popen(
            [str(BIN / executable), '--ros-args', *args], stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
            start_new_session=True, cwd=workdir)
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


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--cycles', type=int, default=20)
    parser.add_argument('--executables', nargs='*', default=executables())
    parser.add_argument('--signals', nargs='*', default=['INT', 'TERM'])
    options = parser.parse_args()
    rclpy.init()
    probe = rclpy.create_node(f'start_stop_probe_{os.getpid()}')
    failed = 0
    try:
        with tempfile.TemporaryDirectory() as workdir:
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
