"""RealSense D435-like RGB-D camera: colour, metric depth with RealSense-like noise and holes,
a per-pixel geom id (segmentation pass), intrinsics and the registered organized cloud.

Up to two GL passes per frame: colour (its depth buffer sees through glass, which writes no depth
when transparent) and segmentation (glass drawn opaque, so its pixels are known); the simulator
skips the second when the world has no glass and nobody asked for labels.
"""
import math

import mujoco
import numpy as np

from .mjcf import GROUP_ROBOT


class Intrinsics:
    def __init__(self, width, height, fovy_deg):
        self.width, self.height = width, height
        self.fy = (height / 2.0) / math.tan(math.radians(fovy_deg) / 2)
        self.fx = self.fy
        # MuJoCo pixel i spans [i, i+1]; ROS puts pixel centres on integers.
        self.cx = width / 2.0 - 0.5
        self.cy = height / 2.0 - 0.5

    @property
    def K(self):
        return [self.fx, 0.0, self.cx, 0.0, self.fy, self.cy, 0.0, 0.0, 1.0]

    @property
    def P(self):
        return [self.fx, 0.0, self.cx, 0.0, 0.0, self.fy, self.cy, 0.0, 0.0, 0.0, 1.0, 0.0]


class RGBDCamera:
    def __init__(self, model, width=424, height=240, camera="rgbd", min_range=0.2, max_range=10.0,
                 noise=True, seed=0, hide_groups=(GROUP_ROBOT,)):
        self.m = model
        self.width, self.height = width, height
        self.cam_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, camera)
        if self.cam_id < 0:
            raise ValueError(f"no camera '{camera}' in the model")
        self.intr = Intrinsics(width, height, model.cam_fovy[self.cam_id])
        self.gl = mujoco.GLContext(max(width, 1), max(height, 1))
        self.gl.make_current()
        self.ctx = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_150)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self.ctx)
        self.scn = mujoco.MjvScene(model, 10000)
        self.opt = mujoco.MjvOption()
        for g in range(6):
            self.opt.geomgroup[g] = 0 if g in hide_groups else 1
        self.cam = mujoco.MjvCamera()
        self.cam.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self.cam.fixedcamid = self.cam_id
        self.pert = mujoco.MjvPerturb()
        self.rect = mujoco.MjrRect(0, 0, width, height)
        self.rgb = np.zeros((height, width, 3), np.uint8)
        self.zbuf = np.zeros((height, width), np.float32)
        self.segbuf = np.zeros((height, width, 3), np.uint8)
        ext = model.stat.extent
        self.znear, self.zfar = model.vis.map.znear * ext, model.vis.map.zfar * ext
        self.min_range, self.max_range = min_range, max_range
        self.noise = noise
        self.rng = np.random.default_rng(seed)
        v, u = np.mgrid[0:height, 0:width].astype(np.float32)
        self.ray_x = (u - self.intr.cx) / self.intr.fx
        self.ray_y = (v - self.intr.cy) / self.intr.fy

    def close(self):
        self.ctx.free()
        self.gl.free()

    def _depth_from_buffer(self, zb):
        """OpenGL depth buffer (bottom row first) -> metric depth, top row first, inf for the sky."""
        n, f = self.znear, self.zfar
        # Standard OpenGL depth in [0, 1] (checked against ray casts in test/sim). float64: float32
        # loses centimetres at 10 m with zfar/znear = 6000.
        zb = zb[::-1]
        z = (n * f / (f - zb.astype(np.float64) * (f - n))).astype(np.float32)
        z[zb >= 0.99999] = np.inf
        return z

    def render(self, data, segmentation=True):
        """-> dict rgb (H,W,3 uint8), depth_true (m along the optical axis), geom (H,W int32, -1 sky).

        segmentation=False skips the second (segmentation) pass and leaves out 'geom'."""
        self.gl.make_current()
        mujoco.mjv_updateScene(self.m, data, self.opt, self.pert, self.cam, mujoco.mjtCatBit.mjCAT_ALL, self.scn)
        mujoco.mjr_render(self.rect, self.scn, self.ctx)
        mujoco.mjr_readPixels(self.rgb, self.zbuf, self.rect, self.ctx)
        out = dict(rgb=self.rgb[::-1].copy(), depth_true=self._depth_from_buffer(self.zbuf))
        if segmentation:
            flags = self.scn.flags
            flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 1
            flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 1
            shadow = flags[mujoco.mjtRndFlag.mjRND_SHADOW]
            flags[mujoco.mjtRndFlag.mjRND_SHADOW] = 0
            mujoco.mjr_render(self.rect, self.scn, self.ctx)
            mujoco.mjr_readPixels(self.segbuf, None, self.rect, self.ctx)
            flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 0
            flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 0
            flags[mujoco.mjtRndFlag.mjRND_SHADOW] = shadow
            s = self.segbuf[::-1].astype(np.int32)
            seg = s[..., 0] | (s[..., 1] << 8) | (s[..., 2] << 16)  # segid + 1, 0 = nothing
            lut = np.full(self.scn.ngeom + 2, -1, np.int32)
            for i in range(self.scn.ngeom):
                g = self.scn.geoms[i]
                if g.segid >= 0 and g.objtype == mujoco.mjtObj.mjOBJ_GEOM:
                    lut[g.segid + 1] = g.objid
            out["geom"] = lut[np.minimum(seg, len(lut) - 1)]
        return out

    def measured_depth(self, frame, glass_mask=None):
        """RealSense-like depth (m, NaN invalid): noise growing with range squared, holes at depth
        edges, random dropouts, out-of-range invalid, most glass pixels invalid (the rest see through)."""
        # Beyond the camera's range there is no measurement at all. Drop it before the noise: with
        # sigma growing as range squared, the sky (the far plane, ~200 m) would otherwise scatter
        # hundreds of points a frame to 0.2-10 m, phantom obstacles all over the costmap.
        zt = np.where(frame["depth_true"] <= self.max_range, frame["depth_true"], np.float32(np.inf))
        finite = np.isfinite(zt)
        if self.noise:
            sigma = 0.001 + 0.002 * np.where(finite, zt, 0.0) ** 2  # ~2 mm at 1 m, ~5 cm at 5 m
            z = zt + self.rng.standard_normal(zt.shape, dtype=np.float32) * sigma
            # Holes along depth discontinuities (edge shadowing of the stereo pair).
            zz = np.where(finite, zt, np.float32(1e3))
            edge = np.zeros(zt.shape, bool)
            dx = np.abs(zz[:, 1:] - zz[:, :-1]) > 0.08 * np.minimum(zz[:, 1:], zz[:, :-1])
            edge[:, 1:] |= dx
            edge[:, :-1] |= dx
            dy = np.abs(zz[1:] - zz[:-1]) > 0.08 * np.minimum(zz[1:], zz[:-1])
            edge[1:] |= dy
            u = self.rng.random(zt.shape, dtype=np.float32)
            # 70 % of edge pixels, 0.5 % of all (one uniform draw: u < 0.005 is a subset of u < 0.7).
            hole = np.where(edge, u < 0.7, u < 0.005)
            z[hole] = np.nan
        else:
            z = zt.copy()
        if glass_mask is not None and glass_mask.any():
            z[glass_mask & (self.rng.random(z.shape, dtype=np.float32) < 0.6)] = np.nan
        with np.errstate(invalid="ignore"):
            z[~((z >= self.min_range) & (z <= self.max_range))] = np.nan
        return z

    def points(self, depth):
        """Depth (m, NaN invalid) -> (H, W, 3) float32 XYZ in camera_color_optical_frame."""
        return np.stack([self.ray_x * depth, self.ray_y * depth, depth], axis=-1).astype(np.float32)
