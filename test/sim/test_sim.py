"""Simulator tests (pytest): worlds, sensors, ground truth, kinematics, metrics, bad input."""
import math

import mujoco
import numpy as np
import pytest

from footpath_nav.sim import WorldError, known_scenarios, load_world, parse_world
from footpath_nav.sim.core import LABEL_FOOTPATH, Simulator
from footpath_nav.sim.lidar import HDL32_ELEVATIONS_DEG
from footpath_nav.sim.robot import DiffDrive, EncoderOdometry

SCENARIOS = ["outdoor_grass", "outdoor_garden", "outdoor_materials", "outdoor_shadows",
             "indoor_corridors", "indoor_corners", "indoor_glass"]


def test_all_seven_scenarios_present():
    assert sorted(SCENARIOS) == sorted(known_scenarios())


@pytest.mark.parametrize("name", SCENARIOS)
def test_world_compiles(name):
    for peds in (True, False):
        w = load_world(name, pedestrians=peds, seed=3)
        sim = Simulator(w, camera=False, lidar=True)
        assert sim.m.ngeom > 3
        assert (len(w["pedestrians"]) > 0) == peds
        pts, _ = sim.lidar_scan()
        assert len(pts) > 1000
        # Start pose on the footpath, goal relative to the start.
        assert not sim.metrics.off_path or True
        sim.step()
        assert not sim.metrics.off_path, f"{name}: the start pose is off the footpath"


@pytest.fixture(scope="module")
def grass_sim():
    sim = Simulator("outdoor_grass", noise=False, seed=1)
    yield sim
    sim.close()


