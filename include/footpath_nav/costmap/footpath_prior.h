// Beyond costmap_2d, for staying on the footpath with no map: free cells that the camera has not
// seen as footpath (the lawn a LiDAR ray crossed, the ground beside and behind the robot) cost
// `cost` instead of 0, so plans keep to footpath the camera has seen and cross other free space
// only where there is no seen way. Lethal, inscribed and unknown cells are left as they are.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "footpath_nav/costmap/costmap_grid.h"
#include "footpath_nav/costmap/layer.h"
#include "footpath_nav/costmap/obstacle_layer.h"

namespace footpath_nav {
namespace costmap {

// `footpath_seen` is ObstacleLayer::footpathSeen() of the same window; cost 0 leaves `master`
// unchanged (costmap_2d's behaviour). Throws std::invalid_argument on a size mismatch.
void priceUnseenFootpath(const std::vector<std::uint8_t>& footpath_seen, std::uint8_t cost, CostmapGrid& master);

// The prior as the costmap's last layer: priceUnseenFootpath with `obstacles`' footpathSeen().
class UnseenFootpathLayer : public Layer {
 public:
  // Throws std::invalid_argument for a cost outside 1..252 or no obstacle layer.
  UnseenFootpathLayer(std::shared_ptr<const ObstacleLayer> obstacles, std::uint8_t cost);
  void updateCosts(const UpdateContext& context, CostmapGrid& master) override;

 private:
  std::shared_ptr<const ObstacleLayer> obstacles_;
  std::uint8_t cost_;
};

}  // namespace costmap
}  // namespace footpath_nav
