// perception_bench: times each stage of our perception path (segmentation pre/inference/post,
// mask -> cloud, cloud -> scan) on synthetic frames, against a straightforward PCL path doing the
// same mask -> cloud -> scan work in the same run, and checks that both paths agree before
// reporting. Exits non-zero if they do not, so the ratio never compares different work.
//
// Scene (as src/footpath_nav/footpath_scene.py, at any frame size): D435-like colour camera, HFOV 69.4 deg,
// 0.5 m above a ground plane, pitched down 20 deg; points in the optical frame, NaN above the
// horizon or beyond 10 m. The mask marks the middle half of the columns as footpath, so about
// half the valid points are obstacles.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <boost/make_shared.hpp>
#include <opencv2/core.hpp>
#include <pcl/common/transforms.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl_conversions/pcl_conversions.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>

#include "footpath_nav/perception/ground_seam_bridge.h"
#include "footpath_nav/perception/mask_cloud_splitter.h"
#include "footpath_nav/perception/onnx_input_shape.h"
#include "footpath_nav/perception/scan_flattener.h"
#include "footpath_nav/perception/segmenter.h"
#include "footpath_nav/ros/point_cloud2_view.h"

using namespace footpath_nav;

namespace {

constexpr double kHfovDeg = 69.4, kPitchDeg = 20.0, kMaxDepth = 10.0;
const char* const kStandInModel = FOOTPATH_NAV_SOURCE_DIR "/models/test/grey_vs_green.onnx";
struct ShippedModel {
  const char* label;
  const char* path;
};
const ShippedModel kShippedModels[] = {{"outdoor", FOOTPATH_NAV_SOURCE_DIR "/models/footpath_outdoor.onnx"},
                                       {"indoor", FOOTPATH_NAV_SOURCE_DIR "/models/footpath_indoor.onnx"}};
constexpr double kSegmentationGoalMs = 60.0;  // the goal: per frame, OpenCV DNN, 2 threads

// ------------------------------------------------------------------------------------------------
// Timing

// Median of `reps` timed calls after `warmup` untimed ones: the machine is shared and noisy.
struct Stat {
  double median_ms = 0, min_ms = 0;
};

Stat summarize(std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  return {ms[ms.size() / 2], ms.front()};
}

double timeOnce(const std::function<void()>& fn) {
  const auto t0 = std::chrono::steady_clock::now();
  fn();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

Stat timeIt(const std::function<void()>& fn, int reps, int warmup = 10) {
  for (int i = 0; i < warmup; ++i) fn();
  std::vector<double> ms;
  ms.reserve(reps);
  for (int i = 0; i < reps; ++i) ms.push_back(timeOnce(fn));
  return summarize(ms);
}

// ------------------------------------------------------------------------------------------------
// Synthetic frame

// base_link <- camera_color_optical_frame, as footpath_scene.py's base_T_optical().
Eigen::Isometry3f baseFromOptical() {
  Eigen::Isometry3f t = Eigen::Isometry3f::Identity();
  t.translate(Eigen::Vector3f(0.2f, 0.f, 0.5f));
  t.rotate(Eigen::AngleAxisf(float(kPitchDeg * M_PI / 180.0), Eigen::Vector3f::UnitY()));
  // Optical frame: z forward, x right, y down (RPY -pi/2, 0, -pi/2).
  t.rotate(Eigen::AngleAxisf(float(-M_PI / 2), Eigen::Vector3f::UnitZ()));
  t.rotate(Eigen::AngleAxisf(float(-M_PI / 2), Eigen::Vector3f::UnitX()));
  return t;
}

struct Frame {
  int width = 0, height = 0;
  sensor_msgs::PointCloud2 cloud;  // organized, PCL PointXYZRGB layout, optical frame
  cv::Mat rgb;  // CV_8UC3 RGB, what the segmenter sees
  cv::Mat mask;  // CV_8UC1, 255 = footpath
  std::size_t valid = 0;
};

std::uint32_t packRgb(int r, int g, int b) { return std::uint32_t(r) << 16 | std::uint32_t(g) << 8 | std::uint32_t(b); }

Frame makeFrame(int width, int height) {
  Frame f;
  f.width = width, f.height = height;
  const double fx = (width / 2.0) / std::tan(kHfovDeg / 2.0 * M_PI / 180.0), fy = fx;
  const double cx = (width - 1) / 2.0, cy = (height - 1) / 2.0;
  const Eigen::Isometry3d base_t_opt = baseFromOptical().cast<double>();

  sensor_msgs::PointCloud2& c = f.cloud;
  c.header.frame_id = "camera_color_optical_frame";
  c.width = width, c.height = height;
  c.point_step = 32;  // sizeof(pcl::PointXYZRGB)
  c.row_step = c.point_step * width;
  c.is_bigendian = false;
  c.is_dense = false;
  const char* names[4] = {"x", "y", "z", "rgb"};
  const std::uint32_t offsets[4] = {0, 4, 8, 16};
  c.fields.resize(4);
  for (int i = 0; i < 4; ++i) {
    c.fields[i].name = names[i];
    c.fields[i].offset = offsets[i];
    c.fields[i].datatype = sensor_msgs::PointField::FLOAT32;
    c.fields[i].count = 1;
  }
  c.data.assign(std::size_t(c.row_step) * height, 0);

  f.rgb.create(height, width, CV_8UC3);
  f.mask.create(height, width, CV_8UC1);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const bool footpath = u >= width / 4 && u < 3 * width / 4;
      const Eigen::Vector3d ray((u - cx) / fx, (v - cy) / fy, 1.0);  // optical, z = 1
      const Eigen::Vector3d d = base_t_opt.linear() * ray;
      // Ground hit: origin.z + t * d.z = 0; t is also the optical depth z.
      const double t = d.z() < 0 ? -base_t_opt.translation().z() / d.z() : -1.0;
      const bool hit = t > 0;
      Eigen::Vector3f p(nan, nan, nan);
      if (hit && (ray * t).norm() <= kMaxDepth) {
        p = (ray * t).cast<float>();
        ++f.valid;
      }
      const std::uint32_t rgb = !hit       ? packRgb(140, 175, 225)
                                : footpath ? packRgb(135, 135, 130)
                                           : packRgb(60, 130, 50);
      std::uint8_t* pt = &c.data[std::size_t(v) * c.row_step + std::size_t(u) * c.point_step];
      std::memcpy(pt + 0, &p.x(), 4);
      std::memcpy(pt + 4, &p.y(), 4);
      std::memcpy(pt + 8, &p.z(), 4);
      std::memcpy(pt + 16, &rgb, 4);
      f.rgb.at<cv::Vec3b>(v, u) = cv::Vec3b(rgb >> 16 & 0xff, rgb >> 8 & 0xff, rgb & 0xff);
      f.mask.at<std::uint8_t>(v, u) = footpath ? 255 : 0;
    }
  }
  return f;
}

