#include "footpath_nav/perception/ground_seam_bridge.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

namespace footpath_nav {

GroundSeamBridge::GroundSeamBridge(const Eigen::Vector3f& ground_normal, float ground_offset, float tolerance,
                                   float max_depth, float min_width)
    : n_(ground_normal.normalized()), d_(ground_offset), tolerance_(tolerance), max_depth_(max_depth),
      min_width_(min_width) {
  if (!(tolerance > 0.f)) throw std::invalid_argument("seam_ground_tolerance must be > 0 m");
  if (!(max_depth > 0.f)) throw std::invalid_argument("seam_max_depth must be > 0 m");
  if (!(min_width >= 0.f)) throw std::invalid_argument("seam_min_width must be >= 0 m");
}

std::size_t GroundSeamBridge::mark(const cv::Mat& mask, const std::vector<int>& column_lut,
                                   const std::vector<int>& row_lut, const PointCloudView& cloud,
                                   std::vector<std::uint8_t>& bridged) const {
  const int w = int(cloud.width), h = int(cloud.height);
  std::size_t count = 0, candidates_found = 0;
  // Whether background rows first..last of column u are a seam's: every point with depth on the
  // ground, spanning at most max_depth of it, and at most a quarter of them (one, in a band of up
  // to seven rows) without depth, but not all. The camera drops depth at random (0.5 % of pixels
  // in the simulator): with none allowed, outdoor_materials' seam 0.7-1.3 m before the camera
  // broke into patches narrower than min_width between the columns that had lost a pixel, and
  // those pixels, filled onto the ground as background, marked the seam anyway. A glass pane's
  // foot (most of its pixels without depth) fails.
  auto seamRun = [&](int u, int first, int last) {
    float nearest = std::numeric_limits<float>::infinity(), farthest = 0.f;
    int holes = 0;
    const int rows = last - first + 1, allowed_holes = std::max(1, rows / 4);
    for (int r = first; r <= last; ++r) {
      float x, y, z;
      cloud.xyz(cloud.point(std::uint32_t(r), std::uint32_t(u)), x, y, z);
      if (!isValidPoint(x, y, z)) {
        if (++holes > allowed_holes) return false;
        continue;
      }
      const float height = n_.x() * x + n_.y() * y + n_.z() * z;  // n . p, = d on the ground
      if (std::abs(height - d_) > tolerance_) return false;
      // Distance over the ground from below the camera: |p| without its part along n.
      const float ground = std::sqrt(std::max(0.f, x * x + y * y + z * z - height * height));
      nearest = std::min(nearest, ground), farthest = std::max(farthest, ground);
    }
    return holes < rows && farthest - nearest <= max_depth_;
  };
  // Row by row (the mask's and the cloud's memory order), each column's open run of background:
  // a run that starts below row 0 has footpath above it; one that ends at footpath, below it.
  std::vector<int> run_start(w, -1);
  for (int v = 0; v < h; ++v) {
    const std::uint8_t* mask_row = mask.ptr<std::uint8_t>(row_lut[v]);
    for (int u = 0; u < w; ++u) {
      const bool footpath = mask_row[column_lut[u]] != 0;
      if (!footpath) {
        if (run_start[u] < 0) run_start[u] = v;
        continue;
      }
      if (run_start[u] > 0 && seamRun(u, run_start[u], v - 1)) {
        if (candidates_found == 0) bridged.assign(std::size_t(w) * h, 0);  // filled only when needed
        for (int r = run_start[u]; r < v; ++r) bridged[std::size_t(r) * w + u] = 1;
        candidates_found += std::size_t(v - run_start[u]);
      }
      run_start[u] = -1;
    }
  }
  if (candidates_found == 0) return 0;
  // A seam runs across the path: a patch of candidates narrower than min_width (the tip of a lawn
  // between two arms of a bending path, seen through it) stays background.
  cv::Mat candidates(h, w, CV_8UC1, bridged.data()), labels;
  const int n = cv::connectedComponents(candidates, labels, 8, CV_32S);
  // The model may call parts of a seam footpath, which splits its patch: pieces with nothing but
  // footpath between them along a row are one seam (outdoor_materials' seam 0.6 m before the
  // camera came in pieces, the widest 0.27 m). Background that is no candidate between them (the lawn beside
  // a lawn's tip) keeps them apart.
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (int v = 0; v < h; ++v) {
    const int* row = labels.ptr<int>(v);
    const std::uint8_t* mask_row = mask.ptr<std::uint8_t>(row_lut[v]);
    int open = 0;  // the last candidate's label while only footpath has followed it
    for (int u = 0; u < w; ++u) {
      if (row[u] != 0) {
        if (open != 0) parent[find(row[u])] = find(open);
        open = row[u];
      } else if (mask_row[column_lut[u]] == 0) {
        open = 0;
      }
    }
  }
  for (int v = 0; v < h; ++v) {
    int* row = labels.ptr<int>(v);
    for (int u = 0; u < w; ++u) row[u] = find(row[u]);
  }
  // Across the view: on the ground, square to the patch's mean bearing from the camera (the cloud
  // may be in any frame, the camera at its origin).
  std::vector<Eigen::Vector3f> sum(n, Eigen::Vector3f::Zero());
  auto pointAt = [&](int v, int u) {
    float x, y, z;
    cloud.xyz(cloud.point(std::uint32_t(v), std::uint32_t(u)), x, y, z);
    return Eigen::Vector3f(x, y, z);
  };
  // Holes inside a seam run are candidates too; they have no point to measure the patch by.
  auto measured = [&](int v, int u, Eigen::Vector3f& p) {
    p = pointAt(v, u);
    return isValidPoint(p.x(), p.y(), p.z());
  };
  // A patch that reaches both sides of the image crosses all the view there is: close to the
  // camera the view is narrower than min_width (1.07 m wide 0.7 m ahead of the Jackal's camera).
  std::vector<std::uint8_t> left(n, 0), right(n, 0);
  for (int v = 0; v < h; ++v) {
    const int* row = labels.ptr<int>(v);
    left[row[0]] = 1, right[row[w - 1]] = 1;
    Eigen::Vector3f p;
    for (int u = 0; u < w; ++u)
      if (row[u] != 0 && measured(v, u, p)) sum[row[u]] += p;
  }
  std::vector<Eigen::Vector3f> across(n);
  for (int i = 1; i < n; ++i) across[i] = n_.cross(sum[i]).normalized();
  std::vector<float> lo(n, std::numeric_limits<float>::infinity()), hi(n, -std::numeric_limits<float>::infinity());
  for (int v = 0; v < h; ++v) {
    const int* row = labels.ptr<int>(v);
    Eigen::Vector3f p;
    for (int u = 0; u < w; ++u) {
      if (row[u] == 0 || !measured(v, u, p)) continue;
      const float s = across[row[u]].dot(p);
      lo[row[u]] = std::min(lo[row[u]], s), hi[row[u]] = std::max(hi[row[u]], s);
    }
  }
  std::vector<std::uint8_t> keep(n, 0);
  for (int i = 1; i < n; ++i) keep[i] = (hi[i] - lo[i] >= min_width_) || (left[i] && right[i]);
  for (int v = 0; v < h; ++v) {
    const int* row = labels.ptr<int>(v);
    for (int u = 0; u < w; ++u) {
      if (row[u] == 0) continue;
      if (keep[row[u]]) {
        ++count;
      } else {
        bridged[std::size_t(v) * w + u] = 0;
      }
    }
  }
  return count;
}

}  // namespace footpath_nav
