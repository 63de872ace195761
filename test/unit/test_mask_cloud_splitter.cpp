#include <gtest/gtest.h>

#include <limits>

#include "footpath_nav/perception/mask_cloud_splitter.h"
#include "cloud_builder.h"

using namespace footpath_nav;
using footpath_nav::testing::CloudBuilder;
using footpath_nav::testing::Point3;
using footpath_nav::testing::unpackXyz;

namespace {

// Point (u, v) encodes its own pixel so outputs can be traced back: x = u, y = v, z = 1.
std::vector<Point3> pixelPoints(int w, int h) {
  std::vector<Point3> pts;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) pts.push_back({float(u), float(v), 1.f});
  return pts;
}

}  // namespace

TEST(MaskCloudSplitter, MaskIndexSamplesTheCentreOfEachCloudPixel) {
  // Same size: identity.
  for (int i = 0; i < 7; ++i) EXPECT_EQ(MaskCloudSplitter::maskIndexFor(i, 7, 7), i);
  // Mask 2x the cloud: cloud pixel u covers mask 2u, 2u+1; its centre is in 2u+1.
  EXPECT_EQ(MaskCloudSplitter::maskIndexFor(0, 4, 8), 1);
  EXPECT_EQ(MaskCloudSplitter::maskIndexFor(3, 4, 8), 7);
  // Mask 3x: centre pixel 3u+1.
  EXPECT_EQ(MaskCloudSplitter::maskIndexFor(2, 4, 12), 7);
  // Mask half the cloud: cloud pixels 2m and 2m+1 both read mask pixel m.
  EXPECT_EQ(MaskCloudSplitter::maskIndexFor(0, 8, 4), 0);
  EXPECT_EQ(MaskCloudSplitter::maskIndexFor(1, 8, 4), 0);
  EXPECT_EQ(MaskCloudSplitter::maskIndexFor(6, 8, 4), 3);
  EXPECT_EQ(MaskCloudSplitter::maskIndexFor(7, 8, 4), 3);
}

TEST(MaskCloudSplitter, SameSizeMaskSplitsPointsByPixel) {
  CloudBuilder cloud(6, 4);
  cloud.fill(pixelPoints(6, 4));
  cv::Mat mask(4, 6, CV_8UC1, cv::Scalar(0));
  mask.colRange(0, 2).setTo(255);  // two left columns are footpath
  MaskCloudSplitter splitter;
  std::vector<std::uint8_t> obstacle, footpath;
  const auto counts = splitter.split(mask, cloud.view(), &obstacle, &footpath);
  EXPECT_EQ(counts.footpath, 8u);
  EXPECT_EQ(counts.obstacle, 16u);
  EXPECT_EQ(counts.invalid, 0u);
  for (const auto& p : unpackXyz(footpath)) EXPECT_LT(p.x, 2.f);
  for (const auto& p : unpackXyz(obstacle)) EXPECT_GE(p.x, 2.f);
  ASSERT_EQ(unpackXyz(obstacle).size(), 16u);
  // Row-major order, coordinates copied exactly.
  EXPECT_EQ(unpackXyz(obstacle)[0].x, 2.f);
  EXPECT_EQ(unpackXyz(obstacle)[0].y, 0.f);
  EXPECT_EQ(unpackXyz(obstacle)[15].x, 5.f);
  EXPECT_EQ(unpackXyz(obstacle)[15].y, 3.f);
}

TEST(MaskCloudSplitter, LargerMaskIsSampledAtBlockCentres) {
  // 2x mask in which only the centre-ish pixel (2u+1, 2v+1) of each block is footpath: all points
  // must come out as footpath; sampling the top-left pixel would call them all obstacles.
  CloudBuilder cloud(5, 3);
  cloud.fill(pixelPoints(5, 3));
  cv::Mat mask(6, 10, CV_8UC1, cv::Scalar(0));
  for (int v = 1; v < 6; v += 2)
    for (int u = 1; u < 10; u += 2) mask.at<std::uint8_t>(v, u) = 255;
  MaskCloudSplitter splitter;
  std::vector<std::uint8_t> obstacle, footpath;
  const auto counts = splitter.split(mask, cloud.view(), &obstacle, &footpath);
  EXPECT_EQ(counts.footpath, 15u);
  EXPECT_EQ(counts.obstacle, 0u);
}

