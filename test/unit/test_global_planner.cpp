#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>

#include "footpath_nav/costmap/cost_values.h"
#include "footpath_nav/costmap/costmap_grid.h"
#include "footpath_nav/costmap/inflation_layer.h"
#include "footpath_nav/planning/global_planner.h"

using footpath_nav::costmap::CostmapGrid;
using footpath_nav::planning::GlobalPlanner;
using footpath_nav::planning::GlobalPlannerConfig;
using footpath_nav::planning::Plan;
using footpath_nav::planning::Pose2;
namespace cv = footpath_nav::costmap;

namespace {

constexpr double kRes = 0.05;

// A free grid with its lower-left corner at the world origin.
CostmapGrid freeGrid(unsigned size_x, unsigned size_y) {
  return CostmapGrid(size_x, size_y, kRes, 0.0, 0.0, cv::FREE_SPACE);
}

Pose2 centreOf(const CostmapGrid& g, unsigned mx, unsigned my, double yaw = 0.0) {
  Pose2 p;
  g.mapToWorld(mx, my, p.x, p.y);
  p.yaw = yaw;
  return p;
}

void fill(CostmapGrid& g, unsigned x0, unsigned y0, unsigned x1, unsigned y1, std::uint8_t cost) {
  for (unsigned y = y0; y <= y1; ++y)
    for (unsigned x = x0; x <= x1; ++x) g.setCost(x, y, cost);
}

std::pair<unsigned, unsigned> cellOf(const CostmapGrid& g, const Pose2& p) {
  unsigned mx = 0, my = 0;
  EXPECT_TRUE(g.worldToMap(p.x, p.y, mx, my)) << "pose (" << p.x << ", " << p.y << ") is off the grid";
  return {mx, my};
}

double pathLength(const Plan& plan) {
  double length = 0.0;
  for (std::size_t i = 1; i < plan.poses.size(); ++i)
    length += std::hypot(plan.poses[i].x - plan.poses[i - 1].x, plan.poses[i].y - plan.poses[i - 1].y);
  return length;
}

// Every pose on a cell below `impassable`, every step to a neighbouring cell, and no diagonal step
// squeezing between two impassable cells.
void expectRespectsCosts(const CostmapGrid& g, const Plan& plan,
                         unsigned impassable = cv::INSCRIBED_INFLATED_OBSTACLE) {
  for (std::size_t i = 0; i < plan.poses.size(); ++i) {
    const auto c = cellOf(g, plan.poses[i]);
    EXPECT_LT(g.cost(c.first, c.second), impassable)
        << "pose " << i << " on cell (" << c.first << ", " << c.second << ")";
    if (i == 0) continue;
    const auto b = cellOf(g, plan.poses[i - 1]);
    const int dx = int(c.first) - int(b.first), dy = int(c.second) - int(b.second);
    EXPECT_LE(std::abs(dx), 1) << "step " << i;
    EXPECT_LE(std::abs(dy), 1) << "step " << i;
    if (dx != 0 && dy != 0) {
      EXPECT_LT(g.cost(c.first, b.second), impassable) << "diagonal step " << i << " cuts a corner";
      EXPECT_LT(g.cost(b.first, c.second), impassable) << "diagonal step " << i << " cuts a corner";
    }
  }
}

}  // namespace

