#include <gtest/gtest.h>

#include "footpath_nav/costmap/cost_values.h"
#include "footpath_nav/costmap/costmap_grid.h"

using namespace footpath_nav::costmap;

TEST(CostmapGrid, WorldAndMapCoordinatesRoundTrip) {
  CostmapGrid g(200, 100, 0.05, -5.0, -2.5, NO_INFORMATION);
  unsigned mx, my;
  ASSERT_TRUE(g.worldToMap(0.0, 0.0, mx, my));
  EXPECT_EQ(mx, 100u);
  EXPECT_EQ(my, 50u);
  double wx, wy;
  g.mapToWorld(mx, my, wx, wy);
  EXPECT_NEAR(wx, 0.025, 1e-9);  // cell centre
  EXPECT_NEAR(wy, 0.025, 1e-9);
  EXPECT_FALSE(g.worldToMap(5.0, 0.0, mx, my));  // the far edge is outside
  EXPECT_FALSE(g.worldToMap(-5.01, 0.0, mx, my));
  EXPECT_TRUE(g.worldToMap(-5.0, -2.5, mx, my));
  EXPECT_EQ(mx, 0u);
}

TEST(CostmapGrid, RollingKeepsObstaclesFixedInTheWorld) {
  CostmapGrid g(100, 100, 0.1, -5.0, -5.0, NO_INFORMATION);
  unsigned mx, my;
  ASSERT_TRUE(g.worldToMap(1.23, -0.47, mx, my));
  g.setCost(mx, my, LETHAL_OBSTACLE);
  // The robot drives 2.04 m forward and 0.98 m left: the window follows by whole cells.
  g.updateOrigin(-5.0 + 2.04, -5.0 + 0.98);
  EXPECT_NEAR(g.originX(), -3.0, 1e-9);
  EXPECT_NEAR(g.originY(), -4.0, 1e-9);
  ASSERT_TRUE(g.worldToMap(1.23, -0.47, mx, my));
  EXPECT_EQ(g.cost(mx, my), LETHAL_OBSTACLE) << "the obstacle stays where it is in the world";
  int lethal = 0;
  for (auto c : g.cells()) lethal += c == LETHAL_OBSTACLE;
  EXPECT_EQ(lethal, 1);
  // Cells that came into view are unknown.
  ASSERT_TRUE(g.worldToMap(6.9, 5.9, mx, my));
  EXPECT_EQ(g.cost(mx, my), NO_INFORMATION);
  // Driving far away drops it.
  g.updateOrigin(20.0, 20.0);
  for (auto c : g.cells()) EXPECT_EQ(c, NO_INFORMATION);
}

TEST(CostValues, OccupancyGridMappingIsCostmap2ds) {
  EXPECT_EQ(occupancyOf(FREE_SPACE), 0);
  EXPECT_EQ(occupancyOf(LETHAL_OBSTACLE), 100);
  EXPECT_EQ(occupancyOf(INSCRIBED_INFLATED_OBSTACLE), 99);
  EXPECT_EQ(occupancyOf(NO_INFORMATION), -1);
  EXPECT_EQ(occupancyOf(1), 1);
  EXPECT_EQ(occupancyOf(252), 98);
}
