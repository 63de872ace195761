#include <gtest/gtest.h>

#include "footpath_nav/costmap/cost_values.h"
#include "footpath_nav/costmap/footpath_prior.h"
#include "footpath_nav/costmap/obstacle_layer.h"

using namespace footpath_nav::costmap;

TEST(FootpathPrior, FreeCellsNotSeenAsFootpathCostMore) {
  // A camera 0.4 m up sees footpath at x = 1..2 m; a LiDAR ray to a tree crosses the lawn on the left.
  ObstacleLayer layer(80, 80, 0.05, -2.0, -2.0);
  ObservationSourceConfig footpath, lidar;
  footpath.name = "footpath_points", footpath.marking = false, footpath.clearing = true,
  footpath.clear_endpoints = true;
  footpath.raytrace_range = 5.0, footpath.min_obstacle_height = -1.0;
  lidar.name = "velodyne", lidar.clearing = true, lidar.raytrace_range = 5.0, lidar.obstacle_range = 5.0;
  lidar.min_obstacle_height = 0.1;
  Observation seen, tree;
  seen.source = &footpath, seen.origin = {0.f, 0.f, 0.4f};
  for (float x = 1.0f; x <= 2.0f; x += 0.02f) seen.points.push_back({x, 0.f, 0.f});
  tree.source = &lidar, tree.origin = {0.f, 0.f, 0.4f}, tree.points = {{0.02f, 1.5f, 0.5f}};
  layer.update({seen, tree}, 1.0);

  CostmapGrid master = layer.grid();
  const auto cost = [&](double x, double y) {
    unsigned mx, my;
    EXPECT_TRUE(master.worldToMap(x, y, mx, my));
    return master.cost(mx, my);
  };
  ASSERT_EQ(cost(1.5, 0.0), FREE_SPACE);
  ASSERT_EQ(cost(0.02, 0.8), FREE_SPACE) << "on the LiDAR ray";
  priceUnseenFootpath(layer.footpathSeen(), 0, master);
  EXPECT_EQ(cost(0.02, 0.8), FREE_SPACE) << "cost 0: costmap_2d behaviour";

  priceUnseenFootpath(layer.footpathSeen(), 100, master);
  EXPECT_EQ(cost(1.5, 0.0), FREE_SPACE) << "seen as footpath";
  EXPECT_EQ(cost(0.5, 0.0), 100) << "crossed by the camera's rays, not seen as footpath itself";
  EXPECT_EQ(cost(0.02, 0.8), 100) << "freed by the LiDAR only";
  EXPECT_EQ(cost(0.02, 1.5), LETHAL_OBSTACLE);
  EXPECT_EQ(cost(-1.5, -1.5), NO_INFORMATION) << "unknown stays unknown";

  // A mark where footpath was seen makes the cell unseen again; rolling keeps what was seen.
  Observation box;
  box.source = &lidar, box.origin = {0.f, 0.f, 0.4f}, box.points = {{1.5f, 0.0f, 0.3f}};
  layer.update({box}, 2.0);
  layer.roll(-1.9, -2.0);  // the window moves 0.1 m forward
  master = layer.grid();
  priceUnseenFootpath(layer.footpathSeen(), 100, master);
  EXPECT_EQ(cost(1.5, 0.0), LETHAL_OBSTACLE);
  EXPECT_EQ(cost(1.8, 0.0), FREE_SPACE);
  EXPECT_THROW(priceUnseenFootpath(std::vector<std::uint8_t>(3), 100, master), std::invalid_argument);
}
