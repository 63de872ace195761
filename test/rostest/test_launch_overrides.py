#!/usr/bin/env python3
"""navigation.launch's costmap_params / planner_params override files win over the shipped yaml and
over the values the launch file sets by mode, leave every other key as shipped, and the costmap
runs with them (its grid has the overridden resolution). The costmap's sources follow mode and
environment (parsed as roslaunch would, for footpath_nav.launch too)."""
import os
import unittest

import roslaunch.config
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

    def test_sources_by_mode_and_environment(self):
        launch_dir = os.path.join(rospkg.RosPack().get_path('footpath_nav'), 'launch')
        # Outdoors (the default) fused marks every obstacle-cloud point; indoors only the scan's
        # nearest per bearing (floor seen through a pane is background too); ss_only is the
        # paper's camera-only system either way.
        expected = [([], 'velodyne footpath_scan footpath_points footpath_obstacles'),
                    (['environment:=indoor'], 'velodyne footpath_scan footpath_points'),
                    (['environment:=indoor', 'mark_obstacle_cloud:=true'],
                     'velodyne footpath_scan footpath_points footpath_obstacles'),
                    (['mark_obstacle_cloud:=false'], 'velodyne footpath_scan footpath_points'),
                    (['mode:=ss_only'], 'footpath_scan footpath_points'),
                    (['mode:=lidar_only'], 'velodyne')]
        for launch in ('navigation.launch', 'footpath_nav.launch'):
            for args, sources in expected:
                config = roslaunch.config.load_config_default([(os.path.join(launch_dir, launch), args)], None,
                                                              verbose=False)
                self.assertEqual(config.params['/costmap/obstacles/observation_sources'].value, sources,
                                 '%s %s' % (launch, ' '.join(args)))
        config = roslaunch.config.load_config_default([os.path.join(launch_dir, 'navigation.launch')], None,
                                                      verbose=False)
        self.assertEqual(config.params['/costmap/obstacles/footpath_obstacles/topic'].value,
                         '/footpath/obstacle_points')

    def test_the_costmap_runs_with_the_overrides(self):
        grid = rospy.wait_for_message('/costmap/costmap', OccupancyGrid, timeout=30)
        self.assertAlmostEqual(grid.info.resolution, 0.1, places=5)


if __name__ == '__main__':
    rostest.rosrun('footpath_nav', 'launch_overrides', LaunchOverrides)
