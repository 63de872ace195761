// footpath_nav/MaskToCloud: footpath mask + registered organized cloud -> obstacle_points
// (background pixels) and footpath_points (footpath pixels). With fill_holes_on_ground, background
// pixels without depth go where their rays meet the ground (glass, see ground_ray_fill.h), which
// needs camera_info (the intrinsics) and tf from ground_frame to the cloud's frame.
// With bridge_ground_seams, narrow background seams on the ground between footpath are footpath
// (ground_seam_bridge.h), which needs that tf too.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

#include <boost/make_shared.hpp>
#include <diagnostic_msgs/DiagnosticStatus.h>
#include <message_filters/subscriber.h>
#include <message_filters/sync_policies/approximate_time.h>
#include <message_filters/synchronizer.h>
#include <nodelet/nodelet.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <pluginlib/class_list_macros.hpp>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/image_encodings.h>
#include <std_msgs/Header.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>

#include "footpath_nav/perception/mask_cloud_splitter.h"
#include "footpath_nav/perception/stamp_pairer.h"
#include "footpath_nav/ros/config_error_reminder.h"
#include "footpath_nav/ros/diagnostic_values.h"
#include "footpath_nav/ros/latest_only_runner.h"
#include "footpath_nav/ros/point_cloud2_view.h"
#include "footpath_nav/ros/tf_listener.h"
#include "footpath_nav/ros/wall_throttle.h"
#include "footpath_nav/ros/param_defaults.h"

namespace footpath_nav {

using sensor_msgs::CameraInfo;
using sensor_msgs::Image;
using sensor_msgs::PointCloud2;

class MaskToCloudNodelet : public nodelet::Nodelet {
 public:
  ~MaskToCloudNodelet() override {
    intake_running_ = false;
    if (intake_thread_.joinable()) intake_thread_.join();
    mask_sub_.unsubscribe();
    points_sub_.unsubscribe();
    split_runner_.reset();  // waits for a split in progress
  }

 private:
  using ApproximatePolicy = message_filters::sync_policies::ApproximateTime<Image, PointCloud2>;
  using Pairer = StampPairer<Image::ConstPtr, PointCloud2::ConstPtr>;

  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    readParam(pnh, "queue_size", queue_size_, 5);
    readParam(pnh, "approximate_sync", approximate_, false);
    readParam(pnh, "unmatched_warning_time", unmatched_warning_time_, 5.0);
    readParam(pnh, "fill_holes_on_ground", fill_holes_, true);
    readParam(pnh, "ground_frame", ground_frame_, std::string("base_link"));
    readParam(pnh, "ground_height", ground_height_, 0.0);
    readParam(pnh, "fill_range", fill_range_, 5.0);
    readParam(pnh, "bridge_ground_seams", bridge_seams_, true);
    readParam(pnh, "seam_max_depth", seam_max_depth_, 0.5);
    readParam(pnh, "seam_ground_tolerance", seam_ground_tolerance_, 0.06);
    readParam(pnh, "seam_min_width", seam_min_width_, 1.0);
    if (bridge_seams_ && !(seam_max_depth_ > 0 && seam_ground_tolerance_ > 0 && seam_min_width_ >= 0)) {
      config_error_.report(nh, getName(),
                           "MaskToCloud: bad parameter " + pnh.resolveName("seam_max_depth") + " (" +
                               std::to_string(seam_max_depth_) + "), " + pnh.resolveName("seam_ground_tolerance") +
                               " (" + std::to_string(seam_ground_tolerance_) + ") or " +
                               pnh.resolveName("seam_min_width") + " (" + std::to_string(seam_min_width_) +
                               "): the first two must be > 0 m and the last >= 0 m (the deepest seam between "
                               "pavings taken for footpath, how far off the ground its points may lie, and how wide "
                               "across the view it must be), or set bridge_ground_seams:=false; nothing will be "
                               "published");
      return;
    }
    if (queue_size_ < 1) {
      config_error_.report(nh, getName(),
                           "MaskToCloud: bad parameter " + pnh.resolveName("queue_size") + ": must be >= 1 (got " +
                               std::to_string(queue_size_) +
                               "; it is how many masks and clouds wait for their "
                               "partner, e.g. the cloud rate times the segmentation's latency); nothing will be "
                               "published");
      return;
    }
    if (fill_holes_ && !(fill_range_ > 0)) {
      config_error_.report(nh, getName(),
                           "MaskToCloud: bad parameter " + pnh.resolveName("fill_range") + ": must be > 0 m (got " +
                               std::to_string(fill_range_) +
                               "; it is how far from the camera a hole pixel's ground "
                               "point may be, e.g. the costmap's obstacle_range); nothing will be published");
      return;
    }
    if (fill_holes_ || bridge_seams_) {
      tf_buffer_ = std::make_shared<tf2_ros::Buffer>();
      tf_listener_ = std::make_shared<TfListener>(*tf_buffer_, getName());
    }

