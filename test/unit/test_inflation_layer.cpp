#include <gtest/gtest.h>

#include <cmath>

#include "footpath_nav/costmap/cost_values.h"
#include "footpath_nav/costmap/inflation_layer.h"

using namespace footpath_nav::costmap;

TEST(InflationLayer, CostsFollowCostmap2dsFormula) {
  InflationConfig c;
  c.inflation_radius = 0.6, c.cost_scaling_factor = 5.0, c.inscribed_radius = 0.215;
  InflationLayer layer(c);
  CostmapGrid obstacles(81, 81, 0.05, -2.025, -2.025, FREE_SPACE);
  obstacles.setCost(40, 40, LETHAL_OBSTACLE);  // at (0, 0)
  CostmapGrid master;
  layer.apply(obstacles, master);
  EXPECT_EQ(master.cost(40, 40), LETHAL_OBSTACLE);
  for (unsigned k = 1; k <= 20; ++k) {
    const double d = k * 0.05;  // cell centres along x
    std::uint8_t want;
    if (d <= 0.215) want = INSCRIBED_INFLATED_OBSTACLE;
    else if (d > 0.6) want = FREE_SPACE;
    else want = std::uint8_t(252 * std::exp(-5.0 * (d - 0.215)));
    EXPECT_EQ(master.cost(40 + k, 40), want) << "d = " << d;
  }
  // Diagonal distance is Euclidean, not cells.
  const double d = std::hypot(0.2, 0.2);
  EXPECT_EQ(master.cost(44, 44), std::uint8_t(252 * std::exp(-5.0 * (d - 0.215))));
  EXPECT_EQ(master.cost(43, 43), INSCRIBED_INFLATED_OBSTACLE);  // 0.212 m < inscribed 0.215
}

TEST(InflationLayer, UnknownCellsOnlyTakeInscribedAndLethalCosts) {
  InflationConfig c;
  c.inflation_radius = 0.5, c.inscribed_radius = 0.2;
  c.inflate_unknown = false;  // costmap_2d's default
  CostmapGrid obstacles(41, 1, 0.05, 0.0, 0.0, NO_INFORMATION);
  obstacles.setCost(0, 0, LETHAL_OBSTACLE);
  CostmapGrid master;
  InflationLayer(c).apply(obstacles, master);
  EXPECT_EQ(master.cost(2, 0), INSCRIBED_INFLATED_OBSTACLE);  // 0.10 m
  EXPECT_EQ(master.cost(6, 0), NO_INFORMATION);  // 0.30 m: would be 252 exp(..) on known cells
  c.inflate_unknown = true;
  InflationLayer(c).apply(obstacles, master);
  EXPECT_GT(master.cost(6, 0), FREE_SPACE);
  EXPECT_LT(master.cost(6, 0), INSCRIBED_INFLATED_OBSTACLE);
}

TEST(InflationLayer, NoObstaclesNoCost) {
  CostmapGrid obstacles(10, 10, 0.05, 0, 0, FREE_SPACE), master;
  InflationLayer(InflationConfig{}).apply(obstacles, master);
  for (auto v : master.cells()) EXPECT_EQ(v, FREE_SPACE);
  InflationConfig bad;
  bad.inflation_radius = -1;
  EXPECT_THROW(InflationLayer{bad}, std::invalid_argument);
}
