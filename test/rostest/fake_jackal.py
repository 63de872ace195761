#!/usr/bin/env python3
"""A kinematic Jackal for planner tests: integrates cmd_vel (stops on a 0.5 s timeout), publishes
/odom and tf odom -> base_link -> velodyne, and a Velodyne-like cloud of the poles in ~poles
(x, y, radius in odom) that lie within 5 m. /fake_jackal/sensors (std_msgs/Bool) switches the
cloud off, to test the planner's stale-data stop; /fake_jackal/stuck (Bool) makes the wheels slip
(cmd_vel is ignored), to drive the planner into its recoveries; /fake_jackal/walker
(std_msgs/Float64MultiArray [t0, x, y, vx, vy]) sends a blind walker (a 0.25 m cylinder) from
(x, y) at t0 at (vx, vy) m/s through the cloud."""
import math
import threading

import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped, Twist
from nav_msgs.msg import Odometry
from sensor_msgs import point_cloud2
from sensor_msgs.msg import PointCloud2
from std_msgs.msg import Bool, Float64MultiArray, Header


class FakeJackal(object):
    def __init__(self):
        self.poles = rospy.get_param('~poles', [])
        self.x, self.y, self.yaw = 0.0, 0.0, 0.0
        self.v, self.w, self.last_cmd = 0.0, 0.0, rospy.Time(0)
        self.sensors = True
        self.stuck = False
        self.walker = None
        self.lock = threading.Lock()
        self.tf = tf2_ros.TransformBroadcaster()
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        self.odom_pub = rospy.Publisher('/odom', Odometry, queue_size=5)
        self.cloud_pub = rospy.Publisher('/velodyne_points', PointCloud2, queue_size=2)
        rospy.Subscriber('/cmd_vel', Twist, self.on_cmd)
        rospy.Subscriber('/fake_jackal/sensors', Bool, self.on_sensors)
        rospy.Subscriber('/fake_jackal/stuck', Bool, self.on_stuck)
        rospy.Subscriber('/fake_jackal/walker', Float64MultiArray, self.on_walker)
        t = TransformStamped()
        t.header.stamp = rospy.Time.now()
        t.header.frame_id, t.child_frame_id = 'base_link', 'velodyne'
        t.transform.translation.z = 0.4
        t.transform.rotation.w = 1.0
        self.static_tf.sendTransform(t)

    def on_cmd(self, msg):
        with self.lock:
            self.v, self.w, self.last_cmd = msg.linear.x, msg.angular.z, rospy.Time.now()

    def on_sensors(self, msg):
        self.sensors = msg.data

    def on_stuck(self, msg):
        self.stuck = msg.data

    def on_walker(self, msg):
        self.walker = tuple(msg.data)

    def step(self, dt):
        with self.lock:
            if self.stuck or (rospy.Time.now() - self.last_cmd).to_sec() > 0.5:
                self.v = self.w = 0.0
            self.yaw += self.w * dt
            self.x += self.v * dt * math.cos(self.yaw)
            self.y += self.v * dt * math.sin(self.yaw)
        now = rospy.Time.now()
        t = TransformStamped()
        t.header.stamp = now
        t.header.frame_id, t.child_frame_id = 'odom', 'base_link'
        t.transform.translation.x, t.transform.translation.y = self.x, self.y
        t.transform.rotation.z, t.transform.rotation.w = math.sin(self.yaw / 2), math.cos(self.yaw / 2)
        self.tf.sendTransform(t)
        odom = Odometry()
        odom.header = t.header
        odom.child_frame_id = 'base_link'
        odom.pose.pose.position.x, odom.pose.pose.position.y = self.x, self.y
        odom.pose.pose.orientation = t.transform.rotation
        odom.twist.twist.linear.x, odom.twist.twist.angular.z = self.v, self.w
        self.odom_pub.publish(odom)
        return now

    def cloud(self, stamp):
        pts = []
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        poles = list(self.poles)
        if self.walker:
            t0, x, y, vx, vy = self.walker
            dt = stamp.to_sec() - t0
            poles.append((x + vx * dt, y + vy * dt, 0.25))
        for px, py, r in poles:
            for k in range(24):  # the pole's surface, 0.1 .. 0.9 m up
                a = 2 * math.pi * k / 24
                wx, wy = px + r * math.cos(a), py + r * math.sin(a)
                dx, dy = wx - self.x, wy - self.y
                if math.hypot(dx, dy) > 5.0:
                    continue
                bx, by = c * dx + s * dy, -s * dx + c * dy
                for z in (0.1, 0.3, 0.5, 0.7, 0.9):
                    pts.append((bx, by, z - 0.4))
        return point_cloud2.create_cloud_xyz32(Header(stamp=stamp, frame_id='velodyne'), pts)

    def run(self):
        rate, k = rospy.Rate(20), 0
        while not rospy.is_shutdown():
            stamp = self.step(0.05)
            k += 1
            if self.sensors and k % 2 == 0:
                self.cloud_pub.publish(self.cloud(stamp))
            rate.sleep()


if __name__ == '__main__':
    rospy.init_node('fake_jackal')
    FakeJackal().run()
