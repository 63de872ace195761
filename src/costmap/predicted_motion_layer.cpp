#include "footpath_nav/costmap/predicted_motion_layer.h"

#include <algorithm>
#include <cmath>

#include "footpath_nav/costmap/cost_values.h"
#include "footpath_nav/costmap/walker_motion.h"

namespace footpath_nav {
namespace costmap {

std::size_t markPredictedMotion(const std::vector<MovingObstacle>& obstacles, const PredictedMotionConfig& config,
                                double now, double robot_x, double robot_y, double robot_radius,
                                const CostmapGrid& statics, CostmapGrid& grid) {
  std::size_t marked = 0;
  const int steps = std::max(0, int(std::floor(config.prediction_time / std::max(config.time_step, 1e-3) + 1e-9)));
  for (const auto& o : obstacles) {
    if (!o.moving) continue;
    const double r = o.radius + config.padding;
    WalkerMotion motion{o.position.cast<double>(), o.velocity.cast<double>(), {}, o.wait};
    for (const auto& turn : o.turns) motion.turns.push_back(turn.cast<double>());
    const double latency = std::max(0.0, now - o.last_seen);
    motion.advance(latency);
    for (int k = 1; k <= steps; ++k) {  // k = 0, the obstacle as last seen, is the sensors' to mark
      motion.advance(config.time_step);
      const double cx = motion.position.x(), cy = motion.position.y();
      if (std::hypot(cx - robot_x, cy - robot_y) < r + robot_radius) break;
      // Walkers do not walk through walls: the sweep ends at the first static lethal cell.
      unsigned wx_cell, wy_cell;
      const bool own = std::hypot(cx - o.position.x(), cy - o.position.y()) <= o.radius + 0.25;  // its own marks
      if (!own && grid.worldToMap(cx, cy, wx_cell, wy_cell) && statics.cost(wx_cell, wy_cell) == LETHAL_OBSTACLE) break;
      grid.forEachCellInDisc(cx, cy, r, true, [&](std::size_t i) {
        auto& c = grid.cells()[i];
        if (c == LETHAL_OBSTACLE || c == INSCRIBED_INFLATED_OBSTACLE) return;
        if (c == NO_INFORMATION || c < config.cost) c = config.cost, ++marked;
      });
    }
  }
  return marked;
}

}  // namespace costmap
}  // namespace footpath_nav
