// LaserScan / PointCloud2 -> costmap observations: REP-117 ranges and inf_is_valid, in the
// global frame.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "footpath_nav/ros/observations.h"

using footpath_nav::costmap::Observation;

namespace {

sensor_msgs::LaserScan scanOf(std::vector<float> ranges) {
  sensor_msgs::LaserScan s;
  s.angle_min = -0.5f;
  s.angle_increment = 0.5f;
  s.angle_max = s.angle_min + s.angle_increment * float(ranges.size() - 1);
  s.range_min = 0.2f, s.range_max = 8.0f;
  s.ranges = std::move(ranges);
  return s;
}

// The sensor 0.3 m ahead of and 0.5 m above odom's origin, turned 90 deg left.
Eigen::Isometry3f sensorPose() {
  Eigen::Isometry3f t = Eigen::Isometry3f::Identity();
  t.translate(Eigen::Vector3f(0.3f, 0.f, 0.5f));
  t.rotate(Eigen::AngleAxisf(float(M_PI / 2), Eigen::Vector3f::UnitZ()));
  return t;
}

}  // namespace

TEST(ScanToObservation, ReturnsBecomePointsInTheGlobalFrame) {
  Observation o;
  footpath_nav::scanToObservation(scanOf({2.0f}), sensorPose(), false, 6.0, o);
  ASSERT_EQ(o.points.size(), 1u);
  // Beam at -0.5 rad in the sensor, +pi/2 - 0.5 in odom.
  EXPECT_NEAR(o.points[0].x(), 0.3f + 2.0f * std::cos(M_PI / 2 - 0.5), 1e-5);
  EXPECT_NEAR(o.points[0].y(), 2.0f * std::sin(M_PI / 2 - 0.5), 1e-5);
  EXPECT_NEAR(o.points[0].z(), 0.5f, 1e-6);
  EXPECT_TRUE(o.origin.isApprox(Eigen::Vector3f(0.3f, 0.f, 0.5f)));
}

TEST(ScanToObservation, Rep117RangesAndInfIsValid) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  // +inf: nothing hit; -inf: too close to measure; NaN: error; 0.1: below range_min; 9: past range_max.
  const auto scan = scanOf({inf, -inf, nan, 0.1f, 9.0f, 3.0f});
  Observation strict, valid;
  footpath_nav::scanToObservation(scan, Eigen::Isometry3f::Identity(), false, 6.0, strict);
  EXPECT_EQ(strict.points.size(), 1u);
  EXPECT_TRUE(strict.clear_only.empty()) << "without inf_is_valid no beam clears on its own";

  footpath_nav::scanToObservation(scan, Eigen::Isometry3f::Identity(), true, 6.0, valid);
  EXPECT_EQ(valid.points.size(), 1u);
  ASSERT_EQ(valid.clear_only.size(), 2u) << "+inf and past-range_max beams clear; -inf and NaN do not";
  // Clear-only points lie at raytrace_range along their beams (-0.5 rad and +1.5 rad).
  EXPECT_NEAR(valid.clear_only[0].norm(), 6.0f, 1e-5);
  EXPECT_NEAR(std::atan2(valid.clear_only[0].y(), valid.clear_only[0].x()), -0.5f, 1e-5);
  EXPECT_NEAR(std::atan2(valid.clear_only[1].y(), valid.clear_only[1].x()), 1.5f, 1e-5);
}
