// The bridge between sensor_msgs/PointCloud2 and the ROS-free cores: a checked view of a message,
// and the x/y/z-only cloud the perception nodelets publish.
#pragma once

#include <sensor_msgs/PointCloud2.h>

#include "footpath_nav/perception/point_cloud_view.h"

namespace footpath_nav {

// Throws std::invalid_argument naming what is wrong (no float32 x/y/z fields, big-endian data,
// a buffer shorter than width/height/steps say) and what to do about it.
PointCloudView viewOf(const sensor_msgs::PointCloud2& cloud);

// Sets the fields, steps and size of `cloud` for packed float32 x, y, z points already in
// cloud.data (an unorganized cloud: height 1).
void describeXyzCloud(sensor_msgs::PointCloud2& cloud);

}  // namespace footpath_nav