TEST(GlobalPlanner, StraightPathInFreeSpaceIsEuclideanAndMonotone) {
  const CostmapGrid g = freeGrid(100, 100);
  GlobalPlanner planner;
  const Pose2 start = centreOf(g, 10, 50, 0.3), goal = centreOf(g, 90, 50, 1.2);
  const Plan plan = planner.plan(g, start, goal);

  ASSERT_EQ(plan.status, Plan::Status::kReachedGoal) << statusName(plan.status);
  ASSERT_GE(plan.poses.size(), 2u);
  EXPECT_DOUBLE_EQ(plan.poses.front().x, start.x);
  EXPECT_DOUBLE_EQ(plan.poses.front().y, start.y);
  EXPECT_DOUBLE_EQ(plan.poses.front().yaw, start.yaw);  // the first pose is the start itself
  EXPECT_DOUBLE_EQ(plan.poses.back().x, goal.x);
  EXPECT_DOUBLE_EQ(plan.poses.back().yaw, goal.yaw);
  EXPECT_NEAR(pathLength(plan), 80 * kRes, 1e-9);
  EXPECT_NEAR(plan.cost, 80 * 50.0, 1e-3);  // 80 free steps of neutral_cost
  for (std::size_t i = 1; i < plan.poses.size(); ++i) {
    EXPECT_GT(plan.poses[i].x, plan.poses[i - 1].x) << "pose " << i;
    EXPECT_NEAR(plan.poses[i].y, start.y, 1e-9) << "pose " << i;
    if (i + 1 < plan.poses.size()) { EXPECT_NEAR(plan.poses[i].yaw, 0.0, 1e-9) << "yaw along the path"; }
  }
}

TEST(GlobalPlanner, DiagonalPathIsNearlyEuclidean) {
  const CostmapGrid g = freeGrid(100, 100);
  GlobalPlanner planner;
  const Pose2 start = centreOf(g, 5, 10), goal = centreOf(g, 95, 60);
  const Plan plan = planner.plan(g, start, goal);
  ASSERT_EQ(plan.status, Plan::Status::kReachedGoal);
  const double euclidean = std::hypot(goal.x - start.x, goal.y - start.y);
  EXPECT_GE(pathLength(plan), euclidean - 1e-9);
  EXPECT_LE(pathLength(plan), 1.09 * euclidean);  // 8-connected: octile distance is within 8.3%
  for (std::size_t i = 1; i < plan.poses.size(); ++i) {
    EXPECT_GE(plan.poses[i].x, plan.poses[i - 1].x);
    EXPECT_GE(plan.poses[i].y, plan.poses[i - 1].y);
  }
  expectRespectsCosts(g, plan);
}

TEST(GlobalPlanner, GoesAroundAWallWithoutEnteringInscribedCells) {
  CostmapGrid g = freeGrid(100, 100);
  fill(g, 50, 0, 50, 79, cv::LETHAL_OBSTACLE);  // a wall from the bottom edge up
  fill(g, 47, 0, 49, 82, cv::INSCRIBED_INFLATED_OBSTACLE);  // its inscribed band either side
  fill(g, 51, 0, 53, 82, cv::INSCRIBED_INFLATED_OBSTACLE);
  fill(g, 50, 80, 50, 82, cv::INSCRIBED_INFLATED_OBSTACLE);
  GlobalPlanner planner;
  const Plan plan = planner.plan(g, centreOf(g, 20, 20), centreOf(g, 80, 20));

  ASSERT_EQ(plan.status, Plan::Status::kReachedGoal) << statusName(plan.status);
  expectRespectsCosts(g, plan);
  double highest = 0.0;
  for (const Pose2& p : plan.poses) highest = std::max(highest, p.y);
  EXPECT_GT(highest, 83 * kRes) << "the path must pass above the wall's inscribed band";
}

TEST(GlobalPlanner, EnclosedGoalPlansToTheNearestReachableCell) {
  CostmapGrid g = freeGrid(100, 100);
  const unsigned gx = 70, gy = 50;
  fill(g, gx - 5, gy - 5, gx + 5, gy + 5, cv::LETHAL_OBSTACLE);  // a solid block ...
  fill(g, gx - 4, gy - 4, gx + 4, gy + 4, cv::FREE_SPACE);  // ... hollowed: a closed ring
  GlobalPlanner planner;
  const Plan plan = planner.plan(g, centreOf(g, 10, 50), centreOf(g, gx, gy));

  ASSERT_EQ(plan.status, Plan::Status::kGoalUnreachable) << statusName(plan.status);
  ASSERT_TRUE(plan.usable());
  // The cells just outside the ring, 6 cells from the goal in each axis direction, are nearest;
  // of those the west one is the cheapest to reach.
  EXPECT_EQ(cellOf(g, plan.poses.back()), std::make_pair(gx - 6, gy));
  expectRespectsCosts(g, plan);
}

