// Where a background pixel without depth is put: where its viewing ray meets the ground plane.
//
// A RealSense returns no depth on glass, on dark or shiny surfaces and along depth edges. Dropping
// such a background pixel loses the one obstacle the LiDAR cannot see either (a glass door), so
// MaskToCloud places it at the ground point its ray would reach if nothing stood in the way. That
// point is never nearer than the truth: anything that blocks the ray stands at or before it, and
// if nothing does, the ground there is the non-footpath the pixel shows (lawn, a pane's foot).
#pragma once

#include <Eigen/Core>

namespace footpath_nav {

class GroundRayFill {
 public:
  // fx, fy, cx, cy: pinhole intrinsics of the cloud's pixel grid (K of its camera_info, scaled if
  // the cloud is decimated). ground_normal (unit, up) and ground_offset: the plane n . p = d in
  // the cloud's frame; the camera (the origin) must be above it. max_range: rays reaching the
  // ground farther than this (m, from the camera) give no point.
  GroundRayFill(double fx, double fy, double cx, double cy, const Eigen::Vector3f& ground_normal, float ground_offset,
                float max_range);

  // Intrinsics given for an image of info_width x info_height, used on a cloud grid of another
  // size (same field of view): K scaled per axis, pixel centres kept.
  static GroundRayFill forGrid(double fx, double fy, double cx, double cy, int info_width, int info_height,
                               int cloud_width, int cloud_height, const Eigen::Vector3f& ground_normal,
                               float ground_offset, float max_range);

  // The ground point seen through pixel (u, v) into xyz, or false (ray level or upwards, or the
  // point beyond max_range).
  bool groundPoint(int u, int v, float xyz[3]) const {
    const float rx = float((u - cx_) * inv_fx_), ry = float((v - cy_) * inv_fy_);
    const float along = n_.x() * rx + n_.y() * ry + n_.z();  // n . ray, ray = (rx, ry, 1)
    if (along > -kMinDescent) return false;
    const float t = d_ / along;  // d < 0 and along < 0
    const float range2 = t * t * (rx * rx + ry * ry + 1.f);
    if (range2 > max_range2_) return false;
    xyz[0] = t * rx, xyz[1] = t * ry, xyz[2] = t;
    return true;
  }

 private:
  static constexpr float kMinDescent = 1e-4f;
  double inv_fx_, inv_fy_, cx_, cy_;
  Eigen::Vector3f n_;
  float d_, max_range2_;
};

}  // namespace footpath_nav
