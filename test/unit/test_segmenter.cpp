#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "footpath_nav/perception/onnx_input_shape.h"
#include "footpath_nav/perception/segmenter.h"

using namespace footpath_nav;

namespace {

const std::string kModels = std::string(FOOTPATH_NAV_SOURCE_DIR) + "/models/test/";

SegmenterConfig configFor(const std::string& file) {
  SegmenterConfig c;
  c.model = kModels + file;
  c.input_width = 320;
  c.input_height = 256;
  return c;
}

// Grey pavement in the middle third, green grass either side, a red box: what the test model
// (a fixed conv net scoring low saturation as footpath) must split.
cv::Mat pavementBetweenGrass(int w, int h) {
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(60, 130, 50));  // RGB grass
  img(cv::Rect(w / 3, 0, w / 3, h)).setTo(cv::Scalar(135, 135, 130));
  img(cv::Rect(w / 2, h / 2, w / 12, h / 8)).setTo(cv::Scalar(150, 70, 40));
  return img;
}

std::string errorOf(const SegmenterConfig& c) {
  try {
    Segmenter s(c);
  } catch (const std::exception& e) { return e.what(); }
  return "";
}

}  // namespace

TEST(Segmenter, SegmentsPavementAtTheImageSize) {
  Segmenter seg(configFor("grey_vs_green.onnx"));
  EXPECT_EQ(seg.outputChannels(), 2);
  for (const cv::Size size : {cv::Size(640, 480), cv::Size(424, 240)}) {
    const cv::Mat img = pavementBetweenGrass(size.width, size.height);
    cv::Mat mask;
    seg.segment(img, PixelOrder::RGB, mask);
    ASSERT_EQ(mask.size(), size);
    ASSERT_EQ(mask.type(), CV_8UC1);
    const int w = size.width, h = size.height;
    EXPECT_EQ(mask.at<std::uint8_t>(h / 4, w / 2), 255) << "pavement";
    EXPECT_EQ(mask.at<std::uint8_t>(h / 4, w / 8), 0) << "grass";
    EXPECT_EQ(mask.at<std::uint8_t>(h / 4, 7 * w / 8), 0) << "grass";
    EXPECT_EQ(mask.at<std::uint8_t>(h / 2 + h / 16, w / 2 + w / 24), 0) << "box";
    // Nearly all of the pavement third is footpath, nearly none of the rest.
    const double path = cv::mean(mask(cv::Rect(w / 3 + 4, 0, w / 3 - 8, h / 2 - 4)))[0] / 255.0;
    const double grass = cv::mean(mask(cv::Rect(0, 0, w / 3 - 4, h)))[0] / 255.0;
    EXPECT_GT(path, 0.99);
    EXPECT_LT(grass, 0.01);
  }
}

TEST(Segmenter, BgrInputGivesTheSameMask) {
  Segmenter seg(configFor("grey_vs_green.onnx"));
  const cv::Mat rgb = pavementBetweenGrass(424, 240);
  cv::Mat bgr, a, b;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  seg.segment(rgb, PixelOrder::RGB, a);
  seg.segment(bgr, PixelOrder::BGR, b);
  EXPECT_EQ(cv::countNonZero(a != b), 0);
}

TEST(Segmenter, OneChannelSigmoidModel) {
  SegmenterConfig c = configFor("grey_vs_green_sigmoid.onnx");
  c.rule.footpath_class = 0;
  Segmenter seg(c);
  EXPECT_EQ(seg.outputChannels(), 1);
  cv::Mat mask;
  seg.segment(pavementBetweenGrass(424, 240), PixelOrder::RGB, mask);
  EXPECT_EQ(mask.at<std::uint8_t>(60, 212), 255);
  EXPECT_EQ(mask.at<std::uint8_t>(60, 20), 0);
}

TEST(Segmenter, ConfigErrorsNameTheProblem) {
  EXPECT_NE(errorOf(configFor("does_not_exist.onnx")).find("cannot be read"), std::string::npos);
  EXPECT_NE(errorOf(configFor("corrupt.onnx")).find("cannot load ONNX model"), std::string::npos);
  EXPECT_NE(errorOf(configFor("flat_output.onnx")).find("must output 1xCxHxW"), std::string::npos);
  SegmenterConfig c = configFor("grey_vs_green.onnx");
  c.rule.footpath_class = 2;
  EXPECT_NE(errorOf(c).find("does not fit"), std::string::npos) << errorOf(c);
  c = configFor("grey_vs_green_sigmoid.onnx");
  c.rule.footpath_class = 1;
  EXPECT_NE(errorOf(c).find("does not fit"), std::string::npos);
  c = configFor("grey_vs_green.onnx");
  c.input_width = 300;
  EXPECT_NE(errorOf(c).find("divisible by 32"), std::string::npos);
  c = configFor("grey_vs_green.onnx");
  c.input_width = 256, c.input_height = 320;  // divisible by 32, runs in OpenCV, not the export's size
  EXPECT_NE(errorOf(c).find("was exported for a 320x256 input, not 256x320: set input_width:=320 input_height:=256"),
            std::string::npos)
      << errorOf(c);
  c = configFor("grey_vs_green.onnx");
  c.rule.threshold = 1.5f;
  EXPECT_NE(errorOf(c).find("threshold"), std::string::npos);
  c = configFor("grey_vs_green.onnx");
  c.backend = "tensorrt";
  EXPECT_NE(errorOf(c).find("unknown OpenCV DNN backend 'tensorrt'"), std::string::npos);
  c = configFor("grey_vs_green.onnx");
  c.target = "gpu";
  EXPECT_NE(errorOf(c).find("use one of:"), std::string::npos);
}

TEST(OnnxInputShape, ReadsTheExportedInputShape) {
  EXPECT_EQ(onnxInputShape((kModels + "grey_vs_green.onnx")), (std::vector<std::int64_t>{1, 3, 256, 320}));
  EXPECT_TRUE(onnxInputShape((kModels + "corrupt.onnx")).empty());
  EXPECT_THROW(onnxInputShape((kModels + "does_not_exist.onnx")), std::runtime_error);
}

TEST(Segmenter, CudaWithoutACudaBuildFailsAtStart) {
  if (!cv::dnn::getAvailableTargets(cv::dnn::DNN_BACKEND_CUDA).empty())
    GTEST_SKIP() << "this OpenCV has CUDA; the cuda backend is expected to work";
  SegmenterConfig c = configFor("grey_vs_green.onnx");
  c.backend = "cuda";
  c.target = "cuda_fp16";
  EXPECT_NE(errorOf(c).find("not available in this OpenCV build"), std::string::npos) << errorOf(c);
}
