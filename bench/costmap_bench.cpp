// costmap_bench: times one full local-costmap update as the Costmap nodelet's update() runs it
// (gather the latest readings, roll the window to the robot, clear + mark, decay, inflate) for a
// 10 m x 10 m window at 0.05 m with one HDL-32E cloud and one camera footpath scan, against a
// straightforward costmap_2d-style update written here (a clearing ray for every point, no
// dedup; brute-force inflation around every lethal cell) in the same run. Both run in lock-step on
// the same readings and their master grids are compared after every update: the bench exits
// non-zero on any difference, so the ratio never compares different work.
//
// Goal: under 5 ms per update on one core. The process pins itself to one CPU before
// OpenCV starts its thread pool (so distanceTransform runs on that core too); `--all-cores` skips
// the pinning. `--fused` adds the camera's footpath points (clear_endpoints), as
// navigation.launch's fused mode: there rays with the same end cell can differ in whether they
// reach it (one cut at raytrace_range or the window's edge, one not), which a per-end-cell dedup
// must honour.
//
// Scene, in a "path frame" (x along the footpath, y left, z up; odom = a fixed yaw 0.4 rotation +
// (3.2, -1.7) translation of it): flat ground z = 0, building faces on the right at y = -3.5 and
// -3.0 (a side street between), a 1.2 m wall at y = +2.8 with a building behind it, far building
// faces ahead (30 m) and behind (-25 m), lamp posts, a pedestrian-sized box and a bench. The
// robot drives along x, 2 cm per update; the Velodyne is 0.4 m above base_link. Sources and
// inflation as config/costmap.yaml.
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "footpath_nav/costmap/cost_values.h"
#include "footpath_nav/costmap/costmap_grid.h"
#include "footpath_nav/costmap/footprint.h"
#include "footpath_nav/costmap/inflation_layer.h"
#include "footpath_nav/costmap/moving_obstacle_tracker.h"
#include "footpath_nav/costmap/obstacle_layer.h"

using namespace footpath_nav::costmap;

namespace {

// config/costmap.yaml
constexpr double kWidth = 10.0, kHeight = 10.0, kResolution = 0.05;
constexpr double kUpdatePeriod = 0.2;  // update_frequency 5 Hz
const char* const kFootprint = "[[-0.254, -0.215], [-0.254, 0.215], [0.254, 0.215], [0.254, -0.215]]";
constexpr double kFootprintPadding = 0.02;

// The robot: start pose in odom, step per update.
constexpr double kStartX = 3.2, kStartY = -1.7, kStartYaw = 0.4, kStep = 0.02;

// HDL-32E: 32 lasers from +10.67 to -30.67 deg, 0.166 deg azimuth steps, 0.4 m above base_link.
constexpr int kRings = 32, kAzimuthSteps = 2168;
constexpr float kLidarHeight = 0.4f, kLidarMaxRange = 70.f, kLidarDropRate = 0.01f, kLidarNoise = 0.01f;

// Camera footpath scan (CloudToScan output, in base_link's z = 0 plane): 184 beams, +-0.8 rad at
// 0.5 deg, 0.1 .. 8 m, lawn edges at y = +-0.75 m; +inf where no edge is within range_max.
constexpr int kScanBeams = 184;
constexpr float kScanAngleMin = -0.8f, kScanIncrement = float(0.5 * M_PI / 180.0);
constexpr float kScanRangeMin = 0.1f, kScanRangeMax = 8.f, kLawnEdge = 0.75f, kScanNoise = 0.02f;

// ------------------------------------------------------------------------------------------------
// Timing

using Clock = std::chrono::steady_clock;
double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

struct Stat {
  double median = 0, min = 0;
};
Stat summarize(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v.front()};
}
double median(std::vector<double> v) { return summarize(std::move(v)).median; }

// ------------------------------------------------------------------------------------------------
// Scene and sensors

struct Box {
  float x0, x1, y0, y1, z0, z1;
};
struct Pole {
  float x, y, r, h;
};

struct Scene {
  std::vector<Box> boxes;
  std::vector<Pole> poles;