TEST(GlobalPlanner, GoalInALethalCellPlansNextToIt) {
  CostmapGrid g = freeGrid(60, 60);
  g.setCost(40, 30, cv::LETHAL_OBSTACLE);
  GlobalPlanner planner;
  const Pose2 goal = centreOf(g, 40, 30);
  const Plan plan = planner.plan(g, centreOf(g, 10, 30), goal);
  ASSERT_EQ(plan.status, Plan::Status::kGoalUnreachable);
  EXPECT_EQ(cellOf(g, plan.poses.back()), std::make_pair(39u, 30u));
}

TEST(GlobalPlanner, GoalOutsideTheWindowPlansToTheEdgeTowardsIt) {
  const CostmapGrid g = freeGrid(100, 100);  // 5 m x 5 m
  GlobalPlanner planner;
  const Pose2 start = centreOf(g, 50, 50);

  // East, beyond the edge and 1.5 m south of the start: the straight line leaves at (99, 42); the
  // nearest edge cell (99, 20) would be a 31 degree detour on free cells.
  Plan plan = planner.plan(g, start, {12.0, 20 * kRes + 0.025, 0.0});
  ASSERT_EQ(plan.status, Plan::Status::kGoalOutsideGrid) << statusName(plan.status);
  const auto end = cellOf(g, plan.poses.back());
  EXPECT_EQ(end.first, 99u);
  EXPECT_GE(end.second, 40u);
  EXPECT_LE(end.second, 49u);
  EXPECT_NEAR(plan.poses.back().yaw,
              std::atan2(plan.poses.back().y - plan.poses[plan.poses.size() - 2].y,
                         plan.poses.back().x - plan.poses[plan.poses.size() - 2].x),
              1e-9);

  plan = planner.plan(g, start, {-3.0, 9.0, 0.0});  // beyond the north-west corner
  ASSERT_EQ(plan.status, Plan::Status::kGoalOutsideGrid);
  const auto corner = cellOf(g, plan.poses.back());
  EXPECT_TRUE(corner.first == 0u || corner.second == 99u) << corner.first << ", " << corner.second;
  EXPECT_LE(corner.first, 10u);
  EXPECT_GE(corner.second, 89u);
}

TEST(GlobalPlanner, GoalOutsideBehindAWallPlansToTheNearestReachableEdgeCell) {
  CostmapGrid g = freeGrid(100, 100);
  fill(g, 80, 0, 80, 99, cv::LETHAL_OBSTACLE);  // cuts off the eastern edge
  GlobalPlanner planner;
  const Plan plan = planner.plan(g, centreOf(g, 20, 50), {10.0, 50 * kRes + 0.025, 0.0});
  ASSERT_EQ(plan.status, Plan::Status::kGoalOutsideGrid);
  EXPECT_EQ(cellOf(g, plan.poses.back()), std::make_pair(79u, 50u));
  expectRespectsCosts(g, plan, cv::LETHAL_OBSTACLE);
}

// outdoor_grass as the costmap had it (eval seed 0 with a walker): the footpath runs east between
// lethal edges, the goal is beyond the window to the north-east, and the unseen lawn north of the
// edge (cost 100) is reachable round the western end behind the robot. The lawn's far corner is
// nearer the goal, but the way there is 7x dearer per cell: the plan must stay on the footpath.
TEST(GlobalPlanner, GoalOutsideTakesNoDearDetourForALittleDistance) {
  CostmapGrid g = freeGrid(200, 200);  // 10 m x 10 m
  fill(g, 0, 0, 199, 199, 100);  // unseen lawn
  fill(g, 40, 90, 199, 110, cv::FREE_SPACE);  // the footpath, y 4.5..5.5 m, from x = 2 m east
  fill(g, 50, 111, 199, 116, cv::LETHAL_OBSTACLE);  // its edges, open at the western end
  fill(g, 50, 84, 199, 89, cv::LETHAL_OBSTACLE);
  for (double unknown_cost : {20.0, 150.0}) {  // the default; navigation.launch's with the camera
    GlobalPlannerConfig config;
    config.unknown_cost = unknown_cost;
    GlobalPlanner planner(config);
    SCOPED_TRACE("unknown_cost " + std::to_string(unknown_cost));
    const Pose2 start = centreOf(g, 100, 100);
    const Plan plan = planner.plan(g, start, {30.0, 15.0, 0.0});
    ASSERT_EQ(plan.status, Plan::Status::kGoalOutsideGrid) << statusName(plan.status);
    const auto end = cellOf(g, plan.poses.back());
    EXPECT_EQ(end.first, 199u);
    EXPECT_GE(end.second, 90u);
    EXPECT_LE(end.second, 110u);
    for (const Pose2& p : plan.poses) EXPECT_GE(p.x, start.x - 1e-9) << "the plan turns back west";
    expectRespectsCosts(g, plan, cv::LETHAL_OBSTACLE);
  }
}

