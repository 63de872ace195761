// The local controller: base_local_planner's trajectory rollout with DWA sampling. Samples (v, w)
// in the window the accelerations reach in one control period, simulates each for sim_time,
// drops those whose footprint touches a lethal cell (or whose centre is on an inscribed one) and
// keeps the cheapest by the critics' sum (trajectory_critics.h); near walkers, WalkerPolicy
// (walker_policy.h) vetoes samples and decides between yielding, evading and driving on. When the
// path lies far to the side or behind, it turns in place first, so the camera looks where the
// robot is about to drive.
#pragma once

#include <cmath>
#include <vector>

#include "footpath_nav/costmap/costmap_grid.h"
#include "footpath_nav/costmap/footprint.h"
#include "footpath_nav/costmap/walker_motion.h"
#include "footpath_nav/planning/global_planner.h"

namespace footpath_nav {
namespace planning {

// A base velocity: forward m/s along base_link x, and rad/s about z (counter-clockwise positive).
struct Twist2 {
  double linear = 0.0, angular = 0.0;
};

// A moving obstacle (a tracked pedestrian) in the costmap's frame: where it is now, its velocity
// (held over the prediction but at its turns) and its radius.
struct MovingDisc {
  double x = 0.0, y = 0.0, vx = 0.0, vy = 0.0, radius = 0.25;
  std::vector<Eigen::Vector2d> turns;  // where it turned back before (costmap/walker_motion.h)
  double wait = 0.0;  // s it stands before setting off at (vx, vy)
  double turn_wait = 0.0;  // s it stands at each of its turns (walker_motion.h)
  // m, m/s per axis: how far off its predicted place may be, now and growing with the horizon
  // (walker_motion.h's sigma())
  double position_sigma = 0.0, velocity_sigma = 0.0;
};

// base_local_planner's parameter names. Limits after jackal_navigation's
// base_local_planner_params.yaml, except where footpath following asks for less: no reversing
// along the path (the camera looks forward; escape_vel backs away from walkers only) and turns
// capped at 1 rad/s so the segmentation keeps up.
struct TrajectoryRolloutConfig {
  double max_vel_x = 0.5;  // m/s (Jackal)
  double min_vel_x = 0.0;  // m/s; 0 = never reverse (Jackal: 0.1)
  double max_vel_theta = 1.0;  // rad/s, either way (Jackal: 1.57)
  double min_in_place_vel_theta = 0.314;  // rad/s: slower turns in place stall the skid-steer (Jackal)
  double acc_lim_x = 10.0;  // m/s^2 (Jackal; its base controller ramps the rest)
  double acc_lim_theta = 20.0;  // rad/s^2 (Jackal)
  double sim_time = 1.5;  // s simulated per sample: 0.75 m at full speed, well
                          // inside what the camera has seen (Jackal: 2.0)
  double sim_granularity = 0.05;  // m between checked poses: one cell
  double angular_sim_granularity = 0.1;  // rad between checked poses while turning
  int vx_samples = 8;
  int vtheta_samples = 20;
  double controller_frequency = 10.0;  // Hz: one period is the dynamic window's reach
  // cost = path_distance_bias * (m from the trajectory's end to the path)
  //      + goal_distance_bias * (m from its end to the local goal)
  //      + occdist_scale * (highest cell cost under the footprint along it)
  // The biases are dwa_local_planner's defaults (its cells * resolution = our metres);
  // occdist_scale is twice its 0.01, for a little more clearance from the footpath's edges.
  double path_distance_bias = 32.0;
  double goal_distance_bias = 24.0;
  double occdist_scale = 0.02;
  // Standing still and turns in place end where the robot stands, so the biases above scored
  // them alike, and beside indoor_glass's pacer, with every forward sample dropped, the robot
  // turned this way and that on ties through the stands it should have crossed in. They are
  // also charged path_distance_bias * (m from the path of the point forward_point_distance ahead
  // of where they leave the robot facing): dwa_local_planner's alignment cost, for them alone
  // (for every sample it halved the room the walker biases make). Off within that distance of the
  // goal, as in dwa_local_planner. 0 disables.
  double forward_point_distance = 0.325;  // m (dwa_local_planner's default)
  double xy_goal_tolerance = 0.25;  // m (Jackal)
  double yaw_goal_tolerance = M_PI;  // rad; pi (the default) or more = any yaw
  double rotate_to_path_angle = M_PI / 3;  // turn in place while the path's heading is this far off
  double heading_lookahead = 0.5;  // m from the robot to the path point whose bearing counts
  bool unknown_is_lethal = false;  // false: unseen cells (255) do not block a trajectory
                                   // (the window is unseen behind the camera)
  // Extension, for moving obstacles: each sample is held for dynamic_sim_time against where the
  // walkers will be; one passing nearer than walker_clearance to the footprint is dropped, and
  // standing still becomes a candidate (yielding), taken only when some sample was dropped or
  // marked down for a walker and it scores no worse. When every sample, standing still included,
  // would be walked into, the one keeping the most clearance is taken (evading): a blind walker
  // heading down the robot's lane walks into a robot that stops. An evasion goes only over cells
  // some sensor has seen (those under the robot count as seen), as backing away does.
  double dynamic_sim_time = 3.0;  // s
  double walker_clearance = 0.3;  // m between the footprint and a walker's disc
  // Standard deviations of the walker's predicted place (MovingDisc's sigmas, growing with the
  // horizon) the disc is widened by for the comfort critic: a walker whose track scatters, or far
  // ahead in time, is given more room than one walking steadily now. The veto keeps the disc
  // alone: widened there too, it vetoes more samples, and the robot touched indoor_corridors'
  // walker while evading (which it does when every sample is vetoed). 0: the disc alone.
  double walker_uncertainty = 1.0;
  // cost += walker_distance_bias * (m short of walker_comfort of the trajectory's clearance)
  double walker_comfort = 0.8;  // m
  double walker_distance_bias = 32.0;  // as path_distance_bias: a metre off the path per metre
  // Following a walker: it may turn back at any moment, unforeseen (indoor_corridors': its first
  // turn came head-on at the robot following it, and at 0.5 m/s and 1 rad/s there was no time to
  // get out of its way). cost += walker_lane_bias * (m short of its lane's half width: walker
  // radius + the footprint's half width + walker_clearance) for a sample ending behind a walker
  // walking away ahead, the robot's way (within 45 degrees), within walker_lane_range: the robot
  // follows out of its lane where there is room. 0 disables.
  double walker_lane_bias = 48.0;
  double walker_lane_range = 5.0;  // m
  // Crossing behind a walker: one walking away across the robot's way (more than 45 degrees off
  // its heading), within walker_lane_range, with no turn known ahead of it, may turn back at any
  // moment (outdoor_shadows' pacer at its beat's unseen end walked into the robot crossing its
  // wake). Each sample is held for walker_turn_back_time against it turning back now, too: the
  // robot waits clear of its lane until it could not be back that soon. Held for all of
  // dynamic_sim_time, the robot waited out 30 s of outdoor_materials' pacer, whose ends lie beyond
  // the tracker's reach (so each leg looked like one that might turn back). 0 disables.
  double walker_turn_back_time = 1.5;  // s
  // Pacers (walkers seen to turn back, whose beat the robot must cross): a sample is held against
  // them for pacer_sim_time, and kept if either the robot stopping where it ends or it driving on
  // through stays walker_clearance clear that long. Stopping alone, over dynamic_sim_time, let
  // the robot only creep to a lane and start across it where it could also stop: in the middle it
  // could do neither, and with the shipped footprint and clearance it crossed indoor_glass's
  // corridor in 5 of 15 arrivals (the gtest CrossesAPacersBeatWithTheShippedFootprint). A sample
  // that drives through stays one that does, so the robot, once across the lane's edge, keeps
  // going. This decides whether a sample may be driven, not its comfort (costed, the pacer 6 s
  // ahead drew the robot aside 4 m short of its lane, past indoor_glass's door leaf at 0.085 m).
  // 0: stopping only, over dynamic_sim_time, costed too (the rule before).
  double pacer_sim_time = 6.0;  // s
  // Backing away (base_local_planner's escape speed, negative): while standing still would be
  // walked into, samples reversing at this speed are tried too, only where every cell the
  // footprint crosses has been seen (the 360 degree LiDAR's and the camera's rays freed it) and
  // none is lethal. Forward samples keep their place; reversing wins only on the critics' sum
  // (it ends further from the goal), so it is taken when every way forward is vetoed or closer
  // to a walker. 0 disables (the robot only stands, steps aside or evades forward).
  double escape_vel = -0.1;  // m/s
};

struct Command {
  enum class Status {
    kFollowing,  // driving along the path
    kYielding,  // standing still while a walker crosses ahead
    kEvading,  // leaving a walker's way (every sample would meet it; this one least), or backing away from it
    kRotatingToPath,  // turning in place towards the path's heading
    kArcingToPath,  // the path far aside and no room to turn in place: arcing towards it
    kRotatingToGoalYaw,  // at the goal position, turning to the goal's yaw
    kGoalReached,  // at the path's end (xy_goal_tolerance), the goal or as near it as the plan got: zero velocity
    kNoValidTrajectory,  // every sample collides or leaves the costmap: the velocity is zero
    kEmptyPath,  // nothing to follow: the velocity is zero
  };
  Status status = Status::kEmptyPath;
  Twist2 velocity;
  Path trajectory;  // the chosen trajectory's poses, from the current pose (for ~local_plan)
  double score = 0.0;  // its cost (lower is better); for turns in place, the heading error (rad) left
                       // at its end; 0 when stopped
  bool body_only = false;  // computePreferringPadding: the padding was broken, the body's footprint drove

