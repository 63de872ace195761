#!/usr/bin/env python3
"""The Planner's move_base interface against a kinematic Jackal and the Costmap (lidar_only, one
pole ahead): goals are reached around the pole, cancelled, preempted; bad goals are rejected
with a reason; stale sensor data stops the robot until it comes back; a robot stuck long enough
for a recovery drives on once free (the recovery's costmap reset once froze the manager); a blind
walker crossing just ahead is let pass (the Costmap tracks it, the Planner yields or evades)."""
import math
import unittest

import actionlib
import rospy
import rostest
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped, Twist
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from std_msgs.msg import Bool, Float64MultiArray

import perception_test_tools as tools  # noqa: E402

POLE = (1.5, 0.05, 0.08)  # x, y, radius in odom, on the way to every goal along +x


class PlannerTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('planner_test')
        cls.rosout = tools.RosoutWatcher()
        cls.client = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        assert cls.client.wait_for_server(rospy.Duration(60)), 'no move_base action server'
        cls.tf = tf2_ros.Buffer()
        cls.listener = tf2_ros.TransformListener(cls.tf)
        cls.cmds = tools.Collector('/cmd_vel', Twist)
        cls.sensors = rospy.Publisher('/fake_jackal/sensors', Bool, queue_size=1, latch=True)
        cls.stuck = rospy.Publisher('/fake_jackal/stuck', Bool, queue_size=1, latch=True)
        cls.simple_goal = rospy.Publisher('/move_base_simple/goal', PoseStamped, queue_size=1)
        cls.walker = rospy.Publisher('/fake_jackal/walker', Float64MultiArray, queue_size=1, latch=True)
        cls.closest_to_pole = 1e9
        rospy.Timer(rospy.Duration(0.05), cls._watch_pole)
        rospy.sleep(2.0)  # let the costmap see the pole

    @classmethod
    def _watch_pole(cls, _):
        x, y, _ = cls.pose()
        cls.closest_to_pole = min(cls.closest_to_pole, math.hypot(x - POLE[0], y - POLE[1]))

    @classmethod
    def pose(cls):
        try:
            t = cls.tf.lookup_transform('odom', 'base_link', rospy.Time(0)).transform
        except tf2_ros.TransformException:
            return 0.0, 0.0, 0.0
        return t.translation.x, t.translation.y, 2 * math.atan2(t.rotation.z, t.rotation.w)

    @staticmethod
    def goal(x, y, frame='odom'):
        g = MoveBaseGoal()
        g.target_pose.header.frame_id = frame
        g.target_pose.header.stamp = rospy.Time.now()
        g.target_pose.pose.position.x, g.target_pose.pose.position.y = x, y
        g.target_pose.pose.orientation.w = 1.0
        return g

    def drive_to(self, x, y, timeout=40):
        self.client.send_goal(self.goal(x, y))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(timeout)), 'goal (%.1f, %.1f) timed out' % (x, y))
        return self.client.get_state(), self.client.get_goal_status_text()

    def test_1_reaches_a_goal_around_the_pole(self):
        self.closest_to_pole = 1e9
        state, text = self.drive_to(3.0, 0.0)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        x, y, _ = self.pose()
        self.assertLess(math.hypot(x - 3.0, y), 0.3)
        # Jackal half width 0.215 + padding 0.02 + the pole's radius: it never touched the pole.
        self.assertGreater(self.closest_to_pole, 0.215 + 0.02 + POLE[2])
        # The zero velocity is published with the result; on a loaded machine it may arrive just after.
        tools.wait_for(lambda: self.cmds.messages[-1].linear.x == 0.0, 2.0, 'a zero cmd_vel at the goal')

    def test_2_cancel_stops_the_robot(self):
        self.client.send_goal(self.goal(self.pose()[0] - 3.0, 0.0))
        rospy.sleep(2.0)
        self.client.cancel_goal()
        self.client.wait_for_result(rospy.Duration(5))
        self.assertEqual(self.client.get_state(), GoalStatus.PREEMPTED)
        rospy.sleep(0.3)
        self.assertEqual((self.cmds.messages[-1].linear.x, self.cmds.messages[-1].angular.z), (0.0, 0.0))

    def test_3_a_new_goal_preempts_the_old(self):
        first = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        first.wait_for_server(rospy.Duration(5))
        first.send_goal(self.goal(-2.0, 0.5))
        rospy.sleep(1.0)
        state, text = self.drive_to(0.0, 0.0)
        self.assertEqual(first.get_state(), GoalStatus.PREEMPTED)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)

    def test_4_goal_in_an_unknown_frame_is_rejected(self):
        self.client.send_goal(self.goal(1.0, 0.0, frame='nowhere'))
        self.client.wait_for_result(rospy.Duration(5))
        self.assertEqual(self.client.get_state(), GoalStatus.ABORTED)
        self.assertIn("goal frame 'nowhere' cannot be transformed", self.client.get_goal_status_text())

    def test_5_goal_in_another_frame_is_transformed(self):
        # 0.5 m ahead of the robot, given in base_link.
        x0, y0, yaw0 = self.pose()
        g = self.goal(0.6, 0.0, frame='base_link')
        self.client.send_goal(g)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(20)))
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, self.client.get_goal_status_text())
        x, y, _ = self.pose()
        self.assertLess(math.hypot(x - (x0 + 0.6 * math.cos(yaw0)), y - (y0 + 0.6 * math.sin(yaw0))), 0.3)

    def test_6_goal_inside_an_obstacle_is_rejected(self):
        self.client.send_goal(self.goal(POLE[0], POLE[1]))
        self.client.wait_for_result(rospy.Duration(5))
        self.assertEqual(self.client.get_state(), GoalStatus.ABORTED)
        self.assertIn('inside an obstacle', self.client.get_goal_status_text())

    def test_7_stale_sensor_data_stops_the_robot(self):
        self.client.send_goal(self.goal(self.pose()[0] - 3.0, 0.0))
        rospy.sleep(1.5)
        self.sensors.publish(Bool(False))
        tools.wait_for(lambda: self.rosout.matching('stale sources: velodyne', 4), 10, 'the stale-data stop')
        rospy.sleep(0.5)
        x0, _, _ = self.pose()
        rospy.sleep(1.0)
        self.assertLess(abs(self.pose()[0] - x0), 0.02, 'the robot must stand still')
        self.assertEqual(self.cmds.messages[-1].linear.x, 0.0)
        self.sensors.publish(Bool(True))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(30)))
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, self.client.get_goal_status_text())

    def test_8_move_base_simple_goal(self):
        x0, y0, _ = self.pose()
        g = PoseStamped()
        g.header.frame_id, g.header.stamp = 'odom', rospy.Time.now()
        g.pose.position.x, g.pose.position.y, g.pose.orientation.w = x0 + 1.0, y0, 1.0
        self.simple_goal.publish(g)
        tools.wait_for(lambda: math.hypot(self.pose()[0] - x0 - 1.0, self.pose()[1] - y0) < 0.3, 30,
                       'the robot at the move_base_simple goal')

    def test_9_recovery_resets_the_costmap_and_the_robot_drives_on(self):
        x0, y0, _ = self.pose()
        self.stuck.publish(Bool(True))
        self.client.send_goal(self.goal(x0 - 2.0, y0))
        # No progress for oscillation_timeout (10 s): the first recovery resets the costmap
        # through its service, called from the control loop.
        tools.wait_for(lambda: self.rosout.matching('conservative reset', 4), 25, 'the conservative reset')
        tools.wait_for(lambda: self.rosout.matching('cleared on request', 2), 10, "the costmap's reset")
        self.stuck.publish(Bool(False))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(40)),
                        'the planner must drive on after its recovery (it froze once: the costmap reset '
                        'service was called under the planner lock)')
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, self.client.get_goal_status_text())

    def test_r_reconfigured_speed_limit_holds(self):
        """max_vel_x lowered in rqt_reconfigure caps the next goal's commands; a limit the rollout
        refuses (min_vel_x above max_vel_x) leaves the planner as it was."""
        from dynamic_reconfigure.client import Client
        client = Client('planner/TrajectoryPlannerROS', timeout=30)
        described = {p['name']: p['default'] for p in client.get_parameter_descriptions()}
        recorded = rospy.get_param('planner/TrajectoryPlannerROS/defaults')
        for name, value in described.items():       # one default: the .cfg's is the nodelet's
            self.assertAlmostEqual(recorded[name], value, msg=name)
        client.update_configuration({'max_vel_x': 0.2})
        try:
            start = len(self.cmds.messages)
            x, y, _ = self.pose()
            state, text = self.drive_to(x + 1.5, y, timeout=60)
            self.assertEqual(state, GoalStatus.SUCCEEDED, text)
            speeds = [m.linear.x for m in self.cmds.messages[start:]]
            self.assertGreater(max(speeds), 0.1)
            self.assertLessEqual(max(speeds), 0.2 + 1e-6)
            kept = client.update_configuration({'min_vel_x': 0.3})
            self.assertAlmostEqual(kept['min_vel_x'], 0.0)
            self.assertAlmostEqual(kept['max_vel_x'], 0.2)
            tools.wait_for(lambda: self.rosout.matching('reconfigure refused: trajectory rollout: min_vel_x'), 5,
                           'the refusal in the log')
        finally:
            client.update_configuration({'max_vel_x': 0.5, 'min_vel_x': 0.0})

    def test_w_a_walker_crossing_ahead_is_let_pass(self):  # runs last (after test_9_)
        x0, y0, yaw = self.pose()
        c, s = math.cos(yaw), math.sin(yaw)
        # Goal 4 m ahead; a walker from 3 m to the robot's right crosses 1.6 m ahead at 1 m/s,
        # reaching the robot's line after 3 s, where the robot would be at full speed.
        t0 = rospy.Time.now().to_sec()
        wx, wy = x0 + 1.6 * c + 3.0 * s, y0 + 1.6 * s - 3.0 * c
        wvx, wvy = -1.0 * s, 1.0 * c
        self.walker.publish(Float64MultiArray(data=[t0, wx, wy, wvx, wvy]))
        g = self.goal(x0 + 4.0 * c, y0 + 4.0 * s)
        self.client.send_goal(g)
        closest = 1e9
        end = rospy.Time.now() + rospy.Duration(40)
        while rospy.Time.now() < end and self.client.get_state() in (GoalStatus.PENDING, GoalStatus.ACTIVE):
            x, y, _ = self.pose()
            dt = rospy.Time.now().to_sec() - t0
            closest = min(closest, math.hypot(x - (wx + wvx * dt), y - (wy + wvy * dt)))
            rospy.sleep(0.05)
        self.walker.publish(Float64MultiArray(data=[]))
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED,
                         '%s; robot at %s, closest %.2f m' % (self.client.get_goal_status_text(), self.pose(), closest))
        # The walker's radius + the Jackal's half width: it never touched the walker (at full speed
        # it would have: both reach the crossing 2.5-3.5 s after the start).
        self.assertGreater(closest, 0.25 + 0.215, 'the robot came within %.2f m of the walker' % closest)


if __name__ == '__main__':
    rostest.rosrun('footpath_nav', 'planner', PlannerTest)
