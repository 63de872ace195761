#include <gtest/gtest.h>

#include <cmath>

#include "footpath_nav/costmap/cost_values.h"
#include "footpath_nav/costmap/obstacle_layer.h"

using namespace footpath_nav::costmap;
using Eigen::Vector3f;

namespace {

// A 10 m x 10 m window at 0.05 m centred on the origin, as the robot's local costmap.
ObstacleLayer window() { return ObstacleLayer(200, 200, 0.05, -5.0, -5.0); }

std::uint8_t at(const ObstacleLayer& layer, double x, double y) {
  unsigned mx, my;
  EXPECT_TRUE(layer.grid().worldToMap(x, y, mx, my));
  return layer.grid().cost(mx, my);
}

ObservationSourceConfig lidar() {
  ObservationSourceConfig s;
  s.name = "velodyne", s.marking = true, s.clearing = true, s.obstacle_range = 4.0, s.raytrace_range = 5.0;
  s.min_obstacle_height = 0.05, s.max_obstacle_height = 1.0;
  return s;
}

Observation reading(const ObservationSourceConfig& s, std::vector<Vector3f> pts,
                    Vector3f origin = {0.02f, 0.02f, 0.4f}) {
  Observation o;
  o.origin = origin;
  o.points = std::move(pts);
  o.source = &s;
  return o;
}

}  // namespace

TEST(ObstacleLayer, MarksThePointAndClearsTheRayToIt) {
  auto layer = window();
  const auto s = lidar();
  // Along an axis and a diagonal, where the ray's cells are exact.
  layer.update({reading(s, {{2.02f, 0.02f, 0.3f}, {-1.48f, 1.52f, 0.3f}})}, 1.0);
  EXPECT_EQ(at(layer, 2.02, 0.02), LETHAL_OBSTACLE);
  EXPECT_EQ(at(layer, -1.48, 1.52), LETHAL_OBSTACLE);
  // The sensor is in cell (100, 100); the ends in (140, 100) and (70, 130).
  for (unsigned k = 0; k < 40; ++k) EXPECT_EQ(layer.grid().cost(100 + k, 100), FREE_SPACE) << k;
  for (unsigned k = 0; k < 30; ++k) EXPECT_EQ(layer.grid().cost(100 - k, 100 + k), FREE_SPACE) << k;
  EXPECT_EQ(at(layer, 2.5, 0.02), NO_INFORMATION) << "behind the obstacle stays unknown";
  EXPECT_EQ(at(layer, 0.02, -1.0), NO_INFORMATION);
  // A slanted ray clears a connected line of cells up to the obstacle.
  layer.update({reading(s, {{2.0f, 1.0f, 0.3f}})}, 1.0);
  EXPECT_EQ(at(layer, 2.0, 1.0), LETHAL_OBSTACLE);
  EXPECT_EQ(at(layer, 1.0, 0.5), FREE_SPACE);
}

TEST(ObstacleLayer, ObstacleAndRaytraceRanges) {
  auto layer = window();
  auto s = lidar();  // obstacle_range 4, raytrace_range 5
  layer.update({reading(s, {{4.5f, 0.0f, 0.4f}})}, 1.0);
  EXPECT_EQ(at(layer, 4.5, 0.0), NO_INFORMATION) << "beyond obstacle_range: no mark, end cell untouched";
  EXPECT_EQ(at(layer, 4.4, 0.0), FREE_SPACE) << "within raytrace_range: cleared";
  layer.update({reading(s, {{-1.0f, 0.0f, 0.4f}, {0.0f, 4.9f, 0.4f}})}, 1.0);
  // A point beyond raytrace_range clears only up to it.
  s.raytrace_range = 2.0;
  auto layer2 = window();
  layer2.update({reading(s, {{3.0f, 0.0f, 0.4f}})}, 1.0);
  EXPECT_EQ(at(layer2, 1.9, 0.0), FREE_SPACE);
  EXPECT_EQ(at(layer2, 2.2, 0.0), NO_INFORMATION);
  EXPECT_EQ(at(layer2, 3.0, 0.0), LETHAL_OBSTACLE) << "still within obstacle_range: marked";
}

