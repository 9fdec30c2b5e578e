"""recorder and the MCAP reading (issue 12, item 5).

One run for the module: disk_sim driven by a short cmd_vel stream, a recorder of
odom, joint_states and cmd_vel beside a probe that sees the same messages live, and
a second recorder killed with SIGKILL. The recording must hold every message seen
live under its publisher's sequence number, in order, equal (read back as ROS
messages, and decoded independently from the schema the file carries, as Foxglove
does), except one the recorder counted as lost (a reliable KEEP_LAST publisher drops
what a busy reader has not taken); it must follow the MCAP ROS 2 profile; a
truncated file must give one line, not a traceback.
"""

import signal
import subprocess
import sys

import numpy as np
import pytest
import yaml
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState

from nh_sim import recording
from nh_sim.demos.plot_recording import series
from rosutil import REPO, NodeProcess, Probe, diagnostics_of, run_to_exit, shipped_parameters

NS = '/test_recorder'
TOPICS = {f'{NS}/odom': Odometry, f'{NS}/joint_states': JointState, f'{NS}/cmd_vel': Twist}
TYPES = {f'{NS}/odom': 'nav_msgs/msg/Odometry', f'{NS}/joint_states': 'sensor_msgs/msg/JointState',
         f'{NS}/cmd_vel': 'geometry_msgs/msg/Twist'}


@pytest.fixture(scope='module')
def run(tmp_path_factory):
    """(recording, {topic: messages seen live}, killed recorder's file, recorder output,
    messages the recorder reported lost); odometry and joints seen live as (publisher's
    sequence number, message)."""
    import rclpy
    folder = tmp_path_factory.mktemp('recordings')
    output, killed = folder / 'run.mcap', folder / 'killed.mcap'
    topics = 'topics:=[odom, joint_states, cmd_vel]'
    context = rclpy.Context()
    rclpy.init(context=context)
    probe = Probe(context)
    sim = NodeProcess('disk_sim', '-r', f'__ns:={NS}', '-p', 'cmd_vel_timeout:=1.0')
    recorders = [NodeProcess('recorder', '-r', f'__ns:={NS}', '-p', topics,
                             '-p', f'output:={path}') for path in (output, killed)]
    try:
        boxes = {topic: probe.record(cls, topic, numbered=True)
                 for topic, cls in TOPICS.items() if cls is not Twist}
        probe.listen(Odometry, f'{NS}/odom')  # for waiting
        diagnostics = probe.listen(DiagnosticArray, '/diagnostics')
        pub = probe.publisher(Twist, f'{NS}/cmd_vel')
        probe.wait_for(lambda: pub.get_subscription_count() >= 3, 20.0,
                       'cmd_vel matched by disk_sim and both recorders')

        def recording_all():
            status = diagnostics_of(diagnostics, f'{NS}/recorder') or {}
            return status.get('_message') == 'recording' and int(status['messages']) > 0
        probe.wait_for(recording_all, 20.0, 'the recorder recording all its topics')
        # the live window opens once both recorders are in the graph on every topic the
        # simulator publishes, and a few periods later (a message the simulator sent before
        # it matched a recorder's reader never reaches that recorder)
        probe.wait_for(lambda: all(probe.node.count_subscribers(topic) >= 3 for topic in boxes),
                       20.0, 'both recorders subscribed')
        probe.wait_messages(f'{NS}/odom', 5)
        marks = {topic: len(box) for topic, box in boxes.items()}
        sent = []
        for k in range(40):  # 40 commands, each one different, each for 3 odometry periods
            msg = Twist()
            msg.linear.x, msg.angular.z = 0.2 + 0.005 * k, 0.8
            pub.publish(msg)
            sent.append(msg)
            probe.wait_messages(f'{NS}/odom', 3)
        ends = {topic: len(box) for topic, box in boxes.items()}
        # the window closes ten periods before the simulator stops: what a publisher sends
        # just before it goes may reach one reader and not another
        probe.wait_messages(f'{NS}/odom', 10)
        assert sim.stop() == 0, sim.output()
        # the last messages have reached the recorder once its count stands still over two
        # of its reports made after the simulator stopped
        since = len(diagnostics)
        probe.wait_for(lambda: len(counts := recorded_counts(diagnostics[since:], output)) >= 2
                       and counts[-1] == counts[-2], 30.0, 'the recorder to take the last messages')
        recorders[1].process.send_signal(signal.SIGKILL)
        recorders[1].process.wait(10)
        recorders[1].stop()
        code = recorders[0].stop()
        assert code == 0, recorders[0].output()
        lost = int(diagnostics_of(diagnostics, f'{NS}/recorder')['messages_lost'])
        live = {topic: box[marks[topic]:ends[topic]] for topic, box in boxes.items()}
        yield output, live, killed, recorders[0].output(), lost, sent
    finally:
        for process in [sim, *recorders]:
            if process.running():
                process.stop()
        probe.close()
        context.try_shutdown()


