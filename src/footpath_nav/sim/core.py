"""The simulator without ROS: world, robot, pedestrians, sensors, contacts and metrics."""
import collections
import math
import os

if "MUJOCO_GL" not in os.environ:
    os.environ["MUJOCO_GL"] = "egl"

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

from . import mjcf  # noqa: E402
from .world import MATERIALS, load_world  # noqa: E402
from .robot import DiffDrive, EncoderOdometry  # noqa: E402
from .groundtruth import SurfaceRaster, TrialMetrics, footprint_gap  # noqa: E402
from . import social_force  # noqa: E402

LABEL_BACKGROUND, LABEL_FOOTPATH = 0, 1


ASSIST_CLEARANCE = 1.5  # m between an assist's pose and any pedestrian
ASSIST_LOOKAHEAD = 3.0  # s: an operator sees a walker coming, not only where it is
# A pedestrian collision's cause: the robot had stood for STOOD s (slower than STANDING_SPEED), and
# the walker's way as it walked WAY_LOOKBACK s before (straight on at its velocity then, for
# WAY_AHEAD s) did or did not cross where the robot stands. A scripted walker turning into a robot
# that stood clear of its way is the simulator's limit (a person would not); the rest are the robot's.
STANDING_SPEED = 0.05  # m/s
STOOD = 1.0  # s
WAY_LOOKBACK = 2.0  # s
WAY_AHEAD = 4.0  # s
COLLISION_CAUSES = ("robot_moving", "stood_in_its_way", "walker_turned_into_standing_robot")


class Pedestrian:
    """Walks its waypoints at `speed` (there and back, or round when `loop`), blind to the robot,
    standing `pause` s at each waypoint it reaches (a pacer waiting at its ends): the worst case.
    social_force.SocialForcePedestrian walks the same route making way for the robot."""

    reactive = False

    def __init__(self, spec):
        self.wp = [np.asarray(p, float) for p in spec["waypoints"]]
        self.speed, self.loop, self.delay = spec["speed"], spec["loop"], spec["delay"]
        self.pause = float(spec.get("pause", 0.0))
        self.radius = float(spec.get("radius", 0.25))
        pts = self.wp + ([self.wp[0]] if self.loop else self.wp[-2::-1])
        self.path = pts
        # Timeline: segment i is walked from start[i] for walk[i] s, then stood at its end.
        self.walk = [np.linalg.norm(b - a) / self.speed for a, b in zip(pts[:-1], pts[1:])]
        self.start = np.concatenate([[0], np.cumsum([w + self.pause for w in self.walk])])

    def pose(self, t):
        period = self.start[-1]
        s = max(0.0, t - self.delay)
        s = s % period if period > 0 else 0.0
        i = min(int(np.searchsorted(self.start, s, side="right") - 1), len(self.path) - 2)
        a, b = self.path[i], self.path[i + 1]
        f = min(1.0, (s - self.start[i]) / max(self.walk[i], 1e-9))
        q = a + (b - a) * f
        return float(q[0]), float(q[1]), math.atan2(b[1] - a[1], b[0] - a[0])

    def position_ahead(self, t, seconds):
        return self.pose(t + seconds)[:2]


