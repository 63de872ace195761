#!/usr/bin/env python3
"""navigation.launch's costmap_params / planner_params override files win over the shipped yaml and
over the values the launch file sets by mode, leave every other key as shipped, and the costmap
runs with them (its grid has the overridden resolution)."""
import os
import unittest

import rospkg
import rospy
import rostest
import yaml
from nav_msgs.msg import OccupancyGrid


class LaunchOverrides(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('launch_overrides_test')

    def test_override_files_are_loaded_last(self):
        self.assertAlmostEqual(rospy.get_param('/costmap/resolution'), 0.1)
        self.assertEqual(rospy.get_param('/costmap/unseen_footpath_cost'), 40)  # the launch file sets 100
        self.assertAlmostEqual(rospy.get_param('/planner/TrajectoryPlannerROS/walker_uncertainty'), 0.5)  # shipped 1.0
        self.assertEqual(rospy.get_param('/planner/GlobalPlanner/unknown_cost'), 77)  # the launch file sets 150

    def test_other_keys_stay_as_shipped(self):
        config = os.path.join(rospkg.RosPack().get_path('footpath_nav'), 'config', 'planner.yaml')
        with open(config) as f:
            shipped = yaml.safe_load(f)['TrajectoryPlannerROS']
        for key in ('max_vel_x', 'acc_lim_x', 'sim_time'):
            self.assertAlmostEqual(rospy.get_param('/planner/TrajectoryPlannerROS/' + key), shipped[key], msg=key)

    def test_the_costmap_runs_with_the_overrides(self):
        grid = rospy.wait_for_message('/costmap/costmap', OccupancyGrid, timeout=30)
        self.assertAlmostEqual(grid.info.resolution, 0.1, places=5)


if __name__ == '__main__':
    rostest.rosrun('footpath_nav', 'launch_overrides', LaunchOverrides)
