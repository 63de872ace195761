// footpath_nav/Planner: move_base's interfaces (the move_base action, move_base_simple/goal,
// cmd_vel, ~plan, ~local_plan) over the rolling costmap: A* towards the goal, trajectory rollout
// to follow it, move_base's recoveries, and a zero-velocity stop when data is stale.
#include <chrono>
#include <future>
#include <mutex>

#include <actionlib/server/simple_action_server.h>
#include <dynamic_reconfigure/server.h>
#include <diagnostic_msgs/DiagnosticStatus.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <std_srvs/Empty.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>

#include "footpath_nav/PlannerConfig.h"
#include "footpath_nav/costmap/cost_values.h"
#include "footpath_nav/planning/global_planner.h"
#include "footpath_nav/planning/navigation_supervisor.h"
#include "footpath_nav/planning/trajectory_rollout.h"
#include "footpath_nav/ros/config_error_reminder.h"
#include "footpath_nav/ros/footprint_param.h"
#include "footpath_nav/ros/tf_listener.h"
#include "footpath_nav/ros/cost_grid.h"
#include "footpath_nav/ros/walker_array.h"
#include "footpath_nav/ros/wall_throttle.h"
#include "footpath_nav/ros/param_defaults.h"

namespace footpath_nav {

using namespace planning;
using Server = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;

namespace {
double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}
}  // namespace

class PlannerNodelet : public nodelet::Nodelet {
 public:
  // Unloading must not crash the manager: stop every callback source before the state goes.
  ~PlannerNodelet() override {
    config_error_.stop();
    control_timer_.stop();
    for (auto* sub : {&costmap_sub_, &status_sub_, &odom_sub_, &simple_goal_sub_}) sub->shutdown();
    reconfigure_.reset();
    server_.reset();
    if (reset_call_.valid()) reset_call_.wait();
  }

