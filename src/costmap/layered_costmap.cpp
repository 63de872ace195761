#include "footpath_nav/costmap/layered_costmap.h"

#include <stdexcept>

#include "footpath_nav/costmap/cost_values.h"

namespace footpath_nav {
namespace costmap {

void updateWithMax(const CostmapGrid& layer, CostmapGrid& master) {
  if (layer.sizeX() != master.sizeX() || layer.sizeY() != master.sizeY())
    throw std::invalid_argument("updateWithMax: the layer and the master grid differ in size");
  const auto& in = layer.cells();
  auto& out = master.cells();
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (in[i] == NO_INFORMATION) continue;
    if (out[i] == NO_INFORMATION || in[i] > out[i]) out[i] = in[i];
  }
}

LayeredCostmap::LayeredCostmap(unsigned size_x, unsigned size_y, double resolution, double origin_x, double origin_y)
    : master_(size_x, size_y, resolution, origin_x, origin_y, NO_INFORMATION) {}

void LayeredCostmap::addLayer(std::shared_ptr<Layer> layer) {
  if (!layer) throw std::invalid_argument("LayeredCostmap::addLayer: null layer");
  layers_.push_back(std::move(layer));
}

void LayeredCostmap::update(const UpdateContext& context) {
  master_.reset();
  for (auto& layer : layers_) layer->updateCosts(context, master_);
}

void LayeredCostmap::roll(double origin_x, double origin_y) {
  master_.updateOrigin(origin_x, origin_y);
  for (auto& layer : layers_) layer->roll(origin_x, origin_y);
}

void LayeredCostmap::reset() {
  master_.reset();
  for (auto& layer : layers_) layer->reset();
}

void LayeredCostmap::resetBeyond(double x, double y, double distance) {
  for (auto& layer : layers_) layer->resetBeyond(x, y, distance);
}

}  // namespace costmap
}  // namespace footpath_nav