// A corridor that first leads away from the goal: leaving from the start is cheapest, so the plan
// falls back to the reachable cell nearest the goal and the robot still moves.
TEST(GlobalPlanner, GoalOutsideBehindTheStartStillMakesProgress) {
  CostmapGrid g = freeGrid(100, 100);
  fill(g, 0, 0, 99, 99, cv::LETHAL_OBSTACLE);
  fill(g, 50, 5, 52, 92, cv::FREE_SPACE);  // north-south corridor, the start at its south-west corner...
  fill(g, 0, 86, 52, 92, cv::FREE_SPACE);  // ...turning west at its north end
  GlobalPlanner planner;
  // The goal 20 m west of the start: the corridor leads 4.3 m north, away from it, then west;
  // priced on as unknown, the way from the western exit costs more than from the start.
  const Pose2 start = centreOf(g, 50, 5);
  const Plan plan = planner.plan(g, start, {-20.0, start.y, 0.0});
  ASSERT_EQ(plan.status, Plan::Status::kGoalOutsideGrid) << statusName(plan.status);
  EXPECT_GT(plan.poses.size(), 1u);
  const auto end = cellOf(g, plan.poses.back());
  EXPECT_EQ(end.first, 0u) << "ends at the western exit";
  expectRespectsCosts(g, plan, cv::LETHAL_OBSTACLE);
}

// indoor_corridors as the LiDAR alone sees it: the corridor, 1.8 m between the walls' centres,
// narrows to 1.2 m 0.2 m ahead of the robot (walls 0.15 m thick: 1.65 and 1.05 m clear); all
// beyond the walls unknown. Inflated with costmap.yaml's settings, the narrow part's middle costs
// 99, a step there 347, more than the unknown price of the way on (unknown_cost 20: 110), so the
// cheapest exit would be the narrowing's mouth 0.15 m ahead, and the robot would take the path's
// end for the goal and stand there until recovered.
TEST(GlobalPlanner, GoalOutsideDownANarrowingCorridorGoesThroughIt) {
  cv::InflationConfig ic;
  ic.inflation_radius = 0.5, ic.cost_scaling_factor = 5.0, ic.inscribed_radius = 0.315;  // padded Jackal
  CostmapGrid walls(200, 200, kRes, 0.0, 0.0, cv::NO_INFORMATION), g = walls;
  const Pose2 start = centreOf(walls, 100, 100);
  const double mouth = start.x + 0.2, wide = 0.825, narrow = 0.525;  // the walls' faces
  for (unsigned my = 0; my < 200; ++my)
    for (unsigned mx = 0; mx < 200; ++mx) {
      double x, y;
      walls.mapToWorld(mx, my, x, y);
      // The corridor's middle on a cell boundary, as the rolling window happens to fall.
      const double dy = std::abs(y - start.y - 0.025), half = x < mouth ? wide : narrow;
      const bool stub = x >= mouth && x < mouth + 0.15 && dy > narrow && dy <= wide + 0.15;  // the step's wall
      // The LiDAR marks the cell its hit on the face falls in (within half a cell of the face) and
      // clears the cells its rays crossed.
      if (dy < half - kRes / 2 && !stub) walls.setCost(mx, my, cv::FREE_SPACE);
      else if (dy <= half + 0.15 || stub) walls.setCost(mx, my, cv::LETHAL_OBSTACLE);
    }
  cv::InflationLayer(ic).apply(walls, g);
  ASSERT_EQ(int(g.cost(140, 100)), 99) << "the narrow part's middle";
  for (double unknown_cost : {20.0, 150.0}) {  // lidar_only's; with the camera
    SCOPED_TRACE("unknown_cost " + std::to_string(unknown_cost));
    GlobalPlannerConfig config;
    config.unknown_cost = unknown_cost;
    GlobalPlanner planner(config);
    const Plan plan = planner.plan(g, start, {start.x + 21.0, start.y, 0.0});
    ASSERT_EQ(plan.status, Plan::Status::kGoalOutsideGrid) << statusName(plan.status);
    EXPECT_GE(plan.poses.back().x, start.x + 4.0)
        << "the plan stops at the narrowing, " << plan.poses.back().x - start.x << " m ahead";
    expectRespectsCosts(g, plan);
  }
}

