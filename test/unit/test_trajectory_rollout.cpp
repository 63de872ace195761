#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>

#include "footpath_nav/costmap/cost_values.h"
#include "footpath_nav/costmap/costmap_grid.h"
#include "footpath_nav/costmap/footprint.h"
#include "footpath_nav/planning/global_planner.h"
#include "footpath_nav/planning/trajectory_rollout.h"

using footpath_nav::costmap::CostmapGrid;
using footpath_nav::costmap::Polygon;
using footpath_nav::planning::Command;
using footpath_nav::planning::GlobalPlanner;
using footpath_nav::planning::Path;
using footpath_nav::planning::Plan;
using footpath_nav::planning::Pose2;
using footpath_nav::planning::TrajectoryRollout;
using footpath_nav::planning::TrajectoryRolloutConfig;
using footpath_nav::planning::Twist2;
namespace cv = footpath_nav::costmap;

namespace {

constexpr double kRes = 0.05;

// Jackal's footprint from jackal_navigation's costmap_common_params.yaml.
Polygon jackalFootprint() {
  return cv::parseFootprint("[[-0.21, -0.165], [-0.21, 0.165], [0.21, 0.165], [0.21, -0.165]]");
}

// 6 m x 6 m around the robot at the world origin, as the rolling window puts it.
CostmapGrid freeWindow() { return CostmapGrid(120, 120, kRes, -3.0, -3.0, cv::FREE_SPACE); }

// Marks the cells whose centres satisfy `inside` lethal, then inflates them as costmap_2d does:
// 253 within the inscribed radius, 252 * exp(-k (d - r)) decaying beyond, up to 1 m.
template <class Inside>
void addObstacle(CostmapGrid& g, Inside inside, double inscribed_radius = 0.165, double k = 5.0) {
  std::vector<std::pair<double, double>> lethal;
  for (unsigned y = 0; y < g.sizeY(); ++y)
    for (unsigned x = 0; x < g.sizeX(); ++x) {
      double wx, wy;
      g.mapToWorld(x, y, wx, wy);
      if (inside(wx, wy)) g.setCost(x, y, cv::LETHAL_OBSTACLE), lethal.emplace_back(wx, wy);
    }
  for (unsigned y = 0; y < g.sizeY(); ++y)
    for (unsigned x = 0; x < g.sizeX(); ++x) {
      if (g.cost(x, y) == cv::LETHAL_OBSTACLE) continue;
      double wx, wy;
      g.mapToWorld(x, y, wx, wy);
      double d = 1e9;
      for (const auto& o : lethal) d = std::min(d, std::hypot(wx - o.first, wy - o.second));
      std::uint8_t c = 0;
      if (d <= inscribed_radius) c = cv::INSCRIBED_INFLATED_OBSTACLE;
      else if (d <= 1.0) c = std::uint8_t(std::lround(252.0 * std::exp(-k * (d - inscribed_radius))));
      g.setCost(x, y, std::max(g.cost(x, y), c));
    }
}

// Points every 5 cm along a polyline.
Path polyline(const std::vector<std::pair<double, double>>& corners) {
  Path path;
  for (std::size_t i = 0; i + 1 < corners.size(); ++i) {
    const double dx = corners[i + 1].first - corners[i].first, dy = corners[i + 1].second - corners[i].second;
    const int n = std::max(1, int(std::ceil(std::hypot(dx, dy) / 0.05)));
    for (int k = 0; k < n; ++k)
      path.push_back({corners[i].first + dx * k / n, corners[i].second + dy * k / n, std::atan2(dy, dx)});
  }
  path.push_back({corners.back().first, corners.back().second, path.empty() ? 0.0 : path.back().yaw});
  return path;
}

// Written independently of the rollout: the footprint on a lethal cell, or its centre on an
// inscribed one, anywhere along the trajectory.
bool collides(const CostmapGrid& g, const Polygon& footprint, const Path& trajectory) {
  for (const Pose2& p : trajectory) {
    unsigned mx, my;
    if (!g.worldToMap(p.x, p.y, mx, my) || g.cost(mx, my) >= cv::INSCRIBED_INFLATED_OBSTACLE) return true;
    for (const auto& c : cv::footprintCells(g, cv::placeFootprint(footprint, p.x, p.y, p.yaw)))
      if (g.cost(c.first, c.second) == cv::LETHAL_OBSTACLE) return true;
  }
  return false;
}

// `g` with the cells whose centres satisfy `unseen` unknown (no sensor has seen them).
template <class Inside>
CostmapGrid withUnseen(const CostmapGrid& g, Inside unseen) {
  CostmapGrid out = g;
  for (unsigned y = 0; y < out.sizeY(); ++y)
    for (unsigned x = 0; x < out.sizeX(); ++x) {
      double wx, wy;
      out.mapToWorld(x, y, wx, wy);
      if (unseen(wx, wy)) out.setCost(x, y, cv::NO_INFORMATION);
    }
  return out;
}

// One control period of the commanded velocity, as the base would drive it.
Pose2 drive(const Pose2& p, const Twist2& v, double dt) {
  const double yaw = p.yaw + v.angular * dt;
  if (std::abs(v.angular) < 1e-9)
    return {p.x + v.linear * dt * std::cos(p.yaw), p.y + v.linear * dt * std::sin(p.yaw), yaw};
  return {p.x + v.linear / v.angular * (std::sin(yaw) - std::sin(p.yaw)),
          p.y - v.linear / v.angular * (std::cos(yaw) - std::cos(p.yaw)), std::atan2(std::sin(yaw), std::cos(yaw))};
}

}  // namespace

TEST(TrajectoryRollout, DrivesStraightAlongAStraightPath) {
  const CostmapGrid g = freeWindow();
  TrajectoryRollout rollout;
  const Command cmd = rollout.compute(g, jackalFootprint(), {0.0, 0.0, 0.0}, {0.3, 0.0}, polyline({{0, 0}, {2.5, 0}}));

  ASSERT_EQ(cmd.status, Command::Status::kFollowing) << statusName(cmd.status);
  EXPECT_TRUE(cmd.moving());
  EXPECT_NEAR(cmd.velocity.linear, rollout.config().max_vel_x, 1e-9);  // nothing in the way: full speed
  EXPECT_NEAR(cmd.velocity.angular, 0.0, 1e-9);
  ASSERT_GE(cmd.trajectory.size(), 2u);
  EXPECT_DOUBLE_EQ(cmd.trajectory.front().x, 0.0);  // starts at the robot
  EXPECT_NEAR(cmd.trajectory.back().x, 0.5 * rollout.config().sim_time, 1e-9);
  EXPECT_NEAR(cmd.trajectory.back().y, 0.0, 1e-9);
  EXPECT_FALSE(collides(g, jackalFootprint(), cmd.trajectory));
}

TEST(TrajectoryRollout, TurnsTowardsAPathThatBends) {
  const CostmapGrid g = freeWindow();
  TrajectoryRollout rollout;
  // A quarter circle of 1 m radius, starting at the robot and curving left (then its mirror).
  Path left, right;
  for (int i = 0; i <= 40; ++i) {
    const double t = M_PI / 2 * i / 40;
    left.push_back({std::sin(t), 1.0 - std::cos(t), t});
    right.push_back({std::sin(t), std::cos(t) - 1.0, -t});
  }
  const Command to_left = rollout.compute(g, jackalFootprint(), {0, 0, 0}, {0.3, 0.0}, left);
  ASSERT_EQ(to_left.status, Command::Status::kFollowing) << statusName(to_left.status);
  EXPECT_GT(to_left.velocity.linear, 0.0);
  EXPECT_GT(to_left.velocity.angular, 0.1);
  EXPECT_GT(to_left.trajectory.back().y, 0.05);

  const Command to_right = rollout.compute(g, jackalFootprint(), {0, 0, 0}, {0.3, 0.0}, right);
  ASSERT_EQ(to_right.status, Command::Status::kFollowing);
  EXPECT_NEAR(to_right.velocity.angular, -to_left.velocity.angular, 1e-9);
  EXPECT_NEAR(to_right.velocity.linear, to_left.velocity.linear, 1e-9);
}

TEST(TrajectoryRollout, SlowsRatherThanDriveIntoAWallAcrossThePath) {
  CostmapGrid g = freeWindow();
  addObstacle(g, [](double x, double) { return x > 0.8 && x < 0.9; });  // a wall right across
  TrajectoryRollout rollout;
  const Polygon fp = jackalFootprint();
  const Command cmd = rollout.compute(g, fp, {0, 0, 0}, {0.5, 0.0}, polyline({{0, 0}, {2.5, 0}}));

  ASSERT_EQ(cmd.status, Command::Status::kFollowing) << statusName(cmd.status);
  EXPECT_LT(cmd.velocity.linear, rollout.config().max_vel_x);
  EXPECT_FALSE(collides(g, fp, cmd.trajectory));
  // Full speed would have: the rollout did not just happen to miss it.
  EXPECT_TRUE(collides(g, fp, rollout.simulate({0, 0, 0}, {0.5, 0.0})));
}

TEST(TrajectoryRollout, SteersAroundAnObstacleOnThePath) {
  CostmapGrid g = freeWindow();
  addObstacle(g, [](double x, double y) { return std::hypot(x - 0.75, y - 0.05) < 0.1; });
  TrajectoryRollout rollout;
  const Polygon fp = jackalFootprint();
  const Path path = polyline({{0, 0}, {2.5, 0}});
  Command cmd = rollout.compute(g, fp, {0, 0, 0}, {0.5, 0.0}, path);
  ASSERT_EQ(cmd.status, Command::Status::kFollowing) << statusName(cmd.status);
  EXPECT_FALSE(collides(g, fp, cmd.trajectory));
  EXPECT_TRUE(cmd.velocity.linear < 0.5 || std::abs(cmd.velocity.angular) > 0.0) << "must not hold course into it";

  // Every command of a closed loop along the path is collision-free, and the robot gets past.
  Pose2 pose{0, 0, 0};
  Twist2 velocity{0.5, 0.0};
  for (int step = 0; step < 100 && !rollout.goalReached(pose, path.back()); ++step) {
    cmd = rollout.compute(g, fp, pose, velocity, path);
    ASSERT_TRUE(cmd.moving()) << "step " << step << ": " << statusName(cmd.status);
    ASSERT_FALSE(collides(g, fp, cmd.trajectory)) << "step " << step;
    velocity = cmd.velocity;
    pose = drive(pose, velocity, 1.0 / rollout.config().controller_frequency);
    ASSERT_FALSE(collides(g, fp, {pose})) << "the robot hit the obstacle at step " << step;
  }
  EXPECT_TRUE(rollout.goalReached(pose, path.back())) << "stuck at (" << pose.x << ", " << pose.y << ")";
}

