#!/usr/bin/env python3
"""Bad input never takes the manager down: each kind gives one clear, throttled error that names
the problem and the fix, the frame is dropped, and good frames afterwards still go through."""
import struct
import unittest

import rospy
import rostest
from nodelet.srv import NodeletList
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import Image, LaserScan, PointCloud2, PointField

import perception_test_tools as tools  # noqa: E402

BAD_FRAMES = 5  # sent within a second: a throttled error shows once


def image(encoding, w=64, h=48, stamp=None, channels=3, fill=128):
    msg = Image(height=h, width=w, encoding=encoding, step=w * channels)
    msg.header.stamp = stamp or rospy.Time.now()
    msg.header.frame_id = 'camera_color_optical_frame'
    msg.data = bytes([fill]) * (w * h * channels)
    return msg


def cloud(w, h, stamp, fields=('x', 'y', 'z'), frame='camera_color_optical_frame', z=2.0):
    msg = PointCloud2(width=w, height=h, point_step=4 * len(fields), is_dense=False)
    msg.row_step = w * msg.point_step
    msg.fields = [PointField(name=n, offset=4 * i, datatype=PointField.FLOAT32, count=1)
                  for i, n in enumerate(fields)]
    msg.header.stamp = stamp
    msg.header.frame_id = frame
    msg.data = struct.pack('<%df' % (w * h * len(fields)), *([0.1, 0.0, z][:len(fields)] * (w * h)))
    return msg


