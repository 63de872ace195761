// footpath_nav/Costmap: a rolling-window local costmap (costmap_2d's obstacle and inflation
// layers, parameter names and values) from LaserScan and PointCloud2 sources.
#include <algorithm>
#include <deque>
#include <iterator>
#include <memory>
#include <mutex>
#include <sstream>

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <geometry_msgs/PolygonStamped.h>
#include <message_filters/subscriber.h>
#include <nav_msgs/OccupancyGrid.h>
#include <dynamic_reconfigure/server.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <std_srvs/Empty.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/message_filter.h>
#include <visualization_msgs/MarkerArray.h>

#include "footpath_nav/costmap/cost_values.h"
#include "footpath_nav/costmap/footpath_prior.h"
#include "footpath_nav/costmap/footprint.h"
#include "footpath_nav/CostmapInflationConfig.h"
#include "footpath_nav/costmap/inflation_layer.h"
#include "footpath_nav/costmap/layered_costmap.h"
#include "footpath_nav/costmap/moving_obstacle_tracker.h"
#include "footpath_nav/costmap/obstacle_layer.h"
#include "footpath_nav/costmap/predicted_motion_layer.h"
#include "footpath_nav/costmap/walker_motion.h"
#include "footpath_nav/ros/config_error_reminder.h"
#include "footpath_nav/ros/diagnostic_values.h"
#include "footpath_nav/ros/footprint_param.h"
#include "footpath_nav/ros/observations.h"
#include "footpath_nav/ros/tf_listener.h"
#include "footpath_nav/ros/cost_grid.h"
#include "footpath_nav/ros/walker_array.h"
#include "footpath_nav/ros/walker_markers.h"
#include "footpath_nav/ros/wall_throttle.h"
#include "footpath_nav/ros/param_defaults.h"

namespace footpath_nav {

using namespace costmap;

class CostmapNodelet : public nodelet::Nodelet {
 public:
  // Unloading must not crash the manager: stop every callback source first, then drop the tf
  // filters while the tf buffer they hold a reference to still exists.
  ~CostmapNodelet() override {
    config_error_.stop();
    update_timer_.stop();
    clear_srv_.shutdown();
    reset_srv_.shutdown();
    reconfigure_.reset();
    sources_.clear();
  }

 private:
  std::mutex mutex_;  // first member, so it outlives everything that locks it
  ConfigErrorReminder config_error_;

  // One observation source: its config, subscription and latest readings.
  struct Source {
    ObservationSourceConfig config;
    std::string topic, data_type, sensor_frame;
    std::string cleared_by;  // names of the sources whose rays may clear this one's marks; "" = all
    bool inf_is_valid = false;
    bool track_motion = false;  // extension: its points feed the moving-obstacle tracker
    double persistence = 0.0;
    double expected_update_rate = 0.0;  // s between readings at most (costmap_2d counts seconds); 0: any
    std::unique_ptr<message_filters::SubscriberBase> sub;
    std::unique_ptr<tf2_ros::MessageFilterBase> filter;
    std::deque<std::pair<ros::Time, Observation>> readings;
    ros::Time last_received;
  };

  // The next update inflates with these; a set the layer refuses keeps the current one, and the
  // server reports the kept values back.
  void reconfigureInflation(CostmapInflationConfig& c, uint32_t /*level*/) {
    std::lock_guard<std::mutex> lock(mutex_);
    InflationConfig next = inflation_->config();
    next.inflation_radius = c.inflation_radius, next.cost_scaling_factor = c.cost_scaling_factor;
    next.inflate_unknown = c.inflate_unknown;
    try {
      inflation_->configure(next);
      accepted_inflation_ = c;
    } catch (const std::exception& e) {
      NODELET_ERROR("Costmap: inflation reconfigure refused: %s; the inflation keeps its settings", e.what());
      c = accepted_inflation_;
    }
  }

  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try {
      readParams(pnh);
    } catch (const std::exception& e) {
      // A config error: say so loudly now and keep saying it, but leave the manager running.
      config_error_.report(
          nh, getName(),
          "Costmap: bad configuration in " + pnh.getNamespace() + ": " + e.what() + "; the costmap is disabled");
      return;
    }
    tf_ = std::make_shared<tf2_ros::Buffer>();
    listener_ = std::make_shared<TfListener>(*tf_, getName());
    for (auto& s : sources_) subscribe(nh, *s);
    // After readParams' checks (dynamic_reconfigure clamps to the .cfg's ranges silently).
    reconfigure_ = std::make_unique<dynamic_reconfigure::Server<CostmapInflationConfig>>(
        reconfigure_mutex_, ros::NodeHandle(pnh, "inflation"));
    reconfigure_->setCallback(
        boost::bind(&CostmapNodelet::reconfigureInflation, this, boost::placeholders::_1, boost::placeholders::_2));

