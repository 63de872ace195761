// costmap_2d's obstacle layer: sensor points mark cells lethal, rays from the sensor through them
// clear the cells they cross. Two extensions, both off by default: a source can clear the cells
// its points land on too (the camera's footpath points are free space, not obstacles), and marks
// can decay after a time (a cell wrongly marked is not blocked forever). A third, for fusing
// sensors that see different things: a source's marks can be kept from other sources' clearing
// (the LiDAR, blind to where footpath ends and lawn begins, must not erase the camera's edges
// when its rays to a tree pass over them).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "footpath_nav/costmap/costmap_grid.h"

namespace footpath_nav {
namespace costmap {

struct ObservationSourceConfig {
  std::string name;
  bool marking = true;
  bool clearing = false;
  double obstacle_range = 2.5;  // m from the sensor; farther points do not mark
  double raytrace_range = 3.0;  // m; clearing rays stop here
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
};

class ObstacleLayer {
 public:
  ObstacleLayer(unsigned size_x, unsigned size_y, double resolution, double origin_x, double origin_y);

  // As costmap_2d: all clearing first, then all marking, so a point seen by one sensor is not
  // erased by another's ray. `now` stamps the marks (for decay).
  void update(const std::vector<Observation>& observations, double now);
  // Marks older than their source's decay_time become free.
  void decay(double now);
  void roll(double origin_x, double origin_y);  // rolling window: follow the robot
  void clear();  // everything unknown again (the ~clear service)
  // Clears every cell farther than `distance` from (x, y), as move_base's conservative reset.
  void clearBeyond(double x, double y, double distance);
  // Frees the cells within `radius` of (x, y) of the marks whose source bits are in `clears`
  // (where a tracked walker was: nothing else may clear the trail it leaves in a LiDAR's marks
  // when no ray passes through it).
  void clearDisc(double x, double y, double radius, std::uint32_t clears);

  const CostmapGrid& grid() const { return grid_; }
  // The grid with only the marks of sources whose bits are in `bits` lethal; every other cell free.
  CostmapGrid marksOf(std::uint32_t bits) const;
  // Per cell, 1 where a clear_endpoints source (the camera's footpath points) has seen footpath
  // since the cell was last marked: lets the costmap price free cells nobody has seen as footpath.
  const std::vector<std::uint8_t>& footpathSeen() const { return footpath_seen_; }

 private:
  void raytrace(const Eigen::Vector3f& origin, const Eigen::Vector3f& end, double range, bool clear_end,
                std::uint32_t clears);
  void clearCell(std::size_t i, std::uint32_t clears);

  CostmapGrid grid_;  // FREE_SPACE, LETHAL_OBSTACLE or NO_INFORMATION
  std::vector<float> mark_time_;  // per cell, when it was last marked
  std::vector<float> mark_decay_;  // per cell, the decay_time of the source that marked it
  std::vector<std::uint8_t> footpath_seen_;
  std::vector<std::uint32_t> marked_by_;  // per cell, the bits of the sources whose marks it holds
  std::vector<unsigned> seen_;  // per cell, the pass that last raytraced to it (dedups rays)
  unsigned pass_ = 0;
  double time_base_ = 0.0;  // mark times are stored as float seconds since this
};

}  // namespace costmap
}  // namespace footpath_nav
