#include <gtest/gtest.h>

#include "footpath_nav/ros/point_cloud2_view.h"

using namespace footpath_nav;
using sensor_msgs::PointField;

namespace {

sensor_msgs::PointCloud2 cloudWith(std::vector<std::pair<std::string, std::uint8_t>> fields, std::uint32_t w = 4,
                                   std::uint32_t h = 2) {
  sensor_msgs::PointCloud2 c;
  std::uint32_t offset = 0;
  for (const auto& f : fields) {
    PointField pf;
    pf.name = f.first;
    pf.datatype = f.second;
    pf.offset = offset;
    pf.count = 1;
    offset += f.second == PointField::FLOAT64 ? 8 : 4;
    c.fields.push_back(pf);
  }
  c.width = w;
  c.height = h;
  c.point_step = offset;
  c.row_step = w * offset;
  c.data.resize(c.row_step * h);
  return c;
}

std::string errorOf(const sensor_msgs::PointCloud2& c) {
  try {
    viewOf(c);
  } catch (const std::invalid_argument& e) { return e.what(); }
  return "";
}

}  // namespace

TEST(PointCloud2View, FindsFieldsInAnyOrder) {
  auto c = cloudWith({{"rgb", PointField::FLOAT32},
                      {"z", PointField::FLOAT32},
                      {"x", PointField::FLOAT32},
                      {"intensity", PointField::FLOAT32},
                      {"y", PointField::FLOAT32}});
  const PointCloudView v = viewOf(c);
  EXPECT_EQ(v.x_offset, 8u);
  EXPECT_EQ(v.y_offset, 16u);
  EXPECT_EQ(v.z_offset, 4u);
  EXPECT_EQ(v.point_step, 20u);
  EXPECT_EQ(v.width, 4u);
  EXPECT_EQ(v.height, 2u);
  EXPECT_TRUE(v.organized());
}

TEST(PointCloud2View, RejectsCloudsItCannotRead) {
  EXPECT_NE(errorOf(cloudWith({{"x", PointField::FLOAT32}, {"y", PointField::FLOAT32}})).find("no float32 x, y and z"),
            std::string::npos);
  EXPECT_NE(errorOf(cloudWith({{"x", PointField::FLOAT64}, {"y", PointField::FLOAT32}, {"z", PointField::FLOAT32}}))
                .find("not a float32"),
            std::string::npos);
  auto big = cloudWith({{"x", PointField::FLOAT32}, {"y", PointField::FLOAT32}, {"z", PointField::FLOAT32}});
  big.is_bigendian = true;
  EXPECT_NE(errorOf(big).find("big-endian"), std::string::npos);
  auto short_data = cloudWith({{"x", PointField::FLOAT32}, {"y", PointField::FLOAT32}, {"z", PointField::FLOAT32}});
  short_data.data.resize(10);
  EXPECT_NE(errorOf(short_data).find("shorter"), std::string::npos);
}

TEST(PointCloud2View, DescribesPackedXyzClouds) {
  sensor_msgs::PointCloud2 c;
  c.data.resize(12 * 5);
  describeXyzCloud(c);
  EXPECT_EQ(c.width, 5u);
  EXPECT_EQ(c.height, 1u);
  EXPECT_EQ(c.row_step, 60u);
  const PointCloudView v = viewOf(c);
  EXPECT_EQ(v.size(), 5u);
  EXPECT_FALSE(v.organized());
}
