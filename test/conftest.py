"""Test isolation and the network rule (DEVELOPERS.md).

Before anything imports rclpy: DDS discovery is confined to this host and the
session gets its own random ROS domain, so parallel runs never cross and no
discovery traffic reaches the external network. ``NH_SIM_TEST_DOMAIN_ID`` chooses
the domain instead (for runs side by side that must not meet). Under pytest-xdist
(``-n 4``, the default in pytest.ini) worker k runs in domain base + 10 k, so the
workers' nodes never meet either: with ``NH_SIM_TEST_DOMAIN_ID=52``, domains 52, 62, 72, 82.
Stepping is interpreted (``NH_SIM_COMPILE=0`` unless set) but in test/test_compiled.py.
"""

import os
import random

os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
# the session's base, chosen once: xdist's workers inherit it from the controller
os.environ['NH_SIM_TEST_DOMAIN_ID'] = BASE = os.environ.get('NH_SIM_TEST_DOMAIN_ID') \
    or str(random.SystemRandom().randint(1, 71))  # + 30 <= 101
WORKER = int(os.environ.get('PYTEST_XDIST_WORKER', 'gw0').removeprefix('gw'))
os.environ['ROS_DOMAIN_ID'] = str(int(BASE) + 10 * WORKER)
os.environ.pop('ROS_STATIC_PEERS', None)
os.environ.setdefault('RCUTILS_LOGGING_BUFFERED_STREAM', '0')
# interpreted stepping in this process and every node it starts, unless asked for
# (NH_SIM_COMPILE=1 ./dev test ...): compiling a model costs 0.3-1.4 s of CPU
# (bench/compiling.py) and the suite starts hundreds (test_user_starts, 24 Dec, load
# average 55-70: passes in 254 s interpreted; compiled its 19 nodes at once missed the
# 60 s wait for diagnostics in all 3 cases, 941 s); test/test_compiled.py turns it on
# where it checks the compiled path
os.environ.setdefault('NH_SIM_COMPILE', '0')

import pytest  # noqa: E402

# The modules that keep a worker longest (worker seconds of a full run, 25 Dec), handed out
# first: xdist gives whole modules (--dist loadfile) to the workers as they free up, in
# collection order (--no-loadscope-reorder; its default sorts them by number of tests,
# which put these few long tests last and left one worker running them alone at the end).
# The rest keep pytest-randomly's order. Order only: a stale list costs time, no result.
LONGEST_FIRST = (
    'test_planner.py', 'test_gait_planner.py', 'test_compiled.py', 'test_composition.py',
    'test_stabiliser.py', 'test_car_planner.py', 'test_fuzz.py', 'test_user_starts.py',
    'test_outputs_over_topics.py', 'test_docs.py', 'test_declared_sim.py',
    'test_trailer_planner.py', 'test_plant_parameters.py', 'test_bicycle_compiled.py',
    'test_bicycle.py', 'test_bicycle_heading.py', 'test_declared.py', 'test_disk_sim.py',
    'test_effort_plans.py', 'test_system_file_mechanics.py', 'test_bicycle_free_running.py')


@pytest.hookimpl(trylast=True)
def pytest_collection_modifyitems(items):
    """The longest modules first (a stable sort: within them, and among the others, the
    shuffled order stays)."""
    rank = {name: i for i, name in enumerate(LONGEST_FIRST)}
    items.sort(key=lambda item: rank.get(item.path.name, len(rank)))


@pytest.fixture
def ros_context():
    """A fresh rclpy Context for one test, shut down afterwards."""
    import rclpy
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        yield context
    finally:
        context.try_shutdown()


@pytest.fixture
def probe(ros_context):
    """A probe node (see :mod:`rosutil`) in the test's own context."""
    from rosutil import Probe
    node = Probe(ros_context)
    try:
        yield node
    finally:
        node.close()


@pytest.fixture(scope='module')
def module_probe():
    """A probe shared by the tests of one module, in a Context of its own, for modules
    whose started processes and subscriptions serve several tests."""
    import rclpy
    from rosutil import Probe
    context = rclpy.Context()
    rclpy.init(context=context)
    node = Probe(context)
    try:
        yield node
    finally:
        node.close()
        context.try_shutdown()


@pytest.fixture
def processes():
    """Started executables (:class:`rosutil.NodeProcess`) a test appends; stopped after it,
    each must exit 0."""
    running = []
    yield running
    from rosutil import stop_all
    codes = stop_all(running)
    assert all(code == 0 for code in codes), [p.output()[-2000:] for p in running]
