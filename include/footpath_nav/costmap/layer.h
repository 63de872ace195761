// A layer of the local costmap, as costmap_2d's plugin layers: each update the layers write into
// the master grid in their order (obstacles, inflation, walkers, the footpath prior), each seeing
// what the ones before it wrote. The window is small (200 x 200 cells), so a layer updates all of
// it; costmap_2d's updateBounds, which only narrows that, has no counterpart.
#pragma once

#include <vector>

#include "footpath_nav/costmap/costmap_grid.h"
#include "footpath_nav/costmap/observation.h"

namespace footpath_nav {
namespace costmap {

// What one update knows, in the costmap's frame.
struct UpdateContext {
  double now = 0.0;  // s
  double robot_x = 0.0, robot_y = 0.0;  // the robot's base
  double robot_radius = 0.0;  // m: its footprint's circumscribed radius
  std::vector<Observation> observations;  // every source's readings kept now, each source's oldest first
};

class Layer {
 public:
  virtual ~Layer() = default;

  // Writes this layer's costs into `master`, which has the window's geometry (LayeredCostmap).
  virtual void updateCosts(const UpdateContext& context, CostmapGrid& master) = 0;
  // The window moved to the cell boundary nearest (origin_x, origin_y) (a rolling window).
  virtual void roll(double /*origin_x*/, double /*origin_y*/) {}
  // Forget everything seen (the ~clear service; time jumped back).
  virtual void reset() {}
  // move_base's conservative reset: forget what lies farther than `distance` from (x, y).
  virtual void resetBeyond(double /*x*/, double /*y*/, double /*distance*/) {}
};

// costmap_2d's updateWithMax: each of `layer`'s known cells raises `master`'s cell to it, and
// sets it where master knows nothing. Throws std::invalid_argument when the two differ in size.
void updateWithMax(const CostmapGrid& layer, CostmapGrid& master);

}  // namespace costmap
}  // namespace footpath_nav
