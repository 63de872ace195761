#!/usr/bin/env python3
"""rosbags/sim_outdoor_grass.bag (the simulator: the Jackal driving along a 1.6 m concrete path
bordered by lawn, worlds/outdoor_grass.yaml) through the perception and navigation nodelets:
cells along both lawn edges ahead are lethal, so is the pedestrian crossing the path, and the path
short of it is not."""
import unittest

import numpy as np
import rospy
import rostest
from nav_msgs.msg import OccupancyGrid
from sensor_msgs.msg import LaserScan, PointCloud2

import perception_test_tools as tools  # noqa: E402

HALF_WIDTH = 0.8  # worlds/outdoor_grass.yaml: the path is 1.6 m wide along y = 0 up to x = 12


class SimBagCostmap(unittest.TestCase):
    def test_lawn_edges_lethal_path_free(self):
        rospy.init_node('sim_bag_costmap_test')
        grids = tools.Collector('/costmap/costmap', OccupancyGrid)
        scans = tools.Collector('/footpath/scan', LaserScan)
        obstacles = tools.Collector('/footpath/obstacle_points', PointCloud2)
        # The bag is sim time 4.0-6.5 s played at quarter speed after a 4 s delay (so that the
        # segmentation keeps up with every camera frame: MaskToCloud pairs a cloud only with the
        # mask of its own image); its clouds come at 4, 5 and 6 s. The costmap updates at 5 Hz
        # (published at each update here), so its last update falls in [6.3, 6.5) s, after the last
        # cloud. (A costmap from before the 6 s cloud would lack marks whenever the 4 s one came too
        # early.)
        tools.wait_for(lambda: grids.count() > 0 and grids.messages[-1].header.stamp.to_sec() >= 6.25, 90,
                       'a costmap from the end of the bag')
        g = grids.messages[-1]
        print('costmap at %.2f; obstacle clouds at %s (points %s); footpath scans at %s' % (
            g.header.stamp.to_sec(), [round(m.header.stamp.to_sec(), 2) for m in obstacles.messages],
            [m.width * m.height for m in obstacles.messages],
            [round(m.header.stamp.to_sec(), 2) for m in scans.messages]),
            flush=True)
        self.assertEqual(g.header.frame_id, 'odom')
        grid = tools.Grid(g)

        # Three registered clouds, at t = 4, 5 and 6 s; the first may come before the nodelets
        # have subscribed (seen on a loaded machine). With all three the edges are marked from
        # x = 3.3 m to 7.2 m in odom; check 4.0 m to 6.0 m, which the last two cover.
        xs = np.arange(4.0, 6.01, 0.2)
        for side in (1, -1):
            found = [grid.lethal_near(x, side * HALF_WIDTH, 0.1) for x in xs]
            self.assertGreater(np.mean(found), 0.8, 'edge at y = %+.1f: %s' % (side * HALF_WIDTH, found))
        # The pedestrian crossing at world x = 8 m (odom x = 6.0: the bag starts at x = 2) is on the
        # path by the end (y = -5 + 1.1 (t - 2) = -0.3..-0.05 m at 6.25-6.5 s): lethal, its body
        # marked by the Velodyne and the camera's obstacle cloud.
        self.assertTrue(grid.lethal_near(5.9, -0.15, 0.35), 'the crossing pedestrian at x = 6.0')
        # Short of it, the path's middle third is never lethal (inflated near the edges, no marks).
        for x in xs[xs < 5.5]:
            i, j = grid.index(x, 0.0)
            self.assertFalse((grid.cells[j - 5:j + 6, i] == 100).any(), 'a mark on the path at x = %.2f' % x)


if __name__ == '__main__':
    rostest.rosrun('footpath_nav', 'sim_bag_costmap', SimBagCostmap)
