"""The simulator as a ROS node: /clock, sensors at their rates in sim time, /cmd_vel in, /odom and
tf out, ground truth on ~ground_truth and in a per-trial JSON log.

Simulated time advances in fixed physics steps; every message is stamped with it, so the data
stay consistent when the machine is slower than real_time_factor asks (time just runs slower).
"""
import json
import math
import os
import threading
import time

import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped, Twist
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image, PointCloud2, PointField
from std_msgs.msg import Header, String

from .core import LABEL_FOOTPATH, Simulator
from .mjcf import JACKAL
from .world import WorldError, load_world


def _quat_yaw(yaw):
    return (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))


def _tf(parent, child, stamp, xyz, q):
    t = TransformStamped()
    t.header.stamp, t.header.frame_id, t.child_frame_id = stamp, parent, child
    t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = xyz
    (t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w) = q
    return t


XYZRGB_FIELDS = [PointField("x", 0, PointField.FLOAT32, 1), PointField("y", 4, PointField.FLOAT32, 1),
                 PointField("z", 8, PointField.FLOAT32, 1), PointField("rgb", 16, PointField.FLOAT32, 1)]
VELODYNE_FIELDS = [PointField("x", 0, PointField.FLOAT32, 1), PointField("y", 4, PointField.FLOAT32, 1),
                   PointField("z", 8, PointField.FLOAT32, 1), PointField("intensity", 12, PointField.FLOAT32, 1),
                   PointField("ring", 16, PointField.UINT16, 1)]


def registered_cloud(points, rgb, header):
    """Organized XYZRGB (realsense2_camera layout: 32-byte points, rgb packed in a float)."""
    h, w = rgb.shape[:2]
    buf = np.zeros((h, w, 8), np.float32)
    buf[..., :3] = points
    packed = (rgb[..., 0].astype(np.uint32) << 16) | (rgb[..., 1].astype(np.uint32) << 8) | rgb[..., 2]
    buf[..., 4] = packed.view(np.float32)
    msg = PointCloud2(header=header, height=h, width=w, fields=XYZRGB_FIELDS, is_bigendian=False,
                      point_step=32, row_step=32 * w, is_dense=False)
    msg.data = buf.tobytes()
    return msg


