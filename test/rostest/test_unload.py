#!/usr/bin/env python3
"""Unloading the Costmap and Planner nodelets mid-run leaves their manager alive and able to load
them again."""
import unittest

import actionlib
import rospy
import rostest
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import OccupancyGrid
from nodelet.srv import NodeletList, NodeletLoad, NodeletUnload

MANAGER = '/navigation_manager'


class UnloadTest(unittest.TestCase):
    def test_unload_while_running_and_load_again(self):
        rospy.init_node('unload_test')
        client = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(60)), 'no move_base action server')
        rospy.wait_for_message('/costmap/costmap', OccupancyGrid, timeout=30)
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = 'odom'
        goal.target_pose.pose.position.x, goal.target_pose.pose.orientation.w = 3.0, 1.0
        client.send_goal(goal)
        rospy.sleep(1.0)  # the robot drives: timers, filters and the action server are all busy

        unload = rospy.ServiceProxy(MANAGER + '/unload_nodelet', NodeletUnload)
        for name in ('/planner', '/costmap'):
            self.assertTrue(unload(name=name).success, 'unload ' + name)
        rospy.sleep(2.0)
        listing = rospy.ServiceProxy(MANAGER + '/list', NodeletList)
        rospy.wait_for_service(MANAGER + '/list', timeout=5)  # raises if the manager died
        self.assertEqual(list(listing().nodelets), [])

        load = rospy.ServiceProxy(MANAGER + '/load_nodelet', NodeletLoad)
        self.assertTrue(load(name='/costmap', type='footpath_nav/Costmap', remap_source_args=[],
                             remap_target_args=[], my_argv=[], bond_id='').success)
        msg = rospy.wait_for_message('/costmap/costmap', OccupancyGrid, timeout=30)
        self.assertEqual(msg.header.frame_id, 'odom')


if __name__ == '__main__':
    rostest.rosrun('footpath_nav', 'unload', UnloadTest)
