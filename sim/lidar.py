"""Velodyne HDL-32E-like LiDAR by ray casting (mj_multiRay): 32 rings from +10.67 to -30.67 deg,
0.2 deg azimuth step, small range noise, blind to glass (geom group 3) and to the robot.

Obstacles and pedestrians are cast with mj_multiRay; the ground (the z = 0 plane and the surface
polygons on it) analytically, because mj_multiRay in MuJoCo 4.0.1 misses the plane for many rays
when the model has other geoms (mj_ray agrees with the analytic result; test/sim checks both)."""
import math

import mujoco
import numpy as np

from .mjcf import GROUP_OBSTACLE, GROUP_PEDESTRIAN

HDL32_ELEVATIONS_DEG = np.linspace(-30.67, 10.67, 32)  # ring 0 is the lowest, as velodyne_pointcloud


class Lidar:
    def __init__(self, model, body="velodyne", exclude_body="base_link", azimuth_step_deg=0.2,
                 min_range=0.4, max_range=80.0, range_noise=0.01, seed=0, intensity_lut=None,
                 ground_geom=-1, ground_half_size=30.0):
        self.m = model
        self.site_body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, body)
        self.exclude = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, exclude_body)
        self.n_az = int(round(360.0 / azimuth_step_deg))
        az = np.arange(self.n_az) * math.radians(azimuth_step_deg)
        el = np.radians(HDL32_ELEVATIONS_DEG)
        A, E = np.meshgrid(az, el, indexing="xy")  # (32, n_az)
        # Firing order: all 32 lasers at one azimuth, then the next azimuth.
        A, E = A.T.ravel(), E.T.ravel()
        self.ring = np.tile(np.arange(32, dtype=np.uint16), self.n_az)
        self.dirs_local = np.stack([np.cos(E) * np.cos(A), np.cos(E) * np.sin(A), np.sin(E)], axis=1)
        self.n = len(A)
        self.geomgroup = np.array([1 if g in (GROUP_OBSTACLE, GROUP_PEDESTRIAN) else 0 for g in range(6)], np.uint8)
        self.ground_geom, self.ground_half = ground_geom, ground_half_size
        self.geomid = np.zeros(self.n, np.int32)
        self.dist = np.zeros(self.n, np.float64)
        self.min_range, self.max_range, self.range_noise = min_range, max_range, range_noise
        self.rng = np.random.default_rng(seed)
        self.intensity_lut = intensity_lut if intensity_lut is not None else np.full(model.ngeom, 50.0)

    def scan(self, data):
        """-> (N, 5) float32 x, y, z, intensity, ring in the velodyne frame (hits only), and geom ids."""
        R = data.xmat[self.site_body].reshape(3, 3)
        p = data.xpos[self.site_body].copy()
        vec = (self.dirs_local @ R.T).ravel()
        mujoco.mj_multiRay(self.m, data, p, vec, self.geomgroup, 1, self.exclude, self.geomid, self.dist,
                           None, self.n, self.max_range)
        if self.ground_geom >= 0:
            vz = vec[2::3]
            with np.errstate(divide="ignore", invalid="ignore"):
                tg = np.where(vz < -1e-9, -p[2] / vz, np.inf)
                gx, gy = p[0] + tg * vec[0::3], p[1] + tg * vec[1::3]
            tg[(np.abs(gx) > self.ground_half) | (np.abs(gy) > self.ground_half)] = np.inf
            closer = np.isfinite(tg) & ((self.geomid < 0) | (tg < self.dist))
            self.dist[closer] = tg[closer]
            self.geomid[closer] = self.ground_geom
        hit = (self.geomid >= 0) & (self.dist >= self.min_range) & (self.dist <= self.max_range)
        r = self.dist[hit] + self.rng.standard_normal(hit.sum()) * self.range_noise
        d = self.dirs_local[hit]
        out = np.empty((len(r), 5), np.float32)
        out[:, :3] = d * r[:, None]
        out[:, 3] = self.intensity_lut[self.geomid[hit]]
        out[:, 4] = self.ring[hit]
        return out, self.geomid[hit].copy()
