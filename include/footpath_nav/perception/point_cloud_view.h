// A read-only view of a packed point buffer (the layout of a sensor_msgs/PointCloud2), so the
// perception cores can read any layout with float32 x, y, z without depending on ROS.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace footpath_nav {

struct PointCloudView {
  const std::uint8_t* data = nullptr;
  std::uint32_t width = 0;  // points per row
  std::uint32_t height = 0;  // rows; 1 for an unorganized cloud
  std::uint32_t point_step = 0;  // bytes from one point to the next in a row
  std::uint32_t row_step = 0;  // bytes from one row to the next
  std::uint32_t x_offset = 0, y_offset = 0, z_offset = 0;  // byte offsets of float32 x, y, z

  std::size_t size() const { return std::size_t(width) * height; }
  bool organized() const { return height > 1; }

  const std::uint8_t* point(std::uint32_t row, std::uint32_t col) const {
    return data + std::size_t(row) * row_step + std::size_t(col) * point_step;
  }
  // memcpy, because a field offset need not be 4-byte aligned.
  static float readFloat(const std::uint8_t* p) {
    float v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }
  void xyz(const std::uint8_t* p, float& x, float& y, float& z) const {
    x = readFloat(p + x_offset);
    y = readFloat(p + y_offset);
    z = readFloat(p + z_offset);
  }
};

// RealSense and PCL mark a pixel without depth with NaN (or all zeros on some drivers).
inline bool isValidPoint(float x, float y, float z) {
  return std::isfinite(x) && std::isfinite(y) && std::isfinite(z) && !(x == 0.f && y == 0.f && z == 0.f);
}

}  // namespace footpath_nav
