#include "footpath_nav/planning/global_planner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "footpath_nav/costmap/cost_values.h"

namespace footpath_nav {
namespace planning {

namespace {

constexpr double kSqrt2 = 1.4142135623730951;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("global planner: " + what);
}

// Pops the lowest priority; among equals the deepest (largest cost so far), which keeps A* from
// widening over the many equal-cost cells of open space.
struct HeapOrder {
  template <class E>
  bool operator()(const E& a, const E& b) const {
    return a.priority > b.priority || (a.priority == b.priority && a.cost_so_far < b.cost_so_far);
  }
};

}  // namespace

const char* statusName(Plan::Status status) {
  switch (status) {
    case Plan::Status::kReachedGoal:
      return "reached goal";
    case Plan::Status::kGoalOutsideGrid:
      return "goal outside the costmap: planned to the reachable cell cheapest to go on from";
    case Plan::Status::kGoalUnreachable:
      return "goal unreachable: planned to the nearest reachable cell";
    case Plan::Status::kStartInCollision:
      return "start in collision (inscribed or lethal cell)";
    case Plan::Status::kStartOutsideGrid:
      return "start outside the costmap";
    case Plan::Status::kNoPath:
      return "no path: no reachable cell is nearer the goal";
  }
  return "unknown status";
}

GlobalPlanner::GlobalPlanner(const GlobalPlannerConfig& config) : config_(config) {
  require(config.lethal_cost >= 1 && config.lethal_cost <= costmap::LETHAL_OBSTACLE, "lethal_cost must be in 1..254");
  require(config.neutral_cost >= 0.0, "neutral_cost must be >= 0");
  require(config.cost_factor >= 0.0, "cost_factor must be >= 0");
  require(config.neutral_cost > 0.0 || config.cost_factor > 0.0, "neutral_cost and cost_factor must not both be 0");
  require(config.unknown_cost >= 0.0 && config.unknown_cost < 253.0, "unknown_cost must be in 0..252");
  require(config.min_exit_distance >= 0.0, "min_exit_distance must be >= 0");
  for (int c = 0; c < 256; ++c) {
    double step = config.neutral_cost + config.cost_factor * c;
    if (c == costmap::NO_INFORMATION)
      step = config.allow_unknown ? config.neutral_cost + config.cost_factor * config.unknown_cost : -1.0;
    else if (unsigned(c) >= config.lethal_cost) step = -1.0;
    step_cost_of_[c] = step;
  }
}

double GlobalPlanner::stepCost(std::uint8_t cell_cost) const { return step_cost_of_[cell_cost]; }

Plan GlobalPlanner::plan(const costmap::CostmapGrid& costs, const Pose2& start, const Pose2& goal) {
  Plan result;
  unsigned sx, sy;
  if (!costs.worldToMap(start.x, start.y, sx, sy)) {
    result.status = Plan::Status::kStartOutsideGrid;
    return result;
  }
  const std::uint8_t start_cost = costs.cost(sx, sy);
  // Unknown under the robot only means unseen; inflated-but-not-inscribed is fine to leave from.
  if (start_cost != costmap::NO_INFORMATION && start_cost >= config_.lethal_cost) {
    result.status = Plan::Status::kStartInCollision;
    return result;
  }

  const int size_x = int(costs.sizeX()), size_y = int(costs.sizeY());
  const std::size_t n = std::size_t(size_x) * size_y;
  cost_so_far_.assign(n, 0.f);
  came_from_.assign(n, -1);
  state_.assign(n, 0);
  heap_.clear();

  // The goal in (fractional) cell units; the heuristic and "nearest" are measured to it.
  const double res = costs.resolution();
  const double goal_cx = (goal.x - costs.originX()) / res - 0.5;
  const double goal_cy = (goal.y - costs.originY()) / res - 0.5;
  unsigned gx, gy;
  const bool goal_inside = costs.worldToMap(goal.x, goal.y, gx, gy);
  const std::int32_t goal_cell = goal_inside ? std::int32_t(costs.index(gx, gy)) : -1;
  const double min_step = config_.neutral_cost;  // every step costs at least this per cell length
  auto distanceToGoal = [&](int x, int y) {
    const double dx = x - goal_cx, dy = y - goal_cy;
    return std::sqrt(dx * dx + dy * dy);
  };
  auto heuristic = [&](int x, int y) { return float(min_step * distanceToGoal(x, y)); };
  const std::uint8_t* cells = costs.cells().data();
  auto passable = [&](int x, int y) { return step_cost_of_[cells[std::size_t(y) * size_x + x]] >= 0.0; };

  const std::int32_t start_cell = std::int32_t(costs.index(sx, sy));
  state_[start_cell] = 1;
  heap_.push_back({heuristic(int(sx), int(sy)), 0.f, start_cell});

  std::int32_t best_cell = start_cell;  // the closed cell nearest the goal (ties: cheapest)
  double best_distance = 1e300;
  float best_cost = 0.f;
  // With the goal outside the window, the end is the closed cell cheapest to leave from: its cost
  // so far plus the way on from it priced as unknown cells. The nearest cell alone would take any
  // detour, however dear (round the far end of the footpath's edge and back over the grass), that
  // gains a little distance.
  const double exit_step = std::max(min_step, config_.neutral_cost + config_.cost_factor * config_.unknown_cost);
  std::int32_t exit_cell = start_cell;
  double exit_score = 1e300;
  bool reached = false;

  static const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static const int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), HeapOrder());
    const HeapEntry top = heap_.back();
    heap_.pop_back();
    if (state_[top.cell] == 2 || top.cost_so_far > cost_so_far_[top.cell]) continue;  // stale entry
    state_[top.cell] = 2;
    const int x = top.cell % size_x, y = top.cell / size_x;

    // Distances equal but for rounding (cells symmetric about the goal) count as ties.
    const double distance = distanceToGoal(x, y);
    if (distance < best_distance - 1e-9 || (distance <= best_distance + 1e-9 && top.cost_so_far < best_cost)) {
      best_distance = distance, best_cost = top.cost_so_far, best_cell = top.cell;
    }
    if (!goal_inside && top.cost_so_far + exit_step * distance < exit_score)
      exit_score = top.cost_so_far + exit_step * distance, exit_cell = top.cell;
    if (top.cell == goal_cell) {
      reached = true;
      break;
    }

    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= size_x || ny >= size_y) continue;
      const std::int32_t next = std::int32_t(std::size_t(ny) * size_x + nx);
      if (state_[next] == 2) continue;
      const double step = step_cost_of_[cells[next]];
      if (step < 0.0) continue;
      // A diagonal step may not squeeze between impassable cells: the centre would graze them.
      if (k >= 4 && (!passable(nx, y) || !passable(x, ny))) continue;
      const float g = top.cost_so_far + float(k >= 4 ? step * kSqrt2 : step);
      if (state_[next] == 1 && g >= cost_so_far_[next]) continue;
      state_[next] = 1;
      cost_so_far_[next] = g;
      came_from_[next] = top.cell;
      heap_.push_back({g + heuristic(nx, ny), g, next});
      std::push_heap(heap_.begin(), heap_.end(), HeapOrder());
    }
  }

  // Where leaving from the start or next to it is cheapest, the nearest cell keeps the robot
  // moving: the way on leads away from the goal for a while, or through cells dearer than the
  // unknown price (a 1.2 m corridor's inflation, indoor_corridors with the LiDAR alone: the plan
  // ended at its mouth, where the robot stood as at a goal until recovered).
  const auto cellDistance = [&](std::int32_t a, std::int32_t b) {
    return res * std::hypot(double(a % size_x - b % size_x), double(a / size_x - b / size_x));
  };
  if (!goal_inside && cellDistance(exit_cell, start_cell) >= config_.min_exit_distance) best_cell = exit_cell;
  if (reached) {
    result.status = Plan::Status::kReachedGoal;
  } else if (best_cell == start_cell) {
    result.status = Plan::Status::kNoPath;
    result.poses.push_back(start);
    return result;
  } else {
    result.status = goal_inside ? Plan::Status::kGoalUnreachable : Plan::Status::kGoalOutsideGrid;
  }

  // Walk back from the end cell, then reverse into start-to-end order.
  const std::int32_t end_cell = reached ? goal_cell : best_cell;
  result.cost = cost_so_far_[end_cell];
  for (std::int32_t c = end_cell; c != -1; c = came_from_[c]) {
    Pose2 p;
    costs.mapToWorld(unsigned(c % size_x), unsigned(c / size_x), p.x, p.y);
    result.poses.push_back(p);
  }
  std::reverse(result.poses.begin(), result.poses.end());
  result.poses.front() = start;
  if (reached) {
    if (result.poses.size() == 1) result.poses.push_back(goal);  // start and goal share a cell
    else result.poses.back() = goal;
  }
  for (std::size_t i = 1; i + 1 < result.poses.size(); ++i)
    result.poses[i].yaw =
        std::atan2(result.poses[i + 1].y - result.poses[i].y, result.poses[i + 1].x - result.poses[i].x);
  if (!reached) {
    const Pose2 &last = result.poses.back(), &before = result.poses[result.poses.size() - 2];
    result.poses.back().yaw = std::atan2(last.y - before.y, last.x - before.x);
  }
  return result;
}

}  // namespace planning
}  // namespace footpath_nav
