#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "footpath_nav/perception/scan_flattener.h"
#include "cloud_builder.h"

using namespace footpath_nav;
using footpath_nav::testing::CloudBuilder;
using footpath_nav::testing::Point3;

namespace {

CloudBuilder cloudOf(const std::vector<Point3>& pts) {
  CloudBuilder c(std::uint32_t(pts.size()), 1);
  c.fill(pts);
  return c;
}

Point3 polar(double angle, double range, double z) {
  return {float(range * std::cos(angle)), float(range * std::sin(angle)), float(z)};
}

// The definition, written the slow way: beam i takes every point, within the height band and the
// range limits, whose angle is within [angle_min, angle_max] and nearest to beam i's angle
// (beams wrap round when they cover the circle).
std::vector<float> bruteForce(const ScanFlattener& f, const std::vector<Point3>& scan_frame_points) {
  const ScanConfig& c = f.config();
  std::vector<float> ranges(f.beamCount(), f.noReturnValue());
  for (const auto& p : scan_frame_points) {
    if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) continue;
    if (p.z < c.min_height || p.z > c.max_height) continue;
    const double r = std::hypot(double(p.x), double(p.y));
    if (r < c.range_min || r > c.range_max) continue;
    const double a = std::atan2(double(p.y), double(p.x));
    if (a < c.angle_min || a > c.angle_max) continue;
    std::size_t best = 0;
    double best_d = 1e9;
    for (std::size_t i = 0; i < f.beamCount(); ++i) {
      double d = std::fabs(a - (c.angle_min + double(i) * c.angle_increment));
      if (f.fullCircle()) d = std::min(d, 2 * M_PI - d);
      if (d < best_d) best_d = d, best = i;
    }
    ranges[best] = std::min(ranges[best], float(r));
  }
  return ranges;
}

// Points whose angles sit well inside beams (not on a boundary, where float rounding of a
// transform may legitimately pick either neighbour), spread over and beyond the scan's window,
// heights and ranges.
std::vector<Point3> randomPoints(const ScanConfig& c, std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> beam(-20, int((c.angle_max - c.angle_min) / c.angle_increment) + 20);
  std::uniform_real_distribution<double> within(-0.4, 0.4), range(0.05, 12.0), height(-1.5, 2.5);
  std::vector<Point3> pts;
  for (std::size_t k = 0; k < n; ++k) {
    double a = c.angle_min + (beam(rng) + within(rng)) * c.angle_increment;
    a = std::atan2(std::sin(a), std::cos(a));
    pts.push_back(polar(a, range(rng), height(rng)));
  }
  return pts;
}

void expectSameScan(const std::vector<float>& got, const std::vector<float>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    if (std::isinf(want[i])) EXPECT_TRUE(std::isinf(got[i])) << "beam " << i;
    else EXPECT_NEAR(got[i], want[i], 1e-4) << "beam " << i;
  }
}

}  // namespace

TEST(ScanFlattener, MatchesBruteForceOverManyConfigs) {
  std::vector<ScanConfig> configs(5);
  configs[1].angle_min = -0.6, configs[1].angle_max = 0.6, configs[1].angle_increment = 0.005;
  configs[2].min_height = 0.1, configs[2].max_height = 1.0, configs[2].range_min = 0.5, configs[2].range_max = 8.0;
  configs[3].use_inf = false, configs[3].range_max = 6.0, configs[3].inf_epsilon = 0.5;
  configs[4].angle_min = -1.0, configs[4].angle_max = 1.3, configs[4].angle_increment = 0.1;
  unsigned seed = 1;
  for (const auto& c : configs) {
    ScanFlattener f(c);
    const auto pts = randomPoints(c, 3000, seed++);
    auto cloud = cloudOf(pts);
    std::vector<float> ranges;
    f.flatten(cloud.view(), Eigen::Isometry3f::Identity(), ranges);
    expectSameScan(ranges, bruteForce(f, pts));
  }
}

TEST(ScanFlattener, PointsNextToBeamEdgesGoToTheNearestBeam) {
  // The fast float angle is only trusted away from beam edges; right next to an edge the exact
  // angle decides. Both sides of many edges, from 1e-6 to 1e-3 rad away, must match the definition.
  ScanConfig c;
  c.angle_min = -0.8, c.angle_max = 0.8, c.angle_increment = 0.0087266;
  ScanFlattener f(c);
  std::vector<Point3> pts;
  double range = 0.5;
  for (std::size_t b = 0; b + 1 < f.beamCount(); b += 7) {
    const double edge = c.angle_min + (double(b) + 0.5) * c.angle_increment;
    for (double off : {1e-6, 1e-5, 5e-5, 1e-4, 1e-3}) {
      pts.push_back(polar(edge - off, range += 0.01, 0.0));
      pts.push_back(polar(edge + off, range += 0.01, 0.0));
    }
  }
  auto cloud = cloudOf(pts);
  std::vector<float> ranges;
  f.flatten(cloud.view(), Eigen::Isometry3f::Identity(), ranges);
  expectSameScan(ranges, bruteForce(f, pts));
}