// A camera's footpath scan sees no floor near the robot: facing a footpath edge 0.4 m ahead (marked
// from afar), its first background point along the beam lies 1.0 m out. With raytrace_min_range
// the beam clears from 0.85 m only, and the edge stays lethal.
TEST(ObstacleLayer, RaytraceMinRangeKeepsMarksTheSensorCannotSee) {
  auto s = lidar();
  s.name = "footpath_scan", s.min_obstacle_height = -0.5;
  for (double min_range : {0.0, 0.85}) {
    s.raytrace_min_range = min_range;
    auto layer = window();
    layer.update({reading(s, {{0.42f, 0.02f, 0.0f}}, {0.02f, 0.02f, 0.0f})}, 1.0);
    layer.update({reading(s, {{0.92f, 0.02f, 0.0f}}, {0.02f, 0.02f, 0.0f})}, 2.0);
    layer.update({reading(s, {{1.02f, 0.02f, 0.0f}}, {0.02f, 0.02f, 0.0f})}, 3.0);
    EXPECT_EQ(at(layer, 1.02, 0.02), LETHAL_OBSTACLE);
    EXPECT_EQ(at(layer, 0.92, 0.02), FREE_SPACE) << "beyond raytrace_min_range: cleared";
    if (min_range > 0.0) {
      EXPECT_EQ(at(layer, 0.42, 0.02), LETHAL_OBSTACLE) << "the edge in the blind zone stays";
      EXPECT_EQ(at(layer, 0.22, 0.02), NO_INFORMATION) << "no ray clears within 0.85 m";
    } else {
      EXPECT_EQ(at(layer, 0.42, 0.02), FREE_SPACE) << "costmap_2d's rule: the whole beam clears";
    }
  }
}

TEST(ObstacleLayer, HeightLimits) {
  auto layer = window();
  const auto s = lidar();  // 0.05 .. 1.0 m
  layer.update({reading(s, {{1.0f, 0.0f, 0.02f}, {1.0f, 1.0f, 1.2f}, {1.0f, -1.0f, 0.06f}})}, 1.0);
  EXPECT_EQ(at(layer, 1.0, 0.0), NO_INFORMATION) << "ground return: neither marks nor clears";
  EXPECT_EQ(at(layer, 0.5, 0.0), NO_INFORMATION);
  EXPECT_EQ(at(layer, 1.0, 1.0), NO_INFORMATION) << "above the robot";
  EXPECT_EQ(at(layer, 1.0, -1.0), LETHAL_OBSTACLE);
}

TEST(ObstacleLayer, ClearOnlyRaysClearWithoutMarking) {
  // A scan's no-return beams with inf_is_valid: the nodelet turns them into clear-only points at
  // raytrace_range.
  auto layer = window();
  const auto s = lidar();
  layer.update({reading(s, {{2.0f, 0.02f, 0.4f}})}, 1.0);
  ASSERT_EQ(at(layer, 2.0, 0.02), LETHAL_OBSTACLE);
  Observation o = reading(s, {});
  o.clear_only = {{4.0f, 0.02f, 0.4f}};
  layer.update({o}, 2.0);
  EXPECT_EQ(at(layer, 2.0, 0.02), FREE_SPACE) << "the obstacle went away";
  EXPECT_EQ(at(layer, 3.9, 0.02), FREE_SPACE);
  EXPECT_EQ(at(layer, 4.0, 0.02), NO_INFORMATION) << "clear-only rays leave the end cell";
}

TEST(ObstacleLayer, MarkingWinsOverAnotherSourcesClearing) {
  auto layer = window();
  const auto s = lidar();
  // Camera sees the lawn edge at (2, 0.75); LiDAR's ray to (3, 1.125) passes over that cell.
  ObservationSourceConfig camera = s;
  camera.name = "footpath_scan", camera.min_obstacle_height = -0.5;
  layer.update({reading(camera, {{2.0f, 0.75f, 0.0f}}), reading(s, {{3.0f, 1.125f, 0.4f}})}, 1.0);
  EXPECT_EQ(at(layer, 2.0, 0.75), LETHAL_OBSTACLE);
  EXPECT_EQ(at(layer, 3.0, 1.125), LETHAL_OBSTACLE);
}

