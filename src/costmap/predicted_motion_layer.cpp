#include "footpath_nav/costmap/predicted_motion_layer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

PredictedMotionLayer::PredictedMotionLayer(const MovingObstacleConfig& tracking,
                                           const PredictedMotionConfig& prediction,
                                           std::shared_ptr<ObstacleLayer> obstacles, std::uint32_t tracking_bits)
    : tracker_(tracking), prediction_(prediction), obstacles_(std::move(obstacles)), tracking_bits_(tracking_bits),
      tracked_stamp_(32, -1.0) {
  if (!(prediction.prediction_time >= 0.0) || !(prediction.time_step > 0.0) || !(prediction.padding >= 0.0))
    throw std::invalid_argument("need prediction_time >= 0, prediction_step > 0, padding >= 0");
  if (prediction.cost < 1 || prediction.cost >= INSCRIBED_INFLATED_OBSTACLE)
    throw std::invalid_argument("cost must be in 1..252 (below inscribed)");
  if (!obstacles_) throw std::invalid_argument("PredictedMotionLayer needs the obstacle layer");
  if (tracking_bits_ == 0) throw std::invalid_argument("PredictedMotionLayer needs a tracking source");
}

void PredictedMotionLayer::updateCosts(const UpdateContext& context, CostmapGrid& master) {
  // The newest reading of each tracking source, once.
  std::vector<const Observation*> newest(32, nullptr);
  for (const auto& o : context.observations) {
    if (!o.source || !(o.source->bit & tracking_bits_)) continue;
    const int k = __builtin_ctz(o.source->bit);
    if (!newest[k] || o.stamp >= newest[k]->stamp) newest[k] = &o;
  }
  for (int k = 0; k < 32; ++k)
    if (newest[k] && newest[k]->stamp > tracked_stamp_[k]) {
      tracked_stamp_[k] = newest[k]->stamp;
      track(*newest[k]);
    }
  walls_ = obstacles_->marksOf(tracking_bits_);
  markPredictedMotion(tracker_.moving(), prediction_, context.now, context.robot_x, context.robot_y,
                      context.robot_radius, walls_, master);
}

void PredictedMotionLayer::track(const Observation& reading) {
  const auto& source = *reading.source;
  std::vector<Eigen::Vector2f> points;
  points.reserve(reading.points.size());
  for (const auto& p : reading.points)
    if (p.z() >= source.min_obstacle_height && p.z() <= source.max_obstacle_height) points.push_back(p.head<2>());
  tracker_.update(points, reading.stamp, reading.origin.head<2>(), source.obstacle_range);
  // A walker's marks stay behind it where no ray crosses them (a LiDAR's rays end on what they
  // hit; ground returns are outside the height band): a trail across the robot's way. Free the
  // source's marks along the last second of each walker's way, clear of where it is now.
  for (const auto& o : tracker_.moving()) {
    const float speed = o.velocity.norm();
    for (double back = (o.radius + 0.15) / speed; back <= 1.0; back += 0.1)
      obstacles_->clearDisc(o.position.x() - o.velocity.x() * back, o.position.y() - o.velocity.y() * back,
                            o.radius + 0.05, source.bit);
  }
}

void PredictedMotionLayer::reset() {
  tracker_.clear();
  std::fill(tracked_stamp_.begin(), tracked_stamp_.end(), -1.0);
}

}  // namespace costmap
}  // namespace footpath_nav
