// A 2D grid of costs in a world frame (odom): cell (0, 0) has its lower-left corner at the origin.
// Rolls with the robot: moving the origin by whole cells keeps the cells that stay in the window.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace footpath_nav {
namespace costmap {

class CostmapGrid {
 public:
  CostmapGrid() = default;
  CostmapGrid(unsigned size_x, unsigned size_y, double resolution, double origin_x, double origin_y, std::uint8_t fill);

  unsigned sizeX() const { return size_x_; }
  unsigned sizeY() const { return size_y_; }
  double resolution() const { return resolution_; }
  double originX() const { return origin_x_; }
  double originY() const { return origin_y_; }
  std::uint8_t fillValue() const { return fill_; }

  // False when (wx, wy) is outside the grid.
  bool worldToMap(double wx, double wy, unsigned& mx, unsigned& my) const;
  // Cell coordinates, possibly outside the grid (for clipping rays).
  void worldToMapNoBounds(double wx, double wy, int& mx, int& my) const;
  // The centre of a cell.
  void mapToWorld(unsigned mx, unsigned my, double& wx, double& wy) const;
  bool inside(int mx, int my) const { return mx >= 0 && my >= 0 && unsigned(mx) < size_x_ && unsigned(my) < size_y_; }

  std::uint8_t cost(unsigned mx, unsigned my) const { return cells_[index(mx, my)]; }
  void setCost(unsigned mx, unsigned my, std::uint8_t c) { cells_[index(mx, my)] = c; }
  std::size_t index(unsigned mx, unsigned my) const { return std::size_t(my) * size_x_ + mx; }
  const std::vector<std::uint8_t>& cells() const { return cells_; }
  std::vector<std::uint8_t>& cells() { return cells_; }

  void reset() { cells_.assign(cells_.size(), fill_); }

  // Calls f(index) for every cell whose centre lies within `radius` of (x, y) (radius plus half a
  // cell with `half_cell_slack`, so a disc never misses the cell its edge just enters).
  template <class F>
  void forEachCellInDisc(double x, double y, double radius, bool half_cell_slack, F f) const {
    int x0, y0, x1, y1;
    worldToMapNoBounds(x - radius, y - radius, x0, y0);
    worldToMapNoBounds(x + radius, y + radius, x1, y1);
    const double r2 = radius * radius + (half_cell_slack ? 0.25 * resolution_ * resolution_ : 0.0);
    for (int my = std::max(y0, 0); my <= std::min(y1, int(size_y_) - 1); ++my)
      for (int mx = std::max(x0, 0); mx <= std::min(x1, int(size_x_) - 1); ++mx) {
        double wx, wy;
        mapToWorld(unsigned(mx), unsigned(my), wx, wy);
        if ((wx - x) * (wx - x) + (wy - y) * (wy - y) <= r2) f(index(unsigned(mx), unsigned(my)));
      }
  }
  // Moves the origin to the cell boundary nearest (new_x, new_y): cells still inside keep their
  // value, cells that come into view get the fill value.
  void updateOrigin(double new_x, double new_y);

 private:
  unsigned size_x_ = 0, size_y_ = 0;
  double resolution_ = 0.05, origin_x_ = 0.0, origin_y_ = 0.0;
  std::uint8_t fill_ = 0;
  std::vector<std::uint8_t> cells_;
};

}  // namespace costmap
}  // namespace footpath_nav
