// A* on the rolling local costmap, move_base global_planner's costs: with no map, the goal is
// often outside the window or not yet reachable. Outside, the plan ends at the reachable cell from
// which the whole way is cheapest, the rest of it priced as unknown cells (the nearest cell when
// that is within min_exit_distance of the start); unreachable, at the reachable cell nearest the
// goal. Either way it says so, and the robot keeps making progress while the window rolls on.
#pragma once

#include <cstdint>
#include <vector>

#include "footpath_nav/costmap/costmap_grid.h"

namespace footpath_nav {
namespace planning {

// A pose in the costmap's frame (odom): metres, and yaw in radians.
struct Pose2 {
  double x = 0.0, y = 0.0, yaw = 0.0;
};
using Path = std::vector<Pose2>;

struct GlobalPlannerConfig {
  bool allow_unknown = true;  // unknown (255) cells are traversable, as cells of `unknown_cost`
  double unknown_cost = 20.0;  // the cell cost an unknown cell counts as (0..252): a step in it
                               // costs 2.2x a free step by default, so seen footpath wins; the way
                               // on beyond the window (goal outside) is priced so too
  unsigned lethal_cost = 253;  // cells of this cost or more (inscribed, lethal) are impassable
  double neutral_cost = 50.0;  // cost of a step into a free cell (navfn, global_planner)
  double cost_factor = 3.0;  // a step into a cell of cost c costs neutral_cost + cost_factor * c
  // m: goal outside, an end cell this near the start would stop the robot short of a goal it has
  // not reached (the local planner takes the path's end for the goal): the nearest cell instead
  double min_exit_distance = 0.5;
};

struct Plan {
  enum class Status {
    kReachedGoal,  // the path ends at the goal
    kGoalOutsideGrid,  // the goal is outside the window: the path ends where leaving towards it is cheapest
    kGoalUnreachable,  // the goal is in the window but impassable or enclosed: at the reachable cell nearest it
    kStartInCollision,  // the start cell is inscribed or lethal (the robot touches an obstacle)
    kStartOutsideGrid,  // the start is not in the window
    kNoPath,  // no reachable cell is nearer the goal than the start cell
  };
  Status status = Status::kNoPath;
  // Start to end: the start pose itself, then cell centres (the goal pose itself when reached),
  // each with the yaw towards the next. Empty for kStartInCollision and kStartOutsideGrid; the
  // start alone for kNoPath.
  Path poses;
  double cost = 0.0;  // sum of the step costs along the path (diagonal steps weigh sqrt(2))

  // True when the path leads somewhere, the goal or nearer it.
  bool usable() const {
    return status == Status::kReachedGoal || status == Status::kGoalOutsideGrid || status == Status::kGoalUnreachable;
  }
};

const char* statusName(Plan::Status status);

class GlobalPlanner {
 public:
  // Throws std::invalid_argument naming the bad parameter.
  explicit GlobalPlanner(const GlobalPlannerConfig& config = {});

  const GlobalPlannerConfig& config() const { return config_; }

  // 8-connected A* (Euclidean heuristic, no cutting corners past impassable cells) from the
  // start's cell to the goal's. Not const: reuses its search buffers between calls.
  Plan plan(const costmap::CostmapGrid& costs, const Pose2& start, const Pose2& goal);

 private:
  // The step cost into a cell of this cost, or a negative value when the cell is impassable.
  double stepCost(std::uint8_t cell_cost) const;

  GlobalPlannerConfig config_;
  double step_cost_of_[256];  // stepCost() by cell cost, filled once

  // Search buffers, one entry per cell, sized to the last grid.
  std::vector<float> cost_so_far_;
  std::vector<std::int32_t> came_from_;
  std::vector<std::uint8_t> state_;  // 0 unseen, 1 open, 2 closed
  struct HeapEntry {
    float priority, cost_so_far;
    std::int32_t cell;
  };
  std::vector<HeapEntry> heap_;
};

}  // namespace planning
}  // namespace footpath_nav
