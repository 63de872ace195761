#!/usr/bin/env python3
"""Malformed footprints and params make the Costmap, Planner and HeapTrim say what is wrong, by param name,
and disable themselves; the manager and a good Costmap beside them keep running."""
import unittest

import rospy
import rostest
from nav_msgs.msg import OccupancyGrid
from nodelet.srv import NodeletList

import perception_test_tools as tools  # noqa: E402

EXPECTED = {
    '/two_points/costmap': ['/two_points/costmap/footprint', 'needs at least 3 [x, y] points'],
    '/not_numbers/costmap': ['/not_numbers/costmap/footprint', 'point 1 is not numeric'],
    '/negative_radius/costmap': ['/negative_radius/costmap/robot_radius'],
    '/bad_type/costmap': ["source 'scan'", "data_type must be LaserScan or PointCloud2, not 'Laserscan'"],
    '/min_range_past_range/costmap': ["source 'scan': raytrace_min_range must be >= 0 and < raytrace_range"],
    '/no_sources/costmap': ['observation_sources is empty'],
    '/negative_update_rate/costmap': ["source 'scan': expected_update_rate must be >= 0"],
    '/cleared_by_typo/costmap': ["source 'scan': cleared_by names 'lidr', which is no source under"],
    '/zero_width/costmap': ['/zero_width/costmap/width must be > 0'],
    '/negative_padding/planner': ['/negative_padding/planner/footprint_padding must be'],
    '/reverse_speed/planner': ['max_vel_x must be > 0'],
    '/lethal_cost/planner': ['GlobalPlanner/lethal_cost must be in 1..254'],
    '/heap_trim': ['period must be > 0 s, not -1'],
    '/big_mmap/heap_trim': ['mmap_threshold must be 0', 'not 67108864'],
}
DISABLED = dict(costmap='the costmap is disabled', planner='the planner is disabled',
                heap_trim='the heap is not trimmed')


class NavBadConfig(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('nav_bad_config_test')
        cls.rosout = tools.RosoutWatcher()

    def test_each_error_names_the_problem_and_disables_the_nodelet(self):
        # The reminders come every 10 s, so one of each arrives within ~12 s of listening.
        for ns, texts in EXPECTED.items():
            kind = ns.rsplit('/', 1)[-1]
            whole = 'bad configuration in %s' % ns
            tools.wait_for(lambda: self.rosout.matching(whole), 25, 'the config error of ' + ns)
            msg = self.rosout.matching(whole)[0].msg
            for text in texts:
                self.assertIn(text, msg)
            self.assertIn(DISABLED[kind], msg)

    def test_manager_and_good_costmap_keep_running(self):
        rospy.wait_for_service('/navigation_manager/list', timeout=30)
        nodelets = rospy.ServiceProxy('/navigation_manager/list', NodeletList)().nodelets
        self.assertIn('/good/costmap', nodelets)
        grid = rospy.wait_for_message('/good/costmap/costmap', OccupancyGrid, timeout=30)
        self.assertEqual(grid.header.frame_id, 'odom')
        self.assertFalse(self.rosout.matching('bad configuration in /good'))


if __name__ == '__main__':
    rostest.rosrun('footpath_nav', 'nav_bad_config', NavBadConfig)
