#!/usr/bin/env python3
"""Replays the procedural bag through the three nodelets in one manager and checks what a user
would: the scan marks the lawn edges of the footpath and the box where the scene geometry puts
them, masks and scans keep the camera's stamps, and nothing inside the manager is copied."""
import math
import sys
import unittest

import numpy as np
import rospy
import rostest
from sensor_msgs.msg import Image, LaserScan, PointCloud2
from diagnostic_msgs.msg import DiagnosticStatus
from std_msgs.msg import String

# Installed into the package's lib folder for rostest; the helpers stay in the source tree.
import perception_test_tools as tools  # noqa: E402
from footpath_nav import footpath_scene as scene  # noqa: E402

CELL = 0.05  # a costmap cell: the tolerance the scan must meet
NETWORK_OUTPUT_ROWS = 128  # the stand-in model's output: 1x2x128x160 for a 320x256 input
STANDALONE = '--standalone' in sys.argv  # each stage its own node: no manager, no zero-copy probe
PROBED = ['/footpath/mask', '/footpath/overlay', '/footpath/obstacle_points', '/footpath/footpath_points',
          '/footpath/scan']


def expected_scan(scan, min_height, max_height):
    """The scan the scene predicts: the true non-footpath points (lawn, box) of the exact cloud,
    flattened by brute force in base_link."""
    truth = scene.render(0)
    pts = scene.optical_to_base(truth['xyz'][truth['valid'] & (truth['label'] != scene.LABEL_FOOTPATH)])
    keep = (pts[:, 2] >= min_height) & (pts[:, 2] <= max_height)
    pts = pts[keep]
    r = np.hypot(pts[:, 0], pts[:, 1])
    a = np.arctan2(pts[:, 1], pts[:, 0])
    keep = (r >= scan.range_min) & (r <= scan.range_max) & (a >= scan.angle_min - 1e-6) & \
        (a <= scan.angle_max + scan.angle_increment / 2)
    r, a = r[keep], a[keep]
    idx = np.clip(np.rint((a - scan.angle_min) / scan.angle_increment).astype(int), 0, len(scan.ranges) - 1)
    ranges = np.full(len(scan.ranges), np.inf)
    np.minimum.at(ranges, idx, r)
    return ranges, pts


