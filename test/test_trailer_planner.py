"""planner (plant: trailer, config/planner_trailer.yaml) steering trailer_sim
(config/trailer_sim.yaml, 2 trailers, with steering_input steering_rate) over real topics
in lock-step, the planner or the simulator started first (test_car_planner's Pair): the
car reaches goal poses with the steering and both hitches straight within 1 mm and
1 mrad; on the way the steering angle and rate stay within their limits and every hitch
angle below the jack-knife limit (trailer_sim faults there), and nothing is clipped; a
goal without room for one gear is refused with the reason."""

import math

import pytest
from rosutil import goal_msg, wait_answer
from test_car_planner import DONE, TOLERANCE, Pair

from nh_sim.models.trailer import SteeringRateCarWithTrailers

TRAILERS = SteeringRateCarWithTrailers.of_size(2)()  # trailer_sim's shipped values
HITCHES = ('hitch_1', 'hitch_2')


@pytest.fixture(scope='module', params=[True, False], ids=['planner-first', 'sim-first'])
def pair(request, module_probe):
    rig = Pair(module_probe, True, request.param, 'trailer')
    yield rig
    codes = rig.stop()
    assert codes == [0, 0], [p.output()[-3000:] for p in rig.processes]


def test_two_trailers_reach_goals_with_every_hitch_straight(pair):
    """A goal ahead, then back to the start in reverse (the hitches unstable there)."""
    for goal in [(2.0, 0.5, 0.3), (0.0, 0.0, 0.0)]:
        answer, (x, y, heading, steering), joints = pair.drive_to(goal)
        assert answer['state'] == 'arrived' and answer['state'] in DONE, answer
        rest = dict(zip(pair.rest_joints.name, pair.rest_joints.position))
        position = math.hypot(x - goal[0], y - goal[1])
        heading = abs(math.remainder(heading - goal[2], math.tau))
        bends = [abs(rest[h]) for h in HITCHES]
        named = [dict(zip(j.name, j.position)) for j in joints]
        rates = [dict(zip(j.name, j.velocity))['steering'] for j in joints]
        peak_hitch = max(abs(n[h]) for n in named for h in HITCHES)
        print(f'{pair.ns} {goal}: {position:.1e} m, {heading:.1e} rad, steering '
              f'{steering:.1e}, hitches {bends[0]:.1e}, {bends[1]:.1e} rad; corrections '
              f'{answer["corrections"]}; peaks steering {max(abs(n["steering"]) for n in named):.3f}'
              f' rad, {max(map(abs, rates)):.3f} rad/s, hitch {peak_hitch:.3f} rad')
        assert position <= TOLERANCE and max(heading, abs(steering), *bends) <= TOLERANCE
        assert len(joints) > 50
        assert max(abs(n['steering']) for n in named) <= TRAILERS.max_steering_angle
        assert max(map(abs, rates)) <= TRAILERS.max_steering_rate
        assert peak_hitch < TRAILERS.max_hitch_angle
        assert not [key for key in pair.sim() if key.startswith('clipped_')], pair.sim()
    assert pair.planner()['plant'] == 'trailer'


def test_a_goal_without_room_is_refused_with_the_reason(pair):
    """0.5 m sideways at the same heading: no single-gear path keeps the steering and the
    hitches within their limits (the car stays where it is)."""
    x, y, heading = pair.pose()
    msg = goal_msg(x - 0.5 * math.sin(heading), y + 0.5 * math.cos(heading), heading)
    pair.goal_pub.publish(msg)
    answer = wait_answer(pair.probe, pair.diagnostics, f'{pair.ns}/planner: planner', msg,
                         DONE, 30.0, f'{pair.ns}: the answer to a goal without room')
    assert answer['state'] == 'refused', answer
    assert 'keeps the steering within 0.6 rad and the hitches within 1.08 rad' \
        in answer['reason'], answer