    costmap_pub_ = pnh.advertise<nav_msgs::OccupancyGrid>("costmap", 1, true);
    costs_pub_ = pnh.advertise<CostGrid>("costs", 1, true);
    footprint_pub_ = pnh.advertise<geometry_msgs::PolygonStamped>("footprint", 1);
    status_pub_ = pnh.advertise<diagnostic_msgs::DiagnosticStatus>("status", 1, true);
    if (walkers_) {
      walkers_pub_ = pnh.advertise<WalkerArray>("walkers", 1);
      moving_pub_ = pnh.advertise<visualization_msgs::MarkerArray>("moving_obstacles", 1);
    }
    clear_srv_ = pnh.advertiseService("clear", &CostmapNodelet::clearCb, this);
    reset_srv_ = pnh.advertiseService("reset", &CostmapNodelet::resetCb, this);
    update_timer_ = nh.createTimer(ros::Duration(1.0 / update_frequency_), &CostmapNodelet::update, this);
    NODELET_INFO("Costmap: %.1f x %.1f m at %.3f m in %s around %s, sources: %s", width_, height_, resolution_,
                 global_frame_.c_str(), robot_frame_.c_str(), source_names_.c_str());
  }

  template <class T>
  static T require(ros::NodeHandle& nh, const std::string& name, T fallback, bool positive = false) {
    T v;
    readParam(nh, name, v, fallback);
    if (positive && !(v > T(0))) throw std::invalid_argument("param " + nh.resolveName(name) + " must be > 0");
    return v;
  }

