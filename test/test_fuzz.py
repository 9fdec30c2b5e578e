"""Fuzz over topics (issue 9, item 5): hostile but well-typed input, then the oracle.

For every simulator, hypothesis generates bounded streams of commands on the three
command topics (huge, subnormal, NaN and infinite values, wrong lengths; effort plans
with wrong joints, negative and overflowing times),
parameter sets of every ROS type (known and unknown names), ``~/reset`` and
``~/step`` calls. Afterwards the node must be alive, answer ``~/reset``, and
reproduce its free motion: paused, reset to a known state and stepped by
``~/step``, every published measurement equals an in-process
:class:`~nh_sim.simulation.Simulation` of the same model from the same state to
1e-9 (the model itself is checked against the text by the physics tests).
Examples are derandomised, so a CI run is repeatable.
"""

import math
import string

import numpy as np
import pytest
from builtin_interfaces.msg import Duration
from geometry_msgs.msg import Twist
from hypothesis import HealthCheck, Phase, given, settings, strategies as st
from nav_msgs.msg import Odometry
from rclpy.parameter import Parameter
from rcl_interfaces.srv import GetParameters
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray
from std_srvs.srv import Empty, Trigger
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from nh_sim.main import SIMULATORS
from nh_sim.nodes.sim_node import common_specs
from nh_sim.simulation import Simulation
from rosutil import stamp_seconds, started

NS = '/test_fuzz'
EXAMPLES = 15  # per simulator: 16 x 15 streams of up to 10 actions each
SPECIAL = [0.0, -0.0, 1e308, -1e308, 5e-324, -5e-324, 1e200, math.nan, math.inf, -math.inf]
# the free motions of the oracle: states with every velocity non-zero where there is one
FREE_MOTION = {
    'disk_sim': [0.1, -0.2, 0.3, 0.0, 0.7, 3.0],
    'sleigh_sim': [0.0, 0.0, 0.2, 0.4, 0.9],
    'roller_racer_sim': [0.0, 0.0, 0.0, 0.1, 0.2, 0.5],
    'unicycle_rotor_sim': [0.05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.1, 1.0, 9.0, 0.2],
    'cart_pendulum_sim': [0.0, 0.2, 0.1, 0.0],
    'satellite_sim': [1.0, 0.0, 0.0, 0.0, 0.05, 1.0, 0.02, 0.0, 0.5],
    'falling_disk_sim': [0.0, 0.0, 0.05, 0.0, 0.0, 0.1, 0.2, 9.0],
    'knife_edge_sim': [0.1, -0.2, 0.3, 0.4, 2.0],
    'heisenberg_sim': [0.3, -0.2, 0.1, 0.4, 0.5, -0.23],  # z' = y x' - x y'
    'toda_sim': [-1.0, 0.0, 0.5, 2.0, 0.4, -0.3, 0.2, -0.1],
    # Q a turn of 0.6 rad about axis 3, M = hat(m) with m = (0.3, -0.2, 0.5)
    'rigid_body_sim': [math.cos(0.6), -math.sin(0.6), 0.0, math.sin(0.6), math.cos(0.6), 0.0,
                       0.0, 0.0, 1.0, 0.0, -0.5, -0.2, 0.5, 0.0, -0.3, 0.2, 0.3, 0.0],
    # tilted 0.1 rad about axis 1, spinning -5 rad/s with a rock about axis 2
    'rattleback_sim': [math.cos(0.05), math.sin(0.05), 0.0, 0.0, 0.0, 0.5, -5.0, 0.1, -0.2],
    # turned 0.2 rad about axis 1, rolling and spinning
    'ball_sim': [0.1, -0.2, math.cos(0.1), math.sin(0.1), 0.0, 0.0, 2.0, -1.0, 3.0],
    # leaning and steering at 5 m/s (rear_wheel_rate = v/rR)
    'bicycle_sim': [0.1, -0.2, 0.3, 0.05, 0.0, 0.1, 0.0, 0.0, 0.2, -0.3, 16.7],
    # steered 0.3 rad: without a command the servo straightens it (the car stands)
    'car_sim': [0.1, -0.2, 0.3, 0.3, 0.0, 0.0, 0.5, 1.0, 1.5, 2.0],
    'trailer_sim': [0.1, -0.2, 0.3, 0.3, 0.0, 0.0, 0.5, 1.0, 1.5, 2.0, 0.2, -0.4],
}
ORACLE_PERIODS = 4

hostile_floats = st.one_of(st.sampled_from(SPECIAL),
                           st.floats(allow_nan=True, allow_infinity=True))
