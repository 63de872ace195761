// The planning cores closed around a kinematic Jackal, as the Planner nodelet runs them: the
// costmap (obstacle + inflation layers) replans at planner_frequency, the rollout commands at
// controller_frequency, and each command takes effect one control period late, as over ROS.
// The robot must reach goals past a thin pole without its footprint ever touching a lethal cell.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "footpath_nav/costmap/cost_values.h"
#include "footpath_nav/costmap/costmap_grid.h"
#include "footpath_nav/costmap/footprint.h"
#include "footpath_nav/costmap/inflation_layer.h"
#include "footpath_nav/planning/global_planner.h"
#include "footpath_nav/planning/trajectory_rollout.h"

namespace cm = footpath_nav::costmap;
using namespace footpath_nav::planning;

namespace {

struct Pole {
  double x, y, r;
};

// config/footprint.yaml: the Jackal's 0.508 m x 0.430 m body, and the footprint the costmap and
// the rollout plan with: padded by footprint_padding.
cm::Polygon body() {
  return cm::parseFootprint("[[-0.254, -0.215], [-0.254, 0.215], [0.254, 0.215], [0.254, -0.215]]");
}
cm::Polygon jackal() { return cm::padFootprint(body(), 0.05); }

// A 10 m window at 0.05 m; each pole's surface marked lethal, then config/costmap.yaml's
// inflation. With `unseen`, the window is unknown but for the LiDAR's rays from the start to the
// poles: a LiDAR that sees only the poles (no ground, nothing else) clears nothing more.
cm::CostmapGrid costmapOf(const std::vector<Pole>& poles, const cm::Polygon& footprint, bool unseen = false,
                          bool inflate_unknown = true) {
  cm::CostmapGrid obstacles(200, 200, 0.05, -5.0, -5.0, unseen ? cm::NO_INFORMATION : cm::FREE_SPACE);
  for (const Pole& p : poles)
    for (int k = 0; k < 72; ++k) {
      const double a = 2 * M_PI * k / 72, x = p.x + p.r * std::cos(a), y = p.y + p.r * std::sin(a);
      unsigned mx, my;
      for (double t = 0.0; unseen && t < 1.0; t += 0.005)
        if (obstacles.worldToMap(t * x, t * y, mx, my) && obstacles.cost(mx, my) == cm::NO_INFORMATION)
          obstacles.setCost(mx, my, cm::FREE_SPACE);
    }
  for (const Pole& p : poles)
    for (int k = 0; k < 72; ++k) {
      unsigned mx, my;
      const double a = 2 * M_PI * k / 72;
      if (obstacles.worldToMap(p.x + p.r * std::cos(a), p.y + p.r * std::sin(a), mx, my))
        obstacles.setCost(mx, my, cm::LETHAL_OBSTACLE);
    }
  cm::InflationConfig ic;
  ic.inflation_radius = 0.5, ic.cost_scaling_factor = 5.0, ic.inscribed_radius = cm::inscribedRadius(footprint);
  ic.inflate_unknown = inflate_unknown;
  cm::CostmapGrid master = obstacles;
  cm::InflationLayer(ic).apply(obstacles, master);
  return master;
}

bool touchesLethal(const cm::CostmapGrid& g, const cm::Polygon& fp, const Pose2& p) {
  for (const auto& c : cm::footprintCells(g, cm::placeFootprint(fp, p.x, p.y, p.yaw)))
    if (g.cost(c.first, c.second) == cm::LETHAL_OBSTACLE) return true;
  return false;
}

struct LoopResult {
  bool reached = false, touched = false;
  double seconds = 0.0, min_clearance = 1e9;  // footprint-free distance from the pole's surface
  Pose2 end;
};

LoopResult drive(const std::vector<Pole>& poles, Pose2 pose, const Pose2& goal, bool unseen = false,
                 bool inflate_unknown = true, double limit_s = 40.0) {
  const cm::Polygon fp = jackal();
  const cm::CostmapGrid costs = costmapOf(poles, fp, unseen, inflate_unknown);
  GlobalPlanner planner;
  TrajectoryRollout rollout;
  const double period = 1.0 / rollout.config().controller_frequency;
  Twist2 applied, pending;  // the base drives `applied`; `pending` arrives one period later
  Path path;
  LoopResult run;
  for (int step = 0; step * period < limit_s; ++step) {
    if (step % 5 == 0) {  // planner_frequency 2 Hz
      const Plan plan = planner.plan(costs, pose, goal);
      if (plan.usable()) path = plan.poses;
    }
    if (rollout.goalReached(pose, goal)) {
      run.reached = true;
      break;
    }
    const Command cmd = rollout.compute(costs, fp, pose, applied, path);
    applied = pending;
    // The base turns 10% less than asked (skid-steer slip), so the rollout's arcs are never exact.
    pending = cmd.moving() ? Twist2{cmd.velocity.linear, 0.9 * cmd.velocity.angular} : Twist2{};
    for (int k = 0; k < 10; ++k) {  // integrate at 100 Hz, as the base's odometry would
      const double dt = period / 10;
      pose.yaw += applied.angular * dt;
      pose.x += applied.linear * dt * std::cos(pose.yaw);
      pose.y += applied.linear * dt * std::sin(pose.yaw);
      run.touched = run.touched || touchesLethal(costs, body(), pose);
      for (const Pole& p : poles) {
        // Distance from the pole's surface to the (unpadded) rectangle, in the robot's frame.
        const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
        const double bx = c * (p.x - pose.x) + s * (p.y - pose.y), by = -s * (p.x - pose.x) + c * (p.y - pose.y);
        const double ox = std::max(0.0, std::abs(bx) - 0.254), oy = std::max(0.0, std::abs(by) - 0.215);
        run.min_clearance = std::min(run.min_clearance, std::hypot(ox, oy) - p.r);
      }
    }
    run.seconds = (step + 1) * period;
  }
  run.end = pose;
  return run;
}

}  // namespace