TEST(MaskCloudSplitter, SmallerMaskCoversBlocksOfPoints) {
  CloudBuilder cloud(8, 4);
  cloud.fill(pixelPoints(8, 4));
  cv::Mat mask(2, 4, CV_8UC1, cv::Scalar(0));
  mask.at<std::uint8_t>(1, 3) = 255;  // covers cloud u 6..7, v 2..3
  MaskCloudSplitter splitter;
  std::vector<std::uint8_t> footpath;
  const auto counts = splitter.split(mask, cloud.view(), nullptr, &footpath);
  EXPECT_EQ(counts.footpath, 4u);
  for (const auto& p : unpackXyz(footpath)) {
    EXPECT_GE(p.x, 6.f);
    EXPECT_GE(p.y, 2.f);
  }
}

TEST(MaskCloudSplitter, InvalidPointsAreDroppedFromBothOutputs) {
  CloudBuilder cloud(4, 2);
  auto pts = pixelPoints(4, 2);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  pts[0] = {nan, nan, nan};
  pts[1] = {1.f, nan, 2.f};
  pts[2] = {inf, 0.f, 1.f};
  pts[5] = {0.f, 0.f, 0.f};  // RealSense's "no depth"
  cloud.fill(pts);
  cv::Mat mask(2, 4, CV_8UC1, cv::Scalar(0));
  mask.row(1).setTo(255);
  MaskCloudSplitter splitter;
  std::vector<std::uint8_t> obstacle, footpath;
  const auto counts = splitter.split(mask, cloud.view(), &obstacle, &footpath);
  EXPECT_EQ(counts.invalid, 4u);
  EXPECT_EQ(counts.obstacle, 1u);  // only pixel 3 of row 0 is valid
  EXPECT_EQ(counts.footpath, 3u);
  for (const auto& p : unpackXyz(obstacle)) EXPECT_TRUE(isValidPoint(p.x, p.y, p.z));
  for (const auto& p : unpackXyz(footpath)) EXPECT_TRUE(isValidPoint(p.x, p.y, p.z));
}

TEST(MaskCloudSplitter, ReadsAnyLayoutWithFloatXyz) {
  // 32-byte points, fields out of order and unaligned, rows padded.
  CloudBuilder cloud(3, 2);
  cloud.point_step = 32;
  cloud.x_off = 17;
  cloud.y_off = 1;
  cloud.z_off = 9;
  cloud.row_padding = 7;
  cloud.fill(pixelPoints(3, 2));
  cv::Mat mask(2, 3, CV_8UC1, cv::Scalar(0));
  MaskCloudSplitter splitter;
  std::vector<std::uint8_t> obstacle;
  splitter.split(mask, cloud.view(), &obstacle, nullptr);
  const auto out = unpackXyz(obstacle);
  ASSERT_EQ(out.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(out[i].x, float(i % 3));
    EXPECT_EQ(out[i].y, float(i / 3));
    EXPECT_EQ(out[i].z, 1.f);
  }
}

TEST(MaskCloudSplitter, RejectsUnrelatedSizesAndUnorganizedClouds) {
  CloudBuilder cloud(424, 240);
  cloud.fill(pixelPoints(424, 240));
  MaskCloudSplitter splitter;
  std::vector<std::uint8_t> out;
  EXPECT_THROW(splitter.split(cv::Mat(480, 640, CV_8UC1, cv::Scalar(0)), cloud.view(), &out, nullptr),
               std::invalid_argument);
  EXPECT_THROW(splitter.split(cv::Mat(240, 848, CV_8UC1, cv::Scalar(0)), cloud.view(), &out, nullptr),
               std::invalid_argument);  // 2x in width, 1x in height
  EXPECT_THROW(splitter.split(cv::Mat(80, 212, CV_8UC1, cv::Scalar(0)), cloud.view(), &out, nullptr),
               std::invalid_argument);  // 1/2 in width, 1/3 in height
  EXPECT_NO_THROW(splitter.split(cv::Mat(120, 212, CV_8UC1, cv::Scalar(0)), cloud.view(), &out, nullptr));
  EXPECT_NO_THROW(splitter.split(cv::Mat(480, 848, CV_8UC1, cv::Scalar(0)), cloud.view(), &out, nullptr));

  CloudBuilder flat(100, 1);
  flat.fill(pixelPoints(100, 1));
  try {
    splitter.split(cv::Mat(1, 100, CV_8UC1, cv::Scalar(0)), flat.view(), &out, nullptr);
    FAIL() << "an unorganized cloud must be rejected";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unorganized"), std::string::npos) << e.what();
  }
}