    // Masks and clouds are paired on a thread of their own, so that none waits behind a split
    // (the subscriber queues stay short); the newest pair is split on the nodelet's queue.
    split_runner_ = std::make_unique<LatestOnlyRunner<std::pair<Image::ConstPtr, PointCloud2::ConstPtr>>>(
        nh.getCallbackQueue(), [this](auto& pair) { syncedCb(pair.first, pair.second); });
    intake_nh_ = nh;
    intake_nh_.setCallbackQueue(&intake_queue_);
    intake_thread_ = std::thread([this] {
      while (intake_running_ && intake_nh_.ok()) intake_queue_.callAvailable(ros::WallDuration(0.05));
    });

    // Exact pairs come from a StampPairer (it survives time going back, ExactTime does not);
    // approximate ones from message_filters, started afresh when time goes back.
    if (approximate_) resetApproximateSync();
    // One segmenter and one camera keep their frames' order: a cloud older than the newest mask
    // can no longer pair, so only the clouds within the segmentation's latency wait.
    else exact_pairer_ = std::make_unique<Pairer>(std::size_t(queue_size_), true);
    mask_sub_.registerCallback(&MaskToCloudNodelet::maskCb, this);
    points_sub_.registerCallback(&MaskToCloudNodelet::cloudCb, this);
    status_pub_ = getPrivateNodeHandle().advertise<diagnostic_msgs::DiagnosticStatus>("status", 1);
    watchdog_ = nh.createWallTimer(ros::WallDuration(1.0), &MaskToCloudNodelet::checkPairing, this);

    std::lock_guard<std::mutex> lock(connect_mutex_);
    auto connect = [this](const ros::SingleSubscriberPublisher&) { connectCb(); };
    obstacle_pub_ = nh.advertise<PointCloud2>("obstacle_points", 1, connect, connect);
    footpath_pub_ = nh.advertise<PointCloud2>("footpath_points", 1, connect, connect);
  }

  void resetApproximateSync() {
    approximate_sync_ =
        std::make_unique<message_filters::Synchronizer<ApproximatePolicy>>(ApproximatePolicy(queue_size_));
    approximate_sync_->registerCallback(&MaskToCloudNodelet::offerPair, this);
  }

  // A looping bag or a restarted simulator: what waits for a partner belongs to the old timeline.
  // Returns the time now.
  ros::Time checkTimeJump() {
    const ros::Time now = ros::Time::now();
    if (now < last_now_) {
      if (jump_log_.ready())  // a fast looping bag jumps every second
        NODELET_INFO(
            "MaskToCloud: time moved backwards (%.3f -> %.3f s); unpaired masks and clouds dropped "
            "(said once per 10 s)",
            last_now_.toSec(), now.toSec());
      if (approximate_) resetApproximateSync();
      else exact_pairer_->clear();
      last_jump_wall_ = ros::WallTime::now();
    }
    last_now_ = now;
    return now;
  }

  // A mask or cloud stamped well after now, within a few seconds of time jumping back, was made
  // before the jump (the mask of the image in segmentation at a looping bag's end). Paired in
  // order it would drop the new timeline's waiting clouds, and with them the next pair: it is
  // dropped instead. At other times it is a clock problem: said, and paired as usual.
  bool fromBeforeAJump(const ros::Time& stamp, const ros::Time& now, const char* what) {
    if (now.isZero() || stamp <= now + ros::Duration(kFutureTolerance)) return false;
    if (!last_jump_wall_.isZero() && (ros::WallTime::now() - last_jump_wall_).toSec() < kJumpAftermath) return true;
    NODELET_WARN_THROTTLE(10.0,
                          "MaskToCloud: a %s stamped %.3f s arrived at ROS time %.3f s, more than %.1f s ahead. "
                          "Check that the camera and this node share a clock (use_sim_time with a bag's --clock, "
                          "or NTP)",
                          what, stamp.toSec(), now.toSec(), kFutureTolerance);
    return false;
  }