  void readParams(ros::NodeHandle& pnh) {
    readParam(pnh, "global_frame", global_frame_, "odom");
    readParam(pnh, "robot_base_frame", robot_frame_, "base_link");
    width_ = require(pnh, "width", 10.0, true);
    height_ = require(pnh, "height", 10.0, true);
    resolution_ = require(pnh, "resolution", 0.05, true);
    update_frequency_ = require(pnh, "update_frequency", 5.0, true);
    publish_frequency_ = require(pnh, "publish_frequency", 2.0, true);
    readParam(pnh, "rolling_window", rolling_, true);
    readParam(pnh, "reset_distance", reset_distance_, 3.0);  // move_base's conservative_reset_dist
    transform_tolerance_ = require(pnh, "transform_tolerance", 0.3, true);
    footprint_ = readFootprint(pnh);
    int unseen_cost = 0;
    readParam(pnh, "unseen_footpath_cost", unseen_cost, 0);
    if (unseen_cost < 0 || unseen_cost > 252)
      throw std::invalid_argument("param " + pnh.resolveName("unseen_footpath_cost") + " must be in 0..252 (0 = off)");
    unseen_footpath_cost_ = std::uint8_t(unseen_cost);
    inscribed_radius_ = inscribedRadius(footprint_);

    // The defaults are cfg/CostmapInflation.cfg's (config/costmap.yaml's).
    const CostmapInflationConfig d = CostmapInflationConfig::__getDefault__();
    InflationConfig inflation;
    ros::NodeHandle inh(pnh, "inflation");
    readParam(inh, "inflation_radius", inflation.inflation_radius, d.inflation_radius);
    readParam(inh, "cost_scaling_factor", inflation.cost_scaling_factor, d.cost_scaling_factor);
    readParam(inh, "inflate_unknown", inflation.inflate_unknown, d.inflate_unknown);
    inflation.inscribed_radius = inscribed_radius_;
    inflation_ = std::make_shared<InflationLayer>(inflation);
    accepted_inflation_.inflation_radius = inflation.inflation_radius;
    accepted_inflation_.cost_scaling_factor = inflation.cost_scaling_factor;
    accepted_inflation_.inflate_unknown = inflation.inflate_unknown;

    ros::NodeHandle onh(pnh, "obstacles");
    readParam(onh, "observation_sources", source_names_, "");
    std::istringstream names(source_names_);
    for (std::string name; names >> name;) {
      ros::NodeHandle snh(onh, name);
      auto s = std::make_unique<Source>();
      s->config.name = name;
      snh.param<std::string>("topic", s->topic, name);
      snh.param<std::string>("data_type", s->data_type, "PointCloud2");
      if (s->data_type != "LaserScan" && s->data_type != "PointCloud2")
        throw std::invalid_argument("source '" + name + "': data_type must be LaserScan or PointCloud2, not '" +
                                    s->data_type + "'");
      snh.param<std::string>("sensor_frame", s->sensor_frame, "");
      snh.param("marking", s->config.marking, true);
      snh.param("clearing", s->config.clearing, false);
      snh.param("obstacle_range", s->config.obstacle_range, 2.5);
      snh.param("raytrace_range", s->config.raytrace_range, 3.0);
      snh.param("raytrace_min_range", s->config.raytrace_min_range, 0.0);
      snh.param("min_obstacle_height", s->config.min_obstacle_height, 0.0);
      snh.param("max_obstacle_height", s->config.max_obstacle_height, 2.0);
      snh.param("inf_is_valid", s->inf_is_valid, false);
      snh.param("observation_persistence", s->persistence, 0.0);
      snh.param("expected_update_rate", s->expected_update_rate, 0.0);
      snh.param("clear_endpoints", s->config.clear_endpoints, false);
      snh.param("decay_time", s->config.decay_time, 0.0);
      snh.param<std::string>("cleared_by", s->cleared_by, "");
      snh.param("track_motion", s->track_motion, false);
      if (!(s->config.raytrace_min_range >= 0.0 && s->config.raytrace_min_range < s->config.raytrace_range))
        throw std::invalid_argument("source '" + name + "': raytrace_min_range must be >= 0 and < raytrace_range (m)");
      if (s->config.max_obstacle_height < s->config.min_obstacle_height)
        throw std::invalid_argument("source '" + name + "': max_obstacle_height < min_obstacle_height");
      if (!(s->expected_update_rate >= 0.0))
        throw std::invalid_argument("source '" + name +
                                    "': expected_update_rate must be >= 0 (s between readings; 0: any)");
      sources_.push_back(std::move(s));
    }
    if (sources_.empty())
      throw std::invalid_argument("obstacles/observation_sources is empty: name at least one sensor");
    if (sources_.size() > 32) throw std::invalid_argument("obstacles/observation_sources: at most 32 sources");
    // cleared_by: which sources' rays may clear each source's marks (default: all, as costmap_2d).
    for (std::size_t k = 0; k < sources_.size(); ++k) sources_[k]->config.bit = 1u << k;
    for (auto& clearing : sources_) clearing->config.clears = 0;
    for (auto& marking : sources_) {
      std::istringstream names(marking->cleared_by);
      std::vector<std::string> allowed(std::istream_iterator<std::string>(names), {});
      // A source configured but not in use (another mode's) is fine; a name with no config at
      // all is a typo.
      for (const auto& name : allowed)
        if (std::none_of(sources_.begin(), sources_.end(), [&](const auto& o) { return o->config.name == name; }) &&
            !onh.hasParam(name))
          throw std::invalid_argument("source '" + marking->config.name + "': cleared_by names '" + name +
                                      "', which is no source under " + onh.getNamespace());
      for (auto& clearing : sources_)
        if (allowed.empty() || std::find(allowed.begin(), allowed.end(), clearing->config.name) != allowed.end())
          clearing->config.clears |= marking->config.bit;
    }

    const unsigned cells_x = unsigned(std::lround(width_ / resolution_)),
                   cells_y = unsigned(std::lround(height_ / resolution_));
    obstacles_ = std::make_shared<ObstacleLayer>(cells_x, cells_y, resolution_, -width_ / 2, -height_ / 2);

    // Extension: moving obstacles (pedestrians) tracked in the track_motion sources' points, and
    // where they are about to be (moving_obstacle_tracker.h, predicted_motion_layer.h).
    if (std::any_of(sources_.begin(), sources_.end(), [](const auto& s) { return s->track_motion; })) {
      ros::NodeHandle mnh(pnh, "moving_obstacles");
      MovingObstacleConfig tc;
      readParam(mnh, "cluster_cell", tc.cluster_cell, tc.cluster_cell);
      readParam(mnh, "min_points", tc.min_points, tc.min_points);
      readParam(mnh, "max_radius", tc.max_radius, tc.max_radius);
      readParam(mnh, "max_speed", tc.max_speed, tc.max_speed);
      readParam(mnh, "min_speed", tc.min_speed, tc.min_speed);
      readParam(mnh, "history", tc.history, tc.history);
      readParam(mnh, "min_history", tc.min_history, tc.min_history);
      readParam(mnh, "track_timeout", tc.track_timeout, tc.track_timeout);
      readParam(mnh, "turn_memory", tc.turn_memory, tc.turn_memory);
      readParam(mnh, "first_stand", tc.first_stand, tc.first_stand);
      readParam(mnh, "turn_window", tc.turn_window, tc.turn_window);
      PredictedMotionConfig prediction;
      readParam(mnh, "prediction_time", prediction.prediction_time, prediction.prediction_time);
      readParam(mnh, "prediction_step", prediction.time_step, prediction.time_step);
      readParam(mnh, "padding", prediction.padding, prediction.padding);
      int sweep_cost = prediction.cost;
      readParam(mnh, "cost", sweep_cost, sweep_cost);
      if (sweep_cost < 1 || sweep_cost > 252)
        throw std::invalid_argument("moving_obstacles/cost must be in 1..252 (below inscribed)");
      prediction.cost = std::uint8_t(sweep_cost);
      std::uint32_t tracking_bits = 0;
      for (const auto& s : sources_)
        if (s->track_motion) tracking_bits |= s->config.bit;
      try {
        walkers_ = std::make_shared<PredictedMotionLayer>(tc, prediction, obstacles_, tracking_bits);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string("moving_obstacles/") + e.what());
      }
    }

