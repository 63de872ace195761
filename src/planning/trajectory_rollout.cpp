#include "footpath_nav/planning/trajectory_rollout.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "footpath_nav/costmap/cost_values.h"
#include "footpath_nav/planning/trajectory_critics.h"
#include "footpath_nav/planning/walker_policy.h"

namespace footpath_nav {
namespace planning {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("trajectory rollout: " + what);
}

double normalizeAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

constexpr double kHeadingRankStep = 0.05;  // rad: samples turning this close alike rank alike
constexpr double kPassingSideShare = 0.5;  // of walker_distance_bias, for switching the passing side

// Visits the costs of the cells costmap::footprintCells() lists for `placed`, the same cells by
// the same tests (its bounding box, its even-odd inside test, its within-half-a-cell-of-an-edge
// test), without building the list: the rows' edge crossings are worked out once per row, and the
// edge distances only for cells not already inside, squared unless too near the boundary to tell.
// 5-10x faster, which the rollout needs: ~170 trajectories x ~20 poses each cycle. `visit`
// returns false to stop. test_trajectory_rollout checks it against footprintCells().
template <class Visit>
void visitFootprintCells(const costmap::CostmapGrid& grid, const costmap::Polygon& placed, Visit visit) {
  const std::size_t n = placed.size();
  if (n < 3) return;
  double xmin = 1e18, xmax = -1e18, ymin = 1e18, ymax = -1e18;
  for (const auto& p : placed)
    xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x), ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
  int x0, y0, x1, y1;
  grid.worldToMapNoBounds(xmin, ymin, x0, y0);
  grid.worldToMapNoBounds(xmax, ymax, x1, y1);
  const double half = 0.5 * grid.resolution(), half2 = half * half;

  // Edge k joins placed[k] (a) to placed[k - 1] (b), in footprintCells' order and arithmetic.
  struct Edge {
    double ax, ay, bx, by, dx, dy, len2;
  };
  std::vector<Edge> e(n);
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const auto &a = placed[i], &b = placed[j];
    e[i] = {a.x, a.y, b.x, b.y, b.x - a.x, b.y - a.y, (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y)};
  }
  std::vector<double> cross(n);  // where each edge crosses the row's centre line
  const double no_crossing = -std::numeric_limits<double>::infinity();  // wx < it never holds

  for (int my = std::max(0, y0); my <= std::min(int(grid.sizeY()) - 1, y1); ++my) {
    double wx, wy;
    grid.mapToWorld(0, unsigned(my), wx, wy);
    for (std::size_t k = 0; k < n; ++k)
      cross[k] = (e[k].ay > wy) != (e[k].by > wy) ? (e[k].bx - e[k].ax) * (wy - e[k].ay) / (e[k].by - e[k].ay) + e[k].ax
                                                  : no_crossing;
    for (int mx = std::max(0, x0); mx <= std::min(int(grid.sizeX()) - 1, x1); ++mx) {
      grid.mapToWorld(unsigned(mx), unsigned(my), wx, wy);
      bool in = false;
      for (std::size_t k = 0; k < n; ++k)
        if (wx < cross[k]) in = !in;
      for (std::size_t k = 0; k < n && !in; ++k) {
        const Edge& edge = e[k];
        const double t = edge.len2 > 0
                             ? std::clamp(((wx - edge.ax) * edge.dx + (wy - edge.ay) * edge.dy) / edge.len2, 0.0, 1.0)
                             : 0.0;
        const double ex = wx - (edge.ax + t * edge.dx), ey = wy - (edge.ay + t * edge.dy), d2 = ex * ex + ey * ey;
        if (d2 < half2 * (1.0 - 1e-9)) in = true;
        else if (d2 <= half2 * (1.0 + 1e-9)) in = std::hypot(ex, ey) <= half;  // as footprintCells decides
      }
      if (in && !visit(grid.cost(unsigned(mx), unsigned(my)))) return;
    }
  }
}

