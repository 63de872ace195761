"""Reactive pedestrians (sim/social_force.py): they make way for the robot and for each other,
where the scripted ones walk into it, and otherwise walk their route as the scripted ones do."""
import math

import pytest

from footpath_nav.sim import WorldError, load_world, parse_world
from footpath_nav.sim.core import Pedestrian
from footpath_nav.sim.social_force import SocialForcePedestrian, advance_walkers, robot_agent, static_boundaries

LENGTH, WIDTH = 0.508, 0.430  # the Jackal's footprint (mjcf.JACKAL)
DT = 0.01


def box_gap(rx, ry, ryaw, px, py, radius):
    """Distance between the robot's box and a walker's disc (negative: overlapping)."""
    c, s = math.cos(ryaw), math.sin(ryaw)
    lx, ly = c * (px - rx) + s * (py - ry), -s * (px - rx) + c * (py - ry)
    ox, oy = max(abs(lx) - LENGTH / 2, 0.0), max(abs(ly) - WIDTH / 2, 0.0)
    inside = -min(LENGTH / 2 - abs(lx), WIDTH / 2 - abs(ly)) if ox == oy == 0.0 else math.hypot(ox, oy)
    return inside - radius


def walker(waypoints, speed=1.2, boundaries=((), ()), **kw):
    spec = dict(waypoints=waypoints, speed=speed, loop=False, delay=0.0, pause=0.0, radius=0.25)
    spec.update(kw)
    return SocialForcePedestrian(spec, boundaries)


def run(walkers, robot=(0.0, 0.0, 0.0), robot_v=0.0, seconds=12.0):
    """Steps the walkers beside a robot driving straight at robot_v; -> the least robot-walker
    gap, the least walker-walker gap. Each walker's `reached` is how close it came to its
    second waypoint (its goal; it turns back there)."""
    x, y, yaw = robot
    least_robot, least_each_other = float("inf"), float("inf")
    for w in walkers:
        w.reached = float("inf")
    for k in range(int(round(seconds / DT))):
        x, y = x + robot_v * math.cos(yaw) * DT, y + robot_v * math.sin(yaw) * DT
        advance_walkers(walkers, robot_agent(x, y, yaw, robot_v, LENGTH, WIDTH), (k + 1) * DT, DT)
        for i, w in enumerate(walkers):
            w.reached = min(w.reached, math.hypot(w.x - w.wp[1][0], w.y - w.wp[1][1]))
            least_robot = min(least_robot, box_gap(x, y, yaw, w.x, w.y, w.radius))
            for o in walkers[i + 1:]:
                least_each_other = min(least_each_other, math.hypot(w.x - o.x, w.y - o.y) - w.radius - o.radius)
    return least_robot, least_each_other


@pytest.mark.parametrize("offset", [0.0, 0.1, -0.2])
def test_walker_makes_way_for_a_robot_standing_in_its_lane(offset):
    # Head-on, straight at a standing robot: a scripted walker would walk through it. The reactive
    # one steps aside (to its right when dead ahead) and walks on to its goal.
    w = walker([[6.0, offset], [-6.0, offset]])
    gap, _ = run([w], seconds=14.0)
    assert gap > 0.2, gap
    assert w.reached < 0.5, w.reached


def test_walker_turns_aside_early_for_a_robot_crossing_ahead():
    # The robot drives across the walker's way at 0.5 m/s; they would meet at the origin.
    w = walker([[0.0, -5.0], [0.0, 6.0]], speed=1.0)
    gap, _ = run([w], robot=(-2.5, 0.0, 0.0), robot_v=0.5, seconds=14.0)
    assert gap > 0.2, gap
    assert w.reached < 0.5, w.reached


def test_walker_overtakes_a_slow_robot_with_room():
    # Coming from behind at 1.4 m/s along the robot's line, the robot driving at 0.4 m/s.
    w = walker([[-4.0, 0.0], [10.0, 0.0]], speed=1.4)
    gap, _ = run([w], robot_v=0.4, seconds=14.0)
    assert gap > 0.2, gap
    assert w.reached < 0.5, w.reached


def test_two_walkers_meeting_pass_each_other():
    a, b = walker([[-5.0, 0.0], [5.0, 0.0]], speed=1.2), walker([[5.0, 0.05], [-5.0, 0.05]], speed=1.0)
    _, gap = run([a, b], robot=(0.0, 20.0, 0.0), seconds=14.0)  # the robot far away
    assert gap > 0.1, gap
    assert a.reached < 0.5 and b.reached < 0.5, (a.reached, b.reached)


