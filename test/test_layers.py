"""The arrow points one way: models, integrators, control, the shapes and the odometry
noise never import rclpy."""

import subprocess
import sys


def test_math_layers_do_not_import_ros():
    code = ('import sys, nh_sim.models, nh_sim.integrators, nh_sim.visuals, '
            'nh_sim.odometry_noise, nh_sim.control.closed_loop, nh_sim.control.energy_shaping, '
            'nh_sim.control.gait, nh_sim.control.steering, nh_sim.control.tracking; '
            'bad = [m for m in sys.modules if m.startswith(("rclpy", "nh_sim.nodes"))]; '
            'assert not bad, bad')
    subprocess.run([sys.executable, '-c', code], check=True, timeout=60)
