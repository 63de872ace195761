#include <gtest/gtest.h>

#include <cmath>

#include "footpath_nav/costmap/footprint.h"

using namespace footpath_nav::costmap;

TEST(Footprint, ParsesCostmap2dStrings) {
  // The Jackal: 0.508 x 0.430 m.
  const Polygon p = parseFootprint("[[-0.254, -0.215], [-0.254, 0.215], [0.254, 0.215], [0.254, -0.215]]");
  ASSERT_EQ(p.size(), 4u);
  EXPECT_DOUBLE_EQ(p[2].x, 0.254);
  EXPECT_DOUBLE_EQ(p[2].y, 0.215);
  EXPECT_NEAR(inscribedRadius(p), 0.215, 1e-9);
  EXPECT_NEAR(circumscribedRadius(p), std::hypot(0.254, 0.215), 1e-9);
}

TEST(Footprint, RejectsMalformedStrings) {
  for (const char* bad : {"[[0, 0], [1, 0]]", "[0, 0, 1, 0, 1, 1]", "[[0, 0], [1, x], [1, 1]]", "[[0, 0], [1, 0], [1]]",
                          "[[0, 0], [1, 0], [1, 1]", ""})
    EXPECT_THROW(parseFootprint(bad), std::invalid_argument) << bad;
}

TEST(Footprint, PaddingAndCircle) {
  const Polygon p = padFootprint(parseFootprint("[[-0.2, -0.1], [-0.2, 0.1], [0.2, 0.1], [0.2, -0.1]]"), 0.05);
  EXPECT_NEAR(p[2].x, 0.25, 1e-12);
  EXPECT_NEAR(p[2].y, 0.15, 1e-12);
  EXPECT_NEAR(inscribedRadius(p), 0.15, 1e-12);
  const Polygon c = circleFootprint(0.3);
  EXPECT_EQ(c.size(), 16u);
  EXPECT_NEAR(circumscribedRadius(c), 0.3, 1e-12);
  EXPECT_NEAR(inscribedRadius(c), 0.3 * std::cos(M_PI / 16), 1e-9);
  EXPECT_THROW(circleFootprint(0.0), std::invalid_argument);
}

TEST(Footprint, CellsCoverTheRobotAtItsPose) {
  CostmapGrid g(100, 100, 0.05, -2.5, -2.5, 0);
  const Polygon jackal = parseFootprint("[[-0.254, -0.215], [-0.254, 0.215], [0.254, 0.215], [0.254, -0.215]]");
  auto cells = footprintCells(g, placeFootprint(jackal, 0.0, 0.0, 0.0));
  // About (0.508 / 0.05 + 1) x (0.43 / 0.05 + 1) cells.
  EXPECT_GE(cells.size(), 10u * 8u);
  EXPECT_LE(cells.size(), 12u * 10u);
  // Turned 90 degrees it is long in y.
  cells = footprintCells(g, placeFootprint(jackal, 1.0, 0.5, M_PI / 2));
  double xmin = 9, xmax = -9, ymin = 9, ymax = -9;
  for (auto c : cells) {
    double wx, wy;
    g.mapToWorld(c.first, c.second, wx, wy);
    xmin = std::min(xmin, wx), xmax = std::max(xmax, wx), ymin = std::min(ymin, wy), ymax = std::max(ymax, wy);
  }
  EXPECT_NEAR(xmax - xmin, 0.43, 0.1);
  EXPECT_NEAR(ymax - ymin, 0.508, 0.1);
  EXPECT_NEAR((xmax + xmin) / 2, 1.0, 0.05);
  EXPECT_NEAR((ymax + ymin) / 2, 0.5, 0.05);
}
