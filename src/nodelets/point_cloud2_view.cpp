#include "footpath_nav/ros/point_cloud2_view.h"

#include <stdexcept>
#include <string>

namespace footpath_nav {

PointCloudView viewOf(const sensor_msgs::PointCloud2& cloud) {
  if (cloud.is_bigendian) throw std::invalid_argument("the cloud is big-endian; republish it little-endian");
  PointCloudView view;
  bool found[3] = {false, false, false};
  std::uint32_t* offsets[3] = {&view.x_offset, &view.y_offset, &view.z_offset};
  static const char* names[3] = {"x", "y", "z"};
  for (const auto& field : cloud.fields) {
    for (int axis = 0; axis < 3; ++axis) {
      if (field.name != names[axis]) continue;
      if (field.datatype != sensor_msgs::PointField::FLOAT32 || field.offset + 4 > cloud.point_step)
        throw std::invalid_argument(std::string("the cloud's '") + names[axis] +
                                    "' field is not a float32 inside the point; publish x, y, z as FLOAT32");
      *offsets[axis] = field.offset;
      found[axis] = true;
    }
  }
  if (!(found[0] && found[1] && found[2]))
    throw std::invalid_argument("the cloud has no float32 x, y and z fields (it has " +
                                std::to_string(cloud.fields.size()) +
                                " fields); publish a point cloud with x, y, z, e.g. depth_registered/points");
  if (cloud.width == 0 || cloud.height == 0) {
    view.data = cloud.data.data();
    view.point_step = cloud.point_step;
    view.row_step = cloud.row_step;
    return view;  // empty: valid, nothing to read
  }
  if (std::size_t(cloud.width) * cloud.point_step > cloud.row_step ||
      std::size_t(cloud.height) * cloud.row_step > cloud.data.size())
    throw std::invalid_argument("the cloud's data (" + std::to_string(cloud.data.size()) +
                                " bytes) is shorter than width x height x point_step / row_step say (" +
                                std::to_string(cloud.width) + "x" + std::to_string(cloud.height) + ", " +
                                std::to_string(cloud.point_step) + ", " + std::to_string(cloud.row_step) +
                                "); the publisher is broken");
  view.data = cloud.data.data();
  view.width = cloud.width;
  view.height = cloud.height;
  view.point_step = cloud.point_step;
  view.row_step = cloud.row_step;
  return view;
}

void describeXyzCloud(sensor_msgs::PointCloud2& cloud) {
  static const char* names[3] = {"x", "y", "z"};
  cloud.fields.resize(3);
  for (int i = 0; i < 3; ++i) {
    cloud.fields[i].name = names[i];
    cloud.fields[i].offset = 4 * i;
    cloud.fields[i].datatype = sensor_msgs::PointField::FLOAT32;
    cloud.fields[i].count = 1;
  }
  cloud.point_step = 12;
  cloud.height = 1;
  cloud.width = cloud.data.size() / cloud.point_step;
  cloud.row_step = cloud.width * cloud.point_step;
  cloud.is_bigendian = false;
  cloud.is_dense = true;  // invalid points were dropped
}

}  // namespace footpath_nav
