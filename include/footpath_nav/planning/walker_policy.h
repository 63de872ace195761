// How the local planner behaves near walkers, in one place: which walkers a sample is held
// against and for how long, which samples may not be driven (the veto: nearer than
// walker_clearance), the lanes the lane critic reads, and the three behaviours: yield (stand
// while a walker passes), evade (every sample would be walked into: take the one keeping the most
// clearance) and give way (pass on the side already chosen, stand rather than turn away).
// The parameters are TrajectoryRolloutConfig's walker_* and pacer_sim_time (trajectory_rollout.h).
#pragma once

#include <vector>

#include "footpath_nav/costmap/footprint.h"
#include "footpath_nav/planning/trajectory_critics.h"
#include "footpath_nav/planning/trajectory_rollout.h"

namespace footpath_nav {
namespace planning {

class WalkerPolicy {
 public:
  // A walker slower than this (m/s) has no lane and is not expected to turn back.
  static constexpr double kWalkingSpeed = 0.3;
  // Within this angle of the robot's heading a walker walks the robot's way (its lane is
  // followed); beyond it, across.
  static constexpr double kSameWayAngle = M_PI / 4;

  WalkerPolicy(const TrajectoryRollout& rollout, const costmap::Polygon& footprint, const Pose2& pose,
               const std::vector<MovingDisc>& walkers);

  bool active() const { return !walkers_.empty(); }
  // The clearance standing still keeps over dynamic_sim_time (+inf with no walkers).
  double standingClearance() const { return standing_; }
  // A walker would come nearer than walker_clearance to the robot standing here: no turn in place.
  bool walkerComing() const { return active() && standing_ < config_.walker_clearance; }
  // Standing still is a candidate (yielding) only while walkers stay walker_comfort away from it.
  bool mayStand() const { return active() && standing_ >= config_.walker_comfort; }
  const std::vector<WalkerLaneCritic::Lane>& lanes() const { return lanes_; }

  struct Clearance {
    double comfort = 0.0;  // what the comfort critic reads
    double allowed = 0.0;  // what decides whether the sample may be driven
  };
  // The sample (v, w) against the walkers over dynamic_sim_time, against those that may turn back
  // over walker_turn_back_time, and against pacers over pacer_sim_time (stopping where it ends or
  // driving on through). {0, 0} with no walkers.
  Clearance clearance(const Twist2& velocity) const;

  // Sees a valid sample's clearance; true when it may not be driven (the veto). Keeps the one
  // keeping the most clearance of those that `may_evade`, for evading.
  bool vetoes(const Clearance& c, const Twist2& velocity, const Path& trajectory, bool may_evade = true);
  // Some valid sample passed a walker nearer than walker_comfort.
  bool walkerInTheWay() const { return in_the_way_; }

  // Yield: stand when some sample was marked down for a walker and standing costs no more.
  bool yields(double best_cost, double standing_cost) const {
    return mayStand() && in_the_way_ && standing_cost <= best_cost;
  }
  // Give way rather than turn in place away from the path: stand where standing is clear.
  bool standsRatherThanTurn(double standing_cost, double turning_cost) const {
    return standing_ >= config_.walker_clearance && standing_cost <= turning_cost;
  }
  // No sample may be driven: evade when a vetoed one keeps more clearance than standing would,
  // else yield. Empty (kNoValidTrajectory) with no walkers or nothing vetoed.
  Command whenNoneMayBeDriven(const Pose2& pose) const;

 private:
  const TrajectoryRollout& rollout_;
  const TrajectoryRolloutConfig& config_;
  const costmap::Polygon& footprint_;
  Pose2 pose_;
  std::vector<MovingDisc> walkers_, pacers_, turning_back_;
  std::vector<WalkerLaneCritic::Lane> lanes_;
  double standing_;
  bool in_the_way_ = false;
  Command evade_;
  double evade_clearance_;
};

}  // namespace planning
}  // namespace footpath_nav
