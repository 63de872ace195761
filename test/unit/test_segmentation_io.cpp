#include <gtest/gtest.h>

#include "footpath_nav/perception/segmentation_io.h"

using namespace footpath_nav;

namespace {

float at(const cv::Mat& blob, int c, int y, int x) {
  const int idx[4] = {0, c, y, x};
  return blob.at<float>(idx);
}

float normalised(int value, int channel, const Normalisation& n = Normalisation{}) {
  return (value / 255.f - n.mean[channel]) / n.std[channel];
}

cv::Mat scores(int channels, int h, int w) {
  const int sizes[4] = {1, channels, h, w};
  return cv::Mat(4, sizes, CV_32F, cv::Scalar(0));
}

float& score(cv::Mat& s, int c, int y, int x) {
  const int idx[4] = {0, c, y, x};
  return s.at<float>(idx);
}

}  // namespace

TEST(MakeInputBlob, NormalisesRgbIntoPlanes) {
  cv::Mat img(2, 3, CV_8UC3, cv::Scalar(10, 20, 30));  // R=10 G=20 B=30 in RGB order
  img.at<cv::Vec3b>(1, 2) = cv::Vec3b(200, 100, 0);
  cv::Mat blob;
  makeInputBlob(img, PixelOrder::RGB, cv::Size(3, 2), Normalisation{}, blob);
  ASSERT_EQ(blob.dims, 4);
  EXPECT_EQ(blob.size[0], 1);
  EXPECT_EQ(blob.size[1], 3);
  EXPECT_EQ(blob.size[2], 2);  // H
  EXPECT_EQ(blob.size[3], 3);  // W
  EXPECT_NEAR(at(blob, 0, 0, 0), normalised(10, 0), 1e-5);
  EXPECT_NEAR(at(blob, 1, 0, 0), normalised(20, 1), 1e-5);
  EXPECT_NEAR(at(blob, 2, 0, 0), normalised(30, 2), 1e-5);
  EXPECT_NEAR(at(blob, 0, 1, 2), normalised(200, 0), 1e-5);
  EXPECT_NEAR(at(blob, 1, 1, 2), normalised(100, 1), 1e-5);
  EXPECT_NEAR(at(blob, 2, 1, 2), normalised(0, 2), 1e-5);
}

TEST(MakeInputBlob, ChannelOrdersAllGiveTheSameRgbBlob) {
  const cv::Vec3b rgb(200, 100, 50);
  cv::Mat as_rgb(4, 4, CV_8UC3, cv::Scalar(rgb[0], rgb[1], rgb[2]));
  cv::Mat as_bgr(4, 4, CV_8UC3, cv::Scalar(rgb[2], rgb[1], rgb[0]));
  cv::Mat as_rgba(4, 4, CV_8UC4, cv::Scalar(rgb[0], rgb[1], rgb[2], 7));
  cv::Mat as_bgra(4, 4, CV_8UC4, cv::Scalar(rgb[2], rgb[1], rgb[0], 255));
  cv::Mat a, b, c, d;
  makeInputBlob(as_rgb, PixelOrder::RGB, cv::Size(4, 4), Normalisation{}, a);
  makeInputBlob(as_bgr, PixelOrder::BGR, cv::Size(4, 4), Normalisation{}, b);
  makeInputBlob(as_rgba, PixelOrder::RGBA, cv::Size(4, 4), Normalisation{}, c);
  makeInputBlob(as_bgra, PixelOrder::BGRA, cv::Size(4, 4), Normalisation{}, d);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a, c, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a, d, cv::NORM_INF), 0.0);
  EXPECT_NEAR(at(a, 0, 3, 3), normalised(200, 0), 1e-5);
  EXPECT_NEAR(at(a, 2, 3, 3), normalised(50, 2), 1e-5);
}

TEST(MakeInputBlob, ResizesToTheNetworkInputAndUsesCustomNormalisation) {
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
  img(cv::Rect(0, 0, 320, 480)).setTo(cv::Scalar(255, 255, 255));  // left half white
  Normalisation n;
  n.mean = {{0.5f, 0.5f, 0.5f}};
  n.std = {{0.5f, 0.5f, 0.5f}};
  cv::Mat blob;
  makeInputBlob(img, PixelOrder::RGB, cv::Size(320, 256), n, blob);
  EXPECT_EQ(blob.size[2], 256);
  EXPECT_EQ(blob.size[3], 320);
  EXPECT_NEAR(at(blob, 0, 100, 10), 1.0, 1e-5);  // white -> (1 - .5) / .5
  EXPECT_NEAR(at(blob, 1, 100, 300), -1.0, 1e-5);  // black -> -1
}

TEST(MakeInputBlob, RejectsImagesThatDoNotMatchTheOrder) {
  cv::Mat blob;
  EXPECT_THROW(makeInputBlob(cv::Mat(4, 4, CV_8UC1), PixelOrder::RGB, cv::Size(4, 4), Normalisation{}, blob),
               std::invalid_argument);
  EXPECT_THROW(makeInputBlob(cv::Mat(4, 4, CV_8UC3), PixelOrder::RGBA, cv::Size(4, 4), Normalisation{}, blob),
               std::invalid_argument);
  EXPECT_THROW(makeInputBlob(cv::Mat(4, 4, CV_16UC3), PixelOrder::RGB, cv::Size(4, 4), Normalisation{}, blob),
               std::invalid_argument);
}

