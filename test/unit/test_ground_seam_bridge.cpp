// GroundSeamBridge and MaskCloudSplitter's seam bridging, on floor_camera.h's camera (0.4 m
// above a flat floor, pitched 15 deg down): a band labelled background across the path
// 3.0 m ahead, lying on the floor (a seam between pavings) or standing on it (a low box), shallow
// or deep, wide or narrow, with or without depth, closed by footpath beyond or not.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "footpath_nav/perception/ground_ray_fill.h"
#include "footpath_nav/perception/ground_seam_bridge.h"
#include "footpath_nav/perception/mask_cloud_splitter.h"
#include "cloud_builder.h"
#include "floor_camera.h"

using namespace footpath_nav;
using footpath_nav::testing::CloudBuilder;
using footpath_nav::testing::Point3;
using namespace footpath_nav::testing;

namespace {

constexpr float kBandStart = 3.0f;

GroundSeamBridge floorBridge() { return GroundSeamBridge(floorNormal(), -kCamHeight, 0.06f, 0.5f, 1.0f); }

enum class Band { kSeam, kNarrow, kSplit, kNoDepth, kBox, kPathEnds };

// The floor is footpath to the horizon, the sky background without depth; pixels seeing the floor
// from kBandStart to kBandStart + depth m ahead are background: on the floor (kSeam), without
// depth (kNoDepth), or the front face of a box `depth` m tall standing there (kBox); kPathEnds:
// everything beyond kBandStart is background (lawn to the horizon); kNarrow: a seam only 0.4 m
// wide across the view (the tip of a lawn seen between two arms of a path); kSplit: a seam 2 m
// wide whose middle 0.6 m the model calls footpath, in two pieces 0.7 m wide.
// start: where the band begins (m ahead of the camera); hole_share: that share of the band's
// pixels lacks depth, spread evenly (the camera's dropouts, or most of a glass pane's foot).
struct BandScene {
  CloudBuilder cloud{kW, kH};
  cv::Mat mask{kH, kW, CV_8UC1, cv::Scalar(0)};
  int band_pixels = 0, band_holes = 0;
  BandScene(Band band, float depth, float start = kBandStart, float hole_share = 0.f) {
    const float kBandStart = start;
    std::vector<Point3> pts;
    const Eigen::Matrix3f R = baseFromOptical();
    for (int v = 0; v < kH; ++v)
      for (int u = 0; u < kW; ++u) {
        const Eigen::Vector3f r(float((u - kCx) / kFx), float((v - kCy) / kFy), 1.f), rb = R * r;
        if (rb.z() >= -1e-4f) {  // sky
          pts.push_back({kNan, kNan, kNan});
          continue;
        }
        float t = kCamHeight / -rb.z();  // the floor
        const float ahead = rb.x() * t;
        bool in_band = false;
        if (band == Band::kBox) {
          const float tf = kBandStart / rb.x(), h = kCamHeight + rb.z() * tf;  // meets the face at h
          if (ahead > kBandStart && h >= 0.f && h <= depth) in_band = true, t = tf;
        } else if (band == Band::kPathEnds) {
          in_band = ahead > kBandStart;
        } else {
          in_band = ahead > kBandStart && ahead < kBandStart + depth;
          if (band == Band::kNarrow) in_band = in_band && std::abs(rb.y() * t) < 0.2f;
          if (band == Band::kSplit) in_band = in_band && std::abs(rb.y() * t) > 0.3f && std::abs(rb.y() * t) < 1.0f;
        }
        const Eigen::Vector3f p = r * t;
        const bool hole = in_band && float((u * 131 + v * 71) % 1000) < 1000.f * hole_share;
        band_holes += hole;
        if (in_band && (band == Band::kNoDepth || hole)) {
          pts.push_back({kNan, kNan, kNan});
        } else {
          pts.push_back({p.x(), p.y(), p.z()});
        }
        mask.at<std::uint8_t>(v, u) = in_band ? 0 : 255;
        band_pixels += in_band;
      }
    cloud.fill(pts);
  }
};

}  // namespace

TEST(GroundSeamBridge, ASeamOnTheFloorBetweenFootpathIsFootpath) {
  const BandScene scene(Band::kSeam, 0.3f);
  ASSERT_GT(scene.band_pixels, 100);
  const GroundSeamBridge bridge = floorBridge();
  MaskCloudSplitter splitter;
  std::vector<std::uint8_t> obstacle, footpath;
  const auto plain = splitter.split(scene.mask, scene.cloud.view(), &obstacle, &footpath);
  EXPECT_EQ(plain.obstacle, std::size_t(scene.band_pixels)) << "without the bridge the seam is obstacle (can fail)";
  const auto bridged = splitter.split(scene.mask, scene.cloud.view(), &obstacle, &footpath, nullptr, &bridge);
  EXPECT_EQ(bridged.bridged, std::size_t(scene.band_pixels));
  EXPECT_EQ(bridged.obstacle, 0u);
  EXPECT_TRUE(obstacle.empty());
  EXPECT_EQ(bridged.footpath, plain.footpath + plain.obstacle);
  EXPECT_EQ(footpath.size(), bridged.footpath * MaskCloudSplitter::kPointStep);
}

