#include "footpath_nav/planning/navigation_supervisor.h"

#include <cmath>
#include <stdexcept>

namespace footpath_nav {
namespace planning {

const char* actionName(Decision::Action a) {
  switch (a) {
    case Decision::Action::kIdle:
      return "idle";
    case Decision::Action::kDrive:
      return "drive";
    case Decision::Action::kSafetyStop:
      return "safety stop";
    case Decision::Action::kConservativeReset:
      return "conservative reset";
    case Decision::Action::kRotate:
      return "rotate recovery";
    case Decision::Action::kAggressiveReset:
      return "aggressive reset";
    case Decision::Action::kSucceeded:
      return "succeeded";
    case Decision::Action::kAborted:
      return "aborted";
  }
  return "?";
}

NavigationSupervisor::NavigationSupervisor(const SupervisorConfig& c) : config_(c) {
  if (!(c.planner_patience > 0) || !(c.controller_patience > 0) || !(c.oscillation_timeout > 0))
    throw std::invalid_argument("planner_patience, controller_patience and oscillation_timeout must be > 0");
  if (!(c.rotate_speed > 0)) throw std::invalid_argument("the rotate recovery speed must be > 0");
}

void NavigationSupervisor::start(double now, const Pose2& pose) {
  active_ = true;
  last_plan_ok_ = last_control_ok_ = last_progress_ = now;
  progress_pose_ = pose;
  next_recovery_ = 0;
  rotating_ = false;
}

void NavigationSupervisor::stop() {
  active_ = false;
  rotating_ = false;
}

void NavigationSupervisor::madeProgress(const SupervisorInputs& in) {
  if (std::hypot(in.pose.x - progress_pose_.x, in.pose.y - progress_pose_.y) < config_.oscillation_distance) return;
  progress_pose_ = in.pose;
  last_progress_ = in.now;
  next_recovery_ = 0;  // as move_base: real progress earns the recoveries back
}

Decision NavigationSupervisor::step(const SupervisorInputs& in) {
  Decision d;
  if (!active_) return d;
  if (in.goal_reached) {
    stop();
    d.action = Decision::Action::kSucceeded;
    d.reason = "goal reached";
    return d;
  }
  if (!in.data_current) {
    // Never drive blind; time spent waiting for data is not the planner's fault.
    last_plan_ok_ = last_control_ok_ = last_progress_ = in.now;
    d.action = Decision::Action::kSafetyStop;
    d.reason = in.stale_reason.empty() ? "sensor data is stale" : in.stale_reason;
    return d;
  }

  if (rotating_) {
    double dyaw = std::remainder(in.pose.yaw - last_yaw_, 2 * M_PI);
    rotated_ += std::fabs(dyaw);
    last_yaw_ = in.pose.yaw;
    // As move_base's rotate_recovery: stop turning where the turn would hit something.
    if (rotated_ < 2 * M_PI - 0.1 && !in.footprint_in_collision && in.rotation_clear) {
      d.action = Decision::Action::kRotate;
      d.velocity.angular = config_.rotate_speed;
      d.reason = "recovering from: " + recovering_from_;
      return d;
    }
    rotating_ = false;
    last_plan_ok_ = last_control_ok_ = last_progress_ = in.now;
  }

  madeProgress(in);
  if (in.plan_usable) last_plan_ok_ = in.now;
  // Standing still for a walker to pass is a valid command, not a failure to find one.
  const bool control_ok =
      (in.command.moving() || in.command.status == Command::Status::kYielding) && !in.footprint_in_collision;
  if (control_ok) last_control_ok_ = in.now;

  if (in.now - last_plan_ok_ > config_.planner_patience)
    return recover(in, "no path towards the goal for " + std::to_string(int(config_.planner_patience)) + " s (" +
                           in.plan_problem + ")");
  if (in.now - last_control_ok_ > config_.controller_patience)
    return recover(in, in.footprint_in_collision
                           ? "the footprint is in a lethal cell"
                           : std::string("no valid velocity for ") + std::to_string(int(config_.controller_patience)) +
                                 " s (" + statusName(in.command.status) + ")");
  if (in.now - last_progress_ > config_.oscillation_timeout)
    return recover(in, "no progress of " + std::to_string(config_.oscillation_distance).substr(0, 4) + " m in " +
                           std::to_string(int(config_.oscillation_timeout)) + " s");

  if (in.footprint_in_collision) {
    d.action = Decision::Action::kSafetyStop;
    d.reason = "the footprint is in a lethal cell";
    return d;
  }
  d.action = control_ok ? Decision::Action::kDrive : Decision::Action::kSafetyStop;
  d.velocity = control_ok ? in.command.velocity : Twist2{};
  d.reason = control_ok ? "" : std::string("waiting: ") + statusName(in.command.status);
  return d;
}

Decision NavigationSupervisor::recover(const SupervisorInputs& in, const std::string& why) {
  Decision d;
  last_plan_ok_ = last_control_ok_ = last_progress_ = in.now;
  progress_pose_ = in.pose;
  recovering_from_ = why;
  if (!config_.recovery_behavior_enabled || next_recovery_ > 2) {
    stop();
    d.action = Decision::Action::kAborted;
    d.reason = config_.recovery_behavior_enabled
                   ? "aborted after every recovery (clearing beyond the reset distance, rotating in place, "
                     "clearing all obstacles): " +
                         why
                   : "aborted (recovery behaviours disabled): " + why;
    return d;
  }
  const int step = next_recovery_++;
  d.reason = "recovering from: " + why;
  if (step == 0) {
    d.action = Decision::Action::kConservativeReset;
  } else if (step == 1 && !in.rotation_clear) {
    // Turning here would hit an obstacle: skip to the last recovery.
    ++next_recovery_;
    d.action = Decision::Action::kAggressiveReset;
    d.reason = "recovering from: " + why + " (rotate recovery skipped: turning in place would hit an obstacle)";
  } else if (step == 1) {
    rotating_ = true;
    rotated_ = 0;
    last_yaw_ = in.pose.yaw;
    d.action = Decision::Action::kRotate;
    d.velocity.angular = config_.rotate_speed;
  } else {
    d.action = Decision::Action::kAggressiveReset;
  }
  return d;
}

}  // namespace planning
}  // namespace footpath_nav
