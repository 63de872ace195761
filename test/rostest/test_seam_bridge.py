#!/usr/bin/env python3
"""rosbags/sim_outdoor_materials_seam.bag (worlds/outdoor_materials.yaml with trial seed 1's
appearance: gravel from x = 10 to 15, asphalt on; the robot drives at y = 0 from x = 12.6 to 14.1)
through the perception and navigation nodelets. The outdoor model calls the seam between gravel
and asphalt background in a band a few pixel rows high, broken where it calls parts of it
footpath, and the camera drops depth at random pixels in it; the seam bridge must take it all
for footpath, or a line of lethal cells lies across the path and the robot stands before it."""
import unittest

import numpy as np
import rospy
import rostest
from nav_msgs.msg import OccupancyGrid, Odometry
from sensor_msgs.msg import LaserScan

import perception_test_tools as tools  # noqa: E402

START_X = 12.6            # world x of odom's origin (the bag's start, y 0, yaw 0)
SEAM_X = 15.0 - START_X   # the seam, odom
HALF_WIDTH = 0.6          # m either side of the robot's line: inside the path (its edges at +-1.0)


class SeamBridge(unittest.TestCase):
    def test_no_lethal_cell_across_the_path_before_the_seam(self):
        rospy.init_node('seam_bridge_test')
        grids = tools.Collector('/costmap/costmap', OccupancyGrid)
        odom = tools.Collector('/odom', Odometry)
        # When (sim time) the footpath scan of the cloud at t = 1 s, 1.9 m before the seam, came:
        # from 2.4 m (the cloud at t = 0) the model calls the asphalt beyond the seam background
        # too, so the path seems to end there (no seam to bridge, a lethal line); from 1.9 m on
        # it sees the asphalt, and the costmap must show no line from its next update on.
        seen = {}
        rospy.Subscriber('/footpath/scan', LaserScan,
                         lambda m: seen.setdefault('t', rospy.get_time()) if m.header.stamp.to_sec() > 0.95 else None)
        # 3 s of sim time at quarter speed after a 4 s delay; clouds at t = 0, 1, 2, 3 s.
        tools.wait_for(lambda: grids.count() > 0 and grids.messages[-1].header.stamp.to_sec() >= 2.9, 120,
                       'a costmap from the end of the bag')
        rows = []
        for g in list(grids.messages):
            if 't' not in seen or g.header.stamp.to_sec() < seen['t'] + 0.25:  # a 5 Hz update after it
                continue
            xs = [m.pose.pose.position.x for m in list(odom.messages) if m.header.stamp <= g.header.stamp]
            x = xs[-1] if xs else 0.0
            grid = tools.Grid(g)
            lethal = [(round(cx, 2), round(cy, 2)) for cx in np.arange(x + 0.6, SEAM_X + 0.1, 0.05)
                      for cy in np.arange(-HALF_WIDTH, HALF_WIDTH + 1e-6, 0.05) if grid.lethal_near(cx, cy, 0.0)]
            rows.append((g.header.stamp.to_sec(), x, lethal))
            print('t %.2f robot %.2f m before the seam: %d lethal cells on the path ahead %s'
                  % (g.header.stamp.to_sec(), SEAM_X - x, len(lethal), lethal[:6]), flush=True)
        self.assertGreaterEqual(len(rows), 6, 'costmaps while the robot drives up to the seam')
        self.assertLess(SEAM_X - rows[-1][1], 1.0, 'the bag ends 0.9 m before the seam')
        for t, x, lethal in rows:
            self.assertFalse(lethal, 't %.2f, %.2f m before the seam: lethal cells on the path up to it: %s'
                             % (t, SEAM_X - x, lethal))


if __name__ == '__main__':
    rostest.rosrun('footpath_nav', 'seam_bridge', SeamBridge)
