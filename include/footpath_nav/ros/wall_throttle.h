// True at most once per `period` s of wall time. For what happens at every loop of a bag:
// ROS_*_THROTTLE counts sim time, and lets a line through at every jump back.
#pragma once

#include <ros/time.h>

namespace footpath_nav {

class WallThrottle {
 public:
  explicit WallThrottle(double period_s = 10.0) : period_(period_s) {}
  bool ready() {
    const ros::WallTime now = ros::WallTime::now();
    if (!last_.isZero() && (now - last_).toSec() < period_) return false;
    last_ = now;
    return true;
  }

 private:
  double period_;
  ros::WallTime last_;
};

}  // namespace footpath_nav