// The velocities one control period of acceleration reaches, within the limits. A current
// velocity beyond a limit gives the limit (odometry overshoots a little).
struct Window {
  double lo, hi;
};
Window window(double current, double acc, double dt, double min, double max) {
  return {std::clamp(current - acc * dt, min, max), std::clamp(current + acc * dt, min, max)};
}

// `count` values evenly from lo to hi (just hi when count is 1).
double sample(const Window& w, int i, int count) {
  return count == 1 ? w.hi : w.lo + (w.hi - w.lo) * double(i) / double(count - 1);
}

}  // namespace

const char* statusName(Command::Status status) {
  switch (status) {
    case Command::Status::kFollowing:
      return "following the path";
    case Command::Status::kYielding:
      return "yielding: waiting for a walker to pass";
    case Command::Status::kEvading:
      return "evading a walker heading into the robot";
    case Command::Status::kRotatingToPath:
      return "turning in place towards the path";
    case Command::Status::kArcingToPath:
      return "arcing towards the path: no room to turn in place";
    case Command::Status::kRotatingToGoalYaw:
      return "turning in place to the goal's yaw";
    case Command::Status::kGoalReached:
      return "at the path's end (the goal, or as near it as the plan reaches)";
    case Command::Status::kNoValidTrajectory:
      return "no valid trajectory: every sample collides or leaves the costmap";
    case Command::Status::kEmptyPath:
      return "empty path";
  }
  return "unknown status";
}

TrajectoryRollout::TrajectoryRollout(const TrajectoryRolloutConfig& c) : config_(c) {
  require(c.max_vel_x > 0.0, "max_vel_x must be > 0");
  require(c.dynamic_sim_time >= 0.0, "dynamic_sim_time must be >= 0");
  require(c.walker_clearance >= 0.0, "walker_clearance must be >= 0");
  require(c.walker_uncertainty >= 0.0, "walker_uncertainty must be >= 0 (standard deviations; 0: off)");
  require(c.walker_lane_bias >= 0.0, "walker_lane_bias must be >= 0");
  require(c.walker_turn_back_time >= 0.0, "walker_turn_back_time must be >= 0 (0: off)");
  require(c.pacer_sim_time >= 0.0, "pacer_sim_time must be >= 0");
  require(c.min_vel_x <= c.max_vel_x, "min_vel_x must be <= max_vel_x");
  require(c.min_vel_x >= 0.0, "min_vel_x must be >= 0 (reversing is escape_vel's, only over seen cells)");
  require(c.escape_vel <= 0.0, "escape_vel must be <= 0 (a reversing speed, m/s; 0: never back away)");
  require(c.max_vel_theta > 0.0, "max_vel_theta must be > 0");
  require(c.min_in_place_vel_theta >= 0.0 && c.min_in_place_vel_theta <= c.max_vel_theta,
          "min_in_place_vel_theta must be in [0, max_vel_theta]");
  require(c.acc_lim_x > 0.0, "acc_lim_x must be > 0");
  require(c.acc_lim_theta > 0.0, "acc_lim_theta must be > 0");
  require(c.sim_time > 0.0, "sim_time must be > 0");
  require(c.sim_granularity > 0.0, "sim_granularity must be > 0");
  require(c.angular_sim_granularity > 0.0, "angular_sim_granularity must be > 0");
  require(c.vx_samples >= 1, "vx_samples must be >= 1");
  require(c.vtheta_samples >= 1, "vtheta_samples must be >= 1");
  require(c.controller_frequency > 0.0, "controller_frequency must be > 0");
  require(c.path_distance_bias >= 0.0, "path_distance_bias must be >= 0");
  require(c.goal_distance_bias >= 0.0, "goal_distance_bias must be >= 0");
  require(c.occdist_scale >= 0.0, "occdist_scale must be >= 0");
  require(c.xy_goal_tolerance >= 0.0, "xy_goal_tolerance must be >= 0");
  require(c.yaw_goal_tolerance >= 0.0, "yaw_goal_tolerance must be >= 0");
  require(c.rotate_to_path_angle > 0.0, "rotate_to_path_angle must be > 0");
  require(c.heading_lookahead >= 0.0, "heading_lookahead must be >= 0");
  require(c.forward_point_distance >= 0.0, "forward_point_distance must be >= 0 (0: off)");
}

