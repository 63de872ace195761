#include "footpath_nav/perception/scan_flattener.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace footpath_nav {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

// atan2 in float, |error| < kFastAtanError rad: a minimax polynomial for atan on [0, 1] and
// octant folding. About 4x cheaper than libm's double atan2.
constexpr float kFastAtanError = 2e-5f;
inline float fastAtan2(float y, float x) {
  const float ax = std::fabs(x), ay = std::fabs(y);
  const float hi = std::max(ax, ay), lo = std::min(ax, ay);
  const float t = hi > 0.f ? lo / hi : 0.f;
  const float s = t * t;
  float a = t * (0.99997726f +
                 s * (-0.33262347f + s * (0.19354346f + s * (-0.11643287f + s * (0.05265332f + s * -0.01172120f)))));
  if (ay > ax) a = float(M_PI / 2) - a;
  if (x < 0.f) a = float(M_PI) - a;
  return y < 0.f ? -a : a;
}

}  // namespace

ScanFlattener::ScanFlattener(const ScanConfig& c) : config_(c) {
  require(c.angle_increment > 0.0, "angle_increment must be > 0");
  require(c.angle_min >= -M_PI - 1e-9 && c.angle_max <= M_PI + 1e-9, "angle_min and angle_max must lie in [-pi, pi]");
  require(c.angle_max >= c.angle_min, "angle_max must be >= angle_min");
  require(c.range_min >= 0.0 && c.range_max > c.range_min, "need 0 <= range_min < range_max");
  require(c.max_height >= c.min_height, "max_height must be >= min_height");
  require(c.use_inf || c.inf_epsilon >= 0.0, "inf_epsilon must be >= 0");

  // The beam at angle_max is included when the span is a whole number of increments (the tiny
  // slack absorbs rounding in e.g. pi/180 * 360).
  const double steps = (c.angle_max - c.angle_min) / c.angle_increment;
  beams_ = std::size_t(std::floor(steps + 1e-6)) + 1;
  // A beam that would sit a full turn after beam 0 is beam 0: wrap instead of duplicating it.
  if (double(beams_ - 1) * c.angle_increment >= 2.0 * M_PI - 0.5 * c.angle_increment) {
    --beams_;
    full_circle_ = true;
  }
  no_return_ = c.use_inf ? std::numeric_limits<float>::infinity() : float(c.range_max + c.inf_epsilon);
}

long ScanFlattener::beamIndex(double angle) const {
  // The slack keeps a point meant to lie on angle_min/angle_max despite float rounding.
  constexpr double kSlack = 1e-6;
  if (angle < config_.angle_min - kSlack || angle > config_.angle_max + kSlack) return -1;
  long i = std::lround((angle - config_.angle_min) / config_.angle_increment);
  if (i >= long(beams_)) i = full_circle_ ? i % long(beams_) : long(beams_) - 1;
  return i;
}

std::size_t ScanFlattener::flatten(const PointCloudView& cloud, const Eigen::Isometry3f& to_scan_frame,
                                   std::vector<float>& ranges) const {
  // Squared ranges while scanning (one sqrt per beam, not per point), ranges at the end.
  constexpr float kNone = std::numeric_limits<float>::infinity();
  ranges.assign(beams_, kNone);
  const Eigen::Matrix3f R = to_scan_frame.linear();
  const Eigen::Vector3f t = to_scan_frame.translation();
  const float zmin = float(std::max(config_.min_height, double(std::numeric_limits<float>::lowest())));
  const float zmax = float(std::min(config_.max_height, double(std::numeric_limits<float>::max())));
  // Compare squared ranges; clamp so range_max = DBL_MAX does not overflow to inf in float.
  const double rmax = std::min(config_.range_max, 1e18);
  const float r2min = float(config_.range_min * config_.range_min), r2max = float(rmax * rmax);
  std::size_t used = 0;
  long run_beam = -1;
  float run_min = kNone;
  const float amin_f = float(config_.angle_min), amax_f = float(config_.angle_max);
  const float inv_inc = float(1.0 / config_.angle_increment);
  const float guard = 4.f * kFastAtanError;  // rad, covers the float rounding too
  const float guard_beams = guard * inv_inc + 1e-4f;  // the same in beams, plus f's rounding

  for (std::uint32_t v = 0; v < cloud.height; ++v) {
    const std::uint8_t* p = cloud.point(v, 0);
    for (std::uint32_t u = 0; u < cloud.width; ++u, p += cloud.point_step) {
      float px, py, pz;
      cloud.xyz(p, px, py, pz);
      // NaN fails every comparison below, so it needs no test of its own except here.
      if (!(std::isfinite(px) && std::isfinite(py) && std::isfinite(pz))) continue;
      const float x = R(0, 0) * px + R(0, 1) * py + R(0, 2) * pz + t.x();
      const float y = R(1, 0) * px + R(1, 1) * py + R(1, 2) * pz + t.y();
      const float z = R(2, 0) * px + R(2, 1) * py + R(2, 2) * pz + t.z();
      if (z < zmin || z > zmax) continue;
      const float r2 = x * x + y * y;
      if (r2 < r2min || r2 > r2max) continue;
      // Fast path: the float angle decides the beam unless it lies within its error of a beam
      // edge or of angle_min/angle_max; then the exact double atan2 decides, as before.
      long i = -1;
      const float a = fastAtan2(y, x);
      if (a > amin_f + guard && a < amax_f - guard) {
        const float g = (a - amin_f) * inv_inc + 0.5f;  // > 0; beam i takes g in [i, i + 1)
        const int k = int(g);  // 32-bit conversions: cheaper than long <-> float
        const float frac = g - float(k);
        if (frac > guard_beams && frac < 1.f - guard_beams)
          i = k < long(beams_) ? k : (full_circle_ ? k % long(beams_) : long(beams_) - 1);
      }
      if (i < 0) {
        i = beamIndex(std::atan2(double(y), double(x)));
        if (i < 0) continue;
      }
      // Neighbouring points mostly fall in the same beam: keep that beam's minimum in a register
      // rather than read back the value just stored (a store-to-load stall per point).
      if (i != run_beam) {
        if (run_beam >= 0 && run_min < ranges[run_beam]) ranges[run_beam] = run_min;
        run_beam = i;
        run_min = r2;
      } else if (r2 < run_min) {
        run_min = r2;
      }
      ++used;
    }
  }
  if (run_beam >= 0 && run_min < ranges[run_beam]) ranges[run_beam] = run_min;
  for (float& r : ranges) r = r == kNone ? no_return_ : std::sqrt(r);
  return used;
}

}  // namespace footpath_nav
