// A nodelet that a config error disables says why loudly at load (FATAL) and again every 10 s
// (ERROR): a user who opens the log later, or a test that listens after the load, still reads
// which param is wrong. The nodelet stays loaded and the manager runs on.
#pragma once

#include <string>

#include <ros/node_handle.h>
#include <ros/wall_timer.h>

namespace footpath_nav {

class ConfigErrorReminder {
 public:
  // `logger` is the nodelet's getName(); `text` names the problem and the fix.
  void report(ros::NodeHandle& nh, const std::string& logger, const std::string& text, double period_s = 10.0);
  bool active() const { return !text_.empty(); }
  void stop() { timer_.stop(); }

 private:
  std::string logger_, text_;
  ros::WallTimer timer_;
};

}  // namespace footpath_nav
