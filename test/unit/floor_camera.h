// The camera of the ground tests: the Jackal's D435 0.4 m above a flat floor, pitched 15 deg
// down, at a 160 x 90 grid (~69 deg HFOV).
#pragma once

#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace footpath_nav {
namespace testing {

constexpr int kW = 160, kH = 90;
constexpr double kFx = 116.5, kFy = 116.5, kCx = 79.5, kCy = 44.5;
constexpr float kCamHeight = 0.4f, kPitch = 15.0f * float(M_PI) / 180.0f;
const float kNan = std::numeric_limits<float>::quiet_NaN();

// Optical axes in base_link (x forward, z up): z ahead and down, x right, y down.
inline Eigen::Matrix3f baseFromOptical() {
  const float c = std::cos(kPitch), s = std::sin(kPitch);
  Eigen::Matrix3f r;
  r.col(0) = Eigen::Vector3f(0, -1, 0);
  r.col(1) = Eigen::Vector3f(-s, 0, -c);
  r.col(2) = Eigen::Vector3f(c, 0, -s);
  return r;
}

// The floor's up in the optical frame (n of the plane n . p = -kCamHeight).
inline Eigen::Vector3f floorNormal() { return baseFromOptical().transpose() * Eigen::Vector3f::UnitZ(); }

}  // namespace testing
}  // namespace footpath_nav
