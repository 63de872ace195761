// Flattens 3D points into the ranges of a planar LaserScan, with pointcloud_to_laserscan's
// parameters and meaning, minus its defects: points are transformed on the fly (no copy of the
// cloud), the default height band keeps points below z = 0, and no angle indexes past the end.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include "footpath_nav/perception/point_cloud_view.h"

namespace footpath_nav {

struct ScanConfig {
  double min_height = -std::numeric_limits<double>::max();  // in the scan frame, metres
  double max_height = std::numeric_limits<double>::max();
  double angle_min = -M_PI;
  double angle_max = M_PI;
  double angle_increment = M_PI / 180.0;
  double range_min = 0.0;  // planar range sqrt(x^2 + y^2), as pointcloud_to_laserscan
  double range_max = std::numeric_limits<double>::max();
  bool use_inf = true;  // no return = +inf (REP-117); else range_max + inf_epsilon
  double inf_epsilon = 1.0;
};

class ScanFlattener {
 public:
  // Throws std::invalid_argument naming the bad parameter.
  explicit ScanFlattener(const ScanConfig& config);

  const ScanConfig& config() const { return config_; }
  // Beam i points at angle_min + i * angle_increment. Each beam takes the points within half an
  // increment of it; the last beam is the one at or just below angle_max.
  std::size_t beamCount() const { return beams_; }
  double lastBeamAngle() const { return config_.angle_min + double(beams_ - 1) * config_.angle_increment; }
  // True when the beams go all round: the angle past the last beam wraps to beam 0.
  bool fullCircle() const { return full_circle_; }
  float noReturnValue() const { return no_return_; }

  // ranges is resized to beamCount() and filled. `to_scan_frame` maps cloud points into the scan
  // frame; pass Identity when the cloud is already there. Returns the number of points used.
  std::size_t flatten(const PointCloudView& cloud, const Eigen::Isometry3f& to_scan_frame,
                      std::vector<float>& ranges) const;

  // Index of the beam that takes a point at this angle, or -1 when outside [angle_min, angle_max].
  long beamIndex(double angle) const;

 private:
  ScanConfig config_;
  std::size_t beams_ = 0;
  bool full_circle_ = false;
  float no_return_ = 0.f;
};

}  // namespace footpath_nav
