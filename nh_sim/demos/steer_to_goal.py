"""Demo: the planner steers disk_sim to a goal pose by Heisenberg optimal steering.

Starts ``disk_sim`` (publishing /clock) and ``planner`` (on simulation time),
sends one goal on ``goal_pose``, waits for the planner to report arrival on
/diagnostics, prints the final error and the steering cost against the optimum
of the first plan, and saves the driven and the planned path to a PNG when
matplotlib is installed (``pip install .[plot]``). ``./dev demo`` runs it.
"""

from __future__ import annotations

import argparse
import math
import sys
import time

import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry, Path
from rclpy.qos import QoSProfile

from nh_sim.demos.processes import running


def planner_status(array: DiagnosticArray):
    for status in array.status:
        if status.name.endswith('planner: planner') or status.name.endswith('/planner: planner'):
            return {kv.key: kv.value for kv in status.values}
    return None


def save_plot(path_xy, plan_xy, goal, filename: str) -> str:
    try:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
    except ImportError:
        return 'matplotlib is not installed (pip install .[plot]): no plot saved'
    figure, axes = plt.subplots(figsize=(6, 5))
    if plan_xy:
        axes.plot(*zip(*plan_xy), '--', color='0.6', label='first plan')
    axes.plot(*zip(*path_xy), color='C0', label='driven (odom)')
    axes.plot(goal[0], goal[1], 'x', color='C3', markersize=10, label='goal')
    axes.quiver(goal[0], goal[1], math.cos(goal[2]), math.sin(goal[2]), color='C3', scale=8)
    axes.set_aspect('equal')
    axes.set_xlabel('x (m)')
    axes.set_ylabel('y (m)')
    axes.set_title('disk_sim steered by planner (Heisenberg optimal, §1.8)')
    axes.legend()
    figure.tight_layout()
    figure.savefig(filename, dpi=120)
    return f'path plot saved to {filename}'


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--goal', type=float, nargs=3, default=[1.0, 0.5, 0.6],
                        metavar=('X', 'Y', 'YAW'))
    parser.add_argument('--horizon', type=float, default=5.0)
    parser.add_argument('--strategy', default='optimal', choices=['optimal', 'sinusoids'])
    parser.add_argument('--plot', default='steer_to_goal.png')
    args = parser.parse_args(argv)
    with running('disk_sim', '-p', 'publish_clock:=true'), \
            running('planner', '-p', 'use_sim_time:=true', '-p', f'horizon:={args.horizon}',
                    '-p', f'strategy:={args.strategy}'):
        return steer(args)


def steer(args) -> int:
    rclpy.init()
    node = rclpy.create_node('steer_to_goal_demo')
    qos = QoSProfile(depth=10)
    path, plans, statuses = [], [], []
    node.create_subscription(Odometry, 'odom', lambda m: path.append(
        (m.pose.pose.position.x, m.pose.pose.position.y)), qos)
    node.create_subscription(Path, 'plan', plans.append, qos)
    node.create_subscription(DiagnosticArray, '/diagnostics', lambda a: statuses.append(
        planner_status(a)) if planner_status(a) else None, qos)
    goal_pub = node.create_publisher(PoseStamped, 'goal_pose', qos)
    try:
        deadline = time.monotonic() + 30.0
        while time.monotonic() < deadline and not (path and statuses):
            rclpy.spin_once(node, timeout_sec=0.1)
        if not (path and statuses):
            print('disk_sim or planner did not come up', file=sys.stderr)
            return 1
        goal = PoseStamped()
        goal.header.frame_id = 'odom'
        goal.pose.position.x, goal.pose.position.y = args.goal[:2]
        goal.pose.orientation.z = math.sin(args.goal[2] / 2)
        goal.pose.orientation.w = math.cos(args.goal[2] / 2)
        goal_pub.publish(goal)
        print(f'goal x={args.goal[0]} m, y={args.goal[1]} m, yaw={args.goal[2]} rad, '
              f'horizon {args.horizon} s ({args.strategy})')
        sent = time.monotonic()
        deadline = sent + args.horizon + 20.0
        while time.monotonic() < deadline:
            rclpy.spin_once(node, timeout_sec=0.1)
            if time.monotonic() - sent > 1.0 and statuses[-1]['state'] in ('arrived', 'failed'):
                break
        result = statuses[-1]
        print(f"planner: {result['state']} after {time.monotonic() - sent:.2f} s; final "
              f"position error {float(result['final_position_error']):.2e} m, heading error "
              f"{float(result['final_heading_error']):.2e} rad")
        print(f"steering cost 1/2 int(u1^2 + u2^2) dt = {float(result['cost']):.6f}, "
              f"optimum {float(result['optimal_cost']):.6f} "
              f"(ratio {float(result['cost']) / float(result['optimal_cost']):.4f})")
        first_plan = [(p.pose.position.x, p.pose.position.y) for p in plans[0].poses] \
            if plans else []
        print(save_plot(path, first_plan, args.goal, args.plot))
        return 0 if result['state'] == 'arrived' else 1
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    sys.exit(main())