TEST(TrajectoryRollout, RotatesInPlaceWhenThePathIsBehindOrAside) {
  const CostmapGrid g = freeWindow();
  TrajectoryRollout rollout;
  const double min_turn = rollout.config().min_in_place_vel_theta;

  const Command behind = rollout.compute(g, jackalFootprint(), {0, 0, 0}, {0, 0}, polyline({{0, 0}, {-2.5, 0}}));
  ASSERT_EQ(behind.status, Command::Status::kRotatingToPath) << statusName(behind.status);
  EXPECT_EQ(behind.velocity.linear, 0.0);
  EXPECT_GE(std::abs(behind.velocity.angular), min_turn);
  EXPECT_NEAR(behind.trajectory.back().x, 0.0, 1e-9);  // turns on the spot

  const Command left = rollout.compute(g, jackalFootprint(), {0, 0, 0}, {0, 0}, polyline({{0, 0}, {0.3, 2.5}}));
  ASSERT_EQ(left.status, Command::Status::kRotatingToPath);
  EXPECT_EQ(left.velocity.linear, 0.0);
  EXPECT_GE(left.velocity.angular, min_turn);

  const Command right = rollout.compute(g, jackalFootprint(), {0, 0, 0}, {0, 0}, polyline({{0, 0}, {0.3, -2.5}}));
  ASSERT_EQ(right.status, Command::Status::kRotatingToPath);
  EXPECT_LE(right.velocity.angular, -min_turn);

  // Nearly behind and already turning: keeps turning the same way rather than flip.
  const Command keep = rollout.compute(g, jackalFootprint(), {0, 0, 0}, {0, -0.5}, polyline({{0, 0}, {-2.5, 0.05}}));
  ASSERT_EQ(keep.status, Command::Status::kRotatingToPath);
  EXPECT_LT(keep.velocity.angular, 0.0);

  // 45 degrees off is not far enough to stop: it drives and turns.
  const Command ahead = rollout.compute(g, jackalFootprint(), {0, 0, 0}, {0, 0}, polyline({{0, 0}, {1.5, 1.5}}));
  ASSERT_EQ(ahead.status, Command::Status::kFollowing);
  EXPECT_GT(ahead.velocity.linear, 0.0);
  EXPECT_GT(ahead.velocity.angular, 0.0);
}

TEST(TrajectoryRollout, ClosedLoopTurnsAroundThenFollowsAPathBehind) {
  const CostmapGrid g = freeWindow();
  TrajectoryRollout rollout;
  const Path path = polyline({{0, 0}, {-2.0, 0}});
  Pose2 pose{0, 0, 0};
  Twist2 velocity;
  bool drove_before_facing = false;
  int step = 0;
  for (; step < 200 && !rollout.goalReached(pose, path.back()); ++step) {
    const Command cmd = rollout.compute(g, jackalFootprint(), pose, velocity, path);
    ASSERT_TRUE(cmd.moving()) << statusName(cmd.status);
    if (std::abs(std::atan2(std::sin(M_PI - pose.yaw), std::cos(M_PI - pose.yaw))) > M_PI / 3 + 0.1 &&
        cmd.velocity.linear > 0.0)
      drove_before_facing = true;
    velocity = cmd.velocity;
    pose = drive(pose, velocity, 1.0 / rollout.config().controller_frequency);
  }
  EXPECT_TRUE(rollout.goalReached(pose, path.back())) << "at (" << pose.x << ", " << pose.y << ") after " << step;
  EXPECT_FALSE(drove_before_facing) << "the camera must face the way before the robot drives";
}

TEST(TrajectoryRollout, RespectsVelocityAndAccelerationLimits) {
  TrajectoryRolloutConfig config;
  config.acc_lim_x = 1.0;  // 0.1 m/s per 10 Hz period
  config.acc_lim_theta = 2.0;  // 0.2 rad/s per period
  TrajectoryRollout rollout(config);
  const double dv = config.acc_lim_x / config.controller_frequency;
  const double dw = config.acc_lim_theta / config.controller_frequency;
  CostmapGrid g = freeWindow();
  addObstacle(g, [](double x, double y) { return std::hypot(x - 1.2, y + 0.3) < 0.15; });
  const std::vector<Path> paths = {polyline({{0, 0}, {2.5, 0}}), polyline({{0, 0}, {1.0, 0.0}, {1.0, 2.0}}),
                                   polyline({{0, 0}, {-2.0, 0.5}}), polyline({{0, 0}, {1.5, -1.5}})};
  int checked = 0;
  for (const Path& path : paths)
    for (double v0 : {0.0, 0.2, 0.45, 0.5})
      for (double w0 : {-1.0, -0.5, 0.0, 0.3, 1.0}) {
        const Command cmd = rollout.compute(g, jackalFootprint(), {0, 0, 0}, {v0, w0}, path);
        if (!cmd.moving()) continue;
        ++checked;
        EXPECT_LE(std::abs(cmd.velocity.linear - v0), dv + 1e-9) << "v0 " << v0 << " w0 " << w0;
        EXPECT_LE(std::abs(cmd.velocity.angular - w0), dw + 1e-9) << "v0 " << v0 << " w0 " << w0;
        EXPECT_GE(cmd.velocity.linear, config.min_vel_x);  // never reverses
        EXPECT_LE(cmd.velocity.linear, config.max_vel_x);
        EXPECT_LE(std::abs(cmd.velocity.angular), config.max_vel_theta);
      }
  EXPECT_GT(checked, 60);
}

TEST(TrajectoryRollout, ReportsFailureWhenBoxedIn) {
  // Walls one cell clear of the footprint all round: any move of the slowest sample, forward or
  // turning in place, puts the footprint on them.
  CostmapGrid g = freeWindow();
  for (unsigned y = 0; y < g.sizeY(); ++y)
    for (unsigned x = 0; x < g.sizeX(); ++x) {
      double wx, wy;
      g.mapToWorld(x, y, wx, wy);
      const bool side = std::abs(std::abs(wy) - 0.225) < 1e-6 && std::abs(wx) < 0.3;
      const bool end = std::abs(std::abs(wx) - 0.275) < 1e-6 && std::abs(wy) < 0.25;
      if (side || end) g.setCost(x, y, cv::LETHAL_OBSTACLE);
    }
  TrajectoryRollout rollout;
  const Polygon fp = jackalFootprint();
  ASSERT_FALSE(collides(g, fp, {{0, 0, 0}})) << "the robot itself must fit";

  for (const Path& path : {polyline({{0, 0}, {2.5, 0}}), polyline({{0, 0}, {-2.5, 0}})}) {
    const Command cmd = rollout.compute(g, fp, {0, 0, 0}, {0, 0}, path);
    EXPECT_EQ(cmd.status, Command::Status::kNoValidTrajectory) << statusName(cmd.status);
    EXPECT_FALSE(cmd.moving());
    EXPECT_EQ(cmd.velocity.linear, 0.0);
    EXPECT_EQ(cmd.velocity.angular, 0.0);
    EXPECT_TRUE(cmd.trajectory.empty());
  }
}

TEST(TrajectoryRollout, TrajectoryCostFlagsCollisionsAndLeavingTheWindow) {
  CostmapGrid g = freeWindow();
  TrajectoryRollout rollout;
  const Polygon fp = jackalFootprint();
  g.setCost(60, 60, 100);  // under the robot's footprint at the origin
  EXPECT_DOUBLE_EQ(rollout.trajectoryCost(g, fp, {{0, 0, 0}}), 100.0);

  // The footprint may overlap inscribed cells, as long as the centre is not on one.
  g.setCost(63, 60, cv::INSCRIBED_INFLATED_OBSTACLE);  // 0.15..0.2 m ahead, under the front
  EXPECT_DOUBLE_EQ(rollout.trajectoryCost(g, fp, {{0, 0, 0}}), 253.0);
  EXPECT_LT(rollout.trajectoryCost(g, fp, {{0.16, 0.01, 0}}), 0.0);
  g.setCost(63, 60, cv::LETHAL_OBSTACLE);
  EXPECT_LT(rollout.trajectoryCost(g, fp, {{0, 0, 0}}), 0.0);
  g.setCost(63, 60, cv::FREE_SPACE);

  EXPECT_LT(rollout.trajectoryCost(g, fp, rollout.simulate({2.9, 0, 0}, {0.5, 0})), 0.0) << "leaves the window";

  // Unknown cells block only when configured so.
  g.setCost(62, 61, cv::NO_INFORMATION);
  EXPECT_DOUBLE_EQ(rollout.trajectoryCost(g, fp, {{0, 0, 0}}), 100.0);
  TrajectoryRolloutConfig strict;
  strict.unknown_is_lethal = true;
  EXPECT_LT(TrajectoryRollout(strict).trajectoryCost(g, fp, {{0, 0, 0}}), 0.0);
}

TEST(TrajectoryRollout, SimulatesArcsAtSimGranularity) {
  TrajectoryRollout rollout;
  const Path straight = rollout.simulate({1.0, 2.0, M_PI / 2}, {0.5, 0.0});
  EXPECT_EQ(straight.size(), 16u);  // 0.75 m in 0.05 m steps, plus the start
  EXPECT_NEAR(straight.back().x, 1.0, 1e-9);
  EXPECT_NEAR(straight.back().y, 2.75, 1e-9);

  const Path arc = rollout.simulate({0, 0, 0}, {0.5, 1.0});  // radius 0.5 m, 1.5 rad
  for (const Pose2& p : arc) EXPECT_NEAR(std::hypot(p.x, p.y - 0.5), 0.5, 1e-9);
  EXPECT_NEAR(arc.back().yaw, 1.5, 1e-9);

  const Path spin = rollout.simulate({0, 0, 0}, {0.0, 1.0});
  EXPECT_EQ(spin.size(), 16u);  // 1.5 rad in 0.1 rad steps, plus the start
  EXPECT_NEAR(spin.back().x, 0.0, 1e-12);
}

