// The layered costmap: the layers write the master grid in order in one update, a walker's
// layer tracks, clears its trail and marks its sweep, and roll / reset reach every layer.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "footpath_nav/costmap/cost_values.h"
#include "footpath_nav/costmap/footpath_prior.h"
#include "footpath_nav/costmap/inflation_layer.h"
#include "footpath_nav/costmap/layered_costmap.h"
#include "footpath_nav/costmap/obstacle_layer.h"
#include "footpath_nav/costmap/predicted_motion_layer.h"

using namespace footpath_nav::costmap;

namespace {

constexpr unsigned kCells = 100;  // 5 m at 0.05 m, origin (-2.5, -2.5)
constexpr double kRes = 0.05, kOrigin = -2.5;

std::uint8_t costAt(const CostmapGrid& g, double x, double y) {
  unsigned mx, my;
  EXPECT_TRUE(g.worldToMap(x, y, mx, my)) << x << ", " << y;
  return g.cost(mx, my);
}

// A source as the shipped Velodyne's: marks and clears, tracked for walkers when `bit` is set.
ObservationSourceConfig lidar(std::uint32_t bit) {
  ObservationSourceConfig c;
  c.name = "velodyne", c.clearing = true, c.obstacle_range = 2.4, c.raytrace_range = 2.4;
  c.min_obstacle_height = 0.1, c.max_obstacle_height = 2.0, c.bit = bit;
  return c;
}

// The arc of a 0.25 m person at (x, y) that a sensor at the origin sees, 0.5 m up.
Observation personSeen(const ObservationSourceConfig* source, double x, double y, double stamp) {
  Observation o;
  o.source = source, o.stamp = stamp, o.origin = {0.f, 0.f, 0.5f};
  const double towards = std::atan2(-y, -x);
  for (int i = 0; i < 24; ++i) {
    const double a = towards - M_PI / 2 + M_PI * i / 23.0;
    o.points.push_back({float(x + 0.25 * std::cos(a)), float(y + 0.25 * std::sin(a)), 0.5f});
  }
  return o;
}

InflationConfig inflation() {
  InflationConfig c;
  c.inflation_radius = 0.5, c.cost_scaling_factor = 5.0, c.inscribed_radius = 0.2;
  return c;
}

// Records what the master held when its turn came.
struct ProbeLayer : Layer {
  CostmapGrid seen;
  int rolls = 0, resets = 0;
  void updateCosts(const UpdateContext&, CostmapGrid& master) override { seen = master; }
  void roll(double, double) override { ++rolls; }
  void reset() override { ++resets; }
};

}  // namespace

TEST(LayeredCostmap, UpdateWithMaxKeepsTheHigherKnownCost) {
  CostmapGrid layer(3, 1, kRes, 0, 0, NO_INFORMATION), master(3, 1, kRes, 0, 0, NO_INFORMATION);
  layer.cells() = {FREE_SPACE, NO_INFORMATION, 100};
  master.cells() = {NO_INFORMATION, 50, 120};
  updateWithMax(layer, master);
  EXPECT_EQ(master.cells()[0], FREE_SPACE);  // master knew nothing: the layer's free counts
  EXPECT_EQ(master.cells()[1], 50);  // the layer knows nothing: master keeps its cost
  EXPECT_EQ(master.cells()[2], 120);  // the higher wins
  CostmapGrid other(2, 1, kRes, 0, 0, FREE_SPACE);
  EXPECT_THROW(updateWithMax(other, master), std::invalid_argument);
}

TEST(LayeredCostmap, OneUpdateIsObstaclesThenTheirInflationThenTheRest) {
  LayeredCostmap costmap(kCells, kCells, kRes, kOrigin, kOrigin);
  auto obstacles = std::make_shared<ObstacleLayer>(kCells, kCells, kRes, kOrigin, kOrigin);
  auto before = std::make_shared<ProbeLayer>(), after = std::make_shared<ProbeLayer>();
  costmap.addLayer(obstacles);
  costmap.addLayer(before);
  costmap.addLayer(std::make_shared<InflationLayer>(inflation()));
  costmap.addLayer(after);

  const auto source = lidar(1);
  UpdateContext context;
  context.now = 1.0;
  Observation pole;
  pole.source = &source, pole.origin = {0.f, 0.f, 0.5f}, pole.points = {{1.5f, 0.f, 0.5f}};
  context.observations = {pole};
  costmap.update(context);

  const auto& master = costmap.master();
  EXPECT_EQ(costAt(master, 1.5, 0.0), LETHAL_OBSTACLE);
  EXPECT_EQ(costAt(master, 0.5, 0.0), FREE_SPACE);  // the ray's cells are free
  EXPECT_EQ(costAt(master, -1.5, 1.5), NO_INFORMATION);  // nothing looked there
  EXPECT_EQ(costAt(master, 1.5, 0.15), INSCRIBED_INFLATED_OBSTACLE);
  EXPECT_GT(costAt(master, 1.5, 0.35), FREE_SPACE);
  EXPECT_LT(costAt(master, 1.5, 0.35), INSCRIBED_INFLATED_OBSTACLE);
  // The layer before the inflation saw the mark alone, the one after it saw the inflation.
  EXPECT_EQ(costAt(before->seen, 1.5, 0.15), NO_INFORMATION);  // no ray passed there
  EXPECT_EQ(costAt(after->seen, 1.5, 0.15), INSCRIBED_INFLATED_OBSTACLE);
  EXPECT_EQ(after->seen.cells(), master.cells());
}

