// A narrow band of background lying flat on the ground with footpath just nearer and just farther
// in the same image column is footpath: the seam between two pavings, which the outdoor model
// took for background in outdoor_materials (gravel meeting asphalt), so that the robot stood
// before the band of lethal cells across the path until an operator moved it on.
//
// Only what cannot be an obstacle is bridged: every point of the band with depth lies within
// `tolerance` of the ground plane (a kerb, a step or anything standing up fails), at most a
// quarter of its pixels (one, in a band of up to seven rows) lack depth (the camera's dropouts;
// a glass pane's foot, mostly without depth, fails: ground_ray_fill.h), the band spans at most
// `max_depth` of ground from its nearest point to its farthest (a strip of lawn across the path
// is wider), and the patch of such pixels is at least `min_width` wide across the view or
// reaches both sides of the image (a seam crosses the path; the tip of a lawn inside a bend,
// seen between the path's two arms, is narrow). A bridged band's pixels without depth are
// bridged with it.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "footpath_nav/perception/point_cloud_view.h"

namespace footpath_nav {

class GroundSeamBridge {
 public:
  // ground_normal (unit, up) and ground_offset: the plane n . p = d in the cloud's frame, as
  // GroundRayFill's. Throws std::invalid_argument unless tolerance and max_depth are > 0 and
  // min_width >= 0.
  GroundSeamBridge(const Eigen::Vector3f& ground_normal, float ground_offset, float tolerance, float max_depth,
                   float min_width);

  // mask: CV_8UC1, nonzero = footpath; column_lut / row_lut: the mask pixel deciding each cloud
  // column / row (MaskCloudSplitter::maskIndexFor). Returns how many background pixels are a
  // seam's; when some are, bridged is the cloud's grid (row-major), 1 at those pixels, else 0
  // (left as it was when none are).
  std::size_t mark(const cv::Mat& mask, const std::vector<int>& column_lut, const std::vector<int>& row_lut,
                   const PointCloudView& cloud, std::vector<std::uint8_t>& bridged) const;

 private:
  Eigen::Vector3f n_;
  float d_, tolerance_, max_depth_, min_width_;
};

}  // namespace footpath_nav
