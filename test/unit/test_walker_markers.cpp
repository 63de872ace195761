// The costmap's ~moving_obstacles markers (ros/walker_markers.h): what rviz draws of each walker.
#include <gtest/gtest.h>

#include "footpath_nav/ros/walker_markers.h"

using footpath_nav::encodeWalkers;
using footpath_nav::planning::MovingDisc;
using visualization_msgs::Marker;

TEST(WalkerMarkers, EachWalkerIsAnArrowToWhereItWillBeInASecond) {
  MovingDisc pacer;
  pacer.x = 22.0, pacer.y = 0.9, pacer.vy = -0.8, pacer.radius = 0.22, pacer.wait = 3.5, pacer.turn_wait = 4.0;
  pacer.turns = {{22.0, -0.9}, {22.0, 0.9}};
  MovingDisc walker;
  walker.x = -1.5, walker.y = 2.0, walker.vx = 1.2, walker.radius = 0.3;
  const auto msg = encodeWalkers({{7, pacer}, {8, walker}}, "odom", ros::Time(41.25));
  ASSERT_FALSE(msg->markers.empty());
  EXPECT_EQ(msg->markers[0].action, Marker::DELETEALL);  // the last array's markers go first
  int arrows = 0, texts = 0, turn_lists = 0;
  for (const auto& m : msg->markers) {
    if (m.action != Marker::ADD) continue;
    EXPECT_EQ(m.header.frame_id, "odom");
    EXPECT_EQ(m.header.stamp, ros::Time(41.25));
    if (m.type == Marker::ARROW) {
      ++arrows;
      ASSERT_EQ(m.points.size(), 2u);
      const MovingDisc& d = m.id == 7 ? pacer : walker;
      EXPECT_DOUBLE_EQ(m.points[0].x, d.x);
      EXPECT_DOUBLE_EQ(m.points[1].x - m.points[0].x, d.vx);
      EXPECT_DOUBLE_EQ(m.points[1].y - m.points[0].y, d.vy);
      EXPECT_DOUBLE_EQ(m.scale.x, 2.0 * d.radius);
    } else if (m.type == Marker::TEXT_VIEW_FACING) {
      ++texts;
      EXPECT_EQ(m.id, 7);  // only the pacer waits
      EXPECT_TRUE(m.text == "waits 3.50 s" || m.text == "stands 4.00 s at turns") << m.text;
    } else if (m.type == Marker::SPHERE_LIST) {
      ++turn_lists;
      EXPECT_EQ(m.id, 7);
      EXPECT_EQ(m.points.size(), 2u);
    }
  }
  EXPECT_EQ(arrows, 2);
  EXPECT_EQ(texts, 2);
  EXPECT_EQ(turn_lists, 1);
}
