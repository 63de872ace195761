#!/usr/bin/env python3
"""The shipped models (models/footpath_outdoor.onnx, footpath_indoor.onnx) in the C++ Segmentation
nodelet on a simulator bag: both give masks of the camera image's size and header, and the mask
of the model for the bag's environment agrees with the simulator's ground-truth mask on >= 97% of
pixels (both environments, below), frame by frame matched by stamp."""
import sys
import time
import unittest

import numpy as np
import rospy
import rostest
from sensor_msgs.msg import Image

import perception_test_tools as tools  # noqa: E402

ENV = sys.argv[sys.argv.index('--environment') + 1]
# The outdoor model must agree on >= 97 % of the outdoor bag; the indoor model, fine-tuned with
# glass doors, is held to the same on the indoor bag, which drives at the half-closed glass door
# (98.7 % measured, models/README.md).
MIN_AGREEMENT = {'outdoor': 0.97, 'indoor': 0.97}[ENV]


def mono8(msg):
    return np.frombuffer(msg.data, np.uint8).reshape(msg.height, msg.step)[:, :msg.width]


class ShippedModels(unittest.TestCase):
    def test_masks(self):
        rospy.init_node('shipped_models_test')
        images = tools.Collector('/camera/color/image_raw', Image)
        truth = tools.Collector('/footpath_sim/ground_truth_mask', Image)
        masks = {e: tools.Collector('/%s/mask' % e, Image) for e in ('outdoor', 'indoor')}
        # 25 frames in the bag; the nodelets queue them all (queue_size 30), so nearly all arrive.
        tools.wait_for(lambda: min(m.count() for m in masks.values()) >= 20, 180, '20 masks from each model')
        time.sleep(2.0)  # wall time: the bag's /clock has stopped by now
        by_stamp = {m.header.stamp: m for m in truth.messages}
        sizes = {m.header.stamp: (m.height, m.width, m.header.frame_id) for m in images.messages}
        for env, col in masks.items():
            for m in col.messages:
                self.assertEqual(m.encoding, 'mono8')
                self.assertIn(m.header.stamp, sizes, '%s mask with a stamp no image had' % env)
                self.assertEqual((m.height, m.width, m.header.frame_id), sizes[m.header.stamp], env)
                self.assertTrue(set(np.unique(mono8(m))) <= {0, 255}, env)
        agree = []
        for m in masks[ENV].messages:
            gt = by_stamp.get(m.header.stamp)
            if gt is not None:
                agree.append(float(np.mean(mono8(m) == mono8(gt))))
        self.assertGreaterEqual(len(agree), 20, 'masks matched to the ground truth by stamp')
        print('shipped %s model on the bag: pixel agreement with the ground truth: mean %.4f, min %.4f over %d '
              'frames (needs %.2f)' % (ENV, np.mean(agree), np.min(agree), len(agree), MIN_AGREEMENT), flush=True)
        self.assertGreaterEqual(np.mean(agree), MIN_AGREEMENT, 'per-frame agreement %s' % np.round(agree, 4))


if __name__ == '__main__':
    rostest.rosrun('footpath_nav', 'shipped_models', ShippedModels)