    // costmap_2d's order: obstacles, their inflation, then what raises costs further.
    costmap_ = std::make_unique<LayeredCostmap>(cells_x, cells_y, resolution_, -width_ / 2, -height_ / 2);
    costmap_->addLayer(obstacles_);
    costmap_->addLayer(inflation_);
    if (walkers_) costmap_->addLayer(walkers_);
    if (unseen_footpath_cost_ > 0)
      costmap_->addLayer(std::make_shared<UnseenFootpathLayer>(obstacles_, unseen_footpath_cost_));
  }

  void subscribe(ros::NodeHandle& nh, Source& s) {
    if (s.data_type == "LaserScan") {
      auto sub = std::make_unique<message_filters::Subscriber<sensor_msgs::LaserScan>>(nh, s.topic, 5);
      auto filter = std::make_unique<tf2_ros::MessageFilter<sensor_msgs::LaserScan>>(*sub, *tf_, global_frame_, 5, nh);
      filter->setTolerance(ros::Duration(transform_tolerance_));
      filter->registerCallback([this, &s](const sensor_msgs::LaserScan::ConstPtr& m) { received(s, *m); });
      filter->registerFailureCallback(
          [this, &s](const sensor_msgs::LaserScan::ConstPtr& m, tf2_ros::filter_failure_reasons::FilterFailureReason) {
            tfFailure(s, m->header);
          });
      s.sub = std::move(sub);
      s.filter = std::move(filter);
    } else {
      auto sub = std::make_unique<message_filters::Subscriber<sensor_msgs::PointCloud2>>(nh, s.topic, 5);
      auto filter =
          std::make_unique<tf2_ros::MessageFilter<sensor_msgs::PointCloud2>>(*sub, *tf_, global_frame_, 5, nh);
      filter->setTolerance(ros::Duration(transform_tolerance_));
      filter->registerCallback([this, &s](const sensor_msgs::PointCloud2::ConstPtr& m) { received(s, *m); });
      filter->registerFailureCallback(
          [this, &s](const sensor_msgs::PointCloud2::ConstPtr& m,
                     tf2_ros::filter_failure_reasons::FilterFailureReason) { tfFailure(s, m->header); });
      s.sub = std::move(sub);
      s.filter = std::move(filter);
    }
  }

  void tfFailure(const Source& s, const std_msgs::Header& h) {
    NODELET_ERROR_THROTTLE(5.0,
                           "Costmap: source '%s' (%s): no transform from '%s' to '%s' at t=%.3f; dropping its "
                           "readings. Check tf (rosrun tf2_tools view_frames.py)",
                           s.config.name.c_str(), s.topic.c_str(), h.frame_id.c_str(), global_frame_.c_str(),
                           h.stamp.toSec());
  }

  bool sensorPose(const Source& s, const std_msgs::Header& h, Eigen::Isometry3f& global_from_sensor,
                  Eigen::Vector3f& origin) {
    try {
      global_from_sensor =
          tf2::transformToEigen(tf_->lookupTransform(global_frame_, h.frame_id, h.stamp)).cast<float>();
      origin = global_from_sensor.translation();
      if (!s.sensor_frame.empty())
        origin = tf2::transformToEigen(tf_->lookupTransform(global_frame_, s.sensor_frame, h.stamp))
                     .cast<float>()
                     .translation();
      return true;
    } catch (const tf2::TransformException& e) {
      NODELET_ERROR_THROTTLE(5.0, "Costmap: source '%s': %s; dropping its readings", s.config.name.c_str(), e.what());
      return false;
    }
  }

  template <class M>
  void received(Source& s, const M& msg) {
    Eigen::Isometry3f global_from_sensor;
    Eigen::Vector3f origin;
    if (!sensorPose(s, msg.header, global_from_sensor, origin)) return;
    Observation obs;
    obs.source = &s.config;
    try {
      convert(s, msg, global_from_sensor, obs);
    } catch (const std::exception& e) {
      NODELET_ERROR_THROTTLE(5.0, "Costmap: source '%s' (%s): %s; dropping its readings", s.config.name.c_str(),
                             s.topic.c_str(), e.what());
      return;
    }
    obs.origin = origin;
    std::lock_guard<std::mutex> lock(mutex_);
    s.last_received = ros::Time::now();
    obs.stamp = msg.header.stamp.toSec();
    s.readings.emplace_back(msg.header.stamp, std::move(obs));
    // Persistence 0 keeps only the latest reading, as costmap_2d.
    while (s.readings.size() > 1 &&
           (s.persistence <= 0.0 || (s.readings.back().first - s.readings.front().first).toSec() > s.persistence))
      s.readings.pop_front();
  }

  void convert(const Source& s, const sensor_msgs::LaserScan& scan, const Eigen::Isometry3f& T, Observation& o) {
    scanToObservation(scan, T, s.inf_is_valid, s.config.raytrace_range, o);
  }
  void convert(const Source&, const sensor_msgs::PointCloud2& cloud, const Eigen::Isometry3f& T, Observation& o) {
    cloudToObservation(cloud, T, o);
  }

  // Simulated time went backwards (rosbag play -l --clock, a restarted simulator): what was seen
  // and every stamp kept belong to a future that will not come; start again from now.
  void timeJumpedBack(const ros::Time& now) {
    if (jump_log_.ready()) {  // a fast looping bag jumps every second
      NODELET_WARN(
          "Costmap: time moved backwards (%.3f -> %.3f s: a looping bag or a restarted simulator); "
          "clearing the obstacles and the sources' readings (said once per 10 s)",
          last_update_.toSec(), now.toSec());
    }
    std::lock_guard<std::mutex> lock(mutex_);
    costmap_->reset();
    // Readings still waiting for tf are from the old timeline too. The tf buffer is the
    // listener's to clear (TfListener): clearing it here as well threw away the new loop's first
    // transforms, and with them every reading stamped before this update.
    for (auto& s : sources_) s->readings.clear(), s->filter->clear(), s->last_received = ros::Time(0);
    last_publish_ = ros::Time(0);
  }

  void update(const ros::TimerEvent&) {
    geometry_msgs::TransformStamped robot;
    try {
      robot = tf_->lookupTransform(global_frame_, robot_frame_, ros::Time(0), ros::Duration(0.0));
    } catch (const tf2::TransformException& e) {
      NODELET_ERROR_THROTTLE(5.0, "Costmap: no pose of '%s' in '%s' (%s); the costmap is not updated",
                             robot_frame_.c_str(), global_frame_.c_str(), e.what());
      return;
    }
    const double rx = robot.transform.translation.x, ry = robot.transform.translation.y;
    const ros::Time now = ros::Time::now();
    if (now < last_update_) timeJumpedBack(now);
    last_update_ = now;
    std::string stale;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (rolling_ || !origin_set_) costmap_->roll(rx - width_ / 2, ry - height_ / 2);
      origin_set_ = true;
      UpdateContext context;
      context.now = now.toSec();
      context.robot_x = rx, context.robot_y = ry;
      context.robot_radius = circumscribedRadius(footprint_);
      for (auto& s : sources_) {
        for (const auto& r : s->readings) context.observations.push_back(r.second);
        if (s->expected_update_rate > 0.0 && s->config.marking &&
            (s->last_received.isZero() || (now - s->last_received).toSec() > s->expected_update_rate))
          stale += (stale.empty() ? "" : ", ") + s->config.name;
      }
      costmap_->update(context);
    }
    publishStatus(stale, now);
    if (walkers_) publishMoving(now);
    if ((now - last_publish_).toSec() >= 1.0 / publish_frequency_ - 1e-3) {
      last_publish_ = now;
      publishCostmap(now);
      publishFootprint(robot, now);
    }
  }

  // ~walkers (ros/walker_array.h), and ~moving_obstacles for rviz (ros/walker_markers.h) while
  // someone listens: each moving track moved on from its last scan to `now`, where it turned back
  // before, and how long it is expected to stand yet.
  void publishMoving(const ros::Time& now) {
    std::vector<std::pair<int, planning::MovingDisc>> walkers;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& o : walkers_->tracker().moving()) {
        costmap::WalkerMotion motion{o.position.cast<double>(), o.velocity.cast<double>(), {}, o.wait, 0.0,
                                     o.position_sigma,          o.velocity_sigma};
        motion.advance(std::max(0.0, now.toSec() - o.last_seen));  // no turn within a scan's age
        for (const auto& t : o.turns) motion.turns.emplace_back(t.cast<double>());
        motion.addWallTurn(o.radius, walkers_->walls(),
                           std::min(4.0, o.velocity.norm() * walkers_->prediction().prediction_time));
        planning::MovingDisc d;
        d.x = motion.position.x(), d.y = motion.position.y();
        d.vx = o.velocity.x(), d.vy = o.velocity.y();
        d.radius = o.radius;
        d.turns = motion.turns;
        d.wait = motion.wait;
        d.turn_wait = o.turn_wait;
        d.position_sigma = motion.sigma(), d.velocity_sigma = o.velocity_sigma;
        walkers.emplace_back(o.id, d);
      }
    }
    walkers_pub_.publish(toWalkerArray(walkers, global_frame_, now));
    if (moving_pub_.getNumSubscribers() > 0) moving_pub_.publish(encodeWalkers(walkers, global_frame_, now));
  }

  void publishStatus(const std::string& stale, const ros::Time& now) {
    auto status = boost::make_shared<diagnostic_msgs::DiagnosticStatus>();
    status->name = getName();
    status->hardware_id = global_frame_;
    if (stale.empty()) {
      status->level = diagnostic_msgs::DiagnosticStatus::OK;
      status->message = "current";
    } else {
      status->level = diagnostic_msgs::DiagnosticStatus::ERROR;
      status->message = "stale sources: " + stale;
      NODELET_WARN_THROTTLE(5.0, "Costmap: %s have not sent data within expected_update_rate (s); check them",
                            stale.c_str());
    }
    addValue(*status, "stamp", std::to_string(now.toSec()));
    status_pub_.publish(status);
  }

  void publishCostmap(const ros::Time& now) {
    const CostmapGrid& master = costmap_->master();
    auto grid = boost::make_shared<nav_msgs::OccupancyGrid>();
    grid->header.stamp = now;
    grid->header.frame_id = global_frame_;
    grid->info = mapMetaData(master, now);
    grid->data.resize(master.cells().size());
    for (std::size_t i = 0; i < grid->data.size(); ++i) grid->data[i] = occupancyOf(master.cells()[i]);
    costmap_pub_.publish(grid);
    costs_pub_.publish(toCostGrid(master, global_frame_, now));
  }

  void publishFootprint(const geometry_msgs::TransformStamped& robot, const ros::Time& now) {
    const auto& q = robot.transform.rotation;
    const double yaw = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
    auto fp = boost::make_shared<geometry_msgs::PolygonStamped>();
    fp->header.stamp = now;
    fp->header.frame_id = global_frame_;
    for (const auto& p :
         placeFootprint(footprint_, robot.transform.translation.x, robot.transform.translation.y, yaw)) {
      geometry_msgs::Point32 pt;
      pt.x = float(p.x), pt.y = float(p.y);
      fp->polygon.points.push_back(pt);
    }
    footprint_pub_.publish(fp);
  }

  bool clearCb(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
    std::lock_guard<std::mutex> lock(mutex_);
    costmap_->reset();
    for (auto& s : sources_) s->readings.clear();
    NODELET_INFO("Costmap: obstacles cleared on request");
    return true;
  }

  // move_base's conservative reset: forget obstacles farther than reset_distance from the robot.
  bool resetCb(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
    geometry_msgs::TransformStamped robot;
    try {
      robot = tf_->lookupTransform(global_frame_, robot_frame_, ros::Time(0));
    } catch (const tf2::TransformException& e) {
      NODELET_ERROR("Costmap: cannot reset, no robot pose (%s)", e.what());
      return false;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    costmap_->resetBeyond(robot.transform.translation.x, robot.transform.translation.y, reset_distance_);
    for (auto& s : sources_) s->readings.clear();
    NODELET_INFO("Costmap: obstacles beyond %.1f m cleared on request", reset_distance_);
    return true;
  }

  std::string global_frame_, robot_frame_, source_names_;
  double width_ = 10, height_ = 10, resolution_ = 0.05, update_frequency_ = 5, publish_frequency_ = 2;
  double transform_tolerance_ = 0.3, inscribed_radius_ = 0.2, reset_distance_ = 3.0;
  bool rolling_ = true, origin_set_ = false;
  Polygon footprint_;
  // Before sources_: their tf message filters unregister from the buffer when destroyed.
  std::shared_ptr<tf2_ros::Buffer> tf_;
  std::shared_ptr<TfListener> listener_;
  std::vector<std::unique_ptr<Source>> sources_;
  std::shared_ptr<ObstacleLayer> obstacles_;
  std::shared_ptr<InflationLayer> inflation_;
  CostmapInflationConfig accepted_inflation_;  // the run-time settings of inflation_
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<CostmapInflationConfig>> reconfigure_;
  std::shared_ptr<PredictedMotionLayer> walkers_;  // null unless a source has track_motion
  std::unique_ptr<LayeredCostmap> costmap_;  // the layers above, in order, and the master grid
  WallThrottle jump_log_;
  ros::Publisher costmap_pub_, costs_pub_, footprint_pub_, status_pub_, walkers_pub_, moving_pub_;
  ros::ServiceServer clear_srv_, reset_srv_;
  ros::Timer update_timer_;
  ros::Time last_publish_, last_update_;
  std::uint8_t unseen_footpath_cost_ = 0;
};

}  // namespace footpath_nav

PLUGINLIB_EXPORT_CLASS(footpath_nav::CostmapNodelet, nodelet::Nodelet)
