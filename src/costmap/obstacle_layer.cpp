#include "footpath_nav/costmap/obstacle_layer.h"

#include <algorithm>
#include <cmath>

#include "footpath_nav/costmap/cost_values.h"

namespace footpath_nav {
namespace costmap {
namespace {

template <class T>
void rollCells(std::vector<T>& cells, int size_x, int size_y, int dx, int dy, T fill) {
  std::vector<T> moved(cells.size(), fill);
  for (int y = std::max(0, -dy); y < std::min(size_y, size_y - dy); ++y)
    for (int x = std::max(0, -dx); x < std::min(size_x, size_x - dx); ++x)
      moved[std::size_t(y) * size_x + x] = cells[std::size_t(y + dy) * size_x + (x + dx)];
  cells.swap(moved);
}

bool inHeightBand(const Eigen::Vector3f& p, const ObservationSourceConfig& s) {
  return p.z() >= s.min_obstacle_height && p.z() <= s.max_obstacle_height;
}

}  // namespace

ObstacleLayer::ObstacleLayer(unsigned size_x, unsigned size_y, double resolution, double origin_x, double origin_y)
    : grid_(size_x, size_y, resolution, origin_x, origin_y, NO_INFORMATION),
      mark_time_(std::size_t(size_x) * size_y, 0.f), mark_decay_(std::size_t(size_x) * size_y, 0.f),
      footpath_seen_(std::size_t(size_x) * size_y, 0u), marked_by_(std::size_t(size_x) * size_y, 0u),
      seen_(std::size_t(size_x) * size_y, 0u) {}

void ObstacleLayer::update(const std::vector<Observation>& observations, double now) {
  if (time_base_ == 0.0) time_base_ = now;
  for (const auto& obs : observations) {
    if (!obs.source || !obs.source->clearing) continue;
    ++pass_;  // rays from one origin to one cell are traced once per observation
    const auto& s = *obs.source;
    for (const auto& p : obs.points)
      if (inHeightBand(p, s))
        raytrace(obs.origin, p, s.raytrace_min_range, s.raytrace_range, s.clear_endpoints, s.clears);
    for (const auto& p : obs.clear_only)
      raytrace(obs.origin, p, s.raytrace_min_range, s.raytrace_range, false, s.clears);
  }
  const float stamp = float(now - time_base_);
  for (const auto& obs : observations) {
    if (!obs.source || !obs.source->marking) continue;
    const auto& s = *obs.source;
    const float range2 = float(s.obstacle_range * s.obstacle_range);
    for (const auto& p : obs.points) {
      if (!inHeightBand(p, s) || (p - obs.origin).squaredNorm() >= range2) continue;
      unsigned mx, my;
      if (!grid_.worldToMap(p.x(), p.y(), mx, my)) continue;
      const std::size_t i = grid_.index(mx, my);
      grid_.cells()[i] = LETHAL_OBSTACLE;
      footpath_seen_[i] = 0;
      marked_by_[i] |= s.bit;
      mark_time_[i] = stamp;
      mark_decay_[i] = float(s.decay_time);
    }
  }
}

void ObstacleLayer::clearCell(std::size_t i, std::uint32_t clears) {
  auto& cell = grid_.cells()[i];
  if (cell == LETHAL_OBSTACLE) {
    marked_by_[i] &= ~clears;
    if (marked_by_[i] != 0) return;  // a mark this source may not clear remains
  }
  cell = FREE_SPACE;
}

void ObstacleLayer::raytrace(const Eigen::Vector3f& origin, const Eigen::Vector3f& end, double min_range, double range,
                             bool clear_end, std::uint32_t clears) {
  // In cells. The ray starts clearing `min_range` metres out (Nav2's raytrace_min_range), stops
  // after `range` metres (costmap_2d's raytrace_range) and at the grid's edge; the end cell is left
  // alone unless clear_end (it holds the obstacle that was seen).
  double x0 = (origin.x() - grid_.originX()) / grid_.resolution(),
         y0 = (origin.y() - grid_.originY()) / grid_.resolution();
  double x1 = (end.x() - grid_.originX()) / grid_.resolution(), y1 = (end.y() - grid_.originY()) / grid_.resolution();
  if (!grid_.inside(int(std::floor(x0)), int(std::floor(y0)))) return;  // sensor outside the window
  const double length = std::hypot(x1 - x0, y1 - y0), max_cells = range / grid_.resolution();
  const double min_cells = min_range / grid_.resolution();
  bool reaches_end = true;
  if (length > max_cells) {
    const double f = max_cells / length;
    x1 = x0 + (x1 - x0) * f, y1 = y0 + (y1 - y0) * f;
    reaches_end = false;
  }
  // Clip to the grid (the origin is inside, so only the far end moves).
  const double w = grid_.sizeX() - 1e-6, h = grid_.sizeY() - 1e-6;
  double t = 1.0;
  if (x1 < 0) t = std::min(t, x0 / (x0 - x1));
  if (x1 > w) t = std::min(t, (w - x0) / (x1 - x0));
  if (y1 < 0) t = std::min(t, y0 / (y0 - y1));
  if (y1 > h) t = std::min(t, (h - y0) / (y1 - y0));
  if (t < 1.0) {
    x1 = x0 + (x1 - x0) * t, y1 = y0 + (y1 - y0) * t;
    reaches_end = false;
  }
  int cx = int(std::floor(x0)), cy = int(std::floor(y0));
  const int ex = std::clamp(int(std::floor(x1)), 0, int(grid_.sizeX()) - 1);
  const int ey = std::clamp(int(std::floor(y1)), 0, int(grid_.sizeY()) - 1);
  const std::size_t end_index = grid_.index(unsigned(ex), unsigned(ey));
  if (seen_[end_index] == pass_) {
    // The cells before this end were cleared by an earlier ray of this observation; only the end
    // cell's own fate can still differ (an earlier ray may have stopped short of it).
    if (clear_end && reaches_end) clearCell(end_index, clears), footpath_seen_[end_index] = 1;
    return;
  }
  seen_[end_index] = pass_;

  // Bresenham from the origin cell to the end cell, exclusive.
  const int dx = std::abs(ex - cx), dy = std::abs(ey - cy), sx = ex > cx ? 1 : -1, sy = ey > cy ? 1 : -1;
  int err = dx - dy;
  while (cx != ex || cy != ey) {
    if (min_cells <= 0.0 || std::hypot(cx + 0.5 - x0, cy + 0.5 - y0) >= min_cells)
      clearCell(grid_.index(unsigned(cx), unsigned(cy)), clears);
    const int e2 = 2 * err;
    if (e2 > -dy) err -= dy, cx += sx;
    if (e2 < dx) err += dx, cy += sy;
  }
  if (clear_end && reaches_end) clearCell(end_index, clears), footpath_seen_[end_index] = 1;
}

void ObstacleLayer::decay(double now) {
  const float stamp = float(now - time_base_);
  auto& cells = grid_.cells();
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (cells[i] == LETHAL_OBSTACLE && mark_decay_[i] > 0.f && stamp - mark_time_[i] > mark_decay_[i])
      cells[i] = FREE_SPACE, marked_by_[i] = 0;
}

void ObstacleLayer::updateCosts(const UpdateContext& context, CostmapGrid& master) {
  update(context.observations, context.now);
  decay(context.now);
  updateWithMax(grid_, master);
}

void ObstacleLayer::roll(double origin_x, double origin_y) {
  const int dx = int(std::lround((origin_x - grid_.originX()) / grid_.resolution()));
  const int dy = int(std::lround((origin_y - grid_.originY()) / grid_.resolution()));
  if (dx == 0 && dy == 0) return;
  grid_.updateOrigin(origin_x, origin_y);
  rollCells(mark_time_, int(grid_.sizeX()), int(grid_.sizeY()), dx, dy, 0.f);
  rollCells(mark_decay_, int(grid_.sizeX()), int(grid_.sizeY()), dx, dy, 0.f);
  rollCells(marked_by_, int(grid_.sizeX()), int(grid_.sizeY()), dx, dy, 0u);
  rollCells(footpath_seen_, int(grid_.sizeX()), int(grid_.sizeY()), dx, dy, std::uint8_t(0));
}

void ObstacleLayer::reset() {
  grid_.reset();
  std::fill(marked_by_.begin(), marked_by_.end(), 0u);
  std::fill(footpath_seen_.begin(), footpath_seen_.end(), std::uint8_t(0));
}

CostmapGrid ObstacleLayer::marksOf(std::uint32_t bits) const {
  CostmapGrid out(grid_.sizeX(), grid_.sizeY(), grid_.resolution(), grid_.originX(), grid_.originY(), FREE_SPACE);
  for (std::size_t i = 0; i < out.cells().size(); ++i)
    if (grid_.cells()[i] == LETHAL_OBSTACLE && (marked_by_[i] & bits)) out.cells()[i] = LETHAL_OBSTACLE;
  return out;
}

void ObstacleLayer::clearDisc(double x, double y, double radius, std::uint32_t clears) {
  grid_.forEachCellInDisc(x, y, radius, false, [&](std::size_t i) { clearCell(i, clears); });
}

void ObstacleLayer::resetBeyond(double x, double y, double distance) {
  for (unsigned my = 0; my < grid_.sizeY(); ++my)
    for (unsigned mx = 0; mx < grid_.sizeX(); ++mx) {
      double wx, wy;
      grid_.mapToWorld(mx, my, wx, wy);
      if (std::hypot(wx - x, wy - y) > distance)
        grid_.setCost(mx, my, NO_INFORMATION), marked_by_[grid_.index(mx, my)] = 0,
                                                                          footpath_seen_[grid_.index(mx, my)] = 0;
    }
}

}  // namespace costmap
}  // namespace footpath_nav
