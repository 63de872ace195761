"""Diff-drive Jackal kinematics with velocity/acceleration limits and a cmd_vel timeout, and
odometry as the Jackal's filtered one: wheel encoders for distance, a gyro for heading, with drift."""
import math

import numpy as np


class DiffDrive:
    def __init__(self, x=0.0, y=0.0, yaw=0.0, max_v=2.0, max_w=4.0, max_acc=3.0, max_ang_acc=6.0,
                 cmd_timeout=0.25, track=0.37559, wheel_radius=0.098):
        self.x, self.y, self.yaw = x, y, yaw
        self.v = self.w = 0.0
        self.max_v, self.max_w, self.max_acc, self.max_ang_acc = max_v, max_w, max_acc, max_ang_acc
        self.cmd_timeout = cmd_timeout
        self.track, self.wheel_radius = track, wheel_radius
        self.cmd = (0.0, 0.0)
        self.cmd_time = -1e9

    def command(self, v, w, t):
        self.cmd = (float(v), float(w))
        self.cmd_time = t

    def target(self, t):
        if t - self.cmd_time > self.cmd_timeout:
            return 0.0, 0.0
        v, w = self.cmd
        return (max(-self.max_v, min(self.max_v, v)), max(-self.max_w, min(self.max_w, w)))

    def step(self, dt, t):
        """Advance dt; returns the pose before the step (for undoing a blocked move)."""
        tv, tw = self.target(t)
        dv, dw = self.max_acc * dt, self.max_ang_acc * dt
        self.v += max(-dv, min(dv, tv - self.v))
        self.w += max(-dw, min(dw, tw - self.w))
        prev = (self.x, self.y, self.yaw)
        # Exact arc integration.
        if abs(self.w) < 1e-9:
            self.x += self.v * dt * math.cos(self.yaw)
            self.y += self.v * dt * math.sin(self.yaw)
        else:
            r = self.v / self.w
            ny = self.yaw + self.w * dt
            self.x += r * (math.sin(ny) - math.sin(self.yaw))
            self.y += -r * (math.cos(ny) - math.cos(self.yaw))
            self.yaw = ny
        self.yaw = math.atan2(math.sin(self.yaw), math.cos(self.yaw))
        return prev

    def wheel_speeds(self):
        """(left, right) wheel angular speeds in rad/s."""
        return ((self.v - self.w * self.track / 2) / self.wheel_radius,
                (self.v + self.w * self.track / 2) / self.wheel_radius)

    def set_pose(self, x, y, yaw):
        self.x, self.y, self.yaw = x, y, yaw


class EncoderOdometry:
    """The Jackal's /odometry/filtered in the odom frame (starts at the identity): distance from
    the wheel encoders (noisy ticks, per-wheel scale error), heading from the IMU's gyro, as
    robot_localization fuses them there (the gyro's yaw rate, the wheels' forward speed).
    Heading from the wheels alone is what bends a straight drive: their 0.02 % scale error and
    1 % tick noise left a median 0.30 m (up to 0.54 m) of lateral error over a 24 m straight at
    0.5 m/s in 20 seeds, the size of the 0.5 m goal tolerance; with the gyro, 0.07 m (up to 0.21 m).
    The gyro's error is the bias left after its start-up zeroing, drawn per seed (gyro_bias_sd,
    0.01 deg/s = 36 deg/h, a consumer MEMS gyro's in-run stability), its white noise (gyro_noise,
    deg/s/sqrt(Hz)) and a scale error that only net turns feel. gyro=False gives the wheels'
    heading (track_error applies)."""

    def __init__(self, track=0.37559, wheel_radius=0.098, ticks_per_rev=78000 / 2 / math.pi,
                 scale_error=(0.0002, -0.0002), track_error=0.01, noise=0.01, seed=0, gyro=True,
                 gyro_bias_sd=math.radians(0.01), gyro_noise=math.radians(0.005), gyro_scale_error=0.003):
        self.track, self.r = track, wheel_radius
        self.rng = np.random.default_rng(seed)
        self.scale = (1.0 + scale_error[0], 1.0 + scale_error[1])
        self.track_est = track * (1.0 + track_error)
        self.noise = noise
        self.tick = 2 * math.pi / ticks_per_rev
        self.gyro = gyro
        self.gyro_bias = gyro_bias_sd * self.rng.standard_normal()
        self.gyro_noise = gyro_noise
        self.gyro_scale = 1.0 + gyro_scale_error
        self.x = self.y = self.yaw = 0.0
        self.v = self.w = 0.0
        self.acc = [0.0, 0.0]  # true wheel angles, quantised into ticks
        self.ticks = [0, 0]

    def carry(self, before, after):
        """The robot was moved from world pose `before` to `after` (an assist: the paper's were by
        joystick, so the wheels saw the move): the odometry moves with it, its drift so far kept."""
        # world_T_odom = before * odom^-1 stays; the new odometry pose is world_T_odom^-1 * after.
        bx, by, byaw = before
        ax, ay, ayaw = after
        dyaw = byaw - self.yaw  # world_T_odom's rotation
        c, s = math.cos(dyaw), math.sin(dyaw)
        ox = bx - (c * self.x - s * self.y)  # world_T_odom's translation
        oy = by - (s * self.x + c * self.y)
        self.x = c * (ax - ox) + s * (ay - oy)
        self.y = -s * (ax - ox) + c * (ay - oy)
        self.yaw = math.atan2(math.sin(ayaw - dyaw), math.cos(ayaw - dyaw))
        self.v = self.w = 0.0

    def update(self, wl, wr, dt):
        """wl, wr: the true wheel speeds (rad/s) over the step dt; the gyro sees the yaw rate they
        make (the robot does not skid in this model)."""
        deltas = []
        for i, w in enumerate((wl, wr)):
            self.acc[i] += w * dt * (1.0 + self.noise * self.rng.standard_normal())
            t = int(math.floor(self.acc[i] / self.tick))
            deltas.append((t - self.ticks[i]) * self.tick * self.r * self.scale[i])
            self.ticks[i] = t
        dl, dr = deltas
        ds = (dl + dr) / 2
        if self.gyro:
            rate = (wr - wl) * self.r / self.track
            noise = self.gyro_noise / math.sqrt(dt) * self.rng.standard_normal() if dt > 0 else 0.0
            dth = (rate * self.gyro_scale + self.gyro_bias + noise) * dt
        else:
            dth = (dr - dl) / self.track_est
        self.x += ds * math.cos(self.yaw + dth / 2)
        self.y += ds * math.sin(self.yaw + dth / 2)
        self.yaw = math.atan2(math.sin(self.yaw + dth), math.cos(self.yaw + dth))
        if dt > 0:
            self.v, self.w = ds / dt, dth / dt
