// What the costmap's layers read from a sensor: its source's settings (costmap_2d's observation
// source parameters, with footpath_nav's extensions) and one reading in the costmap's frame.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace footpath_nav {
namespace costmap {

struct ObservationSourceConfig {
  std::string name;
  bool marking = true;
  bool clearing = false;
  double obstacle_range = 2.5;  // m from the sensor; farther points do not mark
  double raytrace_range = 3.0;  // m; clearing rays stop here
  // m (Nav2's): clearing rays start this far from the sensor. A camera sees no ground nearer than
  // where its view's lower edge meets the floor, so its rays say nothing of the cells before that.
  double raytrace_min_range = 0.0;
  double min_obstacle_height = 0.0;  // m in the global frame; points outside neither mark nor clear
  double max_obstacle_height = 2.0;
  bool clear_endpoints = false;  // extension: the cell a point lands on is cleared, not only the ray
  double decay_time = 0.0;  // extension: s after which this source's marks expire; 0 = never
  // Extension: `bit` is this source's own bit (1 << its index; 0 = marks not tracked), and
  // `clears` the bits of the sources whose marks this source's rays may clear (default: all, as
  // costmap_2d). A cell stays lethal while a mark its clearing ray may not clear remains.
  std::uint32_t bit = 0;
  std::uint32_t clears = ~std::uint32_t(0);
};

// One sensor reading in the global frame.
struct Observation {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();  // the sensor
  std::vector<Eigen::Vector3f> points;  // mark (and clear up to) these
  std::vector<Eigen::Vector3f> clear_only;  // e.g. no-return rays with inf_is_valid: clear, never mark
  const ObservationSourceConfig* source = nullptr;
  double stamp = 0.0;  // s: when the sensor saw it
};

}  // namespace costmap
}  // namespace footpath_nav