def recorded_counts(diagnostics, path) -> list[int]:
    """The message counts reported in ``diagnostics`` by the recorder writing ``path``."""
    return [int(values['messages']) for array in diagnostics for status in array.status
            if (values := {kv.key: kv.value for kv in status.values}).get('output') == str(path)]


def recorded(path):
    by_topic = {topic: [] for topic in TOPICS}
    for item in recording.read(path):
        by_topic[item.topic].append(item)
    return by_topic


def test_every_message_seen_live_is_recorded_in_order_and_equal(run):
    output, live, _, log, lost, sent = run
    by_topic = recorded(output)
    gaps = 0
    for topic, seen in live.items():
        assert len(seen) >= 30, (topic, len(seen))
        numbers = [item.sequence for item in by_topic[topic]]
        assert numbers == sorted(set(numbers)), topic  # one publisher, in its order
        gaps += sum(b - a - 1 for a, b in zip(numbers, numbers[1:]))
        in_file = {item.sequence: item.message for item in by_topic[topic]}
        assert [m for n, m in seen if n in in_file and in_file[n] != m] == [], topic
        # a message seen live and not recorded lies in a gap of the file's numbers
        missing = [n for n, _ in seen if n not in in_file]
        assert all(numbers[0] < n < numbers[-1] for n in missing), (topic, missing)
        assert {item.type_name for item in by_topic[topic]} == {TYPES[topic]}
        log_times = [item.log_time for item in by_topic[topic]]
        assert log_times == sorted(log_times)
    assert lost == gaps  # every gap in the file was reported as lost, and only those
    assert [item.message for item in by_topic[f'{NS}/cmd_vel']] == sent
    stamps = [recording_stamp(item.message) for item in by_topic[f'{NS}/odom']]
    assert stamps == sorted(stamps) and stamps[-1] > stamps[0]
    total = sum(len(items) for items in by_topic.values())
    assert f'{total} messages written' in log


def recording_stamp(msg) -> float:
    return msg.header.stamp.sec + 1e-9 * msg.header.stamp.nanosec


