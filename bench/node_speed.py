"""The simulator nodes over loopback: as fast as possible, latency, throughput.

1. Every simulator (``nh_sim.main.SIMULATORS``) from its shipped config at
   ``real_time_factor: 0`` with ``/clock`` (``publish_clock: true``, lock-step off),
   seen by one subscriber process (a plain rclpy node, as a controller or a recorder
   is) on each of odom, joint_states and /clock: the real-time factor the node reports
   on /diagnostics, stepping interpreted and compiled (``NH_SIM_COMPILE`` 0 and 1,
   nh_sim.compiled), beside the in-process ``Simulation`` of the same model and step
   (stepping alone, a publish period an ``advance``, interpreted and compiled), and, measured in the same run, the publish ceiling: a bare rclpy
   process publishing odom + joint_states + /clock in a loop to the same kind of
   subscriber, as messages and as pre-serialised CDR bytes (periods/s, and the
   real-time factor at 50 Hz). Beside each wall-clock figure the simulated seconds per
   CPU second of the process (all its threads), which the machine's load does not enter.
2. Command → odometry latency of disk_sim in real time (50 Hz odom): a step
   change on cmd_vel, timed to the first odom reflecting it; p50/p99 over
   ``--trials``, against the target of one publish period + 2 ms.
3. Publish throughput of disk_sim at publish_rate 1 kHz, as a ratio to a bare
   rclpy publisher of the same message at 1 kHz measured in the same run.

    ./dev bench node_speed [--trials 1000] [--only disk_sim,...] [--compare CHECKOUT]
        [--skip-latency]

``--compare`` measures each simulator first from another checkout's ``nh_sim`` (put
first on PYTHONPATH; its executables' entry points are this venv's), then from this
one, interleaved.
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
CONFIG = Path(__file__).resolve().parents[1] / 'config'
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


SUBSCRIBER = '''
import rclpy, sys
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
rclpy.init()
node = rclpy.create_node('bench_subscriber')
for kind, topic in ((Odometry, sys.argv[1] + '/odom'), (JointState, sys.argv[1] + '/joint_states'),
                    (Clock, '/clock')):
    node.create_subscription(kind, topic, lambda msg: None, 10)
try:
    rclpy.spin(node)
except BaseException:
    pass
'''
CEILING_PUBLISHER = '''
import sys, time
import rclpy
from nav_msgs.msg import Odometry
from rclpy.serialization import serialize_message
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
rclpy.init()
node = rclpy.create_node('bench_ceiling')
ns, serialised, seconds = sys.argv[1], sys.argv[2] == 'bytes', float(sys.argv[3])
pubs = [node.create_publisher(kind, topic, 10) for kind, topic in (
    (Odometry, ns + '/odom'), (JointState, ns + '/joint_states'), (Clock, '/clock'))]
odom, joints, clock = Odometry(), JointState(name=['a', 'b']), Clock()
joints.position, joints.velocity, joints.effort = [0.1, 0.2], [0.3, 0.4], [0.0, 0.0]
messages = [serialize_message(m) for m in (odom, joints, clock)] if serialised \
    else (odom, joints, clock)
deadline = time.monotonic() + 3.0
while not all(p.get_subscription_count() for p in pubs) and time.monotonic() < deadline:
    time.sleep(0.01)
periods, start, cpu = 0, time.perf_counter(), time.process_time()
while time.perf_counter() - start < seconds:
    for pub, msg in zip(pubs, messages):
        pub.publish(msg)
    periods += 1
print(periods / (time.perf_counter() - start), periods / (time.process_time() - cpu))
'''
PUBLISH_RATE = 50.0  # Hz of simulation time: the shipped configs' and the ceiling's period


def publish_ceiling(ns, form, seconds=5.0):
    """Periods/s of odom + joint_states + /clock published by a bare rclpy loop (``form``
    'messages': rclpy serialises each; 'bytes': CDR serialised once, published as is)
    with the subscriber process on the three topics; (per wall second, per CPU second)."""
    subscriber = Started([sys.executable, '-c', SUBSCRIBER, ns])
    try:
        out = subprocess.run([sys.executable, '-c', CEILING_PUBLISHER, ns, form, str(seconds)],
                             capture_output=True, text=True, timeout=60 + seconds)
        wall, cpu = out.stdout.split()[-2:]
        return float(wall), float(cpu)
    finally:
        subscriber.stop()


def stepping_rate(model, executable, compiled):
    """Simulated seconds per CPU second of the in-process ``Simulation`` (stepping alone,
    a publish period an ``advance`` as the node does) at the shipped config's mode, step
    and integrator, ``compiled`` or interpreted (NH_SIM_COMPILE: the node's choice)."""
    shipped = shipped_config(executable)
    mode = shipped.get('mode', model.modes[0])
    rate = shipped.get('publish_rate', PUBLISH_RATE)
    sim = Simulation.as_node(model, mode, shipped.get('initial_state'),
                             integrator=shipped.get('integrator'), dt=shipped.get('dt', 1e-3),
                             publish_rate=rate, tolerance=shipped.get('tolerance'))
    if compiled:
        os.environ['NH_SIM_COMPILE'] = '1'
        sim.compile()
    period = max(1, round(1.0 / (rate * sim.dt)))
    start, steps = time.process_time(), 0
    while time.process_time() - start < 1.0:
        for _ in range(5):
            sim.advance(period)
        steps += 5 * period
    return steps * sim.dt / (time.process_time() - start)


def shipped_config(executable):
    """The ``ros__parameters`` of config/<executable>.yaml."""
    import yaml
    document = yaml.safe_load((CONFIG / f'{executable}.yaml').read_text())
    return next(iter(document.values()))['ros__parameters']


def cpu_seconds(pid):
    """User + system CPU time of process ``pid`` (all its threads: DDS's too)."""
    fields = Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')


def node_rate(node, executable):
    """(real-time factor, simulated seconds per CPU second of the node) of ``executable``
    from its shipped config at rtf 0 with /clock and the subscriber process: the first
    from /diagnostics (median after the first two reports once the steps are compiled,
    where they compile: in the background, stepping interpreted), the second over the same
    reports from the node's CPU time (what a quiet core gives; the machine's load
    does not enter it)."""
    ns = f'/bench_{executable}'
    subscriber = Started([sys.executable, '-c', SUBSCRIBER, ns])
    sim = Started([str(BIN / executable), '--ros-args', '-r', f'__ns:={ns}',
                   '--params-file', str(CONFIG / f'{executable}.yaml'),
                   '-p', 'real_time_factor:=0.0', '-p', 'publish_clock:=true',
                   '-p', 'lockstep:=false', '-p', 'paused:=false'])
    reports = []

    def on_diagnostics(array):
        for status in array.status:
            if status.name.startswith(ns):
                values = {kv.key: kv.value for kv in status.values}
                if values.get('stepping') == 'compiling':  # interpreted until it ends
                    continue
                reports.append((float(values['real_time_factor']), float(values['sim_time']),
                                cpu_seconds(sim.process.pid)))
    sub = node.create_subscription(DiagnosticArray, '/diagnostics', on_diagnostics, QOS)
    spin_until(node, lambda: len(reports) >= 6, 90.0)  # (a compile: up to 30 s at rtf 0)
    sim.stop()
    subscriber.stop()
    node.destroy_subscription(sub)
    if len(reports) < 4:
        return float('nan'), float('nan')
    (_, sim_start, cpu_start), (_, sim_end, cpu_end) = reports[2], reports[-1]
    return (float(np.median([r[0] for r in reports[2:]])),
            (sim_end - sim_start) / max(cpu_end - cpu_start, 1e-9))


def rates_of(node, executable, compare):
    """node_rate of ``executable`` from the checkout ``compare`` (its ``nh_sim`` first on
    PYTHONPATH), if given, then from this one interpreted and compiled (NH_SIM_COMPILE 0,
    1): interleaved, so all see the same load."""
    rates = []
    if compare:
        os.environ['PYTHONPATH'] = compare
        try:
            rates.append(node_rate(node, executable))
        finally:
            os.environ.pop('PYTHONPATH')
    for flag in ('0', '1'):
        os.environ['NH_SIM_COMPILE'] = flag
        rates.append(node_rate(node, executable))
    return rates


def fastest(node, only=None, compare=None):
    rows = [(executable, rates_of(node, executable, compare),
             [stepping_rate(model_class(), executable, compiled) for compiled in (False, True)])
            for executable, model_class in SIMULATORS.items()
            if not only or executable in only]
    ceilings = {form: publish_ceiling('/bench_ceiling', form) for form in ('messages', 'bytes')}
    runs = ['before: ', 'interpreted: ', 'compiled: '] if compare else \
        ['interpreted: ', 'compiled: ']
    print('| simulator (shipped config, rtf 0, /clock, 3 subscribers) | '
          + ' | '.join(f'{run}rtf | per CPU s' for run in runs)
          + ' | in-process Simulation (CPU): interpreted | compiled | compiled / interpreted |'
          + ' node per CPU s / in-process, compiled |')
    print('|---|' + '---|---|' * len(runs) + '---|---|---|---|')
    for executable, rates, (interpreted, compiled) in rows:
        print(f'| {executable} | ' + ' | '.join(f'{rtf:.0f} | {per_cpu:.0f}'
                                                 for rtf, per_cpu in rates)
              + f' | {interpreted:.0f} | {compiled:.0f} | {compiled / interpreted:.2f}'
              + f' | {rates[-1][1] / compiled:.2f} |')
    for form, (periods, per_cpu) in ceilings.items():
        print(f'| publish ceiling, odom + joint_states + /clock as {form} | '
              + '| | ' * (len(runs) - 1)
              + f'{periods / PUBLISH_RATE:.0f} | {per_cpu / PUBLISH_RATE:.0f} | | | | |')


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
    parser.add_argument('--only', default='', help='comma-separated simulators (default all)')
    parser.add_argument('--skip-latency', action='store_true')
    parser.add_argument('--compare', default='', metavar='CHECKOUT',
                        help='also measure the simulators of another checkout (before)')
    args = parser.parse_args()
    rclpy.init()
    node = rclpy.create_node('node_speed_bench')
    try:
        fastest(node, [name for name in args.only.split(',') if name], args.compare)
        if not args.skip_latency:
            print()
            latency(node, args.trials)
            throughput(node)
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    main()
