// costmap_2d's LayeredCostmap: the master grid of the window and the layers that write it, in
// order. One update() is the whole costmap cycle, so the nodelet only gathers readings and
// publishes.
#pragma once

#include <memory>
#include <vector>

#include "footpath_nav/costmap/costmap_grid.h"
#include "footpath_nav/costmap/layer.h"

namespace footpath_nav {
namespace costmap {

class LayeredCostmap {
 public:
  LayeredCostmap(unsigned size_x, unsigned size_y, double resolution, double origin_x, double origin_y);

  // Layers update in the order they were added. Each must keep the window's geometry.
  void addLayer(std::shared_ptr<Layer> layer);
  const std::vector<std::shared_ptr<Layer>>& layers() const { return layers_; }

  // The master starts unknown (costmap_2d with track_unknown_space), then every layer writes it.
  void update(const UpdateContext& context);
  // Moves the window and every layer to the cell boundary nearest (origin_x, origin_y).
  void roll(double origin_x, double origin_y);
  void reset();
  void resetBeyond(double x, double y, double distance);

  const CostmapGrid& master() const { return master_; }

 private:
  CostmapGrid master_;
  std::vector<std::shared_ptr<Layer>> layers_;
};

}  // namespace costmap
}  // namespace footpath_nav
