#include "footpath_nav/costmap/walker_motion.h"

#include <algorithm>
#include <cmath>

#include "footpath_nav/costmap/cost_values.h"

namespace footpath_nav {
namespace costmap {

namespace {
// The first of `turns` (but `skip`) within `reach` m ahead along the unit `along`, passed within
// kTurnGate: its index and distance ahead; turns.size() when none.
std::size_t turnAhead(const Eigen::Vector2d& position, const Eigen::Vector2d& along,
                      const std::vector<Eigen::Vector2d>& turns, double reach, std::size_t skip, double* ahead_out) {
  std::size_t at = turns.size();
  for (std::size_t i = 0; i < turns.size(); ++i) {
    const Eigen::Vector2d to = turns[i] - position;
    const double ahead = to.dot(along);
    const double lateral = std::abs(to.x() * along.y() - to.y() * along.x());
    if (i != skip && ahead > 0.0 && ahead <= reach && lateral <= kTurnGate) reach = ahead, at = i;
  }
  if (ahead_out) *ahead_out = reach;
  return at;
}
}  // namespace

double WalkerMotion::sigma() const { return std::hypot(position_sigma, velocity_sigma * horizon); }

void WalkerMotion::advance(double dt) {
  if (dt > 0.0) horizon += dt;
  // Leg by leg: each stands out the wait, then ends at the first turn ahead on the walker's way
  // (not the one it has just turned at), or when dt is used up.
  std::size_t last = turns.size();
  for (std::size_t legs = 0; dt > 0.0 && legs <= turns.size() + 1; ++legs) {
    const double stand = std::min(std::max(wait, 0.0), std::max(dt, 0.0));
    wait -= stand, dt -= stand;
    if (!(dt > 0.0)) return;
    const double speed = velocity.norm();
    if (!(speed > 0.0)) return;
    const Eigen::Vector2d along = velocity / speed;
    double reach = speed * dt;  // distance left to walk, to the turn when one comes first
    const std::size_t at = turnAhead(position, along, turns, reach, last, &reach);
    position += along * reach;
    dt -= reach / speed;
    if (at == turns.size()) return;
    velocity = -velocity;
    wait = turn_wait;
    last = at;
  }
}

std::optional<Eigen::Vector2d> wallAhead(const Eigen::Vector2d& position, const Eigen::Vector2d& velocity,
                                         double radius, const CostmapGrid& walls, double reach) {
  const double speed = velocity.norm();
  if (!(speed > 0.0) || !(reach > 0.0)) return std::nullopt;
  const Eigen::Vector2d along = velocity / speed;
  const double step = 0.5 * walls.resolution();
  for (double d = radius + 0.25; d <= radius + reach; d += step) {
    const Eigen::Vector2d p = position + along * d;
    unsigned mx, my;
    if (!walls.worldToMap(p.x(), p.y(), mx, my)) return std::nullopt;  // beyond the window: unknown
    if (walls.cost(mx, my) == LETHAL_OBSTACLE) return Eigen::Vector2d(position + along * std::max(0.0, d - radius));
  }
  return std::nullopt;
}

bool WalkerMotion::turnsAhead(double reach) const {
  const double speed = velocity.norm();
  return speed > 0.0 && turnAhead(position, velocity / speed, turns, reach, turns.size(), nullptr) < turns.size();
}

void WalkerMotion::addWallTurn(double radius, const CostmapGrid& walls, double reach) {
  if (!(velocity.norm() > 0.0) || turnsAhead(reach)) return;
  if (auto wall = wallAhead(position, velocity, radius, walls, reach)) turns.push_back(*wall);
}

}  // namespace costmap
}  // namespace footpath_nav
