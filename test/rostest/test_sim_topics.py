#!/usr/bin/env python3
"""rostest: drive the simulator with a scripted cmd_vel; check rates (sim time), frames, stamps
against /clock, message layouts and tf (odom -> base_link moves as commanded; static mounts)."""
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image, PointCloud2

TOPICS = {
    "/camera/color/image_raw": (Image, "camera_color_optical_frame", 10.0),
    "/camera/color/camera_info": (CameraInfo, "camera_color_optical_frame", 10.0),
    "/camera/depth_registered/points": (PointCloud2, "camera_color_optical_frame", 10.0),
    "/camera/aligned_depth_to_color/image_raw": (Image, "camera_color_optical_frame", 10.0),
    "/velodyne_points": (PointCloud2, "velodyne", 10.0),
    "/odom": (Odometry, "odom", 50.0),
}


class SimTopics(unittest.TestCase):
    def test_topics_under_scripted_drive(self):
        lock = threading.Lock()
        got = {t: [] for t in TOPICS}
        last = {}
        clock = []

        def on_clock(m):
            with lock:
                clock.append(m.clock.to_sec())

        def make_cb(topic):
            def cb(m):
                with lock:
                    got[topic].append((m.header.stamp.to_sec(), m.header.frame_id, clock[-1] if clock else None))
                    last[topic] = m
            return cb

        rospy.Subscriber("/clock", Clock, on_clock)
        subs = [rospy.Subscriber(t, c, make_cb(t), queue_size=20) for t, (c, _, _) in TOPICS.items()]  # noqa: F841
        buf = tf2_ros.Buffer()
        tf2_ros.TransformListener(buf)
        pub = rospy.Publisher("/cmd_vel", Twist, queue_size=1)
        # Wait for sim time to start.
        for _ in range(300):  # wall time: sim time starts with the first /clock
            if clock:
                break
            time.sleep(0.1)
        self.assertTrue(clock, "no /clock")
        t_start = rospy.get_time()
        start_odom = None
        rate = rospy.Rate(20)
        cmd = Twist()
        cmd.linear.x = 0.5
        while rospy.get_time() - t_start < 6.0 and not rospy.is_shutdown():
            if start_odom is None and "/odom" in last:
                start_odom = last["/odom"].pose.pose.position.x
            pub.publish(cmd)
            rate.sleep()
        with lock:
            snapshot = {t: list(v) for t, v in got.items()}
        t_end = rospy.get_time()
        for topic, (_, frame, hz) in TOPICS.items():
            msgs = snapshot[topic]
            self.assertGreater(len(msgs), 0, topic)
            stamps = [s for s, _, _ in msgs]
            span = stamps[-1] - stamps[0]
            measured = (len(stamps) - 1) / span if span > 0 else 0
            self.assertAlmostEqual(measured, hz, delta=0.15 * hz, msg=f"{topic}: {measured:.1f} Hz in sim time")
            self.assertTrue(all(f == frame for _, f, _ in msgs), f"{topic}: frame")
            # Stamps are sim time: within the run and close to /clock when received.
            self.assertTrue(all(0 < s <= t_end + 0.05 for s in stamps), topic)
            lags = [c - s for s, _, c in msgs if c is not None]
            self.assertLess(max(lags), 0.5, f"{topic}: stamp lags /clock by {max(lags):.2f} s")
            # /clock and each topic are separate connections, so a message may overtake the clock
            # message of its step on a loaded machine (seen: 0.06 s); more would be a stamping bug.
            self.assertGreater(min(lags), -0.2, f"{topic}: stamp ahead of /clock")
        img = last["/camera/color/image_raw"]
        self.assertEqual((img.width, img.height, img.encoding), (424, 240, "rgb8"))
        cloud = last["/camera/depth_registered/points"]
        self.assertEqual((cloud.width, cloud.height), (424, 240))
        self.assertEqual([f.name for f in cloud.fields], ["x", "y", "z", "rgb"])
        depth = last["/camera/aligned_depth_to_color/image_raw"]
        self.assertEqual(depth.encoding, "16UC1")
        velo = last["/velodyne_points"]
        self.assertEqual([f.name for f in velo.fields], ["x", "y", "z", "intensity", "ring"])
        self.assertGreater(velo.width, 5000)
        info = last["/camera/color/camera_info"]
        self.assertAlmostEqual(info.K[0], info.K[4], delta=1e-6)
        # tf: static mounts, and odom -> base_link moved forward about as commanded.
        for parent, child in (("base_link", "camera_link"), ("camera_link", "camera_color_optical_frame"),
                              ("base_link", "velodyne"), ("odom", "base_link")):
            self.assertTrue(buf.can_transform(parent, child, rospy.Time(0), rospy.Duration(2.0)), f"{parent}->{child}")
        tr = buf.lookup_transform("odom", "base_link", rospy.Time(0))
        moved = tr.transform.translation.x - (start_odom or 0.0)
        self.assertGreater(moved, 1.5, f"moved {moved:.2f} m in odom")
        self.assertLess(moved, 3.2)
        opt = buf.lookup_transform("base_link", "camera_color_optical_frame", rospy.Time(0))
        self.assertGreater(opt.transform.translation.z, 0.2)
        # The robot stops after the cmd_vel timeout.
        rospy.sleep(1.0)
        v = last["/odom"].twist.twist.linear.x
        self.assertLess(abs(v), 0.05)


if __name__ == "__main__":
    rospy.init_node("sim_topics_test")
    rostest.rosrun("footpath_nav", "sim_topics", SimTopics)
