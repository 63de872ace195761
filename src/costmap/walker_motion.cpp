#include "footpath_nav/costmap/walker_motion.h"

#include <cmath>

namespace footpath_nav {
namespace costmap {

void WalkerMotion::advance(double dt) {
  const double speed = velocity.norm();
  if (!(dt > 0.0) || !(speed > 0.0)) return;
  const Eigen::Vector2d along = velocity / speed;
  const double travel = speed * dt;
  for (const auto& turn : turns) {
    const Eigen::Vector2d to = turn - position;
    const double ahead = to.dot(along);
    const double lateral = std::abs(to.x() * along.y() - to.y() * along.x());
    if (ahead > 0.0 && ahead <= travel && lateral <= kTurnGate) {
      // Reaches the turn within this step: the rest of the step is walked back.
      position += along * (2.0 * ahead - travel);
      velocity = -velocity;
      return;
    }
  }
  position += velocity * dt;
}

}  // namespace costmap
}  // namespace footpath_nav
