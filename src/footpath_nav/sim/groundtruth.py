"""Ground truth: the surface under a point, the footprint corners, and the paper's metrics."""
import math

import numpy as np

from .mjcf import JACKAL


def point_in_polygon(x, y, poly):
    inside = False
    n = len(poly)
    for i in range(n):
        x0, y0 = poly[i]
        x1, y1 = poly[(i + 1) % n]
        if (y0 > y) != (y1 > y):
            xc = x0 + (y - y0) * (x1 - x0) / (y1 - y0)
            if x < xc:
                inside = not inside
    return inside


class SurfaceMap:
    def __init__(self, world):
        self.world = world

    def at(self, x, y):
        """-> (material, footpath, surface index or -1 for the ground). Later surfaces are on top."""
        for si in range(len(self.world["surfaces"]) - 1, -1, -1):
            s = self.world["surfaces"][si]
            if any(point_in_polygon(x, y, p) for p in s["polygons"]):
                return s["material"], s["footpath"], si
        return self.world["ground"], self.world.get("ground_footpath", False), -1

    def surface_index(self, x, y):
        """Vectorised: arrays of x, y -> surface index (-1 the ground), topmost wins."""
        out = np.full(np.shape(x), -1, np.int32)
        for si, s in enumerate(self.world["surfaces"]):
            for p in s["polygons"]:
                out[points_in_polygon(x, y, p)] = si
        return out


class SurfaceRaster:
    """The surface index (-1 the ground) on a grid of `res` m, for the LiDAR's ground hits (tens of
    thousands per scan; exact polygon tests cost ~10 ms a scan, the table lookup ~0.5 ms). The
    metrics use the exact SurfaceMap."""

    def __init__(self, world, res=0.05):
        self.res = res
        half = world["size"] / 2.0
        self.x0 = self.y0 = -half
        n = int(math.ceil(world["size"] / res)) + 1
        self.n = n
        grid = np.full((n, n), 255, np.uint8)  # 255 = ground; surface indices < 255
        try:
            import cv2
        except ImportError:  # pragma: no cover - Debian's python3-opencv is a dependency
            cv2 = None
        if cv2 is not None and len(world["surfaces"]) < 127:
            for si, s in enumerate(world["surfaces"]):
                for p in s["polygons"]:
                    q = np.round((np.asarray(p, float) - [self.x0, self.y0]) / res * 16).astype(np.int32)
                    cv2.fillPoly(grid, [q.reshape(-1, 1, 2)], int(si), lineType=cv2.LINE_8, shift=4)
            self.grid = grid.view(np.int8)  # 255 -> -1
            self.exact = None
        else:
            self.grid = None
            self.exact = SurfaceMap(world)

    def lookup(self, x, y):
        if self.grid is None:
            return self.exact.surface_index(x, y)
        i = np.clip(((np.asarray(y) - self.y0) / self.res + 0.5).astype(np.int32), 0, self.n - 1)
        j = np.clip(((np.asarray(x) - self.x0) / self.res + 0.5).astype(np.int32), 0, self.n - 1)
        return self.grid[i, j]


def points_in_polygon(x, y, poly):
    """Vectorised crossing test: x, y arrays -> bool array."""
    inside = np.zeros(np.shape(x), bool)
    n = len(poly)
    for i in range(n):
        x0, y0 = poly[i]
        x1, y1 = poly[(i + 1) % n]
        if y0 == y1:
            continue
        cond = (y0 > y) != (y1 > y)
        xc = x0 + (y - y0) * (x1 - x0) / (y1 - y0)
        inside ^= cond & (x < xc)
    return inside


def footprint_corners(x, y, yaw, length=JACKAL["length"], width=JACKAL["width"]):
    c, s = math.cos(yaw), math.sin(yaw)
    out = []
    for lx, ly in ((length / 2, width / 2), (length / 2, -width / 2), (-length / 2, -width / 2),
                   (-length / 2, width / 2)):
        out.append((x + c * lx - s * ly, y + s * lx + c * ly))
    return out


def footprint_gap(x, y, yaw, px, py, length=JACKAL["length"], width=JACKAL["width"]):
    """Distance (m) from the point (px, py) to the footprint at (x, y, yaw); 0 inside it."""
    c, s = math.cos(yaw), math.sin(yaw)
    lx, ly = c * (px - x) + s * (py - y), -s * (px - x) + c * (py - y)
    return math.hypot(max(abs(lx) - length / 2, 0.0), max(abs(ly) - width / 2, 0.0))