TEST(ObstacleLayer, FootpathPointsClearTheirOwnCells) {
  // A shadow was taken for background and marked; now the camera sees footpath there.
  auto layer = window();
  auto scan = lidar();
  scan.min_obstacle_height = -0.5;
  layer.update({reading(scan, {{2.0f, 0.0f, 0.0f}})}, 1.0);
  ASSERT_EQ(at(layer, 2.0, 0.0), LETHAL_OBSTACLE);
  ObservationSourceConfig footpath;
  footpath.name = "footpath_points", footpath.marking = false, footpath.clearing = true;
  footpath.raytrace_range = 5.0, footpath.min_obstacle_height = -0.5, footpath.clear_endpoints = true;
  layer.update({reading(footpath, {{2.0f, 0.0f, 0.0f}, {2.02f, 0.01f, 0.0f}})}, 2.0);
  EXPECT_EQ(at(layer, 2.0, 0.0), FREE_SPACE);
  // Without clear_endpoints (costmap_2d's behaviour) the mark would stay.
  layer.update({reading(scan, {{2.0f, 0.0f, 0.0f}})}, 3.0);
  footpath.clear_endpoints = false;
  layer.update({reading(footpath, {{2.0f, 0.0f, 0.0f}})}, 4.0);
  EXPECT_EQ(at(layer, 2.0, 0.0), LETHAL_OBSTACLE);
}

TEST(ObstacleLayer, FootpathPointClearsItsCellEvenAfterAShortRayEndedThere) {
  // Two footpath rays of one observation end in the same cell: the first is cut short there by
  // raytrace_range, the second reaches its point. The cell must still be cleared.
  auto layer = window();
  auto scan = lidar();
  scan.min_obstacle_height = -0.5;
  layer.update({reading(scan, {{2.01f, 0.02f, 0.0f}})}, 1.0);
  ASSERT_EQ(at(layer, 2.01, 0.02), LETHAL_OBSTACLE);
  ObservationSourceConfig footpath;
  footpath.name = "footpath_points", footpath.marking = false, footpath.clearing = true;
  footpath.raytrace_range = 2.0, footpath.min_obstacle_height = -0.5, footpath.clear_endpoints = true;
  layer.update({reading(footpath, {{2.06f, 0.02f, 0.0f}, {2.01f, 0.02f, 0.0f}}, {0.02f, 0.02f, 0.0f})}, 2.0);
  EXPECT_EQ(at(layer, 2.01, 0.02), FREE_SPACE);
}

TEST(ObstacleLayer, MarksKeptFromOtherSourcesClearing) {
  // The camera marks the lawn edge at x = 2; the LiDAR's ray to a tree at x = 4 passes over it.
  auto layer = window();
  auto camera = lidar(), velodyne = lidar();
  camera.name = "footpath_scan", camera.min_obstacle_height = -0.5, camera.bit = 1u;
  velodyne.name = "velodyne", velodyne.bit = 2u;
  const Observation edge = reading(camera, {{2.0f, 0.02f, 0.0f}});
  const Observation tree = reading(velodyne, {{4.0f, 0.02f, 0.5f}});
  layer.update({edge}, 1.0);
  ASSERT_EQ(at(layer, 2.0, 0.02), LETHAL_OBSTACLE);

  // costmap_2d: any clearing ray frees the cell.
  layer.update({tree}, 2.0);
  EXPECT_EQ(at(layer, 2.0, 0.02), FREE_SPACE);
  EXPECT_EQ(at(layer, 4.0, 0.02), LETHAL_OBSTACLE);

  // cleared_by: footpath_scan -> the LiDAR may clear only its own marks; the camera still may.
  velodyne.clears = velodyne.bit;
  camera.clears = camera.bit | velodyne.bit;
  layer.update({edge}, 3.0);
  layer.update({tree}, 4.0);
  EXPECT_EQ(at(layer, 2.0, 0.02), LETHAL_OBSTACLE) << "the LiDAR erased the camera's edge";
  // A cell both marked: the LiDAR's ray clears its own mark, the camera's keeps the cell lethal.
  layer.update({edge, reading(velodyne, {{2.0f, 0.02f, 0.5f}})}, 5.0);
  layer.update({tree}, 6.0);
  EXPECT_EQ(at(layer, 2.0, 0.02), LETHAL_OBSTACLE);
  // The camera's own ray past the edge (it now sees footpath there) clears it.
  layer.update({reading(camera, {{3.0f, 0.02f, 0.0f}})}, 7.0);
  EXPECT_EQ(at(layer, 2.0, 0.02), FREE_SPACE);
  // A LiDAR-only mark is cleared by the camera too (the camera sees what the LiDAR sees).
  layer.update({reading(velodyne, {{2.5f, 0.02f, 0.5f}})}, 8.0);
  layer.update({reading(camera, {{3.0f, 0.02f, 0.0f}})}, 9.0);
  EXPECT_EQ(at(layer, 2.5, 0.02), FREE_SPACE);
}