TEST(ScoresToMask, TwoChannelSoftmaxWithThreshold) {
  cv::Mat s = scores(2, 1, 3);
  score(s, 1, 0, 0) = 3.f;  // P(footpath) = 0.95
  score(s, 1, 0, 1) = 1.386f;  // P = 0.80
  score(s, 0, 0, 2) = 2.f;  // P = 0.12
  cv::Mat mask;
  scoresToMask(s, MaskRule{1, 0.5f}, cv::Size(3, 1), mask);
  ASSERT_EQ(mask.type(), CV_8UC1);
  EXPECT_EQ(mask.at<std::uint8_t>(0, 0), 255);
  EXPECT_EQ(mask.at<std::uint8_t>(0, 1), 255);
  EXPECT_EQ(mask.at<std::uint8_t>(0, 2), 0);
  scoresToMask(s, MaskRule{1, 0.9f}, cv::Size(3, 1), mask);
  EXPECT_EQ(mask.at<std::uint8_t>(0, 0), 255);
  EXPECT_EQ(mask.at<std::uint8_t>(0, 1), 0);
  // Footpath as channel 0 instead: only the third pixel.
  scoresToMask(s, MaskRule{0, 0.5f}, cv::Size(3, 1), mask);
  EXPECT_EQ(mask.at<std::uint8_t>(0, 0), 0);
  EXPECT_EQ(mask.at<std::uint8_t>(0, 2), 255);
}

TEST(ScoresToMask, ManyClassesUseTheFootpathProbability) {
  // Argmax would say class 0 here (2.0 > 1.9), but P(class 2) = 0.45 >= 0.4.
  cv::Mat s = scores(3, 1, 1);
  score(s, 0, 0, 0) = 2.0f;
  score(s, 1, 0, 0) = -1.f;
  score(s, 2, 0, 0) = 1.9f;
  cv::Mat mask;
  scoresToMask(s, MaskRule{2, 0.4f}, cv::Size(1, 1), mask);
  EXPECT_EQ(mask.at<std::uint8_t>(0, 0), 255);
  scoresToMask(s, MaskRule{2, 0.5f}, cv::Size(1, 1), mask);
  EXPECT_EQ(mask.at<std::uint8_t>(0, 0), 0);
}

TEST(ScoresToMask, OneChannelUsesSigmoid) {
  cv::Mat s = scores(1, 1, 3);
  score(s, 0, 0, 0) = 0.f;  // 0.5
  score(s, 0, 0, 1) = 0.3f;  // 0.574
  score(s, 0, 0, 2) = -0.1f;
  cv::Mat mask;
  scoresToMask(s, MaskRule{0, 0.5f}, cv::Size(3, 1), mask);
  EXPECT_EQ(mask.at<std::uint8_t>(0, 0), 255);
  EXPECT_EQ(mask.at<std::uint8_t>(0, 1), 255);
  EXPECT_EQ(mask.at<std::uint8_t>(0, 2), 0);
  scoresToMask(s, MaskRule{0, 0.6f}, cv::Size(3, 1), mask);
  EXPECT_EQ(mask.at<std::uint8_t>(0, 1), 0);
  EXPECT_THROW(scoresToMask(s, MaskRule{1, 0.5f}, cv::Size(3, 1), mask), std::invalid_argument);
}

TEST(ScoresToMask, ResizesToTheImageAndWritesInPlace) {
  // Network output 2x4, left half footpath; image 8x16.
  cv::Mat s = scores(2, 2, 4);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) score(s, 1, y, x) = x < 2 ? 5.f : -5.f;
  std::vector<std::uint8_t> buffer(16 * 8, 7);
  cv::Mat mask(8, 16, CV_8UC1, buffer.data());
  scoresToMask(s, MaskRule{1, 0.5f}, cv::Size(16, 8), mask);
  EXPECT_EQ(mask.data, buffer.data()) << "the mask must be written into the given buffer";
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x) {
      const std::uint8_t v = buffer[y * 16 + x];
      ASSERT_TRUE(v == 0 || v == 255);
      if (x < 7) { EXPECT_EQ(v, 255) << x; }
      if (x > 8) { EXPECT_EQ(v, 0) << x; }
    }
}

TEST(ScoresToMask, RejectsBadThresholdAndShapes) {
  cv::Mat mask;
  EXPECT_THROW(scoresToMask(scores(2, 2, 2), MaskRule{1, 0.f}, cv::Size(2, 2), mask), std::invalid_argument);
  EXPECT_THROW(scoresToMask(scores(2, 2, 2), MaskRule{1, 1.f}, cv::Size(2, 2), mask), std::invalid_argument);
  EXPECT_THROW(scoresToMask(cv::Mat(2, 2, CV_32F), MaskRule{}, cv::Size(2, 2), mask), std::invalid_argument);
}
