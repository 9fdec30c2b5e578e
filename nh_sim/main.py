"""Console-script entry points, one per executable (``ros2 run nh_sim <name>``)."""

from __future__ import annotations

import faulthandler
import signal
import sys

import rclpy
from rclpy._rclpy_pybind11 import RCLError
from rclpy.executors import ExternalShutdownException, ShutdownException, SingleThreadedExecutor

from nh_sim.mechanics.yaml_system import SystemFileError
from nh_sim.models import (CartPendulum, ChaplyginSleigh, FallingDisk, GeneralisedRigidBody,
                           HeisenbergSystem, RollerRacer, SatelliteRotor, TodaLattice,
                           UnicycleRotor, VerticalDisk)
from nh_sim.models.knife_edge import KnifeEdge
from nh_sim.models.rattleback import Rattleback
from nh_sim.models.rolling_ball import RollingBall
from nh_sim.nodes.guarded import destroy_nodes
from nh_sim.nodes.parameters import ParameterError


def run_node(executable: str, make_node, args=None) -> int:
    """Spin the node built by ``make_node(name)`` until shutdown.

    Any failure to start (a bad parameter, bad ``--ros-args``, anything raised while
    the node is built) ends the process with exit code 2 and one line on stderr.
    Once spinning, the node's callbacks guard themselves (:mod:`nh_sim.nodes.guarded`).
    SIGINT (Ctrl-C) and SIGTERM end it alike with exit code 0, also while it starts
    (rclpy's handlers shut the context down; what then fails in flight is no failure),
    and every node made is destroyed before rclpy shuts down, also one whose
    constructor raised.
    """
    faulthandler.enable()  # a crash in native code still says where (stderr)
    node, executor = None, None
    # SIGINT reaches Python only as a flag: rclpy's handler (installed by init) shuts the
    # context down, which ends the spin; Python's KeyboardInterrupt, raised at any point
    # (also inside rclpy: a half-built object printed a traceback at exit), is not needed
    interrupted = []
    signal.signal(signal.SIGINT, lambda signum, frame: interrupted.append(signum))
    try:
        try:
            rclpy.init(args=args)
            if interrupted:  # before rclpy's handler was installed
                return 0
            # the executor before the node: one made after a signal shut the context down
            # fails half-built (and rclpy's Executor.__del__ then prints a traceback)
            executor = SingleThreadedExecutor()
            node = make_node(executable)
        except (ParameterError, SystemFileError) as error:
            print(f'{executable}: {error}', file=sys.stderr)
            return 2
        except Exception as error:  # noqa: BLE001 -- one line, not a traceback
            if executor is not None and not rclpy.ok():
                return 0  # a signal shut the context down while the node was being built
            reason = ' '.join(str(error).split()) or type(error).__name__
            print(f'{executable}: cannot start: {type(error).__name__}: {reason}',
                  file=sys.stderr)
            return 2
        executor.add_node(node)
        executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException, ShutdownException):
        pass  # Ctrl-C or SIGTERM: rclpy shut the context down
    except (RCLError, RuntimeError):
        # after Ctrl-C shut the context down, a take in flight fails inside rclpy (RCLError,
        # or pybind11's "Unable to convert call argument" RuntimeError): not a failure
        if node is not None and node.context.ok():
            raise
    finally:
        if executor is not None:
            executor.shutdown(timeout_sec=1.0)
        destroy_nodes(rclpy.get_default_context())
        rclpy.try_shutdown()
    return 0


def simulator(model_class, executable: str):
    """The entry point of the simulator of ``model_class``."""
    def main(args=None) -> int:
        from nh_sim.nodes.sim_node import SimNode
        return run_node(executable, lambda name: SimNode(model_class, name), args)
    main.__doc__ = f'Run the {model_class.__name__} simulator node ({executable}).'
    return main


SIMULATORS = {
    'disk_sim': VerticalDisk,  # principle lagrange_dalembert (the default)
    'sleigh_sim': ChaplyginSleigh,
    'roller_racer_sim': RollerRacer,
    'unicycle_rotor_sim': UnicycleRotor,
    'cart_pendulum_sim': CartPendulum,
    'satellite_sim': SatelliteRotor,
    'falling_disk_sim': FallingDisk,
    'knife_edge_sim': KnifeEdge,  # principle lagrange_dalembert (the default)
    'toda_sim': TodaLattice,
    'rigid_body_sim': GeneralisedRigidBody,
    'rattleback_sim': Rattleback,  # shape ellipsoid (the default)
    'heisenberg_sim': HeisenbergSystem,
    'ball_sim': RollingBall,
}

sleigh_sim = simulator(ChaplyginSleigh, 'sleigh_sim')
roller_racer_sim = simulator(RollerRacer, 'roller_racer_sim')
unicycle_rotor_sim = simulator(UnicycleRotor, 'unicycle_rotor_sim')
cart_pendulum_sim = simulator(CartPendulum, 'cart_pendulum_sim')
satellite_sim = simulator(SatelliteRotor, 'satellite_sim')
falling_disk_sim = simulator(FallingDisk, 'falling_disk_sim')
heisenberg_sim = simulator(HeisenbergSystem, 'heisenberg_sim')
ball_sim = simulator(RollingBall, 'ball_sim')


def chosen_simulator(executable: str):
    """The entry point of a simulator whose model a read-only parameter chooses
    (:data:`nh_sim.nodes.chosen_model_node.CHOICES`)."""
    def main(args=None) -> int:
        from nh_sim.nodes.chosen_model_node import CHOICES, ChosenModelNode
        choice, models = CHOICES[executable]
        return run_node(executable, lambda name: ChosenModelNode(choice, models, name), args)
    main.__doc__ = f'Run {executable}, its model chosen at start-up.'
    return main


knife_edge_sim = chosen_simulator('knife_edge_sim')  # principle: lagrange_dalembert | vakonomic
disk_sim = chosen_simulator('disk_sim')  # principle: lagrange_dalembert | vakonomic


def declared_sim(args=None) -> int:
    """Run the simulator of the system declared in the YAML file system_file (declared_sim)."""
    from nh_sim.nodes.declared_sim_node import DeclaredSimNode
    return run_node('declared_sim', DeclaredSimNode, args)


toda_sim = simulator(TodaLattice, 'toda_sim')
rigid_body_sim = simulator(GeneralisedRigidBody, 'rigid_body_sim')


rattleback_sim = chosen_simulator('rattleback_sim')  # shape: ellipsoid | paraboloid


def gait_planner(args=None) -> int:
    """Run the roller racer's gait planner node (gait_planner)."""
    from nh_sim.nodes.gait_planner_node import GaitPlannerNode
    return run_node('gait_planner', GaitPlannerNode, args)


def planner(args=None) -> int:
    """Run the Heisenberg steering planner node (planner)."""
    from nh_sim.nodes.planner_node import PlannerNode
    return run_node('planner', PlannerNode, args)


def fleet_sim(args=None) -> int:
    """Run N vehicles of one model in one node (fleet_sim)."""
    from nh_sim.nodes.fleet_node import FleetNode
    return run_node('fleet_sim', FleetNode, args)


def stabiliser(args=None) -> int:
    """Run the energy-shaping stabiliser node (stabiliser)."""
    from nh_sim.nodes.stabiliser_node import StabiliserNode
    return run_node('stabiliser', StabiliserNode, args)


def recorder(args=None) -> int:
    """Record topics into an MCAP file with the ROS 2 profile (recorder)."""
    from nh_sim.nodes.recorder_node import RecorderNode
    return run_node('recorder', RecorderNode, args)


if __name__ == '__main__':
    sys.exit(disk_sim())
