// footpath_nav/CloudToScan: PointCloud2 -> LaserScan, pointcloud_to_laserscan's interface.
#include <mutex>
#include <thread>

#include <dynamic_reconfigure/server.h>
#include <message_filters/subscriber.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <pluginlib/class_list_macros.hpp>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/message_filter.h>

#include "footpath_nav/CloudToScanConfig.h"
#include "footpath_nav/perception/scan_flattener.h"
#include "footpath_nav/ros/config_error_reminder.h"
#include "footpath_nav/ros/point_cloud2_view.h"
#include "footpath_nav/ros/tf_listener.h"
#include "footpath_nav/ros/param_defaults.h"

namespace footpath_nav {

using sensor_msgs::PointCloud2;

class CloudToScanNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    // The defaults are cfg/CloudToScan.cfg's (the RealSense colour camera's view on the 0.5 deg
    // grid; ScanFlattener's own, as pointcloud_to_laserscan's, are a full turn at 1 deg).
    const CloudToScanConfig d = CloudToScanConfig::__getDefault__();
    CloudToScanConfig start = d;
    readParam(pnh, "target_frame", target_frame_, "");
    readParam(pnh, "transform_tolerance", tolerance_, 0.01);
    readParam(pnh, "min_height", start.min_height, d.min_height);
    readParam(pnh, "max_height", start.max_height, d.max_height);
    readParam(pnh, "angle_min", start.angle_min, d.angle_min);
    readParam(pnh, "angle_max", start.angle_max, d.angle_max);
    readParam(pnh, "angle_increment", start.angle_increment, d.angle_increment);
    readParam(pnh, "scan_time", scan_time_, 0.1);
    readParam(pnh, "range_min", start.range_min, d.range_min);
    readParam(pnh, "range_max", start.range_max, d.range_max);
    readParam(pnh, "use_inf", start.use_inf, d.use_inf);
    readParam(pnh, "inf_epsilon", start.inf_epsilon, d.inf_epsilon);
    int concurrency_level = 1;
    readParam(pnh, "concurrency_level", concurrency_level, 1);
    // Checked as given, before dynamic_reconfigure clamps values to the .cfg's ranges: a bad
    // config fails at start, loudly.
    try {
      flattener_ = std::make_shared<const ScanFlattener>(scanConfig(start));
    } catch (const std::exception& e) {
      config_error_.report(getNodeHandle(), getName(),
                           std::string("CloudToScan: bad parameter: ") + e.what() + " (in " + pnh.getNamespace() +
                               "); no scan will be published");
      return;
    }
    const ScanConfig config = flattener_->config();
    accepted_ = start;
    reconfigure_ = std::make_unique<dynamic_reconfigure::Server<CloudToScanConfig>>(reconfigure_mutex_, pnh);
    reconfigure_->setCallback(
        boost::bind(&CloudToScanNodelet::reconfigure, this, boost::placeholders::_1, boost::placeholders::_2));

    // As pointcloud_to_laserscan: 1 = single-threaded, else the manager's thread pool with one
    // queued cloud per thread (0 = one per core).
    nh_ = concurrency_level == 1 ? getNodeHandle() : getMTNodeHandle();
    queue_size_ = concurrency_level > 0 ? concurrency_level : int(std::max(1u, std::thread::hardware_concurrency()));

    if (!target_frame_.empty()) {
      tf_buffer_ = std::make_shared<tf2_ros::Buffer>();
      tf_listener_ = std::make_shared<TfListener>(*tf_buffer_, getName());
      tf_filter_ = std::make_unique<tf2_ros::MessageFilter<PointCloud2>>(cloud_sub_, *tf_buffer_, target_frame_,
                                                                         queue_size_, nh_);
      tf_filter_->setTolerance(ros::Duration(tolerance_));
      tf_filter_->registerCallback(boost::bind(&CloudToScanNodelet::cloudCb, this, boost::placeholders::_1));
      tf_filter_->registerFailureCallback(
          boost::bind(&CloudToScanNodelet::failureCb, this, boost::placeholders::_1, boost::placeholders::_2));
    } else {
      cloud_sub_.registerCallback(boost::bind(&CloudToScanNodelet::cloudCb, this, boost::placeholders::_1));
    }

