#include "footpath_nav/planning/walker_policy.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "footpath_nav/costmap/walker_motion.h"

namespace footpath_nav {
namespace planning {

WalkerPolicy::WalkerPolicy(const TrajectoryRollout& rollout, const costmap::Polygon& footprint, const Pose2& pose,
                           const std::vector<MovingDisc>& walkers)
    : rollout_(rollout), config_(rollout.config()), footprint_(footprint), pose_(pose), walkers_(walkers),
      standing_(0.0), evade_clearance_(-std::numeric_limits<double>::infinity()) {
  if (walkers_.empty()) return;
  standing_ = rollout_.walkerClearance(footprint_, pose_, {0.0, 0.0}, walkers_);
  for (const auto& w : walkers_)
    if (!w.turns.empty()) pacers_.push_back(w);
  // Walkers walking away (not expected to walk back after a stand) may turn back unforeseen.
  // Walking the robot's way ahead (not pacers, whose turns are foreseen): their lanes, for the
  // lane critic. Walking across it, away from the robot's line with no turn known ahead: held
  // against as walking back from where they are, for walker_turn_back_time.
  double half_width = 0.0;
  for (const auto& p : footprint_) half_width = std::max(half_width, std::abs(p.y));
  const double c = std::cos(pose_.yaw), s = std::sin(pose_.yaw), same_way = std::cos(kSameWayAngle);
  for (const auto& w : walkers_) {
    const double dx = w.x - pose_.x, dy = w.y - pose_.y, speed = std::hypot(w.vx, w.vy);
    if (w.wait > 0.0 || speed < kWalkingSpeed || std::hypot(dx, dy) > config_.walker_lane_range) continue;
    if ((w.vx * c + w.vy * s) / speed >= same_way) {
      if (config_.walker_lane_bias > 0.0 && w.turns.empty() && dx * w.vx + dy * w.vy > 0.0 && dx * c + dy * s > 0.0)
        lanes_.push_back({w.x, w.y, w.vx / speed, w.vy / speed, w.radius + half_width + config_.walker_clearance});
    } else if (std::abs(w.vx * c + w.vy * s) / speed < same_way && config_.walker_turn_back_time > 0.0 &&
               (-s * dx + c * dy) * (-s * w.vx + c * w.vy) > 0.0 &&  // leaving the robot's line
               !costmap::WalkerMotion{{w.x, w.y}, {w.vx, w.vy}, w.turns}.turnsAhead()) {
      MovingDisc back = w;
      back.vx = -w.vx, back.vy = -w.vy;
      turning_back_.push_back(back);
    }
  }
}

WalkerPolicy::Clearance WalkerPolicy::clearance(const Twist2& v) const {
  if (walkers_.empty()) return {};
  // The comfort critic reads the discs widened by their uncertainty; the veto, the discs alone.
  double widened = 0.0;
  double clearance = rollout_.walkerClearance(footprint_, pose_, v, walkers_, false, -1.0, &widened);
  if (!turning_back_.empty() && clearance >= config_.walker_clearance)
    clearance = std::min(
        clearance, rollout_.walkerClearance(footprint_, pose_, v, turning_back_, false, config_.walker_turn_back_time));
  // Clear of pacers (walkers seen to turn back) over pacer_sim_time, stopping where the sample ends
  // or driving on through (trajectory_rollout.h): this decides whether the sample may be driven,
  // not its comfort. (Asked of every walker, the stopping check left so few samples that the
  // robot evaded far more often, into table legs.)
  double allowed = clearance;
  if (!pacers_.empty() && clearance >= config_.walker_clearance) {
    const double stopping = rollout_.walkerClearance(footprint_, pose_, v, pacers_, true, config_.pacer_sim_time);
    allowed = std::min(allowed, config_.pacer_sim_time > 0.0
                                    ? std::max(stopping, rollout_.walkerClearance(footprint_, pose_, v, pacers_, false,
                                                                                  config_.pacer_sim_time))
                                    : stopping);
    if (!(config_.pacer_sim_time > 0.0)) clearance = allowed;  // stopping only: costed too
  }
  return {std::min(clearance, widened), allowed};
}

bool WalkerPolicy::vetoes(const Clearance& c, const Twist2& velocity, const Path& trajectory, bool may_evade) {
  if (walkers_.empty()) return false;
  if (c.allowed < config_.walker_comfort) in_the_way_ = true;
  if (c.allowed >= config_.walker_clearance) return false;
  if (may_evade && c.allowed > evade_clearance_) {
    evade_clearance_ = c.allowed;
    evade_.status = Command::Status::kEvading;
    evade_.velocity = velocity;
    evade_.trajectory = trajectory;
    evade_.score = c.allowed;
  }
  return true;
}

Command WalkerPolicy::whenNoneMayBeDriven(const Pose2& pose) const {
  Command out;
  out.status = Command::Status::kNoValidTrajectory;
  if (evade_.status != Command::Status::kEvading) return out;
  // Standing still would be walked into: a sample keeping more clearance than that beats it.
  if (evade_clearance_ > standing_) return evade_;
  out.status = Command::Status::kYielding;
  out.trajectory = {pose};
  return out;
}

}  // namespace planning
}  // namespace footpath_nav