TEST(GlobalPlanner, StartInCollisionIsReported) {
  CostmapGrid g = freeGrid(50, 50);
  GlobalPlanner planner;
  const Pose2 start = centreOf(g, 10, 10), goal = centreOf(g, 40, 40);

  g.setCost(10, 10, cv::LETHAL_OBSTACLE);
  Plan plan = planner.plan(g, start, goal);
  EXPECT_EQ(plan.status, Plan::Status::kStartInCollision);
  EXPECT_TRUE(plan.poses.empty());
  EXPECT_FALSE(plan.usable());

  g.setCost(10, 10, cv::INSCRIBED_INFLATED_OBSTACLE);
  EXPECT_EQ(planner.plan(g, start, goal).status, Plan::Status::kStartInCollision);

  // Inflated but clear of the inscribed radius: the robot may plan its way out.
  g.setCost(10, 10, 200);
  plan = planner.plan(g, start, goal);
  EXPECT_EQ(plan.status, Plan::Status::kReachedGoal);

  EXPECT_EQ(planner.plan(g, {-1.0, 0.5, 0.0}, goal).status, Plan::Status::kStartOutsideGrid);
}

TEST(GlobalPlanner, BoxedInStartHasNoPath) {
  CostmapGrid g = freeGrid(50, 50);
  fill(g, 9, 9, 11, 11, cv::LETHAL_OBSTACLE);
  g.setCost(10, 10, cv::FREE_SPACE);
  GlobalPlanner planner;
  const Plan plan = planner.plan(g, centreOf(g, 10, 10), centreOf(g, 40, 40));
  EXPECT_EQ(plan.status, Plan::Status::kNoPath);
  ASSERT_EQ(plan.poses.size(), 1u);
  EXPECT_FALSE(plan.usable());
}

TEST(GlobalPlanner, StartAndGoalInOneCell) {
  const CostmapGrid g = freeGrid(20, 20);
  GlobalPlanner planner;
  const Plan plan = planner.plan(g, {0.51, 0.51, 0.0}, {0.52, 0.53, 1.0});
  ASSERT_EQ(plan.status, Plan::Status::kReachedGoal);
  ASSERT_EQ(plan.poses.size(), 2u);
  EXPECT_DOUBLE_EQ(plan.poses.back().yaw, 1.0);
  EXPECT_DOUBLE_EQ(plan.cost, 0.0);
}

