#include "footpath_nav/planning/trajectory_critics.h"

#include <algorithm>
#include <cmath>

namespace footpath_nav {
namespace planning {

namespace {
double distanceToSegment(double px, double py, const Pose2& a, const Pose2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double t = len2 > 0.0 ? std::clamp(((px - a.x) * dx + (py - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(px - (a.x + t * dx), py - (a.y + t * dy));
}
}  // namespace

double PathInUse::distanceTo(double x, double y) const {
  const Path& p = *path;
  double d = std::hypot(x - p[nearest].x, y - p[nearest].y);
  for (std::size_t k = nearest; k < local_goal; ++k) d = std::min(d, distanceToSegment(x, y, p[k], p[k + 1]));
  return d;
}

double GoalDistanceCritic::cost(const Candidate& c) const {
  const Pose2& g = path_.localGoal();
  return bias_ * std::hypot(c.end.x - g.x, c.end.y - g.y);
}

double WalkerComfortCritic::cost(const Candidate& c) const { return bias_ * std::max(0.0, comfort_ - c.clearance); }

double WalkerLaneCritic::cost(const Candidate& c) const {
  double cost = 0.0;
  for (const auto& l : lanes_) {
    const double ex = c.end.x - l.x, ey = c.end.y - l.y;
    if (ex * l.ux + ey * l.uy >= 0.0) continue;  // not behind it
    cost += bias_ * std::max(0.0, l.half - std::abs(ex * l.uy - ey * l.ux));
  }
  return cost;
}

double AlignmentCritic::cost(const Candidate& c) const {
  const double fx = c.end.x + forward_ * std::cos(c.end.yaw), fy = c.end.y + forward_ * std::sin(c.end.yaw);
  return bias_ * path_.distanceTo(fx, fy);
}

double CriticSet::cost(const Candidate& c) const {
  double sum = 0.0;
  for (const auto* critic : critics_) sum += critic->cost(c);
  return sum;
}

double CriticSet::standingCost(const Candidate& c) const {
  double sum = 0.0;
  for (const auto* critic : critics_)
    if (critic->scoresStanding()) sum += critic->cost(c);
  return sum;
}

}  // namespace planning
}  // namespace footpath_nav
