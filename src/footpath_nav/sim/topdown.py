"""A top-down colour view of a world and the world -> pixel mapping that goes with it, for the
screenshots and the trajectory plots of trials (robot hidden: it is drawn as a path instead)."""
import mujoco
import numpy as np

from .camera import RGBDCamera
from .core import Simulator


class TopDownView:
    """Renders the whole world (surfaces, route, obstacles) from straight above, fitted into a
    width x height view with margin metres around it. px(x, y) maps world metres to pixels."""

    def __init__(self, world, width=640, height=480, margin=1.5):
        pts = [p for s in world["surfaces"] for poly in s["polygons"] for p in poly] + list(world["route"])
        pts += [o.get("pos") or o["p0"] for o in world["obstacles"]]
        pts = np.array(pts, float)
        lo, hi = pts.min(0) - margin, pts.max(0) + margin
        self.center = (lo + hi) / 2
        span = max((hi - lo)[0] / (width / height), (hi - lo)[1])
        self.width, self.height = width, height
        sim = Simulator(world, width, height, camera=False, lidar=False, noise=False)
        try:
            cam_id = mujoco.mj_name2id(sim.m, mujoco.mjtObj.mjOBJ_CAMERA, "topdown")
            fovy = sim.m.cam_fovy[cam_id]
            self.altitude = span / 2 / np.tan(np.radians(fovy) / 2)
            sim.m.cam_pos[cam_id] = [self.center[0], self.center[1], self.altitude]
            mujoco.mj_forward(sim.m, sim.d)
            cam = RGBDCamera(sim.m, width, height, camera="topdown", noise=False, hide_groups=())
            try:
                self.rgb = cam.render(sim.d, segmentation=False)["rgb"]
            finally:
                cam.close()
        finally:
            sim.close()
        self.f = (height / 2) / np.tan(np.radians(fovy) / 2)

    def px(self, x, y):
        return (int(round(self.width / 2 + (x - self.center[0]) * self.f / self.altitude)),
                int(round(self.height / 2 - (y - self.center[1]) * self.f / self.altitude)))