TEST(GroundSeamBridge, OnlyWhatCannotBeAnObstacleIsBridged) {
  const GroundSeamBridge bridge = floorBridge();
  MaskCloudSplitter splitter;
  std::vector<std::uint8_t> obstacle;
  struct Case {
    const char* what;
    Band band;
    float depth;
  };
  for (const Case& c : {Case{"a strip of lawn 1 m across the path", Band::kSeam, 1.0f},
                        Case{"a band without depth (glass's foot)", Band::kNoDepth, 0.3f},
                        Case{"a seam 0.4 m wide (a lawn's tip)", Band::kNarrow, 0.3f},
                        Case{"a box 0.15 m tall standing on the path", Band::kBox, 0.15f},
                        Case{"the path ending at the lawn", Band::kPathEnds, 0.f}}) {
    const BandScene scene(c.band, c.depth);
    ASSERT_GT(scene.band_pixels, 20) << c.what;
    const auto counts = splitter.split(scene.mask, scene.cloud.view(), &obstacle, nullptr, nullptr, &bridge);
    EXPECT_EQ(counts.bridged, 0u) << c.what;
    // Each band pixel stays what the mask says: an obstacle point, or dropped without depth.
    EXPECT_EQ(counts.obstacle, c.band == Band::kNoDepth ? 0u : std::size_t(scene.band_pixels)) << c.what;
  }
}

TEST(GroundSeamBridge, ASeamWithAFewPixelsWithoutDepthIsBridgedWhole) {
  // 3 % of its pixels without depth (the camera's dropouts): bridged, those pixels too, so that
  // none is filled onto the ground as background (which would mark the seam all the same).
  const BandScene scene(Band::kSeam, 0.3f, kBandStart, 0.03f);
  ASSERT_GE(scene.band_holes, 8);
  const GroundSeamBridge bridge = floorBridge();
  MaskCloudSplitter splitter;
  std::vector<std::uint8_t> obstacle;
  const GroundRayFill fill(kFx, kFy, kCx, kCy, floorNormal(), -kCamHeight, 10.f);
  const auto counts = splitter.split(scene.mask, scene.cloud.view(), &obstacle, nullptr, &fill, &bridge);
  EXPECT_EQ(counts.bridged, std::size_t(scene.band_pixels));
  EXPECT_EQ(counts.obstacle, 0u);
  EXPECT_EQ(counts.filled, 0u);
  // Most of a glass pane's foot without depth (60 %) is no seam: its pixels with depth stay
  // obstacles and the rest are filled onto the ground behind them.
  const BandScene glass(Band::kSeam, 0.3f, kBandStart, 0.6f);
  const auto g = splitter.split(glass.mask, glass.cloud.view(), &obstacle, nullptr, &fill, &bridge);
  EXPECT_EQ(g.bridged, 0u);
  EXPECT_EQ(g.obstacle, std::size_t(glass.band_pixels));
  EXPECT_EQ(g.filled, std::size_t(glass.band_holes));
}

TEST(GroundSeamBridge, ASeamAcrossTheWholeViewCloseByIsBridged) {
  // 0.6 m ahead of the camera the view is 0.93 m wide, less than min_width (1 m): the seam
  // reaches both sides of the image, so it crosses the path all the same.
  const BandScene close(Band::kSeam, 0.1f, 0.6f);
  ASSERT_GT(close.band_pixels, 2 * kW);
  const GroundSeamBridge bridge = floorBridge();
  MaskCloudSplitter splitter;
  std::vector<std::uint8_t> obstacle;
  const auto counts = splitter.split(close.mask, close.cloud.view(), &obstacle, nullptr, nullptr, &bridge);
  EXPECT_EQ(counts.bridged, std::size_t(close.band_pixels));
  EXPECT_EQ(counts.obstacle, 0u);
  // A lawn's tip as near, 0.4 m wide, reaches neither side: it stays background.
  const BandScene tip(Band::kNarrow, 0.1f, 0.6f);
  ASSERT_GT(tip.band_pixels, 20);
  EXPECT_EQ(splitter.split(tip.mask, tip.cloud.view(), &obstacle, nullptr, nullptr, &bridge).bridged, 0u);
}

TEST(GroundSeamBridge, PiecesOfOneSeamWithFootpathBetweenAreOneSeam) {
  const BandScene scene(Band::kSplit, 0.3f);
  ASSERT_GT(scene.band_pixels, 100);
  const GroundSeamBridge bridge = floorBridge();
  MaskCloudSplitter splitter;
  std::vector<std::uint8_t> obstacle;
  const auto counts = splitter.split(scene.mask, scene.cloud.view(), &obstacle, nullptr, nullptr, &bridge);
  EXPECT_EQ(counts.bridged, std::size_t(scene.band_pixels)) << "two 0.7 m pieces of a 2 m seam";
  EXPECT_EQ(counts.obstacle, 0u);
}

TEST(GroundSeamBridge, ABandSeenAtAHalfResolutionMaskIsBridgedToo) {
  const BandScene scene(Band::kSeam, 0.3f);
  cv::Mat half;
  cv::resize(scene.mask, half, cv::Size(kW / 2, kH / 2), 0, 0, cv::INTER_NEAREST);
  const GroundSeamBridge bridge = floorBridge();
  MaskCloudSplitter splitter;
  std::vector<std::uint8_t> obstacle;
  const auto counts = splitter.split(half, scene.cloud.view(), &obstacle, nullptr, nullptr, &bridge);
  EXPECT_GT(counts.bridged, 0u);
  EXPECT_EQ(counts.obstacle, 0u);
}

TEST(GroundSeamBridge, RejectsBadParametersNamingThem) {
  const Eigen::Vector3f up(0, -1, 0);
  EXPECT_THROW(GroundSeamBridge(up, -0.4f, 0.f, 0.5f, 1.f), std::invalid_argument);
  EXPECT_THROW(GroundSeamBridge(up, -0.4f, 0.05f, -1.f, 1.f), std::invalid_argument);
  EXPECT_THROW(GroundSeamBridge(up, -0.4f, 0.05f, 0.5f, -1.f), std::invalid_argument);
  try {
    GroundSeamBridge(up, -0.4f, 0.05f, 0.f, 1.f);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("seam_max_depth"), std::string::npos);
  }
}