texts = st.text(alphabet=string.ascii_letters + string.digits + ' []:.,-_/', max_size=12)
parameter_values = st.one_of(
    st.booleans(), st.integers(-2**63, 2**63 - 1), hostile_floats, texts,
    st.lists(hostile_floats, min_size=1, max_size=12),
    st.lists(st.integers(-2**63, 2**63 - 1), min_size=1, max_size=8),
    st.lists(st.booleans(), min_size=1, max_size=4),
    st.lists(texts, min_size=1, max_size=4))


def well_typed_value(spec):
    """Values of the parameter's own type, in its range and out of it."""
    default = spec.default
    if isinstance(default, bool):
        return st.booleans()
    if isinstance(default, float) and spec.low is not None:
        return st.one_of(st.floats(spec.low, spec.high), hostile_floats,
                         st.sampled_from([spec.low, spec.high]))
    if isinstance(default, list) and default and isinstance(default[0], float):
        return st.lists(st.one_of(hostile_floats, st.floats(-10, 10)),
                        min_size=len(default), max_size=len(default))
    return parameter_values


def plan_of(names, stamp, points):
    """A ``trajectory_msgs/JointTrajectory`` as an effort plan (no checks of its own)."""
    msg = JointTrajectory(joint_names=names)
    msg.header.stamp.sec, msg.header.stamp.nanosec = stamp
    for effort, (sec, nanosec) in points:
        msg.points.append(JointTrajectoryPoint(
            effort=effort, time_from_start=Duration(sec=sec, nanosec=nanosec)))
    return msg


def actions(specs, input_names):
    """Streams of commands (often of the right length, with only the fields a vehicle
    realises; effort plans often with the right joints, in increasing time), parameter
    sets (often of the right type) and service calls."""
    inputs = len(input_names)
    efforts = st.one_of(st.lists(hostile_floats, min_size=inputs, max_size=inputs),
                        st.lists(hostile_floats, max_size=12))
    seconds = st.one_of(st.integers(0, 3), st.integers(-2**31, 2**31 - 1))
    nanoseconds = st.one_of(st.integers(0, 999_999_999), st.integers(0, 2**32 - 1))
    stamps = st.tuples(seconds, nanoseconds)
    names = st.one_of(st.just(list(input_names)), st.permutations(list(input_names)),
                      st.lists(texts, max_size=3))
    plans = st.tuples(names, stamps, st.lists(st.tuples(efforts, stamps), max_size=6))
    realisable = st.tuples(hostile_floats, hostile_floats).map(
        lambda vw: [vw[0], 0.0, 0.0, 0.0, 0.0, vw[1]])
    twists = st.one_of(realisable, st.lists(hostile_floats, min_size=6, max_size=6))
    by_spec = st.sampled_from(specs).flatmap(
        lambda spec: st.tuples(st.just('parameter'), st.just(spec.name),
                               st.one_of(well_typed_value(spec), parameter_values)))
    unknown = st.tuples(st.just('parameter'), st.just('no_such_parameter'), parameter_values)
    return st.lists(st.one_of(
        st.tuples(st.just('effort_cmd'), efforts), st.tuples(st.just('cmd_vel'), twists),
        st.tuples(st.just('effort_plan'), plans),
        by_spec, unknown, st.tuples(st.just('reset')), st.tuples(st.just('step'))),
        min_size=1, max_size=10)


def twist_of(values):
    msg = Twist()
    (msg.linear.x, msg.linear.y, msg.linear.z,
     msg.angular.x, msg.angular.y, msg.angular.z) = values
    return msg


def node_of(executable):
    return f'{NS}/{executable}/{executable}'


def attack(probe, executable, stream, publishers):
    node = node_of(executable)
    for action in stream:
        kind = action[0]
        if kind == 'effort_cmd':
            publishers['effort_cmd'].publish(Float64MultiArray(data=action[1]))
        elif kind == 'cmd_vel':
            publishers['cmd_vel'].publish(twist_of(action[1]))
        elif kind == 'effort_plan':
            publishers['effort_plan'].publish(plan_of(*action[1]))
        elif kind == 'parameter':
            try:
                parameter = Parameter(action[1], value=action[2])
            except (TypeError, ValueError):
                continue  # not a ROS parameter value at all: nothing to send
            probe.set_parameters(node, **{parameter.name: parameter.value})
        elif kind == 'reset':
            probe.call(Empty, f'{node}/reset', Empty.Request())
        else:
            probe.call(Trigger, f'{node}/step', Trigger.Request())
        probe.spin_for(0.005)


def restore_defaults(probe, executable):
    """Every run-time parameter back to its default (the attack may have set any)."""
    specs = [s for s in common_specs(SIMULATORS[executable]) if not s.read_only]
    results = probe.set_parameters(node_of(executable),
                                   **{s.name: s.default for s in specs if s.name != 'paused'})
    assert all(r.successful for r in results), [r.reason for r in results]


