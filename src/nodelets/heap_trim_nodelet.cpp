// footpath_nav/HeapTrim: gives the manager's freed heap pages back to the kernel on a wall timer,
// so that its resident set follows what the nodelets hold (include/footpath_nav/memory/heap_trim.h).
// Publishes ~status (diagnostic_msgs/DiagnosticStatus) after each trim: resident set and heap use.
#include <cmath>
#include <cstdio>
#include <string>

#include <boost/make_shared.hpp>
#include <diagnostic_msgs/DiagnosticStatus.h>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>

#include "footpath_nav/memory/heap_trim.h"
#include "footpath_nav/ros/config_error_reminder.h"
#include "footpath_nav/ros/diagnostic_values.h"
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
    status_pub_ = pnh.advertise<diagnostic_msgs::DiagnosticStatus>("status", 1);
    int mmap_threshold = 1 << 20;  // below a Velodyne cloud (1.3 MB) and a split camera cloud (1.4 MB)
    readParam(pnh, "mmap_threshold", mmap_threshold, mmap_threshold);
    if (mmap_threshold < 0 || (mmap_threshold > 0 && !setMmapThreshold(std::size_t(mmap_threshold)))) {
      config_error_.report(getNodeHandle(), getName(),
                           "HeapTrim: bad configuration in " + pnh.getNamespace() +
                               ": mmap_threshold must be 0 (glibc's own) or 1 to 33554432 bytes, not " +
                               std::to_string(mmap_threshold) + "; the heap is not trimmed");
      return;
    }
    // Wall time: a replayed bag's clock jumps back and may stand still; memory does neither.
    timer_ = pnh.createWallTimer(ros::WallDuration(period_), &HeapTrimNodelet::trim, this);
    if (mmap_threshold > 0)
      NODELET_INFO(
          "HeapTrim: the manager's free heap pages go back to the kernel every %.1f s, blocks of %d bytes or "
          "more at free()",
          period_, mmap_threshold);
    else NODELET_INFO("HeapTrim: the manager's free heap pages go back to the kernel every %.1f s", period_);
  }

  void trim(const ros::WallTimerEvent&) {
    const ros::WallTime t0 = ros::WallTime::now();
    const HeapTrimResult r = trimHeap();
    NODELET_DEBUG("HeapTrim: resident %.1f -> %.1f MB in %.1f ms", r.resident_before / 1048576.0,
                  r.resident_after / 1048576.0, (ros::WallTime::now() - t0).toSec() * 1e3);
    if (status_pub_.getNumSubscribers() == 0) return;
    auto status = boost::make_shared<diagnostic_msgs::DiagnosticStatus>();
    status->name = getName();
    status->level = diagnostic_msgs::DiagnosticStatus::OK;
    status->message = r.released ? "trimmed" : "nothing to give back";
    addMegabytes(*status, "resident_before_mb", r.resident_before);
    addMegabytes(*status, "resident_mb", r.resident_after);
    addMegabytes(*status, "heap_in_use_mb", r.heap.in_use);
    addMegabytes(*status, "heap_free_held_mb", r.heap.free_held);
    addMegabytes(*status, "heap_mmapped_mb", r.heap.mmapped);
    status_pub_.publish(status);
  }

  double period_ = 5.0;
  ros::WallTimer timer_;
  ros::Publisher status_pub_;
  ConfigErrorReminder config_error_;
};

}  // namespace footpath_nav

PLUGINLIB_EXPORT_CLASS(footpath_nav::HeapTrimNodelet, nodelet::Nodelet)