 private:
  std::mutex mutex_;  // first member, so it outlives everything that locks it
  ConfigErrorReminder config_error_;

 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try {
      readParams(pnh);
    } catch (const std::exception& e) {
      // A config error: say so loudly now and keep saying it, but leave the manager running.
      config_error_.report(
          nh, getName(),
          "Planner: bad configuration in " + pnh.getNamespace() + ": " + e.what() + "; the planner is disabled");
      return;
    }
    tf_ = std::make_shared<tf2_ros::Buffer>();
    listener_ = std::make_shared<TfListener>(*tf_, getName());
    cmd_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 1);
    plan_pub_ = pnh.advertise<nav_msgs::Path>("plan", 1, true);
    local_plan_pub_ = pnh.advertise<nav_msgs::Path>("local_plan", 1);
    costmap_sub_ = nh.subscribe("costs", 1, &PlannerNodelet::costmapCb, this);
    status_sub_ = nh.subscribe("costmap_status", 1, &PlannerNodelet::statusCb, this);
    odom_sub_ = nh.subscribe("odom", 1, &PlannerNodelet::odomCb, this);
    simple_goal_sub_ = nh.subscribe("move_base_simple/goal", 1, &PlannerNodelet::simpleGoalCb, this);
    moving_sub_ = nh.subscribe("walkers", 1, &PlannerNodelet::movingCb, this);
    reset_client_ = nh.serviceClient<std_srvs::Empty>("costmap_reset");
    clear_client_ = nh.serviceClient<std_srvs::Empty>("costmap_clear");

    // After the checks of readParams (dynamic_reconfigure clamps to the .cfg's ranges silently).
    reconfigure_ = std::make_unique<dynamic_reconfigure::Server<PlannerConfig>>(
        reconfigure_mutex_, ros::NodeHandle(pnh, "TrajectoryPlannerROS"));
    reconfigure_->setCallback(
        boost::bind(&PlannerNodelet::reconfigure, this, boost::placeholders::_1, boost::placeholders::_2));

    server_ = std::make_unique<Server>(nh, "move_base", false);
    server_->registerGoalCallback([this] { acceptGoal(); });
    server_->registerPreemptCallback([this] { preempt(); });
    server_->start();
    control_timer_ = nh.createTimer(ros::Duration(1.0 / controller_frequency_), &PlannerNodelet::control, this);
    NODELET_INFO("Planner: move_base action ready, %s -> %s, max %.2f m/s, %.2f rad/s", global_frame_.c_str(),
                 robot_frame_.c_str(), rollout_->config().max_vel_x, rollout_->config().max_vel_theta);
  }

  void readParams(ros::NodeHandle& pnh) {
    readParam(pnh, "global_frame", global_frame_, "odom");
    readParam(pnh, "robot_base_frame", robot_frame_, "base_link");
    readParam(pnh, "controller_frequency", controller_frequency_, 10.0);
    readParam(pnh, "planner_frequency", planner_frequency_, 2.0);
    readParam(pnh, "costmap_timeout", costmap_timeout_, 1.0);
    if (!(controller_frequency_ > 0) || !(planner_frequency_ > 0) || !(costmap_timeout_ > 0))
      throw std::invalid_argument("controller_frequency, planner_frequency and costmap_timeout must be > 0");
    footprint_ = readFootprint(pnh, &body_);

    GlobalPlannerConfig g;
    ros::NodeHandle gnh(pnh, "GlobalPlanner");
    readParam(gnh, "allow_unknown", g.allow_unknown, g.allow_unknown);
    readParam(gnh, "neutral_cost", g.neutral_cost, g.neutral_cost);
    readParam(gnh, "cost_factor", g.cost_factor, g.cost_factor);
    int lethal_cost = int(g.lethal_cost);
    readParam(gnh, "lethal_cost", lethal_cost, lethal_cost);
    if (lethal_cost < 1 || lethal_cost > 254)
      throw std::invalid_argument("GlobalPlanner/lethal_cost must be in 1..254");
    g.lethal_cost = unsigned(lethal_cost);
    readParam(gnh, "unknown_cost", g.unknown_cost, g.unknown_cost);
    readParam(gnh, "min_exit_distance", g.min_exit_distance, g.min_exit_distance);
    planner_ = std::make_unique<GlobalPlanner>(g);

    TrajectoryRolloutConfig t;
    ros::NodeHandle tnh(pnh, "TrajectoryPlannerROS");
    // The run-time tunables' defaults are cfg/Planner.cfg's (the Jackal's, as config/planner.yaml);
    // TrajectoryRolloutConfig's are the library's.
    const PlannerConfig d = PlannerConfig::__getDefault__();
    readParam(tnh, "max_vel_x", t.max_vel_x, d.max_vel_x);
    readParam(tnh, "min_vel_x", t.min_vel_x, d.min_vel_x);
    readParam(tnh, "max_vel_theta", t.max_vel_theta, t.max_vel_theta);
    readParam(tnh, "min_in_place_vel_theta", t.min_in_place_vel_theta, t.min_in_place_vel_theta);
    readParam(tnh, "acc_lim_x", t.acc_lim_x, d.acc_lim_x);
    readParam(tnh, "acc_lim_theta", t.acc_lim_theta, d.acc_lim_theta);
    readParam(tnh, "sim_time", t.sim_time, d.sim_time);
    readParam(tnh, "vx_samples", t.vx_samples, d.vx_samples);
    readParam(tnh, "vtheta_samples", t.vtheta_samples, d.vtheta_samples);
    readParam(tnh, "path_distance_bias", t.path_distance_bias, d.path_distance_bias);
    readParam(tnh, "goal_distance_bias", t.goal_distance_bias, d.goal_distance_bias);
    readParam(tnh, "occdist_scale", t.occdist_scale, d.occdist_scale);
    readParam(tnh, "xy_goal_tolerance", t.xy_goal_tolerance, d.xy_goal_tolerance);
    readParam(tnh, "yaw_goal_tolerance", t.yaw_goal_tolerance, t.yaw_goal_tolerance);
    readParam(tnh, "dynamic_sim_time", t.dynamic_sim_time, d.dynamic_sim_time);
    readParam(tnh, "walker_clearance", t.walker_clearance, d.walker_clearance);
    readParam(tnh, "walker_uncertainty", t.walker_uncertainty, t.walker_uncertainty);
    readParam(tnh, "walker_comfort", t.walker_comfort, d.walker_comfort);
    readParam(tnh, "walker_distance_bias", t.walker_distance_bias, t.walker_distance_bias);
    readParam(tnh, "walker_lane_bias", t.walker_lane_bias, t.walker_lane_bias);
    readParam(tnh, "walker_lane_range", t.walker_lane_range, t.walker_lane_range);
    readParam(tnh, "walker_turn_back_time", t.walker_turn_back_time, t.walker_turn_back_time);
    readParam(tnh, "pacer_sim_time", t.pacer_sim_time, t.pacer_sim_time);
    readParam(tnh, "forward_point_distance", t.forward_point_distance, t.forward_point_distance);
    readParam(tnh, "escape_vel", t.escape_vel, t.escape_vel);
    t.controller_frequency = controller_frequency_;
    rollout_ = std::make_unique<TrajectoryRollout>(t);
    forEachRuntimeParam(accepted_, t, [](auto& runtime, auto& rollout) { runtime = rollout; });

    SupervisorConfig s;
    readParam(pnh, "planner_patience", s.planner_patience, s.planner_patience);
    readParam(pnh, "controller_patience", s.controller_patience, s.controller_patience);
    readParam(pnh, "oscillation_timeout", s.oscillation_timeout, s.oscillation_timeout);
    readParam(pnh, "oscillation_distance", s.oscillation_distance, s.oscillation_distance);
    readParam(pnh, "recovery_behavior_enabled", s.recovery_behavior_enabled, s.recovery_behavior_enabled);
    s.rotate_speed = rotate_speed_ = std::max(t.min_in_place_vel_theta, std::min(0.5, t.max_vel_theta));
    supervisor_ = std::make_unique<NavigationSupervisor>(s);
  }

  // The parameters of cfg/Planner.cfg, each with its TrajectoryRolloutConfig field.
  template <class Visit>
  static void forEachRuntimeParam(PlannerConfig& c, TrajectoryRolloutConfig& t, Visit visit) {
    visit(c.max_vel_x, t.max_vel_x), visit(c.min_vel_x, t.min_vel_x), visit(c.acc_lim_x, t.acc_lim_x);
    visit(c.acc_lim_theta, t.acc_lim_theta), visit(c.sim_time, t.sim_time);
    visit(c.vx_samples, t.vx_samples), visit(c.vtheta_samples, t.vtheta_samples);
    visit(c.path_distance_bias, t.path_distance_bias), visit(c.goal_distance_bias, t.goal_distance_bias);
    visit(c.occdist_scale, t.occdist_scale), visit(c.xy_goal_tolerance, t.xy_goal_tolerance);
    visit(c.dynamic_sim_time, t.dynamic_sim_time), visit(c.walker_clearance, t.walker_clearance);
    visit(c.walker_comfort, t.walker_comfort);
  }

  // A new rollout from the next control cycle on; a setting it refuses keeps the current one,
  // and the server reports the kept values back.
  void reconfigure(PlannerConfig& c, uint32_t /*level*/) {
    std::lock_guard<std::mutex> lock(mutex_);
    TrajectoryRolloutConfig t = rollout_->config();
    forEachRuntimeParam(c, t, [](auto& runtime, auto& rollout) { rollout = runtime; });
    try {
      rollout_ = std::make_unique<TrajectoryRollout>(t);
      accepted_ = c;
    } catch (const std::exception& e) {
      NODELET_ERROR("Planner: reconfigure refused: %s; the planner keeps its settings", e.what());
      c = accepted_;
    }
  }

  // ---- inputs
  // The Costmap's exact costs (footpath_nav/CostGrid; ros/cost_grid.h).
  void costmapCb(const CostGrid::ConstPtr& grid) {
    if (grid->header.frame_id != global_frame_) {
      NODELET_ERROR_THROTTLE(5.0, "Planner: the costmap is in '%s', expected global_frame '%s'; ignoring it",
                             grid->header.frame_id.c_str(), global_frame_.c_str());
      return;
    }
    costmap::CostmapGrid costs;
    std::string error;
    if (!fromCostGrid(*grid, costs, error)) {
      NODELET_ERROR_THROTTLE(5.0, "Planner: the costmap on %s is malformed (%s); ignoring it",
                             costmap_sub_.getTopic().c_str(), error.c_str());
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    costs_ = std::move(costs);
    costmap_stamp_ = grid->header.stamp;
  }

  void statusCb(const diagnostic_msgs::DiagnosticStatus::ConstPtr& status) {
    std::lock_guard<std::mutex> lock(mutex_);
    sources_ok_ = status->level == diagnostic_msgs::DiagnosticStatus::OK;
    sources_problem_ = status->message;
  }

  void odomCb(const nav_msgs::Odometry::ConstPtr& odom) {
    std::lock_guard<std::mutex> lock(mutex_);
    velocity_.linear = odom->twist.twist.linear.x;
    velocity_.angular = odom->twist.twist.angular.z;
    have_odom_ = true;
  }

  // ---- goals
  bool toGlobal(const geometry_msgs::PoseStamped& in, Pose2& out, std::string& why) {
    geometry_msgs::PoseStamped p;
    try {
      // The latest transform: a goal is a place, and the robot may have moved since it was sent.
      geometry_msgs::PoseStamped latest = in;
      latest.header.stamp = ros::Time(0);
      p = tf_->transform(latest, global_frame_, ros::Duration(0.5));
    } catch (const tf2::TransformException& e) {
      why = "goal frame '" + in.header.frame_id + "' cannot be transformed to '" + global_frame_ + "': " + e.what();
      return false;
    }
    out = Pose2{p.pose.position.x, p.pose.position.y, yawOf(p.pose.orientation)};
    if (!std::isfinite(out.x) || !std::isfinite(out.y) || !std::isfinite(out.yaw)) {
      why = "the goal pose is not finite";
      return false;
    }
    unsigned mx, my;
    // Lethal, or inscribed: the robot's centre there would put its body on an obstacle (a pole
    // seen by its surface has inscribed cells, not lethal ones, at its centre).
    if (costs_.sizeX() && costs_.worldToMap(out.x, out.y, mx, my)) {
      const std::uint8_t c = costs_.cost(mx, my);
      if (c == costmap::LETHAL_OBSTACLE || c == costmap::INSCRIBED_INFLATED_OBSTACLE) {
        why = "the goal is inside an obstacle (costmap cell " + std::to_string(int(c)) +
              " at its position: the robot would touch it there); choose a goal in free space";
        return false;
      }
    }
    return true;
  }

  void acceptGoal() {
    const auto goal = server_->acceptNewGoal();
    std::lock_guard<std::mutex> lock(mutex_);
    std::string why;
    if (!toGlobal(goal->target_pose, goal_, why)) {
      NODELET_ERROR("Planner: rejected goal: %s", why.c_str());
      server_->setAborted(move_base_msgs::MoveBaseResult(), why);
      return;
    }
    startGoal("move_base action");
  }

  void simpleGoalCb(const geometry_msgs::PoseStamped::ConstPtr& goal) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string why;
    if (!toGlobal(*goal, goal_, why)) {
      NODELET_ERROR("Planner: rejected move_base_simple/goal: %s", why.c_str());
      return;
    }
    if (server_->isActive())
      server_->setPreempted(move_base_msgs::MoveBaseResult(), "replaced by move_base_simple/goal");
    startGoal("move_base_simple/goal");
  }

  void startGoal(const char* from) {
    Pose2 pose;
    supervisor_->start(ros::Time::now().toSec(), robotPose(pose) ? pose : Pose2{});
    path_.clear();
    last_plan_ = ros::Time(0);
    NODELET_INFO("Planner: new goal (%.2f, %.2f, %.2f rad) in %s from %s", goal_.x, goal_.y, goal_.yaw,
                 global_frame_.c_str(), from);
  }

  void preempt() {
    std::lock_guard<std::mutex> lock(mutex_);
    supervisor_->stop();
    publishZero();
    if (server_->isActive()) server_->setPreempted(move_base_msgs::MoveBaseResult(), "cancelled");
    NODELET_INFO("Planner: goal cancelled");
  }

  bool robotPose(Pose2& pose) {
    try {
      const auto t = tf_->lookupTransform(global_frame_, robot_frame_, ros::Time(0));
      pose = Pose2{t.transform.translation.x, t.transform.translation.y, yawOf(t.transform.rotation)};
      return true;
    } catch (const tf2::TransformException& e) {
      NODELET_ERROR_THROTTLE(5.0, "Planner: no robot pose (%s); stopping", e.what());
      return false;
    }
  }

  // ---- the control cycle
  void control(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!supervisor_->active()) return;
    const ros::Time now = ros::Time::now();
    if (now < last_control_) {
      // A looping bag or a restarted simulator: stamps kept are in the future. Wait for a fresh
      // costmap and pose, replan, and restart the patience clocks (the goal stays).
      // (The tf buffer is cleared by TfListener, before the new timeline's first transform.)
      if (jump_log_.ready()) {  // a fast looping bag jumps every second
        NODELET_WARN(
            "Planner: time moved backwards (%.3f -> %.3f s); replanning from fresh data (said once per "
            "10 s)",
            last_control_.toSec(), now.toSec());
      }
      costmap_stamp_ = last_plan_ = ros::Time(0);
      path_.clear();
      supervisor_->start(now.toSec(), Pose2{});
    }
    last_control_ = now;
    SupervisorInputs in;
    in.now = now.toSec();
    const bool have_pose = robotPose(in.pose);
    const double age = costmap_stamp_.isZero() ? 1e9 : (now - costmap_stamp_).toSec();
    in.data_current = have_pose && age <= costmap_timeout_ && sources_ok_;
    if (!have_pose) in.stale_reason = "no robot pose from tf";
    else if (age > costmap_timeout_)
      in.stale_reason =
          costmap_stamp_.isZero() ? "no costmap yet" : "the costmap is " + std::to_string(age).substr(0, 4) + " s old";
    else if (!sources_ok_) in.stale_reason = "costmap: " + sources_problem_;

    if (in.data_current) {
      in.goal_reached = rollout_->goalReached(in.pose, goal_);
      in.footprint_in_collision = footprintInLethal(in.pose);
      in.rotation_clear = rotationClear(in.pose);
      if (path_.empty() || (now - last_plan_).toSec() >= 1.0 / planner_frequency_) replan(in);
      in.plan_usable = plan_usable_;
      in.plan_problem = plan_problem_;
      if (!in.goal_reached) {
        in.command =
            rollout_->computePreferringPadding(costs_, footprint_, body_, in.pose, velocity(), path_, walkers(now));
        if (in.command.body_only)
          NODELET_WARN_THROTTLE(5.0,
                                "Planner: wedged inside footprint_padding (an obstacle within it where the robot "
                                "stands); moving with the robot's body footprint until clear: %s",
                                planning::statusName(in.command.status));
      }
    }
    const Decision d = supervisor_->step(in);
    act(d, in);
  }

  Twist2 velocity() const { return have_odom_ ? velocity_ : last_cmd_; }

  // The Costmap's walkers (footpath_nav/WalkerArray; ros/walker_array.h), moved on to `now` in
  // walkers(); none when the latest are over 1 s old.
  void movingCb(const WalkerArray::ConstPtr& msg) {
    DecodedWalkers in = fromWalkerArray(*msg, global_frame_);
    if (!in.foreign_frame.empty())
      NODELET_ERROR_THROTTLE(5.0, "Planner: walkers in '%s', not the planner's '%s'; ignoring them",
                             in.foreign_frame.c_str(), global_frame_.c_str());
    if (in.malformed)
      NODELET_ERROR_THROTTLE(5.0,
                             "Planner: %zu walkers on %s have a value that is not finite, a radius <= 0 or a "
                             "negative wait; ignoring them",
                             in.malformed, moving_sub_.getTopic().c_str());
    std::lock_guard<std::mutex> lock(mutex_);
    moving_ = std::move(in.walkers);
    if (!moving_.empty()) moving_stamp_ = in.stamp;
  }

  std::vector<MovingDisc> walkers(const ros::Time& now) const {
    const double age = (now - moving_stamp_).toSec();
    if (moving_.empty() || age > 1.0 || age < -1.0) return {};
    std::vector<MovingDisc> out = moving_;
    for (auto& d : out) {
      costmap::WalkerMotion m{{d.x, d.y},  {d.vx, d.vy},     d.turns,         d.wait,
                              d.turn_wait, d.position_sigma, d.velocity_sigma};
      m.advance(std::max(0.0, age));
      d.x = m.position.x(), d.y = m.position.y(), d.vx = m.velocity.x(), d.vy = m.velocity.y();
      d.wait = m.wait;
      d.position_sigma = m.sigma();
    }
    return out;
  }

  // The first lethal cell under the robot's body (the unpadded footprint) at `pose`, if any.
  bool bodyOnLethal(const Pose2& pose, double* wx = nullptr, double* wy = nullptr) const {
    for (const auto& c : costmap::footprintCells(costs_, costmap::placeFootprint(body_, pose.x, pose.y, pose.yaw)))
      if (costs_.cost(c.first, c.second) == costmap::LETHAL_OBSTACLE) {
        if (wx && wy) costs_.mapToWorld(c.first, c.second, *wx, *wy);
        return true;
      }
    return false;
  }

  // Turning in place at the recovery's speed for sim_time keeps the robot's body off lethal cells.
  bool rotationClear(const Pose2& pose) const {
    for (const Pose2& p : rollout_->simulate(pose, Twist2{0.0, rotate_speed_}))
      if (bodyOnLethal(p)) return false;
    return true;
  }

  bool footprintInLethal(const Pose2& pose) const {
    double wx, wy;
    if (!bodyOnLethal(pose, &wx, &wy)) return false;
    NODELET_WARN_THROTTLE(2.0, "Planner: the robot at (%.2f, %.2f) touches the lethal cell at (%.2f, %.2f)", pose.x,
                          pose.y, wx, wy);
    return true;
  }

  void replan(const SupervisorInputs& in) {
    last_plan_ = ros::Time::now();
    const Plan plan = planner_->plan(costs_, in.pose, goal_);
    plan_usable_ = plan.usable();
    plan_problem_ = statusName(plan.status);
    if (plan_usable_) path_ = plan.poses;
    publishPath(plan_pub_, plan.poses);
  }

  // The reset/clear service is called from its own thread. Called here, under mutex_, it
  // deadlocked the manager: the costmap's service handler waits for a free worker thread while
  // the others wait for mutex_ (odom and costmap callbacks), so the robot stood still forever
  // after its first recovery (seen in a trial). One call at a time; a recovery that comes while
  // one is in flight skips its call (the costmap is being reset anyway).
  void callCostmap(ros::ServiceClient client) {
    if (reset_call_.valid() && reset_call_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
    const std::string name = getName();
    reset_call_ = std::async(std::launch::async, [client, name]() mutable {
      std_srvs::Empty e;
      if (!client.call(e))
        ROS_ERROR_THROTTLE_NAMED(5.0, name, "Planner: could not call %s; is the Costmap nodelet running?",
                                 client.getService().c_str());
    });
  }

  void act(const Decision& d, const SupervisorInputs& in) {
    using A = Decision::Action;
    switch (d.action) {
      case A::kIdle:
        return;
      case A::kDrive:
      case A::kRotate:
        publishVelocity(d.velocity);
        // Say when the walkers start and stop deciding what the robot does (once per change).
        if (in.command.status != last_status_ &&
            (in.command.status == Command::Status::kYielding || in.command.status == Command::Status::kEvading ||
             last_status_ == Command::Status::kYielding || last_status_ == Command::Status::kEvading))
          NODELET_INFO("Planner: %s", statusName(in.command.status));
        last_status_ = in.command.status;
        break;
      case A::kSafetyStop:
        publishZero();
        NODELET_WARN_THROTTLE(2.0, "Planner: stopped: %s", d.reason.c_str());
        break;
      case A::kConservativeReset:
      case A::kAggressiveReset: {
        publishZero();
        NODELET_WARN("Planner: %s, %s", actionName(d.action), d.reason.c_str());
        callCostmap(d.action == A::kConservativeReset ? reset_client_ : clear_client_);
        path_.clear();
        break;
      }
      case A::kSucceeded:
        publishZero();
        NODELET_INFO("Planner: goal reached");
        if (server_->isActive()) server_->setSucceeded(move_base_msgs::MoveBaseResult(), "goal reached");
        return;
      case A::kAborted:
        publishZero();
        NODELET_ERROR("Planner: %s", d.reason.c_str());
        if (server_->isActive()) server_->setAborted(move_base_msgs::MoveBaseResult(), d.reason);
        return;
    }
    if (d.action == A::kDrive || d.action == A::kRotate) {
      if (!in.command.trajectory.empty()) publishPath(local_plan_pub_, in.command.trajectory);
    }
    if (server_->isActive()) {
      move_base_msgs::MoveBaseFeedback feedback;
      feedback.base_position.header.stamp = ros::Time::now();
      feedback.base_position.header.frame_id = global_frame_;
      feedback.base_position.pose.position.x = in.pose.x;
      feedback.base_position.pose.position.y = in.pose.y;
      feedback.base_position.pose.orientation.z = std::sin(in.pose.yaw / 2);
      feedback.base_position.pose.orientation.w = std::cos(in.pose.yaw / 2);
      server_->publishFeedback(feedback);
    }
  }

  void publishVelocity(const Twist2& v) {
    auto cmd = boost::make_shared<geometry_msgs::Twist>();
    cmd->linear.x = v.linear;
    cmd->angular.z = v.angular;
    cmd_pub_.publish(cmd);
    last_cmd_ = v;
  }
  void publishZero() { publishVelocity(Twist2{}); }

  void publishPath(ros::Publisher& pub, const Path& poses) {
    auto path = boost::make_shared<nav_msgs::Path>();
    path->header.stamp = ros::Time::now();
    path->header.frame_id = global_frame_;
    for (const auto& p : poses) {
      geometry_msgs::PoseStamped ps;
      ps.header = path->header;
      ps.pose.position.x = p.x;
      ps.pose.position.y = p.y;
      ps.pose.orientation.z = std::sin(p.yaw / 2);
      ps.pose.orientation.w = std::cos(p.yaw / 2);
      path->poses.push_back(ps);
    }
    pub.publish(path);
  }

  std::string global_frame_, robot_frame_;
  double controller_frequency_ = 10, planner_frequency_ = 2, costmap_timeout_ = 1.0, rotate_speed_ = 0.5;
  // footprint_: padded, what trajectories must keep clear; body_: the robot, whose touching a
  // lethal cell stops it (the padding absorbs the base's tracking error).
  costmap::Polygon footprint_, body_;
  std::unique_ptr<GlobalPlanner> planner_;
  std::unique_ptr<TrajectoryRollout> rollout_;
  PlannerConfig accepted_;  // the run-time settings of rollout_
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<PlannerConfig>> reconfigure_;
  std::unique_ptr<NavigationSupervisor> supervisor_;
  std::unique_ptr<Server> server_;
  std::shared_ptr<tf2_ros::Buffer> tf_;
  std::shared_ptr<TfListener> listener_;
  WallThrottle jump_log_;
  ros::Publisher cmd_pub_, plan_pub_, local_plan_pub_;
  ros::Subscriber costmap_sub_, status_sub_, odom_sub_, simple_goal_sub_, moving_sub_;
  ros::ServiceClient reset_client_, clear_client_;
  std::future<void> reset_call_;
  ros::Timer control_timer_;

  costmap::CostmapGrid costs_;
  ros::Time costmap_stamp_, last_plan_, last_control_;
  Command::Status last_status_ = Command::Status::kEmptyPath;
  std::vector<MovingDisc> moving_;  // the latest moving obstacles, at moving_stamp_
  ros::Time moving_stamp_;
  bool sources_ok_ = true, have_odom_ = false, plan_usable_ = false;
  std::string sources_problem_, plan_problem_;
  Twist2 velocity_, last_cmd_;
  Pose2 goal_;
  Path path_;
};

}  // namespace footpath_nav

PLUGINLIB_EXPORT_CLASS(footpath_nav::PlannerNodelet, nodelet::Nodelet)
