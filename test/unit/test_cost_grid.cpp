// Costmap -> Planner costs (ros/cost_grid.h): every one of costmap_2d's 256 values arrives as it
// was (nav_msgs/OccupancyGrid's 0-100 scale does not keep them), and a grid that cannot be one is
// refused with the reason.
#include <gtest/gtest.h>

#include "footpath_nav/costmap/cost_values.h"
#include "footpath_nav/ros/cost_grid.h"

using footpath_nav::fromCostGrid;
using footpath_nav::toCostGrid;
using footpath_nav::costmap::CostmapGrid;

TEST(CostGrid, EveryCostArrivesExactly) {
  CostmapGrid grid(16, 16, 0.05, -0.4, 1.25, footpath_nav::costmap::NO_INFORMATION);
  for (std::size_t i = 0; i < grid.cells().size(); ++i) grid.cells()[i] = std::uint8_t(i);
  const auto msg = toCostGrid(grid, "odom", ros::Time(3.5));
  EXPECT_EQ(msg->header.frame_id, "odom");
  EXPECT_EQ(msg->info.width, 16u);
  CostmapGrid back;
  std::string error;
  ASSERT_TRUE(fromCostGrid(*msg, back, error)) << error;
  EXPECT_EQ(back.cells(), grid.cells());
  EXPECT_EQ(back.sizeX(), 16u);
  EXPECT_NEAR(back.resolution(), 0.05, 1e-7);
  EXPECT_DOUBLE_EQ(back.originX(), -0.4);
  EXPECT_DOUBLE_EQ(back.originY(), 1.25);
  // OccupancyGrid's scale merges neighbouring costs: the raw grid is what a planner should read.
  int merged = 0;
  for (int c = 1; c < 252; ++c)
    merged +=
        footpath_nav::costmap::occupancyOf(std::uint8_t(c)) == footpath_nav::costmap::occupancyOf(std::uint8_t(c + 1));
  EXPECT_GT(merged, 100);
}

TEST(CostGrid, AGridThatCannotBeOneIsRefusedWithTheReason) {
  CostmapGrid grid(4, 3, 0.05, 0.0, 0.0, 0);
  CostmapGrid out;
  std::string error;
  auto msg = toCostGrid(grid, "odom", ros::Time(1));
  msg->data.pop_back();
  EXPECT_FALSE(fromCostGrid(*msg, out, error));
  EXPECT_NE(error.find("11 cells for 4 x 3"), std::string::npos) << error;
  msg = toCostGrid(grid, "odom", ros::Time(1));
  msg->info.resolution = 0.f;
  EXPECT_FALSE(fromCostGrid(*msg, out, error));
  EXPECT_NE(error.find("resolution"), std::string::npos) << error;
  msg = toCostGrid(grid, "odom", ros::Time(1));
  msg->info.width = 0, msg->data.clear();
  EXPECT_FALSE(fromCostGrid(*msg, out, error));
}
