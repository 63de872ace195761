#include "footpath_nav/ros/config_error_reminder.h"

#include <ros/console.h>

namespace footpath_nav {

void ConfigErrorReminder::report(ros::NodeHandle& nh, const std::string& logger, const std::string& text,
                                 double period_s) {
  logger_ = logger;
  text_ = text;
  ROS_FATAL_NAMED(logger_, "%s", text_.c_str());
  timer_ = nh.createWallTimer(ros::WallDuration(period_s),
                              [this](const ros::WallTimerEvent&) { ROS_ERROR_NAMED(logger_, "%s", text_.c_str()); });
}

}  // namespace footpath_nav
