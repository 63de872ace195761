#!/usr/bin/env python3
"""footpath_nav.launch puts perception and navigation in one nodelet manager, and the chain works
end to end: the replayed bag's lawn edges, seen only by the camera, become lethal costmap cells
where the scene's geometry puts them."""
import unittest

import numpy as np
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticStatus
from nav_msgs.msg import OccupancyGrid
from nodelet.srv import NodeletList

import perception_test_tools as tools  # noqa: E402
from footpath_nav import footpath_scene as scene  # noqa: E402

MANAGER = '/footpath_nav_manager'
NODELETS = {'/footpath/segmentation', '/footpath/mask_to_cloud', '/footpath/cloud_to_scan', '/costmap', '/planner',
            '/heap_trim'}


class FootpathNavLaunch(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('footpath_nav_launch_test')
        cls.grids = tools.Collector('/costmap/costmap', OccupancyGrid)
        cls.heap = tools.Collector('/heap_trim/status', DiagnosticStatus)

    def test_1_one_manager_holds_every_nodelet(self):
        rospy.wait_for_service(MANAGER + '/list', timeout=60)
        listing = rospy.ServiceProxy(MANAGER + '/list', NodeletList)
        tools.wait_for(lambda: NODELETS <= set(listing().nodelets), 60, 'all nodelets loaded')
        self.assertEqual(set(listing().nodelets), NODELETS)

    def test_2_camera_only_edges_are_lethal(self):
        bag = tools.BagReplay()
        bag.wait_connected(['/camera/color/image_raw', '/camera/depth_registered/points'])
        for _ in range(3):
            bag.play(rate=2.0)
        tools.wait_for(lambda: self.grids.count() > 0, 10, 'a costmap')
        grid = self.grids.messages[-1]
        self.assertEqual(grid.header.frame_id, 'odom')
        w, h, res = grid.info.width, grid.info.height, grid.info.resolution
        ox, oy = grid.info.origin.position.x, grid.info.origin.position.y
        cells = np.array(grid.data, dtype=np.int16).reshape(h, w)

        # Where the scene puts non-footpath surface in the scan's band, within obstacle_range.
        truth = scene.render(0)
        pts = scene.optical_to_base(truth['xyz'][truth['valid'] & (truth['label'] != scene.LABEL_FOOTPATH)])
        pts = pts[(pts[:, 2] >= -0.2) & (pts[:, 2] <= 1.0) & (np.hypot(pts[:, 0], pts[:, 1]) < 4.5)]
        # The scan keeps the nearest point per beam: those are the cells that must be lethal.
        ang = np.arctan2(pts[:, 1], pts[:, 0])
        beam = np.rint((ang + 0.8) / 0.00872664626).astype(int)
        nearest = {}
        for b, p in zip(beam, pts):
            r = np.hypot(p[0], p[1])
            if b not in nearest or r < nearest[b][0]:
                nearest[b] = (r, p)
        self.assertGreater(len(nearest), 50, 'the scene has edges in view')
        hits = 0
        for _, p in nearest.values():
            i, j = int((p[0] - ox) / res), int((p[1] - oy) / res)
            window = cells[max(j - 1, 0):j + 2, max(i - 1, 0):i + 2]
            hits += int((window == 100).any())
        self.assertGreater(hits / len(nearest), 0.9, '%d of %d edge cells lethal' % (hits, len(nearest)))
        # The footpath itself, straight ahead at 1.5 m, is not an obstacle.
        i, j = int((1.5 - ox) / res), int((0.0 - oy) / res)
        self.assertLess(cells[j, i], 99)

    def test_3_heap_trim_reports_the_managers_memory(self):
        tools.wait_for(lambda: self.heap.count() > 0, 15, 'a HeapTrim status (every 5 s)')
        values = {kv.key: float(kv.value) for kv in self.heap.messages[-1].values}
        # The manager holds the model, the clouds and the costmap: tens of MB resident, most of it heap.
        self.assertGreater(values['resident_mb'], 20.0)
        self.assertGreater(values['heap_in_use_mb'], 1.0)
        self.assertGreaterEqual(values['heap_in_use_mb'], values['heap_mmapped_mb'])
        self.assertGreaterEqual(values['heap_free_held_mb'], 0.0)


if __name__ == '__main__':
    rostest.rosrun('footpath_nav', 'footpath_nav_launch', FootpathNavLaunch)
