// footpath_nav/MaskToCloud: footpath mask + registered organized cloud -> obstacle_points
// (background pixels) and footpath_points (footpath pixels).
#include <atomic>
#include <mutex>

#include <message_filters/subscriber.h>
#include <message_filters/sync_policies/approximate_time.h>
#include <message_filters/sync_policies/exact_time.h>
#include <message_filters/synchronizer.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <pluginlib/class_list_macros.hpp>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/image_encodings.h>

#include "footpath_nav/perception/mask_cloud_splitter.h"
#include "footpath_nav/ros/point_cloud2_view.h"

namespace footpath_nav {

using sensor_msgs::Image;
using sensor_msgs::PointCloud2;

class MaskToCloudNodelet : public nodelet::Nodelet {
 private:
  using ExactPolicy = message_filters::sync_policies::ExactTime<Image, PointCloud2>;
  using ApproximatePolicy = message_filters::sync_policies::ApproximateTime<Image, PointCloud2>;

  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    pnh.param("queue_size", queue_size_, 5);
    pnh.param("approximate_sync", approximate_, false);
    pnh.param("unmatched_warning_time", unmatched_warning_time_, 5.0);

    if (approximate_) {
      approximate_sync_ = std::make_unique<message_filters::Synchronizer<ApproximatePolicy>>(
          ApproximatePolicy(queue_size_), mask_sub_, points_sub_);
      approximate_sync_->registerCallback(&MaskToCloudNodelet::syncedCb, this);
    } else {
      exact_sync_ = std::make_unique<message_filters::Synchronizer<ExactPolicy>>(ExactPolicy(queue_size_), mask_sub_,
                                                                                 points_sub_);
      exact_sync_->registerCallback(&MaskToCloudNodelet::syncedCb, this);
    }
    // Seen-but-unpaired inputs are how a stamp mismatch shows up; count them to say so.
    mask_sub_.registerCallback([this](const Image::ConstPtr& m) { last_mask_ = m->header.stamp; ++masks_; });
    points_sub_.registerCallback([this](const PointCloud2::ConstPtr& c) { last_points_ = c->header.stamp; ++clouds_; });
    watchdog_ = nh.createWallTimer(ros::WallDuration(1.0), &MaskToCloudNodelet::checkPairing, this);

    std::lock_guard<std::mutex> lock(connect_mutex_);
    auto connect = [this](const ros::SingleSubscriberPublisher&) { connectCb(); };
    obstacle_pub_ = nh.advertise<PointCloud2>("obstacle_points", 1, connect, connect);
    footpath_pub_ = nh.advertise<PointCloud2>("footpath_points", 1, connect, connect);
  }

  void connectCb() {
    std::lock_guard<std::mutex> lock(connect_mutex_);
    if (obstacle_pub_.getNumSubscribers() == 0 && footpath_pub_.getNumSubscribers() == 0) {
      mask_sub_.unsubscribe();
      points_sub_.unsubscribe();
      subscribed_ = false;
    } else if (!subscribed_) {
      ros::NodeHandle& nh = getNodeHandle();
      mask_sub_.subscribe(nh, "mask", queue_size_);
      points_sub_.subscribe(nh, "points", queue_size_);
      subscribed_ = true;
      last_pair_wall_ = ros::WallTime::now();
      masks_ = clouds_ = 0;
    }
  }

