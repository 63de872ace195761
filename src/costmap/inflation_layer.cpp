#include "footpath_nav/costmap/inflation_layer.h"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "footpath_nav/costmap/cost_values.h"

namespace footpath_nav {
namespace costmap {

InflationLayer::InflationLayer(const InflationConfig& c) { configure(c); }

void InflationLayer::configure(const InflationConfig& c) {
  if (!(c.inflation_radius >= 0.0)) throw std::invalid_argument("inflation_radius must be >= 0");
  if (!(c.cost_scaling_factor >= 0.0)) throw std::invalid_argument("cost_scaling_factor must be >= 0");
  if (!(c.inscribed_radius >= 0.0)) throw std::invalid_argument("the footprint's inscribed radius must be >= 0");
  config_ = c;
}

std::uint8_t InflationLayer::costAt(double d) const {
  if (d <= 0.0) return LETHAL_OBSTACLE;
  if (d <= config_.inscribed_radius) return INSCRIBED_INFLATED_OBSTACLE;
  if (d > config_.inflation_radius) return FREE_SPACE;
  const double factor = std::exp(-config_.cost_scaling_factor * (d - config_.inscribed_radius));
  return std::uint8_t((INSCRIBED_INFLATED_OBSTACLE - 1) * factor);
}

void InflationLayer::apply(const CostmapGrid& obstacles, CostmapGrid& master) const {
  master = obstacles;
  inflate(master);
}

void InflationLayer::updateCosts(const UpdateContext&, CostmapGrid& master) { inflate(master); }

void InflationLayer::inflate(CostmapGrid& master) const {
  const int w = int(master.sizeX()), h = int(master.sizeY());
  // Exact Euclidean distance (in cells) from every cell to the nearest lethal one.
  cv::Mat free(h, w, CV_8UC1);
  const auto& in = master.cells();  // all read here, before the costs below are written
  bool any = false;
  for (int i = 0; i < w * h; ++i) {
    free.data[i] = in[i] == LETHAL_OBSTACLE ? 0 : 255;
    any |= in[i] == LETHAL_OBSTACLE;
  }
  if (!any) return;
  cv::Mat dist;
  cv::distanceTransform(free, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);

  // Cost by distance, looked up per cell: distances on a grid take few distinct values.
  auto& out = master.cells();
  const double res = master.resolution();
  const float* d = dist.ptr<float>();
  for (int i = 0; i < w * h; ++i) {
    if (out[i] == LETHAL_OBSTACLE || d[i] * res > config_.inflation_radius) continue;
    const std::uint8_t cost = costAt(d[i] * res);
    if (out[i] == NO_INFORMATION) {
      if (config_.inflate_unknown ? cost > FREE_SPACE : cost >= INSCRIBED_INFLATED_OBSTACLE) out[i] = cost;
    } else if (cost > out[i]) {
      out[i] = cost;
    }
  }
}

}  // namespace costmap
}  // namespace footpath_nav
