#!/usr/bin/env python3
"""The test drives /clock: 6 s of sim time with a scan of a wall 2 m ahead, then back to the start
(as a looping bag does) and 6 s again. The costmap must go on publishing after the jump, with the
wall lethal, and say once why it cleared."""
import math
import time
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import TransformStamped
from nav_msgs.msg import OccupancyGrid
from rosgraph_msgs.msg import Clock
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import LaserScan

import perception_test_tools as tools  # noqa: E402

START = 1000.0


class TimeJump(unittest.TestCase):
    def test_costmap_survives_time_going_back(self):
        rospy.init_node('time_jump_test')
        rosout = tools.RosoutWatcher()
        clock = rospy.Publisher('/clock', Clock, queue_size=10)
        scans = rospy.Publisher('/scan', LaserScan, queue_size=10)
        tf = tf2_ros.TransformBroadcaster()
        grids = tools.Collector('/costmap/costmap', OccupancyGrid)
        tools.wait_for(lambda: scans.get_num_connections() > 0, 30, 'the costmap subscribing')

        def play(seconds):
            t = START
            while t < START + seconds:
                stamp = rospy.Time.from_sec(t)
                clock.publish(Clock(clock=stamp))
                ts = TransformStamped()
                ts.header.stamp, ts.header.frame_id, ts.child_frame_id = stamp, 'odom', 'base_link'
                ts.transform.rotation.w = 1.0
                tf.sendTransform(ts)
                scan = LaserScan()
                scan.header.stamp, scan.header.frame_id = stamp, 'base_link'
                scan.angle_min, scan.angle_max, scan.angle_increment = -0.5, 0.5, 0.01
                scan.range_min, scan.range_max = 0.1, 8.0
                n = int(round((scan.angle_max - scan.angle_min) / scan.angle_increment)) + 1
                scan.ranges = [2.0 / math.cos(scan.angle_min + i * scan.angle_increment) for i in range(n)]
                scans.publish(scan)
                time.sleep(0.02)  # 5x faster than real time
                t += 0.1

        play(6.0)
        tools.wait_for(lambda: grids.count() > 0, 10, 'a costmap before the jump')
        before = grids.count()
        play(6.0)  # the clock starts over at START
        self.assertGreater(grids.count(), before + 3, 'the costmap stopped publishing after time went back')
        last = grids.messages[-1]
        self.assertLess(last.header.stamp.to_sec(), START + 6.5)
        info = last.info
        i = int((2.0 - info.origin.position.x) / info.resolution)
        j = int((0.0 - info.origin.position.y) / info.resolution)
        window = [last.data[(j + dj) * info.width + i + di] for dj in (-1, 0, 1) for di in (-1, 0, 1)]
        self.assertIn(100, window, 'the wall 2 m ahead is lethal after the jump')
        self.assertEqual(len(rosout.matching('time moved backwards', Log.WARN)), 1)


if __name__ == '__main__':
    rostest.rosrun('footpath_nav', 'time_jump', TimeJump)
