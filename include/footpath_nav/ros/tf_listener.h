// Fills a tf2 buffer from /tf and /tf_static as tf2_ros::TransformListener does, and clears its
// dynamic transforms (static ones stay: tf2 keeps them through a clear) when time goes back,
// before storing the transform that shows it (timing/time_jump_detector.h says when). tf2_ros's
// listener looks only at the clock, so the transforms a looping bag sends just before its /clock
// restarts are stored on the old timeline (TF_REPEATED_DATA by the hundred) and cleared a moment
// later with it: the first part of each loop then has no tf.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/buffer.h>

#include "footpath_nav/ros/wall_throttle.h"
#include "footpath_nav/timing/time_jump_detector.h"

namespace footpath_nav {

class TfListener {
 public:
  // `logger`: the nodelet's getName(), for the one line each jump logs.
  TfListener(tf2_ros::Buffer& buffer, const std::string& logger, double jump_tolerance = 1.0);
  ~TfListener();
  TfListener(const TfListener&) = delete;
  TfListener& operator=(const TfListener&) = delete;

  // Jumps back seen so far.
  unsigned jumps() const;

 private:
  void received(const ros::MessageEvent<tf2_msgs::TFMessage const>& event, bool is_static);

  tf2_ros::Buffer& buffer_;
  std::string logger_;
  mutable std::mutex mutex_;
  TimeJumpDetector jump_detector_;
  WallThrottle jump_log_;
  // Its own queue and thread, as tf2_ros's listener: lookups waiting in callbacks still get tf.
  ros::CallbackQueue queue_;
  ros::NodeHandle nh_;
  ros::Subscriber tf_sub_, static_sub_;
  bool running_ = true;
  std::thread spinner_;
};

}  // namespace footpath_nav
