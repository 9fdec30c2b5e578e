"""Where a simulator node's publish period goes, part by part (issue 29: ≤ 30 µs).

The node of each simulator named (default: sleigh_sim, satellite_sim, rattleback_sim)
from its shipped config, in this process, paused (no timer steps it), with
``publish_clock`` on and one subscriber process on each of odom, joint_states and
/clock (bench/node_speed.py's, a plain rclpy node); then ``PERIODS`` publish periods
stepped as its tick steps them (``_advance_to``, commands taken), compiled. Each part is
timed by a wrapper (perf_counter, the least of 3 runs per period in µs; the wrappers add
~0.2 µs a call): the stepping (``Simulation.advance``), the state and outputs
(``_vehicle_outputs``), the odometry and joint-state bytes (``fill``), the publishes
(rclpy ``Publisher.publish`` of bytes, odom + joint_states + /clock), ground_truth's
subscription count, the commands, plans, timeouts and noise, and (the whole period less
the parts) the loop. The executor's share is
bench/node_speed.py's (a tick runs ``FAST_SLICE`` of periods between spins).

    ./dev bench publish_path [simulator ...]
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from collections import defaultdict
from pathlib import Path

import rclpy
from rclpy.publisher import Publisher

from nh_sim import nodes  # noqa: F401
from nh_sim.main import SIMULATORS
from nh_sim.nodes import msgs
from nh_sim.nodes.sim_node import SimNode

sys.path.insert(0, str(Path(__file__).resolve().parent))
from node_speed import SUBSCRIBER  # noqa: E402

CONFIG = Path(__file__).resolve().parents[1] / 'config'
PERIODS = 2000
REPEATS = 3
spent = defaultdict(float)
wrapped = []  # (owner, name, what its __dict__ held) of every wrapper in place


def timed(owner, name: str, key: str) -> None:
    """Replace ``owner.name`` (a class's or an instance's) by a wrapper adding its wall
    time to ``spent[key]`` (until :func:`untimed`)."""
    function = getattr(owner, name)
    wrapped.append((owner, name, owner.__dict__.get(name)))

    def wrapper(*args, **kwargs):
        start = time.perf_counter()
        try:
            return function(*args, **kwargs)
        finally:
            spent[key] += time.perf_counter() - start
    setattr(owner, name, wrapper)


def untimed() -> None:
    """Undo every :func:`timed`."""
    while wrapped:
        owner, name, original = wrapped.pop()
        if original is None:
            delattr(owner, name)
        else:
            setattr(owner, name, original)


def measure(executable: str) -> dict:
    os.environ['NH_SIM_COMPILE'] = '1'
    rclpy.init(args=['bench', '--ros-args', '--params-file', str(CONFIG / f'{executable}.yaml'),
                     '-r', f'__node:={executable}', '-r', '__ns:=/bench_path',
                     '-p', 'paused:=true', '-p', 'publish_clock:=true'])
    subscriber = subprocess.Popen([sys.executable, '-c', SUBSCRIBER, '/bench_path'])
    try:
        node = SimNode(SIMULATORS[executable], executable)
        vehicle = node._vehicles[0]
        publishers = [p for p in (vehicle.odom_pub, vehicle.joint_pub, node._clock_pub)
                      if p is not None]  # (a model without joints has no joint_states)
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline and not all(
                p.get_subscription_count() for p in publishers):
            rclpy.spin_once(node, timeout_sec=0.01)
        timed(node._sim, 'advance', 'stepping (Simulation.advance)')
        timed(node, '_vehicle_outputs', 'state, outputs, efforts')
        timed(msgs.OdometryBytes, 'fill', 'odom bytes (fill)')
        timed(msgs.JointStateBytes, 'fill', 'joint_states bytes (fill)')
        timed(msgs.Serialised, 'fill', 'clock bytes, and the two above (Serialised.fill)')
        timed(Publisher, 'publish', f'rclpy publish x{len(publishers)}')
        timed(Publisher, 'get_subscription_count', 'ground_truth subscription count')
        timed(vehicle.noise, 'measure', 'odometry noise (off: a check)')
        timed(vehicle, 'take_command', 'next command taken')
        timed(vehicle, 'follow_plan', 'effort plan followed')
        timed(node, '_check_timeouts', 'command timeouts checked')
        best = {}
        for _ in range(REPEATS):
            spent.clear()
            period = node._steps_per_publish
            start = time.perf_counter()
            node._advance_to(node._sim.steps + PERIODS * period, take_commands=True)
            total = time.perf_counter() - start
            parts = {key: 1e6 * value / PERIODS for key, value in spent.items()}
            parts['whole period (_advance_to)'] = 1e6 * total / PERIODS
            if not best or parts['whole period (_advance_to)'] < \
                    best['whole period (_advance_to)']:
                best = parts
        best['stepping'] = node._sim.stepping
        node.destroy_node()
        return best
    finally:
        untimed()
        subscriber.terminate()
        subscriber.wait(10)
        rclpy.shutdown()


def main(argv) -> None:
    names = argv or ['sleigh_sim', 'satellite_sim', 'rattleback_sim']
    print(f'# load average {os.getloadavg()[0]:.1f}; µs per publish period, the least of '
          f'{REPEATS} runs of {PERIODS} periods')
    for name in names:
        result = measure(name)
        print(f'## {name} ({result.pop("stepping")})')
        for key, value in sorted(result.items(), key=lambda item: -item[1]):
            print(f'| {key} | {value:.1f} |')
        sys.stdout.flush()


if __name__ == '__main__':
    main(sys.argv[1:])
