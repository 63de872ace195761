#!/usr/bin/env python3
"""rosbags/sim_indoor_glass.bag (worlds/indoor_glass.yaml: a frameless glass leaf standing across
the corridor from its right wall to y = 0.15, the left half open) through the perception and
navigation nodelets. In odom (the bag starts at world (13.8, 0.1)) the leaf is the line x = 4.2,
y from -1.45 to 0.05. fused: the camera's marks make it lethal, and the open half stays free for
the robot to pass. lidar_only: the LiDAR shoots through the glass and nothing is marked there."""
import sys
import unittest

import numpy as np
import rospy
import rostest
from nav_msgs.msg import OccupancyGrid
from sensor_msgs.msg import LaserScan

import perception_test_tools as tools  # noqa: E402

MODE = sys.argv[sys.argv.index('--mode') + 1]
LEAF_X = 18.0 - 13.8             # the leaf's plane, odom
LEAF_Y = (-1.35 - 0.1, 0.15 - 0.1)  # from the right wall to its free edge, odom
OPEN_Y = (0.45, 1.0)             # the open half, clear of the free edge by more than the robot's half width


class GlassDoor(unittest.TestCase):
    def test_leaf_marked_only_by_the_camera(self):
        rospy.init_node('glass_door_test')
        grids = tools.Collector('/costmap/costmap', OccupancyGrid)
        scans = tools.Collector('/footpath/scan', LaserScan)
        # 2.5 s of sim time played at quarter speed after a 4 s delay (so that the segmentation
        # keeps up with every camera frame: MaskToCloud pairs a cloud only with the mask of its own
        # image); clouds at t = 0, 1, 2 s. The costmap updates at 5 Hz, so its last update comes in
        # [2.3, 2.5) s, after the last cloud.
        tools.wait_for(lambda: grids.count() > 0 and grids.messages[-1].header.stamp.to_sec() >= 2.25, 90,
                       'a costmap from the end of the bag')
        grid = tools.Grid(grids.messages[-1])

        # The part of the leaf in the robot's way (it drives at y = 0 +- 0.3 m). Towards the right
        # wall the model calls the pane's foot floor for a few pixel rows (the floor continues
        # behind the glass), which puts the marks there 0.2-2.7 m behind the leaf from 2-4 m away
        # (same one-off measurement); they come right as the robot closes in. From y = -0.4 m
        # to the free edge the cloud of t = 1 s alone marks the leaf within 0.1 m (a one-off
        # render of the bag's poses, not a project tool).
        leaf_ys = np.arange(-0.4, LEAF_Y[1] + 1e-6, 0.1)
        marked = [grid.lethal_near(LEAF_X, y, 0.15) for y in leaf_ys]
        open_cells = [grid.lethal_near(LEAF_X, y, 0.05) for y in np.arange(OPEN_Y[0], OPEN_Y[1] + 1e-6, 0.1)]
        stamps = [round(m.header.stamp.to_sec(), 2) for m in scans.messages]
        print('footpath scans at %s' % stamps, flush=True)
        if MODE == 'fused':  # two of the three clouds (the first may precede the subscriptions)
            self.assertGreaterEqual(len(stamps), 2, 'footpath scans of the clouds at 0, 1, 2 s: got %s' % stamps)
        print('glass door, %s: leaf lethal at %s of y = %s; open half lethal at %s'
              % (MODE, marked, np.round(leaf_ys, 2).tolist(), open_cells), flush=True)
        if MODE == 'fused':
            self.assertGreaterEqual(np.mean(marked), 0.8, 'the glass leaf must be lethal: %s' % marked)
            self.assertFalse(any(open_cells), 'the open half of the door must stay passable: %s' % open_cells)
        else:
            self.assertFalse(any(marked), 'the LiDAR should not see frameless glass: %s' % marked)


if __name__ == '__main__':
    rostest.rosrun('footpath_nav', 'glass_door', GlassDoor)
