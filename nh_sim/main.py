"""Console-script entry points, one per executable (``ros2 run nh_sim <name>``)."""

from __future__ import annotations

import faulthandler
import os
import signal
import sys
import threading

import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.experimental import EventsExecutor
from rclpy.signals import SignalHandlerOptions

from nh_sim import compiled, console
from nh_sim.mechanics.yaml_system import SystemFileError
from nh_sim.models import (CartPendulum, ChaplyginSleigh, FallingDisk, GeneralisedRigidBody,
                           HeisenbergSystem, RollerRacer, SatelliteRotor, TodaLattice,
                           UnicycleRotor, VerticalDisk)
from nh_sim.models.bicycle import WhippleBicycle
from nh_sim.models.car_dynamics import DynamicCar
from nh_sim.models.knife_edge import KnifeEdge
from nh_sim.models.rattleback import Rattleback
from nh_sim.models.rolling_ball import RollingBall
from nh_sim.models.trailer import CarWithTrailers
from nh_sim.nodes import guarded
from nh_sim.nodes.guarded import destroy_nodes
from nh_sim.nodes.parameters import ParameterError, mixed_lists_as_doubles, unknown_overrides


STOP_LATENCY = 0.1  # s: at most this long from SIGINT/SIGTERM to the end of the spin
SHUTDOWN_LIMIT = 10.0  # s: at most this long from the end of the spin to the exit
HELD_GRACE = 2.0  # s: past SHUTDOWN_LIMIT, a teardown stuck holding the GIL ends (code 1)
PARTICIPANT = ('Fast DDS deleting its participant waits for a discovery callback that '
               'waits for it: eProsima/Fast-DDS#6513')  # the known hang (guarded.py)


def stuck_line(executable: str, function: str | None) -> str:
    """The one line of a teardown stuck SHUTDOWN_LIMIT s in the rcl ``function``."""
    where = f'in {function}' + (f', {PARTICIPANT}' if function == 'rcl_node_fini' else '') \
        if function else 'outside rcl'
    return (f'{executable}: stopped; its teardown did not finish in {SHUTDOWN_LIMIT:g} s '
            f'({where}), exiting without it')


def _exit_stuck(executable: str, code: int) -> None:
    """The bounded exit of a teardown stuck in the middleware outside the GIL (an rcl
    finalisation, :func:`nh_sim.nodes.guarded.finalise_without_gil`): one line naming
    the call, and the exit ``code`` the process would have had (0 after a stop, 2 after a
    refused start). Stuck in ``rcl_node_fini`` (Fast DDS's participant deletion), the node
    and its endpoints have left the graph; only the bare participant stays in its peers'
    discovery until its lease ends."""
    print(stuck_line(executable, guarded.finalising), file=sys.stderr, flush=True)
    os._exit(code)


class StopRequest:
    """SIGINT and SIGTERM as a request to stop, taken on the main thread.

    rclpy's own handlers (``SignalHandlerOptions.ALL``) shut the context down from a
    thread of their own while the main thread may be in the middle of a publish or a
    take: that raced (an RCLError or a pybind11 RuntimeError in flight, and one SIGSEGV
    in 200 start/stop cycles of disk_sim). Here the handler only records the signal; the
    spin looks at it every :data:`STOP_LATENCY` s and everything after it (executor
    shutdown, node destruction, rclpy shutdown) runs on the one thread that used rclpy.
    The build is interrupted by a signal while it waits for a compile (fleet_sim's batch:
    nothing of a compile is kept, :func:`nh_sim.compiled.warm_up`; a simulator's steps
    compile in the background, not waited for) and by a second signal anywhere in it (a
    long derivation of a system file: its first signal lets it finish, and the module is
    cached). A process stopped while a compile runs ends without waiting for it."""

    def __init__(self) -> None:
        self.signals: list[int] = list(console.EARLY)  # those during the imports
        self.building = True
        for signum in (signal.SIGINT, signal.SIGTERM):
            signal.signal(signum, self._handle)
        compiled.check_before_compiling(self._before_compiling)

    def _handle(self, signum, frame) -> None:
        self.signals.append(signum)
        if self.building and (len(self.signals) > 1 or compiled.waiting()):
            raise KeyboardInterrupt

    def _before_compiling(self) -> None:
        if self.building and self.signals:
            raise KeyboardInterrupt

    @property
    def requested(self) -> bool:
        return bool(self.signals)