  // Distance along the unit direction d from o to the first surface (ground if asked), or +inf.
  float cast(const Eigen::Vector3f& o, const Eigen::Vector3f& d, bool ground) const {
    float best = std::numeric_limits<float>::infinity();
    if (ground && d.z() < -1e-6f) best = -o.z() / d.z();
    for (const auto& b : boxes) {
      const float lo[3] = {b.x0, b.y0, b.z0}, hi[3] = {b.x1, b.y1, b.z1};
      float t0 = 0.f, t1 = best;
      bool hit = true;
      for (int a = 0; a < 3 && hit; ++a) {
        if (std::fabs(d[a]) < 1e-9f) {
          hit = o[a] >= lo[a] && o[a] <= hi[a];
          continue;
        }
        float ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta), t1 = std::min(t1, tb);
        hit = t0 <= t1;
      }
      if (hit && t0 > 0.f && t0 < best) best = t0;
    }
    for (const auto& p : poles) {
      const float ox = o.x() - p.x, oy = o.y() - p.y;
      const float a = d.x() * d.x() + d.y() * d.y(), b = 2.f * (ox * d.x() + oy * d.y());
      const float c = ox * ox + oy * oy - p.r * p.r, disc = b * b - 4.f * a * c;
      if (a < 1e-12f || disc < 0.f) continue;
      const float t = (-b - std::sqrt(disc)) / (2.f * a);
      const float z = o.z() + t * d.z();
      if (t > 0.f && t < best && z >= 0.f && z <= p.h) best = t;
    }
    return best;
  }
};

Scene makeScene() {
  Scene s;
  // Right side: a building face at y = -3.5 up to x = 6, a side street, another face at y = -3.0.
  s.boxes.push_back({-20.f, 6.f, -15.f, -3.5f, 0.f, 10.f});
  s.boxes.push_back({10.f, 40.f, -15.f, -3.0f, 0.f, 12.f});
  // Left: a 1.2 m garden wall at y = 2.8 .. 3.0, a building face behind it at y = 9.
  s.boxes.push_back({-10.f, 25.f, 2.8f, 3.0f, 0.f, 1.2f});
  s.boxes.push_back({-30.f, 50.f, 9.f, 20.f, 0.f, 15.f});
  // Far faces ahead and behind (well outside the window).
  s.boxes.push_back({30.f, 35.f, -30.f, 30.f, 0.f, 20.f});
  s.boxes.push_back({-30.f, -25.f, -30.f, 30.f, 0.f, 15.f});
  // A pedestrian (0.4 x 0.5 x 1.75 m) beside the path, a bench, a bin.
  s.boxes.push_back({2.8f, 3.2f, 0.9f, 1.4f, 0.f, 1.75f});
  s.boxes.push_back({5.0f, 6.5f, 1.9f, 2.4f, 0.f, 0.45f});
  s.boxes.push_back({1.0f, 1.4f, -2.2f, -1.8f, 0.f, 0.9f});
  // Lamp posts and a tree trunk.
  s.poles.push_back({1.5f, -1.4f, 0.06f, 4.f});
  s.poles.push_back({4.0f, 1.6f, 0.15f, 5.f});
  s.poles.push_back({7.0f, -1.5f, 0.06f, 4.f});
  s.poles.push_back({-2.0f, 1.5f, 0.06f, 4.f});
  return s;
}

Eigen::Isometry3f odomFromPath() {
  Eigen::Isometry3f t = Eigen::Isometry3f::Identity();
  t.translate(Eigen::Vector3f(float(kStartX), float(kStartY), 0.f));
  t.rotate(Eigen::AngleAxisf(float(kStartYaw), Eigen::Vector3f::UnitZ()));
  return t;
}

// base_link in odom after `step` updates.
Eigen::Isometry3f odomFromBase(int step) {
  Eigen::Isometry3f t = odomFromPath();
  t.translate(Eigen::Vector3f(float(kStep * step), 0.f, 0.f));
  return t;
}

// One HDL-32E revolution, as cloudToObservation delivers it: every return in odom, origin = the
// sensor. Azimuth-major order, as the driver packs firings. No return (nothing within 70 m) and a
// random 1 % weak returns are missing, as from a real Velodyne.
void velodyneObservation(const Scene& scene, int step, unsigned seed, Observation& obs) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uni(0.f, 1.f);
  std::normal_distribution<float> noise(0.f, kLidarNoise);
  const Eigen::Isometry3f odom_from_sensor = odomFromBase(step) * Eigen::Translation3f(0.f, 0.f, kLidarHeight);
  const Eigen::Isometry3f path_from_sensor = odomFromPath().inverse() * odom_from_sensor;
  const Eigen::Vector3f o = path_from_sensor.translation();
  obs.origin = odom_from_sensor.translation();
  obs.points.clear();
  obs.clear_only.clear();
  obs.points.reserve(std::size_t(kRings) * kAzimuthSteps);
  for (int j = 0; j < kAzimuthSteps; ++j) {
    const float az = float(2.0 * M_PI * j / kAzimuthSteps);
    for (int i = 0; i < kRings; ++i) {
      const float el = float((10.67 - i * (41.34 / 31.0)) * M_PI / 180.0);
      const Eigen::Vector3f d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      const float t = scene.cast(o, d, true);
      const float drop = uni(rng), n = noise(rng);
      if (!(t <= kLidarMaxRange) || drop < kLidarDropRate) continue;
      obs.points.push_back(odom_from_sensor * (d * (t + n)));
    }
  }
}