  void maskCb(const Image::ConstPtr& mask) {
    last_mask_ = mask->header.stamp;
    ++masks_;
    pair(mask, nullptr);
  }

  void pendingCb(const std_msgs::Header::ConstPtr& header) {
    std::lock_guard<std::mutex> lock(pair_mutex_);
    const ros::Time now = checkTimeJump();
    if (fromBeforeAJump(header->stamp, now, "mask_pending header")) return;
    exact_pairer_->expectFirst(std::int64_t(header->stamp.toNSec()));
  }

  void cloudCb(const PointCloud2::ConstPtr& cloud) {
    last_points_ = cloud->header.stamp;
    ++clouds_;
    pair(nullptr, cloud);
  }

  // One of mask and cloud has arrived; splits it with its partner if that is waiting.
  void pair(Image::ConstPtr mask, PointCloud2::ConstPtr cloud) {
    std::unique_lock<std::mutex> lock(pair_mutex_);
    const ros::Time now = checkTimeJump();
    if (fromBeforeAJump(mask ? mask->header.stamp : cloud->header.stamp, now, mask ? "mask" : "cloud")) return;
    if (approximate_) {
      if (mask) approximate_sync_->add<0>(mask);
      else approximate_sync_->add<1>(cloud);
      return;
    }
    if (mask) {
      auto waiting = exact_pairer_->addFirst(std::int64_t(mask->header.stamp.toNSec()), mask);
      if (!waiting) return;
      cloud = *waiting;
    } else {
      auto waiting = exact_pairer_->addSecond(std::int64_t(cloud->header.stamp.toNSec()), cloud);
      if (!waiting) return;
      mask = *waiting;
    }
    lock.unlock();
    offerPair(mask, cloud);
  }

  void offerPair(const Image::ConstPtr& mask, const PointCloud2::ConstPtr& cloud) {
    ++pairs_;
    split_runner_->offer({mask, cloud});
  }

  void connectCb() {
    std::lock_guard<std::mutex> lock(connect_mutex_);
    if (obstacle_pub_.getNumSubscribers() == 0 && footpath_pub_.getNumSubscribers() == 0) {
      mask_sub_.unsubscribe();
      points_sub_.unsubscribe();
      pending_sub_.shutdown();
      info_sub_.shutdown();
      subscribed_ = false;
      std::lock_guard<std::mutex> pair_lock(pair_mutex_);  // nobody listens: let the clouds go
      if (exact_pairer_) exact_pairer_->clear();
    } else if (!subscribed_) {
      ros::NodeHandle& nh = getNodeHandle();
      // The pairer holds what waits for a partner; the subscriber queues only bridge the intake
      // thread's wake-up.
      mask_sub_.subscribe(intake_nh_, "mask", std::min(queue_size_, 5));
      points_sub_.subscribe(intake_nh_, "points", std::min(queue_size_, 5));
      // Which images the segmenter started on (Segmentation's mask_pending): the clouds of those it
      // skips need not wait. Without a publisher the pairer waits for newer masks, as before.
      if (!approximate_) pending_sub_ = intake_nh_.subscribe("mask_pending", 10, &MaskToCloudNodelet::pendingCb, this);
      if (fill_holes_) info_sub_ = nh.subscribe("camera_info", 1, &MaskToCloudNodelet::infoCb, this);
      subscribed_ = true;
      last_pair_wall_ = ros::WallTime::now();
      masks_ = clouds_ = 0;
    }
  }

