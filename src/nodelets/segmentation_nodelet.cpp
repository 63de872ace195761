// footpath_nav/Segmentation: image -> footpath mask (and a tinted overlay while someone watches).
// mask_pending carries the header of each image as inference starts on it: the images it falls
// behind on are never segmented, and MaskToCloud lets their clouds go at once.
#include <mutex>

#include <boost/make_shared.hpp>
#include <std_msgs/Header.h>

#include <cv_bridge/cv_bridge.h>
#include <image_transport/image_transport.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <pluginlib/class_list_macros.hpp>
#include <sensor_msgs/image_encodings.h>

#include "footpath_nav/perception/segmenter.h"
#include "footpath_nav/ros/config_error_reminder.h"
#include "footpath_nav/ros/param_defaults.h"

namespace footpath_nav {

class SegmentationNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();

    SegmenterConfig config;
    try {
      readParam(pnh, "model", config.model, "");
      readParam(pnh, "input_width", config.input_width, config.input_width);
      readParam(pnh, "input_height", config.input_height, config.input_height);
      readTriple(pnh, "mean", config.normalisation.mean);
      readTriple(pnh, "std", config.normalisation.std);
      readParam(pnh, "footpath_class", config.rule.footpath_class, config.rule.footpath_class);
      double threshold = config.rule.threshold;
      readParam(pnh, "threshold", threshold, threshold);
      config.rule.threshold = float(threshold);
      readParam(pnh, "backend", config.backend, config.backend);
      readParam(pnh, "target", config.target, config.target);
      readParam(pnh, "threads", config.threads, config.threads);
      readParam(pnh, "queue_size", queue_size_, 1);
      readParam(pnh, "overlay_alpha", overlay_alpha_, 0.5);
      readTriple(pnh, "overlay_color", overlay_rgb_);

      segmenter_ = std::make_unique<Segmenter>(config);
    } catch (const std::exception& e) {
      config_error_.report(nh, getName(), std::string("Segmentation disabled (no masks are published): ") + e.what());
      return;
    }
    NODELET_INFO("Segmentation: model %s at %dx%d, %d output channel(s) at %dx%d, footpath_class %d, backend %s/%s",
                 config.model.c_str(), config.input_width, config.input_height, segmenter_->outputChannels(),
                 segmenter_->outputSize().width, segmenter_->outputSize().height, config.rule.footpath_class,
                 config.backend.c_str(), config.target.c_str());