def test_walker_squeezes_past_a_robot_in_a_corridor_without_touching_the_walls():
    # A corridor 2 m wide (walls at y = +-1, 0.15 m thick), the robot standing in its middle:
    # 0.78 m of room on either side for a walker 0.5 m across.
    walls = [dict(type="wall", p0=(-10.0, y), p1=(10.0, y), thickness=0.15) for y in (-1.075, 1.075)]
    w = walker([[6.0, 0.3], [-6.0, 0.3]], boundaries=static_boundaries(dict(obstacles=walls)))
    closest_wall = reached = float("inf")
    x, y, yaw = 0.0, 0.0, 0.0
    for k in range(1400):
        advance_walkers([w], robot_agent(x, y, yaw, 0.0, LENGTH, WIDTH), (k + 1) * DT, DT)
        closest_wall = min(closest_wall, 1.0 - abs(w.y) - w.radius)
        assert box_gap(x, y, yaw, w.x, w.y, w.radius) > 0.0
        reached = min(reached, math.hypot(w.x + 6.0, w.y - 0.3))
    assert closest_wall > 0.0, closest_wall
    assert reached < 0.5, reached


def test_alone_it_walks_its_route_as_the_scripted_walker_does():
    # There and back between (0, 0) and (4, 0) at 1 m/s, setting off at 2 s, standing 3 s at
    # each end, one round: the reactive walker is where the scripted one was less than 1 s
    # before (it speeds up and slows down over TAU = 0.5 s, the scripted one at once).
    spec = dict(waypoints=[[0.0, 0.0], [4.0, 0.0]], speed=1.0, loop=False, delay=2.0, pause=3.0, radius=0.25)
    scripted, reactive = Pedestrian(spec), SocialForcePedestrian(spec)
    far = robot_agent(0.0, 50.0, 0.0, 0.0, LENGTH, WIDTH)
    for k in range(1, 1601):
        t = k * DT
        advance_walkers([reactive], far, t, DT)
        if t < 2.0:
            assert (reactive.x, reactive.y) == (0.0, 0.0)  # not before its delay
        if k % 50 == 0:
            off = min(math.hypot(reactive.x - scripted.pose(t - lag)[0], reactive.y - scripted.pose(t - lag)[1])
                      for lag in [0.05 * i for i in range(21)])
            assert off < 0.25, (t, scripted.pose(t), (reactive.x, reactive.y))


def test_walkers_option_of_load_world():
    assert not any(p["reactive"] for p in load_world("outdoor_grass")["pedestrians"])
    assert all(p["reactive"] for p in load_world("outdoor_grass", walkers="reactive")["pedestrians"])
    assert all(p["reactive"] for p in load_world("random_outdoor_900", walkers="reactive")["pedestrians"])
    w = parse_world("name: x\nstart: {x: 0, y: 0}\ngoal: {forward: 5}\n"
                    "pedestrians:\n  - {waypoints: [[3, -2], [3, 2]], reactive: true}\n")
    assert w["pedestrians"][0]["reactive"] is True
    assert not load_world("outdoor_grass", walkers="scripted")["pedestrians"][0]["reactive"]
    with pytest.raises(WorldError, match="walkers must be one of"):
        load_world("outdoor_grass", walkers="polite")


@pytest.mark.parametrize("walkers", ["scripted", "reactive"])
def test_simulator_walker_and_a_robot_standing_on_its_way(walkers):
    # outdoor_grass's walker crosses the path at x = 8 from y = -5 to 5 and back (1.1 m/s, from
    # 2 s). The robot stands on that line: the scripted walker walks into it, the reactive one
    # goes round it every time.
    from footpath_nav.sim.core import Simulator
    sim = Simulator(load_world("outdoor_grass", walkers=walkers), camera=False, lidar=False, assist_timeout=0.0)
    sim.robot.set_pose(8.0, 0.0, 0.0)
    sim._set_qpos()
    least = float("inf")
    for _ in range(3000):  # 30 s: there and back, more than once
        sim.command(0.0, 0.0)
        sim.step()
        px, py, _ = sim.peds[0].pose(sim.t)
        least = min(least, box_gap(sim.robot.x, sim.robot.y, sim.robot.yaw, px, py, 0.25))
    if walkers == "scripted":
        assert least < 0.0
    else:
        assert least > 0.2, least
        assert not any(k.startswith("ped") for k in sim.touching)
