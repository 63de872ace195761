#include "footpath_nav/costmap/footpath_prior.h"

#include <stdexcept>

#include "footpath_nav/costmap/cost_values.h"

namespace footpath_nav {
namespace costmap {

void priceUnseenFootpath(const std::vector<std::uint8_t>& footpath_seen, std::uint8_t cost, CostmapGrid& master) {
  if (cost == 0) return;
  auto& cells = master.cells();
  if (footpath_seen.size() != cells.size())
    throw std::invalid_argument("priceUnseenFootpath: footpath_seen and the costmap differ in size");
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (!footpath_seen[i] && cells[i] < cost) cells[i] = cost;  // 253..255 are all >= any cost < 253
}

UnseenFootpathLayer::UnseenFootpathLayer(std::shared_ptr<const ObstacleLayer> obstacles, std::uint8_t cost)
    : obstacles_(std::move(obstacles)), cost_(cost) {
  if (!obstacles_) throw std::invalid_argument("UnseenFootpathLayer needs the obstacle layer");
  if (cost_ < 1 || cost_ >= INSCRIBED_INFLATED_OBSTACLE)
    throw std::invalid_argument("unseen_footpath_cost must be in 1..252");
}

void UnseenFootpathLayer::updateCosts(const UpdateContext&, CostmapGrid& master) {
  priceUnseenFootpath(obstacles_->footpathSeen(), cost_, master);
}

}  // namespace costmap
}  // namespace footpath_nav