TEST(TrajectoryRollout, GoalReachedByXyAndOptionalYawTolerance) {
  TrajectoryRollout any_yaw;  // defaults: 0.25 m, any yaw
  const Pose2 goal{1.0, 1.0, 0.0};
  EXPECT_TRUE(any_yaw.goalReached({1.2, 1.0, M_PI}, goal));
  EXPECT_TRUE(any_yaw.goalReached({1.0, 1.0, -3.0}, goal));
  EXPECT_FALSE(any_yaw.goalReached({1.2, 1.2, 0.0}, goal));  // 0.28 m off

  TrajectoryRolloutConfig config;
  config.yaw_goal_tolerance = 0.2;
  TrajectoryRollout with_yaw(config);
  EXPECT_TRUE(with_yaw.goalReached({1.1, 1.0, 0.15}, goal));
  EXPECT_FALSE(with_yaw.goalReached({1.1, 1.0, 0.5}, goal));
  EXPECT_TRUE(with_yaw.goalReached({1.0, 1.0, -M_PI + 0.05}, {1.0, 1.0, M_PI - 0.05}));  // across +-pi
}

TEST(TrajectoryRollout, StopsAtTheGoalOrTurnsToItsYaw) {
  const CostmapGrid g = freeWindow();
  const Path path = polyline({{-1.0, 0}, {0.1, 0}});
  const Command stop = TrajectoryRollout().compute(g, jackalFootprint(), {0, 0, 2.0}, {0.2, 0.1}, path);
  EXPECT_EQ(stop.status, Command::Status::kGoalReached);
  EXPECT_EQ(stop.velocity.linear, 0.0);
  EXPECT_EQ(stop.velocity.angular, 0.0);

  TrajectoryRolloutConfig config;
  config.yaw_goal_tolerance = 0.1;
  const Command turn = TrajectoryRollout(config).compute(g, jackalFootprint(), {0, 0, 1.0}, {0, 0}, path);
  ASSERT_EQ(turn.status, Command::Status::kRotatingToGoalYaw);  // the goal's yaw is 0: turn right
  EXPECT_EQ(turn.velocity.linear, 0.0);
  EXPECT_LE(turn.velocity.angular, -config.min_in_place_vel_theta);
}

TEST(TrajectoryRollout, UsesOnlyThePathInsideTheWindow) {
  // A path that runs ahead and then far out of the window and back: the local goal is where it
  // leaves, straight ahead, so the robot drives straight.
  const CostmapGrid g = freeWindow();
  const Path path = polyline({{-1.0, 0}, {0, 0}, {2.5, 0}, {10.0, 0}, {10.0, 10.0}, {-10.0, 10.0}});
  const Command cmd = TrajectoryRollout().compute(g, jackalFootprint(), {0.02, 0.0, 0.0}, {0.5, 0}, path);
  ASSERT_EQ(cmd.status, Command::Status::kFollowing);
  EXPECT_NEAR(cmd.velocity.angular, 0.0, 1e-9);
  EXPECT_GT(cmd.velocity.linear, 0.4);
}

TEST(TrajectoryRollout, EmptyPathIsReported) {
  const Command cmd = TrajectoryRollout().compute(freeWindow(), jackalFootprint(), {0, 0, 0}, {0.3, 0.1}, {});
  EXPECT_EQ(cmd.status, Command::Status::kEmptyPath);
  EXPECT_FALSE(cmd.moving());
  EXPECT_EQ(cmd.velocity.linear, 0.0);
}

TEST(TrajectoryRollout, FollowsTheGlobalPlannersPathAroundAnObstacle) {
  // The two cores together, as the nodelets will run them: plan once, then control in a loop.
  CostmapGrid g = freeWindow();
  addObstacle(g, [](double x, double y) { return x > 0.4 && x < 0.7 && y > -0.4 && y < 0.5; });
  const Polygon fp = jackalFootprint();
  GlobalPlanner planner;
  const Plan plan = planner.plan(g, {-1.5, 0.0, 0.0}, {2.0, 0.0, 0.0});
  ASSERT_EQ(plan.status, Plan::Status::kReachedGoal);
  TrajectoryRollout rollout;
  Pose2 pose{-1.5, 0.0, 0.0};
  Twist2 velocity;
  int step = 0;
  for (; step < 300 && !rollout.goalReached(pose, plan.poses.back()); ++step) {
    const Command cmd = rollout.compute(g, fp, pose, velocity, plan.poses);
    ASSERT_TRUE(cmd.moving()) << "step " << step << ": " << statusName(cmd.status);
    velocity = cmd.velocity;
    pose = drive(pose, velocity, 1.0 / rollout.config().controller_frequency);
    ASSERT_FALSE(collides(g, fp, {pose})) << "hit at (" << pose.x << ", " << pose.y << ") step " << step;
  }
  EXPECT_TRUE(rollout.goalReached(pose, plan.poses.back())) << "at (" << pose.x << ", " << pose.y << ")";
}

TEST(TrajectoryRollout, RejectsBadConfigNamingTheParameter) {
  auto message = [](TrajectoryRolloutConfig c) {
    try {
      TrajectoryRollout r(c);
    } catch (const std::invalid_argument& e) { return std::string(e.what()); }
    return std::string("no exception");
  };
  TrajectoryRolloutConfig c;
  c.max_vel_x = 0.0;
  EXPECT_NE(message(c).find("max_vel_x"), std::string::npos);
  c = {};
  c.min_vel_x = 1.0;
  EXPECT_NE(message(c).find("min_vel_x"), std::string::npos);
  c = {};
  c.escape_vel = 0.1;
  EXPECT_NE(message(c).find("escape_vel"), std::string::npos);
  c = {};
  c.min_vel_x = -0.1;  // reversing is escape_vel's
  EXPECT_NE(message(c).find("min_vel_x"), std::string::npos);
  c = {};
  c.min_in_place_vel_theta = 2.0;
  EXPECT_NE(message(c).find("min_in_place_vel_theta"), std::string::npos);
  c = {};
  c.acc_lim_theta = 0.0;
  EXPECT_NE(message(c).find("acc_lim_theta"), std::string::npos);
  c = {};
  c.vx_samples = 0;
  EXPECT_NE(message(c).find("vx_samples"), std::string::npos);
  c = {};
  c.controller_frequency = -1.0;
  EXPECT_NE(message(c).find("controller_frequency"), std::string::npos);
  c = {};
  c.sim_granularity = 0.0;
  EXPECT_NE(message(c).find("sim_granularity"), std::string::npos);
}

// trajectoryCost() walks the footprint's cells its own faster way: it must find exactly the cells
// costmap::footprintCells() lists, for any footprint shape and pose.
TEST(TrajectoryRollout, FootprintCostMatchesFootprintCells) {
  CostmapGrid g(80, 80, kRes, -2.0, -2.0, cv::FREE_SPACE);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> cost(0, 252);
  for (auto& c : g.cells()) c = std::uint8_t(cost(rng));
  const std::vector<Polygon> footprints = {
      jackalFootprint(), cv::padFootprint(jackalFootprint(), 0.1), cv::circleFootprint(0.25),
      cv::parseFootprint("[[-0.3, -0.2], [0.3, -0.2], [0.3, 0.0], [0.0, 0.0], [0.0, 0.2], [-0.3, 0.2]]"),  // an L
      cv::parseFootprint("[[0.0, 0.0], [0.05, 0.0], [0.05, 0.05], [0.0, 0.05]]")};  // exactly one cell's size
  TrajectoryRollout rollout;
  std::uniform_real_distribution<double> where(-1.0, 1.0), yaw(-M_PI, M_PI);
  std::uniform_int_distribution<int> grid_step(-20, 20);
  int compared = 0;
  for (const Polygon& fp : footprints)
    for (int i = 0; i < 400; ++i) {
      // Half the poses on cell boundaries and at right angles, where edges pass exactly half a
      // cell from cell centres.
      const bool aligned = i % 2 == 0;
      const Pose2 p = aligned ? Pose2{grid_step(rng) * 0.025, grid_step(rng) * 0.025, M_PI / 2 * (i % 4)}
                              : Pose2{where(rng), where(rng), yaw(rng)};
      unsigned mx, my;
      ASSERT_TRUE(g.worldToMap(p.x, p.y, mx, my));
      double expected = 0.0;
      for (const auto& c : cv::footprintCells(g, cv::placeFootprint(fp, p.x, p.y, p.yaw)))
        expected = std::max(expected, double(g.cost(c.first, c.second)));
      const std::uint8_t centre = g.cost(mx, my);
      if (centre >= cv::INSCRIBED_INFLATED_OBSTACLE) continue;
      EXPECT_DOUBLE_EQ(rollout.trajectoryCost(g, fp, {p}), expected) << "pose " << p.x << ", " << p.y << ", " << p.yaw;
      ++compared;
    }
  EXPECT_GT(compared, 1900);

  // And it sees a single lethal cell wherever footprintCells puts one.
  for (const Polygon& fp : footprints)
    for (int i = 0; i < 200; ++i) {
      CostmapGrid free = CostmapGrid(80, 80, kRes, -2.0, -2.0, cv::FREE_SPACE);
      const Pose2 p = i % 2 ? Pose2{where(rng), where(rng), yaw(rng)}
                            : Pose2{grid_step(rng) * 0.025, grid_step(rng) * 0.025, M_PI / 2 * (i % 4)};
      const auto cells = cv::footprintCells(free, cv::placeFootprint(fp, p.x, p.y, p.yaw));
      const auto& c = cells[std::size_t(i) % cells.size()];
      free.setCost(c.first, c.second, cv::LETHAL_OBSTACLE);
      EXPECT_LT(rollout.trajectoryCost(free, fp, {p}), 0.0) << "pose " << p.x << ", " << p.y << ", " << p.yaw;
      free.setCost(c.first, c.second, cv::FREE_SPACE);
      // Lethal just outside the footprint's cells is not a collision.
      for (int dx = -3; dx <= 3; ++dx) {
        const int x = int(c.first) + dx;
        if (x < 0 || x >= 80) continue;
        bool listed = false;
        for (const auto& o : cells) listed = listed || (int(o.first) == x && o.second == c.second);
        if (listed) continue;
        free.setCost(unsigned(x), c.second, cv::LETHAL_OBSTACLE);
        unsigned mx, my;
        free.worldToMap(p.x, p.y, mx, my);
        if (free.cost(mx, my) != cv::LETHAL_OBSTACLE) {
          EXPECT_GE(rollout.trajectoryCost(free, fp, {p}), 0.0) << "pose " << p.x << ", " << p.y << ", cell " << x;
        }
        free.setCost(unsigned(x), c.second, cv::FREE_SPACE);
      }
    }
}

// ---- walkers (moving obstacles the costmap tracked)