class Simulator:
    def __init__(self, world, camera_width=424, camera_height=240, seed=0, physics_dt=0.01,
                 near_margin=0.10, camera=True, lidar=True, noise=True, assist_timeout=20.0,
                 shadow_size=1024, robot_params=None):
        if isinstance(world, str):
            world = load_world(world)
        self.world = world
        self.xml, self.geom_info = mjcf.compile_world(world, camera_width, camera_height,
                                                      near_margin=near_margin, shadow_size=shadow_size)
        self.m = mujoco.MjModel.from_xml_string(self.xml)
        self.d = mujoco.MjData(self.m)
        self.dt = physics_dt
        self.t = 0.0
        self.k = 0  # physics steps; t = k * dt exactly
        self.near_margin = near_margin
        # Per-geom tables.
        names = [mujoco.mj_id2name(self.m, mujoco.mjtObj.mjOBJ_GEOM, i) for i in range(self.m.ngeom)]
        self.geom_names = names
        self.geom_kind = [self.geom_info.get(n, {}).get("kind", "obstacle") for n in names]
        self.geom_material = [self.geom_info.get(n, {}).get("material", "") for n in names]
        self.label_lut = np.array([LABEL_FOOTPATH if self.geom_info.get(n, {}).get("footpath") else LABEL_BACKGROUND
                                   for n in names] + [LABEL_BACKGROUND], np.uint8)  # last: -1 (sky)
        mats = world.get("materials", MATERIALS)
        self.intensity_lut = np.array([float(mats.get(m, {}).get("intensity", 50)) for m in self.geom_material])
        self.ground_geom = mujoco.mj_name2id(self.m, mujoco.mjtObj.mjOBJ_GEOM, "ground")
        # Indexed by surface index, -1 (last) the ground.
        self.surface_intensity = np.array([float(mats[s["material"]]["intensity"]) for s in world["surfaces"]]
                                          + [float(mats[world["ground"]]["intensity"])], np.float32)
        self.has_glass = any(k == "glass" for k in self.geom_kind)
        self._glass_lut = np.array([k == "glass" for k in self.geom_kind] + [False])
        self.chassis = mujoco.mj_name2id(self.m, mujoco.mjtObj.mjOBJ_GEOM, "chassis")
        self.robot_body = mujoco.mj_name2id(self.m, mujoco.mjtObj.mjOBJ_BODY, "base_link")
        jid = mujoco.mj_name2id(self.m, mujoco.mjtObj.mjOBJ_JOINT, "robot_joint")
        self.robot_qadr = self.m.jnt_qposadr[jid]
        boundaries = social_force.static_boundaries(world)
        self.peds = [social_force.SocialForcePedestrian(p, boundaries) if p.get("reactive") else Pedestrian(p)
                     for p in world["pedestrians"]]
        self.ped_qadr = [self.m.jnt_qposadr[mujoco.mj_name2id(self.m, mujoco.mjtObj.mjOBJ_JOINT, f"ped{i}_joint")]
                         for i in range(len(self.peds))]
        self.ped_of_body = {int(mujoco.mj_name2id(self.m, mujoco.mjtObj.mjOBJ_BODY, f"ped{i}")): i
                            for i in range(len(self.peds))}
        self.ped_track = collections.deque()  # (t, [(x, y) of each pedestrian]) every 0.1 s
        self.robot_moved_at = 0.0
        sx, sy, syaw = world["start"]
        rp = dict(robot_params or {})
        self.robot = DiffDrive(sx, sy, syaw, **rp)
        self.odom = EncoderOdometry(seed=seed)
        self.metrics = TrialMetrics(world, assist_timeout=assist_timeout)
        self.touching = {}
        self.blocked = False
        self._set_qpos()
        mujoco.mj_forward(self.m, self.d)
        self.camera = None
        self.lidar = None
        self.surface_raster = None
        if camera:
            from .camera import RGBDCamera
            self.camera = RGBDCamera(self.m, camera_width, camera_height, noise=noise, seed=seed)
        if lidar:
            from .lidar import Lidar
            self.lidar = Lidar(self.m, seed=seed, intensity_lut=self.intensity_lut,
                               ground_geom=self.ground_geom, ground_half_size=world["size"] / 2,
                               range_noise=0.01 if noise else 0.0)
            self.surface_raster = SurfaceRaster(world)

    # --- state -----------------------------------------------------------------------------
    def _set_qpos(self):
        a = self.robot_qadr
        r = self.robot
        self.d.qpos[a:a + 7] = [r.x, r.y, 0.0, math.cos(r.yaw / 2), 0, 0, math.sin(r.yaw / 2)]
        for p, qa in zip(self.peds, self.ped_qadr):
            x, y, yaw = p.pose(self.t)
            self.d.qpos[qa:qa + 7] = [x, y, 0.0, math.cos(yaw / 2), 0, 0, math.sin(yaw / 2)]

    def _contacts(self):
        mujoco.mj_kinematics(self.m, self.d)
        mujoco.mj_collision(self.m, self.d)
        out = {}
        for i in range(self.d.ncon):
            c = self.d.contact[i]
            g1, g2 = int(c.geom[0]), int(c.geom[1])
            if self.chassis not in (g1, g2):
                continue
            other = g2 if g1 == self.chassis else g1
            name = self.geom_names[other]
            if self.geom_kind[other] == "pedestrian":
                name = "ped" + str(self.m.geom_bodyid[other])
            dist = float(c.dist)
            if dist < self.near_margin:
                out[name] = min(out.get(name, 1e9), dist)
        return out

    def command(self, v, w):
        self.robot.command(v, w, self.t)
        if abs(v) > 1e-3 or abs(w) > 1e-3:
            self.metrics.start(self.t)

    def step(self):
        """One physics step of dt: robot (blocked by obstacles), pedestrians, contacts, metrics."""
        self.k += 1
        self.t = self.k * self.dt
        prev = self.robot.step(self.dt, self.t)
        r = self.robot
        social_force.advance_walkers(self.peds, social_force.robot_agent(
            r.x, r.y, r.yaw, r.v, mjcf.JACKAL["length"], mjcf.JACKAL["width"]), self.t, self.dt)
        self._set_qpos()
        touching = self._contacts()
        self.blocked = any(d < 0 for d in touching.values())
        if self.blocked and any(d < 0 and not k.startswith("ped") for k, d in touching.items()):
            # Bumped into something static: stay where we were (the robot does not pass through).
            pen_after = min(touching.values())
            self.robot.set_pose(*prev)
            self._set_qpos()
            t2 = self._contacts()
            if t2 and min(t2.values()) < pen_after - 1e-9:  # undoing made it worse (pedestrian pushed in)
                pass
            self.robot.v = self.robot.w = 0.0
        wl, wr = self.robot.wheel_speeds()
        self.odom.update(wl, wr, self.dt)
        self.touching = touching
        if abs(r.v) > STANDING_SPEED or abs(r.w) > 2 * STANDING_SPEED:
            self.robot_moved_at = self.t
        if self.peds and self.k % 10 == 0:
            self.ped_track.append((self.t, [p.pose(self.t)[:2] for p in self.peds]))
            while self.ped_track[0][0] < self.t - WAY_LOOKBACK - 0.5:
                self.ped_track.popleft()
        n_events = len(self.metrics.collision_events)
        assist = self.metrics.update(self.t, self.dt, r.x, r.y, r.yaw, touching, self._assist_clear,
                                     self.pose_free)
        for ev in self.metrics.collision_events[n_events:]:
            if ev["object"].startswith("ped"):
                ev["cause"] = self.pedestrian_collision_cause(self.ped_of_body.get(int(ev["object"][3:])))
        if assist is not None:
            self.odom.carry((r.x, r.y, r.yaw), assist)  # a joystick assist: the wheels see it
            r.set_pose(*assist)
            r.v = r.w = 0.0
            self._set_qpos()
        return touching

    def pedestrian_collision_cause(self, i):
        """One of COLLISION_CAUSES for pedestrian i touching (or nearly) the robot now."""
        if i is None or self.t - self.robot_moved_at < STOOD:
            return "robot_moving"
        then = [row for row in self.ped_track if row[0] <= self.t - WAY_LOOKBACK + 1e-9]
        if len(then) < 2:
            return "stood_in_its_way"  # no walk seen before: count it against the robot
        (t0, a), (t1, b) = then[-2], then[-1]
        vx, vy = (b[i][0] - a[i][0]) / (t1 - t0), (b[i][1] - a[i][1]) / (t1 - t0)
        r = self.robot
        reach = self.peds[i].radius + self.near_margin
        for k in range(int(WAY_AHEAD / 0.1) + 1):
            px, py = b[i][0] + vx * 0.1 * k, b[i][1] + vy * 0.1 * k
            if footprint_gap(r.x, r.y, r.yaw, px, py) < reach:
                return "stood_in_its_way"
        return "walker_turned_into_standing_robot"

    def _assist_clear(self, pose):
        """An operator does not set the robot down in a walker's way: no pedestrian within
        ASSIST_CLEARANCE of the assist pose now or over the next ASSIST_LOOKAHEAD s. (Set down 0.5 m
        on into indoor_glass's pacer's lane, the robot was walked into seven times; set down 1.6 m
        from a walker coming at it in indoor_corners, it was walked into 1.2 s later.)"""
        steps = int(round(ASSIST_LOOKAHEAD / 0.25))
        for p in self.peds:
            for k in range(steps + 1):
                px, py = p.position_ahead(self.t, 0.25 * k)
                if math.hypot(px - pose[0], py - pose[1]) <= ASSIST_CLEARANCE:
                    return False
        return True

    def pose_free(self, pose):
        """The robot set down at `pose` would be clear (by near_margin) of everything static, and
        not under a table (among its legs, where no operator would put it)."""
        for o in self.world["obstacles"]:
            if o["type"] == "table":
                c, sn = math.cos(o.get("yaw", 0.0)), math.sin(o.get("yaw", 0.0))  # radians
                dx, dy = pose[0] - o["pos"][0], pose[1] - o["pos"][1]
                lx, ly = abs(c * dx + sn * dy), abs(-sn * dx + c * dy)
                reach = math.hypot(mjcf.JACKAL["length"], mjcf.JACKAL["width"]) / 2 + self.near_margin
                if lx < o["size"][0] / 2 + reach and ly < o["size"][1] / 2 + reach:
                    return False
        r = self.robot
        here = (r.x, r.y, r.yaw)
        r.set_pose(*pose)
        self._set_qpos()
        near = [k for k in self._contacts() if not k.startswith("ped")]
        r.set_pose(*here)
        self._set_qpos()
        self._contacts()  # the sensors render from the kinematics of the robot where it is
        return not near

    def run(self, duration, v=None, w=None):
        n = int(round(duration / self.dt))
        for _ in range(n):
            if v is not None:
                self.command(v, w or 0.0)
            self.step()

    def set_robot_pose(self, x, y, yaw):
        self.robot.set_pose(x, y, yaw)
        self._set_qpos()
        mujoco.mj_kinematics(self.m, self.d)

    def forward(self):
        mujoco.mj_kinematics(self.m, self.d)
        mujoco.mj_camlight(self.m, self.d)

    # --- sensors ----------------------------------------------------------------------------
    def camera_frame(self, segmentation=True):
        """-> dict rgb, depth (m, NaN invalid), points (H,W,3 optical frame), label (H,W uint8), geom.

        segmentation=False: no label/geom, and no segmentation pass unless the world has glass
        (whose pixels the depth needs); the ROS node renders so, as it publishes no labels."""
        self.forward()
        seg = segmentation or self.has_glass
        f = self.camera.render(self.d, segmentation=seg)
        glass = None
        if seg:
            g = f["geom"]
            glass = self._glass_lut[g] if self.has_glass else None
            if segmentation:
                f["label"] = self.label_lut[g]
            else:
                del f["geom"]
        f["depth"] = self.camera.measured_depth(f, glass)
        f["points"] = self.camera.points(f["depth"])
        return f

    def lidar_scan(self):
        """-> ((N, 5) x, y, z, intensity, ring in the velodyne frame, geom ids). Ground hits take
        the intensity of the surface polygon under them."""
        self.forward()
        pts, gid = self.lidar.scan(self.d)
        ground = gid == self.ground_geom
        if ground.any() and self.world["surfaces"]:
            R = self.d.xmat[self.lidar.site_body].reshape(3, 3)
            p = self.d.xpos[self.lidar.site_body]
            w = pts[ground, :3] @ R.T + p
            si = self.surface_raster.lookup(w[:, 0], w[:, 1])
            pts[ground, 3] = self.surface_intensity[si]
        return pts, gid

    def camera_pose(self):
        """World pose of the optical frame: (position, 3x3 rotation optical->world)."""
        cid = self.camera.cam_id
        R = self.d.cam_xmat[cid].reshape(3, 3) @ np.diag([1.0, -1.0, -1.0])
        return self.d.cam_xpos[cid].copy(), R

    def ground_truth(self):
        r = self.robot
        s = self.metrics.summary(self.t)
        s.update(t=round(self.t, 3), x=r.x, y=r.y, yaw=r.yaw,
                 corners=[dict(material=m, footpath=fp) for m, fp, _ in self.metrics.corner_surfaces],
                 off_footpath=self.metrics.off_path, touching=self.touching,
                 pedestrians=[[round(v, 3) for v in p.pose(self.t)[:2]] for p in self.peds])
        return s

    def close(self):
        if self.camera is not None:
            self.camera.close()
            self.camera = None