    it_ = std::make_unique<image_transport::ImageTransport>(nh);
    std::lock_guard<std::mutex> lock(connect_mutex_);
    auto connect = [this](const image_transport::SingleSubscriberPublisher&) { connectCb(); };
    mask_pub_ = it_->advertise("mask", 1, connect, connect);
    pending_pub_ = nh.advertise<std_msgs::Header>("mask_pending", 5);
    overlay_pub_ = it_->advertise("overlay", 1, connect, connect);
  }

  static void readTriple(ros::NodeHandle& pnh, const std::string& name, std::array<float, 3>& value) {
    pnh.setParam("defaults/" + name, std::vector<double>(value.begin(), value.end()));
    std::vector<double> v;
    if (!pnh.getParam(name, v)) return;
    if (v.size() != 3) throw std::runtime_error("param " + pnh.resolveName(name) + " needs 3 values (R, G, B)");
    for (int i = 0; i < 3; ++i) value[i] = float(v[i]);
  }

  // Subscribe to the camera only while someone uses our output.
  void connectCb() {
    std::lock_guard<std::mutex> lock(connect_mutex_);
    if (mask_pub_.getNumSubscribers() == 0 && overlay_pub_.getNumSubscribers() == 0) {
      image_sub_.shutdown();
    } else if (!image_sub_) {
      image_transport::TransportHints hints("raw", ros::TransportHints(), getPrivateNodeHandle());
      image_sub_ = it_->subscribe("image", queue_size_, &SegmentationNodelet::imageCb, this, hints);
    }
  }

  static bool orderOf(const std::string& encoding, PixelOrder& order) {
    namespace enc = sensor_msgs::image_encodings;
    if (encoding == enc::RGB8) order = PixelOrder::RGB;
    else if (encoding == enc::BGR8) order = PixelOrder::BGR;
    else if (encoding == enc::RGBA8) order = PixelOrder::RGBA;
    else if (encoding == enc::BGRA8) order = PixelOrder::BGRA;
    else return false;
    return true;
  }

  void imageCb(const sensor_msgs::ImageConstPtr& image) {
    PixelOrder order;
    if (!orderOf(image->encoding, order)) {
      NODELET_ERROR_THROTTLE(5.0,
                             "Segmentation: unsupported image encoding '%s' on %s; dropping frames. Publish rgb8, "
                             "bgr8, rgba8 or bgra8 (realsense2_camera's colour stream is rgb8)",
                             image->encoding.c_str(), image_sub_.getTopic().c_str());
      return;
    }
    const std::size_t channels = (order == PixelOrder::RGBA || order == PixelOrder::BGRA) ? 4 : 3;
    if (image->width == 0 || image->height == 0 || image->step < image->width * channels ||
        image->data.size() < std::size_t(image->step) * image->height) {
      NODELET_ERROR_THROTTLE(5.0,
                             "Segmentation: malformed %ux%u image on %s (step %u, %zu bytes of data); dropping "
                             "frames. The publisher is broken",
                             image->width, image->height, image_sub_.getTopic().c_str(), image->step,
                             image->data.size());
      return;
    }
    cv_bridge::CvImageConstPtr in;
    try {
      in = cv_bridge::toCvShare(image);  // a header over the message's buffer, no copy
    } catch (const cv_bridge::Exception& e) {
      NODELET_ERROR_THROTTLE(5.0, "Segmentation: malformed image on %s (%s); dropping frames",
                             image_sub_.getTopic().c_str(), e.what());
      return;
    }

    if (pending_pub_.getNumSubscribers() > 0) pending_pub_.publish(boost::make_shared<std_msgs::Header>(image->header));
    auto mask = boost::make_shared<sensor_msgs::Image>();
    mask->header = image->header;
    mask->height = image->height;
    mask->width = image->width;
    mask->encoding = sensor_msgs::image_encodings::MONO8;
    mask->step = image->width;
    mask->data.resize(std::size_t(mask->step) * mask->height);
    cv::Mat mask_view(int(mask->height), int(mask->width), CV_8UC1, mask->data.data());  // written in place
    try {
      segmenter_->segment(in->image, order, mask_view);
    } catch (const std::exception& e) {
      NODELET_ERROR_THROTTLE(5.0, "Segmentation: inference failed (%s); dropping frames", e.what());
      return;
    }
    mask_pub_.publish(mask);

    if (overlay_pub_.getNumSubscribers() > 0) overlay_pub_.publish(makeOverlay(*image, in->image, mask_view, order));
  }

  // The camera image with footpath pixels tinted green, in the camera's own encoding.
  sensor_msgs::ImagePtr makeOverlay(const sensor_msgs::Image& image, const cv::Mat& pixels, const cv::Mat& mask,
                                    PixelOrder order) const {
    auto overlay = boost::make_shared<sensor_msgs::Image>();
    overlay->header = image.header;
    overlay->height = image.height;
    overlay->width = image.width;
    overlay->encoding = image.encoding;
    overlay->step = image.width * pixels.channels();
    overlay->data.resize(std::size_t(overlay->step) * overlay->height);
    cv::Mat out(pixels.rows, pixels.cols, pixels.type(), overlay->data.data());
    pixels.copyTo(out);
    // Tint towards overlay_color (RGB); cyan by default, so footpath never looks like lawn.
    const bool rgb_order = (order == PixelOrder::RGB || order == PixelOrder::RGBA);
    const float a = float(overlay_alpha_);
    float tint[3];
    for (int c = 0; c < 3; ++c) tint[c] = a * overlay_rgb_[rgb_order ? c : 2 - c];
    for (int y = 0; y < out.rows; ++y) {
      std::uint8_t* px = out.ptr<std::uint8_t>(y);
      const std::uint8_t* m = mask.ptr<std::uint8_t>(y);
      for (int x = 0; x < out.cols; ++x, px += out.channels()) {
        if (!m[x]) continue;
        for (int c = 0; c < 3; ++c) px[c] = std::uint8_t(px[c] * (1.f - a) + tint[c]);
      }
    }
    return overlay;
  }

  std::unique_ptr<Segmenter> segmenter_;
  std::unique_ptr<image_transport::ImageTransport> it_;
  image_transport::Publisher mask_pub_, overlay_pub_;
  image_transport::Subscriber image_sub_;
  ros::Publisher pending_pub_;
  std::mutex connect_mutex_;
  int queue_size_ = 1;
  double overlay_alpha_ = 0.5;
  std::array<float, 3> overlay_rgb_{{0.f, 220.f, 255.f}};
  ConfigErrorReminder config_error_;
};

}  // namespace footpath_nav

PLUGINLIB_EXPORT_CLASS(footpath_nav::SegmentationNodelet, nodelet::Nodelet)