// The camera's footpath scan, in base_link, and its conversion as scanToObservation
// (src/nodelets/observations.cpp) does it with inf_is_valid: returns in range -> points,
// +inf or past range_max -> clear-only points at raytrace_range, NaN / too short -> dropped.
void scanObservation(int step, unsigned seed, double raytrace_range, Observation& obs) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.f, kScanNoise);
  std::vector<float> ranges(kScanBeams);
  for (int i = 0; i < kScanBeams; ++i) {
    const float a = kScanAngleMin + float(i) * kScanIncrement, s = std::fabs(std::sin(a));
    const float r = s > 1e-6f ? kLawnEdge / s + noise(rng) : std::numeric_limits<float>::infinity();
    ranges[i] = r <= kScanRangeMax ? r : std::numeric_limits<float>::infinity();
  }
  const Eigen::Isometry3f global_from_sensor = odomFromBase(step);
  obs.origin = global_from_sensor.translation();
  obs.points.clear();
  obs.clear_only.clear();
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const float r = ranges[i];
    const float a = kScanAngleMin + float(i) * kScanIncrement;
    const Eigen::Vector3f dir(std::cos(a), std::sin(a), 0.f);
    if (std::isfinite(r) && r >= kScanRangeMin && r <= kScanRangeMax)
      obs.points.push_back(global_from_sensor * (dir * r));
    else if (std::isinf(r) || r > kScanRangeMax)
      obs.clear_only.push_back(global_from_sensor * (dir * float(raytrace_range)));
  }
}

// --fused only: the camera's footpath points (navigation.launch's fused mode adds them), rays
// through every 4th pixel of a 640 x 360 D435-like image (HFOV 69.4 deg, 0.5 m up, pitched down
// 20 deg) to the ground, kept where they land on the footpath (|y| <= 0.75 m) within 10 m.
void footpathPointsObservation(int step, Observation& obs) {
  constexpr int kW = 640, kH = 360, kStride = 4;
  const float fx = float((kW / 2) / std::tan(69.4 * M_PI / 360.0)), cx = kW / 2.f, cy = kH / 2.f;
  const Eigen::Vector3f cam(0.2f, 0.f, 0.5f);
  const Eigen::Matrix3f pitch = Eigen::AngleAxisf(float(20.0 * M_PI / 180.0), Eigen::Vector3f::UnitY()).matrix();
  const Eigen::Isometry3f odom_from_base = odomFromBase(step);
  obs.origin = odom_from_base * cam;
  obs.points.clear();
  obs.clear_only.clear();
  for (int v = 0; v < kH; v += kStride)
    for (int u = 0; u < kW; u += kStride) {
      // optical (x right, y down, z forward) -> base_link (x forward, y left, z up), then pitch.
      const Eigen::Vector3f d = pitch * Eigen::Vector3f(1.f, -(u - cx) / fx, -(v - cy) / fx);
      if (d.z() > -1e-3f) continue;
      const Eigen::Vector3f p = cam + d * (-cam.z() / d.z());
      if (std::fabs(p.y()) > kLawnEdge || (p - cam).x() > 10.f) continue;
      obs.points.push_back(odom_from_base * Eigen::Vector3f(p.x(), p.y(), 0.f));
    }
}

// ------------------------------------------------------------------------------------------------
// Baseline: a straightforward costmap_2d-style obstacle layer + inflation. Same ray geometry as
// ObstacleLayer (cells by floor, the ray cut at raytrace_range and at the window's edge, Bresenham
// from the sensor's cell to the end cell exclusive) so that the only differences in the work are
// the ones under test: ours traces a ray once per end cell per observation, the baseline traces
// every point's ray; ours inflates with a distance transform, the baseline by brute force.

bool inBand(const Eigen::Vector3f& p, const ObservationSourceConfig& s) {
  return p.z() >= s.min_obstacle_height && p.z() <= s.max_obstacle_height;
}

class Baseline {
 public:
  Baseline(unsigned sx, unsigned sy, double res, double ox, double oy)
      : sx_(sx), sy_(sy), res_(res), ox_(ox), oy_(oy), cells_(std::size_t(sx) * sy, NO_INFORMATION) {}

  double originX() const { return ox_; }
  double originY() const { return oy_; }
  const std::vector<std::uint8_t>& cells() const { return cells_; }