TEST(NavigationLoop, PassesAPoleOnTheWayWithClearance) {
  const LoopResult run = drive({{1.5, 0.05, 0.08}}, {0, 0, 0}, {3.0, 0.0, 0.0});
  EXPECT_TRUE(run.reached) << "ended at (" << run.end.x << ", " << run.end.y << ")";
  EXPECT_FALSE(run.touched);
  EXPECT_GT(run.min_clearance, 0.05);
  EXPECT_LT(run.seconds, 15.0);
}

TEST(NavigationLoop, PassesAPoleDeadAheadAndOnEitherSide) {
  for (double y : {-0.15, 0.0, 0.15}) {
    const LoopResult run = drive({{1.5, y, 0.08}}, {0, 0, 0}, {3.0, 0.0, 0.0});
    EXPECT_TRUE(run.reached) << "pole at y " << y << ": ended at (" << run.end.x << ", " << run.end.y << ")";
    EXPECT_FALSE(run.touched) << "pole at y " << y;
    EXPECT_GT(run.min_clearance, 0.05) << "pole at y " << y;
  }
}

TEST(NavigationLoop, TurnsBackPastThePoleToAGoalBehind) {
  // From beyond the pole facing away, to the start: turn in place, then pass the pole again.
  const LoopResult run = drive({{1.5, 0.05, 0.08}}, {3.0, 0.1, 0.3}, {0.0, 0.0, 0.0});
  EXPECT_TRUE(run.reached) << "ended at (" << run.end.x << ", " << run.end.y << ")";
  EXPECT_FALSE(run.touched);
  EXPECT_GT(run.min_clearance, 0.05);
}

TEST(NavigationLoop, ThreadsAGapBetweenTwoPoles) {
  // 1.0 m between the poles' centres leaves 0.84 m for a 0.43 m wide robot.
  const LoopResult run = drive({{1.5, -0.5, 0.08}, {1.5, 0.5, 0.08}}, {0, 0, 0}, {3.0, 0.0, 0.0});
  EXPECT_TRUE(run.reached) << "ended at (" << run.end.x << ", " << run.end.y << ")";
  EXPECT_FALSE(run.touched);
  EXPECT_GT(run.min_clearance, 0.1);
}

TEST(NavigationLoop, KeepsClearOfAPoleInUnseenSpaceWhenUnknownCellsAreInflated) {
  // lidar_only with no map: around the pole all is unknown but the LiDAR's rays to it. Without
  // inflate_unknown the planner sees no cost gradient there, hugs the inscribed boundary and the
  // padded footprint ends up boxed in beside the pole.
  const LoopResult run = drive({{1.5, 0.05, 0.08}}, {0, 0, 0}, {3.0, 0.0, 0.0}, /*unseen=*/true);
  EXPECT_TRUE(run.reached) << "ended at (" << run.end.x << ", " << run.end.y << ")";
  EXPECT_FALSE(run.touched);
  EXPECT_GT(run.min_clearance, 0.1);
  const LoopResult hugging = drive({{1.5, 0.05, 0.08}}, {0, 0, 0}, {3.0, 0.0, 0.0}, true, /*inflate_unknown=*/false);
  EXPECT_LT(hugging.min_clearance, run.min_clearance - 0.05) << "the comparison no longer shows inflate_unknown's use";
}
