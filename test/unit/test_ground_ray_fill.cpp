// GroundRayFill and MaskCloudSplitter's hole filling on a camera 0.4 m above the floor pitched
// 15 deg down (the Jackal's D435), looking at a glass pane across the floor that gives no depth.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "footpath_nav/perception/ground_ray_fill.h"
#include "footpath_nav/perception/mask_cloud_splitter.h"
#include "cloud_builder.h"
#include "floor_camera.h"

using namespace footpath_nav;
using footpath_nav::testing::CloudBuilder;
using footpath_nav::testing::Point3;
using footpath_nav::testing::unpackXyz;
using namespace footpath_nav::testing;

namespace {

// The floor in the optical frame: n . p = d with n the base's up seen from the camera.
GroundRayFill floorFill(float max_range = 5.f) {
  return GroundRayFill(kFx, kFy, kCx, kCy, floorNormal(), -kCamHeight, max_range);
}

Eigen::Vector3f rayOf(int u, int v) { return Eigen::Vector3f(float((u - kCx) / kFx), float((v - kCy) / kFy), 1.f); }

// Horizontal distance from the camera of an optical-frame point, and its height above the floor.
float ahead(const Point3& p) { return (baseFromOptical() * Eigen::Vector3f(p.x, p.y, p.z)).x(); }
float height(const Point3& p) { return (baseFromOptical() * Eigen::Vector3f(p.x, p.y, p.z)).z() + kCamHeight; }

// A floor (footpath) with a pane across it at `pane` m ahead, 1 m tall: the pane's pixels are
// background and have no depth (glass); the floor's have exact depth.
struct PaneScene {
  CloudBuilder cloud{kW, kH};
  cv::Mat mask{kH, kW, CV_8UC1, cv::Scalar(255)};
  int pane_pixels = 0;
  explicit PaneScene(float pane) {
    std::vector<Point3> pts;
    const Eigen::Matrix3f R = baseFromOptical();
    for (int v = 0; v < kH; ++v)
      for (int u = 0; u < kW; ++u) {
        const Eigen::Vector3f r = rayOf(u, v), rb = R * r;
        const float t_pane = rb.x() > 0 ? pane / rb.x() : INFINITY;
        const float t_floor = rb.z() < 0 ? kCamHeight / -rb.z() : INFINITY;
        if (t_pane < t_floor && kCamHeight + t_pane * rb.z() < 1.f) {
          pts.push_back({kNan, kNan, kNan});
          mask.at<std::uint8_t>(v, u) = 0;
          ++pane_pixels;
        } else if (std::isfinite(t_floor)) {
          const Eigen::Vector3f p = t_floor * r;
          pts.push_back({p.x(), p.y(), p.z()});
        } else {
          pts.push_back({kNan, kNan, kNan});  // sky: no depth, background
          mask.at<std::uint8_t>(v, u) = 0;
        }
      }
    cloud.fill(pts);
  }
};

}  // namespace

TEST(GroundRayFill, PointsLieOnTheFloorAlongTheirPixelsRays) {
  const GroundRayFill fill = floorFill();
  const int u = 100, v = 70;
  float xyz[3];
  ASSERT_TRUE(fill.groundPoint(u, v, xyz));
  const Point3 p{xyz[0], xyz[1], xyz[2]};
  EXPECT_NEAR(height(p), 0.f, 1e-5);
  // Projects back onto its pixel.
  EXPECT_NEAR(kFx * xyz[0] / xyz[2] + kCx, u, 1e-3);
  EXPECT_NEAR(kFy * xyz[1] / xyz[2] + kCy, v, 1e-3);
}

TEST(GroundRayFill, RaysAtOrAboveTheHorizonAndBeyondRangeGiveNothing) {
  const GroundRayFill fill = floorFill(3.f);
  float xyz[3];
  // The horizon is 15 deg above the optical axis: v = cy - fy tan(15 deg) ~ 13.3.
  EXPECT_FALSE(fill.groundPoint(80, 0, xyz));
  EXPECT_FALSE(fill.groundPoint(80, 13, xyz));
  // Just below the horizon the floor is far away: beyond 3 m, dropped.
  EXPECT_FALSE(fill.groundPoint(80, 20, xyz));
  // The image's bottom row reaches the floor ~0.6 m ahead.
  ASSERT_TRUE(fill.groundPoint(80, kH - 1, xyz));
  EXPECT_NEAR(ahead({xyz[0], xyz[1], xyz[2]}), 0.4f / std::tan(kPitch + std::atan(float((kH - 1 - kCy) / kFy))), 1e-3);
}

