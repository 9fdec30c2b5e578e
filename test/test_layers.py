"""The arrow points one way: models, integrators, control, the shapes, the effort plans and
the odometry noise never import rclpy; and package.xml declares what the nodes import."""

import re
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def test_math_layers_do_not_import_ros():
    code = ('import sys, nh_sim.models, nh_sim.integrators, nh_sim.visuals, nh_sim.effort_plan, '
            'nh_sim.odometry_noise, nh_sim.control.closed_loop, nh_sim.control.energy_shaping, '
            'nh_sim.control.gait, nh_sim.control.steering, nh_sim.control.tracking; '
            'bad = [m for m in sys.modules if m.startswith(("rclpy", "nh_sim.nodes"))]; '
            'assert not bad, bad')
    subprocess.run([sys.executable, '-c', code], check=True, timeout=60)


def test_package_xml_declares_every_ros_package_the_code_imports():
    imported = {match for path in (REPO / 'nh_sim').rglob('*.py')
                for match in re.findall(r'^(?:from|import) (\w+_(?:msgs|srvs|interfaces)|rclpy)\b',
                                        path.read_text(), re.M)}
    declared = set(re.findall(r'<exec_depend>(\w+)</exec_depend>',
                              (REPO / 'package.xml').read_text()))
    assert imported and imported <= declared, sorted(imported - declared)