TEST(GlobalPlanner, UnknownCellsAreCrossedOnlyWhenAllowed) {
  CostmapGrid g = freeGrid(100, 40);
  fill(g, 40, 0, 59, 39, cv::NO_INFORMATION);  // an unseen band across the whole window
  const Pose2 start = centreOf(g, 10, 20), goal = centreOf(g, 90, 20);

  GlobalPlannerConfig allow;
  allow.allow_unknown = true;
  GlobalPlanner through(allow);
  const Plan crossing = through.plan(g, start, goal);
  EXPECT_EQ(crossing.status, Plan::Status::kReachedGoal);
  // 60 free steps and 20 unknown ones, each of the latter as a cell of unknown_cost.
  EXPECT_NEAR(crossing.cost, 60 * 50.0 + 20 * (50.0 + 3.0 * allow.unknown_cost), 1e-2);

  GlobalPlannerConfig forbid;
  forbid.allow_unknown = false;
  GlobalPlanner around(forbid);
  const Plan stopped = around.plan(g, start, goal);
  EXPECT_EQ(stopped.status, Plan::Status::kGoalUnreachable);
  EXPECT_EQ(cellOf(g, stopped.poses.back()), std::make_pair(39u, 20u));
  expectRespectsCosts(g, stopped, cv::NO_INFORMATION);
}

TEST(GlobalPlanner, UnknownStartCellIsNotACollision) {
  CostmapGrid g = freeGrid(40, 40);
  g.setCost(5, 5, cv::NO_INFORMATION);  // unseen under the robot, e.g. just after start-up
  GlobalPlannerConfig config;
  config.allow_unknown = false;
  GlobalPlanner planner(config);
  EXPECT_EQ(planner.plan(g, centreOf(g, 5, 5), centreOf(g, 30, 30)).status, Plan::Status::kReachedGoal);
}

// A wall with two gaps: a short one straight ahead through costly (200) cells and a free one far
// to the side. cost_factor decides which is cheaper.
TEST(GlobalPlanner, CostFactorTradesLengthForLowCost) {
  CostmapGrid g = freeGrid(100, 60);
  fill(g, 45, 0, 54, 59, cv::LETHAL_OBSTACLE);
  fill(g, 45, 8, 54, 12, 200);
  fill(g, 45, 38, 54, 42, cv::FREE_SPACE);
  const Pose2 start = centreOf(g, 10, 10), goal = centreOf(g, 90, 10);
  auto throughCostly = [&](const Plan& plan) {
    for (const Pose2& p : plan.poses) {
      const auto c = cellOf(g, p);
      if (g.cost(c.first, c.second) == 200) return true;
    }
    return false;
  };

  GlobalPlanner cost_aware;  // cost_factor 3: each costly step costs 650, 13x a free one
  const Plan detour = cost_aware.plan(g, start, goal);
  ASSERT_EQ(detour.status, Plan::Status::kReachedGoal);
  EXPECT_FALSE(throughCostly(detour));
  EXPECT_GT(pathLength(detour), 5.0);  // the straight line is 4 m
  expectRespectsCosts(g, detour);

  GlobalPlannerConfig cheap_costs;
  cheap_costs.cost_factor = 0.1;  // a costly step costs 70: the short way wins
  GlobalPlanner shortest(cheap_costs);
  const Plan straight = shortest.plan(g, start, goal);
  ASSERT_EQ(straight.status, Plan::Status::kReachedGoal);
  EXPECT_TRUE(throughCostly(straight));
  EXPECT_NEAR(pathLength(straight), 4.0, 1e-9);
}

TEST(GlobalPlanner, KeepsAwayFromAnInflatedObstacle) {
  // An obstacle 0.3 m above the straight line: its inflation (costmap_2d's decay, inscribed
  // radius 0.2 m) costs the line's cells ~150, so the cheapest path swings away below it.
  CostmapGrid g = freeGrid(100, 60);
  for (unsigned y = 0; y < 60; ++y)
    for (unsigned x = 0; x < 100; ++x) {
      const double d = std::hypot(double(x) - 50.0, double(y) - 36.0) * kRes;
      if (d < 0.05) g.setCost(x, y, cv::LETHAL_OBSTACLE);
      else if (d <= 0.2) g.setCost(x, y, cv::INSCRIBED_INFLATED_OBSTACLE);
      else g.setCost(x, y, std::uint8_t(std::lround(252.0 * std::exp(-5.0 * (d - 0.2)))));
    }
  GlobalPlanner planner;
  const Plan plan = planner.plan(g, centreOf(g, 5, 30), centreOf(g, 95, 30));
  ASSERT_EQ(plan.status, Plan::Status::kReachedGoal);
  expectRespectsCosts(g, plan);
  double lowest = 1e9, highest = -1e9;
  for (const Pose2& p : plan.poses) lowest = std::min(lowest, p.y), highest = std::max(highest, p.y);
  EXPECT_LT(lowest, 28 * kRes) << "the path should swing below the line, away from the obstacle";
  EXPECT_LT(highest, 31 * kRes) << "and never towards it";
}