namespace {
using footpath_nav::planning::MovingDisc;

// Distance from a walker's disc to the footprint placed at `pose` (negative: overlapping),
// written independently of the rollout: sampled along the footprint's outline.
double gap(const Polygon& footprint, const Pose2& pose, double wx, double wy, double r) {
  const auto placed = cv::placeFootprint(footprint, pose.x, pose.y, pose.yaw);
  double d = 1e9;
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const auto& a = placed[i];
    const auto& b = placed[(i + 1) % placed.size()];
    for (int k = 0; k <= 50; ++k)
      d = std::min(d, std::hypot(a.x + (b.x - a.x) * k / 50.0 - wx, a.y + (b.y - a.y) * k / 50.0 - wy));
  }
  const double lx = std::cos(pose.yaw) * (wx - pose.x) + std::sin(pose.yaw) * (wy - pose.y);
  const double ly = -std::sin(pose.yaw) * (wx - pose.x) + std::cos(pose.yaw) * (wy - pose.y);
  const bool inside = std::abs(lx) <= 0.21 && std::abs(ly) <= 0.165;
  return (inside ? -d : d) - r;
}

// The robot and one blind walker (it never reacts) for `seconds` at 10 Hz; the rollout sees the
// walker's true position and velocity, and the turns in `walker` (the walker truly turns back at
// `true_turns`, or at those when none are given). Returns the least gap; `pose` ends where the
// robot did.
double closedLoopWithWalker(const CostmapGrid& g, const Path& path, MovingDisc walker, double seconds, Pose2& pose,
                            bool* yielded = nullptr, double* widest = nullptr,
                            const std::vector<Eigen::Vector2d>* true_turns = nullptr,
                            const TrajectoryRolloutConfig& config = TrajectoryRolloutConfig()) {
  TrajectoryRollout rollout(config);
  Twist2 velocity;
  double least = 1e9;
  const double dt = 1.0 / rollout.config().controller_frequency;
  cv::WalkerMotion truth{{walker.x, walker.y}, {walker.vx, walker.vy}, true_turns ? *true_turns : walker.turns};
  for (int step = 0; step * dt < seconds && !rollout.goalReached(pose, path.back()); ++step) {
    const Command cmd = rollout.compute(g, jackalFootprint(), pose, velocity, path, {walker});
    if (yielded && cmd.velocity.linear < 0.1) *yielded = true;  // stopped or all but
    velocity = cmd.velocity;
    pose = drive(pose, velocity, dt);
    truth.advance(dt);
    walker.x = truth.position.x(), walker.y = truth.position.y();
    walker.vx = truth.velocity.x(), walker.vy = truth.velocity.y();
    least = std::min(least, gap(jackalFootprint(), pose, walker.x, walker.y, walker.radius));
    if (widest) *widest = std::max(*widest, std::abs(pose.y));
  }
  return least;
}
}  // namespace

TEST(TrajectoryRollout, WalkerClearanceFollowsTheWalker) {
  TrajectoryRollout rollout;  // dynamic_sim_time 3 s
  const Polygon fp = jackalFootprint();
  MovingDisc still{1.0, 0.0, 0.0, 0.0, 0.25, {}};
  EXPECT_NEAR(rollout.walkerClearance(fp, {0, 0, 0}, {0.0, 0.0}, {still}), 1.0 - 0.21 - 0.25, 1e-9);
  // Driving at it at 0.5 m/s: it is reached within the horizon.
  EXPECT_LT(rollout.walkerClearance(fp, {0, 0, 0}, {0.5, 0.0}, {still}), 0.0);
  // Walking away faster than the robot follows: the gap only grows.
  MovingDisc away{1.0, 0.0, 1.0, 0.0, 0.25, {}};
  EXPECT_NEAR(rollout.walkerClearance(fp, {0, 0, 0}, {0.5, 0.0}, {away}), 0.54, 1e-9);
  EXPECT_TRUE(std::isinf(rollout.walkerClearance(fp, {0, 0, 0}, {0.5, 0.0}, {})));
  // A walker crossing the robot's line at x = 0.6 m in 3 s: driving on at 0.5 m/s the robot is
  // past it by then; stopped after sim_time (1.5 s, at x = 0.75 m) it stands in its way.
  MovingDisc crossing{0.6, -3.0, 0.0, 1.0, 0.25, {}};
  const double driving_on = rollout.walkerClearance(fp, {0, 0, 0}, {0.5, 0.0}, {crossing});
  const double stopping = rollout.walkerClearance(fp, {0, 0, 0}, {0.5, 0.0}, {crossing}, true);
  EXPECT_GT(driving_on, 0.2);
  EXPECT_LT(stopping, 0.0);
}

// walker_uncertainty: for the comfort critic the disc is widened by its predicted place's
// standard deviation, which grows with the horizon (walker_motion.h); the veto's clearance keeps
// the disc alone.
TEST(TrajectoryRollout, AnUncertainWalkerIsGivenRoomGrowingWithTheHorizon) {
  TrajectoryRolloutConfig one;
  one.walker_uncertainty = 1.0;
  const TrajectoryRollout rollout(one);  // dynamic_sim_time 3 s
  const Polygon fp = jackalFootprint();
  auto widened = [&](const TrajectoryRollout& r, const Twist2& v, const MovingDisc& w) {
    double out = 0.0;
    r.walkerClearance(fp, {0, 0, 0}, v, {w}, false, -1.0, &out);
    return out;
  };
  MovingDisc still{1.0, 0.0, 0.0, 0.0, 0.25, {}};
  const double certain = rollout.walkerClearance(fp, {0, 0, 0}, {0.0, 0.0}, {still});
  EXPECT_NEAR(widened(rollout, {0.0, 0.0}, still), certain, 1e-9);
  still.position_sigma = 0.1;
  EXPECT_NEAR(widened(rollout, {0.0, 0.0}, still), certain - 0.1, 1e-9);
  still.velocity_sigma = 0.1;  // 3 s on: hypot(0.1, 0.3)
  EXPECT_NEAR(widened(rollout, {0.0, 0.0}, still), certain - std::hypot(0.1, 0.3), 1e-9);
  EXPECT_NEAR(rollout.walkerClearance(fp, {0, 0, 0}, {0.0, 0.0}, {still}), certain, 1e-9) << "the veto's: the disc";
  // Walking away: nearest now, where the prediction is surest.
  MovingDisc away{1.0, 0.0, 1.0, 0.0, 0.25, {}, 0.0, 0.0, 0.05, 0.5};
  EXPECT_NEAR(widened(rollout, {0.5, 0.0}, away), 0.54 - 0.05, 1e-9);
  TrajectoryRolloutConfig off;
  off.walker_uncertainty = 0.0;  // the disc alone
  EXPECT_NEAR(widened(TrajectoryRollout(off), {0.0, 0.0}, still), certain, 1e-9);
  off.walker_uncertainty = -1.0;
  EXPECT_THROW(TrajectoryRollout{off}, std::invalid_argument);
}

// A walker standing beside a narrow corridor, level with the robot's front, 0.1 m further from
// its way than walker_clearance asks, its place uncertain (sigma 0.3 m): widened, its disc would
// veto every way forward and the robot would stand; the veto keeps the disc alone, so the robot
// drives on past it.
TEST(TrajectoryRollout, TheVetoKeepsTheDiscAloneForAnUncertainWalker) {
  CostmapGrid g(300, 120, kRes, -3.0, -3.0, cv::FREE_SPACE);
  const Polygon fp = jackalFootprint();
  const double half_width = 0.165;
  for (unsigned y = 0; y < g.sizeY(); ++y)
    for (unsigned x = 0; x < g.sizeX(); ++x) {
      double wx, wy;
      g.mapToWorld(x, y, wx, wy);
      if (std::abs(wy) > half_width + 0.08) g.setCost(x, y, cv::LETHAL_OBSTACLE);
    }
  const Path path = polyline({{0, 0}, {10, 0}});
  TrajectoryRolloutConfig one;
  one.walker_uncertainty = 1.0;
  const TrajectoryRollout rollout(one);
  MovingDisc beside{0.5, 0.0, 0.0, 0.0, 0.25, {}};
  beside.y = half_width + beside.radius + one.walker_clearance + 0.1;
  beside.position_sigma = 0.3;
  double widened = 0.0;
  const double disc = rollout.walkerClearance(fp, {0, 0, 0}, {0.5, 0.0}, {beside}, false, -1.0, &widened);
  ASSERT_GE(disc, one.walker_clearance);
  ASSERT_LT(widened, one.walker_clearance) << "the widened disc would have vetoed it";
  const Command c = rollout.compute(g, fp, {0, 0, 0}, {0.5, 0.0}, path, {beside});
  EXPECT_EQ(c.status, Command::Status::kFollowing) << statusName(c.status);
  EXPECT_GT(c.velocity.linear, 0.0);
}

// A walker crossing 1.4 m ahead at 1 m/s, its velocity known to +-0.3 m/s (a track that sways or
// bends): the robot keeps more room from it than from the same walker known exactly.
TEST(TrajectoryRollout, KeepsMoreRoomFromAWalkerWhoseWayIsLessCertain) {
  const CostmapGrid g(300, 120, kRes, -3.0, -3.0, cv::FREE_SPACE);
  const Path path = polyline({{0, 0}, {10, 0}});
  TrajectoryRolloutConfig one;
  one.walker_uncertainty = 1.0;
  MovingDisc crossing{1.4, -1.8, 0.0, 1.0, 0.25, {}};
  Pose2 sure_pose{0, 0, 0};
  const double sure = closedLoopWithWalker(g, path, crossing, 14.0, sure_pose, nullptr, nullptr, nullptr, one);
  crossing.velocity_sigma = 0.3;
  Pose2 unsure_pose{0, 0, 0};
  const double unsure = closedLoopWithWalker(g, path, crossing, 14.0, unsure_pose, nullptr, nullptr, nullptr, one);
  EXPECT_GT(unsure, sure + 0.1) << "the same room (" << sure << " m) for an uncertain walker";
  EXPECT_GT(unsure_pose.x, 4.0) << "and went on once it had passed";
}