  // What waits for a partner, once a second on ~status: the pairer's share of the manager's memory.
  void publishStatus() {
    if (status_pub_.getNumSubscribers() == 0) return;
    auto status = boost::make_shared<diagnostic_msgs::DiagnosticStatus>();
    status->name = getName();
    std::size_t masks = 0, clouds = 0, bytes = 0, dropped = 0;
    {
      std::lock_guard<std::mutex> lock(pair_mutex_);
      if (exact_pairer_) {
        masks = exact_pairer_->waitingFirsts(), clouds = exact_pairer_->waitingSeconds();
        bytes = exact_pairer_->waitingSecondsSize([](const PointCloud2::ConstPtr& c) { return c->data.size(); });
        dropped = exact_pairer_->dropped();
      }
    }
    const bool pairing = pairedLately();
    status->level =
        !subscribed_ || pairing ? diagnostic_msgs::DiagnosticStatus::OK : diagnostic_msgs::DiagnosticStatus::WARN;
    status->message = !subscribed_ ? "not subscribed (nobody listens)" : pairing ? "pairing" : "no pair matched lately";
    addValue(*status, "pairs", std::to_string(pairs_.load()));
    addValue(*status, "masks_waiting", std::to_string(masks));
    addValue(*status, "clouds_waiting", std::to_string(clouds));
    addMegabytes(*status, "clouds_waiting_mb", bytes);
    addValue(*status, "dropped_unpaired", std::to_string(dropped));
    addValue(*status, "sync", approximate_ ? "approximate (waiting not counted)" : "exact");
    status_pub_.publish(status);
  }

  bool pairedLately() const { return (ros::WallTime::now() - last_pair_wall_).toSec() < unmatched_warning_time_; }