// As the launch file configures CloudToScan (config/cloud_to_scan.yaml + heights).
ScanConfig scanConfig() {
  ScanConfig c;
  c.angle_min = -0.8;
  c.angle_max = 0.8;
  c.angle_increment = 0.00872664626;
  c.range_min = 0.1;
  c.range_max = 8.0;
  c.min_height = -0.2;
  c.max_height = 1.0;
  c.use_inf = true;
  return c;
}

// ------------------------------------------------------------------------------------------------
// Our path, as the MaskToCloud and CloudToScan nodelets run it (their callbacks minus publish).

struct OurPath {
  MaskCloudSplitter splitter;  // a nodelet member: its LUTs persist across frames
  ScanFlattener flattener{scanConfig()};
  Eigen::Isometry3f to_base = baseFromOptical();
  // MaskToCloud's bridge_ground_seams, on by default: the floor z = 0 of base_link in the cloud's
  // frame, its default seam_ground_tolerance, seam_max_depth and seam_min_width.
  std::optional<GroundSeamBridge> bridge{
      std::in_place, to_base.linear().transpose() * Eigen::Vector3f::UnitZ(), -to_base.translation().z(), 0.06f, 0.5f,
      1.0f};

  boost::shared_ptr<sensor_msgs::PointCloud2> obstacle, footpath;
  boost::shared_ptr<sensor_msgs::LaserScan> scan;
  MaskCloudSplitter::Counts counts;

