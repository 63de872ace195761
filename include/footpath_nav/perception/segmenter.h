// The footpath segmentation network: an ONNX model run by OpenCV DNN, with its pre- and
// post-processing. ROS-free; the Segmentation nodelet only feeds it images.
#pragma once

#include <string>

#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>

#include "footpath_nav/perception/segmentation_io.h"

namespace footpath_nav {

struct SegmenterConfig {
  std::string model;  // path of the .onnx file
  int input_width = 320;
  int input_height = 256;
  Normalisation normalisation;
  MaskRule rule;
  std::string backend = "default";  // default | opencv | cuda | openvino | vkcom | halide
  std::string target = "cpu";  // cpu | opencl | opencl_fp16 | cuda | cuda_fp16 | myriad | vulkan
  int threads = 0;  // OpenCV threads (process-wide); 0 keeps OpenCV's default
};

class Segmenter {
 public:
  // Loads the model and runs it once on a blank input to check that its output fits the config.
  // Throws std::runtime_error with the problem and the fix (missing or corrupt file, unknown or
  // unavailable backend/target, output shape that does not fit footpath_class).
  explicit Segmenter(const SegmenterConfig& config);

  // image: CV_8UC3/CV_8UC4 in `order`. mask becomes CV_8UC1 of the image's size; when it already
  // is (e.g. a header over a message's buffer) it is written in place.
  void segment(const cv::Mat& image, PixelOrder order, cv::Mat& mask);

  // The stages of segment(), for benchmarks.
  void preprocess(const cv::Mat& image, PixelOrder order, cv::Mat& blob) const;
  cv::Mat infer(const cv::Mat& blob);  // returns 1xCxhxw scores
  void postprocess(const cv::Mat& scores, cv::Size image_size, cv::Mat& mask) const;

  const SegmenterConfig& config() const { return config_; }
  int outputChannels() const { return output_channels_; }
  cv::Size outputSize() const { return output_size_; }

  // Name -> OpenCV enum; throw std::invalid_argument listing the accepted names.
  static int backendFromName(const std::string& name);
  static int targetFromName(const std::string& name);

 private:
  SegmenterConfig config_;
  cv::dnn::Net net_;
  cv::Mat blob_;
  int output_channels_ = 0;
  cv::Size output_size_;
};

}  // namespace footpath_nav
