// The local planner's critics, as dwa_local_planner's: each scores one sampled trajectory by one
// concern, with its own parameters; a sample's cost is their sum (lower is better). The sampler
// (trajectory_rollout.h) only samples, simulates and checks the footprint; which samples may be
// driven near walkers is the WalkerPolicy's (walker_policy.h).
#pragma once

#include <cstddef>
#include <vector>

#include "footpath_nav/planning/global_planner.h"
#include "footpath_nav/planning/trajectory_rollout.h"

namespace footpath_nav {
namespace planning {

// The part of the global path one control cycle follows: from the point nearest the robot to the
// local goal, the last point before the path leaves the costmap.
struct PathInUse {
  const Path* path = nullptr;
  std::size_t nearest = 0, local_goal = 0;

  // m from (x, y) to the polyline nearest..local_goal.
  double distanceTo(double x, double y) const;
  const Pose2& localGoal() const { return (*path)[local_goal]; }
};

// One candidate as the critics see it: its command, where it ends, the highest cell cost under
// the footprint along it, and the least clearance (m) it keeps from the walkers (+inf with none).
struct Candidate {
  Twist2 velocity;
  Pose2 end;
  double occupancy = 0.0;
  double clearance = 0.0;
};

class TrajectoryCritic {
 public:
  virtual ~TrajectoryCritic() = default;
  virtual const char* name() const = 0;
  virtual double cost(const Candidate& candidate) const = 0;
  // Whether standing still is scored by this critic too (standing is where the robot already is;
  // what it passes on the way is no concern of it).
  virtual bool scoresStanding() const { return true; }
};

// path_distance_bias * (m from the candidate's end to the path).
class PathDistanceCritic : public TrajectoryCritic {
 public:
  PathDistanceCritic(double path_distance_bias, const PathInUse& path) : bias_(path_distance_bias), path_(path) {}
  const char* name() const override { return "path_distance"; }
  double cost(const Candidate& c) const override { return bias_ * path_.distanceTo(c.end.x, c.end.y); }

 private:
  double bias_;
  PathInUse path_;
};

// goal_distance_bias * (m from the candidate's end to the local goal).
class GoalDistanceCritic : public TrajectoryCritic {
 public:
  GoalDistanceCritic(double goal_distance_bias, const PathInUse& path) : bias_(goal_distance_bias), path_(path) {}
  const char* name() const override { return "goal_distance"; }
  double cost(const Candidate& c) const override;

 private:
  double bias_;
  PathInUse path_;
};

// occdist_scale * (the highest cell cost under the footprint along the candidate): keeps off the
// inflation round obstacles and the footpath's edges, and, through the costmap's unseen-footpath
// price, on footpath the camera has seen.
class ObstacleCritic : public TrajectoryCritic {
 public:
  explicit ObstacleCritic(double occdist_scale) : scale_(occdist_scale) {}
  const char* name() const override { return "obstacle"; }
  double cost(const Candidate& c) const override { return scale_ * c.occupancy; }

 private:
  double scale_;
};

// walker_distance_bias * (m short of walker_comfort of the candidate's clearance from walkers):
// room to spare from a walker is worth leaving the path for.
class WalkerComfortCritic : public TrajectoryCritic {
 public:
  WalkerComfortCritic(double walker_distance_bias, double walker_comfort)
      : bias_(walker_distance_bias), comfort_(walker_comfort) {}
  const char* name() const override { return "walker_comfort"; }
  double cost(const Candidate& c) const override;
  bool scoresStanding() const override { return false; }

 private:
  double bias_, comfort_;
};

// A walker ahead walking the robot's way may turn back at any moment, unforeseen:
// walker_lane_bias * (m short of its lane's half width) for a candidate ending behind it in its
// lane (trajectory_rollout.h, walker_lane_bias).
class WalkerLaneCritic : public TrajectoryCritic {
 public:
  struct Lane {
    double x, y, ux, uy, half;  // a point of it (the walker), its unit direction, its half width
  };
  WalkerLaneCritic(double walker_lane_bias, std::vector<Lane> lanes)
      : bias_(walker_lane_bias), lanes_(std::move(lanes)) {}
  const char* name() const override { return "walker_lane"; }
  double cost(const Candidate& c) const override;

 private:
  double bias_;
  std::vector<Lane> lanes_;
};

// With a walker coming near, a candidate turning against the turn the base is making costs
// `cost`: re-deciding the passing side every period dithers left-right in front of a walker
// coming head-on.
class PassingSideCritic : public TrajectoryCritic {
 public:
  static constexpr double kTurning = 0.05;  // rad/s: below this the base is not turning either way
  PassingSideCritic(double cost, bool walker_coming, const Twist2& current)
      : cost_(cost), coming_(walker_coming), current_(current) {}
  const char* name() const override { return "passing_side"; }
  double cost(const Candidate& c) const override {
    return coming_ && c.velocity.angular * current_.angular < 0.0 && std::abs(current_.angular) > kTurning ? cost_
                                                                                                           : 0.0;
  }
  bool scoresStanding() const override { return false; }

 private:
  double cost_;
  bool coming_;
  Twist2 current_;
};

// dwa_local_planner's alignment cost, for candidates that end where the robot stands (standing,
// turning in place), which the critics above score alike: path_distance_bias * (m from the path
// of the point forward_point_distance ahead of where they leave the robot facing).
class AlignmentCritic : public TrajectoryCritic {
 public:
  AlignmentCritic(double path_distance_bias, double forward_point_distance, const PathInUse& path)
      : bias_(path_distance_bias), forward_(forward_point_distance), path_(path) {}
  const char* name() const override { return "alignment"; }
  double cost(const Candidate& c) const override;

 private:
  double bias_, forward_;
  PathInUse path_;
};

// The critics' sum for a candidate, and for standing still (the critics that score it).
class CriticSet {
 public:
  void add(const TrajectoryCritic* critic) { critics_.push_back(critic); }
  double cost(const Candidate& c) const;
  double standingCost(const Candidate& c) const;

 private:
  std::vector<const TrajectoryCritic*> critics_;
};

}  // namespace planning
}  // namespace footpath_nav
