// Builds packed point buffers of any layout for the core tests.
#pragma once

#include <cstring>
#include <vector>

#include "footpath_nav/perception/point_cloud_view.h"

namespace footpath_nav {
namespace testing {

struct Point3 {
  float x, y, z;
};

// Points laid out with the given step and x/y/z offsets, rows padded by `row_padding` bytes.
struct CloudBuilder {
  std::uint32_t width, height, point_step = 16, x_off = 0, y_off = 4, z_off = 8, row_padding = 0;
  std::vector<std::uint8_t> buffer;

  CloudBuilder(std::uint32_t w, std::uint32_t h) : width(w), height(h) {}

  void fill(const std::vector<Point3>& points) {  // row-major, width*height points
    const std::uint32_t row_step = width * point_step + row_padding;
    buffer.assign(std::size_t(row_step) * height, 0xAB);  // garbage between fields
    for (std::uint32_t v = 0; v < height; ++v)
      for (std::uint32_t u = 0; u < width; ++u) {
        const Point3& p = points[v * width + u];
        std::uint8_t* dst = buffer.data() + v * row_step + u * point_step;
        std::memcpy(dst + x_off, &p.x, 4);
        std::memcpy(dst + y_off, &p.y, 4);
        std::memcpy(dst + z_off, &p.z, 4);
      }
  }

  PointCloudView view() const {
    PointCloudView v;
    v.data = buffer.data();
    v.width = width;
    v.height = height;
    v.point_step = point_step;
    v.row_step = width * point_step + row_padding;
    v.x_offset = x_off;
    v.y_offset = y_off;
    v.z_offset = z_off;
    return v;
  }
};

inline std::vector<Point3> unpackXyz(const std::vector<std::uint8_t>& packed) {
  std::vector<Point3> out(packed.size() / 12);
  std::memcpy(out.data(), packed.data(), out.size() * 12);
  return out;
}

}  // namespace testing
}  // namespace footpath_nav
