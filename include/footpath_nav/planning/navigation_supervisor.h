// move_base's state machine without ROS: given, each control cycle, what the sensors, planner and
// controller say, decide whether to drive, stop for safety, run a recovery (clear obstacles beyond
// a reset distance, rotate in place, clear everything) or end the goal, with the reason in words.
#pragma once

#include <string>

#include "footpath_nav/planning/global_planner.h"
#include "footpath_nav/planning/trajectory_rollout.h"

namespace footpath_nav {
namespace planning {

struct SupervisorConfig {
  double planner_patience = 5.0;  // s without a usable plan before recovering (move_base)
  double controller_patience = 5.0;  // s without a valid velocity before recovering
  double oscillation_timeout = 10.0;  // s without moving oscillation_distance before recovering
  double oscillation_distance = 0.2;  // m
  bool recovery_behavior_enabled = true;
  double rotate_speed = 0.5;  // rad/s for the rotate-in-place recovery
};

// What the nodelet knows this cycle.
struct SupervisorInputs {
  double now = 0.0;  // s
  Pose2 pose;  // the robot in the costmap's frame
  bool data_current = true;  // the costmap and every marking source are fresh
  std::string stale_reason;  // why not, in words
  bool footprint_in_collision = false;
  bool rotation_clear = true;  // turning in place (rotate_speed) keeps the robot off lethal cells
  bool goal_reached = false;
  bool plan_usable = true;  // the global planner found a way towards the goal
  std::string plan_problem;  // why not
  Command command;  // the controller's answer
};

struct Decision {
  enum class Action {
    kIdle,  // no goal
    kDrive,  // send `velocity`
    kSafetyStop,  // send zero: stale data or collision; `reason` says which
    kConservativeReset,  // clear obstacles beyond the reset distance, then go on
    kRotate,  // recovery: send `velocity` (turn in place)
    kAggressiveReset,  // clear all obstacles, then go on
    kSucceeded,  // goal reached: send zero
    kAborted,  // gave up: send zero; `reason` says why
  };
  Action action = Action::kIdle;
  Twist2 velocity;
  std::string reason;
};

const char* actionName(Decision::Action action);

class NavigationSupervisor {
 public:
  explicit NavigationSupervisor(const SupervisorConfig& config = {});  // throws std::invalid_argument

  void start(double now, const Pose2& pose);  // a new goal (replaces any other)
  void stop();  // cancelled or preempted
  bool active() const { return active_; }

  Decision step(const SupervisorInputs& in);

 private:
  Decision recover(const SupervisorInputs& in, const std::string& why);
  void madeProgress(const SupervisorInputs& in);

  SupervisorConfig config_;
  bool active_ = false;
  double last_plan_ok_ = 0, last_control_ok_ = 0, last_progress_ = 0;
  Pose2 progress_pose_;
  int next_recovery_ = 0;  // 0 conservative reset, 1 rotate, 2 aggressive reset, 3 none left
  bool rotating_ = false;
  double rotated_ = 0, last_yaw_ = 0;
  std::string recovering_from_;
};

}  // namespace planning
}  // namespace footpath_nav