def test_the_file_follows_the_ros2_profile_and_its_schemas_decode_it(run):
    """What ros2 bag and Foxglove rely on, read with the mcap library alone."""
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory
    output, *_ = run
    ours = recorded(output)
    with open(output, 'rb') as stream:
        reader = make_reader(stream, validate_crcs=True, decoder_factories=[DecoderFactory()])
        assert reader.get_header().profile == 'ros2'
        summary = reader.get_summary()
        channels = {c.topic: c for c in summary.channels.values()}
        assert set(channels) == set(TOPICS)
        # ros2 bag info reads the counts from the statistics, the distro from 'rosbag2'
        assert summary.statistics.message_count == sum(len(items) for items in ours.values())
        assert [m.metadata for m in reader.iter_metadata() if m.name == 'rosbag2'] == [
            {'ROS_DISTRO': 'jazzy'}]
        for topic, channel in channels.items():
            schema = summary.schemas[channel.schema_id]
            assert (schema.name, schema.encoding) == (TYPES[topic], 'ros2msg')
            assert channel.message_encoding == 'cdr'
            offered = yaml.safe_load(channel.metadata['offered_qos_profiles'])
            assert [q['reliability'] for q in offered] == [1]  # the publisher's: reliable
        # decoded from the schema text alone (no ROS message classes)
        independent = {topic: [] for topic in TOPICS}
        for _, channel, _, decoded in reader.iter_decoded_messages(log_time_order=True):
            independent[channel.topic].append(decoded)
    odom = [(m.header.stamp.sec, m.header.stamp.nanosec, m.child_frame_id,
             m.pose.pose.position.x, m.pose.pose.position.y, m.pose.pose.orientation.z,
             m.twist.twist.linear.x, tuple(m.pose.covariance))
            for m in independent[f'{NS}/odom']]
    assert odom == [(m.header.stamp.sec, m.header.stamp.nanosec, m.child_frame_id,
                     m.pose.pose.position.x, m.pose.pose.position.y, m.pose.pose.orientation.z,
                     m.twist.twist.linear.x, tuple(m.pose.covariance))
                    for m in (item.message for item in ours[f'{NS}/odom'])]
    joints = [(list(m.name), list(m.position), list(m.velocity), list(m.effort))
              for m in independent[f'{NS}/joint_states']]
    assert joints == [(list(m.name), list(m.position), list(m.velocity), list(m.effort))
                      for m in (item.message for item in ours[f'{NS}/joint_states'])]


def test_plot_series_are_the_recorded_odometry_and_joints(run):
    output, *_ = run
    ours = recorded(output)
    paths, joints = series(output)
    odom = [item.message for item in ours[f'{NS}/odom']]
    assert paths[f'{NS}/odom'].tolist() == [
        [recording_stamp(m), m.pose.pose.position.x, m.pose.pose.position.y] for m in odom]
    steps = np.diff(paths[f'{NS}/odom'][:, 1:], axis=0)
    assert np.hypot(*steps.T).sum() > 0.3  # it was driven
    states = joints[f'{NS}/joint_states']
    assert states.names == ['steer', 'wheel']
    assert states.velocity == [list(item.message.velocity)
                               for item in ours[f'{NS}/joint_states']]


