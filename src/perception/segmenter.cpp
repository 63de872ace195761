#include "footpath_nav/perception/segmenter.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "footpath_nav/perception/onnx_input_shape.h"

namespace footpath_nav {
namespace {

const std::map<std::string, int>& backendNames() {
  static const std::map<std::string, int> names = {
      {"default", cv::dnn::DNN_BACKEND_DEFAULT}, {"opencv", cv::dnn::DNN_BACKEND_OPENCV},
      {"cuda", cv::dnn::DNN_BACKEND_CUDA},       {"openvino", cv::dnn::DNN_BACKEND_INFERENCE_ENGINE},
      {"vkcom", cv::dnn::DNN_BACKEND_VKCOM},     {"halide", cv::dnn::DNN_BACKEND_HALIDE}};
  return names;
}

const std::map<std::string, int>& targetNames() {
  static const std::map<std::string, int> names = {{"cpu", cv::dnn::DNN_TARGET_CPU},
                                                   {"opencl", cv::dnn::DNN_TARGET_OPENCL},
                                                   {"opencl_fp16", cv::dnn::DNN_TARGET_OPENCL_FP16},
                                                   {"cuda", cv::dnn::DNN_TARGET_CUDA},
                                                   {"cuda_fp16", cv::dnn::DNN_TARGET_CUDA_FP16},
                                                   {"myriad", cv::dnn::DNN_TARGET_MYRIAD},
                                                   {"vulkan", cv::dnn::DNN_TARGET_VULKAN}};
  return names;
}

int lookup(const std::map<std::string, int>& names, const std::string& name, const char* what) {
  auto it = names.find(name);
  if (it != names.end()) return it->second;
  std::ostringstream msg;
  msg << "unknown OpenCV DNN " << what << " '" << name << "'; use one of:";
  for (const auto& kv : names) msg << ' ' << kv.first;
  throw std::invalid_argument(msg.str());
}

std::string shapeOf(const cv::Mat& m) {
  std::ostringstream s;
  for (int i = 0; i < m.dims; ++i) s << (i ? "x" : "") << m.size[i];
  return s.str();
}

}  // namespace

int Segmenter::backendFromName(const std::string& name) { return lookup(backendNames(), name, "backend"); }
int Segmenter::targetFromName(const std::string& name) { return lookup(targetNames(), name, "target"); }

Segmenter::Segmenter(const SegmenterConfig& config) : config_(config) {
  const int backend = backendFromName(config.backend);
  const int target = targetFromName(config.target);
  if (config.input_width <= 0 || config.input_height <= 0)
    throw std::runtime_error("input_width and input_height must be positive (use the size the model was exported at)");
  if (config.input_width % 32 != 0 || config.input_height % 32 != 0)
    throw std::runtime_error("input_width x input_height = " + std::to_string(config.input_width) + "x" +
                             std::to_string(config.input_height) +
                             " is not divisible by 32, which a U-Net needs; use the size the model was exported at");
  if (!std::ifstream(config.model).good())
    throw std::runtime_error("model file '" + config.model +
                             "' cannot be read: set the `model` param (launch arg model:=/path/to/model.onnx)");
  try {
    net_ = cv::dnn::readNetFromONNX(config.model);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot load ONNX model '" + config.model + "' (" + e.what() +
                             "): the file is corrupt or not an ONNX export OpenCV 4.6 reads; re-export it with "
                             "opset 11-13, float32 weights and no Identity nodes");
  }
  if (net_.empty()) throw std::runtime_error("ONNX model '" + config.model + "' holds no network; re-export it");
  // OpenCV runs a fully convolutional model at any size; the export's own size is the one it was
  // trained and parity-checked at.
  const std::vector<std::int64_t> shape = onnxInputShape(config.model);
  if (shape.size() == 4 && shape[2] > 0 && shape[3] > 0 &&
      (shape[2] != config.input_height || shape[3] != config.input_width))
    throw std::runtime_error("model '" + config.model + "' was exported for a " + std::to_string(shape[3]) + "x" +
                             std::to_string(shape[2]) + " input, not " + std::to_string(config.input_width) + "x" +
                             std::to_string(config.input_height) + ": set input_width:=" + std::to_string(shape[3]) +
                             " input_height:=" + std::to_string(shape[2]));

  if (backend != cv::dnn::DNN_BACKEND_DEFAULT) {
    const auto available = cv::dnn::getAvailableTargets(cv::dnn::Backend(backend));
    if (std::find(available.begin(), available.end(), cv::dnn::Target(target)) == available.end())
      throw std::runtime_error("OpenCV DNN backend '" + config.backend + "' with target '" + config.target +
                               "' is not available in this OpenCV build; use backend:=default target:=cpu, or an "
                               "OpenCV built with that backend (e.g. -DWITH_CUDA=ON -DOPENCV_DNN_CUDA=ON)");
  }
  net_.setPreferableBackend(backend);
  net_.setPreferableTarget(target);
  if (config.threads > 0) cv::setNumThreads(config.threads);

  // A dry run catches an output that does not fit the params now, not on the first frame.
  cv::Mat scores;
  try {
    cv::Mat blank(config.input_height, config.input_width, CV_8UC3, cv::Scalar::all(127));
    preprocess(blank, PixelOrder::RGB, blob_);
    scores = infer(blob_);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("model '" + config.model + "' does not run at " + std::to_string(config.input_width) +
                             "x" + std::to_string(config.input_height) + " (" + e.what() +
                             "): set input_width/input_height to the size the model was exported at");
  }
  if (scores.dims != 4 || scores.size[0] != 1)
    throw std::runtime_error("model '" + config.model + "' outputs a " + shapeOf(scores) +
                             " tensor; a segmentation model must output 1xCxHxW scores");
  output_channels_ = scores.size[1];
  output_size_ = cv::Size(scores.size[3], scores.size[2]);
  const int cls = config.rule.footpath_class;
  if (cls < 0 || cls >= output_channels_ || (output_channels_ == 1 && cls != 0))
    throw std::runtime_error("footpath_class " + std::to_string(cls) + " does not fit model '" + config.model +
                             "', which outputs " + std::to_string(output_channels_) + " channel(s) (" +
                             shapeOf(scores) +
                             "); set footpath_class to the footpath channel (0 for a 1-channel "
                             "sigmoid model)");
  if (!(config.rule.threshold > 0.f && config.rule.threshold < 1.f))
    throw std::runtime_error("threshold must be in (0, 1), got " + std::to_string(config.rule.threshold));
}

void Segmenter::preprocess(const cv::Mat& image, PixelOrder order, cv::Mat& blob) const {
  makeInputBlob(image, order, cv::Size(config_.input_width, config_.input_height), config_.normalisation, blob);
}

cv::Mat Segmenter::infer(const cv::Mat& blob) {
  net_.setInput(blob);
  return net_.forward();
}

void Segmenter::postprocess(const cv::Mat& scores, cv::Size image_size, cv::Mat& mask) const {
  scoresToMask(scores, config_.rule, image_size, mask);
}

void Segmenter::segment(const cv::Mat& image, PixelOrder order, cv::Mat& mask) {
  preprocess(image, order, blob_);
  postprocess(infer(blob_), image.size(), mask);
}

}  // namespace footpath_nav
