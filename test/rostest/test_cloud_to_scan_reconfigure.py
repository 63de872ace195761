#!/usr/bin/env python3
"""CloudToScan's dynamic_reconfigure parameters: what a user changes in rqt_reconfigure shows in
the next scan; a setting the scan cannot take is refused and the old one kept; the .cfg's
defaults are the ones the nodelet records."""
import threading
import unittest

import numpy as np
import rospy
import rostest
from dynamic_reconfigure.client import Client
from sensor_msgs import point_cloud2
from sensor_msgs.msg import LaserScan, PointCloud2
from std_msgs.msg import Header

# Three points in the scan's frame: straight ahead at 5 m (z 0.2), 9 m at +0.2 rad (z 0.2), and
# 3 m at -0.2 rad, 0.7 m up.
POINTS = [(5.0, 0.0, 0.2), (9.0 * np.cos(0.2), 9.0 * np.sin(0.2), 0.2),
          (3.0 * np.cos(-0.2), 3.0 * np.sin(-0.2), 0.7)]


class CloudToScanReconfigure(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('reconfigure_test')
        cls.lock = threading.Lock()
        cls.scans = []
        rospy.Subscriber('scan', LaserScan, cls._on_scan, queue_size=10)
        cls.pub = rospy.Publisher('cloud', PointCloud2, queue_size=2)
        cls.timer = rospy.Timer(rospy.Duration(0.05), cls._publish)
        cls.client = Client('cloud_to_scan', timeout=30)

    @classmethod
    def _publish(cls, _event):
        header = Header(stamp=rospy.Time.now(), frame_id='base_link')
        cls.pub.publish(point_cloud2.create_cloud_xyz32(header, POINTS))

    @classmethod
    def _on_scan(cls, msg):
        with cls.lock:
            cls.scans.append((rospy.get_time(), msg))

    def scan_after(self, t, timeout=10.0):
        end = rospy.get_time() + timeout
        while rospy.get_time() < end and not rospy.is_shutdown():
            with self.lock:
                later = [m for s, m in self.scans if s > t + 0.2]   # one cloud period for the settings to reach
            if later:
                return later[-1]
            rospy.sleep(0.05)
        self.fail('no scan within %.0f s' % timeout)

    @staticmethod
    def beam(scan, angle):
        return scan.ranges[int(round((angle - scan.angle_min) / scan.angle_increment))]

    def reconfigure(self, **kw):
        self.client.update_configuration(kw)
        return rospy.get_time()

    def test_1_defaults_are_the_cfg_and_the_yaml(self):
        config = self.client.get_configuration(timeout=10)
        self.assertAlmostEqual(config['range_max'], 8.0)
        self.assertAlmostEqual(config['angle_min'], -0.54692725846)
        # one default per parameter: what the .cfg describes is what the nodelet records (and
        # param_defaults.test holds the shipped yaml to the recorded ones)
        recorded = rospy.get_param('cloud_to_scan/defaults')
        described = {p['name']: p['default'] for p in self.client.get_parameter_descriptions()}
        self.assertEqual(sorted(described), sorted(['min_height', 'max_height', 'angle_min', 'angle_max',
                                                    'angle_increment', 'range_min', 'range_max', 'use_inf',
                                                    'inf_epsilon']))
        for name, value in described.items():
            self.assertEqual(recorded[name], value, name)

    def test_2_range_max_takes_the_far_point(self):
        scan = self.scan_after(self.reconfigure(range_max=8.0, min_height=-0.2, max_height=1.0))
        self.assertAlmostEqual(self.beam(scan, 0.0), 5.0, places=3)
        self.assertEqual(self.beam(scan, 0.2), float('inf'))            # 9 m: beyond range_max
        scan = self.scan_after(self.reconfigure(range_max=10.0))
        self.assertAlmostEqual(self.beam(scan, 0.2), 9.0, places=3)
        self.assertAlmostEqual(scan.range_max, 10.0, places=4)

    def test_3_height_band(self):
        scan = self.scan_after(self.reconfigure(range_max=10.0, min_height=-0.2, max_height=1.0))
        self.assertAlmostEqual(self.beam(scan, -0.2), 3.0, places=3)
        scan = self.scan_after(self.reconfigure(max_height=0.5))
        self.assertEqual(self.beam(scan, -0.2), float('inf'))           # 0.7 m up: above the band
        self.assertAlmostEqual(self.beam(scan, 0.0), 5.0, places=3)
        scan = self.scan_after(self.reconfigure(use_inf=False, inf_epsilon=1.0))
        self.assertAlmostEqual(self.beam(scan, -0.2), 11.0, places=3)   # range_max + inf_epsilon

    def test_4_a_setting_the_scan_cannot_take_is_refused(self):
        before = self.scan_after(self.reconfigure(angle_min=-0.5, angle_max=0.5, range_max=10.0, use_inf=True,
                                                  max_height=1.0))
        after = self.scan_after(self.reconfigure(angle_min=0.4, angle_max=-0.4))
        self.assertEqual(len(after.ranges), len(before.ranges))
        self.assertAlmostEqual(after.angle_min, before.angle_min, places=5)
        self.assertAlmostEqual(self.beam(after, 0.0), 5.0, places=3)    # still scanning
        kept = self.client.get_configuration(timeout=10)                # and says what it uses
        self.assertAlmostEqual(kept['angle_min'], -0.5)
        self.assertAlmostEqual(kept['angle_max'], 0.5)


if __name__ == '__main__':
    rostest.rosrun('footpath_nav', 'cloud_to_scan_reconfigure', CloudToScanReconfigure)