    std::lock_guard<std::mutex> lock(connect_mutex_);
    auto connect = [this](const ros::SingleSubscriberPublisher&) { connectCb(); };
    scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", 10, connect, connect);
    NODELET_INFO("CloudToScan: %zu beams from %.3f to %.3f rad, heights [%g, %g], frame '%s'", flattener_->beamCount(),
                 config.angle_min, flattener_->lastBeamAngle(), config.min_height, config.max_height,
                 target_frame_.empty() ? "(the cloud's)" : target_frame_.c_str());
  }

  static ScanConfig scanConfig(const CloudToScanConfig& c) {
    ScanConfig config;
    config.min_height = c.min_height;
    config.max_height = c.max_height;
    config.angle_min = c.angle_min;
    config.angle_max = c.angle_max;
    config.angle_increment = c.angle_increment;
    config.range_min = c.range_min;
    config.range_max = c.range_max;
    config.use_inf = c.use_inf;
    config.inf_epsilon = c.inf_epsilon;
    return config;
  }

  // A new flattener for the next cloud. A setting it refuses keeps the current one, and the
  // server reports the kept values back (so rqt_reconfigure shows what the scan uses).
  void reconfigure(CloudToScanConfig& c, uint32_t /*level*/) {
    try {
      auto next = std::make_shared<const ScanFlattener>(scanConfig(c));
      std::lock_guard<std::mutex> lock(flattener_mutex_);
      flattener_ = next;
      accepted_ = c;
    } catch (const std::exception& e) {
      NODELET_ERROR("CloudToScan: reconfigure refused: %s; the scan keeps its settings", e.what());
      c = accepted_;
    }
  }

  std::shared_ptr<const ScanFlattener> flattener() {
    std::lock_guard<std::mutex> lock(flattener_mutex_);
    return flattener_;
  }

  void connectCb() {
    std::lock_guard<std::mutex> lock(connect_mutex_);
    if (scan_pub_.getNumSubscribers() == 0) {
      cloud_sub_.unsubscribe();
    } else if (!cloud_sub_.getSubscriber()) {
      cloud_sub_.subscribe(nh_, "cloud_in", queue_size_);
    }
  }

  void failureCb(const PointCloud2::ConstPtr& cloud, tf2_ros::filter_failure_reasons::FilterFailureReason reason) {
    static const char* reasons[] = {"no transform yet", "the cloud is older than the tf buffer",
                                    "the cloud has an empty frame_id"};
    NODELET_ERROR_THROTTLE(5.0,
                           "CloudToScan: no transform from '%s' to target_frame '%s' at t=%.3f (%s); dropping "
                           "clouds. Check that tf publishes that chain (rosrun tf2_tools view_frames.py), or leave "
                           "target_frame empty to scan in the cloud's frame",
                           cloud->header.frame_id.c_str(), target_frame_.c_str(), cloud->header.stamp.toSec(),
                           reason < 3 ? reasons[reason] : "unknown");
  }

  void cloudCb(const PointCloud2::ConstPtr& cloud) {
    PointCloudView view;
    try {
      view = viewOf(*cloud);
    } catch (const std::exception& e) {
      NODELET_ERROR_THROTTLE(5.0, "CloudToScan: %s; dropping clouds", e.what());
      return;
    }
    Eigen::Isometry3f to_scan = Eigen::Isometry3f::Identity();
    if (!target_frame_.empty() && target_frame_ != cloud->header.frame_id) {
      try {
        to_scan = tf2::transformToEigen(
                      tf_buffer_->lookupTransform(target_frame_, cloud->header.frame_id, cloud->header.stamp))
                      .cast<float>();
      } catch (const tf2::TransformException& e) {
        NODELET_ERROR_THROTTLE(5.0, "CloudToScan: %s; dropping clouds", e.what());
        return;
      }
    }

    const std::shared_ptr<const ScanFlattener> flattener = this->flattener();
    auto scan = boost::make_shared<sensor_msgs::LaserScan>();
    scan->header = cloud->header;
    if (!target_frame_.empty()) scan->header.frame_id = target_frame_;
    const ScanConfig& c = flattener->config();
    scan->angle_min = float(c.angle_min);
    scan->angle_max = float(flattener->lastBeamAngle());
    scan->angle_increment = float(c.angle_increment);
    scan->time_increment = 0.f;
    scan->scan_time = float(scan_time_);
    scan->range_min = float(c.range_min);
    scan->range_max = float(std::min(c.range_max, double(std::numeric_limits<float>::max())));
    flattener->flatten(view, to_scan, scan->ranges);
    scan_pub_.publish(scan);
  }

  std::mutex flattener_mutex_;
  std::shared_ptr<const ScanFlattener> flattener_;
  CloudToScanConfig accepted_;  // the settings of flattener_
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<CloudToScanConfig>> reconfigure_;
  ros::NodeHandle nh_;
  std::string target_frame_;
  ConfigErrorReminder config_error_;
  double tolerance_ = 0.01, scan_time_ = 0.1;
  int queue_size_ = 1;
  message_filters::Subscriber<PointCloud2> cloud_sub_;
  std::shared_ptr<tf2_ros::Buffer> tf_buffer_;
  std::shared_ptr<TfListener> tf_listener_;
  std::unique_ptr<tf2_ros::MessageFilter<PointCloud2>> tf_filter_;
  ros::Publisher scan_pub_;
  std::mutex connect_mutex_;
};

}  // namespace footpath_nav

PLUGINLIB_EXPORT_CLASS(footpath_nav::CloudToScanNodelet, nodelet::Nodelet)