class Route:
    def __init__(self, points):
        self.p = np.asarray(points, float)
        seg = np.diff(self.p, axis=0)
        self.len = np.hypot(seg[:, 0], seg[:, 1])
        self.cum = np.concatenate([[0], np.cumsum(self.len)])
        self.total = float(self.cum[-1])

    def project(self, x, y):
        """-> arc length of the nearest route point."""
        best, best_s = 1e18, 0.0
        for i in range(len(self.len)):
            a, d, n = self.p[i], self.p[i + 1] - self.p[i], self.len[i]
            if n < 1e-9:
                continue
            t = max(0.0, min(1.0, ((x - a[0]) * d[0] + (y - a[1]) * d[1]) / (n * n)))
            q = a + t * d
            dd = (q[0] - x) ** 2 + (q[1] - y) ** 2
            if dd < best:
                best, best_s = dd, self.cum[i] + t * n
        return best_s

    def pose_at(self, s):
        s = max(0.0, min(self.total, s))
        i = int(np.searchsorted(self.cum, s, side="right") - 1)
        i = min(max(i, 0), len(self.len) - 1)
        d = self.p[i + 1] - self.p[i]
        t = (s - self.cum[i]) / max(self.len[i], 1e-9)
        q = self.p[i] + t * d
        return float(q[0]), float(q[1]), math.atan2(d[1], d[0])


class TrialMetrics:
    """Success, duration, unsafe time, collisions (contact or closer than the margin), assists."""

    def __init__(self, world, assist_timeout=20.0, assist_progress=0.1, assist_step=0.5):
        self.world = world
        self.surfaces = SurfaceMap(world)
        self.route = Route(world["route"])
        self.goal = world["goal"]
        self.tol = world["goal_tolerance"]
        self.assist_timeout, self.assist_progress, self.assist_step = assist_timeout, assist_progress, assist_step
        self.started = False
        self.start_time = None
        self.end_time = None
        self.goal_reached = False
        self.unsafe_time = 0.0
        self.collisions = 0
        self.contacts = 0
        self.near_contacts = 0
        self.collision_events = []
        self.assists = 0
        self.best_progress = 0.0
        self.progress_time = 0.0
        self.in_contact = {}
        self.corner_surfaces = []
        self.off_path = False

    def start(self, t):
        if not self.started:
            self.started = True
            self.start_time = t
            self.progress_time = t

    def update(self, t, dt, x, y, yaw, touching, assist_clear=None, assist_free=None):
        """touching: {object name: min distance (m, <0 penetration)} within the margin.
        Returns an assist pose (x, y, yaw) when the robot should be moved, else None.
        assist_clear(pose): whether an operator would put the robot there now (else later).
        assist_free(pose): whether the robot there is clear of static obstacles; an assist goes
        on along the route (up to 6 steps) to the first such pose, and waits when there is none."""
        corners = footprint_corners(x, y, yaw)
        self.corner_surfaces = [self.surfaces.at(cx, cy) for cx, cy in corners]
        self.off_path = not all(fp for _, fp, _ in self.corner_surfaces)
        active = self.started and not self.goal_reached
        if active and self.off_path:
            self.unsafe_time += dt
        # One event per approach to an object: a near-contact that goes on to touch is a contact.
        events = {}
        for name, dist in touching.items():
            ev = self.in_contact.get(name) if isinstance(self.in_contact, dict) else None
            if ev is None and active:
                self.collisions += 1
                ev = dict(t=round(t, 3), object=name, distance=round(dist, 4), x=round(x, 3), y=round(y, 3),
                          contact=dist < 0)
                self.collision_events.append(ev)
                if dist < 0:
                    self.contacts += 1
                else:
                    self.near_contacts += 1
            elif ev is not None and dist < ev["distance"]:
                ev["distance"] = round(dist, 4)
                if dist < 0 and not ev["contact"]:
                    ev["contact"] = True
                    self.contacts += 1
                    self.near_contacts -= 1
            if ev is not None:
                events[name] = ev
        self.in_contact = events
        if not active:
            return None
        if math.hypot(x - self.goal[0], y - self.goal[1]) <= self.tol:
            self.goal_reached = True
            self.end_time = t
            return None
        s = self.route.project(x, y)
        if s > self.best_progress + self.assist_progress:
            self.best_progress = s
            self.progress_time = t
        if self.assist_timeout > 0 and t - self.progress_time > self.assist_timeout:
            # Not onto a table the route passes under (indoor_corners: set down there, the robot
            # stood among its legs), and not into a walker's way: an operator waits.
            step = next((k * self.assist_step for k in range(1, 7)
                         if assist_free is None or assist_free(self.route.pose_at(s + k * self.assist_step))), None)
            if step is None or (assist_clear is not None and not assist_clear(self.route.pose_at(s + step))):
                return None
            self.assists += 1
            self.best_progress = s + step
            self.progress_time = t
            return self.route.pose_at(s + step)
        return None

    def duration(self, t):
        if not self.started:
            return 0.0
        return (self.end_time if self.end_time is not None else t) - self.start_time

    def summary(self, t):
        success = (self.goal_reached and self.collisions == 0 and self.assists == 0 and self.unsafe_time == 0.0)
        return dict(world=self.world["name"], success=bool(success), goal_reached=self.goal_reached,
                    start=round(self.start_time, 3) if self.started else None,
                    duration=round(self.duration(t), 3), unsafe_time=round(self.unsafe_time, 3),
                    collisions=self.collisions, contacts=self.contacts, near_contacts=self.near_contacts,
                    assists=self.assists, collision_events=self.collision_events,
                    goal=list(self.goal), route_progress=round(self.best_progress, 3),
                    route_length=round(self.route.total, 3))
