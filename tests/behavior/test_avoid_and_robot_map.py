"""The world model's robots (seen and told) and the walk bent round them."""

from __future__ import annotations

import math

from robotstadium.behavior.avoid import avoid
from robotstadium.localization.robot_map import RobotMap
from robotstadium.representations import Percepts, RobotPercept, RobotPose

POSE = RobotPose(0.0, 0.0, 0.0, 0.05, 0.05, True)


def _seen(t, *robots):
    return Percepts(t, "CameraTop", robots=tuple(RobotPercept(x, y, colour, math.atan2(y, x), 80, 60, 8) for x, y, colour in robots))


def test_a_robot_in_the_way_slows_the_walk_and_steps_it_aside():
    (vx, vy, vth), blocked = avoid((0.15, 0.0, 0.0), POSE, [(0.45, 0.05)])
    assert blocked and vx < 0.15 and vy < 0.0 and vth == 0.0  # robot a little to the left: step right
    (vx, vy, _), blocked = avoid((0.15, 0.0, 0.0), POSE, [(0.25, -0.05)])
    assert blocked and vx == 0.0 and vy > 0.0


def test_robots_beside_behind_far_or_beyond_the_target_are_not_in_the_way():
    for obstacle in [(0.4, 0.5), (-0.4, 0.0), (1.5, 0.0)]:
        assert avoid((0.15, 0.0, 0.0), POSE, [obstacle]) == ((0.15, 0.0, 0.0), False)
    assert not avoid((0.15, 0.0, 0.0), POSE, [(0.5, 0.0)], target_xy=(0.3, 0.0))[1]
    # a robot turned towards the obstacle walks into it: the field frame is taken into account
    turned = RobotPose(0.0, 0.0, math.pi / 2, 0.05, 0.05, True)
    assert avoid((0.15, 0.0, 0.0), turned, [(0.0, 0.45)])[1]


def test_seen_robots_go_to_the_field_merge_and_are_forgotten():
    rm = RobotMap("cyan")
    pose = RobotPose(1.0, 1.0, math.pi / 2, 0.05, 0.05, True)
    rm.see(_seen(0.0, (1.0, 0.0, "magenta")), pose)  # 1 m in front of a robot facing +y
    rm.see(_seen(0.1, (1.1, 0.0, "magenta")), pose)
    (o,) = rm.obstacles(0.2)
    assert math.dist((o.x_m, o.y_m), (1.0, 2.05)) < 0.01 and not o.teammate and o.source == "seen"
    rm.see(_seen(0.1, (3.0, 0.0, "cyan")), pose)  # an image already taken in: ignored
    assert len(rm.obstacles(0.2)) == 1
    assert rm.obstacles(10.0) == ()


def test_a_teammates_report_replaces_the_robot_of_our_colour_seen_near_it():
    rm = RobotMap("cyan")
    rm.see(_seen(0.0, (1.0, 0.0, "cyan"), (2.0, 0.0, "magenta")), POSE)
    obstacles = rm.obstacles(0.5, teammates={2: (1.2, 0.1, 0.4), 3: (-2.0, 0.0, 0.4)})
    assert sorted((o.source, o.teammate, round(o.x_m, 1)) for o in obstacles) == [
        ("seen", False, 2.0), ("told", True, -2.0), ("told", True, 1.2)]
    bad_pose = RobotPose(0.0, 0.0, 0.0, 2.0, 0.5, True)
    rm2 = RobotMap("cyan")
    rm2.see(_seen(0.0, (1.0, 0.0, "magenta")), bad_pose)
    assert rm2.obstacles(0.1) == ()


def test_near_the_ball_the_striker_contests_an_opponent_but_walks_round_a_teammate():
    from robotstadium.behavior.inputs import BehaviorInputs
    from robotstadium.localization.robot_map import RobotObstacle
    from robotstadium.representations import BallEstimate, MotionRequest, MotionStatus
    from robotstadium.team_player import TeamPlayer, TeamPlayerConfig

    player = TeamPlayer(TeamPlayerConfig(team_number=11, player_number=2, team_index=0))
    ball = BallEstimate(0.4, 0.0, 0.0, 0.0, 0.05, 0.0, True)  # within contest_ball_within_m, straight ahead
    inputs = BehaviorInputs(0.0, None, POSE, ball, MotionStatus("walk", False))
    walk = MotionRequest("walk", vx_mps=0.15, request_id=1)
    player.obstacles = (RobotObstacle(0.5, 0.05, False, "seen", 0.0),)
    assert player._around_robots(inputs, walk) == walk  # an opponent by the ball: contested
    player.obstacles = (RobotObstacle(0.21, 0.05, False, "seen", 0.0),)
    out = player._around_robots(inputs, walk)
    assert out.vx_mps == 0.0 and out.vy_mps == 0.0  # ... but not walked into
    player.obstacles = (RobotObstacle(0.3, 0.05, True, "seen", 0.0),)
    out = player._around_robots(inputs, walk)
    assert out.vx_mps < walk.vx_mps and out.vy_mps < 0.0  # a teammate: slowed, and stepped away from


def test_a_walk_to_a_spot_aims_beside_a_robot_on_the_way_and_keeps_its_side():
    from robotstadium.behavior.avoid import detour
    assert detour((0.0, 0.0), (2.0, 0.0), [(1.0, 0.8), (-0.5, 0.0), (2.5, 0.0)]) is None  # beside, behind, beyond
    assert detour((0.0, 0.0), (2.0, 0.0), [(2.05, 0.0)]) is None  # on the spot itself: its owner moves it
    on_line = detour((0.0, 0.0), (2.0, 0.0), [(1.0, 0.02), (1.5, 0.0)])
    assert on_line.around_xy == (1.0, 0.02) and on_line.aim_xy[1] < -0.4  # the nearer one, passed on the right
    right_of_line = detour((0.0, 0.0), (2.0, 0.0), [(1.0, -0.2)])
    assert right_of_line.aim_xy[1] > 0.2  # passed on the side away from the line
    # the line swings as we walk: the side stays for the same robot
    later = detour((0.5, -0.3), (2.0, 0.0), [(1.0, 0.05)], previous=on_line)
    assert later is not None and later.side == on_line.side
    # no room on that side (the touch line): the other
    near_line = detour((0.0, -1.6), (2.0, -1.6), [(1.0, -1.6)], half_width_m=2.0)
    assert near_line.aim_xy[1] > -1.6