class BadInput(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('bad_input_test')
        cls.rosout = tools.RosoutWatcher()
        cls.images = rospy.Publisher('/bad/image', Image, queue_size=10)
        cls.masks = rospy.Publisher('/bad/mask', Image, queue_size=10)
        cls.points = rospy.Publisher('/bad/points', PointCloud2, queue_size=10)
        cls.clouds = rospy.Publisher('/bad/cloud', PointCloud2, queue_size=10)
        cls.good_masks = tools.Collector('/good/mask', Image)
        cls.obstacles = tools.Collector('/m2c/obstacle_points', PointCloud2)
        cls.scans = tools.Collector('/c2s/scan', LaserScan)
        rospy.wait_for_service('/perception_manager/list', 60)
        tools.wait_for(lambda: '/c2s/scan' in [t for t, _ in rospy.get_published_topics()], 60, 'the nodelets')
        for pub in (cls.images, cls.masks, cls.points, cls.clouds):
            tools.wait_for(lambda: pub.get_num_connections() > 0, 30, 'the manager subscribing ' + pub.name)
        rospy.sleep(0.5)

    def errors(self, text, level=Log.ERROR):
        return self.rosout.matching(text, level)

    def expect_one_error(self, text, level=Log.ERROR):
        tools.wait_for(lambda: self.errors(text, level), 10, 'an error containing "%s"' % text)
        rospy.sleep(0.5)
        self.assertEqual(len(self.errors(text, level)), 1, 'not throttled: %s' % [m.msg for m in self.errors(text)])
        return self.errors(text, level)[0].msg

    def send(self, pub, make, n=BAD_FRAMES, rate=10.0):
        for _ in range(n):
            pub.publish(make())
            rospy.sleep(1.0 / rate)

    def test_config_errors_fail_loudly_at_start(self):
        # Said as FATAL at load (before this test could listen) and then again every 10 s, so a
        # user who looks later still reads why there are no masks.
        for text in ["no_such_model.onnx' cannot be read: set the `model` param",
                     'cannot load ONNX model', 'must output 1xCxHxW scores',
                     'footpath_class 3 does not fit']:
            tools.wait_for(lambda: self.errors(text), 15, 'an error containing "%s"' % text)
            self.assertIn('Segmentation disabled', self.errors(text)[0].msg)
        # The other perception nodelets name the param and say that nothing will come out.
        for text, disabled in (("/zero_fill_range/mask_to_cloud/fill_range: must be > 0 m",
                                'nothing will be published'),
                               ("/zero_seam_depth/mask_to_cloud/seam_max_depth (0.000000)",
                                'nothing will be published'),
                               ('angle_increment must be > 0 (in /zero_increment/cloud_to_scan)',
                                'no scan will be published')):
            tools.wait_for(lambda: self.errors(text), 15, 'an error containing "%s"' % text)
            self.assertIn(disabled, self.errors(text)[0].msg)

    def test_unsupported_image_encoding(self):
        self.send(self.images, lambda: image('mono16', channels=2))
        msg = self.expect_one_error("unsupported image encoding 'mono16'")
        self.assertIn('rgb8', msg)  # says what to publish instead
        self.assertEqual(self.good_masks.count(), 0)
        # The nodelet still works on the next good frame.
        self.images.publish(image('bgr8'))
        tools.wait_for(lambda: self.good_masks.count() == 1, 10, 'a mask from a good frame')

    def test_unorganized_cloud(self):
        def pair():
            stamp = rospy.Time.now()
            self.masks.publish(image('mono8', w=100, h=1, channels=1, stamp=stamp))
            return cloud(100, 1, stamp)
        self.send(self.points, pair)
        self.assertIn('depth_registered/points', self.expect_one_error('the cloud is unorganized'))
        self.assertEqual(self.obstacles.count(), 0)

    def test_cloud_without_xyz(self):
        def pair():
            stamp = rospy.Time.now()
            self.masks.publish(image('mono8', w=8, h=6, channels=1, stamp=stamp))
            return cloud(8, 6, stamp, fields=('intensity', 'ring', 'time'))
        self.send(self.points, pair)
        self.expect_one_error('the cloud has no float32 x, y and z fields')
        self.assertEqual(self.obstacles.count(), 0)

    def test_mask_and_cloud_of_unrelated_sizes(self):
        def pair():
            stamp = rospy.Time.now()
            self.masks.publish(image('mono8', w=10, h=10, channels=1, stamp=stamp))
            return cloud(7, 5, stamp)
        self.send(self.points, pair)
        self.expect_one_error('are not the same image at an integer scale')
        self.assertEqual(self.obstacles.count(), 0)

    def test_stamps_that_never_match(self):
        def pair():
            stamp = rospy.Time.now()
            self.masks.publish(image('mono8', w=8, h=6, channels=1, stamp=stamp))
            return cloud(8, 6, stamp + rospy.Duration(0.05))
        self.send(self.points, pair, n=35)  # 3.5 s, past unmatched_warning_time (2 s)
        msg = self.expect_one_error('but no pair matched in time')
        self.assertIn('approximate_sync:=true', msg)
        self.assertEqual(self.obstacles.count(), 0)

    def test_masks_without_clouds(self):
        # The usual remap mistake: the cloud topic is wrong, so only masks arrive.
        self.send(self.masks, lambda: image('mono8', w=8, h=6, channels=1), n=35)
        self.expect_one_error('masks arrive on /bad/mask but nothing on /bad/points')
        self.assertEqual(self.obstacles.count(), 0)

    def test_missing_tf(self):
        self.send(self.clouds, lambda: cloud(8, 6, rospy.Time.now(), frame='nowhere'))
        msg = self.expect_one_error("no transform from 'nowhere' to target_frame 'base_link'")
        self.assertIn('view_frames', msg)
        self.assertEqual(self.scans.count(), 0)
        # A cloud in a frame that tf knows still makes a scan.
        self.clouds.publish(cloud(8, 6, rospy.Time.now()))
        tools.wait_for(lambda: self.scans.count() == 1, 10, 'a scan from a good cloud')

    def test_zz_manager_keeps_running_with_every_nodelet(self):
        listed = rospy.ServiceProxy('/perception_manager/list', NodeletList)().nodelets
        for name in ['/missing_model/segmentation', '/corrupt_model/segmentation', '/flat_output/segmentation',
                     '/wrong_class/segmentation', '/good/segmentation', '/m2c/mask_to_cloud',
                     '/c2s/cloud_to_scan']:
            self.assertIn(name, listed)


if __name__ == '__main__':
    rostest.rosrun('footpath_nav', 'bad_input', BadInput)
