#include "footpath_nav/perception/mask_cloud_splitter.h"

#include <stdexcept>
#include <string>

namespace footpath_nav {
namespace {

// The factor k with big = k * small, or 0 when there is none.
int integerRatio(int big, int small) { return (small > 0 && big % small == 0) ? big / small : 0; }

// Mask size / cloud size as a reduced fraction, along one axis: (k, 1) or (1, k), else (0, 0).
std::pair<int, int> axisRatio(int mask, int cloud) {
  if (mask >= cloud) return {integerRatio(mask, cloud), 1};
  return {1, integerRatio(cloud, mask)};
}

std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

}  // namespace

void MaskCloudSplitter::checkSizes(int mask_width, int mask_height, const PointCloudView& cloud) {
  if (!cloud.organized())
    throw std::invalid_argument("the cloud is unorganized (height 1, " + std::to_string(cloud.width) +
                                " points); MaskToCloud needs the organized cloud registered to the colour image, "
                                "e.g. realsense2_camera's depth_registered/points with align_depth:=true "
                                "ordered_pc:=true");
  const auto rx = axisRatio(mask_width, int(cloud.width));
  const auto ry = axisRatio(mask_height, int(cloud.height));
  if (rx.first == 0 || rx.second == 0 || rx != ry)
    throw std::invalid_argument("mask " + sizeText(mask_width, mask_height) + " and cloud " +
                                sizeText(int(cloud.width), int(cloud.height)) +
                                " are not the same image at an integer scale; subscribe the mask of the colour "
                                "image that the cloud is registered to");
}

MaskCloudSplitter::Counts MaskCloudSplitter::split(const cv::Mat& mask, const PointCloudView& cloud,
                                                   std::vector<std::uint8_t>* obstacle,
                                                   std::vector<std::uint8_t>* footpath, const GroundRayFill* fill,
                                                   const GroundSeamBridge* bridge) {
  if (mask.type() != CV_8UC1) throw std::invalid_argument("the mask must be mono8");
  checkSizes(mask.cols, mask.rows, cloud);

  if (lut_mask_w_ != mask.cols || lut_mask_h_ != mask.rows || lut_cloud_w_ != int(cloud.width) ||
      lut_cloud_h_ != int(cloud.height)) {
    column_lut_.resize(cloud.width);
    row_lut_.resize(cloud.height);
    for (int u = 0; u < int(cloud.width); ++u) column_lut_[u] = maskIndexFor(u, cloud.width, mask.cols);
    for (int v = 0; v < int(cloud.height); ++v) row_lut_[v] = maskIndexFor(v, cloud.height, mask.rows);
    lut_mask_w_ = mask.cols, lut_mask_h_ = mask.rows;
    lut_cloud_w_ = int(cloud.width), lut_cloud_h_ = int(cloud.height);
  }

  // Size each output for its worst case and trim at the end: one allocation, no per-point growth
  // checks. A same-size mask bounds each side by its pixel count (cheap to count), which halves
  // what resize() zero-fills.
  Counts counts;
  if (bridge) counts.bridged = bridge->mark(mask, column_lut_, row_lut_, cloud, bridged_);
  const std::uint8_t* bridged = counts.bridged ? bridged_.data() : nullptr;

  std::size_t footpath_bound = cloud.size(), obstacle_bound = cloud.size();
  if (mask.cols == int(cloud.width) && mask.rows == int(cloud.height) && !bridged) {
    footpath_bound = std::size_t(cv::countNonZero(mask));
    obstacle_bound = cloud.size() - footpath_bound;
  }
  if (obstacle) obstacle->resize(obstacle_bound * kPointStep);
  if (footpath) footpath->resize(footpath_bound * kPointStep);
  std::uint8_t* out[2] = {obstacle ? obstacle->data() : nullptr, footpath ? footpath->data() : nullptr};
  std::size_t written[2] = {0, 0};

  for (std::uint32_t v = 0; v < cloud.height; ++v) {
    const std::uint8_t* mask_row = mask.ptr<std::uint8_t>(row_lut_[v]);
    const std::uint8_t* bridged_row = bridged ? bridged + std::size_t(v) * cloud.width : nullptr;
    const std::uint8_t* p = cloud.point(v, 0);
    for (std::uint32_t u = 0; u < cloud.width; ++u, p += cloud.point_step) {
      float xyz[3];
      cloud.xyz(p, xyz[0], xyz[1], xyz[2]);
      const int is_footpath = mask_row[column_lut_[u]] != 0 || (bridged_row && bridged_row[u]);
      if (!isValidPoint(xyz[0], xyz[1], xyz[2])) {
        ++counts.invalid;
        if (is_footpath || !fill || !fill->groundPoint(int(u), int(v), xyz)) continue;
        ++counts.filled;
      }
      if (out[is_footpath]) {
        std::memcpy(out[is_footpath] + written[is_footpath], xyz, kPointStep);
        written[is_footpath] += kPointStep;
      }
      ++(is_footpath ? counts.footpath : counts.obstacle);
    }
  }
  if (obstacle) obstacle->resize(written[0]);
  if (footpath) footpath->resize(written[1]);
  return counts;
}

}  // namespace footpath_nav