TEST(LayeredCostmap, RollAndResetReachEveryLayer) {
  LayeredCostmap costmap(kCells, kCells, kRes, kOrigin, kOrigin);
  auto obstacles = std::make_shared<ObstacleLayer>(kCells, kCells, kRes, kOrigin, kOrigin);
  auto probe = std::make_shared<ProbeLayer>();
  costmap.addLayer(obstacles);
  costmap.addLayer(probe);
  const auto source = lidar(1);
  UpdateContext context;
  Observation pole;
  pole.source = &source, pole.origin = {0.f, 0.f, 0.5f}, pole.points = {{1.5f, 0.f, 0.5f}};
  context.observations = {pole};
  costmap.update(context);

  costmap.roll(kOrigin + 1.0, kOrigin);  // the robot drove 1 m along x
  EXPECT_EQ(probe->rolls, 1);
  EXPECT_DOUBLE_EQ(costmap.master().originX(), obstacles->grid().originX());
  context.observations.clear();
  costmap.update(context);
  EXPECT_EQ(costAt(costmap.master(), 1.5, 0.0), LETHAL_OBSTACLE);  // the mark stays where it is in the world

  costmap.resetBeyond(1.0, 0.0, 1.0);
  costmap.update(context);
  EXPECT_EQ(costAt(costmap.master(), 1.5, 0.0), LETHAL_OBSTACLE);  // within 1 m of (1, 0): kept
  costmap.resetBeyond(-1.0, 0.0, 1.0);
  costmap.update(context);
  EXPECT_EQ(costAt(costmap.master(), 1.5, 0.0), NO_INFORMATION);

  costmap.update({0.0, 0.0, 0.0, 0.0, {pole}});
  costmap.reset();
  EXPECT_EQ(probe->resets, 1);
  costmap.update(context);
  for (auto c : costmap.master().cells()) ASSERT_EQ(c, NO_INFORMATION);
}

// A walker crossing 2 m ahead at 1 m/s, seen by a tracking LiDAR at 10 Hz: the walkers' layer
// marks where it is about to walk, frees the trail its marks leave, and forgets it on reset.
TEST(PredictedMotionLayer, TracksAWalkerClearsItsTrailAndMarksItsSweep) {
  LayeredCostmap costmap(kCells, kCells, kRes, kOrigin, kOrigin);
  auto obstacles = std::make_shared<ObstacleLayer>(kCells, kCells, kRes, kOrigin, kOrigin);
  PredictedMotionConfig prediction;  // 3 s ahead, cost 200
  auto walkers = std::make_shared<PredictedMotionLayer>(MovingObstacleConfig{}, prediction, obstacles, 1u);
  costmap.addLayer(obstacles);
  costmap.addLayer(std::make_shared<InflationLayer>(inflation()));
  costmap.addLayer(walkers);

  const auto source = lidar(1);
  UpdateContext context;
  context.robot_x = -2.0, context.robot_y = 0.0, context.robot_radius = 0.3;
  std::vector<std::size_t> first_marks;
  double y = -1.2;
  for (int k = 0; k <= 10; ++k, y += 0.1) {
    context.now = 0.1 * k;
    // The LiDAR's rays end on the walker, so none clears the marks it leaves behind.
    context.observations = {personSeen(&source, 1.0, y, context.now)};
    costmap.update(context);
    costmap.update(context);  // the same reading again: tracked once, not twice
    if (k == 0)
      for (std::size_t i = 0; i < obstacles->grid().cells().size(); ++i)
        if (obstacles->grid().cells()[i] == LETHAL_OBSTACLE) first_marks.push_back(i);
  }
  y -= 0.1;  // where it was last seen
  const auto moving = walkers->tracker().moving();
  ASSERT_EQ(moving.size(), 1u);
  EXPECT_NEAR(moving[0].velocity.y(), 1.0, 0.15);
  const auto& master = costmap.master();
  EXPECT_EQ(costAt(master, 1.0, y + 0.8), prediction.cost);  // where it will be in 0.8 s
  EXPECT_EQ(costAt(master, 1.0, y - 0.8), FREE_SPACE);  // behind it nothing is swept
  ASSERT_FALSE(first_marks.empty());
  for (auto i : first_marks) EXPECT_NE(obstacles->grid().cells()[i], LETHAL_OBSTACLE) << "trail cell " << i;
  EXPECT_EQ(costAt(walkers->walls(), 1.0 - 0.25, y), LETHAL_OBSTACLE);  // its near side, now

  costmap.reset();
  EXPECT_TRUE(walkers->tracker().moving().empty());
  context.observations.clear();
  costmap.update(context);
  for (auto c : costmap.master().cells()) ASSERT_NE(c, prediction.cost);
}