  void maskToCloud(const cv::Mat& mask, const sensor_msgs::PointCloud2& cloud) {
    // Fresh messages per frame, as the nodelet must (published messages are shared, immutable).
    obstacle = boost::make_shared<sensor_msgs::PointCloud2>();
    footpath = boost::make_shared<sensor_msgs::PointCloud2>();
    const PointCloudView view = viewOf(cloud);
    counts = splitter.split(mask, view, &obstacle->data, &footpath->data, nullptr, bridge ? &*bridge : nullptr);
    obstacle->header = footpath->header = cloud.header;
    describeXyzCloud(*obstacle);
    describeXyzCloud(*footpath);
  }

  void cloudToScan() {
    scan = boost::make_shared<sensor_msgs::LaserScan>();
    scan->header = obstacle->header;
    scan->header.frame_id = "base_link";
    flattener.flatten(viewOf(*obstacle), to_base, scan->ranges);
  }
};

// ------------------------------------------------------------------------------------------------
// Straightforward PCL path: what a PCL-based mask filter node + pointcloud_to_laserscan would do.

struct PclPath {
  ScanConfig config = scanConfig();
  std::size_t beams = ScanFlattener(config).beamCount();
  Eigen::Affine3f to_base{baseFromOptical().matrix()};

  sensor_msgs::PointCloud2 obstacle_msg;
  std::vector<float> ranges;

  void run(const cv::Mat& mask, const sensor_msgs::PointCloud2& cloud_msg) {
    // Mask filter node: deserialize, select background points, serialize to publish.
    pcl::PointCloud<pcl::PointXYZRGB> cloud;
    pcl::fromROSMsg(cloud_msg, cloud);
    pcl::PointCloud<pcl::PointXYZ> obstacle;
    for (int v = 0; v < int(cloud.height); ++v) {
      const std::uint8_t* m = mask.ptr<std::uint8_t>(v);
      for (int u = 0; u < int(cloud.width); ++u) {
        const pcl::PointXYZRGB& p = cloud.at(u, v);
        if (m[u] != 0 || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
        obstacle.push_back(pcl::PointXYZ(p.x, p.y, p.z));
      }
    }
    obstacle.is_dense = true;
    pcl::toROSMsg(obstacle, obstacle_msg);
    obstacle_msg.header = cloud_msg.header;

    // Scan node: deserialize, transform the whole cloud, bin by atan2.
    pcl::PointCloud<pcl::PointXYZ> in, base;
    pcl::fromROSMsg(obstacle_msg, in);
    pcl::transformPointCloud(in, base, to_base);
    ranges.assign(beams, std::numeric_limits<float>::infinity());
    for (const pcl::PointXYZ& p : base.points) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
      if (p.z < config.min_height || p.z > config.max_height) continue;
      const double range = std::hypot(p.x, p.y);
      if (range < config.range_min || range > config.range_max) continue;
      const double angle = std::atan2(p.y, p.x);
      // Beams centred on their angle (lround, as ScanFlattener), not pointcloud_to_laserscan's
      // truncation, so both paths bin points alike and the ranges can be compared beam by beam.
      if (angle < config.angle_min - 1e-6 || angle > config.angle_max + 1e-6) continue;
      const long i = std::min(long(beams) - 1, std::lround((angle - config.angle_min) / config.angle_increment));
      if (range < ranges[i]) ranges[i] = float(range);
    }
  }
};

// ------------------------------------------------------------------------------------------------

// Returns an empty string when both paths did the same work, else what differs.
std::string disagreement(const OurPath& ours, const PclPath& pcl) {
  char buf[256];
  const std::size_t ours_n = ours.obstacle->width, pcl_n = pcl.obstacle_msg.width * pcl.obstacle_msg.height;
  if (ours_n != pcl_n || ours.counts.obstacle != ours_n) {
    std::snprintf(buf, sizeof buf, "obstacle points: ours %zu (counted %zu), PCL %zu", ours_n, ours.counts.obstacle,
                  pcl_n);
    return buf;
  }
  const std::vector<float>& a = ours.scan->ranges;
  const std::vector<float>& b = pcl.ranges;
  if (a.size() != b.size()) {
    std::snprintf(buf, sizeof buf, "beam count: ours %zu, PCL %zu", a.size(), b.size());
    return buf;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    const bool fa = std::isfinite(a[i]), fb = std::isfinite(b[i]);
    if (fa != fb || (fa && std::fabs(a[i] - b[i]) > 1e-3f)) {
      std::snprintf(buf, sizeof buf, "beam %zu: ours %.6f, PCL %.6f", i, a[i], b[i]);
      return buf;
    }
  }
  return "";
}