class PerceptionChain(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('perception_test')
        # The probe must subscribe before anything else (see zero_copy_probe.cpp): wait for it.
        cls.report = {}
        if STANDALONE:
            tools.wait_for(lambda: '/footpath/scan' in [t for t, _ in rospy.get_published_topics()], 60,
                           'the perception nodes')
        else:
            rospy.Subscriber('/zero_copy_probe/report', String, cls._on_report)
            tools.wait_for(lambda: len(cls.report) >= len(PROBED), 60, 'the zero-copy probe')
        cls.images = tools.Collector('/camera/color/image_raw', Image)
        cls.masks = tools.Collector('/footpath/mask', Image)
        cls.obstacles = tools.Collector('/footpath/obstacle_points', PointCloud2)
        cls.footpath = tools.Collector('/footpath/footpath_points', PointCloud2)
        cls.scans = tools.Collector('/footpath/scan', LaserScan)
        cls.pairing = tools.Collector('/footpath/mask_to_cloud/status', DiagnosticStatus)
        cls.replay = tools.BagReplay(rospy.get_param('~bag', tools.BAG))
        cls.replay.wait_connected(['/camera/color/image_raw', '/camera/depth_registered/points'])
        rospy.sleep(1.0)  # let the lazy subscriptions settle
        cls.frames = len(cls.replay.frames())

        def wait_frame(i):  # one frame at a time: every frame must come out
            tools.wait_for(lambda: cls.scans.count() >= i + 1, 20, 'scan %d' % i)
        cls.replay.play(on_frame=wait_frame)
        cls.played = cls.pairing.count()
        rospy.sleep(1.0)

    @classmethod
    def _on_report(cls, msg):
        for line in msg.data.splitlines():
            topic, zero, ser = line.split()
            cls.report[topic] = (int(zero.split('=')[1]), int(ser.split('=')[1]))

    def test_every_frame_gives_a_mask_clouds_and_a_scan(self):
        self.assertEqual(self.scans.count(), self.frames)
        self.assertEqual(self.masks.count(), self.frames)
        self.assertEqual(self.obstacles.count(), self.frames)
        self.assertEqual(self.footpath.count(), self.frames)

    def test_status_says_every_cloud_paired_and_none_waits(self):
        # One frame at a time, each cloud meets its mask: the pairer counts them and holds nothing.
        tools.wait_for(lambda: self.pairing.count() > self.played, 5, 'a MaskToCloud status after the replay')
        values = {kv.key: kv.value for kv in self.pairing.messages[-1].values}
        self.assertEqual(self.pairing.messages[-1].level, DiagnosticStatus.OK)
        self.assertEqual(int(values['pairs']), self.frames)
        self.assertEqual((int(values['masks_waiting']), int(values['clouds_waiting'])), (0, 0))
        self.assertEqual(float(values['clouds_waiting_mb']), 0.0)

    def test_outputs_keep_the_camera_stamps_and_frames(self):
        stamps = [m.header.stamp for m in self.replay.frames()]
        self.assertEqual([m.header.stamp for m in self.masks.messages], stamps)
        self.assertEqual([m.header.stamp for m in self.scans.messages], stamps)
        self.assertEqual([m.header.stamp for m in self.obstacles.messages], stamps)
        for m in self.masks.messages:
            self.assertEqual(m.header.frame_id, scene.OPTICAL_FRAME)
            self.assertEqual((m.width, m.height, m.encoding), (scene.WIDTH, scene.HEIGHT, 'mono8'))
        for s in self.scans.messages:
            self.assertEqual(s.header.frame_id, 'base_link')
        for c in self.obstacles.messages:
            self.assertEqual(c.header.frame_id, scene.OPTICAL_FRAME)

    def test_mask_labels_the_footpath(self):
        truth = scene.render(0)
        mask = np.frombuffer(self.masks.messages[0].data, np.uint8).reshape(scene.HEIGHT, scene.WIDTH)
        rows = slice(30, scene.HEIGHT)  # below the distant rows the model cannot resolve
        accuracy = np.mean((mask[rows] == 255) == (truth['label'][rows] == scene.LABEL_FOOTPATH))
        self.assertGreater(accuracy, 0.98)

    def test_obstacle_and_footpath_points_split_the_valid_cloud(self):
        truth = scene.render(0)
        valid = int(truth['valid'].sum())
        for obstacle, footpath in zip(self.obstacles.messages, self.footpath.messages):
            self.assertEqual(obstacle.width + footpath.width, valid)
            true_obstacles = int((truth['valid'] & (truth['label'] != scene.LABEL_FOOTPATH)).sum())
            self.assertLess(abs(obstacle.width - true_obstacles), 0.03 * valid)

    def test_scan_marks_the_lawn_edges_and_the_box(self):
        scan = self.scans.messages[0]
        ranges = np.array(scan.ranges)
        want, truth_points = expected_scan(scan, -0.2, 1.0)
        truth_xy = truth_points[:, :2]
        angles = scan.angle_min + scan.angle_increment * np.arange(len(ranges))

        # The reference itself agrees with closed-form geometry: beams clear of the box see the lawn
        # edge at y = +-0.75, nearest at the beam's outer side.
        inc = scan.angle_increment
        box_lo = math.atan2(scene.BOX_MIN[1], scene.BOX_MIN[0]) - inc
        box_hi = math.atan2(scene.BOX_MAX[1], scene.BOX_MIN[0]) + inc
        edge_beams = 0
        for i, a in enumerate(angles):
            if np.isfinite(want[i]) and not (box_lo <= a <= box_hi) and abs(a) > 0.1:
                outer = abs(a) + inc / 2
                edge = scene.PATH_HALF_WIDTH / math.sin(outer)
                u, v = scene.project_base_points(
                    np.array([edge * math.cos(outer), math.copysign(edge * math.sin(outer), a), 0.0]))
                in_view = 1 <= u <= scene.WIDTH - 2 and 1 <= v <= scene.HEIGHT - 2
                if edge < 7.5 and in_view:
                    # Within a cell plus the ground footprint of one pixel row there (the camera
                    # samples the ground ever more sparsely with distance).
                    row_footprint = edge ** 2 / (scene.CAMERA_LINK_XYZ[2] * scene.FY)
                    self.assertAlmostEqual(want[i], edge, delta=CELL + row_footprint,
                                           msg='reference beam %.3f' % a)
                    edge_beams += 1
        self.assertGreater(edge_beams, 60)

        # The nodelets' scan: every return marks a point within a cell of a true lawn or box point
        # (so the costmap cell it marks touches the real edge), and no beam that should see the
        # lawn or the box misses it or reaches past it. Both allow, beyond the cell, the ground
        # footprint of one network output pixel (the mask cannot be sharper than the network's
        # output grid; the camera samples the ground ever more sparsely with distance).
        def footprint(r):
            rows_per_output_pixel = scene.HEIGHT / float(NETWORK_OUTPUT_ROWS)
            return rows_per_output_pixel * r ** 2 / (scene.CAMERA_LINK_XYZ[2] * scene.FY)

        finite = np.isfinite(want)
        self.assertGreater(finite.sum(), 100)
        got = np.isfinite(ranges)
        ends = np.stack([ranges[got] * np.cos(angles[got]), ranges[got] * np.sin(angles[got])], axis=1)
        nearest = np.array([np.min(np.hypot(truth_xy[:, 0] - x, truth_xy[:, 1] - y)) for x, y in ends])
        stray = [(round(float(a), 3), round(float(r), 3), round(float(d), 3))
                 for a, r, d in zip(angles[got], ranges[got], nearest) if d > CELL + footprint(r)]
        self.assertEqual(stray, [], 'returns off every lawn or box point (angle, range, distance)')
        missed = [(round(float(a), 3), float(r), float(w)) for a, r, w in
                  zip(angles[finite], ranges[finite], want[finite]) if not r <= w + CELL + footprint(w)]
        self.assertEqual(missed, [], 'beams that miss the lawn or box (angle, got, want)')

        # The box: beams through its front face (x = 2.3, y in [-0.5, -0.1]) return that face.
        box_beams = [i for i, a in enumerate(angles)
                     if math.atan2(scene.BOX_MIN[1], scene.BOX_MIN[0]) + inc < a <
                     math.atan2(scene.BOX_MAX[1], scene.BOX_MIN[0]) - inc]
        self.assertGreater(len(box_beams), 10)
        for i in box_beams:
            box = scene.BOX_MIN[0] / math.cos(angles[i])
            self.assertAlmostEqual(ranges[i], box, delta=CELL + footprint(box))
        # Straight ahead, between the edges and left of the box, the footpath is free (its lawn edges
        # meet that beam beyond range_max).
        ahead = [i for i, a in enumerate(angles) if 0.0 <= a < 0.05]
        self.assertTrue(all(math.isinf(want[i]) for i in ahead))
        self.assertTrue(ahead and all(math.isinf(ranges[i]) for i in ahead))

    @unittest.skipIf(STANDALONE, 'nodes in separate processes always serialize')
    def test_nothing_inside_the_manager_is_copied(self):
        for topic in PROBED:
            zero, serialized = self.report[topic]
            self.assertEqual(serialized, 0, '%s was published by value (%d copies)' % (topic, serialized))
            self.assertGreater(zero, 0, '%s never reached the probe' % topic)
        # The negative control: a relay that publishes by value is caught.
        zero, serialized = self.report['/zero_copy_probe/relay_out']
        self.assertGreater(serialized, 0)
        self.assertEqual(zero, 0)


if __name__ == '__main__':
    rostest.rosrun('footpath_nav', 'perception_chain', PerceptionChain)