  bool moving() const {
    return status == Status::kFollowing || status == Status::kEvading || status == Status::kRotatingToPath ||
           status == Status::kArcingToPath || status == Status::kRotatingToGoalYaw;
  }
};

const char* statusName(Command::Status status);

class TrajectoryRollout {
 public:
  // Throws std::invalid_argument naming the bad parameter.
  explicit TrajectoryRollout(const TrajectoryRolloutConfig& config = {});

  const TrajectoryRolloutConfig& config() const { return config_; }

  // The velocity to command now. `global_path` is in the costmap's frame; the part used runs from
  // the point nearest the robot to the last point before it leaves the costmap (the local goal).
  Command compute(const costmap::CostmapGrid& costs, const costmap::Polygon& footprint, const Pose2& pose,
                  const Twist2& current_velocity, const Path& global_path,
                  const std::vector<MovingDisc>& walkers = {}) const;

  // compute() with `padded`, the footprint kept clear while there is a choice; when no sample of
  // it is valid and the padded footprint already lies on a lethal cell where the robot stands
  // (wedged inside the padding beside a pole or in a corner; it reverses only away from
  // walkers), compute() with `body`, the robot itself, so that it creeps out rather than stands
  // for good.
  // With the padding still clear where it stands, the robot stops (and recovers) instead: a body
  // allowed to drive whenever no padded sample is valid passes a glass door's leaf nearer than
  // the 0.1 m a trial allows. Command::body_only says when the body drove.
  Command computePreferringPadding(const costmap::CostmapGrid& costs, const costmap::Polygon& padded,
                                   const costmap::Polygon& body, const Pose2& pose, const Twist2& current_velocity,
                                   const Path& global_path, const std::vector<MovingDisc>& walkers = {}) const;