  void checkPairing(const ros::WallTimerEvent&) {
    if (!subscribed_ || (masks_ == 0 && clouds_ == 0)) return;
    if ((ros::WallTime::now() - last_pair_wall_).toSec() < unmatched_warning_time_) return;
    if (masks_ == 0 || clouds_ == 0) {
      // Only one input arrives: almost always a remap pointing at the wrong topic.
      const std::string mask_topic = mask_sub_.getTopic(), points_topic = points_sub_.getTopic();
      NODELET_ERROR_THROTTLE(10.0, "MaskToCloud: %s arrive on %s but nothing on %s for %.0f s; nothing is published. "
                                   "Check that topic (remap %s)",
                             masks_ ? "masks" : "clouds", (masks_ ? mask_topic : points_topic).c_str(),
                             (masks_ ? points_topic : mask_topic).c_str(), unmatched_warning_time_,
                             masks_ ? "points:=, e.g. the launch arg points" : "mask:=");
      masks_ = clouds_ = 0;
      return;
    }
    NODELET_ERROR_THROTTLE(10.0,
                           "MaskToCloud: %u masks and %u clouds arrived in the last %.0f s but no pair matched in "
                           "time (last mask stamp %.3f, last cloud stamp %.3f; sync %s); nothing is published. The "
                           "mask must keep the stamp of the image the cloud is registered to; set "
                           "approximate_sync:=true if the camera stamps colour and depth apart",
                           masks_.load(), clouds_.load(), unmatched_warning_time_, last_mask_.toSec(),
                           last_points_.toSec(), approximate_ ? "approximate" : "exact");
    masks_ = clouds_ = 0;
  }

  void syncedCb(const Image::ConstPtr& mask, const PointCloud2::ConstPtr& cloud) {
    last_pair_wall_ = ros::WallTime::now();
    masks_ = clouds_ = 0;
    if (mask->encoding != sensor_msgs::image_encodings::MONO8 && mask->encoding != sensor_msgs::image_encodings::TYPE_8UC1) {
      NODELET_ERROR_THROTTLE(5.0, "MaskToCloud: mask encoding is '%s', expected mono8 (footpath/mask of "
                                  "footpath_nav/Segmentation); dropping frames", mask->encoding.c_str());
      return;
    }
    if (mask->data.size() < std::size_t(mask->step) * mask->height || mask->step < mask->width) {
      NODELET_ERROR_THROTTLE(5.0, "MaskToCloud: mask buffer is shorter than its size says; dropping frames");
      return;
    }
    const bool want_obstacles = obstacle_pub_.getNumSubscribers() > 0;
    const bool want_footpath = footpath_pub_.getNumSubscribers() > 0;
    if (!want_obstacles && !want_footpath) return;

    auto obstacle = boost::make_shared<PointCloud2>();
    auto footpath = boost::make_shared<PointCloud2>();
    try {
      const PointCloudView view = viewOf(*cloud);
      const cv::Mat mask_view(int(mask->height), int(mask->width), CV_8UC1,
                              const_cast<std::uint8_t*>(mask->data.data()), mask->step);
      splitter_.split(mask_view, view, want_obstacles ? &obstacle->data : nullptr,
                      want_footpath ? &footpath->data : nullptr);
    } catch (const std::exception& e) {
      NODELET_ERROR_THROTTLE(5.0, "MaskToCloud: %s; dropping frames", e.what());
      return;
    }
    if (want_obstacles) publish(obstacle_pub_, obstacle, cloud->header);
    if (want_footpath) publish(footpath_pub_, footpath, cloud->header);
  }

  static void publish(ros::Publisher& pub, const PointCloud2::Ptr& out, const std_msgs::Header& header) {
    out->header = header;
    describeXyzCloud(*out);
    pub.publish(out);
  }

  message_filters::Subscriber<Image> mask_sub_;
  message_filters::Subscriber<PointCloud2> points_sub_;
  std::unique_ptr<message_filters::Synchronizer<ExactPolicy>> exact_sync_;
  std::unique_ptr<message_filters::Synchronizer<ApproximatePolicy>> approximate_sync_;
  ros::Publisher obstacle_pub_, footpath_pub_;
  std::mutex connect_mutex_;
  bool subscribed_ = false;
  int queue_size_ = 5;
  bool approximate_ = false;
  double unmatched_warning_time_ = 5.0;
  MaskCloudSplitter splitter_;

  ros::WallTimer watchdog_;
  ros::WallTime last_pair_wall_;
  std::atomic<unsigned> masks_{0}, clouds_{0};
  ros::Time last_mask_, last_points_;
};

}  // namespace footpath_nav

PLUGINLIB_EXPORT_CLASS(footpath_nav::MaskToCloudNodelet, nodelet::Nodelet)
