// footpath_nav/HeapTrim: gives the manager's freed heap pages back to the kernel on a wall timer,
// so that its resident set follows what the nodelets hold (include/footpath_nav/memory/heap_trim.h).
#include <cmath>
#include <string>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>

#include "footpath_nav/memory/heap_trim.h"
#include "footpath_nav/ros/config_error_reminder.h"
#include "footpath_nav/ros/param_defaults.h"

namespace footpath_nav {

class HeapTrimNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    readParam(pnh, "period", period_, 5.0);
    if (!std::isfinite(period_) || period_ <= 0.0) {
      config_error_.report(getNodeHandle(), getName(),
                           "HeapTrim: bad configuration in " + pnh.getNamespace() + ": period must be > 0 s, not " +
                               std::to_string(period_) +
                               "; the heap is not trimmed (heap_trim_period:=0 in "
                               "footpath_nav.launch does not load HeapTrim)");
      return;
    }
    // Wall time: a replayed bag's clock jumps back and may stand still; memory does neither.
    timer_ = pnh.createWallTimer(ros::WallDuration(period_), &HeapTrimNodelet::trim, this);
    NODELET_INFO("HeapTrim: the manager's free heap pages go back to the kernel every %.1f s", period_);
  }

  void trim(const ros::WallTimerEvent&) {
    const ros::WallTime t0 = ros::WallTime::now();
    const HeapTrimResult r = trimHeap();
    NODELET_DEBUG("HeapTrim: resident %.1f -> %.1f MB in %.1f ms", r.resident_before / 1048576.0,
                  r.resident_after / 1048576.0, (ros::WallTime::now() - t0).toSec() * 1e3);
  }

  double period_ = 5.0;
  ros::WallTimer timer_;
  ConfigErrorReminder config_error_;
};

}  // namespace footpath_nav

PLUGINLIB_EXPORT_CLASS(footpath_nav::HeapTrimNodelet, nodelet::Nodelet)
