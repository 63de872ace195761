// Where a tracked walker is about to be, for the costmap's sweep (predicted_motion_layer.h) and
// the planner's rollout (trajectory_rollout.h): straight on at its velocity, except that at a
// place where it turned back before (a pacing walker's ends, moving_obstacle_tracker.h) it turns
// back again; how far off that may be grows with the horizon (sigma()). Constant velocity alone had a pacer walk on
// past its turn, and the robot, judging the way free, drove into it as it came back.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "footpath_nav/costmap/costmap_grid.h"

namespace footpath_nav {
namespace costmap {

// A turn is reached when the walker passes it within this lateral distance (m): the centres of
// one walker's passes scatter by about its radius.
constexpr double kTurnGate = 0.5;

struct WalkerMotion {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> turns;
  double wait = 0.0;  // s it stands before setting off (a stopped walker, moving_obstacle_tracker.h)
  // s it stands at each turn it reaches before walking back: a pacer seen to stand at its ends
  // (indoor_glass's stands 5 s at each wall). Taken to turn straight back, it left the robot too
  // little time to cross behind it, and none to cross in the stand itself from where it waited.
  double turn_wait = 0.0;
  // m and m/s per axis, the tracker's fit (moving_obstacle_tracker.h); advance() adds up the
  // horizon they grow over.
  double position_sigma = 0.0;
  double velocity_sigma = 0.0;
  double horizon = 0.0;  // s advanced so far

  // Per-axis standard deviation (m) of where it is: a constant velocity known to velocity_sigma
  // is off by velocity_sigma * t after t s, beside the position's own scatter. (Stands and turns
  // are not made more certain: a walker may set off or turn at another moment.)
  double sigma() const;

  // Moves on dt s (dt >= 0): stands out its wait, then walks, turning back at each turn it
  // reaches on the way (and standing turn_wait there).
  void advance(double dt);
  // Adds the turn at the wall ahead (wallAhead, below) unless a known turn comes first within
  // `reach`: a walker not yet seen to turn is predicted to turn back at the wall it walks at.
  void addWallTurn(double radius, const CostmapGrid& walls, double reach);
  // Whether one of `turns` lies ahead on its way (within `reach` m, passed within kTurnGate).
  bool turnsAhead(double reach = 1e9) const;
};

// Where a walker walking on from `position` at `velocity` meets a wall: the first lethal cell of
// `walls` within `reach` m ahead, less its `radius` (beyond its own marks, radius + 0.25 m about
// it). People do not walk through walls; they stop or turn there, so the prediction turns them
// back (indoor_glass's pacer, walking to the wall across the corridor and not yet seen to turn,
// was predicted to walk on through it, and the robot drove into its lane behind it: it stopped
// at the wall and walked back into the robot). None when no wall is within reach.
std::optional<Eigen::Vector2d> wallAhead(const Eigen::Vector2d& position, const Eigen::Vector2d& velocity,
                                         double radius, const CostmapGrid& walls, double reach);

}  // namespace costmap
}  // namespace footpath_nav
