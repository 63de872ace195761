// Costmap -> Planner walkers (ros/walker_array.h): what the tracker says of a walker is what the
// planner reads, exactly; an array in another frame or a malformed walker is not used.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "footpath_nav/ros/walker_array.h"

using footpath_nav::fromWalkerArray;
using footpath_nav::toWalkerArray;
using footpath_nav::planning::MovingDisc;

namespace {
MovingDisc disc(double x, double y, double vx, double vy, double radius, double wait = 0.0) {
  MovingDisc d;
  d.x = x, d.y = y, d.vx = vx, d.vy = vy, d.radius = radius, d.wait = wait;
  return d;
}
}  // namespace

TEST(WalkerArray, WhatTheCostmapSaysIsWhatThePlannerReads) {
  MovingDisc pacer = disc(22.0, 0.9, 0.0, -0.8, 0.22, 3.512345);
  pacer.turns = {{22.0, -0.9}, {22.0, 0.9}};
  pacer.turn_wait = 4.0;
  MovingDisc walker = disc(-1.5, 2.0, 1.2, 0.1, 0.3);
  walker.position_sigma = 0.0375, walker.velocity_sigma = 0.125;
  const auto msg = toWalkerArray({{7, pacer}, {8, walker}}, "odom", ros::Time(41.25));
  ASSERT_EQ(msg->walkers.size(), 2u);
  EXPECT_EQ(msg->walkers[0].id, 7);
  const auto in = fromWalkerArray(*msg, "odom");
  ASSERT_EQ(in.walkers.size(), 2u);
  EXPECT_EQ(in.stamp, ros::Time(41.25));
  EXPECT_TRUE(in.foreign_frame.empty());
  EXPECT_EQ(in.malformed, 0u);
  const MovingDisc& a = in.walkers[0];
  EXPECT_DOUBLE_EQ(a.x, 22.0);
  EXPECT_DOUBLE_EQ(a.vy, -0.8);
  EXPECT_DOUBLE_EQ(a.radius, 0.22);
  EXPECT_DOUBLE_EQ(a.wait, 3.512345);  // exact, not text
  EXPECT_DOUBLE_EQ(a.turn_wait, 4.0);
  ASSERT_EQ(a.turns.size(), 2u);
  EXPECT_DOUBLE_EQ(a.turns[0].y(), -0.9);
  const MovingDisc& b = in.walkers[1];
  EXPECT_DOUBLE_EQ(b.vx, 1.2);
  EXPECT_EQ(b.wait, 0.0);
  EXPECT_TRUE(b.turns.empty());
  EXPECT_DOUBLE_EQ(b.position_sigma, 0.0375);
  EXPECT_DOUBLE_EQ(b.velocity_sigma, 0.125);
  EXPECT_EQ(a.velocity_sigma, 0.0);
}

TEST(WalkerArray, AnArrayInAnotherFrameIsNamedAndNotUsed) {
  const auto msg = toWalkerArray({{1, disc(1, 1, 0.5, 0, 0.25)}}, "map", ros::Time(1));
  const auto in = fromWalkerArray(*msg, "odom");
  EXPECT_TRUE(in.walkers.empty());
  EXPECT_EQ(in.foreign_frame, "map");
}

TEST(WalkerArray, MalformedWalkersAreDroppedAndCounted) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto msg = toWalkerArray({{1, disc(1, 1, 0.5, 0, 0.25)},
                            {2, disc(nan, 1, 0.5, 0, 0.25)},
                            {3, disc(3, 1, 0.5, 0, 0.0)},
                            {4, disc(4, 1, 0.5, 0, 0.25, -1.0)},
                            {5, disc(5, 1, std::numeric_limits<double>::infinity(), 0, 0.25)}},
                           "odom", ros::Time(1));
  msg->walkers.push_back(msg->walkers[0]);
  msg->walkers.back().id = 6;
  geometry_msgs::Point bad_turn;
  bad_turn.x = nan;
  msg->walkers.back().turns.push_back(bad_turn);
  msg->walkers.push_back(msg->walkers[0]);
  msg->walkers.back().velocity_sigma = -0.1;  // a standard deviation below 0
  msg->walkers.push_back(msg->walkers[0]);
  msg->walkers.back().position_sigma = nan;
  const auto in = fromWalkerArray(*msg, "odom");
  ASSERT_EQ(in.walkers.size(), 1u);
  EXPECT_DOUBLE_EQ(in.walkers[0].x, 1.0);
  EXPECT_EQ(in.malformed, 7u);
}