  // costmap_2d's updateOrigin: keep the overlap, the rest unknown.
  void roll(double new_x, double new_y) {
    const int dx = int(std::lround((new_x - ox_) / res_)), dy = int(std::lround((new_y - oy_) / res_));
    if (dx == 0 && dy == 0) return;
    std::vector<std::uint8_t> moved(cells_.size(), NO_INFORMATION);
    const int w = int(sx_), h = int(sy_);
    const int x_lo = std::max(0, -dx), x_hi = std::min(w, w - dx);
    for (int y = std::max(0, -dy); y < std::min(h, h - dy) && x_lo < x_hi; ++y)
      std::memcpy(&moved[std::size_t(y) * w + x_lo], &cells_[std::size_t(y + dy) * w + x_lo + dx],
                  std::size_t(x_hi - x_lo));
    cells_.swap(moved);
    ox_ += dx * res_;
    oy_ += dy * res_;
  }

  // All clearing, then all marking, every ray traced.
  void update(const std::vector<Observation>& observations) {
    for (const auto& obs : observations) {
      if (!obs.source || !obs.source->clearing) continue;
      const auto& s = *obs.source;
      for (const auto& p : obs.points)
        if (inBand(p, s)) raytrace(obs.origin, p, s.raytrace_range, s.clear_endpoints);
      for (const auto& p : obs.clear_only) raytrace(obs.origin, p, s.raytrace_range, false);
    }
    for (const auto& obs : observations) {
      if (!obs.source || !obs.source->marking) continue;
      const auto& s = *obs.source;
      const float range2 = float(s.obstacle_range * s.obstacle_range);
      for (const auto& p : obs.points) {
        if (!inBand(p, s) || (p - obs.origin).squaredNorm() >= range2) continue;
        const int mx = int(std::floor((p.x() - ox_) / res_)), my = int(std::floor((p.y() - oy_) / res_));
        if (mx < 0 || my < 0 || mx >= int(sx_) || my >= int(sy_)) continue;
        cells_[std::size_t(my) * sx_ + mx] = LETHAL_OBSTACLE;
      }
    }
  }

  // The ray's cells: from (cx, cy) to the end cell (ex, ey); false if the sensor is outside.
  bool rayCells(const Eigen::Vector3f& origin, const Eigen::Vector3f& end, double range, int& cx, int& cy, int& ex,
                int& ey, bool& reaches_end) const {
    double x0 = (origin.x() - ox_) / res_, y0 = (origin.y() - oy_) / res_;
    double x1 = (end.x() - ox_) / res_, y1 = (end.y() - oy_) / res_;
    cx = int(std::floor(x0)), cy = int(std::floor(y0));
    if (cx < 0 || cy < 0 || cx >= int(sx_) || cy >= int(sy_)) return false;
    reaches_end = true;
    const double length = std::hypot(x1 - x0, y1 - y0), max_cells = range / res_;
    if (length > max_cells) {
      const double f = max_cells / length;
      x1 = x0 + (x1 - x0) * f, y1 = y0 + (y1 - y0) * f;
      reaches_end = false;
    }
    const double w = sx_ - 1e-6, h = sy_ - 1e-6;
    double t = 1.0;
    if (x1 < 0) t = std::min(t, x0 / (x0 - x1));
    if (x1 > w) t = std::min(t, (w - x0) / (x1 - x0));
    if (y1 < 0) t = std::min(t, y0 / (y0 - y1));
    if (y1 > h) t = std::min(t, (h - y0) / (y1 - y0));
    if (t < 1.0) {
      x1 = x0 + (x1 - x0) * t, y1 = y0 + (y1 - y0) * t;
      reaches_end = false;
    }
    ex = std::clamp(int(std::floor(x1)), 0, int(sx_) - 1);
    ey = std::clamp(int(std::floor(y1)), 0, int(sy_) - 1);
    return true;
  }

  // How many rays `update` traces per observation, and how many distinct end cells they have.
  void countRays(const Observation& obs, std::size_t& rays, std::size_t& unique_ends) const {
    std::vector<char> seen(cells_.size(), 0);
    rays = unique_ends = 0;
    if (!obs.source || !obs.source->clearing) return;
    auto count = [&](const Eigen::Vector3f& p) {
      int cx, cy, ex, ey;
      bool reaches;
      if (!rayCells(obs.origin, p, obs.source->raytrace_range, cx, cy, ex, ey, reaches)) return;
      ++rays;
      char& s = seen[std::size_t(ey) * sx_ + ex];
      unique_ends += !s;
      s = 1;
    };
    for (const auto& p : obs.points)
      if (inBand(p, *obs.source)) count(p);
    for (const auto& p : obs.clear_only) count(p);
  }