TEST(TrajectoryRollout, YieldsToAWalkerCrossingAhead) {
  const CostmapGrid g(300, 120, kRes, -3.0, -3.0, cv::FREE_SPACE);
  const Path path = polyline({{0, 0}, {10, 0}});
  // Crossing 1.2 m ahead at 1 m/s: at full speed the robot would meet it.
  Pose2 pose{0, 0, 0};
  bool yielded = false;
  // (Once it has passed, walking away, it might turn back: walker_turn_back_time holds the robot
  // until it could not be back within 1.5 s.)
  const double least = closedLoopWithWalker(g, path, {1.2, -1.8, 0.0, 1.0, 0.25, {}}, 14.0, pose, &yielded);
  EXPECT_GT(least, 0.1) << "the walker came within " << least << " m";
  EXPECT_TRUE(yielded) << "it waited for the walker";
  EXPECT_GT(pose.x, 4.0) << "and went on once it had passed";
  // Without the walker in the rollout the same robot drives into it: the test can fail.
  Pose2 blind{0, 0, 0};
  TrajectoryRollout rollout;
  Twist2 v;
  MovingDisc w{1.2, -1.8, 0.0, 1.0, 0.25, {}};
  double blind_least = 1e9;
  for (int step = 0; step < 120; ++step) {
    v = rollout.compute(g, jackalFootprint(), blind, v, path).velocity;
    blind = drive(blind, v, 0.1);
    w.y += w.vy * 0.1;
    blind_least = std::min(blind_least, gap(jackalFootprint(), blind, w.x, w.y, w.radius));
  }
  EXPECT_LT(blind_least, 0.0);
}

// A 3 m wide corridor and a blind walker along the robot's lane at 1.3 m/s, from `start_x` (the
// Velodyne sees all round, so the tracker has one behind too): the robot steps out of its lane,
// keeps to the corridor and goes on.
namespace {
void stepsOutOfTheLaneOfAWalkerAlongIt(double start_x, double vx) {
  CostmapGrid g(300, 120, kRes, -3.0, -3.0, cv::FREE_SPACE);
  addObstacle(g, [](double, double y) { return std::abs(y) >= 1.5; });
  const Path path = polyline({{0, 0}, {10, 0}});
  Pose2 pose{0, 0, 0};
  double widest = 0.0;
  const double least = closedLoopWithWalker(g, path, {start_x, 0.0, vx, 0.0, 0.25, {}}, 14.0, pose, nullptr, &widest);
  EXPECT_GT(least, 0.0) << "the walker came within " << least << " m";
  EXPECT_GT(widest, 0.3) << "it left the walker's lane";
  EXPECT_LT(widest, 1.5 - 0.165);
  EXPECT_GT(pose.x, 4.0) << "and went on";
}
}  // namespace

TEST(TrajectoryRollout, StepsOutOfTheLaneOfAWalkerComingHeadOn) { stepsOutOfTheLaneOfAWalkerAlongIt(7.0, -1.3); }

TEST(TrajectoryRollout, StepsAsideForAWalkerOvertakingFromBehind) { stepsOutOfTheLaneOfAWalkerAlongIt(-2.5, 1.3); }

// A T-junction: the robot stands at a side corridor's mouth, facing the main corridor's far wall
// 0.9 m ahead, about to turn left, and a blind walker comes along the main corridor at 1 m/s,
// 0.4 m ahead of the robot's centre: its disc sweeps over the robot's front, and neither
// standing, turning nor crossing ahead stays clear. Backing away at escape_vel clears its sweep,
// where the cells behind have been seen; where they have not (the camera looks forward), the
// robot does not reverse into them.
namespace {
struct BackAway {
  double least = 1e9;  // m, the least gap to the walker
  double rearmost = 0.0;  // m, the least x the robot's centre reached
  bool evading_backwards = false;  // some command reversed with status kEvading
};
BackAway crossedInFront(const CostmapGrid& g, const TrajectoryRolloutConfig& config) {
  TrajectoryRollout rollout(config);
  const Path path = polyline({{0, 0}, {0.5, 0}, {0.5, 2.5}});
  Pose2 pose{0, 0, 0};
  Twist2 v;
  MovingDisc w{0.4, -2.0, 0.0, 1.0, 0.25, {}};
  BackAway out;
  for (int step = 0; step < 60; ++step) {
    const Command cmd = rollout.compute(g, jackalFootprint(), pose, v, path, {w});
    if (cmd.velocity.linear < 0.0 && cmd.status == Command::Status::kEvading) out.evading_backwards = true;
    EXPECT_GE(cmd.velocity.linear, config.escape_vel - 1e-9) << "never faster backwards than escape_vel";
    v = cmd.velocity;
    pose = drive(pose, v, 0.1);
    w.y += w.vy * 0.1;
    out.least = std::min(out.least, gap(jackalFootprint(), pose, w.x, w.y, w.radius));
    out.rearmost = std::min(out.rearmost, pose.x);
  }
  return out;
}
}  // namespace

TEST(TrajectoryRollout, BacksOutOfACrossingWalkersSweepOnlyOverSeenCells) {
  TrajectoryRolloutConfig config;
  ASSERT_LT(config.escape_vel, 0.0) << "backing away ships on";
  CostmapGrid seen(160, 120, kRes, -2.0, -3.0, cv::FREE_SPACE);
  addObstacle(seen, [](double x, double y) { return x > 0.9 || (x < -0.3 && std::abs(y) > 0.5); });
  const BackAway backed = crossedInFront(seen, config);
  EXPECT_TRUE(backed.evading_backwards);
  EXPECT_LT(backed.rearmost, -0.1) << "it backed away";
  EXPECT_GT(backed.least, 0.05) << "and the walker passed clear of it";

  // The same robot that may not reverse is walked into.
  TrajectoryRolloutConfig forward_only = config;
  forward_only.escape_vel = 0.0;
  const BackAway stood = crossedInFront(seen, forward_only);
  EXPECT_GE(stood.rearmost, -1e-9);
  EXPECT_LT(stood.least, 0.0) << "the walker's disc crossed the robot";

  // Unseen behind the robot (the cells it stands on excepted): it does not back into them.
  const CostmapGrid unseen = withUnseen(seen, [](double x, double) { return x < -0.25; });
  const BackAway blind = crossedInFront(unseen, config);
  EXPECT_GT(blind.rearmost, -0.25 + 0.21) << "its rear never entered an unseen cell";
  EXPECT_LT(blind.least, backed.least);

  // Nor over a lethal line the LiDAR marked behind it (0.35-0.45 m back).
  CostmapGrid wall = seen;
  addObstacle(wall, [](double x, double) { return x < -0.35 && x > -0.45; });
  const BackAway walled = crossedInFront(wall, config);
  EXPECT_GT(walled.rearmost, -0.45 + 0.21);
  EXPECT_GT(walled.rearmost, -0.35 + 0.21) << "its rear never reached the line";
}

// random_outdoor_915: a walker comes head-on, a little to the robot's left, and every sample would
// be walked into. The evasion keeping the most clearance swerves right; where the cells right of
// the robot are unseen (the lawn beyond the footpath's edge, which the camera has not looked at),
// the evasion stays on the seen cells.
TEST(TrajectoryRollout, EvadesOnlyOverSeenCells) {
  const Path path = polyline({{0, 0}, {2.5, 0}});
  const MovingDisc walker{1.6, 0.1, -1.3, 0.0, 0.25, {}};
  TrajectoryRollout rollout;
  const auto reaches = [&](const Path& trajectory) {  // the least y of the footprint's corners
    double least = 1e9;
    for (const Pose2& p : trajectory)
      for (const auto& corner : cv::placeFootprint(jackalFootprint(), p.x, p.y, p.yaw))
        least = std::min(least, corner.y);
    return least;
  };
  const CostmapGrid seen = freeWindow();
  const Command free = rollout.compute(seen, jackalFootprint(), {0, 0, 0}, {0.3, 0.0}, path, {walker});
  ASSERT_EQ(free.status, Command::Status::kEvading) << statusName(free.status);
  EXPECT_LT(reaches(free.trajectory), -0.3) << "with everything seen it swerves right (the test can fail)";

  const CostmapGrid unseen = withUnseen(seen, [](double, double y) { return y < -0.3; });
  const Command careful = rollout.compute(unseen, jackalFootprint(), {0, 0, 0}, {0.3, 0.0}, path, {walker});
  ASSERT_TRUE(careful.status == Command::Status::kEvading || careful.status == Command::Status::kYielding)
      << statusName(careful.status);
  for (const Pose2& p : careful.trajectory)
    for (const auto& cell : cv::footprintCells(unseen, cv::placeFootprint(jackalFootprint(), p.x, p.y, p.yaw)))
      ASSERT_NE(unseen.cost(cell.first, cell.second), cv::NO_INFORMATION)
          << statusName(careful.status) << " (" << careful.velocity.linear << ", " << careful.velocity.angular
          << ") enters an unseen cell at (" << p.x << ", " << p.y << ")";
  std::printf("evading: (%.2f m/s, %.2f rad/s) with all seen, %s (%.2f m/s, %.2f rad/s) with the right unseen\n",
              free.velocity.linear, free.velocity.angular, statusName(careful.status), careful.velocity.linear,
              careful.velocity.angular);
}

// indoor_glass: a blind walker paces across a 2.8 m corridor between y = -0.9 and 0.9 at 0.8 m/s,
// leaving 0.25 m either side. Predicted straight on, it seemed to be leaving the robot's side each
// time, and the robot drove into it as it came back; knowing where it turns (the tracker saw it),
// the robot never touches it. (It waits: the pacer's gaps are too short to cross with
// walker_clearance to spare, and a blind pacer never lets it by.)
TEST(TrajectoryRollout, DoesNotDriveIntoAPacingWalker) {
  CostmapGrid g(300, 120, kRes, -3.0, -3.0, cv::FREE_SPACE);
  addObstacle(g, [](double, double y) { return std::abs(y) >= 1.4; });
  const Path path = polyline({{0, 0}, {5, 0}});
  const std::vector<Eigen::Vector2d> ends = {{3.0, -0.9}, {3.0, 0.9}};
  MovingDisc pacer{3.0, -0.5, 0.0, 0.8, 0.25, {}};
  pacer.turns = ends;
  Pose2 pose{0, 0, 0};
  const double least = closedLoopWithWalker(g, path, pacer, 40.0, pose);
  EXPECT_GT(least, 0.0) << "the pacer came within " << least << " m";
  EXPECT_LT(pose.x, 3.0 - 0.25 - 0.21) << "it waits short of the pacer's way (the gaps are too short to cross)";
  // The same walker with its turns unknown to the rollout and taken to walk on (no
  // walker_turn_back_time): the robot is walked into or drives into it, so the test can fail.
  MovingDisc unknown{3.0, -0.5, 0.0, 0.8, 0.25, {}};
  Pose2 blind{0, 0, 0};
  TrajectoryRolloutConfig walks_on;
  walks_on.walker_turn_back_time = 0.0;
  EXPECT_LT(closedLoopWithWalker(g, path, unknown, 40.0, blind, nullptr, nullptr, &ends, walks_on), 0.0);
  // Taken to be able to turn back at any moment, it is not: the rule covers an unseen pacer too.
  Pose2 careful{0, 0, 0};
  EXPECT_GT(closedLoopWithWalker(g, path, unknown, 40.0, careful, nullptr, nullptr, &ends), 0.0);
}

