// The costmap -> planner walker markers (ros/walker_markers.h): what the costmap's tracker says of
// a walker (where, how fast, where it turned, how long it will stand) is what the planner reads.
#include <algorithm>

#include <gtest/gtest.h>

#include "footpath_nav/ros/walker_markers.h"

using footpath_nav::decodeWalkers;
using footpath_nav::encodeWalkers;
using footpath_nav::planning::MovingDisc;

namespace {
MovingDisc disc(double x, double y, double vx, double vy, double radius, double wait = 0.0) {
  MovingDisc d;
  d.x = x, d.y = y, d.vx = vx, d.vy = vy, d.radius = radius, d.wait = wait;
  return d;
}
}  // namespace

TEST(WalkerMarkers, WhatTheCostmapSaysIsWhatThePlannerReads) {
  MovingDisc pacer = disc(22.0, 0.9, 0.0, -0.8, 0.22, 3.5);
  pacer.turns = {{22.0, -0.9}, {22.0, 0.9}};
  pacer.turn_wait = 4.0;
  const MovingDisc walker = disc(-1.5, 2.0, 1.2, 0.1, 0.3);
  const ros::Time stamp(41.25);
  const auto msg = encodeWalkers({{7, pacer}, {8, walker}}, "odom", stamp);
  const auto in = decodeWalkers(*msg, "odom");
  ASSERT_EQ(in.walkers.size(), 2u);
  EXPECT_EQ(in.stamp, stamp);
  EXPECT_TRUE(in.foreign_frame.empty());
  const MovingDisc& a = in.walkers[0];
  EXPECT_NEAR(a.x, 22.0, 1e-9);
  EXPECT_NEAR(a.y, 0.9, 1e-9);
  EXPECT_NEAR(a.vy, -0.8, 1e-9);
  EXPECT_NEAR(a.radius, 0.22, 1e-9);
  EXPECT_NEAR(a.wait, 3.5, 0.005);  // said to 10 ms
  EXPECT_NEAR(a.turn_wait, 4.0, 0.005);
  ASSERT_EQ(a.turns.size(), 2u);
  EXPECT_NEAR(a.turns[0].y(), -0.9, 1e-9);
  // The other walker gets neither the pacer's turns nor its wait.
  const MovingDisc& b = in.walkers[1];
  EXPECT_NEAR(b.vx, 1.2, 1e-9);
  EXPECT_NEAR(b.radius, 0.3, 1e-9);
  EXPECT_EQ(b.wait, 0.0);
  EXPECT_EQ(b.turn_wait, 0.0);
  EXPECT_TRUE(b.turns.empty());
}

TEST(WalkerMarkers, AWaitComesToItsWalkerWhereverItIsInTheArray) {
  auto msg = encodeWalkers({{3, disc(1, 1, 0.5, 0, 0.25, 2.0)}, {4, disc(5, 5, 0, 0.5, 0.25)}}, "odom", ros::Time(1));
  std::reverse(msg->markers.begin(), msg->markers.end());  // wait before its arrow, DELETEALL last
  const auto in = decodeWalkers(*msg, "odom");
  ASSERT_EQ(in.walkers.size(), 2u);
  for (const auto& w : in.walkers) EXPECT_NEAR(w.wait, w.x == 1.0 ? 2.0 : 0.0, 1e-9) << w.x;
}

TEST(WalkerMarkers, MarkersInAnotherFrameAreIgnoredAndNamed) {
  const auto msg = encodeWalkers({{1, disc(1, 1, 0.5, 0, 0.25, 2.0)}}, "map", ros::Time(1));
  const auto in = decodeWalkers(*msg, "odom");
  EXPECT_TRUE(in.walkers.empty());
  EXPECT_EQ(in.foreign_frame, "map");
}

TEST(WalkerMarkers, MalformedMarkersAreNotWalkersOrWaits) {
  std::vector<std::pair<int, MovingDisc>> three = {
      {1, disc(1, 1, 0.5, 0, 0.25, 2.0)}, {2, disc(3, 1, 0.5, 0, 0.25, 2.0)}, {3, disc(5, 1, 0.5, 0, 0.25, 2.0)}};
  for (auto& w : three) w.second.turn_wait = 2.0;
  auto msg = encodeWalkers(three, "odom", ros::Time(1));
  for (auto& m : msg->markers) {
    if (m.ns == "walker_turn_wait" && m.id == 1) m.text = "stands 2.00 s at walls";
    if (m.ns == "walker_turn_wait" && m.id == 2) m.text = "stands -2.00 s at turns";
    if (m.ns != "walker_wait") continue;
    if (m.id == 1) m.text = "waits soon";
    if (m.id == 2) m.text = "waits -1.00 s";
    if (m.id == 3) m.text = "waits 2.00 m";
  }
  visualization_msgs::Marker one_point = msg->markers[1];
  one_point.id = 9;
  one_point.points.resize(1);
  msg->markers.push_back(one_point);
  visualization_msgs::Marker other_ns = msg->markers[1];
  other_ns.id = 10;
  other_ns.ns = "someone_else";
  msg->markers.push_back(other_ns);
  const auto in = decodeWalkers(*msg, "odom");
  ASSERT_EQ(in.walkers.size(), 3u);
  for (const auto& w : in.walkers) EXPECT_EQ(w.wait, 0.0) << w.x;
  for (const auto& w : in.walkers) EXPECT_EQ(w.turn_wait, w.x == 5.0 ? 2.0 : 0.0) << w.x;
}