  // Brute force: every cell within inflation_radius of every lethal cell takes the larger cost,
  // costmap_2d's rule for unknown cells (inflate_unknown false: only inscribed / lethal costs).
  // cached = false computes the cost per visit (hypot + costAt); cached = true looks it up in a
  // (2R+1)^2 kernel, as costmap_2d caches costs by cell offset.
  void inflate(const InflationLayer& inflation, bool cached, std::vector<std::uint8_t>& master) const {
    master = cells_;
    const double radius = inflation.config().inflation_radius;
    const int R = int(std::ceil(radius / res_)), K = 2 * R + 1;
    std::vector<std::uint8_t> kernel_cost;
    std::vector<char> kernel_in;
    if (cached) {
      kernel_cost.resize(std::size_t(K) * K);
      kernel_in.resize(std::size_t(K) * K);
      for (int dy = -R; dy <= R; ++dy)
        for (int dx = -R; dx <= R; ++dx) {
          const double d = std::sqrt(double(dx * dx + dy * dy)) * res_;
          kernel_in[std::size_t(dy + R) * K + dx + R] = d <= radius;
          kernel_cost[std::size_t(dy + R) * K + dx + R] = inflation.costAt(d);
        }
    }
    const int w = int(sx_), h = int(sy_);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (cells_[std::size_t(y) * w + x] != LETHAL_OBSTACLE) continue;
        for (int dy = -R; dy <= R; ++dy) {
          const int ny = y + dy;
          if (ny < 0 || ny >= h) continue;
          for (int dx = -R; dx <= R; ++dx) {
            const int nx = x + dx;
            if (nx < 0 || nx >= w) continue;
            std::uint8_t cost;
            if (cached) {
              const std::size_t k = std::size_t(dy + R) * K + dx + R;
              if (!kernel_in[k]) continue;
              cost = kernel_cost[k];
            } else {
              const double d = std::sqrt(double(dx * dx + dy * dy)) * res_;
              if (d > radius) continue;
              cost = inflation.costAt(d);
            }
            std::uint8_t& m = master[std::size_t(ny) * w + nx];
            if (m == LETHAL_OBSTACLE) continue;
            if (m == NO_INFORMATION) {
              if (cost >= INSCRIBED_INFLATED_OBSTACLE) m = cost;
            } else if (cost > m) {
              m = cost;
            }
          }
        }
      }
  }

 private:
  void raytrace(const Eigen::Vector3f& origin, const Eigen::Vector3f& end, double range, bool clear_end) {
    int cx, cy, ex, ey;
    bool reaches_end;
    if (!rayCells(origin, end, range, cx, cy, ex, ey, reaches_end)) return;
    const int dx = std::abs(ex - cx), dy = std::abs(ey - cy), sx = ex > cx ? 1 : -1, sy = ey > cy ? 1 : -1;
    int err = dx - dy;
    while (cx != ex || cy != ey) {
      cells_[std::size_t(cy) * sx_ + cx] = FREE_SPACE;
      const int e2 = 2 * err;
      if (e2 > -dy) err -= dy, cx += sx;
      if (e2 < dx) err += dx, cy += sy;
    }
    if (clear_end && reaches_end) cells_[std::size_t(ey) * sx_ + ex] = FREE_SPACE;
  }

  unsigned sx_, sy_;
  double res_, ox_, oy_;
  std::vector<std::uint8_t> cells_;
};

// ------------------------------------------------------------------------------------------------
// Comparison

const char* name(std::uint8_t c) {
  switch (c) {
    case FREE_SPACE:
      return "free";
    case LETHAL_OBSTACLE:
      return "lethal";
    case INSCRIBED_INFLATED_OBSTACLE:
      return "inscribed";
    case NO_INFORMATION:
      return "unknown";
    default:
      return "inflated";
  }
}

// Cells where two grids differ; prints the first few with both obstacle and master values.
std::size_t reportDiff(const char* what, int update, const CostmapGrid& ours_obst, const CostmapGrid& ours,
                       const Baseline& base, const std::vector<std::uint8_t>& base_master) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < base_master.size(); ++i) {
    if (ours.cells()[i] == base_master[i]) continue;
    if (n++ < 10) {
      const unsigned mx = unsigned(i % ours.sizeX()), my = unsigned(i / ours.sizeX());
      double wx, wy;
      ours.mapToWorld(mx, my, wx, wy);
      std::fprintf(stderr,
                   "  cell (%u, %u) at (%.3f, %.3f): ours %u (%s), baseline %u (%s); obstacle layer ours %u, "
                   "baseline %u\n",
                   mx, my, wx, wy, ours.cells()[i], name(ours.cells()[i]), base_master[i], name(base_master[i]),
                   ours_obst.cells()[i], base.cells()[i]);
    }
  }
  if (n) std::fprintf(stderr, "MISMATCH (%s) on update %d: %zu cells differ\n", what, update, n);
  return n;
}

