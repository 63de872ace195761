#include "footpath_nav/costmap/footprint.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace footpath_nav {
namespace costmap {

Polygon parseFootprint(const std::string& text) {
  // Accept "[[x, y], [x, y], ...]": strip brackets and read number pairs.
  std::string numbers;
  int depth = 0, max_depth = 0;
  for (char c : text) {
    if (c == '[') max_depth = std::max(max_depth, ++depth);
    else if (c == ']') --depth;
    if (depth < 0) break;
    numbers += (c == '[' || c == ']' || c == ',') ? ' ' : c;
  }
  if (depth != 0 || max_depth != 2)
    throw std::invalid_argument("footprint '" + text + "' is not of the form [[x1, y1], [x2, y2], ...]");
  std::istringstream in(numbers);
  std::vector<double> v;
  double d;
  while (in >> d) v.push_back(d);
  if (!in.eof()) throw std::invalid_argument("footprint '" + text + "' holds something that is not a number");
  if (v.size() % 2 != 0 || v.size() < 6)
    throw std::invalid_argument("footprint '" + text + "' needs at least 3 [x, y] points");
  Polygon p;
  for (std::size_t i = 0; i < v.size(); i += 2) p.push_back({v[i], v[i + 1]});
  return p;
}

Polygon circleFootprint(double radius, int sides) {
  if (!(radius > 0.0)) throw std::invalid_argument("robot_radius must be > 0");
  Polygon p;
  for (int i = 0; i < sides; ++i) {
    const double a = 2.0 * M_PI * i / sides;
    p.push_back({radius * std::cos(a), radius * std::sin(a)});
  }
  return p;
}

Polygon padFootprint(const Polygon& footprint, double padding) {
  Polygon p = footprint;
  for (auto& pt : p) {
    pt.x += pt.x > 0 ? padding : (pt.x < 0 ? -padding : 0.0);
    pt.y += pt.y > 0 ? padding : (pt.y < 0 ? -padding : 0.0);
  }
  return p;
}

namespace {
double distanceToSegment(double px, double py, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((px - a.x) * dx + (py - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(px - (a.x + t * dx), py - (a.y + t * dy));
}
}  // namespace

double inscribedRadius(const Polygon& f) {
  double r = 1e9;
  for (std::size_t i = 0; i < f.size(); ++i) r = std::min(r, distanceToSegment(0, 0, f[i], f[(i + 1) % f.size()]));
  return r;
}

double circumscribedRadius(const Polygon& f) {
  double r = 0;
  for (const auto& p : f) r = std::max(r, std::hypot(p.x, p.y));
  return r;
}

Polygon placeFootprint(const Polygon& f, double x, double y, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Polygon p;
  for (const auto& pt : f) p.push_back({x + c * pt.x - s * pt.y, y + s * pt.x + c * pt.y});
  return p;
}

std::vector<std::pair<unsigned, unsigned>> footprintCells(const CostmapGrid& grid, const Polygon& poly) {
  std::vector<std::pair<unsigned, unsigned>> cells;
  if (poly.size() < 3) return cells;
  double xmin = 1e18, xmax = -1e18, ymin = 1e18, ymax = -1e18;
  for (const auto& p : poly)
    xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x), ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
  int x0, y0, x1, y1;
  grid.worldToMapNoBounds(xmin, ymin, x0, y0);
  grid.worldToMapNoBounds(xmax, ymax, x1, y1);
  const double half = 0.5 * grid.resolution();
  for (int my = std::max(0, y0); my <= std::min(int(grid.sizeY()) - 1, y1); ++my)
    for (int mx = std::max(0, x0); mx <= std::min(int(grid.sizeX()) - 1, x1); ++mx) {
      double wx, wy;
      grid.mapToWorld(unsigned(mx), unsigned(my), wx, wy);
      // Inside (even-odd rule), or within half a cell of an edge: the edges' cells count too.
      bool in = false;
      double edge = 1e9;
      for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const Point2 &a = poly[i], &b = poly[j];
        if ((a.y > wy) != (b.y > wy) && wx < (b.x - a.x) * (wy - a.y) / (b.y - a.y) + a.x) in = !in;
        edge = std::min(edge, distanceToSegment(wx, wy, a, b));
      }
      if (in || edge <= half) cells.emplace_back(unsigned(mx), unsigned(my));
    }
  return cells;
}

}  // namespace costmap
}  // namespace footpath_nav