  void checkPairing(const ros::WallTimerEvent&) {
    publishStatus();
    if (!subscribed_ || (masks_ == 0 && clouds_ == 0)) return;
    if (pairedLately()) return;
    if (masks_ == 0 || clouds_ == 0) {
      // Only one input arrives: almost always a remap pointing at the wrong topic.
      const std::string mask_topic = mask_sub_.getTopic(), points_topic = points_sub_.getTopic();
      NODELET_ERROR_THROTTLE(10.0,
                             "MaskToCloud: %s arrive on %s but nothing on %s for %.0f s; nothing is published. "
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

  void infoCb(const CameraInfo::ConstPtr& info) {
    std::lock_guard<std::mutex> lock(info_mutex_);
    info_ = info;
  }

  // The ground plane n . p = d in the cloud's frame, or false (with a warning naming what is missing).
  bool groundPlane(const PointCloud2& cloud, Eigen::Vector3f& n, float& d) {
    try {
      // The camera's mount is rigid: the latest transform is as good as the stamp's.
      const Eigen::Isometry3d cloud_from_ground =
          tf2::transformToEigen(tf_buffer_->lookupTransform(cloud.header.frame_id, ground_frame_, ros::Time(0)));
      const Eigen::Vector3d up = cloud_from_ground.linear() * Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d on_ground = cloud_from_ground * Eigen::Vector3d(0, 0, ground_height_);
      n = up.cast<float>(), d = float(up.dot(on_ground));
      return true;
    } catch (const tf2::TransformException& e) {
      NODELET_WARN_THROTTLE(10.0,
                            "MaskToCloud: no transform from ground_frame '%s' to the cloud's frame '%s' (%s); "
                            "until tf has it, background pixels without depth are dropped and seams are "
                            "not bridged",
                            ground_frame_.c_str(), cloud.header.frame_id.c_str(), e.what());
    }
    return false;
  }

  // The ground (n . p = d) seen from this cloud's camera, or null (then holes are dropped, with a
  // warning).
  std::unique_ptr<GroundRayFill> groundFill(const PointCloud2& cloud, const Eigen::Vector3f& n, float d) {
    CameraInfo::ConstPtr info;
    {
      std::lock_guard<std::mutex> lock(info_mutex_);
      info = info_;
    }
    if (!info) {
      NODELET_WARN_THROTTLE(10.0,
                            "MaskToCloud: no camera_info on %s yet; background pixels without depth "
                            "(glass) are dropped until it comes. Remap camera_info to the colour camera's, "
                            "or set fill_holes_on_ground:=false",
                            info_sub_.getTopic().c_str());
      return nullptr;
    }
    try {
      return std::make_unique<GroundRayFill>(
          GroundRayFill::forGrid(info->K[0], info->K[4], info->K[2], info->K[5], int(info->width), int(info->height),
                                 int(cloud.width), int(cloud.height), n, d, float(fill_range_)));
    } catch (const std::invalid_argument& e) {
      NODELET_ERROR_THROTTLE(10.0,
                             "MaskToCloud: cannot fill depth holes: %s; background pixels without depth "
                             "are dropped",
                             e.what());
    }
    return nullptr;
  }

  void syncedCb(const Image::ConstPtr& mask, const PointCloud2::ConstPtr& cloud) {
    last_pair_wall_ = ros::WallTime::now();
    masks_ = clouds_ = 0;
    if (mask->encoding != sensor_msgs::image_encodings::MONO8 &&
        mask->encoding != sensor_msgs::image_encodings::TYPE_8UC1) {
      NODELET_ERROR_THROTTLE(5.0,
                             "MaskToCloud: mask encoding is '%s', expected mono8 (footpath/mask of "
                             "footpath_nav/Segmentation); dropping frames",
                             mask->encoding.c_str());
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
    // One tf lookup per frame for both uses of the ground plane.
    const bool fill_holes = fill_holes_ && want_obstacles;
    Eigen::Vector3f n;
    float d = 0.f;
    const bool have_ground = (fill_holes || bridge_seams_) && groundPlane(*cloud, n, d);
    const std::unique_ptr<GroundRayFill> fill = fill_holes && have_ground ? groundFill(*cloud, n, d) : nullptr;
    std::optional<GroundSeamBridge> bridge;
    if (bridge_seams_ && have_ground)
      bridge.emplace(n, d, float(seam_ground_tolerance_), float(seam_max_depth_), float(seam_min_width_));
    try {
      const PointCloudView view = viewOf(*cloud);
      const cv::Mat mask_view(int(mask->height), int(mask->width), CV_8UC1,
                              const_cast<std::uint8_t*>(mask->data.data()), mask->step);
      const auto counts =
          splitter_.split(mask_view, view, want_obstacles ? &obstacle->data : nullptr,
                          want_footpath ? &footpath->data : nullptr, fill.get(), bridge ? &*bridge : nullptr);
      if (counts.bridged > 0)
        NODELET_INFO_THROTTLE(10.0,
                              "MaskToCloud: %zu background pixels lying on the ground between footpath taken "
                              "for a seam in it (bridge_ground_seams)",
                              counts.bridged);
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

  ros::CallbackQueue intake_queue_;
  ros::NodeHandle intake_nh_;
  std::atomic<bool> intake_running_{true};
  std::thread intake_thread_;
  std::unique_ptr<LatestOnlyRunner<std::pair<Image::ConstPtr, PointCloud2::ConstPtr>>> split_runner_;
  message_filters::Subscriber<Image> mask_sub_;
  message_filters::Subscriber<PointCloud2> points_sub_;
  std::mutex pair_mutex_;
  std::unique_ptr<Pairer> exact_pairer_;
  ros::Time last_now_;
  ros::WallTime last_jump_wall_;
  static constexpr double kFutureTolerance = 0.5;  // s a stamp may lead ROS time (clock steps, skew)
  static constexpr double kJumpAftermath = 2.0;  // wall s after a jump in which old stamps still arrive
  WallThrottle jump_log_;
  std::unique_ptr<message_filters::Synchronizer<ApproximatePolicy>> approximate_sync_;
  ros::Publisher obstacle_pub_, footpath_pub_, status_pub_;
  std::atomic<std::uint64_t> pairs_{0};
  std::mutex connect_mutex_;
  bool subscribed_ = false;
  int queue_size_ = 5;
  bool approximate_ = false;
  double unmatched_warning_time_ = 5.0;
  MaskCloudSplitter splitter_;

  bool fill_holes_ = true;
  std::string ground_frame_;
  double ground_height_ = 0.0, fill_range_ = 5.0;
  bool bridge_seams_ = true;
  double seam_max_depth_ = 0.5, seam_ground_tolerance_ = 0.06, seam_min_width_ = 1.0;
  ros::Subscriber info_sub_, pending_sub_;
  std::mutex info_mutex_;
  CameraInfo::ConstPtr info_;
  std::shared_ptr<tf2_ros::Buffer> tf_buffer_;
  std::shared_ptr<TfListener> tf_listener_;

  ros::WallTimer watchdog_;
  ConfigErrorReminder config_error_;
  ros::WallTime last_pair_wall_;
  std::atomic<unsigned> masks_{0}, clouds_{0};
  ros::Time last_mask_, last_points_;
};

}  // namespace footpath_nav

PLUGINLIB_EXPORT_CLASS(footpath_nav::MaskToCloudNodelet, nodelet::Nodelet)
