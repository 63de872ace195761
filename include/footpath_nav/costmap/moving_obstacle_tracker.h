// Tracks moving obstacles (pedestrians) in a sensor's points: clusters the points on a ground
// grid, follows each cluster from scan to scan and fits its velocity over a short history.
// A costmap of the world as it is now lets a walker heading down the robot's lane walk into it:
// the planner needs where the walker is about to be (predicted_motion_layer.h marks that).
#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>

namespace footpath_nav {
namespace costmap {

struct MovingObstacleConfig {
  double cluster_cell = 0.1;  // m: points in 8-connected cells of this size are one cluster
  int min_points = 4;  // fewer points: noise, not tracked
  double max_radius = 0.6;  // m from the centre; larger clusters (walls, hedges) are static
  double max_speed = 2.5;  // m/s: the association gate grows with it
  double min_speed = 0.35;  // m/s: slower tracks are static (centres drift as views change)
  double history = 1.0;  // s of centres the velocity is fitted over
  double min_history = 0.4;  // s: a track younger than this has no velocity yet
  double track_timeout = 0.6;  // s unseen before a track is dropped
  double turn_memory = 30.0;  // s a place where a track turned back is remembered (pacing walkers)
  // s a walker that stopped is still expected to set off back the way it came (then it is
  // static); one seen to stand longer before, twice that + 1 s.
  double first_stand = 6.0;
  // s of the latest centres that show a turn back before the fit over `history` does; 0: off.
  double turn_window = 0.35;
};

struct MovingObstacle {
  int id = 0;
  Eigen::Vector2f position = Eigen::Vector2f::Zero();  // centre now, global frame (cluster())
  Eigen::Vector2f velocity = Eigen::Vector2f::Zero();  // m/s, zero until min_history
  float radius = 0.f;  // m about the centre, covering its points
  double last_seen = 0.0;
  bool moving = false;  // speed >= min_speed over >= min_history
  // Where it turned back within turn_memory (at most two: a pacing walker's ends). Constant
  // velocity cannot foresee a pacer's turns; these let walker_motion.h predict them.
  std::vector<Eigen::Vector2f> turns;
  // s it stands where it is before setting off at `velocity`: a walker that stopped, seen before
  // to stand that long (walker_motion.h waits it out); 0 otherwise.
  double wait = 0.0;
  // s it is expected to stand at each of its turns: its shortest stand so far less a fit window,
  // as `wait`; 0 before it is seen to stand.
  double turn_wait = 0.0;
  // How far the constant-velocity prediction may be off (walker_motion.h): the centres' scatter
  // about the fitted line (m, per axis) and the fitted velocity's standard error (m/s, per axis),
  // from the fit's residuals; 0 until min_history. A walker swaying or turning scatters more.
  float position_sigma = 0.f;
  float velocity_sigma = 0.f;
};

class MovingObstacleTracker {
 public:
  explicit MovingObstacleTracker(const MovingObstacleConfig& config = {});  // throws std::invalid_argument

  // One scan's obstacle points (global frame, already cut to the height band) at time `stamp`,
  // seen from `origin` out to `range`: a cluster reaching the range's edge is dropped, as the
  // visible piece of a wall would slide along with the robot and read as a walker. A scan older
  // than the last one is ignored (returns false).
  bool update(const std::vector<Eigen::Vector2f>& points, double stamp,
              const Eigen::Vector2f& origin = Eigen::Vector2f::Zero(), double range = 1e9);
  void clear();

  const std::vector<MovingObstacle>& tracks() const { return tracks_; }
  std::vector<MovingObstacle> moving() const;
  const MovingObstacleConfig& config() const { return config_; }

  struct Cluster {
    Eigen::Vector2f centre;  // of the thing seen: its near side's points, its far side inferred
    float radius;
    int points;
  };
  // The clusters of one scan (exposed for tests).
  std::vector<Cluster> cluster(const std::vector<Eigen::Vector2f>& points,
                               const Eigen::Vector2f& origin = Eigen::Vector2f::Zero(), double range = 1e9) const;

 private:
  struct Track {
    MovingObstacle state;
    std::vector<std::pair<double, Eigen::Vector2f>> history;
    Eigen::Vector2f heading = Eigen::Vector2f::Zero();  // unit direction while last moving
    float speed = 0.f;  // m/s, the top speed of this leg
    double moving_stamp = -1e18;  // when it last was
    std::vector<std::pair<double, Eigen::Vector2f>> turns;  // (stamp, place) it turned back
    int moving_fits = 0;  // 2 after a moving fit, less 1 each slow one
    double leg_start = 0.0;  // when it set off on this leg
    bool standing = false;  // stopped after walking
    double stand = 0.0;  // s it stood the longest
    double shortest_stand = -1.0;  // s, of stands >= history; < 0: none yet
  };
  bool fitVelocity(Track& t) const;
  void fit(Track& t) const;
  static void publishTurns(Track& t);  // its turns' places into its state

  MovingObstacleConfig config_;
  std::vector<Track> track_state_;
  // Dropped tracks that had turned or stood (their last sighting kept): a pacer lost at a beat's
  // end beyond the sensor's reach and found again coming back is the same walker, and its ends
  // are what lets the planner cross its way (outdoor_materials: re-found without them, each of
  // its legs looked like a walker that might turn back anywhere, and the robot waited 30 s).
  std::vector<Track> lost_;
  std::vector<MovingObstacle> tracks_;
  double last_stamp_ = -1e18;
  int next_id_ = 1;
};

}  // namespace costmap
}  // namespace footpath_nav
