// The robot's footprint: a polygon in base_link (costmap_2d's `footprint` / `robot_radius` and
// `footprint_padding`), and the grid cells it covers at a pose.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "footpath_nav/costmap/costmap_grid.h"

namespace footpath_nav {
namespace costmap {

struct Point2 {
  double x, y;
};
using Polygon = std::vector<Point2>;

// costmap_2d's string form, "[[x1, y1], [x2, y2], ...]" (at least 3 points). Throws
// std::invalid_argument naming what is wrong.
Polygon parseFootprint(const std::string& text);
// A regular polygon approximating a circle (costmap_2d uses 16 sides).
Polygon circleFootprint(double radius, int sides = 16);
// Every vertex pushed `padding` further from the centre along x and y, as costmap_2d pads.
Polygon padFootprint(const Polygon& footprint, double padding);
// Distance from the centre to the nearest edge / the farthest vertex.
double inscribedRadius(const Polygon& footprint);
double circumscribedRadius(const Polygon& footprint);
// The footprint at a pose (x, y, yaw) in the grid's frame.
Polygon placeFootprint(const Polygon& footprint, double x, double y, double yaw);
// Grid cells whose centres lie inside the polygon, plus the cells its edges cross.
std::vector<std::pair<unsigned, unsigned>> footprintCells(const CostmapGrid& grid, const Polygon& placed);

}  // namespace costmap
}  // namespace footpath_nav