void pinToOneCpu(int& cpu) {
  cpu = -1;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) != 0) return;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) {
      cpu = c;
      break;
    }
  if (cpu < 0) return;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  if (sched_setaffinity(0, sizeof(set), &set) != 0) cpu = -1;
}

}  // namespace

int main(int argc, char** argv) {
  int updates = 200, warmup = 10;
  bool pin = true, fused = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--all-cores") pin = false;
    else if (a == "--fused") fused = true;
    else if (a.rfind("--updates=", 0) == 0) updates = std::max(1, std::atoi(a.c_str() + 10));
    else {
      std::fprintf(stderr,
                   "usage: %s [--updates=N (default 200)] [--all-cores] [--fused]\n"
                   "  --fused: add the camera's footpath points source (clear_endpoints), as "
                   "navigation.launch's fused mode\n",
                   argv[0]);
      return 2;
    }
  }
  int cpu = -1;
  if (pin) pinToOneCpu(cpu);  // before OpenCV sizes its thread pool

  // Sources and inflation as config/costmap.yaml.
  ObservationSourceConfig velodyne;
  velodyne.name = "velodyne";
  velodyne.marking = velodyne.clearing = true;
  velodyne.obstacle_range = 5.0, velodyne.raytrace_range = 6.0;
  velodyne.min_obstacle_height = 0.1, velodyne.max_obstacle_height = 1.0;
  ObservationSourceConfig scan;
  scan.name = "footpath_scan";
  scan.marking = scan.clearing = true;
  scan.obstacle_range = 5.0, scan.raytrace_range = 6.0;
  scan.min_obstacle_height = -0.5, scan.max_obstacle_height = 1.0;
  ObservationSourceConfig footpath_points;
  footpath_points.name = "footpath_points";
  footpath_points.marking = false, footpath_points.clearing = true, footpath_points.clear_endpoints = true;
  footpath_points.raytrace_range = 6.0;
  footpath_points.min_obstacle_height = -0.5, footpath_points.max_obstacle_height = 0.3;
  InflationConfig inflation_config;
  inflation_config.inflation_radius = 0.5;
  inflation_config.cost_scaling_factor = 5.0;
  inflation_config.inscribed_radius = inscribedRadius(padFootprint(parseFootprint(kFootprint), kFootprintPadding));
  const InflationLayer inflation(inflation_config);

  const unsigned cells_x = unsigned(std::lround(kWidth / kResolution)),
                 cells_y = unsigned(std::lround(kHeight / kResolution));
  ObstacleLayer layer(cells_x, cells_y, kResolution, -kWidth / 2, -kHeight / 2);
  CostmapGrid master;
  Baseline base(cells_x, cells_y, kResolution, -kWidth / 2, -kHeight / 2);
  std::vector<std::uint8_t> base_master, base_master_cached;

  const Scene scene = makeScene();
  std::vector<Observation> readings(fused ? 3 : 2);  // the nodelet's latest reading per source
  readings[0].source = &velodyne;
  readings[1].source = &scan;
  if (fused) readings[2].source = &footpath_points;

  std::vector<double> t_roll_moved, b_roll_moved;  // the updates on which the window moved
  std::vector<double> t_gather, t_roll, t_update, t_decay, t_inflate, t_ours;
  std::vector<double> b_roll, b_update, b_inflate, b_total, b_inflate_cached;
  std::vector<double> n_points, n_band, n_mark, n_scan_pts, n_scan_clear, n_vrays, n_vends, n_srays, n_sends, n_frays,
      n_fends;
  // The walker tracker on the Velodyne's band (PredictedMotionLayer's): not part of the update
  // timed above, nor of costmap_2d.
  MovingObstacleTracker tracker;
  std::vector<double> t_track, n_track_points, n_clusters;
  int rolls = 0;
  std::size_t lethal = 0, inscribed = 0, inflated = 0, free_cells = 0, unknown = 0;

  for (int k = 0; k < warmup + updates; ++k) {
    // New readings for this pose (not timed: the nodelet converts them on arrival).
    velodyneObservation(scene, k, 1000u + unsigned(k), readings[0]);
    scanObservation(k, 5000u + unsigned(k), scan.raytrace_range, readings[1]);
    if (fused) footpathPointsObservation(k, readings[2]);
    const Eigen::Vector3f robot = odomFromBase(k).translation();
    const double rx = robot.x(), ry = robot.y(), now = 1000.0 + kUpdatePeriod * k;
    const double ox = rx - kWidth / 2, oy = ry - kHeight / 2;
    const double old_x = layer.grid().originX(), old_y = layer.grid().originY();

    auto runOurs = [&] {
      const auto t0 = Clock::now();
      std::vector<Observation> observations;  // update() copies the readings under its lock
      for (const auto& r : readings) observations.push_back(r);
      const auto t1 = Clock::now();
      layer.roll(ox, oy);
      const auto t2 = Clock::now();
      layer.update(observations, now);
      const auto t3 = Clock::now();
      layer.decay(now);
      const auto t4 = Clock::now();
      inflation.apply(layer.grid(), master);
      const auto t5 = Clock::now();
      if (k >= warmup) {
        t_gather.push_back(ms(t0, t1)), t_roll.push_back(ms(t1, t2)), t_update.push_back(ms(t2, t3));
        t_decay.push_back(ms(t3, t4)), t_inflate.push_back(ms(t4, t5)), t_ours.push_back(ms(t0, t5));
      }
    };
    auto runBase = [&] {
      const auto t0 = Clock::now();
      base.roll(ox, oy);
      const auto t1 = Clock::now();
      base.update(readings);
      const auto t2 = Clock::now();
      base.inflate(inflation, false, base_master);
      const auto t3 = Clock::now();
      if (k >= warmup)
        b_roll.push_back(ms(t0, t1)), b_update.push_back(ms(t1, t2)), b_inflate.push_back(ms(t2, t3)),
            b_total.push_back(ms(t0, t3));
    };
    // Alternate who goes first, so neither always finds the caches warmed by the other.
    if (k % 2 == 0) runOurs(), runBase();
    else runBase(), runOurs();
    {
      const auto t0 = Clock::now();
      base.inflate(inflation, true, base_master_cached);
      if (k >= warmup) b_inflate_cached.push_back(ms(t0, Clock::now()));
    }
    if (k >= warmup && (layer.grid().originX() != old_x || layer.grid().originY() != old_y)) {
      ++rolls;
      t_roll_moved.push_back(t_roll.back()), b_roll_moved.push_back(b_roll.back());
    }

    {
      std::vector<Eigen::Vector2f> band;
      for (const auto& p : readings[0].points)
        if (inBand(p, velodyne)) band.push_back(p.head<2>());
      const Eigen::Vector2f eye = readings[0].origin.head<2>();
      auto track = [&](MovingObstacleTracker& t, std::vector<double>& times) {
        const auto t0 = Clock::now();
        t.update(band, now, eye, velodyne.obstacle_range);
        if (k >= warmup) times.push_back(ms(t0, Clock::now()));
      };
      track(tracker, t_track);
      if (k >= warmup) {
        n_track_points.push_back(double(band.size()));
        n_clusters.push_back(double(tracker.cluster(band, eye, velodyne.obstacle_range).size()));
      }
    }

    // Same grids, same place, every update.
    if (master.originX() != base.originX() || master.originY() != base.originY()) {
      std::fprintf(stderr, "MISMATCH on update %d: origin ours (%.17g, %.17g), baseline (%.17g, %.17g)\n", k,
                   master.originX(), master.originY(), base.originX(), base.originY());
      return 1;
    }
    if (layer.grid().cells() != base.cells()) {
      std::size_t n = 0;
      for (std::size_t i = 0; i < base.cells().size(); ++i) n += layer.grid().cells()[i] != base.cells()[i];
      std::fprintf(stderr, "MISMATCH on update %d: the obstacle layers differ in %zu cells (clearing / marking)\n", k,
                   n);
      reportDiff("master, baseline brute force", k, layer.grid(), master, base, base_master);
      return 1;
    }
    if (reportDiff("master, baseline brute force", k, layer.grid(), master, base, base_master) ||
        reportDiff("master, baseline cached kernel", k, layer.grid(), master, base, base_master_cached))
      return 1;

    if (k >= warmup) {
      const auto& v = readings[0];
      std::size_t band = 0, mark = 0;
      for (const auto& p : v.points) {
        if (!inBand(p, velodyne)) continue;
        ++band;
        mark += (p - v.origin).squaredNorm() < float(velodyne.obstacle_range * velodyne.obstacle_range);
      }
      n_points.push_back(double(v.points.size())), n_band.push_back(double(band)), n_mark.push_back(double(mark));
      n_scan_pts.push_back(double(readings[1].points.size()));
      n_scan_clear.push_back(double(readings[1].clear_only.size()));
      std::size_t rays, ends;
      base.countRays(readings[0], rays, ends);
      n_vrays.push_back(double(rays)), n_vends.push_back(double(ends));
      base.countRays(readings[1], rays, ends);
      n_srays.push_back(double(rays)), n_sends.push_back(double(ends));
      if (fused) {
        base.countRays(readings[2], rays, ends);
        n_frays.push_back(double(rays)), n_fends.push_back(double(ends));
      }
    }
  }
  for (std::uint8_t c : master.cells()) {
    lethal += c == LETHAL_OBSTACLE, inscribed += c == INSCRIBED_INFLATED_OBSTACLE, unknown += c == NO_INFORMATION;
    free_cells += c == FREE_SPACE;
    inflated += c > FREE_SPACE && c < INSCRIBED_INFLATED_OBSTACLE;
  }

  const Stat ours = summarize(t_ours), baseline = summarize(b_total);
  const double ours_update = median(t_update), ours_inflate = median(t_inflate);
  const double base_update = median(b_update), base_inflate = median(b_inflate);
  std::printf(
      "costmap_bench: %d updates (+%d warm-up), %.0f x %.0f m at %.3f m (%u x %u cells), robot from (%.1f, %.1f) "
      "yaw %.1f, %.0f cm per update (window rolled on %d)\n",
      updates, warmup, kWidth, kHeight, kResolution, cells_x, cells_y, kStartX, kStartY, kStartYaw, kStep * 100, rolls);
  if (cpu >= 0) std::printf("one core: pinned to CPU %d, OpenCV threads %d\n", cpu, cv::getNumThreads());
  else std::printf("not pinned (--all-cores or affinity unavailable), OpenCV threads %d\n", cv::getNumThreads());
  std::printf(
      "input per update (medians): velodyne %.0f points (%.0f in 0.1..1.0 m, %.0f of those within "
      "obstacle_range), footpath scan %d beams -> %.0f points + %.0f clear-only\n",
      median(n_points), median(n_band), median(n_mark), kScanBeams, median(n_scan_pts), median(n_scan_clear));
  std::printf(
      "clearing rays per update (medians): velodyne %.0f rays, %.0f unique end cells; scan %.0f rays, %.0f "
      "unique end cells\n",
      median(n_vrays), median(n_vends), median(n_srays), median(n_sends));
  if (fused)
    std::printf("--fused: + footpath points %.0f rays (clear_endpoints), %.0f unique end cells\n", median(n_frays),
                median(n_fends));
  std::printf("\n%-46s %10s %10s %9s\n", "stage", "median ms", "min ms", "base/ours");
  auto row = [](const char* what, const std::vector<double>& v, double ratio) {
    const Stat s = summarize(v);
    if (ratio > 0) std::printf("%-46s %10.3f %10.3f %8.1fx\n", what, s.median, s.min, ratio);
    else std::printf("%-46s %10.3f %10.3f %9s\n", what, s.median, s.min, "");
  };
  row("ours: full update", t_ours, baseline.median / ours.median);
  row("  gather (copy latest readings)", t_gather, 0);
  row("  roll (all updates)", t_roll, 0);
  row("  roll (updates that moved the window)", t_roll_moved, median(b_roll_moved) / median(t_roll_moved));
  row("  update (clearing, dedup + marking)", t_update, base_update / ours_update);
  row("  decay", t_decay, 0);
  row("  inflation (distance transform)", t_inflate, base_inflate / ours_inflate);
  row("baseline: full update", b_total, 0);
  row("  roll (costmap_2d updateOrigin, all updates)", b_roll, 0);
  row("  roll (updates that moved the window)", b_roll_moved, 0);
  row("  update (a ray per point + marking)", b_update, 0);
  row("  inflation (brute force, cost per visit)", b_inflate, 0);
  row("  [inflation, brute force, cached kernel]", b_inflate_cached, base_inflate / median(b_inflate_cached));
  std::printf("\nwalker tracker, not in the totals (%.0f band points, %.0f clusters per update, medians):\n",
              median(n_track_points), median(n_clusters));
  row("tracker update", t_track, 0);
  std::printf(
      "\n(base/ours = baseline median / ours median; the cached-kernel row is an extra, not in the baseline "
      "total: its ratio is brute force / cached)\n");
  std::printf("speedup, full update: %.1fx (median %.3f vs %.3f ms)\n", baseline.median / ours.median, baseline.median,
              ours.median);
  std::printf(
      "master grids identical on all %d updates (final: %zu lethal, %zu inscribed, %zu inflated, %zu free, "
      "%zu unknown)\n",
      warmup + updates, lethal, inscribed, inflated, free_cells, unknown);
  std::printf("goal < 5 ms per update on one core: %s (median %.3f ms, min %.3f ms)\n",
              ours.median < 5.0 ? "met" : "MISSED", ours.median, ours.min);
  return 0;
}