// Creeping: just short of a pacer's lane with the pacer far up it, turning back at y = 2.5 m and
// back in the robot's way in 2.9 s. Driving on at full speed the robot would be through by then;
// but the next period may stop it, and stopped in the lane it is walked into. So it may only go
// where it could also wait (without that rule it drives into the lane at 0.5 m/s).
// With pacer_sim_time it may also go where it would be through the lane, driving on, before the
// pacer could be back: a sample that does so stays one that does in the periods after.
TEST(TrajectoryRollout, DoesNotCreepIntoAPacersLane) {
  CostmapGrid g(300, 120, kRes, -3.0, -3.0, cv::FREE_SPACE);
  addObstacle(g, [](double, double y) { return std::abs(y) >= 2.9; });
  const Path path = polyline({{0, 0}, {6, 0}});
  const MovingDisc pacer{3.0, 2.2, 0.0, 0.8, 0.25, {{3.0, -0.9}, {3.0, 2.5}}};
  const Pose2 pose{2.4, 0.0, 0.0};
  TrajectoryRolloutConfig stopping_only;
  stopping_only.pacer_sim_time = 0.0;
  const Command stops = TrajectoryRollout(stopping_only).compute(g, jackalFootprint(), pose, {0.0, 0.0}, path, {pacer});
  ASSERT_FALSE(stops.trajectory.empty());
  EXPECT_LT(stops.trajectory.back().x + 0.21, 3.0 - 0.25) << stops.velocity.linear << " m/s ends in the lane";
  TrajectoryRollout rollout;
  const Command cmd = rollout.compute(g, jackalFootprint(), pose, {0.0, 0.0}, path, {pacer});
  ASSERT_FALSE(cmd.trajectory.empty());
  const bool short_of_the_lane = cmd.trajectory.back().x + 0.21 < 3.0 - 0.25;
  const double through = rollout.walkerClearance(jackalFootprint(), pose, cmd.velocity, {pacer}, false, 6.0);
  EXPECT_TRUE(short_of_the_lane || through >= rollout.config().walker_clearance)
      << cmd.velocity.linear << " m/s ends in the lane and, driven on, comes within " << through << " m of the pacer";
  // Creeping (the slowest move ahead) into the lane is neither.
  const double creep = rollout.walkerClearance(jackalFootprint(), pose, {0.5 / 7, 0.0}, {pacer}, false, 6.0);
  EXPECT_LT(creep, rollout.config().walker_clearance);
}

// indoor_glass's pacer at x = 3 m, t s into its beat: its y, its velocity (vy; while it stands,
// the way it will set off) and the s it will stand yet (left; 0 while walking). From y = -0.9 it
// walks 2.25 s at 0.8 m/s to 0.9, stands 5 s, walks back and stands 5 s.
namespace {
double glassPacerY(double t, double* vy, double* left) {
  const double u = std::fmod(t, 14.5);
  *left = 0.0;
  if (u < 2.25) return *vy = 0.8, -0.9 + 0.8 * u;
  if (u < 7.25) return *vy = -0.8, *left = 7.25 - u, 0.9;
  if (u < 9.5) return *vy = -0.8, 0.9 - 0.8 * (u - 7.25);
  return *vy = 0.8, *left = 14.5 - u, -0.9;
}
}  // namespace

// indoor_glass's pacer as it is now: across the corridor at x = 3 m, 2.25 s walking and 5 s
// standing at each end. Told how long it will stand yet (the tracker learns it from its earlier
// stands, less 1 s), the robot crosses while it stands and never comes near it; told only that it
// is about to set off (wait 0: a pacer not yet seen to stand), it waits short of its way.
TEST(TrajectoryRollout, CrossesAPacersWayWhileItStands) {
  CostmapGrid g(300, 120, kRes, -3.0, -3.0, cv::FREE_SPACE);
  addObstacle(g, [](double, double y) { return std::abs(y) >= 1.4; });
  const Path path = polyline({{0, 0}, {5, 0}});
  const std::vector<Eigen::Vector2d> ends = {{3.0, -0.9}, {3.0, 0.9}};
  for (bool learnt : {true, false}) {
    TrajectoryRollout rollout;
    Pose2 pose{0, 0, 0};
    Twist2 velocity;
    double least = 1e9;
    for (int step = 0; step < 400 && !rollout.goalReached(pose, path.back()); ++step) {
      const double t = 0.1 * step;
      double vy, left;
      const double y = glassPacerY(t, &vy, &left);
      MovingDisc pacer{3.0, y, 0.0, vy, 0.25, ends};
      pacer.wait = learnt ? std::max(0.0, left - 1.0) : 0.0;
      velocity = rollout.compute(g, jackalFootprint(), pose, velocity, path, {pacer}).velocity;
      pose = drive(pose, velocity, 0.1);
      const double y_next = glassPacerY(t + 0.1, &vy, &left);
      least = std::min(least, gap(jackalFootprint(), pose, 3.0, y_next, 0.25));
    }
    EXPECT_GT(least, 0.1) << (learnt ? "learnt" : "unknown") << ": the pacer came within " << least << " m";
    if (learnt) {
      EXPECT_GT(pose.x, 4.5) << "it crossed while the pacer stood";
    } else {
      EXPECT_LT(pose.x, 3.0 - 0.25 - 0.21) << "it waits short of the pacer's way";
    }
  }
}

// indoor_corridors: the robot follows a blind walker down a 3 m corridor (commands acting 0.2 s
// late); 4.5 m on the walker turns back for the first time, head-on at the robot. Seen turning
// 0.3 s late (the tracker's short window), the robot gets out of its way; seen 0.8 s late (the
// tracker's 1 s fit alone), it cannot, at 0.5 m/s and 1 rad/s, from inside the walker's lane;
// following it out of its lane (walker_lane_bias) it is passed with room to spare.
TEST(TrajectoryRollout, FollowsAWalkerOutOfItsLaneAndSeesItTurnSoon) {
  CostmapGrid g(300, 120, kRes, -3.0, -3.0, cv::FREE_SPACE);
  addObstacle(g, [](double, double y) { return std::abs(y) >= 1.5; });
  const Path path = polyline({{0, 0}, {10, 0}});
  auto walkerX = [](double t) { return t < 4.5 ? 1.5 + t : 6.0 - (t - 4.5); };  // turns at 4.5 s
  auto run = [&](double seen_late, double lane_bias, double* widest = nullptr) {
    TrajectoryRolloutConfig c;
    c.walker_lane_bias = lane_bias;
    TrajectoryRollout rollout(c);
    Pose2 pose{0, 0, 0};
    Twist2 velocity;
    std::vector<Twist2> queued;
    double least = 1e9;
    for (int step = 0; step < 200 && !rollout.goalReached(pose, path.back()); ++step) {
      const double t = 0.1 * step;
      const MovingDisc walker{walkerX(t), 0.0, t < 4.5 + seen_late ? 1.0 : -1.0, 0.0, 0.25, {}};
      queued.push_back(rollout.compute(g, jackalFootprint(), pose, velocity, path, {walker}).velocity);
      velocity = queued.front();
      if (queued.size() > 2) queued.erase(queued.begin());
      pose = drive(pose, velocity, 0.1);
      least = std::min(least, gap(jackalFootprint(), pose, walkerX(t + 0.1), 0.0, 0.25));
      if (widest && t < 4.5) *widest = std::max(*widest, std::abs(pose.y));
    }
    EXPECT_GT(pose.x, 7.0) << "it went on";
    std::printf("seen %.1f s late, lane bias %.0f: least gap %.3f m, widest %.2f m\n", seen_late, lane_bias, least,
                widest ? *widest : -1.0);
    return least;
  };
  double widest = 0.0;
  const double soon = run(0.3, 0.0), late = run(0.8, 0.0), aside = run(0.8, 48.0, &widest);
  EXPECT_GT(soon, 0.1) << "seen 0.3 s late, the walker came within " << soon << " m";
  EXPECT_LT(late, 0.1) << "seen 0.8 s late, in its lane, it comes within 0.1 m (the test can fail)";
  EXPECT_GT(aside, 0.1) << "following out of its lane, the walker came within " << aside << " m";
  EXPECT_GT(widest, 0.35) << "out of its lane before it turned";
  EXPECT_LT(widest, 1.5 - 0.215) << "and not into the wall";
}

// indoor_glass seeds 1 and 2: a robot standing at the edge of the pacer's lane is passed 0.02 m
// from its front. Whatever the phase at which it arrives, told the pacer's ends and stands
// exactly, the rollout waits clear of the lane and crosses within a stand. (The trials' cause was
// the tracker's, a pacer re-tracked without its turns walking to the wall; see
// DoesNotDriveIntoTheLaneOfAWalkerWalkingToAWall.)
TEST(TrajectoryRollout, WaitsClearOfAPacersLaneWheneverItArrives) {
  CostmapGrid g(300, 120, kRes, -3.0, -3.0, cv::FREE_SPACE);
  addObstacle(g, [](double, double y) { return std::abs(y) >= 1.4; });
  const Path path = polyline({{0, 0}, {5, 0}});
  const std::vector<Eigen::Vector2d> ends = {{3.0, -0.9}, {3.0, 0.9}};
  double worst = 1e9, worst_phase = 0.0;
  int crossed = 0, runs = 0;
  for (double phase = 0.0; phase < 14.5; phase += 0.5) {
    TrajectoryRollout rollout;
    Pose2 pose{0, 0, 0};
    Twist2 velocity;
    double least = 1e9;
    for (int step = 0; step < 500 && !rollout.goalReached(pose, path.back()); ++step) {
      const double t = phase + 0.1 * step;
      double vy, left;
      const double y = glassPacerY(t, &vy, &left);
      MovingDisc pacer{3.0, y, 0.0, vy, 0.25, ends};
      pacer.wait = std::max(0.0, left - 1.0);
      velocity = rollout.compute(g, jackalFootprint(), pose, velocity, path, {pacer}).velocity;
      pose = drive(pose, velocity, 0.1);
      least = std::min(least, gap(jackalFootprint(), pose, 3.0, glassPacerY(t + 0.1, &vy, &left), 0.25));
    }
    ++runs;
    if (pose.x > 4.5) ++crossed;
    if (least < worst) worst = least, worst_phase = phase;
  }
  EXPECT_GT(worst, 0.2) << "arriving at phase " << worst_phase << " s, the pacer came within " << worst << " m";
  EXPECT_EQ(crossed, runs) << "it crossed within 50 s at every phase";
}

