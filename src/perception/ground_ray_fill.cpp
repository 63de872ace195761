#include "footpath_nav/perception/ground_ray_fill.h"

#include <stdexcept>
#include <string>

namespace footpath_nav {

GroundRayFill::GroundRayFill(double fx, double fy, double cx, double cy, const Eigen::Vector3f& ground_normal,
                             float ground_offset, float max_range)
    : cx_(cx), cy_(cy), n_(ground_normal.normalized()), d_(ground_offset), max_range2_(max_range * max_range) {
  if (!(fx > 0) || !(fy > 0))
    throw std::invalid_argument("camera_info has no focal length (K[0] = " + std::to_string(fx) +
                                ", K[4] = " + std::to_string(fy) + "); is the camera calibrated?");
  if (!(ground_normal.norm() > 0)) throw std::invalid_argument("the ground normal is zero");
  if (!(d_ < 0))
    throw std::invalid_argument("the camera is not above the ground plane (camera height " + std::to_string(-d_) +
                                " m); check ground_frame and ground_height");
  if (!(max_range > 0)) throw std::invalid_argument("fill range must be > 0");
  inv_fx_ = 1.0 / fx, inv_fy_ = 1.0 / fy;
}

GroundRayFill GroundRayFill::forGrid(double fx, double fy, double cx, double cy, int info_width, int info_height,
                                     int cloud_width, int cloud_height, const Eigen::Vector3f& ground_normal,
                                     float ground_offset, float max_range) {
  if (info_width <= 0 || info_height <= 0) throw std::invalid_argument("camera_info has no image size");
  const double sx = double(cloud_width) / info_width, sy = double(cloud_height) / info_height;
  // Pixel centres: a cloud pixel u covers info pixels [u / sx, (u + 1) / sx).
  return GroundRayFill(fx * sx, fy * sy, (cx + 0.5) * sx - 0.5, (cy + 0.5) * sy - 0.5, ground_normal, ground_offset,
                       max_range);
}

}  // namespace footpath_nav
