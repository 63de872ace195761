// What goes into and comes out of the segmentation network: image -> normalised NCHW blob, and
// per-pixel scores -> a mono8 mask at the image's size. Kept apart from the network so both can
// be tested, and timed, without a model.
#pragma once

#include <array>

#include <opencv2/core.hpp>

namespace footpath_nav {

enum class PixelOrder { RGB, BGR, RGBA, BGRA };

struct Normalisation {
  // Per RGB channel, applied to values scaled to [0, 1]: (v - mean) / std. ImageNet by default.
  std::array<float, 3> mean{{0.485f, 0.456f, 0.406f}};
  std::array<float, 3> std{{0.229f, 0.224f, 0.225f}};
};

// image: CV_8UC3 or CV_8UC4 in `order`. blob becomes a 1x3xHxW CV_32F RGB tensor of input_size.
void makeInputBlob(const cv::Mat& image, PixelOrder order, cv::Size input_size, const Normalisation& norm,
                   cv::Mat& blob);

struct MaskRule {
  int footpath_class = 1;  // channel of the footpath score; must be 0 for a 1-channel model
  float threshold = 0.5f;  // footpath when P(footpath) >= threshold (softmax, or sigmoid for 1 channel)
};

// scores: 1xCxhxw CV_32F logits. mask becomes CV_8UC1 of mask_size, 255 = footpath, 0 = background.
// The decision margin is resized bilinearly before thresholding, so edges stay smooth when the
// network runs at a lower resolution than the camera.
void scoresToMask(const cv::Mat& scores, const MaskRule& rule, cv::Size mask_size, cv::Mat& mask);

}  // namespace footpath_nav
