#include "footpath_nav/costmap/costmap_grid.h"

#include <cmath>
#include <stdexcept>

namespace footpath_nav {
namespace costmap {

CostmapGrid::CostmapGrid(unsigned size_x, unsigned size_y, double resolution, double origin_x, double origin_y,
                         std::uint8_t fill)
    : size_x_(size_x), size_y_(size_y), resolution_(resolution), origin_x_(origin_x), origin_y_(origin_y), fill_(fill),
      cells_(std::size_t(size_x) * size_y, fill) {
  if (!(resolution > 0.0)) throw std::invalid_argument("costmap resolution must be > 0");
}

bool CostmapGrid::worldToMap(double wx, double wy, unsigned& mx, unsigned& my) const {
  int x, y;
  worldToMapNoBounds(wx, wy, x, y);
  if (!inside(x, y)) return false;
  mx = unsigned(x), my = unsigned(y);
  return true;
}

void CostmapGrid::worldToMapNoBounds(double wx, double wy, int& mx, int& my) const {
  mx = int(std::floor((wx - origin_x_) / resolution_));
  my = int(std::floor((wy - origin_y_) / resolution_));
}

void CostmapGrid::mapToWorld(unsigned mx, unsigned my, double& wx, double& wy) const {
  wx = origin_x_ + (mx + 0.5) * resolution_;
  wy = origin_y_ + (my + 0.5) * resolution_;
}

void CostmapGrid::updateOrigin(double new_x, double new_y) {
  // Whole cells only, so kept cells stay aligned with the world.
  const int dx = int(std::lround((new_x - origin_x_) / resolution_));
  const int dy = int(std::lround((new_y - origin_y_) / resolution_));
  if (dx == 0 && dy == 0) return;
  std::vector<std::uint8_t> moved(cells_.size(), fill_);
  for (int y = 0; y < int(size_y_); ++y) {
    const int src_y = y + dy;
    if (src_y < 0 || src_y >= int(size_y_)) continue;
    for (int x = 0; x < int(size_x_); ++x) {
      const int src_x = x + dx;
      if (src_x < 0 || src_x >= int(size_x_)) continue;
      moved[index(unsigned(x), unsigned(y))] = cells_[index(unsigned(src_x), unsigned(src_y))];
    }
  }
  cells_.swap(moved);
  origin_x_ += dx * resolution_;
  origin_y_ += dy * resolution_;
}

}  // namespace costmap
}  // namespace footpath_nav