def test_a_truncated_file_gives_one_line_not_a_traceback(run, tmp_path):
    output, _, killed, *_ = run
    data = output.read_bytes()
    cut = tmp_path / 'cut.mcap'
    cut.write_bytes(data[:len(data) // 2])
    for path in (cut, killed, tmp_path / 'absent.mcap'):
        with pytest.raises(recording.RecordingError) as error:
            list(recording.read(path))
        assert str(path) in str(error.value) and '\n' not in str(error.value)
    with pytest.raises(recording.RecordingError, match='truncated'):
        list(recording.read(killed))  # SIGKILL: no summary, no footer
    plot = subprocess.run([sys.executable, '-m', 'nh_sim.demos.plot_recording', str(cut)],
                          capture_output=True, text=True, timeout=60)
    assert plot.returncode == 2
    assert plot.stderr.strip().splitlines() == [f'plot: {cut}: truncated (no MCAP footer at '
                                                f'its end: the writer did not close it, e.g. '
                                                f'it was killed)']


@pytest.mark.parametrize('args, name', [
    (['-p', 'types:=[std_msgs/msg/String]'], 'types'),          # one type for four topics
    (['-p', 'topics:=[a]', '-p', 'types:=[no_msgs/msg/Nothing]'], 'types'),
    (['-p', f'output:={REPO / "README.md"}'], 'output'),         # exists
    (['-p', 'topics:=[odom, 1st]'], 'topics'),
])
def test_bad_recorder_parameters_exit_2_with_a_reason(args, name):
    code, output = run_to_exit('recorder', *args)
    lines = [line for line in output.splitlines() if 'invalid parameter' in line]
    assert code == 2 and len(lines) == 1 and f"'{name}'" in lines[0], output


def test_given_types_are_recorded_before_any_publisher_exists(ros_context, probe, tmp_path):
    from rclpy.parameter import Parameter
    from std_msgs.msg import String
    from rclpy.serialization import serialize_message
    from nh_sim.nodes import recorder_node
    from nh_sim.nodes.recorder_node import RecorderNode
    output = tmp_path / 'given.mcap'
    recorder = RecorderNode('given_recorder', context=ros_context, parameter_overrides=[
        Parameter('topics', value=['/test_recorder_given']),
        Parameter('types', value=['std_msgs/msg/String']),
        Parameter('output', value=str(output))])
    probe.executor.add_node(recorder)
    try:
        pub = probe.publisher(String, '/test_recorder_given')  # matched: already subscribed
        sent = [String(data=f'message {k}') for k in range(5)]
        for msg in sent:
            pub.publish(msg)
        probe.wait_for(lambda: recorder._writer.message_count == 5, 10.0, 'five recorded')
        # what the middleware says of later messages: the publisher's 9th (6-8 lost), a
        # restarted publisher's first (no loss), a number the middleware does not give
        later = [(9, 'ninth'), (1, 'restarted'), (recorder_node.SEQUENCE_UNSUPPORTED, 'none')]
        for number, text in later:
            recorder._record('/test_recorder_given', serialize_message(String(
                data=text)), {'publication_sequence_number': number, 'source_timestamp': 0})
        assert recorder.messages_lost == 3
    finally:
        probe.executor.remove_node(recorder)
        recorder.destroy_node()  # closes the file
    items = list(recording.read(output))
    assert [item.message for item in items] == sent + [String(data=t) for _, t in later]
    assert [item.sequence for item in items] == [1, 2, 3, 4, 5, 9, 1, 8]  # 8: the file's 8th


def test_a_type_not_installed_is_read_through_the_files_schema(tmp_path):
    """A file from another writer (mcap-ros2-support's) with a type this machine lacks."""
    from mcap_ros2.writer import Writer
    path = tmp_path / 'foreign.mcap'
    with open(path, 'wb') as stream:
        writer = Writer(stream)
        schema = writer.register_msgdef('absent_msgs/msg/Point2', 'float64 x\nfloat64 y\n')
        for k in range(3):
            writer.write_message('/points', schema, {'x': 1.5 * k, 'y': -k}, log_time=k)
        writer.finish()
    items = list(recording.read(path))
    assert [(i.topic, i.type_name, i.message.x, i.message.y) for i in items] == [
        ('/points', 'absent_msgs/msg/Point2', 1.5 * k, -k) for k in range(3)]


def test_the_config_names_declared_parameters():
    from nh_sim.nodes.recorder_node import SPECS
    values = shipped_parameters('recorder')
    specs = {spec.name: spec for spec in SPECS}
    assert set(values) <= set(specs)
    for name, value in values.items():
        assert type(value) is type(specs[name].default) and specs[name].problem(value) is None
    assert values['topics'] == specs['topics'].default


def test_a_type_name_read_from_a_file_never_imports_another_module():
    """Data is never code: a recording's type name imports only an installed interface
    package that defines that message (``this`` prints on import: it must stay unloaded)."""
    sys.modules.pop('this', None)
    for name in ('this/msg/X', 'this/X', 'os/path', '../../etc/msg/passwd', 'nav_msgs/msg/No',
                 '__main__/msg/X', 'nav_msgs.msg/Odometry'):
        with pytest.raises(recording.RecordingError):
            recording.message_class(name)
    assert 'this' not in sys.modules
    assert recording.message_class('nav_msgs/msg/Odometry').__name__ == 'Odometry'
