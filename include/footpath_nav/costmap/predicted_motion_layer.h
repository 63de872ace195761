// Marks where tracked moving obstacles are about to be: each one's disc swept along its velocity
// for prediction_time gets a high cost (not lethal), so global plans go round a walker's way or
// wait for it. Not lethal, because a sweep is space without time: lethal, it blocked the very
// arcs by which the local planner (which checks walkers in space and time) steps out of a
// walker's way, and the robot stood and was walked into. The sweep stops short of the robot.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "footpath_nav/costmap/costmap_grid.h"
#include "footpath_nav/costmap/layer.h"
#include "footpath_nav/costmap/moving_obstacle_tracker.h"
#include "footpath_nav/costmap/obstacle_layer.h"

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

// The walkers' layer: each update feeds the newest reading of every tracking source (the sources
// whose bits are in `tracking_bits`) to the tracker, frees the trail each walker leaves in those
// sources' marks of `obstacles`, and marks the tracked walkers' sweeps (markPredictedMotion),
// ending at the tracking sources' marks (what walkers cannot walk through).
class PredictedMotionLayer : public Layer {
 public:
  // Throws std::invalid_argument naming the bad parameter.
  PredictedMotionLayer(const MovingObstacleConfig& tracking, const PredictedMotionConfig& prediction,
                       std::shared_ptr<ObstacleLayer> obstacles, std::uint32_t tracking_bits);

  void updateCosts(const UpdateContext& context, CostmapGrid& master) override;
  void reset() override;  // no track kept

  const MovingObstacleTracker& tracker() const { return tracker_; }
  const PredictedMotionConfig& prediction() const { return prediction_; }
  // The tracking sources' marks at the last update, lethal; every other cell free.
  const CostmapGrid& walls() const { return walls_; }

 private:
  void track(const Observation& reading);

  MovingObstacleTracker tracker_;
  PredictedMotionConfig prediction_;
  std::shared_ptr<ObstacleLayer> obstacles_;
  std::uint32_t tracking_bits_;
  std::vector<double> tracked_stamp_;  // per source bit, the stamp of its last reading tracked
  CostmapGrid walls_;
};

}  // namespace costmap
}  // namespace footpath_nav