TEST(ScanFlattener, PointAtAngleMaxLandsInTheLastBeam) {
  // pointcloud_to_laserscan sizes this scan ceil(2 / 0.5) = 4 and indexes a point at angle_max
  // as 4: one past the end. Here the beams are -1, -0.5, 0, 0.5, 1.
  ScanConfig c;
  c.angle_min = -1.0, c.angle_max = 1.0, c.angle_increment = 0.5;
  ScanFlattener f(c);
  ASSERT_EQ(f.beamCount(), 5u);
  EXPECT_DOUBLE_EQ(f.lastBeamAngle(), 1.0);
  auto cloud = cloudOf({polar(1.0, 2.0, 0.0), polar(-1.0, 3.0, 0.0)});
  std::vector<float> ranges;
  f.flatten(cloud.view(), Eigen::Isometry3f::Identity(), ranges);
  EXPECT_NEAR(ranges[4], 2.0, 1e-5);
  EXPECT_NEAR(ranges[0], 3.0, 1e-5);
}

TEST(ScanFlattener, AngleMaxBetweenBeamsKeepsPointsUpToIt) {
  ScanConfig c;
  c.angle_min = -1.0, c.angle_max = 1.2, c.angle_increment = 0.5;  // beams -1 .. 1
  ScanFlattener f(c);
  ASSERT_EQ(f.beamCount(), 5u);
  EXPECT_EQ(f.beamIndex(1.2), 4);
  EXPECT_EQ(f.beamIndex(1.2001), -1);
  EXPECT_EQ(f.beamIndex(-1.0001), -1);
  EXPECT_EQ(f.beamIndex(0.24), 2);
  EXPECT_EQ(f.beamIndex(0.26), 3);
}

TEST(ScanFlattener, FullCircleWrapsInsteadOfDuplicatingTheBackBeam) {
  ScanConfig c;  // -pi .. pi at 1 degree
  ScanFlattener f(c);
  EXPECT_EQ(f.beamCount(), 360u);
  EXPECT_TRUE(f.fullCircle());
  // Just short of +pi is nearest to the beam at -pi.
  EXPECT_EQ(f.beamIndex(M_PI - 0.001), 0);
  EXPECT_EQ(f.beamIndex(-M_PI), 0);
  EXPECT_EQ(f.beamIndex(M_PI - M_PI / 180.0), 359);
  auto cloud = cloudOf({polar(M_PI - 0.001, 4.0, 0.0)});
  std::vector<float> ranges;
  f.flatten(cloud.view(), Eigen::Isometry3f::Identity(), ranges);
  EXPECT_NEAR(ranges[0], 4.0, 1e-5);
}

TEST(ScanFlattener, DefaultHeightBandKeepsPointsBelowZero) {
  // pointcloud_to_laserscan's default min_height (DBL_MIN, a tiny positive number) drops these.
  ScanFlattener f{ScanConfig{}};
  auto cloud = cloudOf({polar(0.0, 2.0, -0.3), polar(0.5, 3.0, -5.0)});
  std::vector<float> ranges;
  EXPECT_EQ(f.flatten(cloud.view(), Eigen::Isometry3f::Identity(), ranges), 2u);
  EXPECT_NEAR(ranges[f.beamIndex(0.0)], 2.0, 1e-5);
}

TEST(ScanFlattener, HeightBandAndRangeLimitsAreInclusive) {
  ScanConfig c;
  c.min_height = 0.0, c.max_height = 1.0, c.range_min = 0.5, c.range_max = 5.0;
  ScanFlattener f(c);
  auto cloud = cloudOf({polar(0.0, 2.0, 0.0), polar(0.2, 2.0, 1.0), polar(0.4, 2.0, 1.01), polar(0.6, 2.0, -0.01),
                        polar(0.8, 0.49, 0.5), polar(1.0, 5.01, 0.5), polar(1.2, 0.5, 0.5), polar(1.4, 5.0, 0.5)});
  std::vector<float> ranges;
  EXPECT_EQ(f.flatten(cloud.view(), Eigen::Isometry3f::Identity(), ranges), 4u);
  EXPECT_NEAR(ranges[f.beamIndex(0.0)], 2.0, 1e-5);
  EXPECT_NEAR(ranges[f.beamIndex(0.2)], 2.0, 1e-5);
  EXPECT_TRUE(std::isinf(ranges[f.beamIndex(0.4)]));
  EXPECT_TRUE(std::isinf(ranges[f.beamIndex(0.6)]));
  EXPECT_TRUE(std::isinf(ranges[f.beamIndex(0.8)]));
  EXPECT_TRUE(std::isinf(ranges[f.beamIndex(1.0)]));
  EXPECT_NEAR(ranges[f.beamIndex(1.2)], 0.5, 1e-5);
  EXPECT_NEAR(ranges[f.beamIndex(1.4)], 5.0, 1e-5);
}