def run_node(executable: str, make_node, args=None) -> int:
    """Spin the node built by ``make_node(name)`` until SIGINT or SIGTERM.

    Any failure to start (a bad parameter, bad ``--ros-args``, anything raised while
    the node is built) ends the process with exit code 2 and one line on stderr.
    Once spinning, the node's callbacks guard themselves (:mod:`nh_sim.nodes.guarded`).
    SIGINT (Ctrl-C) and SIGTERM end it alike with exit code 0, also while it starts
    (:class:`StopRequest`), and every node made is destroyed before rclpy shuts down,
    also one whose constructor raised. An override naming no parameter of the node is
    said once with the nearest name (:func:`~nh_sim.nodes.parameters.unknown_overrides`),
    and a ``-p`` list mixing integers and floats is taken as doubles.

    The executor is rclpy's EventsExecutor (its queue of middleware events in C++: a
    simulator at real time takes about half the CPU it takes under SingleThreadedExecutor,
    doc/checks.md), but for a node whose callbacks take the message info.
    """
    faulthandler.enable()  # a crash in native code still says where (stderr)
    stop = StopRequest()
    if stop.requested:  # during the imports (nh_sim.console): nothing to build or end
        return 0
    node, executor, code = None, None, 0
    try:
        try:
            rclpy.init(args=mixed_lists_as_doubles(sys.argv if args is None else args),
                       signal_handler_options=SignalHandlerOptions.NO)
            node = make_node(executable)
            executor = SingleThreadedExecutor() if node.takes_message_info else EventsExecutor()
            for text in unknown_overrides(node):
                node.warn_once(text, text)
        except (ParameterError, SystemFileError) as error:
            print(f'{executable}: {error}', file=sys.stderr)
            return (code := 2)
        except KeyboardInterrupt:
            return 0  # a second signal while building
        except Exception as error:  # noqa: BLE001 -- one line, not a traceback
            reason = ' '.join(str(error).split()) or type(error).__name__
            print(f'{executable}: cannot start: {type(error).__name__}: {reason}',
                  file=sys.stderr)
            return (code := 2)
        stop.building = False
        executor.add_node(node)
        while not stop.requested and executor.context.ok():
            executor.spin_once(timeout_sec=STOP_LATENCY)
    finally:
        # bounded: stuck in an rcl finalisation (made outside the GIL, guarded.py; the
        # known one is Fast DDS's participant deletion, rare, with many nodes stopped at
        # once), the process ends after SHUTDOWN_LIMIT s with one line and the exit code
        # it would have had (_exit_stuck); stuck anywhere else, holding the GIL,
        # HELD_GRACE s later with every thread's stack on stderr and exit code 1
        faulthandler.dump_traceback_later(SHUTDOWN_LIMIT + HELD_GRACE, exit=True)
        stuck = threading.Timer(SHUTDOWN_LIMIT, _exit_stuck, (executable, code))
        stuck.daemon = True
        stuck.start()
        if executor is not None:
            executor.shutdown(timeout_sec=1.0)
        destroy_nodes(rclpy.get_default_context())
        rclpy.try_shutdown()
        stuck.cancel()
        faulthandler.cancel_dump_traceback_later()
        if compiled.in_progress():  # given up on (StopRequest): not waited for
            sys.stdout.flush()
            sys.stderr.flush()
            os._exit(code)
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
    'bicycle_sim': WhippleBicycle,
    'car_sim': DynamicCar,  # steering_input yaw_rate (the default)
    'trailer_sim': CarWithTrailers,  # steering_input yaw_rate (the default)
}

sleigh_sim = simulator(ChaplyginSleigh, 'sleigh_sim')
roller_racer_sim = simulator(RollerRacer, 'roller_racer_sim')
unicycle_rotor_sim = simulator(UnicycleRotor, 'unicycle_rotor_sim')
cart_pendulum_sim = simulator(CartPendulum, 'cart_pendulum_sim')
satellite_sim = simulator(SatelliteRotor, 'satellite_sim')
falling_disk_sim = simulator(FallingDisk, 'falling_disk_sim')
heisenberg_sim = simulator(HeisenbergSystem, 'heisenberg_sim')
ball_sim = simulator(RollingBall, 'ball_sim')
bicycle_sim = simulator(WhippleBicycle, 'bicycle_sim')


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
car_sim = chosen_simulator('car_sim')  # steering_input: yaw_rate | steering_rate
trailer_sim = chosen_simulator('trailer_sim')  # steering_input: yaw_rate | steering_rate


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
