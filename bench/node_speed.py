"""The simulator nodes over loopback: as fast as possible, latency, throughput.

1. ``real_time_factor: 0`` (as fast as possible) at dt = 1 ms, odom and
   joint_states at 50 Hz of simulation time: the real-time factor each node
   reports on /diagnostics, beside the in-process ``Simulation`` of the same
   model (the reference: the node's ceiling), as a ratio.
2. Command → odometry latency of disk_sim in real time (50 Hz odom): a step
   change on cmd_vel, timed to the first odom reflecting it; p50/p99 over
   ``--trials``, against the target of one publish period + 2 ms.
3. Publish throughput of disk_sim at publish_rate 1 kHz, as a ratio to a bare
   rclpy publisher of the same message at 1 kHz measured in the same run.

    ./dev bench node_speed [--trials 1000]
"""

from __future__ import annotations

import argparse
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from rclpy.qos import QoSProfile

from nh_sim.main import SIMULATORS
from nh_sim.simulation import Simulation

BIN = Path(sys.executable).parent
QOS = QoSProfile(depth=10)
BARE_PUBLISHER = '''
import rclpy, sys
from nav_msgs.msg import Odometry
rclpy.init()
node = rclpy.create_node('bare_publisher')
pub = node.create_publisher(Odometry, sys.argv[1], 10)
msg = Odometry()
node.create_timer(0.001, lambda: pub.publish(msg))
try:
    rclpy.spin(node)
except BaseException:
    pass
'''


class Started:
    def __init__(self, command):
        self.process = subprocess.Popen(command, start_new_session=True,
                                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)

    def stop(self):
        if self.process.poll() is None:
            os.killpg(self.process.pid, signal.SIGINT)
            try:
                self.process.wait(10)
            except subprocess.TimeoutExpired:
                os.killpg(self.process.pid, signal.SIGKILL)


def spin_until(node, condition, timeout):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and not condition():
        rclpy.spin_once(node, timeout_sec=0.005)
    return condition()


def fastest(node):
    rows = []
    for executable, model_class in SIMULATORS.items():
        ns = f'/bench_{executable}'
        model = model_class()
        initial = [float(v) for v in model.default_state()]
        sim = Started([str(BIN / executable), '--ros-args', '-r', f'__ns:={ns}',
                       '-p', 'real_time_factor:=0.0', '-p', f'initial_state:={initial}'])
        reports = []
        sub = node.create_subscription(DiagnosticArray, '/diagnostics', lambda a: reports.extend(
            kv.value for s in a.status if s.name.startswith(ns) for kv in s.values
            if kv.key == 'real_time_factor'), QOS)
        spin_until(node, lambda: len(reports) >= 4, 20.0)
        sim.stop()
        node.destroy_subscription(sub)
        achieved = float(np.median([float(r) for r in reports[1:]])) if len(reports) > 1 \
            else float('nan')
        reference = Simulation(model, model.modes[0] if model.modes[0] == 'dynamic'
                               else 'dynamic', 1e-3)
        start = time.perf_counter()
        for _ in range(20000):
            reference.step()
        ceiling = 20000 * 1e-3 / (time.perf_counter() - start)
        rows.append((executable, achieved, ceiling))
    print('| simulator | achieved real-time factor (rtf 0) | in-process Simulation | ratio |')
    print('|---|---|---|---|')
    for executable, achieved, ceiling in rows:
        print(f'| {executable} | {achieved:.0f} | {ceiling:.0f} | {achieved / ceiling:.2f} |')


def latency(node, trials):
    ns = '/bench_latency'
    sim = Started([str(BIN / 'disk_sim'), '--ros-args', '-r', f'__ns:={ns}',
                   '-p', 'cmd_vel_timeout:=0.0'])
    latest = {}
    node.create_subscription(Odometry, f'{ns}/odom', lambda m: latest.update(
        speed=m.twist.twist.linear.x, at=time.perf_counter()), QOS)
    pub = node.create_publisher(Twist, f'{ns}/cmd_vel', QOS)
    spin_until(node, lambda: pub.get_subscription_count() > 0 and 'speed' in latest, 20.0)
    samples = []
    msg = Twist()
    for k in range(trials):
        msg.linear.x = 0.1 + 0.1 * (k % 2)
        sent = time.perf_counter()
        pub.publish(msg)
        if spin_until(node, lambda: latest.get('speed') == msg.linear.x
                      and latest['at'] >= sent, 1.0):
            samples.append(latest['at'] - sent)
    sim.stop()
    p50, p99 = np.percentile(samples, [50, 99]) * 1e3
    print(f'| cmd_vel -> odom latency, disk_sim at 50 Hz | p50 {p50:.1f} ms | p99 {p99:.1f} ms '
          f'| p99 / (20 ms + 2 ms) = {p99 / 22:.2f} | {len(samples)} of {trials} trials |')


def throughput(node):
    counts = {}
    for name, command in (
            ('disk_sim', [str(BIN / 'disk_sim'), '--ros-args', '-r', '__ns:=/bench_rate',
                          '-p', 'publish_rate:=1000.0']),
            ('bare rclpy publisher', [sys.executable, '-c', BARE_PUBLISHER,
                                      '/bench_bare/odom'])):
        topic = '/bench_rate/odom' if name == 'disk_sim' else '/bench_bare/odom'
        received = []
        sub = node.create_subscription(Odometry, topic, lambda m: received.append(1), QOS)
        process = Started(command)
        spin_until(node, lambda: len(received) > 100, 20.0)
        first, start = len(received), time.monotonic()
        spin_until(node, lambda: False, 5.0)
        counts[name] = (len(received) - first) / (time.monotonic() - start)
        process.stop()
        node.destroy_subscription(sub)
    print(f"| odom throughput at 1 kHz | disk_sim {counts['disk_sim']:.0f} msg/s | bare rclpy "
          f"{counts['bare rclpy publisher']:.0f} msg/s | ratio "
          f"{counts['disk_sim'] / counts['bare rclpy publisher']:.2f} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--trials', type=int, default=1000)
    args = parser.parse_args()
    rclpy.init()
    node = rclpy.create_node('node_speed_bench')
    try:
        fastest(node)
        print()
        latency(node, args.trials)
        throughput(node)
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    main()
