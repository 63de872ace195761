#!/usr/bin/env python3
"""One trial of the paper's experiment in the simulator (outdoor_grass, no pedestrians): the goal
is sent relative to the start, as the paper's trials, and the simulator's ground truth judges it.
fused (ours) must reach the goal with no unsafe time (never off the footpath) and no collision;
lidar_only must accrue unsafe time (it cannot see where the footpath ends and cuts the bend)."""
import json
import sys
import unittest

import actionlib
import rospy
import rostest
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from std_msgs.msg import String

from footpath_nav.navigation_tools.goal import relative_goal  # the evaluation's own, tested in test_trial_tools

MODE = sys.argv[sys.argv.index('--mode') + 1]
LIMIT = 150.0  # s of sim time: the route is 28 m, 0.5 m/s at most


class ClosedLoop(unittest.TestCase):
    def test_trial(self):
        rospy.init_node('closed_loop_test')
        truth = []
        rospy.Subscriber('/footpath_sim/ground_truth', String, lambda m: truth.append(json.loads(m.data)))
        client = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(120)), 'no move_base action server')
        deadline = rospy.Time.now() + rospy.Duration(60)
        while not truth and rospy.Time.now() < deadline:
            rospy.sleep(0.5)
        self.assertTrue(truth, 'no ground truth from the simulator')
        rospy.sleep(3.0)  # the camera and the costmap see the start
        start = truth[-1]
        # The goal relative to the start (odom starts at the start pose), as the evaluation sends it.
        gx, gy = relative_goal(start)
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = 'odom'
        goal.target_pose.header.stamp = rospy.Time.now()
        goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = gx, gy
        goal.target_pose.pose.orientation.w = 1.0
        client.send_goal(goal)
        t0 = rospy.Time.now()
        while rospy.Time.now() - t0 < rospy.Duration(LIMIT):
            if truth[-1]['goal_reached'] or client.wait_for_result(rospy.Duration(1.0)):
                break
        rospy.sleep(1.0)
        end = truth[-1]
        summary = {k: end[k] for k in ('success', 'goal_reached', 'duration', 'unsafe_time', 'collisions', 'assists',
                                       'route_progress', 'x', 'y')}
        print('closed loop %s: %s; planner: %s' % (MODE, summary, client.get_goal_status_text()), flush=True)
        if MODE == 'fused':
            self.assertTrue(end['goal_reached'], summary)
            self.assertEqual(end['unsafe_time'], 0.0, summary)
            self.assertEqual(end['collisions'], 0, summary)
            self.assertEqual(end['assists'], 0, summary)
            self.assertTrue(end['success'], summary)
        else:
            self.assertGreater(end['unsafe_time'], 5.0, summary)


if __name__ == '__main__':
    rostest.rosrun('footpath_nav', 'closed_loop', ClosedLoop)