std::size_t finiteBeams(const std::vector<float>& r) {
  return std::size_t(std::count_if(r.begin(), r.end(), [](float x) { return std::isfinite(x); }));
}

void row(const char* name, const Stat& s, const char* note = "") {
  std::printf("  %-34s %9.3f %9.3f  %s\n", name, s.median_ms, s.min_ms, note);
}

bool benchFrame(int width, int height, Segmenter& seg, int reps) {
  Frame f = makeFrame(width, height);
  OurPath ours;
  PclPath pcl;

  // Same work first, or the ratio means nothing.
  ours.maskToCloud(f.mask, f.cloud);
  ours.cloudToScan();
  pcl.run(f.mask, f.cloud);
  const std::string diff = disagreement(ours, pcl);

  std::printf(
      "\n%dx%d: cloud %.1f MB (%u B/point), %zu valid points, %zu obstacle / %zu footpath, "
      "scan %zu beams (%zu finite)\n",
      width, height, f.cloud.data.size() / 1e6, f.cloud.point_step, f.valid, ours.counts.obstacle, ours.counts.footpath,
      ours.scan->ranges.size(), finiteBeams(ours.scan->ranges));
  if (!diff.empty()) {
    std::fprintf(stderr, "FAIL %dx%d: our path and the PCL path disagree: %s\n", width, height, diff.c_str());
    return false;
  }
  std::printf("  agreement check: PASS (same obstacle points, ranges within 1e-3 m, same inf beams)\n");
  std::printf("  %-34s %9s %9s\n", "stage", "median ms", "min ms");

  // Segmentation stages. Pre/post are our single-threaded code; inference gets 2 threads.
  cv::setNumThreads(1);
  cv::Mat blob, scores, mask;
  row("preprocess (rgb8 -> 320x256 blob)", timeIt([&] { seg.preprocess(f.rgb, PixelOrder::RGB, blob); }, reps));
  cv::setNumThreads(2);
  row("inference (stand-in model, 2 thr)", timeIt([&] { scores = seg.infer(blob); }, std::max(20, reps / 2)),
      "grey_vs_green.onnx; the U-Nets: below");
  cv::setNumThreads(1);
  row("postprocess (scores -> mask)", timeIt([&] { seg.postprocess(scores, f.rgb.size(), mask); }, reps));

  // Mask -> cloud -> scan, ours stage by stage, then ours and PCL interleaved so both see the
  // same machine load.
  const Stat split = timeIt([&] { ours.maskToCloud(f.mask, f.cloud); }, reps);
  OurPath plain;  // the same split without MaskToCloud's seam bridge (its column pass + components)
  plain.bridge.reset();
  const Stat split_plain = timeIt([&] { plain.maskToCloud(f.mask, f.cloud); }, reps);
  const Stat flatten = timeIt([&] { ours.cloudToScan(); }, reps);
  std::vector<double> ours_ms, pcl_ms;
  for (int i = 0; i < 5; ++i) ours.maskToCloud(f.mask, f.cloud), ours.cloudToScan(), pcl.run(f.mask, f.cloud);
  for (int i = 0; i < reps; ++i) {
    ours_ms.push_back(timeOnce([&] {
      ours.maskToCloud(f.mask, f.cloud);
      ours.cloudToScan();
    }));
    pcl_ms.push_back(timeOnce([&] { pcl.run(f.mask, f.cloud); }));
  }
  const Stat total = summarize(ours_ms), baseline = summarize(pcl_ms);

  // Reading the cloud once: a lower bound for anything that touches every point.
  std::vector<std::uint8_t> copy(f.cloud.data.size(), 1);
  const Stat memcpy_stat = timeIt([&] { std::memcpy(copy.data(), f.cloud.data.data(), copy.size()); }, reps);

  char note[128];
  std::snprintf(note, sizeof note, "bridge_ground_seams on: %zu px bridged", ours.counts.bridged);
  row("mask -> cloud (split, both outputs)", split, note);
  std::snprintf(note, sizeof note, "the bridge costs %.2fx", split.median_ms / split_plain.median_ms);
  row("  ... without the seam bridge", split_plain, note);
  row("cloud -> scan (flatten)", flatten);
  std::snprintf(note, sizeof note, "goal < 3 ms at 640x480: %s", total.median_ms < 3.0 ? "met" : "MISSED");
  row("total mask -> cloud -> scan (ours)", total, width == 640 ? note : "");
  row("PCL baseline mask -> cloud -> scan", baseline);
  std::snprintf(note, sizeof note, "%.1f MB", copy.size() / 1e6);
  row("memcpy of the cloud buffer", memcpy_stat, note);
  std::printf("  ratios: PCL / ours = %.1fx;  ours / memcpy = %.1fx;  PCL / memcpy = %.1fx\n",
              baseline.median_ms / total.median_ms, total.median_ms / memcpy_stat.median_ms,
              baseline.median_ms / memcpy_stat.median_ms);

  // The timed runs must still have done the checked work.
  const std::string after = disagreement(ours, pcl);
  if (!after.empty()) {
    std::fprintf(stderr, "FAIL %dx%d after timing: %s\n", width, height, after.c_str());
    return false;
  }
  return true;
}