bool TrajectoryRollout::goalReached(const Pose2& pose, const Pose2& goal) const {
  return std::hypot(goal.x - pose.x, goal.y - pose.y) <= config_.xy_goal_tolerance &&
         std::abs(normalizeAngle(goal.yaw - pose.yaw)) <= config_.yaw_goal_tolerance;
}

Path TrajectoryRollout::simulate(const Pose2& pose, const Twist2& velocity) const {
  const double v = velocity.linear, w = velocity.angular, t = config_.sim_time;
  const int steps = std::max({1, int(std::ceil(std::abs(v) * t / config_.sim_granularity)),
                              int(std::ceil(std::abs(w) * t / config_.angular_sim_granularity))});
  const double dt = t / steps;
  Path poses;
  poses.reserve(std::size_t(steps) + 1);
  poses.push_back(pose);
  Pose2 p = pose;
  for (int i = 0; i < steps; ++i) {
    // Exact arcs, so the checked poses lie on the path the base really drives.
    if (std::abs(w) > 1e-9) {
      const double yaw_next = p.yaw + w * dt;
      p.x += v / w * (std::sin(yaw_next) - std::sin(p.yaw));
      p.y -= v / w * (std::cos(yaw_next) - std::cos(p.yaw));
      p.yaw = yaw_next;
    } else {
      p.x += v * dt * std::cos(p.yaw);
      p.y += v * dt * std::sin(p.yaw);
    }
    poses.push_back({p.x, p.y, normalizeAngle(p.yaw)});
  }
  return poses;
}

double TrajectoryRollout::trajectoryCost(const costmap::CostmapGrid& costs, const costmap::Polygon& footprint,
                                         const Path& trajectory, bool unknown_blocks) const {
  const bool unknown_is_lethal = config_.unknown_is_lethal || unknown_blocks;
  const auto blocks = [&](std::uint8_t c) {
    return c == costmap::LETHAL_OBSTACLE || (c == costmap::NO_INFORMATION && unknown_is_lethal);
  };
  double highest = 0.0;
  for (const Pose2& p : trajectory) {
    unsigned mx, my;
    if (!costs.worldToMap(p.x, p.y, mx, my)) return -1.0;
    const std::uint8_t centre = costs.cost(mx, my);
    if (blocks(centre) || centre == costmap::INSCRIBED_INFLATED_OBSTACLE) return -1.0;
    bool collides = false;
    visitFootprintCells(costs, costmap::placeFootprint(footprint, p.x, p.y, p.yaw), [&](std::uint8_t c) {
      if (blocks(c)) {
        collides = true;
        return false;  // no need to look further
      }
      if (c != costmap::NO_INFORMATION) highest = std::max(highest, double(c));
      return true;
    });
    if (collides) return -1.0;
  }
  return highest;
}

namespace {

// Turns in place (at the lowest reachable speed) towards `target_yaw`: the sample leaving the
// least heading error after sim_time, so the turn slows as it nears the heading.
Command rotateTowards(const TrajectoryRollout& rollout, const costmap::CostmapGrid& costs,
                      const costmap::Polygon& footprint, const Pose2& pose, const Twist2& current, double target_yaw,
                      Command::Status status) {
  const TrajectoryRolloutConfig& c = rollout.config();
  const double dt = 1.0 / c.controller_frequency;
  const Window v = window(current.linear, c.acc_lim_x, dt, c.min_vel_x, c.max_vel_x);
  const Window w = window(current.angular, c.acc_lim_theta, dt, -c.max_vel_theta, c.max_vel_theta);
  double error = normalizeAngle(target_yaw - pose.yaw);
  // Nearly behind: keep turning the way the base already turns rather than flip on noise.
  if (std::abs(error) > 0.9 * M_PI && current.angular != 0.0) error = std::copysign(std::abs(error), current.angular);
  const double direction = error > 0.0 ? 1.0 : -1.0;

  std::vector<double> turns;
  for (int i = 0; i < c.vtheta_samples; ++i) {
    const double s = sample(w, i, c.vtheta_samples);
    if (s * direction >= c.min_in_place_vel_theta) turns.push_back(s);
  }
  // The window may not reach a useful turn yet (turning the other way): go as far as it allows.
  if (turns.empty()) turns.push_back(direction > 0.0 ? w.hi : w.lo);

  Command best;
  best.status = Command::Status::kNoValidTrajectory;
  double best_score = std::numeric_limits<double>::infinity();
  for (double turn : turns) {
    const Twist2 velocity{v.lo, turn};
    Path trajectory = rollout.simulate(pose, velocity);
    if (rollout.trajectoryCost(costs, footprint, trajectory) < 0.0) continue;
    const double score = std::abs(normalizeAngle(target_yaw - trajectory.back().yaw));
    if (score < best_score) {
      best_score = score;
      best.status = status;
      best.velocity = velocity;
      best.trajectory = std::move(trajectory);
      best.score = score;
    }
  }
  return best;
}

}  // namespace

