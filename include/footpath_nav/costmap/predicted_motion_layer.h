// Marks where tracked moving obstacles are about to be: each one's disc swept along its velocity
// for prediction_time gets a high cost (not lethal), so global plans go round a walker's way or
// wait for it. Not lethal, because a sweep is space without time: lethal, it blocked the very
// arcs by which the local planner (which checks walkers in space and time) steps out of a
// walker's way, and the robot stood and was walked into. The sweep stops short of the robot.
#pragma once

#include <cstdint>
#include <vector>

#include "footpath_nav/costmap/costmap_grid.h"
#include "footpath_nav/costmap/moving_obstacle_tracker.h"

namespace footpath_nav {
namespace costmap {

struct PredictedMotionConfig {
  double prediction_time = 3.0;  // s ahead
  double time_step = 0.1;  // s between swept discs (at 2.5 m/s: 0.25 m, under one disc)
  double padding = 0.2;  // m added to each obstacle's radius
  std::uint8_t cost = 200;  // of a swept cell (below inscribed, 253); never lowers a cell
};

// Raises the cells of `grid` (the inflated costmap) under the swept discs (walker_motion.h: straight
// on, turning back where a pacer turned before) to config.cost, from
// `now` (each obstacle is first moved on from when it was last seen, the scan's latency) to now +
// prediction_time; returns the number of cells it raised. A sweep stops where it would reach
// the robot ((robot_x, robot_y), robot_radius: the footprint's circumscribed radius) and at a
// lethal cell of `statics` (the obstacle layer, same geometry) that is not the walker's own mark
// (walkers turn at walls).
std::size_t markPredictedMotion(const std::vector<MovingObstacle>& obstacles, const PredictedMotionConfig& config,
                                double now, double robot_x, double robot_y, double robot_radius,
                                const CostmapGrid& statics, CostmapGrid& grid);

}  // namespace costmap
}  // namespace footpath_nav
