// costmap_2d's obstacle layer: sensor points mark cells lethal, rays from the sensor through them
// clear the cells they cross. Two extensions, both off by default: a source can clear the cells
// its points land on too (the camera's footpath points are free space, not obstacles), and marks
// can decay after a time (a cell wrongly marked is not blocked forever). A third, for fusing
// sensors that see different things: a source's marks can be kept from other sources' clearing
// (the LiDAR, blind to where footpath ends and lawn begins, must not erase the camera's edges
// when its rays to a tree pass over them).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "footpath_nav/costmap/costmap_grid.h"
#include "footpath_nav/costmap/layer.h"
#include "footpath_nav/costmap/observation.h"

namespace footpath_nav {
namespace costmap {

class ObstacleLayer : public Layer {
 public:
  ObstacleLayer(unsigned size_x, unsigned size_y, double resolution, double origin_x, double origin_y);

  // As costmap_2d: all clearing first, then all marking, so a point seen by one sensor is not
  // erased by another's ray. `now` stamps the marks (for decay).
  void update(const std::vector<Observation>& observations, double now);
  // Marks older than their source's decay_time become free.
  void decay(double now);
  // Layer: update() and decay() with the context's readings, then the marks into `master`.
  void updateCosts(const UpdateContext& context, CostmapGrid& master) override;
  void roll(double origin_x, double origin_y) override;  // rolling window: follow the robot
  void reset() override;  // everything unknown again (the ~clear service)
  // Clears every cell farther than `distance` from (x, y), as move_base's conservative reset.
  void resetBeyond(double x, double y, double distance) override;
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
  void raytrace(const Eigen::Vector3f& origin, const Eigen::Vector3f& end, double min_range, double range,
                bool clear_end, std::uint32_t clears);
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