TEST(GlobalPlanner, ReusesItsBuffersAcrossGridSizes) {
  GlobalPlanner planner;
  const CostmapGrid big = freeGrid(120, 80), small = freeGrid(15, 25);
  EXPECT_EQ(planner.plan(big, centreOf(big, 1, 1), centreOf(big, 110, 70)).status, Plan::Status::kReachedGoal);
  const Plan plan = planner.plan(small, centreOf(small, 1, 1), centreOf(small, 14, 24));
  ASSERT_EQ(plan.status, Plan::Status::kReachedGoal);
  EXPECT_EQ(plan.poses.size(), 24u);  // the start, then 13 diagonal and 10 straight steps
  EXPECT_EQ(planner.plan(big, centreOf(big, 1, 1), centreOf(big, 110, 70)).status, Plan::Status::kReachedGoal);
}

TEST(GlobalPlanner, PlansOnA200x200RollingWindowWithClutter) {
  // 10 m at 0.05 m, the size the nodelet uses; the time is recorded, not asserted.
  CostmapGrid g(200, 200, kRes, -5.0, -5.0, cv::FREE_SPACE);
  std::mt19937 rng(7);
  std::uniform_int_distribution<unsigned> cell(0, 199);
  for (int i = 0; i < 300; ++i) {
    const unsigned x = cell(rng), y = cell(rng);
    for (unsigned yy = (y >= 3 ? y - 3 : 0); yy <= std::min(199u, y + 3); ++yy)
      for (unsigned xx = (x >= 3 ? x - 3 : 0); xx <= std::min(199u, x + 3); ++xx)
        g.setCost(xx, yy, (xx == x && yy == y) ? cv::LETHAL_OBSTACLE : cv::INSCRIBED_INFLATED_OBSTACLE);
  }
  fill(g, 95, 95, 104, 104, cv::FREE_SPACE);  // room for the robot at the centre
  GlobalPlanner planner;
  planner.plan(g, {0.0, 0.0, 0.0}, {20.0, 7.0, 0.0});  // sizes the buffers, as the first cycle does
  const auto t0 = std::chrono::steady_clock::now();
  const Plan plan = planner.plan(g, {0.0, 0.0, 0.0}, {20.0, 7.0, 0.0});  // goal far outside: searches all
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ::testing::Test::RecordProperty("plan_ms", std::to_string(ms));
  std::cout << "200x200 plan: " << ms << " ms, " << plan.poses.size() << " poses\n";
  ASSERT_TRUE(plan.usable()) << statusName(plan.status);
  expectRespectsCosts(g, plan);
}

TEST(GlobalPlanner, RejectsBadConfigNamingTheParameter) {
  auto message = [](GlobalPlannerConfig c) {
    try {
      GlobalPlanner p(c);
    } catch (const std::invalid_argument& e) { return std::string(e.what()); }
    return std::string("no exception");
  };
  GlobalPlannerConfig c;
  c.lethal_cost = 0;
  EXPECT_NE(message(c).find("lethal_cost"), std::string::npos);
  c = {};
  c.lethal_cost = 255;
  EXPECT_NE(message(c).find("lethal_cost"), std::string::npos);
  c = {};
  c.neutral_cost = -1.0;
  EXPECT_NE(message(c).find("neutral_cost"), std::string::npos);
  c = {};
  c.cost_factor = -0.5;
  EXPECT_NE(message(c).find("cost_factor"), std::string::npos);
  c = {};
  c.unknown_cost = 253.0;
  EXPECT_NE(message(c).find("unknown_cost"), std::string::npos);
  c = {};
  c.min_exit_distance = -0.1;
  EXPECT_NE(message(c).find("min_exit_distance"), std::string::npos);
}
