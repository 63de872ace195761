#!/usr/bin/env python3
"""Each nodelet subscribes upstream (camera_info included) only while someone uses its output, so a robot that nobody
watches spends no CPU on segmentation (seen from the master, as `rostopic info` would)."""
import unittest

import rospy
import rostest
from sensor_msgs.msg import Image, LaserScan, PointCloud2

import perception_test_tools as tools  # noqa: E402

IMAGE = '/camera/color/image_raw'
POINTS = '/camera/depth_registered/points'
INFO = '/camera/color/camera_info'  # MaskToCloud's intrinsics for filling depth holes
MASK = '/footpath/mask'
OBSTACLES = '/footpath/obstacle_points'
INPUTS = {IMAGE, POINTS, INFO, MASK, OBSTACLES}


class LazySubscription(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('lazy_subscription_test')
        # The chain is loaded once its last nodelet advertises the scan.
        tools.wait_for(lambda: '/footpath/scan' in [t for t, _ in rospy.get_published_topics()], 60,
                       'the perception nodelets')
        rospy.sleep(1.0)

    def manager_inputs(self):
        return tools.manager_subscriptions() & INPUTS

    def expect_inputs(self, expected, what):
        try:
            tools.wait_for(lambda: self.manager_inputs() == set(expected), 10, what)
        except AssertionError:
            self.fail('%s: manager subscribes %s, expected %s' % (what, sorted(self.manager_inputs()),
                                                                  sorted(expected)))

    def use(self, topic, msg_type, expected, what):
        self.expect_inputs(set(), 'nothing subscribed before ' + what)
        sub = rospy.Subscriber(topic, msg_type, lambda m: None)
        self.expect_inputs(expected, what)
        sub.unregister()
        self.expect_inputs(set(), 'everything dropped after ' + what)

    def test_nothing_is_subscribed_while_nobody_listens(self):
        self.expect_inputs(set(), 'idle chain')

    def test_segmentation_subscribes_the_camera_for_its_mask(self):
        self.use(MASK, Image, {IMAGE}, 'a mask subscriber')

    def test_segmentation_subscribes_the_camera_for_its_overlay(self):
        self.use('/footpath/overlay', Image, {IMAGE}, 'an overlay subscriber')

    def test_mask_to_cloud_subscribes_mask_and_points(self):
        self.use('/footpath/footpath_points', PointCloud2, {IMAGE, POINTS, INFO, MASK}, 'a footpath_points subscriber')
        self.use(OBSTACLES, PointCloud2, {IMAGE, POINTS, INFO, MASK}, 'an obstacle_points subscriber')

    def test_cloud_to_scan_subscribes_the_obstacle_cloud(self):
        self.use('/footpath/scan', LaserScan, INPUTS, 'a scan subscriber')


if __name__ == '__main__':
    rostest.rosrun('footpath_nav', 'lazy_subscription', LazySubscription)