TEST(ScanFlattener, NoReturnIsInfOrRangeMaxPlusEpsilon) {
  ScanConfig c;
  c.range_max = 10.0;
  auto cloud = cloudOf({polar(0.0, 3.0, 0.0)});
  std::vector<float> ranges;
  ScanFlattener(c).flatten(cloud.view(), Eigen::Isometry3f::Identity(), ranges);
  EXPECT_TRUE(std::isinf(ranges[100]) && ranges[100] > 0);
  c.use_inf = false;
  c.inf_epsilon = 0.25;
  ScanFlattener(c).flatten(cloud.view(), Eigen::Isometry3f::Identity(), ranges);
  EXPECT_FLOAT_EQ(ranges[100], 10.25f);
  EXPECT_NEAR(ranges[180], 3.0, 1e-5);  // beam at angle 0
}

TEST(ScanFlattener, NanPointsAreSkipped) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  auto cloud = cloudOf({{nan, 1.f, 0.f}, {1.f, nan, 0.f}, {1.f, 0.f, nan}, polar(0.0, 1.5, 0.0)});
  std::vector<float> ranges;
  ScanFlattener f{ScanConfig{}};
  EXPECT_EQ(f.flatten(cloud.view(), Eigen::Isometry3f::Identity(), ranges), 1u);
  EXPECT_NEAR(ranges[f.beamIndex(0.0)], 1.5, 1e-5);
}

TEST(ScanFlattener, TransformsPointsIntoTheScanFrameOnTheFly) {
  // A camera optical frame (z forward, x right, y down) 0.5 m up and pitched down 20 deg, as on the
  // robot: points made in base_link, expressed in the optical frame, must flatten as in base_link.
  Eigen::Isometry3d base_T_link =
      Eigen::Translation3d(0.2, 0.0, 0.5) * Eigen::AngleAxisd(0.349, Eigen::Vector3d::UnitY());
  Eigen::Isometry3d link_T_optical(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()));
  const Eigen::Isometry3d base_T_optical = base_T_link * link_T_optical;

  ScanConfig c;
  c.angle_min = -0.6, c.angle_max = 0.6, c.angle_increment = 0.01, c.min_height = -0.05, c.max_height = 0.6;
  ScanFlattener f(c);
  const auto base_points = randomPoints(c, 2000, 42);
  std::vector<Point3> optical_points;
  for (const auto& p : base_points) {
    const Eigen::Vector3d q = base_T_optical.inverse() * Eigen::Vector3d(p.x, p.y, p.z);
    optical_points.push_back({float(q.x()), float(q.y()), float(q.z())});
  }
  CloudBuilder cloud(40, 50);  // organized, 32-byte points like PCL's PointXYZRGB
  cloud.point_step = 32;
  cloud.fill(optical_points);
  std::vector<float> ranges;
  f.flatten(cloud.view(), base_T_optical.cast<float>(), ranges);
  const auto want = bruteForce(f, base_points);
  ASSERT_EQ(ranges.size(), want.size());
  int compared = 0;
  for (std::size_t i = 0; i < want.size(); ++i) {
    if (std::isinf(want[i])) {
      EXPECT_TRUE(std::isinf(ranges[i])) << "beam " << i;
      continue;
    }
    ++compared;
    EXPECT_NEAR(ranges[i], want[i], 2e-4) << "beam " << i;
  }
  EXPECT_GT(compared, 50);
}

TEST(ScanFlattener, RejectsBadParameters) {
  ScanConfig c;
  c.angle_increment = 0.0;
  EXPECT_THROW(ScanFlattener{c}, std::invalid_argument);
  c = ScanConfig{};
  c.angle_min = 1.0, c.angle_max = -1.0;
  EXPECT_THROW(ScanFlattener{c}, std::invalid_argument);
  c = ScanConfig{};
  c.range_min = 5.0, c.range_max = 1.0;
  EXPECT_THROW(ScanFlattener{c}, std::invalid_argument);
  c = ScanConfig{};
  c.min_height = 1.0, c.max_height = 0.0;
  EXPECT_THROW(ScanFlattener{c}, std::invalid_argument);
}