TEST(ObstacleLayer, MarksDecayWhenTheSourceSaysSo) {
  auto layer = window();
  auto s = lidar();
  s.decay_time = 2.0;
  layer.update({reading(s, {{1.0f, 1.0f, 0.3f}})}, 10.0);
  layer.decay(11.5);
  EXPECT_EQ(at(layer, 1.0, 1.0), LETHAL_OBSTACLE);
  layer.decay(12.5);
  EXPECT_EQ(at(layer, 1.0, 1.0), FREE_SPACE);
  s.decay_time = 0.0;  // costmap_2d: marks stay until cleared by a ray
  layer.update({reading(s, {{1.0f, 1.0f, 0.3f}})}, 20.0);
  layer.decay(1000.0);
  EXPECT_EQ(at(layer, 1.0, 1.0), LETHAL_OBSTACLE);
}

TEST(ObstacleLayer, RollingKeepsMarksAndTheirAges) {
  auto layer = window();
  auto s = lidar();
  s.decay_time = 5.0;
  layer.update({reading(s, {{1.0f, 1.0f, 0.3f}})}, 0.5);
  layer.roll(-5.0 + 3.0, -5.0 - 2.0);  // robot moved to (3, -2)
  EXPECT_EQ(at(layer, 1.0, 1.0), LETHAL_OBSTACLE);
  layer.decay(4.0);
  EXPECT_EQ(at(layer, 1.0, 1.0), LETHAL_OBSTACLE);
  layer.decay(6.0);
  EXPECT_EQ(at(layer, 1.0, 1.0), FREE_SPACE) << "the mark's age moved with it";
}

TEST(ObstacleLayer, ClearBeyondAndClear) {
  auto layer = window();
  const auto s = lidar();
  layer.update({reading(s, {{1.0f, 0.0f, 0.3f}, {3.0f, 0.0f, 0.3f}})}, 1.0);
  layer.resetBeyond(0.0, 0.0, 2.0);
  EXPECT_EQ(at(layer, 1.0, 0.0), LETHAL_OBSTACLE);
  EXPECT_EQ(at(layer, 3.0, 0.0), NO_INFORMATION);
  layer.reset();
  EXPECT_EQ(at(layer, 1.0, 0.0), NO_INFORMATION);
}

TEST(ObstacleLayer, RaysLeavingTheWindowAreClipped) {
  auto layer = window();
  auto s = lidar();
  s.raytrace_range = 20.0, s.obstacle_range = 20.0;
  layer.update({reading(s, {{12.0f, 0.02f, 0.3f}})}, 1.0);
  EXPECT_EQ(at(layer, 4.9, 0.02), FREE_SPACE);
  EXPECT_EQ(at(layer, 4.97, 0.02), NO_INFORMATION) << "the clipped end cell is left alone, as costmap_2d";
}

TEST(ObstacleLayer, ClearDiscFreesOnlyTheGivenSourcesMarks) {
  ObstacleLayer layer(40, 40, 0.05, 0.0, 0.0);
  ObservationSourceConfig lidar, camera;
  lidar.bit = 1, camera.bit = 2;
  lidar.max_obstacle_height = camera.max_obstacle_height = 2.0;
  Observation a, b;
  a.source = &lidar, b.source = &camera;
  a.origin = b.origin = Eigen::Vector3f(0.05f, 0.05f, 0.5f);
  a.points = {Eigen::Vector3f(1.0f, 1.0f, 0.5f)};
  b.points = {Eigen::Vector3f(1.1f, 1.0f, 0.5f)};
  layer.update({a, b}, 0.0);
  unsigned ax, ay, bx, by;
  layer.grid().worldToMap(1.0, 1.0, ax, ay);
  layer.grid().worldToMap(1.1, 1.0, bx, by);
  ASSERT_EQ(layer.grid().cost(ax, ay), LETHAL_OBSTACLE);
  ASSERT_EQ(layer.grid().cost(bx, by), LETHAL_OBSTACLE);
  layer.clearDisc(1.05, 1.0, 0.2, lidar.bit);
  EXPECT_EQ(layer.grid().cost(ax, ay), FREE_SPACE);
  EXPECT_EQ(layer.grid().cost(bx, by), LETHAL_OBSTACLE) << "the camera's mark stays";
}