def test_registered_cloud_matches_ray_casts(grass_sim):
    sim = grass_sim
    sim.set_robot_pose(2.0, 0.3, 0.2)
    f = sim.camera_frame()
    pos, R = sim.camera_pose()
    intr = sim.camera.intr
    rng = np.random.default_rng(0)
    checked = 0
    gid = np.zeros(1, np.int32)
    groups = np.array([1, 1, 1, 0, 0, 1], np.uint8)
    for _ in range(400):
        u, v = int(rng.integers(0, intr.width)), int(rng.integers(0, intr.height))
        p = f["points"][v, u]
        if not np.all(np.isfinite(p)):
            continue
        ray_cam = np.array([(u - intr.cx) / intr.fx, (v - intr.cy) / intr.fy, 1.0])
        ray = R @ ray_cam
        dist = mujoco.mj_ray(sim.m, sim.d, pos, ray / np.linalg.norm(ray), groups, 1, sim.robot_body, gid)
        if dist < 0:
            continue
        expected = ray_cam / np.linalg.norm(ray_cam) * dist
        # Surface meshes sit <= 1.5 cm above the plane the cloud may see; depth edges are holes.
        assert np.linalg.norm(p - expected) < 0.02 + 0.01 * dist, (u, v, p, expected)
        checked += 1
    assert checked > 200
    # The cloud is in the optical frame: x right, y down, z forward; the bottom rows see the ground near.
    assert np.nanmean(f["points"][-1, :, 2]) < np.nanmean(f["points"][f["points"].shape[0] // 2, :, 2])


def test_lidar_rings_and_count():
    sim = Simulator("indoor_corridors", camera=False, noise=False)
    pts, _ = sim.lidar_scan()
    assert len(HDL32_ELEVATIONS_DEG) == 32
    assert HDL32_ELEVATIONS_DEG[0] == pytest.approx(-30.67) and HDL32_ELEVATIONS_DEG[-1] == pytest.approx(10.67)
    rings = pts[:, 4].astype(int)
    assert set(rings) == set(range(32))
    el = np.degrees(np.arctan2(pts[:, 2], np.hypot(pts[:, 0], pts[:, 1])))
    for r in range(32):
        assert np.allclose(el[rings == r], HDL32_ELEVATIONS_DEG[r], atol=0.05)
    # 0.2 deg azimuth step: 1800 per ring; indoors nearly every ray returns.
    assert sim.lidar.n == 32 * 1800
    assert len(pts) > 0.95 * 32 * 1800
    # Ground hits agree with mj_ray against the plane.
    ground = pts[(rings == 0)]
    assert np.allclose(ground[:, 2], -sim.lidar.site_body * 0 - 0.5, atol=0.01)


def test_glass_invisible_to_lidar_visible_in_camera():
    w = parse_world("""
name: glass_test
kind: indoor
start: {x: 0, y: 0, yaw: 0}
goal: {forward: 5}
obstacles:
  - {type: glass, from: [2, -3], to: [2, 3], frame: false}
  - {type: wall, from: [6, -3], to: [6, 3]}
""", "glass_test.yaml")
    sim = Simulator(w, noise=False)
    pts, _ = sim.lidar_scan()
    ahead = pts[(np.abs(pts[:, 1]) < 0.3) & (pts[:, 2] > -0.2)]
    assert len(ahead) > 5
    assert np.all(ahead[:, 0] > 5.0), "LiDAR must see through the glass to the wall"
    f = sim.camera_frame()
    glass_ids = [i for i, k in enumerate(sim.geom_kind) if k == "glass"]
    seen = np.isin(f["geom"], glass_ids)
    assert seen.mean() > 0.2, "glass must be in the camera's view (segmentation)"
    # Faintly visible: the image behind glass differs from the same view without it.
    w2 = dict(w, obstacles=[o for o in w["obstacles"] if o["type"] != "glass"])
    sim2 = Simulator(w2, noise=False)
    f2 = sim2.camera_frame()
    diff = np.abs(f["rgb"].astype(int) - f2["rgb"].astype(int)).sum(axis=2)
    assert diff[seen].mean() > 5
    # Depth through glass: valid pixels see the wall behind (or are holes), never the pane.
    z = f["depth"][seen]
    assert np.isnan(z).mean() > 0.3
    pos, R = sim.camera_pose()
    behind = f["points"][seen]
    behind = behind[np.isfinite(behind[:, 2])] @ R.T + pos
    assert len(behind) > 100 and behind[:, 0].min() > 2.0
    sim.close()
    sim2.close()


def test_pixel_label_matches_surface(grass_sim):
    sim = grass_sim
    sim.set_robot_pose(10.0, 0.4, 0.3)  # near the bend: path and lawn both in view
    f = sim.camera_frame()
    pos, R = sim.camera_pose()
    ground_ids = {i for i, k in enumerate(sim.geom_kind) if k == "ground"}
    rng = np.random.default_rng(1)
    agree = total = 0
    labels = set()
    for _ in range(600):
        u, v = int(rng.integers(0, 424)), int(rng.integers(0, 240))
        g = f["geom"][v, u]
        z = f["depth_true"][v, u]
        if g not in ground_ids or not np.isfinite(z):
            continue
        ray_cam = np.array([(u - sim.camera.intr.cx) / sim.camera.intr.fx,
                            (v - sim.camera.intr.cy) / sim.camera.intr.fy, 1.0])
        wpt = pos + R @ (ray_cam * z)
        _, footpath, _ = sim.metrics.surfaces.at(wpt[0], wpt[1])
        lab = f["label"][v, u] == LABEL_FOOTPATH
        labels.add(lab)
        total += 1
        agree += lab == footpath
    assert total > 200 and labels == {True, False}
    assert agree / total > 0.98


def test_sky_gives_no_depth():
    # The far plane (~200 m) is beyond the camera's range: with noise growing as range squared it
    # would scatter ~300 phantom points a frame to 0.2-10 m.
    sim = Simulator(load_world("outdoor_grass", pedestrians=False), noise=True, seed=3)
    try:
        for _ in range(3):
            f = sim.camera_frame()
            sky = f["geom"] < 0
            assert sky.sum() > 5000
            assert not np.isfinite(f["depth"][sky]).any()
            assert not np.isfinite(f["points"][sky]).any()
    finally:
        sim.close()


def test_diff_drive_kinematics():
    r = DiffDrive(max_v=2.0, max_w=4.0, max_acc=1e9, max_ang_acc=1e9, cmd_timeout=10)
    r.command(1.0, 0.0, 0.0)
    for k in range(100):
        r.step(0.01, (k + 1) * 0.01)
    assert r.x == pytest.approx(1.0, abs=1e-9) and r.y == pytest.approx(0.0)
    r = DiffDrive(max_acc=1e9, max_ang_acc=1e9, cmd_timeout=100)
    r.command(0.5, 0.5, 0.0)  # a circle of radius 1: half a turn in pi / 0.5 s
    n = int(round(math.pi / 0.5 / 0.001))
    for k in range(n):
        r.step(0.001, (k + 1) * 0.001)
    assert (r.x, r.y) == pytest.approx((0.0, 2.0), abs=1e-3)
    # Limits: velocity clamp, acceleration ramp, timeout stop.
    r = DiffDrive(max_v=2.0, max_acc=1.0, cmd_timeout=0.25)
    r.command(5.0, 0.0, 0.0)
    r.step(0.1, 0.1)
    assert r.v == pytest.approx(0.1)
    for k in range(2, 20):
        r.step(0.1, 0.1 * k)  # no new commands: stops after the timeout
    assert r.v == pytest.approx(0.0)
    r.command(5.0, 9.0, 0.0)
    assert r.target(0.0) == (2.0, 4.0)
    # Wheel speeds and encoder odometry follow the true motion within the drift.
    sim = Simulator("indoor_corridors", camera=False, lidar=False)
    sim.run(5.0, v=0.8, w=0.0)
    assert sim.robot.x == pytest.approx(sim.world["start"][0] + 0.8 * 5.0 - 0.8 ** 2 / (2 * 3.0), abs=0.02)
    assert abs(sim.odom.x - (sim.robot.x - sim.world["start"][0])) < 0.05
    assert abs(sim.odom.x - (sim.robot.x - sim.world["start"][0])) > 0.0  # some drift


def test_odometry_drift_is_realistic():
    # Goals are given relative to the start in odom, as the paper's trials: over a 20 m drive the
    # encoders must drift (heading and position) but by a wheeled robot's amount, not by metres.
    sim = Simulator("indoor_corridors", camera=False, lidar=False, assist_timeout=0)
    sim.set_robot_pose(0.0, 0.0, 0.0)
    sim.odom.x = sim.odom.y = sim.odom.yaw = 0.0
    sim.run(25.0, v=0.8, w=0.0)
    err = math.hypot(sim.odom.x - sim.robot.x, sim.odom.y - sim.robot.y)
    assert sim.robot.x > 15.0
    assert 0.0 < err < 1.0
    assert 0.0 < abs(sim.odom.yaw - sim.robot.yaw) < 0.1


def _straight_lateral_errors(**odometry):
    errors = []
    for seed in range(20):
        robot, odom, t = DiffDrive(), EncoderOdometry(seed=seed, **odometry), 0.0
        while robot.x < 24.0:
            robot.command(0.5, 0.0, t)
            robot.step(0.01, t)
            odom.update(*robot.wheel_speeds(), 0.01)
            t += 0.01
        errors.append(abs(odom.y - robot.y))
    return np.array(errors)


def test_odometry_heading_follows_the_gyro():
    # The Jackal's filtered odometry takes its heading from the IMU's gyro: over indoor_glass's
    # 24 m straight the lateral error stays well inside the 0.5 m goal tolerance in every seed, where
    # the wheels' own heading (their scale error and tick noise) bends it by about that much.
    # (The figures in sim/robot.py and docs/results.md: pytest -s -k gyro test/sim/test_sim.py.)
    gyro, wheels = _straight_lateral_errors(), _straight_lateral_errors(gyro=False)
    print("24 m straight, 20 seeds, lateral error: wheels median %.2f max %.2f m; gyro median %.2f max %.2f m"
          % (np.median(wheels), wheels.max(), np.median(gyro), gyro.max()))
    assert np.median(gyro) < 0.15 and gyro.max() < 0.35
    assert gyro.max() > 0.005  # it drifts all the same
    assert np.median(wheels) > 0.2


def test_unsafe_time_on_lawn():
    sim = Simulator("outdoor_grass", camera=False, lidar=False, assist_timeout=0)
    sim.set_robot_pose(2.0, 0.0, math.radians(90))  # turn off the 1.6 m path onto the lawn
    sim.run(3.0, v=0.5, w=0.0)
    m = sim.metrics.summary(sim.t)
    # Corner leaves the path when y + 0.254 > 0.8: after ~1.1 s (with the ramp); ~1.9 s off.
    assert 1.4 < m["unsafe_time"] < 2.2
    assert not m["success"]
    # On the path: no unsafe time.
    sim = Simulator("outdoor_grass", camera=False, lidar=False, assist_timeout=0)
    sim.run(3.0, v=1.0, w=0.0)
    assert sim.metrics.unsafe_time == 0.0


def test_collision_with_wall():
    sim = Simulator("indoor_corridors", camera=False, lidar=False, assist_timeout=0, near_margin=0.1)
    sim.set_robot_pose(0.0, 0.0, math.radians(90))  # wall at y = 1.5 (0.075 thick)
    sim.run(4.0, v=0.5, w=0.0)
    m = sim.metrics.summary(sim.t)
    assert m["collisions"] == 1 and m["contacts"] == 1
    assert m["collision_events"][0]["object"].startswith("wall")
    # Blocked: the robot does not pass through the wall.
    assert sim.robot.y < 1.5 - 0.075 - 0.2
    # A near-contact (within the margin, no touch) counts too.
    sim = Simulator("indoor_corridors", camera=False, lidar=False, assist_timeout=0, near_margin=0.1)
    sim.set_robot_pose(0.0, 1.5 - 0.075 - 0.215 - 0.08, 0.0)  # 8 cm from the wall, driving along it
    sim.run(1.0, v=0.5, w=0.0)
    m = sim.metrics.summary(sim.t)
    assert m["collisions"] == 1 and m["near_contacts"] == 1 and m["contacts"] == 0


def test_goal_success_and_assist():
    sim = Simulator(load_world("outdoor_materials", pedestrians=False), camera=False, lidar=False, assist_timeout=5.0)
    sim.run(17.0, v=2.0, w=0.0)
    m = sim.metrics.summary(sim.t)
    assert m["goal_reached"] and m["success"], m
    assert 15.0 < m["duration"] < 16.5
    sim = Simulator("indoor_corridors", camera=False, lidar=False, assist_timeout=2.0)
    sim.command(0.0, 0.5)  # spin in place: no progress
    for _ in range(300):
        sim.command(0.0, 0.5)
        sim.step()
    assert sim.metrics.assists == 1 and sim.robot.x > 0.45
    # The odometry moved with it (the paper's assists were by joystick): odom still agrees with
    # the truth but for its drift, so a goal relative to the start stays where it was. (Moved
    # without it, the robot once believed itself turned by pi and drove back into a glass door.)
    o = sim.odom
    assert abs(o.x - sim.robot.x) < 0.05 and abs(o.y - sim.robot.y) < 0.05, (o.x, o.y, sim.robot.x, sim.robot.y)
    assert abs(math.remainder(o.yaw - sim.robot.yaw, 2 * math.pi)) < 0.1, (o.yaw, sim.robot.yaw)


def test_no_assist_into_a_walkers_way():
    # Stuck just short of indoor_glass's pacer (across x = 22 m between y = -0.9 and 0.9): the
    # assist 0.5 m on would set the robot down in its way, so the operator waits; without the
    # pedestrian the same robot is assisted.
    for pedestrians in (True, False):
        sim = Simulator(load_world("indoor_glass", pedestrians=pedestrians), camera=False, lidar=False,
                        assist_timeout=2.0)
        sim.robot.set_pose(20.9, 0.0, 0.0)
        for _ in range(600):
            sim.command(0.0, 0.5)  # spin in place: no progress
            sim.step()
        assert (sim.metrics.assists > 0) != pedestrians, (pedestrians, sim.metrics.assists)


def test_no_assist_before_a_walker_coming():
    # An operator sees a walker coming: 2.5 m off and walking at the pose at 1 m/s it is not
    # within the clearance now but will be within 3 s, so that pose is not clear; the same walker
    # walking away leaves it clear.
    from footpath_nav.sim.core import Pedestrian
    sim = Simulator(load_world("outdoor_grass", pedestrians=False), camera=False, lidar=False)
    pose = (5.0, 0.0, 0.0)
    for toward, clear in ((True, False), (False, True)):
        way = [[7.5, 0.0], [20.0, 0.0]] if not toward else [[7.5, 0.0], [-10.0, 0.0]]
        sim.peds = [Pedestrian(dict(waypoints=way, speed=1.0, loop=False, delay=0.0))]
        assert sim._assist_clear(pose) == clear, (toward, sim.peds[0].pose(sim.t))


def test_no_assist_onto_a_table():
    # indoor_corners' route passes under the table at (11, 7.5) (1.2 x 0.8 m): stuck just short of
    # it, the robot is set down beyond the table, not among its legs.
    sim = Simulator(load_world("indoor_corners", pedestrians=False), camera=False, lidar=False, assist_timeout=2.0)
    sim.robot.set_pose(9.84, 6.54, 0.7)  # on the route, 0.8 m short of the table's corner
    for _ in range(300):
        sim.command(0.0, 0.5)  # spin in place: no progress
        sim.step()
    assert sim.metrics.assists == 1
    r = sim.robot
    assert not (10.4 - 0.35 < r.x < 11.6 + 0.35 and 7.1 - 0.35 < r.y < 7.9 + 0.35), (r.x, r.y)
    assert not sim.touching, sim.touching


def test_pedestrian_pauses_at_its_waypoints():
    # There and back between (0, 0) and (2, 0) at 1 m/s, standing 3 s at each end: at (2, 0)
    # from 2 s to 5 s, back at (0, 0) at 7 s, standing till 10 s; without a pause it walks on.
    from footpath_nav.sim.core import Pedestrian
    spec = dict(waypoints=[[0, 0], [2, 0]], speed=1.0, loop=False, delay=0.0)
    paced = Pedestrian(dict(spec, pause=3.0))
    for t, x in ((1.0, 1.0), (2.0, 2.0), (3.5, 2.0), (4.9, 2.0), (6.0, 1.0), (7.5, 0.0), (9.9, 0.0), (11.0, 1.0)):
        assert abs(paced.pose(t)[0] - x) < 1e-6, (t, paced.pose(t))
    walker = Pedestrian(dict(spec))
    assert abs(walker.pose(3.5)[0] - 0.5) < 1e-6 and abs(walker.pose(5.0)[0] - 1.0) < 1e-6


BAD = [
    ("name: x\nstart: {x: 0, y: 0}\ngoal: forward: 1\n", 3, "YAML syntax error: mapping values are not allowed"),
    ("name: x\nstart: {x: 0, y: 0}\ngoal: {forward: 1}\n"
     "surfaces:\n  - {material: lava, polygon: [[0,0],[1,0],[1,1]]}\n",
     5, "unknown material 'lava'"),
    ("name: x\nstart: {x: 0, y: 0}\ngoal: {forward: 1}\n"
     "obstacles:\n  - type: wall\n    from: [0, 0]\n    to: [1, 0]\n    height: tall\n",
     8, "'height' must be a number"),
    ("name: x\nstart: {x: 0, y: 0}\n", 1, "missing required key 'goal'"),
    ("name: x\nstart: {x: 0, y: 0}\ngoal: {forward: 1}\ncolour: red\n", 4, "unknown key 'colour'"),
]


@pytest.mark.parametrize("text,line,problem", BAD)
def test_malformed_world_names_file_line_problem(tmp_path, text, line, problem):
    p = tmp_path / "bad_world.yaml"
    p.write_text(text)
    with pytest.raises(WorldError) as e:
        load_world(str(p))
    msg = str(e.value)
    assert msg.startswith(f"{p}:{line}: "), msg
    assert problem in msg


def test_unknown_scenario_lists_known():
    with pytest.raises(WorldError) as e:
        load_world("outdoor_moon")
    msg = str(e.value)
    assert "unknown scenario 'outdoor_moon'" in msg
    for s in SCENARIOS:
        assert s in msg


def test_randomisation_is_deterministic():
    a, b, c = (load_world("outdoor_grass", seed=5), load_world("outdoor_grass", seed=5),
               load_world("outdoor_grass", seed=6))
    assert a["materials"] == b["materials"] and a["sun"] == b["sun"]
    assert a["materials"] != c["materials"]


def test_random_indoor_furniture_stands_on_a_wider_floor_with_a_rug():
    """make_dataset --furniture / --walkers: tables with chairs, boxes, plants, pillars inside the
    corridor (now a room 2.5-6 m wide) and a rug of another floor; pedestrians walking the route.
    A table's legs are background in the label and the floor between them footpath (what
    indoor_corners tests); without the options the world is the one old data sets were made from."""
    from footpath_nav.sim.world import random_world
    seen_tables = 0
    for seed in range(4):
        plain = random_world("indoor", seed)
        assert random_world("indoor", seed, furniture=0, walkers=0) == plain
        w = random_world("indoor", seed, furniture=6, walkers=2)
        pieces = [o for o in w["obstacles"] if o["type"] in ("table", "chair", "box", "plant", "pillar")]
        assert len(pieces) >= 6 and len(w["pedestrians"]) == 2
        seen_tables += sum(o["type"] == "table" for o in pieces)
        rug = [s for s in w["surfaces"] if s["name"] == "rug"]
        assert len(rug) == 1 and rug[0]["footpath"] and rug[0]["material"] != w["ground"]
        wall = w["obstacles"][0]  # the first corridor's side wall, along the route's first point
        half = abs(np.cross(np.subtract(wall["p1"], wall["p0"]), np.subtract(w["route"][0], wall["p0"])))
        assert half / math.dist(wall["p0"], wall["p1"]) > 2.5 / 2  # the floor is 2.5-6 m wide
        route = w["route"]
        for o in pieces:  # on the floor between the walls (chairs may stand a little out)
            d = min(np.linalg.norm(np.cross(np.subtract(b, a), np.subtract(a, o["pos"]))) / math.dist(a, b)
                    for a, b in zip(route[:-1], route[1:]))
            assert d < 3.0 + 1.3
    assert seen_tables >= 2
    w = random_world("indoor", 1, furniture=6)
    table = next(o for o in w["obstacles"] if o["type"] == "table")
    w["obstacles"] = [o for o in w["obstacles"] if o is table or o["type"] in ("wall", "glass")]
    sim = Simulator(w, noise=False)
    x, y = table["pos"]
    for look in np.linspace(0, 2 * math.pi, 8, endpoint=False):  # a view of it clear of the walls
        if sim.pose_free((x - 2.0 * math.cos(look), y - 2.0 * math.sin(look), look)):
            break
    sim.set_robot_pose(x - 2.0 * math.cos(look), y - 2.0 * math.sin(look), look)
    f = sim.camera_frame()
    table_px = np.isin(f["geom"], [i for i, n in enumerate(sim.geom_names)
                                   if n and n.rstrip("0123456789") in ("table", "leg")])
    assert table_px.mean() > 0.01
    assert np.all(f["label"][table_px] != LABEL_FOOTPATH)
    assert (f["label"] == LABEL_FOOTPATH).mean() > 0.2
    sim.close()


def test_random_indoor_glass_doors_stand_across_the_corridor():
    """make_dataset --glass-doors: leaves part-way across the corridor that the camera sees and
    labels background; without them the world is the same as before (old data sets reproduce)."""
    from footpath_nav.sim.world import random_world
    for seed in range(4):
        plain, doors = random_world("indoor", seed), random_world("indoor", seed, glass_doors=3)
        added = doors["obstacles"][len(plain["obstacles"]):]
        assert doors["obstacles"][:len(plain["obstacles"])] == plain["obstacles"]
        assert random_world("indoor", seed, glass_doors=0) == plain
        assert len(added) == 3 and all(o["type"] == "glass" for o in added)
        route = doors["route"]
        for o in added:
            c = np.add(o["p0"], o["p1"]) / 2
            # On the route (within the corridor), shorter than the corridor is wide: a gap stays.
            d = min(np.linalg.norm(np.cross(np.subtract(b, a), np.subtract(a, c))) / math.dist(a, b)
                    for a, b in zip(route[:-1], route[1:]))
            assert d < 1.8
            assert 0.3 < math.dist(o["p0"], o["p1"]) < 0.75 * 3.5
    w = random_world("indoor", 0, glass_doors=1)
    o = w["obstacles"][-1]
    c = np.add(o["p0"], o["p1"]) / 2
    along = math.atan2(o["p1"][1] - o["p0"][1], o["p1"][0] - o["p0"][0]) + math.pi / 2
    sim = Simulator(w, noise=False)
    sim.set_robot_pose(c[0] - 1.5 * math.cos(along), c[1] - 1.5 * math.sin(along), along)
    f = sim.camera_frame()
    seen = np.isin(f["geom"], [i for i, k in enumerate(sim.geom_kind) if k == "glass"])
    assert seen.mean() > 0.1
    assert np.all(f["label"][seen] != LABEL_FOOTPATH)
    sim.close()


@pytest.mark.parametrize("case, cause", [("standing_in_its_lane", "stood_in_its_way"),
                                         ("beside_its_turn", "walker_turned_into_standing_robot"),
                                         ("driving_into_it", "robot_moving")])
def test_pedestrian_collisions_say_their_cause(case, cause):
    # A scripted walker (1 m/s, from (0, -5) up to (0, 0), then right along y = 0) walks into a
    # robot that stands on its first leg (in its way), or stands at (2, 0) across its second leg
    # (clear of its way until it turns: the simulator's limit), or a robot drives into it.
    text = ("name: x\nstart: {x: 0, y: 0}\ngoal: {forward: 5}\n"
            "pedestrians:\n  - {waypoints: [[0, -5], [0, 0], [6, 0]], speed: 1.0, loop: false}\n")
    sim = Simulator(parse_world(text), camera=False, lidar=False, assist_timeout=0.0)
    pose, v = {"standing_in_its_lane": ((0.0, -2.0, 0.0), 0.0), "beside_its_turn": ((2.0, 0.0, math.pi / 2), 0.0),
               "driving_into_it": ((0.0, 1.5, -math.pi / 2), 0.5)}[case]
    sim.robot.set_pose(*pose)
    sim._set_qpos()
    for _ in range(1200):
        if v:
            sim.command(v, 0.0)
        sim.metrics.start(0.0)
        sim.step()
        if sim.metrics.collision_events:
            break
    events = [e for e in sim.metrics.collision_events if e["object"].startswith("ped")]
    assert events and events[0]["cause"] == cause, sim.metrics.collision_events