TEST(PredictedMotionLayer, OnlyTheTrackingSourcesAreTracked) {
  auto obstacles = std::make_shared<ObstacleLayer>(kCells, kCells, kRes, kOrigin, kOrigin);
  PredictedMotionLayer walkers(MovingObstacleConfig{}, PredictedMotionConfig{}, obstacles, 1u);
  const auto camera = lidar(2);  // another source's bit
  CostmapGrid master(kCells, kCells, kRes, kOrigin, kOrigin, NO_INFORMATION);
  for (int k = 0; k <= 10; ++k) {
    UpdateContext context;
    context.now = 0.1 * k;
    context.observations = {personSeen(&camera, 1.0, -1.2 + 0.1 * k, context.now)};
    walkers.updateCosts(context, master);
  }
  EXPECT_TRUE(walkers.tracker().moving().empty());
}

TEST(PredictedMotionLayer, RejectsWhatCannotWork) {
  auto obstacles = std::make_shared<ObstacleLayer>(kCells, kCells, kRes, kOrigin, kOrigin);
  EXPECT_THROW(PredictedMotionLayer(MovingObstacleConfig{}, PredictedMotionConfig{}, obstacles, 0u),
               std::invalid_argument);  // no tracking source
  EXPECT_THROW(PredictedMotionLayer(MovingObstacleConfig{}, PredictedMotionConfig{}, nullptr, 1u),
               std::invalid_argument);
  PredictedMotionConfig lethal;
  lethal.cost = LETHAL_OBSTACLE;
  EXPECT_THROW(PredictedMotionLayer(MovingObstacleConfig{}, lethal, obstacles, 1u), std::invalid_argument);
  MovingObstacleConfig bad;
  bad.min_points = 0;
  EXPECT_THROW(PredictedMotionLayer(bad, PredictedMotionConfig{}, obstacles, 1u), std::invalid_argument);
}

TEST(UnseenFootpathLayer, PricesFreeCellsTheCameraHasNotSeenAsFootpath) {
  LayeredCostmap costmap(kCells, kCells, kRes, kOrigin, kOrigin);
  auto obstacles = std::make_shared<ObstacleLayer>(kCells, kCells, kRes, kOrigin, kOrigin);
  costmap.addLayer(obstacles);
  costmap.addLayer(std::make_shared<UnseenFootpathLayer>(obstacles, 40));
  ObservationSourceConfig footpath;
  footpath.name = "footpath_points", footpath.marking = false, footpath.clearing = true;
  footpath.clear_endpoints = true, footpath.raytrace_range = 5.0, footpath.min_obstacle_height = -1.0;
  const auto source = lidar(1);
  Observation seen, tree;
  seen.source = &footpath, seen.origin = {0.f, 0.f, 0.4f};
  for (float x = 1.0f; x <= 2.0f; x += 0.02f) seen.points.push_back({x, 0.f, 0.f});
  tree.source = &source, tree.origin = {0.f, 0.f, 0.4f}, tree.points = {{0.02f, 1.5f, 0.5f}};
  costmap.update({1.0, 0.0, 0.0, 0.0, {seen, tree}});
  EXPECT_EQ(costAt(costmap.master(), 1.5, 0.0), FREE_SPACE);  // seen as footpath
  EXPECT_EQ(costAt(costmap.master(), 0.02, 0.75), 40);  // lawn a LiDAR ray crossed
  EXPECT_EQ(costAt(costmap.master(), 0.02, 1.5), LETHAL_OBSTACLE);
  EXPECT_THROW(UnseenFootpathLayer(obstacles, 0), std::invalid_argument);
  EXPECT_THROW(UnseenFootpathLayer(nullptr, 40), std::invalid_argument);
}

TEST(InflationLayer, ARefusedConfigureKeepsTheCurrentSettings) {
  InflationLayer layer(inflation());
  InflationConfig bad = inflation();
  bad.inflation_radius = -1.0;
  EXPECT_THROW(layer.configure(bad), std::invalid_argument);
  EXPECT_DOUBLE_EQ(layer.config().inflation_radius, 0.5);
  InflationConfig wider = inflation();
  wider.inflation_radius = 1.0;
  layer.configure(wider);
  EXPECT_GT(layer.costAt(0.8), FREE_SPACE);
}
