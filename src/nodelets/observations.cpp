#include "footpath_nav/ros/observations.h"

#include <cmath>

#include "footpath_nav/ros/point_cloud2_view.h"

namespace footpath_nav {

void scanToObservation(const sensor_msgs::LaserScan& scan, const Eigen::Isometry3f& global_from_sensor,
                       bool inf_is_valid, double raytrace_range, costmap::Observation& out) {
  out.origin = global_from_sensor.translation();
  out.points.clear();
  out.clear_only.clear();
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const float r = scan.ranges[i];
    const float a = scan.angle_min + float(i) * scan.angle_increment;
    const Eigen::Vector3f dir(std::cos(a), std::sin(a), 0.f);
    if (std::isfinite(r) && r >= scan.range_min && r <= scan.range_max) {
      out.points.push_back(global_from_sensor * (dir * r));
    } else if (inf_is_valid && r > scan.range_max) {
      // REP-117: +inf (or past range_max) means nothing was hit along this beam; -inf (too
      // close to measure) and NaN (an error) say nothing about the space along it.
      out.clear_only.push_back(global_from_sensor * (dir * float(raytrace_range)));
    }
  }
}

void cloudToObservation(const sensor_msgs::PointCloud2& cloud, const Eigen::Isometry3f& global_from_sensor,
                        costmap::Observation& out) {
  const PointCloudView view = viewOf(cloud);
  out.origin = global_from_sensor.translation();
  out.points.clear();
  out.clear_only.clear();
  out.points.reserve(view.size());
  for (std::uint32_t v = 0; v < view.height; ++v) {
    const std::uint8_t* p = view.point(v, 0);
    for (std::uint32_t u = 0; u < view.width; ++u, p += view.point_step) {
      float x, y, z;
      view.xyz(p, x, y, z);
      if (isValidPoint(x, y, z)) out.points.push_back(global_from_sensor * Eigen::Vector3f(x, y, z));
    }
  }
}

}  // namespace footpath_nav
