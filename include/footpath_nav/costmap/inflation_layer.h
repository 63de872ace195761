// costmap_2d's inflation layer: costs fall off with the distance to the nearest lethal cell,
// 254 on it, 253 within the footprint's inscribed radius, 252 * exp(-k (d - r_inscribed)) out to
// inflation_radius, 0 beyond.
#pragma once

#include <cstdint>
#include <vector>

#include "footpath_nav/costmap/costmap_grid.h"
#include "footpath_nav/costmap/layer.h"

namespace footpath_nav {
namespace costmap {

struct InflationConfig {
  double inflation_radius = 0.5;  // m
  double cost_scaling_factor = 5.0;
  double inscribed_radius = 0.2;  // m, from the footprint
  // Unknown cells take inflated costs too (costmap_2d's false lets them take only inscribed and
  // lethal): with no map most of the window is unknown, and planners need the gradient there.
  bool inflate_unknown = true;
};

class InflationLayer : public Layer {
 public:
  explicit InflationLayer(const InflationConfig& config);  // throws std::invalid_argument

  // New settings for the next update; throws std::invalid_argument (keeping the current ones).
  void configure(const InflationConfig& config);
  const InflationConfig& config() const { return config_; }

  // The cost at `distance` metres from the nearest lethal cell.
  std::uint8_t costAt(double distance) const;
  // master = the obstacles with inflation around every lethal cell (same geometry as obstacles).
  void apply(const CostmapGrid& obstacles, CostmapGrid& master) const;
  // The same in place: inflation around every lethal cell of `master`.
  void inflate(CostmapGrid& master) const;
  // Layer: inflate() what the layers before this one wrote.
  void updateCosts(const UpdateContext& context, CostmapGrid& master) override;

 private:
  InflationConfig config_;
};

}  // namespace costmap
}  // namespace footpath_nav