TEST(GroundRayFill, ScaledGridKeepsTheRaysOfPixelCentres) {
  // Intrinsics of a 320x180 image used on this 160x90 cloud: cloud pixel (u, v) covers image
  // pixels (2u, 2v)-(2u+1, 2v+1), so its ray is the one through image point (2u + 0.5, 2v + 0.5).
  const Eigen::Vector3f n = baseFromOptical().transpose() * Eigen::Vector3f::UnitZ();
  const GroundRayFill half = GroundRayFill::forGrid(2 * kFx, 2 * kFy, 2 * kCx + 0.5, 2 * kCy + 0.5, 2 * kW, 2 * kH, kW,
                                                    kH, n, -kCamHeight, 5.f);
  const GroundRayFill full = floorFill();
  float a[3], b[3];
  ASSERT_TRUE(half.groundPoint(40, 80, a));
  ASSERT_TRUE(full.groundPoint(40, 80, b));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], 1e-4);
}

TEST(GroundRayFill, ConfigErrorsNameTheProblem) {
  const Eigen::Vector3f up = baseFromOptical().transpose() * Eigen::Vector3f::UnitZ();
  EXPECT_THROW(GroundRayFill(0, kFy, kCx, kCy, up, -0.4f, 5.f), std::invalid_argument);
  try {
    GroundRayFill(kFx, kFy, kCx, kCy, up, 0.3f, 5.f);  // the camera below the ground
    FAIL();
  } catch (const std::invalid_argument& e) { EXPECT_NE(std::string(e.what()).find("ground_frame"), std::string::npos); }
}

TEST(MaskCloudSplitter, GlassWithoutDepthIsMarkedAtItsFoot) {
  const PaneScene scene(2.0f);
  ASSERT_GT(scene.pane_pixels, 500);
  MaskCloudSplitter splitter;
  std::vector<std::uint8_t> obstacle, footpath;
  // Without the fill the pane leaves no trace: the scan would read free space through the door.
  auto counts = splitter.split(scene.mask, scene.cloud.view(), &obstacle, &footpath);
  EXPECT_EQ(counts.obstacle, 0u);
  EXPECT_EQ(counts.filled, 0u);
  const std::size_t footpath_points = counts.footpath;

  const GroundRayFill fill = floorFill();
  counts = splitter.split(scene.mask, scene.cloud.view(), &obstacle, &footpath, &fill);
  EXPECT_GT(counts.filled, 100u);
  EXPECT_EQ(counts.obstacle, counts.filled);
  EXPECT_EQ(counts.footpath, footpath_points);  // footpath holes are never filled; floor unchanged
  const auto pts = unpackXyz(obstacle);
  ASSERT_EQ(pts.size(), counts.filled);
  float nearest = INFINITY;
  for (const auto& p : pts) {
    EXPECT_NEAR(height(p), 0.f, 1e-4);
    EXPECT_GE(ahead(p), 2.0f - 1e-3) << "a filled point is never nearer than the pane";
    EXPECT_LE(std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z), 5.f + 1e-3);
    nearest = std::min(nearest, ahead(p));
  }
  // The pane's lowest pixels see its foot: the nearest mark is within a pixel's footprint of it
  // (one pixel row covers ~9 cm of floor at 2 m from 0.4 m up).
  EXPECT_LT(nearest, 2.1f);
}

TEST(MaskCloudSplitter, FillLeavesValidPointsAsTheyAre) {
  CloudBuilder cloud(kW, kH);
  std::vector<Point3> pts(kW * kH, Point3{0.1f, 0.2f, 1.5f});
  pts[kW * 80 + 10] = {kNan, kNan, kNan};
  cloud.fill(pts);
  cv::Mat mask(kH, kW, CV_8UC1, cv::Scalar(0));
  MaskCloudSplitter splitter;
  std::vector<std::uint8_t> obstacle;
  const GroundRayFill fill = floorFill();
  const auto counts = splitter.split(mask, cloud.view(), &obstacle, nullptr, &fill);
  EXPECT_EQ(counts.filled, 1u);
  EXPECT_EQ(counts.invalid, 1u);
  const auto out = unpackXyz(obstacle);
  ASSERT_EQ(out.size(), std::size_t(kW * kH));
  EXPECT_EQ(out[0].z, 1.5f);
  EXPECT_NEAR(height(out[kW * 80 + 10]), 0.f, 1e-4);
}