// indoor_glass seed 1: the pacer, not yet seen to turn, walks away across the robot's way to the
// wall 0.84 m on; predicted to walk on, its wake looks free, and a robot driving into its lane
// behind it is walked into by the pacer back from the wall. Told of the turn
// at the wall (the costmap's wallAhead), the robot stops short of the lane.
TEST(TrajectoryRollout, DoesNotDriveIntoTheLaneOfAWalkerWalkingToAWall) {
  CostmapGrid g(300, 120, kRes, -3.0, -3.0, cv::FREE_SPACE);
  addObstacle(g, [](double, double y) { return std::abs(y) >= 1.4; });
  const Path path = polyline({{0, 0}, {6, 0}});
  TrajectoryRolloutConfig walks_on;
  walks_on.walker_turn_back_time = 0.0;
  TrajectoryRollout rollout, blind_rollout(walks_on);
  MovingDisc walker{3.0, -0.56, 0.0, -0.72, 0.3, {}};
  const Command blind = blind_rollout.compute(g, jackalFootprint(), {2.3, 0.0, 0.0}, {0.5, 0.0}, path, {walker});
  ASSERT_FALSE(blind.trajectory.empty());
  EXPECT_GT(blind.trajectory.back().x + 0.21, 3.0 - 0.3) << "without the wall the wake looks free (the test can fail)";
  // (walker_turn_back_time keeps the robot out of that lane even without the wall.)
  const Command careful = rollout.compute(g, jackalFootprint(), {2.3, 0.0, 0.0}, {0.5, 0.0}, path, {walker});
  ASSERT_FALSE(careful.trajectory.empty());
  EXPECT_LT(careful.trajectory.back().x + 0.21, 3.0 - 0.3) << careful.velocity.linear << " m/s ends in the lane";
  walker.turns = {{3.0, -1.4 + 0.3}};
  const Command told = rollout.compute(g, jackalFootprint(), {2.3, 0.0, 0.0}, {0.5, 0.0}, path, {walker});
  ASSERT_FALSE(told.trajectory.empty());
  EXPECT_LT(told.trajectory.back().x + 0.21, 3.0 - 0.3) << told.velocity.linear << " m/s ends in the walker's lane";
}

TEST(TrajectoryRollout, ThePaddingIsAPreferenceTheBodyTheLimit) {
  // A pole (cells 0.2-0.25 m left of the centre line) beside the robot's body: inside the 0.1 m
  // padding, clear of the body. Driving on keeps the body clear, but every padded sample starts
  // on the pole.
  CostmapGrid g = freeWindow();
  addObstacle(g, [](double x, double y) { return std::abs(x) < 0.03 && std::abs(y - 0.225) < 0.01; });
  const Polygon body = jackalFootprint(), padded = cv::padFootprint(body, 0.1);
  const Path path = polyline({{0, 0}, {2.5, 0}});
  TrajectoryRollout rollout;

  const Command padded_only = rollout.compute(g, padded, {0, 0, 0}, {0, 0}, path);
  ASSERT_EQ(padded_only.status, Command::Status::kNoValidTrajectory) << statusName(padded_only.status);

  const Command wedged = rollout.computePreferringPadding(g, padded, body, {0, 0, 0}, {0, 0}, path);
  EXPECT_TRUE(wedged.moving()) << statusName(wedged.status);
  EXPECT_GT(wedged.velocity.linear, 0.0);  // it creeps out along the path, not round into the pole
  EXPECT_FALSE(collides(g, body, wedged.trajectory));
  EXPECT_TRUE(wedged.body_only);

  // Padding clear where it stands, every padded sample blocked (two posts 0.14 m ahead of the
  // padded front, within the sweep of its corners either way): it stops, where the body alone
  // would still turn.
  CostmapGrid narrowing = freeWindow();
  addObstacle(narrowing,
              [](double x, double y) { return std::abs(x - 0.375) < 0.01 && std::abs(std::abs(y) - 0.125) < 0.01; });
  const Command ahead = rollout.computePreferringPadding(narrowing, padded, body, {0, 0, 0}, {0, 0}, path);
  ASSERT_GE(rollout.trajectoryCost(narrowing, padded, {{0, 0, 0}}), 0.0) << "the padding must be clear where it stands";
  EXPECT_EQ(ahead.status, Command::Status::kNoValidTrajectory) << statusName(ahead.status);
  EXPECT_FALSE(ahead.body_only);
  EXPECT_TRUE(rollout.compute(narrowing, body, {0, 0, 0}, {0, 0}, path).moving()) << "the body alone would move";

  // With a padded choice, that choice: 0.5 m further on, the pole is behind the padding's reach.
  const Command free = rollout.computePreferringPadding(g, padded, body, {0.5, 0, 0}, {0.3, 0}, path);
  const Command padded_choice = rollout.compute(g, padded, {0.5, 0, 0}, {0.3, 0}, path);
  ASSERT_TRUE(padded_choice.moving()) << statusName(padded_choice.status);
  EXPECT_EQ(free.status, padded_choice.status);
  EXPECT_DOUBLE_EQ(free.velocity.linear, padded_choice.velocity.linear);
  EXPECT_DOUBLE_EQ(free.velocity.angular, padded_choice.velocity.angular);
  EXPECT_FALSE(collides(g, padded, free.trajectory));
}

TEST(TrajectoryRollout, DoesNotStandForAWalkerThatIsNotInTheWay) {
  // indoor_corners, recorded (a fresh-clone evaluation, seed 0 with pedestrians): the robot beside
  // a chair, its padded footprint over the chair's inflation, the path squeezing past the chair's
  // far side; the room's pacer 3.6 m off, walking away across the room. Standing still was scored
  // without the chair's cost under the footprint and beat every move: the robot stood there for
  // 20 s until the operator assisted. With no walker in the way it must do what it does with none.
  CostmapGrid g(120, 120, kRes, 6.63, 3.71, cv::FREE_SPACE);  // the rolling window round the robot
  auto box = [](double x0, double x1, double y0, double y1) {
    return [=](double x, double y) { return x >= x0 && x <= x1 && y >= y0 && y <= y1; };
  };
  const auto chair = box(9.9, 10.4, 7.1, 7.6), table = box(10.55, 11.4, 6.95, 7.8), chair2 = box(10.85, 11.4, 6.3, 6.8);
  addObstacle(g, [&](double x, double y) { return chair(x, y) || table(x, y) || chair2(x, y); });
  const Polygon padded =
      cv::padFootprint(cv::parseFootprint("[[-0.254, -0.215], [-0.254, 0.215], [0.254, 0.215], [0.254, -0.215]]"), 0.1);
  const Path path = polyline({{9.63, 6.71}, {9.38, 7.43}, {9.73, 8.13}, {10.48, 8.38}, {11.23, 8.38}, {11.98, 8.38}});
  const Pose2 pose{9.63, 6.71, 1.14};
  TrajectoryRollout rollout;
  ASSERT_GT(rollout.trajectoryCost(g, padded, {pose}), 0.0) << "the footprint must start over the chair's inflation";

  footpath_nav::planning::MovingDisc pacer;
  pacer.x = 9.75, pacer.y = 10.35, pacer.vx = -0.59, pacer.vy = 0.49;
  const Command alone = rollout.compute(g, padded, pose, {0, 0}, path);
  const Command with_walker = rollout.compute(g, padded, pose, {0, 0}, path, {pacer});
  ASSERT_TRUE(alone.moving()) << statusName(alone.status);
  EXPECT_TRUE(with_walker.moving()) << statusName(with_walker.status);
  EXPECT_DOUBLE_EQ(with_walker.velocity.linear, alone.velocity.linear);
  EXPECT_DOUBLE_EQ(with_walker.velocity.angular, alone.velocity.angular);

  // The same walker coming at the robot's way is still yielded to or evaded.
  pacer.x = 9.4, pacer.y = 8.4, pacer.vx = 0.0, pacer.vy = -0.8;
  const Command coming = rollout.compute(g, padded, pose, {0, 0}, path, {pacer});
  EXPECT_NE(coming.status, Command::Status::kFollowing) << statusName(coming.status);
}

// outdoor_shadows seed 0: a walker paces across the footpath at x = 14 between
// y = 4 and y = -2.5 at 1 m/s; the tracker had seen it turn at y = 4, not yet at -2.5. As it
// walked away to -2.5, 2 m off, the robot set off across its wake (predicted straight on, the
// wake was free) and the walker, turning back, walked into its side. Here at x = 3: the robot
// 0.9 m short of the lane as the walker passes it walking away. A walker walking away across the
// robot's way with no turn known ahead may turn back now: the robot waits clear of its lane and
// crosses once the walker has come back past it (0.31 m off as it passes, walker_clearance
// 0.3). Without that rule it sets off across the wake and, with the tracker's 0.5 s lag and
// commands acting 0.2 s late, the walker back from its turn passes it 0.10 m off (in the trial,
// with the costmap's lag too, it walked into it).
TEST(TrajectoryRollout, DoesNotCrossBehindAWalkerThatMayTurnBack) {
  CostmapGrid g(300, 120, kRes, -3.0, -3.0, cv::FREE_SPACE);
  addObstacle(g, [](double, double y) { return std::abs(y) >= 1.25; });  // the footpath's edges
  const Path path = polyline({{0, 0}, {6, 0}});
  const std::vector<Eigen::Vector2d> ends = {{3.0, 4.0}, {3.0, -2.5}};
  auto run = [&](bool may_turn_back) {
    TrajectoryRolloutConfig c;
    c.walker_turn_back_time = may_turn_back ? 1.5 : 0.0;
    TrajectoryRollout rollout(c);
    Pose2 pose{1.8, 0.0, 0.0};
    Twist2 velocity;
    cv::WalkerMotion truth{{3.0, -1.5}, {0.0, -1.0}, ends};
    std::vector<Eigen::Vector2d> seen = {ends[0]};
    std::vector<double> vys(5, -1.0);  // the tracker's velocity is 0.5 s old (its fit's window)
    std::vector<Twist2> queued;
    double least = 1e9;
    for (int step = 0; step < 300 && !rollout.goalReached(pose, path.back()); ++step) {
      MovingDisc walker{truth.position.x(), truth.position.y(), 0.0, vys.front(), 0.25, seen};
      queued.push_back(rollout.compute(g, jackalFootprint(), pose, velocity, path, {walker}).velocity);
      velocity = queued.front();  // commands act 0.2 s late
      if (queued.size() > 2) queued.erase(queued.begin());
      pose = drive(pose, velocity, 0.1);
      truth.advance(0.1);
      vys.erase(vys.begin());
      vys.push_back(truth.velocity.y());
      if (vys.front() > 0.0) seen = ends;  // seen turning at -2.5
      least = std::min(least, gap(jackalFootprint(), pose, truth.position.x(), truth.position.y(), 0.25));
    }
    std::printf("may turn back %d: least gap %.3f m, at x %.2f\n", int(may_turn_back), least, pose.x);
    if (may_turn_back) { EXPECT_GT(pose.x, 5.5) << "it went on once the walker was back past it"; }
    return least;
  };
  const double careful = run(true), blind = run(false);
  EXPECT_GT(careful, 0.25) << "the walker came within " << careful << " m";
  EXPECT_LT(blind, 0.15) << "taking the wake as free, the robot is passed a third as near (the test can fail)";
}