double TrajectoryRollout::walkerClearance(const costmap::Polygon& footprint, const Pose2& pose, const Twist2& velocity,
                                          const std::vector<MovingDisc>& walkers, bool stop_after, double horizon,
                                          double* widened) const {
  double least = std::numeric_limits<double>::infinity(), least_widened = least;
  if (widened) *widened = least;
  if (walkers.empty() || footprint.empty()) return least;
  // Where each walker will be, step by step: straight on, turning back where it turned before
  // (walker_motion.h). They are not turned back at lethal cells: the costmap's lethal cells
  // include the camera's footpath edges, which walkers cross, so a walker stepping onto the path
  // would be predicted to bounce off it.
  std::vector<costmap::WalkerMotion> at;
  for (const auto& w : walkers)
    at.push_back({{w.x, w.y}, {w.vx, w.vy}, w.turns, w.wait, w.turn_wait, w.position_sigma, w.velocity_sigma});
  const double step = 0.1;  // s: at 1.5 m/s closing, 0.15 m between checks
  const int n = std::max(1, int(std::ceil((horizon > 0.0 ? horizon : config_.dynamic_sim_time) / step)));
  Pose2 p = pose;
  for (int k = 0; k <= n; ++k) {
    const double t = k * step;  // s from now
    if (k > 0) {  // exact unicycle integration over one step; the turn is held for sim_time only,
                  // then the path follower would straighten out
      const bool held = t <= config_.sim_time + 1e-9;
      const double v = held || !stop_after ? velocity.linear : 0.0, w = held ? velocity.angular : 0.0;
      if (std::abs(w) < 1e-6) {
        p.x += v * step * std::cos(p.yaw), p.y += v * step * std::sin(p.yaw);
      } else {
        p.x += v / w * (std::sin(p.yaw + w * step) - std::sin(p.yaw));
        p.y -= v / w * (std::cos(p.yaw + w * step) - std::cos(p.yaw));
      }
      p.yaw += w * step;
    }
    const double c = std::cos(p.yaw), s = std::sin(p.yaw);
    for (std::size_t wi = 0; wi < at.size(); ++wi) {
      auto& o = at[wi];
      if (k > 0) o.advance(step);
      // The walker's centre in the robot's frame, then its distance to the footprint polygon
      // (0 inside).
      const double wx = o.position.x() - p.x, wy = o.position.y() - p.y;
      const double lx = c * wx + s * wy, ly = -s * wx + c * wy;
      double d = std::numeric_limits<double>::infinity();
      bool inside = false;
      for (std::size_t i = 0, j = footprint.size() - 1; i < footprint.size(); j = i++) {
        const auto& a = footprint[i];
        const auto& b = footprint[j];
        if ((a.y > ly) != (b.y > ly) && lx < (b.x - a.x) * (ly - a.y) / (b.y - a.y) + a.x) inside = !inside;
        const double ex = b.x - a.x, ey = b.y - a.y, len2 = ex * ex + ey * ey;
        const double u = len2 > 0 ? std::clamp(((lx - a.x) * ex + (ly - a.y) * ey) / len2, 0.0, 1.0) : 0.0;
        d = std::min(d, std::hypot(lx - (a.x + u * ex), ly - (a.y + u * ey)));
      }
      const double gap = (inside ? 0.0 : d) - walkers[wi].radius;
      least = std::min(least, gap);
      least_widened = std::min(least_widened, gap - config_.walker_uncertainty * o.sigma());
    }
  }
  if (widened) *widened = least_widened;
  return least;
}