  // The least distance (m) between the footprint and any walker's disc over dynamic_sim_time (or
  // `horizon` s, when > 0) from `pose`, (v, w) held for sim_time and then v straight on (or, with
  // stop_after, standing there), the walkers moving on as walker_motion.h predicts; +inf with no
  // walkers. `widened`, when given, gets the same with each disc widened by walker_uncertainty
  // standard deviations of its predicted place (the comfort critic's measure).
  double walkerClearance(const costmap::Polygon& footprint, const Pose2& pose, const Twist2& velocity,
                         const std::vector<MovingDisc>& walkers, bool stop_after = false, double horizon = -1.0,
                         double* widened = nullptr) const;

  // Within xy_goal_tolerance of the goal, and within yaw_goal_tolerance of its yaw.
  bool goalReached(const Pose2& pose, const Pose2& goal) const;

  // The poses of (v, w) held for sim_time from `pose`, the first being `pose` itself.
  Path simulate(const Pose2& pose, const Twist2& velocity) const;

  // Highest cell cost under the footprint along the trajectory, or -1 when a pose collides
  // (footprint on a lethal cell, centre on an inscribed one, centre outside the costmap, or an
  // unknown cell with unknown_is_lethal or `unknown_blocks`: reversing, where the camera does not
  // look, goes only where the sensors have seen).
  double trajectoryCost(const costmap::CostmapGrid& costs, const costmap::Polygon& footprint, const Path& trajectory,
                        bool unknown_blocks = false) const;

 private:
  TrajectoryRolloutConfig config_;
};

}  // namespace planning
}  // namespace footpath_nav
