#include "footpath_nav/perception/segmentation_io.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

namespace footpath_nav {

void makeInputBlob(const cv::Mat& image, PixelOrder order, cv::Size input_size, const Normalisation& norm,
                   cv::Mat& blob) {
  const int channels = (order == PixelOrder::RGBA || order == PixelOrder::BGRA) ? 4 : 3;
  if (image.empty() || image.depth() != CV_8U || image.channels() != channels)
    throw std::invalid_argument("makeInputBlob: expected an 8-bit image with " + std::to_string(channels) +
                                " channels, got " + std::to_string(image.channels()) + " channels of depth " +
                                std::to_string(image.depth()));
  if (input_size.width <= 0 || input_size.height <= 0)
    throw std::invalid_argument("makeInputBlob: input size must be positive");

  cv::Mat resized;
  if (image.size() == input_size) {
    resized = image;
  } else {
    // INTER_AREA averages when shrinking (no aliasing of grass texture); INTER_LINEAR otherwise.
    const bool shrinking = input_size.width < image.cols && input_size.height < image.rows;
    cv::resize(image, resized, input_size, 0, 0, shrinking ? cv::INTER_AREA : cv::INTER_LINEAR);
  }

  // Source channel of each RGB output plane.
  const bool bgr_like = (order == PixelOrder::BGR || order == PixelOrder::BGRA);
  const int src_of[3] = {bgr_like ? 2 : 0, 1, bgr_like ? 0 : 2};
  float scale[3], offset[3];
  for (int c = 0; c < 3; ++c) {
    scale[c] = 1.f / (255.f * norm.std[c]);
    offset[c] = -norm.mean[c] / norm.std[c];
  }

  const int sizes[4] = {1, 3, input_size.height, input_size.width};
  blob.create(4, sizes, CV_32F);
  const std::size_t plane = std::size_t(input_size.width) * input_size.height;
  float* planes[3] = {blob.ptr<float>(), blob.ptr<float>() + plane, blob.ptr<float>() + 2 * plane};
  for (int y = 0; y < input_size.height; ++y) {
    const std::uint8_t* px = resized.ptr<std::uint8_t>(y);
    const std::size_t row = std::size_t(y) * input_size.width;
    for (int c = 0; c < 3; ++c) {
      float* out = planes[c] + row;
      const std::uint8_t* in = px + src_of[c];
      for (int x = 0; x < input_size.width; ++x) out[x] = float(in[x * channels]) * scale[c] + offset[c];
    }
  }
}

void scoresToMask(const cv::Mat& scores, const MaskRule& rule, cv::Size mask_size, cv::Mat& mask) {
  if (scores.dims != 4 || scores.size[0] != 1 || scores.type() != CV_32F)
    throw std::invalid_argument("scoresToMask: expected 1xCxHxW float scores");
  const int channels = scores.size[1], h = scores.size[2], w = scores.size[3];
  if (rule.footpath_class < 0 || rule.footpath_class >= channels || (channels == 1 && rule.footpath_class != 0))
    throw std::invalid_argument("scoresToMask: footpath_class " + std::to_string(rule.footpath_class) +
                                " is not a channel of a " + std::to_string(channels) + "-channel output");
  if (!(rule.threshold > 0.f && rule.threshold < 1.f))
    throw std::invalid_argument("scoresToMask: threshold must be in (0, 1)");

  // margin >= 0  <=>  P(footpath) >= threshold, in log space so no exp overflows.
  cv::Mat margin(h, w, CV_32F);
  const std::size_t plane = std::size_t(h) * w;
  const float* base = scores.ptr<float>();
  const float* fp = base + std::size_t(rule.footpath_class) * plane;
  float* out = margin.ptr<float>();
  if (channels == 1) {
    const float logit_t = std::log(rule.threshold / (1.f - rule.threshold));
    for (std::size_t i = 0; i < plane; ++i) out[i] = fp[i] - logit_t;
  } else {
    const float log_t = std::log(rule.threshold);
    for (std::size_t i = 0; i < plane; ++i) {
      float top = base[i];
      for (int c = 1; c < channels; ++c) top = std::max(top, base[c * plane + i]);
      float sum = 0.f;
      for (int c = 0; c < channels; ++c) sum += std::exp(base[c * plane + i] - top);
      out[i] = fp[i] - top - std::log(sum) - log_t;
    }
  }

  if (margin.size() != mask_size) {
    cv::Mat resized;
    cv::resize(margin, resized, mask_size, 0, 0, cv::INTER_LINEAR);
    margin = resized;
  }
  cv::compare(margin, 0.0, mask, cv::CMP_GE);  // 255 where true
}

}  // namespace footpath_nav