Command TrajectoryRollout::computePreferringPadding(const costmap::CostmapGrid& costs, const costmap::Polygon& padded,
                                                    const costmap::Polygon& body, const Pose2& pose,
                                                    const Twist2& current_velocity, const Path& global_path,
                                                    const std::vector<MovingDisc>& walkers) const {
  Command command = compute(costs, padded, pose, current_velocity, global_path, walkers);
  // Only once the padding is already broken where the robot stands: ahead of a narrowing (a glass
  // door's leaf) the robot stops and recovers rather than creeps past nearer than the padding.
  if (command.status == Command::Status::kNoValidTrajectory && trajectoryCost(costs, padded, {pose}) < 0.0) {
    command = compute(costs, body, pose, current_velocity, global_path, walkers);
    command.body_only = true;
  }
  return command;
}

Command TrajectoryRollout::compute(const costmap::CostmapGrid& costs, const costmap::Polygon& footprint,
                                   const Pose2& pose, const Twist2& current_velocity, const Path& global_path,
                                   const std::vector<MovingDisc>& walkers) const {
  Command result;
  if (global_path.empty()) return result;  // kEmptyPath

  const Pose2& goal = global_path.back();
  if (std::hypot(goal.x - pose.x, goal.y - pose.y) <= config_.xy_goal_tolerance) {
    if (goalReached(pose, goal)) {
      result.status = Command::Status::kGoalReached;
      result.trajectory = {pose};
      return result;
    }
    return rotateTowards(*this, costs, footprint, pose, current_velocity, goal.yaw,
                         Command::Status::kRotatingToGoalYaw);
  }

  // The part of the path in use: from the point nearest the robot to the local goal, the last
  // point before the path leaves the costmap.
  std::size_t nearest = 0;
  double nearest_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < global_path.size(); ++i) {
    const double d = std::hypot(global_path[i].x - pose.x, global_path[i].y - pose.y);
    if (d < nearest_distance) nearest_distance = d, nearest = i;
  }
  std::size_t local_goal = nearest;
  unsigned mx, my;
  while (local_goal + 1 < global_path.size() &&
         costs.worldToMap(global_path[local_goal + 1].x, global_path[local_goal + 1].y, mx, my))
    ++local_goal;

  const PathInUse in_use{&global_path, nearest, local_goal};

  // Where the path heads: towards its first point heading_lookahead away (or the local goal).
  std::size_t ahead = nearest;
  while (ahead < local_goal &&
         std::hypot(global_path[ahead].x - pose.x, global_path[ahead].y - pose.y) < config_.heading_lookahead)
    ++ahead;
  const double path_heading = std::atan2(global_path[ahead].y - pose.y, global_path[ahead].x - pose.x);
  WalkerPolicy policy(*this, footprint, pose, walkers);
  // A turn in place stands in a walker's way as standing still does: not while one is coming.
  bool turn_blocked = false;
  if (std::abs(normalizeAngle(path_heading - pose.yaw)) > config_.rotate_to_path_angle && !policy.walkerComing()) {
    Command turn =
        rotateTowards(*this, costs, footprint, pose, current_velocity, path_heading, Command::Status::kRotatingToPath);
    if (turn.status != Command::Status::kNoValidTrajectory) return turn;
    // Cannot turn here (the footprint's corners would sweep into a wall beside it, and the robot
    // reverses only away from walkers): the samples are ranked by how far they turn towards the
    // path first, so the robot arcs away from the wall until it can turn. Ranked by their ends
    // alone, the slowest crept on away from the path (indoor_glass: 1.3 m along the wall in 16 s,
    // facing back, until assisted).
    turn_blocked = true;
  }
  // A sample's heading error at its end to the path point `ahead`, in steps of kHeadingRankStep,
  // so that the cost decides between samples that turn about as far.
  auto headingRank = [&](const Pose2& end) {
    if (!turn_blocked) return 0.0;
    const double bearing = std::atan2(global_path[ahead].y - end.y, global_path[ahead].x - end.x);
    return std::round(std::abs(normalizeAngle(bearing - end.yaw)) / kHeadingRankStep);
  };

  // The critics (trajectory_critics.h): where a candidate ends against the path in use, what it
  // passes, and, with walkers about, the room it keeps from them.
  const bool dynamic = policy.active();
  const PathDistanceCritic path_critic(config_.path_distance_bias, in_use);
  const GoalDistanceCritic goal_critic(config_.goal_distance_bias, in_use);
  const ObstacleCritic obstacle_critic(config_.occdist_scale);
  const WalkerComfortCritic comfort_critic(config_.walker_distance_bias, config_.walker_comfort);
  const WalkerLaneCritic lane_critic(config_.walker_lane_bias, policy.lanes());
  const PassingSideCritic side_critic(config_.walker_distance_bias * kPassingSideShare, policy.walkerComing(),
                                      current_velocity);
  CriticSet critics;
  critics.add(&path_critic);
  critics.add(&goal_critic);
  critics.add(&obstacle_critic);
  if (dynamic) {
    critics.add(&comfort_critic);
    critics.add(&lane_critic);
    critics.add(&side_critic);
  }
  // Standing and turning in place end where the robot is: they differ only in where they leave it
  // facing (alignment; off near the goal, where any heading will do).
  const bool align = dynamic && config_.forward_point_distance > 0.0 &&
                     std::hypot(goal.x - pose.x, goal.y - pose.y) > config_.forward_point_distance;
  const AlignmentCritic alignment(config_.path_distance_bias, config_.forward_point_distance, in_use);
  auto aligned = [&](const Candidate& c) { return align ? alignment.cost(c) : 0.0; };

  // Standing still is scored as the zero-length trajectory it is, occupancy included: without it,
  // beside a chair's inflation (indoor_corners) standing beat every move while a walker was in
  // view 3 m off, and the robot stood for good. It is a candidate only while the walkers stay a
  // comfortable way off, and taken only when some sample was dropped or marked down for a walker.
  Candidate standing{{0.0, 0.0}, pose, 0.0, policy.standingClearance()};
  if (dynamic) standing.occupancy = std::max(0.0, trajectoryCost(costs, footprint, {pose}));
  const double stand_score =
      policy.mayStand() ? critics.standingCost(standing) : std::numeric_limits<double>::infinity();

  const double dt = 1.0 / config_.controller_frequency;
  const Window v = window(current_velocity.linear, config_.acc_lim_x, dt, config_.min_vel_x, config_.max_vel_x);
  const Window w =
      window(current_velocity.angular, config_.acc_lim_theta, dt, -config_.max_vel_theta, config_.max_vel_theta);
  std::vector<double> turns;
  for (int j = 0; j < config_.vtheta_samples; ++j) turns.push_back(sample(w, j, config_.vtheta_samples));
  if (w.lo < 0.0 && w.hi > 0.0) turns.push_back(0.0);  // straight ahead, always worth a try

  result.status = Command::Status::kNoValidTrajectory;
  double best_score = std::numeric_limits<double>::infinity();
  double best_rank = std::numeric_limits<double>::infinity();  // headingRank of the best
  double best_turn_score = std::numeric_limits<double>::infinity();  // turns in place, alignment included
  Twist2 best_turn;
  // Reversing and evading are checked on a copy of the costs in which the cells the robot stands
  // on count as seen (it is on them; the camera's blind zone under its front would block every
  // reverse), made when first needed.
  costmap::CostmapGrid seen_here;
  bool seen_here_made = false;
  auto seenHere = [&]() -> const costmap::CostmapGrid& {
    if (!seen_here_made) {
      seen_here = costs;
      for (const auto& cell :
           costmap::footprintCells(costs, costmap::placeFootprint(footprint, pose.x, pose.y, pose.yaw)))
        if (costs.cost(cell.first, cell.second) == costmap::NO_INFORMATION)
          seen_here.setCost(cell.first, cell.second, costmap::FREE_SPACE);
      seen_here_made = true;
    }
    return seen_here;
  };
  auto consider = [&](double speed, double turn) {
    // Standing still or turning in place too slowly to move the base is no trajectory.
    if (std::abs(speed) < 1e-9 && std::abs(turn) < std::max(config_.min_in_place_vel_theta, 1e-9)) return;
    const bool backing = speed < 0.0;
    Path trajectory = simulate(pose, {speed, turn});
    const double occupancy = trajectoryCost(backing ? seenHere() : costs, footprint, trajectory, backing);
    if (occupancy < 0.0) return;
    const WalkerPolicy::Clearance clearance = policy.clearance({speed, turn});
    // An evasion, as a reverse, goes over cells some sensor has seen: it is chosen for its
    // clearance alone, and beside a footpath the cells nobody has seen are the lawn beyond its
    // edge (random_outdoor_915 left the path so).
    const bool may_evade = backing || clearance.allowed >= config_.walker_clearance ||
                           trajectoryCost(seenHere(), footprint, trajectory, true) >= 0.0;
    if (policy.vetoes(clearance, {speed, turn}, trajectory, may_evade)) return;
    const Candidate candidate{{speed, turn}, trajectory.back(), occupancy, clearance.comfort};
    const double score = critics.cost(candidate);
    if (std::abs(speed) < 1e-9 && score + aligned(candidate) < best_turn_score) {
      best_turn_score = score + aligned(candidate);
      best_turn = {speed, turn};
    }
    const double rank = headingRank(candidate.end);
    if (rank < best_rank || (rank == best_rank && score < best_score)) {
      best_rank = rank;
      best_score = score;
      result.status = backing ? Command::Status::kEvading : Command::Status::kFollowing;
      result.velocity = {speed, turn};
      result.trajectory = std::move(trajectory);
      result.score = score;
    }
  };
  for (int i = 0; i < config_.vx_samples; ++i)
    for (double turn : turns) consider(sample(v, i, config_.vx_samples), turn);
  // Backing away, while standing would be walked into: at escape_vel, or as near it as one
  // control period reaches from the current speed.
  if (config_.escape_vel < 0.0 && policy.walkerComing()) {
    const double back = window(current_velocity.linear, config_.acc_lim_x, dt, config_.escape_vel, 0.0).lo;
    if (back < 0.0)
      for (double turn : turns) consider(back, turn);
  }
  // Ties go to standing: near a walker, waiting is the safe choice.
  if (policy.yields(best_score, stand_score)) {
    result = Command{};
    result.status = Command::Status::kYielding;
    result.trajectory = {pose};
    result.score = stand_score;
    return result;
  }
  // Nothing better than a turn in place, for a walker: it turns only as far as brings the robot to
  // face the path (alignment), and stands rather than turn away from it where standing is clear.
  if (align && policy.walkerInTheWay() && result.status == Command::Status::kFollowing &&
      std::abs(result.velocity.linear) < 1e-9) {
    if (policy.standsRatherThanTurn(critics.standingCost(standing) + aligned(standing), best_turn_score)) {
      result = Command{};
      result.status = Command::Status::kYielding;
      result.trajectory = {pose};
      return result;
    }
    result.velocity = best_turn;
    result.trajectory = simulate(pose, best_turn);
    result.score = best_turn_score;
  }
  if (result.status == Command::Status::kNoValidTrajectory) return policy.whenNoneMayBeDriven(pose);
  if (turn_blocked && result.status == Command::Status::kFollowing) result.status = Command::Status::kArcingToPath;
  return result;
}

}  // namespace planning
}  // namespace footpath_nav