def velodyne_cloud(pts, header):
    n = len(pts)
    dt = np.dtype([("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("intensity", "<f4"), ("ring", "<u2"), ("pad", "V14")])
    arr = np.zeros(n, dt)
    arr["x"], arr["y"], arr["z"], arr["intensity"] = pts[:, 0], pts[:, 1], pts[:, 2], pts[:, 3]
    arr["ring"] = pts[:, 4].astype(np.uint16)
    return PointCloud2(header=header, height=1, width=n, fields=VELODYNE_FIELDS, is_bigendian=False,
                       point_step=32, row_step=32 * n, is_dense=True, data=arr.tobytes())


def camera_info(intr, header):
    ci = CameraInfo(header=header, width=intr.width, height=intr.height, distortion_model="plumb_bob")
    ci.D, ci.K, ci.P = [0.0] * 5, intr.K, intr.P
    ci.R = [1.0, 0, 0, 0, 1.0, 0, 0, 0, 1.0]
    return ci


def static_transforms(stamp):
    """base_link -> camera_link -> camera_color_optical_frame, base_link -> velodyne."""
    J = JACKAL
    pitch = math.radians(J["camera_pitch_deg"])
    return [_tf("base_link", "camera_link", stamp, J["camera_xyz"],
                (0.0, math.sin(pitch / 2), 0.0, math.cos(pitch / 2))),
            # camera_link (x fwd, y left, z up) -> optical (x right, y down, z fwd)
            _tf("camera_link", "camera_color_optical_frame", stamp, (0.0, 0.0, 0.0), (-0.5, 0.5, -0.5, 0.5)),
            _tf("base_link", "velodyne", stamp, J["velodyne_xyz"], (0.0, 0.0, 0.0, 1.0))]


def color_image(rgb, header):
    h, w = rgb.shape[:2]
    return Image(header=header, height=h, width=w, encoding="rgb8", is_bigendian=0, step=3 * w, data=rgb.tobytes())


def mono8_image(mask, header):
    h, w = mask.shape
    return Image(header=header, height=h, width=w, encoding="mono8", is_bigendian=0, step=w, data=mask.tobytes())


def depth_image(depth, header):
    """Depth (m, NaN invalid) -> 16UC1 mm, 0 invalid."""
    h, w = depth.shape
    mm = np.clip(np.nan_to_num(depth * 1000.0, nan=0.0), 0, 65535).astype(np.uint16)
    return Image(header=header, height=h, width=w, encoding="16UC1", is_bigendian=0, step=2 * w, data=mm.tobytes())


def odom_messages(sim, stamp):
    """-> (odom Odometry, odom -> base_link TransformStamped, ground-truth Odometry in 'world')."""
    o = sim.odom
    msg = Odometry()
    msg.header.stamp, msg.header.frame_id, msg.child_frame_id = stamp, "odom", "base_link"
    msg.pose.pose.position.x, msg.pose.pose.position.y = o.x, o.y
    q = _quat_yaw(o.yaw)
    (msg.pose.pose.orientation.x, msg.pose.pose.orientation.y, msg.pose.pose.orientation.z,
     msg.pose.pose.orientation.w) = q
    msg.twist.twist.linear.x, msg.twist.twist.angular.z = o.v, o.w
    msg.pose.covariance[0] = msg.pose.covariance[7] = 1e-3
    msg.pose.covariance[35] = 1e-2
    r = sim.robot
    gt = Odometry()
    gt.header.stamp, gt.header.frame_id, gt.child_frame_id = stamp, "world", "base_link"
    gt.pose.pose.position.x, gt.pose.pose.position.y = r.x, r.y
    (gt.pose.pose.orientation.x, gt.pose.pose.orientation.y, gt.pose.pose.orientation.z,
     gt.pose.pose.orientation.w) = _quat_yaw(r.yaw)
    gt.twist.twist.linear.x, gt.twist.twist.angular.z = r.v, r.w
    return msg, _tf("odom", "base_link", stamp, (o.x, o.y, 0.0), q), gt


class SimNode:
    def __init__(self):
        p = lambda name, default: rospy.get_param("~" + name, default)  # noqa: E731
        scenario = p("world", "outdoor_grass")
        try:
            world = load_world(scenario, seed=p("seed", None) if p("randomize", False) else None,
                               pedestrians=p("pedestrians", True), walkers=p("walkers", "world"))
        except WorldError as e:
            rospy.logfatal(str(e))
            raise SystemExit(2)
        self.width, self.height = int(p("width", 424)), int(p("height", 240))
        self.rtf = float(p("real_time_factor", 1.0))
        self.camera_rate = float(p("camera_rate", 10.0))
        self.lidar_rate = float(p("lidar_rate", 10.0))
        self.odom_rate = float(p("odom_rate", 50.0))
        self.gt_rate = float(p("ground_truth_rate", 10.0))
        self.duration = float(p("max_duration", 0.0))
        self.log_path = p("trial_log", "")
        self.stop_at_goal = bool(p("stop_at_goal", False))
        robot = dict(max_v=p("max_linear_velocity", 2.0), max_w=p("max_angular_velocity", 4.0),
                     max_acc=p("max_linear_acceleration", 3.0), max_ang_acc=p("max_angular_acceleration", 6.0),
                     cmd_timeout=p("cmd_vel_timeout", 0.25))
        self.sim = Simulator(world, self.width, self.height, seed=int(p("seed", 0) or 0),
                             physics_dt=float(p("physics_dt", 0.01)), near_margin=float(p("near_margin", 0.10)),
                             camera=self.camera_rate > 0, lidar=self.lidar_rate > 0, noise=bool(p("noise", True)),
                             assist_timeout=float(p("assist_timeout", 20.0)), robot_params=robot)
        self.lock = threading.Lock()
        self.pending_cmd = None
        self.pub_clock = rospy.Publisher("/clock", Clock, queue_size=10)
        self.pub_img = rospy.Publisher("/camera/color/image_raw", Image, queue_size=2)
        self.pub_info = rospy.Publisher("/camera/color/camera_info", CameraInfo, queue_size=2)
        self.pub_cloud = rospy.Publisher("/camera/depth_registered/points", PointCloud2, queue_size=2)
        self.pub_depth = rospy.Publisher("/camera/aligned_depth_to_color/image_raw", Image, queue_size=2)
        self.pub_depth_info = rospy.Publisher("/camera/aligned_depth_to_color/camera_info", CameraInfo, queue_size=2)
        self.pub_velo = rospy.Publisher("/velodyne_points", PointCloud2, queue_size=2)
        self.pub_odom = rospy.Publisher("/odom", Odometry, queue_size=10)
        self.pub_gt = rospy.Publisher("~ground_truth", String, queue_size=2)
        self.pub_gt_odom = rospy.Publisher("~ground_truth_odom", Odometry, queue_size=10)
        self.pub_gt_mask = rospy.Publisher("~ground_truth_mask", Image, queue_size=2)
        self.tfb = tf2_ros.TransformBroadcaster()
        self.static_tfb = tf2_ros.StaticTransformBroadcaster()
        rospy.Subscriber("/cmd_vel", Twist, self._on_cmd, queue_size=1)
        rospy.loginfo("sim: world %s (%s), camera %dx%d at %.1f Hz, lidar %.1f Hz, rtf %.2f",
                      world["name"], world["file"], self.width, self.height, self.camera_rate,
                      self.lidar_rate, self.rtf)

    def _on_cmd(self, msg):
        with self.lock:
            self.pending_cmd = (msg.linear.x, msg.angular.z)

    def _camera_info(self, header):
        return camera_info(self.sim.camera.intr, header)

    def _static_tfs(self, stamp):
        self.static_tfb.sendTransform(static_transforms(stamp))

    def _publish_camera(self, stamp):
        want_labels = self.pub_gt_mask.get_num_connections() > 0  # the label pass only when asked
        f = self.sim.camera_frame(segmentation=want_labels)
        h = Header(stamp=stamp, frame_id="camera_color_optical_frame")
        if want_labels:
            self.pub_gt_mask.publish(mono8_image(np.where(f["label"] == LABEL_FOOTPATH, 255, 0).astype(np.uint8), h))
        self.pub_img.publish(color_image(f["rgb"], h))
        self.pub_info.publish(self._camera_info(h))
        if self.pub_cloud.get_num_connections() > 0:
            self.pub_cloud.publish(registered_cloud(f["points"], f["rgb"], h))
        if self.pub_depth.get_num_connections() > 0 or self.pub_depth_info.get_num_connections() > 0:
            self.pub_depth.publish(depth_image(f["depth"], h))
            self.pub_depth_info.publish(self._camera_info(h))

    def _publish_odom(self, stamp):
        odom, tf, gt = odom_messages(self.sim, stamp)
        self.pub_odom.publish(odom)
        self.tfb.sendTransform(tf)
        self.pub_gt_odom.publish(gt)

    def write_log(self):
        if not self.log_path or getattr(self, "_logged", False):
            return
        self._logged = True
        s = self.sim.ground_truth()
        os.makedirs(os.path.dirname(os.path.abspath(self.log_path)), exist_ok=True)
        with open(self.log_path, "w") as f:
            json.dump(s, f, indent=1, default=float)
        rospy.loginfo("sim: trial log %s: %s", self.log_path,
                      {k: s[k] for k in ("success", "duration", "unsafe_time", "collisions", "assists")})

    def spin(self):
        sim = self.sim
        dt_ns = int(round(sim.dt * 1e9))
        next_cam = next_lidar = next_odom = next_gt = 0.0
        wall0 = time.monotonic()
        self.pub_clock.publish(Clock(clock=rospy.Time(0, 1)))
        self._static_tfs(rospy.Time(0, 1))
        eps = 1e-9
        while not rospy.is_shutdown():
            with self.lock:
                cmd, self.pending_cmd = self.pending_cmd, None
            if cmd is not None:
                sim.command(*cmd)
            sim.step()
            stamp = rospy.Time(0, sim.k * dt_ns)
            self.pub_clock.publish(Clock(clock=stamp))
            if sim.t + eps >= next_odom:
                next_odom += 1.0 / self.odom_rate
                self._publish_odom(stamp)
            if sim.camera is not None and sim.t + eps >= next_cam:
                next_cam += 1.0 / self.camera_rate
                self._publish_camera(stamp)
            if sim.lidar is not None and sim.t + eps >= next_lidar:
                next_lidar += 1.0 / self.lidar_rate
                pts, _ = sim.lidar_scan()
                self.pub_velo.publish(velodyne_cloud(pts, Header(stamp=stamp, frame_id="velodyne")))
            if self.gt_rate > 0 and sim.t + eps >= next_gt:
                next_gt += 1.0 / self.gt_rate
                self.pub_gt.publish(String(data=json.dumps(sim.ground_truth(), default=float)))
            if (self.duration > 0 and sim.t >= self.duration) or (self.stop_at_goal and sim.metrics.goal_reached):
                break
            if self.rtf > 0:
                ahead = wall0 + sim.t / self.rtf - time.monotonic()
                if ahead > 0:
                    time.sleep(ahead)
                elif ahead < -1.0:  # far behind: do not try to catch up in a burst
                    wall0 -= ahead + 1.0
        self.write_log()


def main():
    rospy.init_node("footpath_sim")
    node = SimNode()
    rospy.on_shutdown(node.write_log)
    node.spin()