// The shipped U-Nets at their export size on the camera's 424x240 frame, as the Segmentation
// nodelet runs them (OpenCV's 2 threads for the whole of segment()). The baseline (smp's default
// decoder at 256x320) is timed side by side in `make seg-bench`, which needs PyTorch to build it.
bool benchShippedModels(int reps) {
  const Frame f = makeFrame(424, 240);
  std::printf("\nshipped U-Nets (ResNet18 encoder), 424x240 rgb8 frame, OpenCV DNN, 2 threads\n");
  std::printf("  %-34s %9s %9s\n", "stage", "median ms", "min ms");
  bool ok = true;
  for (const ShippedModel& model : kShippedModels) {
    const char* const path = model.path;
    try {
      const std::vector<std::int64_t> shape = onnxInputShape(path);
      if (shape.size() != 4 || shape[2] <= 0 || shape[3] <= 0) throw std::runtime_error("no fixed NCHW input shape");
      SegmenterConfig config;
      config.model = path;
      config.input_height = int(shape[2]);
      config.input_width = int(shape[3]);
      config.threads = 2;
      Segmenter seg(config);
      cv::Mat blob, scores, mask;
      seg.preprocess(f.rgb, PixelOrder::RGB, blob);
      const Stat infer = timeIt([&] { scores = seg.infer(blob); }, reps, 3);
      const Stat whole = timeIt([&] { seg.segment(f.rgb, PixelOrder::RGB, mask); }, reps, 3);
      const std::string name = model.label;
      char label[96], note[96];
      std::snprintf(label, sizeof label, "%s %dx%d: forward only", name.c_str(), config.input_width,
                    config.input_height);
      row(label, infer);
      std::snprintf(label, sizeof label, "%s: segment() (pre+net+post)", name.c_str());
      std::snprintf(note, sizeof note, "goal <= %.0f ms: %s", kSegmentationGoalMs,
                    whole.median_ms <= kSegmentationGoalMs ? "met" : "MISSED");
      row(label, whole, note);
      if (mask.size() != f.rgb.size()) throw std::runtime_error("mask is not the frame's size");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "FAIL %s: %s\n", path, e.what());
      ok = false;
    }
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(5, std::atoi(argv[1])) : 100;
  SegmenterConfig config;
  config.model = kStandInModel;
  config.input_width = 320;
  config.input_height = 256;
  config.threads = 2;
  try {
    Segmenter seg(config);
    std::printf("perception_bench: medians of %d runs after warm-up, one core for our code (OpenCV %s)\n", reps,
                CV_VERSION);
    std::printf("per-stage rows use the stand-in model %s; the shipped U-Nets follow\n", kStandInModel);
    bool ok = true;
    for (const cv::Size size : {cv::Size(640, 480), cv::Size(424, 240)})
      ok = benchFrame(size.width, size.height, seg, reps) && ok;
    ok = benchShippedModels(std::max(10, reps / 2)) && ok;
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "perception_bench: %s\n", e.what());
    return 2;
  }
}
