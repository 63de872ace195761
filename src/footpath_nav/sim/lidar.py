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
        # Preallocated / float32 copies: the scan is ~57600 rays ten times a second.
        self._vec = np.zeros((self.n, 3), np.float64)
        self.dirs_local32 = self.dirs_local.astype(np.float32)
        self.intensity_lut32 = np.asarray(self.intensity_lut, np.float32)
        self.ring32 = self.ring.astype(np.float32)

    def scan(self, data):
        """-> (N, 5) float32 x, y, z, intensity, ring in the velodyne frame (hits only), and geom ids."""
        R = data.xmat[self.site_body].reshape(3, 3)
        p = data.xpos[self.site_body].copy()
        np.matmul(self.dirs_local, R.T, out=self._vec)
        vec = self._vec
        mujoco.mj_multiRay(self.m, data, p, vec.ravel(), self.geomgroup, 1, self.exclude, self.geomid, self.dist,
                           None, self.n, self.max_range)
        if self.ground_geom >= 0:
            vz = vec[:, 2]
            down = vz < -1e-9
            tg = -p[2] / vz[down]
            gx, gy = p[0] + tg * vec[down, 0], p[1] + tg * vec[down, 1]
            tg[(np.abs(gx) > self.ground_half) | (np.abs(gy) > self.ground_half)] = np.inf
            gid, dist = self.geomid[down], self.dist[down]
            closer = (tg < np.inf) & ((gid < 0) | (tg < dist))
            idx = np.flatnonzero(down)[closer]
            self.dist[idx] = tg[closer]
            self.geomid[idx] = self.ground_geom
        hit = (self.geomid >= 0) & (self.dist >= self.min_range) & (self.dist <= self.max_range)
        idx = np.flatnonzero(hit)
        r = self.dist[idx].astype(np.float32)
        if self.range_noise > 0:
            r += self.rng.standard_normal(len(idx), dtype=np.float32) * np.float32(self.range_noise)
        out = np.empty((len(idx), 5), np.float32)
        np.multiply(self.dirs_local32[idx], r[:, None], out=out[:, :3])
        gid = self.geomid[idx]
        out[:, 3] = self.intensity_lut32[gid]
        out[:, 4] = self.ring32[idx]
        return out, gid
