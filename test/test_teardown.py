"""The end of a node (issue 32, item 4): its rcl node and entities are finalised outside
the GIL (:func:`nh_sim.nodes.guarded.finalise_without_gil`), so that a teardown stuck in
Fast DDS (eProsima/Fast-DDS#6513) ends the process after ``SHUTDOWN_LIMIT`` with one line
and exit code 0 (:func:`nh_sim.main.run_node`). The hang itself is rare, with many nodes
stopped at once: bench/start_stop.py ``--together`` looks for it, not the suite; here a
finalisation that blocks in native code stands in for it.
"""

import os
import signal
import subprocess
import sys
import warnings

import rclpy
from rclpy.exceptions import InvalidHandle
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from std_msgs.msg import String
from std_srvs.srv import Trigger

from nh_sim.main import HELD_GRACE, SHUTDOWN_LIMIT, stuck_line
from nh_sim.nodes.guarded import GuardedNode
from rosutil import diagnostics_of

# disk_sim whose first rcl finalisation blocks in native code, the GIL released, as
# rcl_node_fini does when Fast DDS's participant deletion spins
BLOCKED = '''
import ctypes, sys
import nh_sim.nodes.guarded as guarded
def blocked(function, *pointers):
    guarded.finalising = function
    ctypes.CDLL(None).pause()
guarded.finalise_without_gil = blocked
from nh_sim.main import disk_sim
sys.exit(disk_sim())
'''


def test_a_destroyed_node_leaves_the_graph_and_says_nothing(ros_context):
    watcher = rclpy.create_node('teardown_watcher', context=ros_context)
    node = GuardedNode('teardown_node', context=ros_context)
    node.create_publisher(String, 'teardown_topic', 1)
    node.create_subscription(String, 'teardown_topic', lambda msg: None, 1)
    node.create_service(Trigger, 'teardown_service', lambda request, response: response)
    node.create_client(Trigger, 'teardown_service')
    node.get_logger().info('on /rosout')  # its rosout publisher is in use
    assert 'teardown_node' in watcher.get_node_names()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter('always')
        node.destroy_node()
        node.destroy_node()  # again: nothing to do
    assert [str(w.message) for w in caught] == []
    assert 'teardown_node' not in watcher.get_node_names()
    assert '/teardown_service' not in dict(watcher.get_service_names_and_types())
    assert '/teardown_topic' not in dict(watcher.get_topic_names_and_types())
    with pytest.raises(InvalidHandle):
        with node.handle:
            pass
    node.get_logger().info('after its end: no publisher to take it, no crash')
    watcher.destroy_node()


def test_a_teardown_stuck_outside_the_gil_ends_with_one_line_and_code_0(probe, tmp_path):
    namespace = '/teardown_stuck'
    process = subprocess.Popen(
        [sys.executable, '-c', BLOCKED, '--ros-args', '-r', f'__ns:={namespace}'],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
        start_new_session=True, text=True, cwd=tmp_path)
    try:
        probe.wait_for(lambda: ('disk_sim', namespace) in
                       probe.node.get_node_names_and_namespaces()
                       or process.poll() is not None, 60.0, 'disk_sim in the graph')
        os.killpg(process.pid, signal.SIGINT)
        output, _ = process.communicate(timeout=SHUTDOWN_LIMIT + HELD_GRACE + 30.0)
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
            process.communicate()
    expected = stuck_line('disk_sim', 'rcl_publisher_fini')  # its first
    assert process.returncode == 0, output
    assert output.splitlines()[-1] == expected, output
    assert 'Timeout' not in output and 'Traceback' not in output, output


# disk_sim as its console script starts it, sent SIGINT exactly while nh_sim.main imports
# rclpy (the imports' half second, when a Ctrl-C used to be lost inside an import)
INTERRUPTED_IMPORT = '''
import os, signal, sys
class Interrupt:
    def find_spec(self, name, path=None, target=None):
        if name == 'rclpy':
            sys.meta_path.remove(self)
            os.kill(os.getpid(), signal.SIGINT)
        return None
sys.meta_path.insert(0, Interrupt())
from nh_sim.console import disk_sim
sys.exit(disk_sim())
'''


def test_a_ctrl_c_during_the_imports_ends_the_executable_with_code_0(tmp_path):
    process = subprocess.run([sys.executable, '-c', INTERRUPTED_IMPORT],
                             capture_output=True, text=True, timeout=60.0, cwd=tmp_path)
    assert process.returncode == 0, process.stderr
    assert process.stdout == process.stderr == ''  # no traceback, no node was built


# sleigh_sim whose steps "compile" forever: a Python loop in place of numba's compile (its
# passes are Python too), run where the simulator's compile runs numba's (a thread of its
# own, nh_sim.compiled.in_background); 'before' signals the process as the compile is about
# to begin, 'during' once it runs. The process must end without its exit handlers while the
# compile runs (os._exit): beside it they may find what it half made (logging.shutdown met
# a logging handler half made by an import of numba's compile, bench/start_stop.py
# --together, once in 3600 stops)
ENDLESS_COMPILE = '''
import atexit, os, signal, sys
import nh_sim.compiled as compiled
def endless(function):
    if not getattr(function, 'compilable', False):
        return function
    def compiling_forever(*args):
        atexit.register(print, 'exit handlers ran beside the compile', flush=True)
        print('compiling', flush=True)
        while True:
            pass
    return compiling_forever
compiled.compiled, compiled.enabled = endless, lambda: True  # numba's place, numba or not
import nh_sim.simulation as simulation
if {before!r}:
    in_background = simulation.in_background
    def signalled_first(call):
        os.kill(os.getpid(), signal.SIGINT)
        return in_background(call)
    simulation.in_background = signalled_first
from nh_sim.main import sleigh_sim
sys.exit(sleigh_sim())
'''


@pytest.mark.parametrize('before', [True, False], ids=['before the compile', 'during it'])
def test_a_stop_requested_by_the_compile_ends_it(probe, tmp_path, before):
    """The compile at start (nh_sim.compiled: the rattleback's 10 s of CPU, 20-30 s on a
    loaded machine) is not waited for: the simulator comes up and steps interpreted while
    it runs (/diagnostics: stepping compiling), and a SIGINT just before it or while it
    runs ends the executable with code 0 and nothing else said (before: every stop of
    rattleback_sim in bench/start_stop.py --together waited for its compile, 21-30 s, and
    two went past the bench's 30 s); its exit handlers do not run beside the compile (a
    wait for the compile's thread by Thread.join, interrupted by the stop, marked the
    thread dead: python/cpython#90882)."""
    namespace = '/teardown_compile' + ('_before' if before else '')
    diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
    process = subprocess.Popen(
        [sys.executable, '-c', ENDLESS_COMPILE.format(before=before), '--ros-args', '-r',
         f'__ns:={namespace}'], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
        stdin=subprocess.DEVNULL, start_new_session=True, text=True, cwd=tmp_path)
    try:
        if not before:
            assert 'compiling\n' in iter(process.stdout.readline, '')  # (its log may come first)
            probe.wait_for(lambda: (diagnostics_of(diagnostics, f'{namespace}/') or {}).get(
                'stepping') == 'compiling' or process.poll() is not None, 60.0,
                'the simulator up while it compiles')
            assert process.poll() is None
            os.killpg(process.pid, signal.SIGINT)
        output, _ = process.communicate(timeout=60.0)
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
            process.communicate()
    assert process.returncode == 0, output
    assert 'Traceback' not in output and 'cannot start' not in output, output
    assert 'compiling' not in output, output  # before: never begun (during: read above)
    assert 'exit handlers' not in output, output
