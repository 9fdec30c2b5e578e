"""Demo: disk_sim driven around a circle over cmd_vel, checked against the closed form.

Starts ``disk_sim`` as a subprocess (its own process group), commands a
constant forward speed v and heading rate ω, and compares every odometry pose
with the closed-form solution of the kinematic disk (1.4.6), a circle of
radius v/ω:  φ = φ1 + ω (t − t1),  x = x1 + (v/ω)(sin φ − sin φ1),
y = y1 − (v/ω)(cos φ − cos φ1), anchored at the first pose that reflects the
command. Run it with ``./dev run python -m nh_sim.demos.disk_circle``.
"""

from __future__ import annotations

import argparse
import math
import sys
import time

import rclpy
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from rclpy.qos import QoSProfile

from nh_sim.demos.processes import running


def yaw_of(odom: Odometry) -> float:
    q = odom.pose.pose.orientation
    return 2.0 * math.atan2(q.z, q.w)


def stamp_of(odom: Odometry) -> float:
    return odom.header.stamp.sec + 1e-9 * odom.header.stamp.nanosec


def circle_errors(samples, speed: float, turn_rate: float) -> list[float]:
    """Distance of each (t, x, y) sample from the closed-form circle through the first."""
    t1, x1, y1, yaw1 = samples[0]
    radius = speed / turn_rate
    errors = []
    for t, x, y, _ in samples:
        heading = yaw1 + turn_rate * (t - t1)
        expected = (x1 + radius * (math.sin(heading) - math.sin(yaw1)),
                    y1 - radius * (math.cos(heading) - math.cos(yaw1)))
        errors.append(math.hypot(x - expected[0], y - expected[1]))
    return errors


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--speed', type=float, default=0.5, help='v (m/s)')
    parser.add_argument('--turn-rate', type=float, default=0.8, help='omega (rad/s)')
    parser.add_argument('--duration', type=float, default=8.0, help='wall seconds')
    args = parser.parse_args(argv)
    with running('disk_sim'):
        return drive_circle(args)


def drive_circle(args) -> int:
    rclpy.init()
    node = rclpy.create_node('disk_circle_demo')
    samples = []
    node.create_subscription(
        Odometry, 'odom', lambda m: samples.append(
            (stamp_of(m), m.pose.pose.position.x, m.pose.pose.position.y, yaw_of(m))
            if abs(m.twist.twist.linear.x - args.speed) < 1e-12 else None), QoSProfile(depth=10))
    pub = node.create_publisher(Twist, 'cmd_vel', QoSProfile(depth=10))
    command = Twist()
    command.linear.x, command.angular.z = args.speed, args.turn_rate
    try:
        deadline = time.monotonic() + args.duration + 10.0
        start = None
        while time.monotonic() < deadline:
            pub.publish(command)
            rclpy.spin_once(node, timeout_sec=0.05)
            moving = [s for s in samples if s is not None]
            if moving and start is None:
                start = time.monotonic()
            if start is not None and time.monotonic() - start > args.duration:
                break
        moving = [s for s in samples if s is not None]
        if len(moving) < 2:
            print('no odometry reflecting the command arrived', file=sys.stderr)
            return 1
        errors = circle_errors(moving, args.speed, args.turn_rate)
        radius = abs(args.speed / args.turn_rate)
        print(f'disk on a circle of radius v/omega = {radius:.3f} m: '
              f'{len(moving)} odom poses over {moving[-1][0] - moving[0][0]:.2f} s of sim time')
        print(f'max distance from the closed form: {max(errors):.3e} m')
        return 0
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    sys.exit(main())
