#include "footpath_nav/ros/tf_listener.h"

#include <tf2/exceptions.h>

#include <utility>
#include <vector>

namespace footpath_nav {

TfListener::TfListener(tf2_ros::Buffer& buffer, const std::string& logger, double jump_tolerance)
    : buffer_(buffer), logger_(logger), jump_detector_(jump_tolerance) {
  buffer_.setUsingDedicatedThread(true);  // lookups with a timeout may wait: this thread fills it
  nh_.setCallbackQueue(&queue_);
  const auto hints = ros::TransportHints().tcpNoDelay();
  tf_sub_ = nh_.subscribe<tf2_msgs::TFMessage>(
      "/tf", 100, [this](const ros::MessageEvent<tf2_msgs::TFMessage const>& e) { received(e, false); },
      ros::VoidConstPtr(), hints);
  static_sub_ = nh_.subscribe<tf2_msgs::TFMessage>(
      "/tf_static", 100, [this](const ros::MessageEvent<tf2_msgs::TFMessage const>& e) { received(e, true); },
      ros::VoidConstPtr(), hints);
  spinner_ = std::thread([this] {
    while (running_ && nh_.ok()) queue_.callAvailable(ros::WallDuration(0.05));
  });
}

TfListener::~TfListener() {
  running_ = false;
  tf_sub_.shutdown();
  static_sub_.shutdown();
  if (spinner_.joinable()) spinner_.join();
}

unsigned TfListener::jumps() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return jump_detector_.jumps();
}

void TfListener::received(const ros::MessageEvent<tf2_msgs::TFMessage const>& event, bool is_static) {
  const tf2_msgs::TFMessage& msg = *event.getConstMessage();
  const std::string authority = event.getPublisherName();
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::pair<std::string, double>> stamps;
  if (!is_static)
    for (const auto& t : msg.transforms) stamps.emplace_back(t.child_frame_id, t.header.stamp.toSec());
  if (jump_detector_.observe(ros::Time::now().toSec(), stamps)) {
    buffer_.clear();
    if (jump_log_.ready()) {  // a bag may loop every second
      ROS_INFO_NAMED(logger_,
                     "tf: time moved backwards (a looping bag or a restarted simulator, %u time(s) so "
                     "far); cleared the buffer's moving transforms, kept the static ones",
                     jump_detector_.jumps());
    }
  }
  for (const auto& t : msg.transforms) {
    try {
      buffer_.setTransform(t, authority, is_static);
    } catch (const tf2::TransformException& e) {
      ROS_ERROR_THROTTLE_NAMED(10.0, logger_, "tf: bad transform from %s ('%s' -> '%s'): %s", authority.c_str(),
                               t.header.frame_id.c_str(), t.child_frame_id.c_str(), e.what());
    }
  }
}

}  // namespace footpath_nav