// The rule asks no more than it must: a walker walking away 3.5 m off cannot be back within the
// rollout's horizon, and one walking to a turn it is known to make far off is foreseen; the robot
// drives on across their wakes at full speed.
TEST(TrajectoryRollout, CrossesTheWakeOfAWalkerThatCannotBeBackInTime) {
  CostmapGrid g(300, 120, kRes, -3.0, -3.0, cv::FREE_SPACE);
  const Path path = polyline({{0, 0}, {6, 0}});
  TrajectoryRollout rollout;
  const MovingDisc far_off{3.0, -3.5, 0.0, -1.0, 0.25, {}};
  const MovingDisc to_a_known_end{3.0, -1.2, 0.0, -1.0, 0.25, {{3.0, 4.0}, {3.0, -8.0}}};
  const MovingDisc near{3.0, -1.2, 0.0, -1.0, 0.25, {{3.0, 4.0}}};
  for (const auto& w : {far_off, to_a_known_end}) {
    const Command cmd = rollout.compute(g, jackalFootprint(), {1.8, 0.0, 0.0}, {0.5, 0.0}, path, {w});
    EXPECT_TRUE(cmd.moving()) << statusName(cmd.status);
    EXPECT_GT(cmd.velocity.linear, 0.45) << "walker at y " << w.y;
  }
  const Command wait = rollout.compute(g, jackalFootprint(), {1.8, 0.0, 0.0}, {0.5, 0.0}, path, {near});
  ASSERT_FALSE(wait.trajectory.empty());
  EXPECT_LT(wait.trajectory.back().x + 0.21, 3.0 - 0.25) << wait.velocity.linear << " m/s ends in the walker's lane";
}

// What the shipped config/NAME.yaml gives KEY (the first "KEY: value" line, less its comment), so
// that a test of the shipped values follows them when they change. (No YAML library among the
// C++ dependencies; the shipped files keep these values on one line.)
static std::string shippedText(const std::string& name, const std::string& key) {
  std::ifstream in(std::string(FOOTPATH_NAV_SOURCE_DIR) + "/config/" + name + ".yaml");
  for (std::string line; std::getline(in, line);) {
    const auto at = line.find(key + ":");
    if (at != std::string::npos && line.find_first_not_of(' ') == at) {
      const std::string value = line.substr(at + key.size() + 1);
      return value.substr(0, value.find('#'));
    }
  }
  throw std::runtime_error("config/" + name + ".yaml has no " + key);
}
static double shippedValue(const std::string& name, const std::string& key) {
  return std::stod(shippedText(name, key));
}
// The robot's body as config/footprint.yaml gives it.
static Polygon shippedBody() { return cv::parseFootprint(shippedText("footprint", "footprint")); }

// indoor_glass with the shipped planner.yaml and footprint.yaml (walker_clearance from the padded
// footprint; read from the files): the pacer of CrossesAPacersWayWhileItStands, as the tracker tells it:
// for a stand's first second still walking (the fit lags), then its stand less 0.5 s, and, once
// seen to stand, standing its shortest stand less the fit's 1 s at each turn. Arriving at any
// phase, the robot crosses within 35 s and is never near it. Before pacer_sim_time and the stands
// at turns (both off) it crossed from few phases: the gaps were too short to cross from where it
// could wait.
TEST(TrajectoryRollout, CrossesAPacersBeatWithTheShippedFootprint) {
  CostmapGrid g(300, 120, kRes, -3.0, -3.0, cv::FREE_SPACE);
  const Polygon body = shippedBody();
  const Polygon padded = cv::padFootprint(body, shippedValue("footprint", "footprint_padding"));
  addObstacle(
      g, [](double, double y) { return std::abs(y) >= 1.4; }, cv::inscribedRadius(padded));
  const Path path = polyline({{0, 0}, {5, 0}});
  const std::vector<Eigen::Vector2d> ends = {{3.0, -0.9}, {3.0, 0.9}};
  auto run = [&](bool new_rules, double* worst) {
    TrajectoryRolloutConfig c;  // planner.yaml's
    c.walker_clearance = shippedValue("planner", "walker_clearance");
    c.walker_comfort = shippedValue("planner", "walker_comfort");
    c.xy_goal_tolerance = shippedValue("planner", "xy_goal_tolerance");
    c.pacer_sim_time = shippedValue("planner", "pacer_sim_time");
    if (!new_rules) c.pacer_sim_time = 0.0;
    int crossed = 0;
    double seconds = 0.0;
    for (double phase = 0.0; phase < 14.5; phase += 2.0) {
      TrajectoryRollout rollout(c);
      Pose2 pose{0, 0, 0};
      Twist2 velocity;
      int step = 0;
      for (; step < 350 && !rollout.goalReached(pose, path.back()); ++step) {
        const double t = phase + 0.1 * step;
        double vy, left;
        const double y = glassPacerY(t, &vy, &left);
        MovingDisc pacer{3.0, y, 0.0, vy, 0.25, ends};
        pacer.wait = left > 4.0 ? 0.0 : std::max(0.0, left - 0.5);
        pacer.turn_wait = new_rules ? 4.0 : 0.0;
        velocity = rollout.computePreferringPadding(g, padded, body, pose, velocity, path, {pacer}).velocity;
        pose = drive(pose, velocity, 0.1);
        *worst = std::min(*worst, gap(body, pose, 3.0, glassPacerY(t + 0.1, &vy, &left), 0.25));
      }
      if (pose.x > 4.5) ++crossed, seconds += 0.1 * step;
    }
    std::printf("%s: crossed from %d of 8 phases (%.1f s on average), least gap %.3f m\n",
                new_rules ? "pacer_sim_time 6 s, stands at turns" : "stopping only, no stands at turns", crossed,
                crossed ? seconds / crossed : 0.0, *worst);
    return crossed;
  };
  double worst = 1e9, old_worst = 1e9;
  EXPECT_EQ(run(true, &worst), 8) << "it crossed within 35 s from every phase";
  EXPECT_GT(worst, 0.3) << "the pacer came within " << worst << " m";
  EXPECT_LT(run(false, &old_worst), 8) << "before, it could not (the test can fail)";
}

// indoor_glass seed 0 with pedestrians, after evading the pacer: the robot faces back along the
// right wall (its 0.15 m thick face at y = -1.325, lethal from the cells at 1.3), the goal
// behind it. With the shipped footprint and padding the padded corners cannot sweep a turn in
// place there, and the base does not reverse. It arcs away from the wall and turns, facing the
// goal within 10 s, never more than 0.5 m further from it, the body never within the
// 0.1 m of the wall a trial allows. (Ranked by their ends alone, the samples crept the robot on along the wall,
// facing back: 1.3 m in 16 s in the trial, until assisted.)
TEST(TrajectoryRollout, TurnsAroundBesideAWallItCannotTurnAgainst) {
  CostmapGrid g(200, 120, kRes, -4.0, -3.0, cv::FREE_SPACE);
  const Polygon body = shippedBody();
  const Polygon padded = cv::padFootprint(body, shippedValue("footprint", "footprint_padding"));
  addObstacle(
      g, [](double, double y) { return std::abs(y) >= 1.3; }, cv::inscribedRadius(padded));
  TrajectoryRolloutConfig c;
  c.xy_goal_tolerance = shippedValue("planner", "xy_goal_tolerance");
  TrajectoryRollout rollout(c);
  Pose2 pose{0.0, -0.9, M_PI};
  ASSERT_LT(rollout.trajectoryCost(g, padded, rollout.simulate(pose, {0.0, c.max_vel_theta})), 0.0)
      << "the scene must block the turn in place";
  Twist2 velocity{0.07, 0.0};
  double least_x = pose.x, least_gap = 1e9, facing_at = -1.0;
  for (int step = 0; step < 100 && facing_at < 0.0; ++step) {
    const Path path = polyline({{pose.x, pose.y}, {3.1, 0.0}});  // replanned as the planner does
    const Command cmd = rollout.computePreferringPadding(g, padded, body, pose, velocity, path);
    ASSERT_TRUE(cmd.moving()) << statusName(cmd.status) << " at (" << pose.x << ", " << pose.y << ")";
    if (step == 0) { EXPECT_EQ(cmd.status, Command::Status::kArcingToPath) << statusName(cmd.status); }
    velocity = cmd.velocity;
    pose = drive(pose, velocity, 0.1);
    least_x = std::min(least_x, pose.x);
    for (const auto& corner : cv::placeFootprint(body, pose.x, pose.y, pose.yaw))
      least_gap = std::min(least_gap, 1.325 - std::abs(corner.y));
    if (std::cos(pose.yaw - std::atan2(0.0 - pose.y, 3.1 - pose.x)) > 0.95) facing_at = 0.1 * (step + 1);
  }
  std::printf("beside the wall: facing the goal after %.1f s, at most %.2f m further back, body %.3f m from the wall\n",
              facing_at, -least_x, least_gap);
  EXPECT_GT(facing_at, 0.0) << "still facing away after 10 s, at (" << pose.x << ", " << pose.y << ", " << pose.yaw
                            << ")";
  EXPECT_GT(least_x, -0.5) << "it drove away from the goal";
  EXPECT_GT(least_gap, 0.1) << "the body came within " << least_gap << " m of the wall";
}