def measurements(executable, odom, joints):
    """The messages that carry the stamp: odom, or joint_states for a system without
    a pose (the Toda lattice)."""
    return odom if SIMULATORS[executable].has_pose() else joints


def measured(executable, odom, joints):
    """The newest (stamp, values) the simulator published, odom and joints together."""
    values = []
    message = measurements(executable, odom, joints)[-1]
    if SIMULATORS[executable].has_pose():
        pose, twist = message.pose.pose, message.twist.twist
        values += [pose.position.x, pose.position.y, pose.position.z, pose.orientation.w,
                   pose.orientation.x, pose.orientation.y, pose.orientation.z,
                   twist.linear.x, twist.linear.y, twist.angular.z]
    if SIMULATORS[executable].joint_names:
        values += list(joints[-1].position) + list(joints[-1].velocity)
    return stamp_seconds(message), np.array(values)


def expected(model, state):
    outputs = model.outputs(state)
    pose = [] if outputs.position is None else [
        *outputs.position, *outputs.orientation, outputs.linear_velocity[0],
        outputs.linear_velocity[1], outputs.angular_velocity[2]]
    return np.array([*pose, *outputs.joint_positions, *outputs.joint_velocities])


def check_free_motion_oracle(probe, executable, mode):
    """Paused, reset to a known state, stepped: equal to the in-process Simulation."""
    node = node_of(executable)
    model = SIMULATORS[executable]()
    state = FREE_MOTION[executable]
    odom = probe.listen(Odometry, f'{NS}/{executable}/odom')
    joints = probe.listen(JointState, f'{NS}/{executable}/joint_states')
    assert probe.set_parameters(node, paused=True)[0].successful
    restore_defaults(probe, executable)
    assert probe.set_parameters(node, initial_state=state)[0].successful
    probe.call(Empty, f'{node}/reset', Empty.Request())
    reference = Simulation.as_node(model, mode, state)  # the node's defaults
    start = expected(model, reference.state)
    probe.wait_for(lambda: measurements(executable, odom, joints)
                   and np.allclose(measured(executable, odom, joints)[1], start,
                                   rtol=0, atol=1e-12), 30.0, f'{executable} at the reset state')
    t_reset = measured(executable, odom, joints)[0]
    for _ in range(ORACLE_PERIODS):
        before = measured(executable, odom, joints)[0]
        assert probe.call(Trigger, f'{node}/step', Trigger.Request()).success
        probe.wait_for(lambda: measured(executable, odom, joints)[0] > before
                       and (not model.joint_names or stamp_seconds(joints[-1])
                            == stamp_seconds(measurements(executable, odom, joints)[-1])),
                       30.0, 'the stepped measurement')
        stamp, values = measured(executable, odom, joints)
        reference.run((stamp - t_reset) - reference.mode_time)
        np.testing.assert_allclose(values, expected(model, reference.state), rtol=0, atol=1e-9)
    assert probe.set_parameters(node, paused=False)[0].successful


@pytest.mark.parametrize('executable', sorted(SIMULATORS))
def test_simulator_survives_hostile_input_and_keeps_its_oracle(executable, module_probe):
    probe = module_probe
    process = started(executable, f'{NS}/{executable}', real_time_factor=5.0)
    try:
        publishers = {topic: probe.node.create_publisher(msg_type, f'{NS}/{executable}/{topic}',
                                                         10)
                      for topic, msg_type in (('effort_cmd', Float64MultiArray),
                                              ('cmd_vel', Twist),
                                              ('effort_plan', JointTrajectory))}
        probe.wait_for(lambda: probe.node.count_subscribers(
            f'{NS}/{executable}/effort_cmd') + probe.node.count_subscribers(
            f'{NS}/{executable}/cmd_vel') > 0, 15.0, f'{executable} started')
        model_class = SIMULATORS[executable]

        @settings(max_examples=EXAMPLES, deadline=None, derandomize=True, database=None,
                  suppress_health_check=list(HealthCheck),
                  phases=[Phase.explicit, Phase.generate])  # no shrinking: a dead node
        # makes every further example wait for its services
        @given(actions(common_specs(model_class), model_class.input_names))
        def survives(stream):
            attack(probe, executable, stream, publishers)
            # the node still serves, after all the stream provoked (its answer comes from
            # the executor that took the stream)
            answer = probe.call(GetParameters, f'{node_of(executable)}/get_parameters',
                                GetParameters.Request(names=['real_time_factor']))
            assert len(answer.values) == 1 and process.running(), process.output()[-3000:]

        survives()
        probe.call(Empty, f'{node_of(executable)}/reset', Empty.Request())
        check_free_motion_oracle(probe, executable, SIMULATORS[executable].modes[0])
        assert process.running()
    finally:
        code = process.stop()
    assert code == 0, process.output()[-3000:]
