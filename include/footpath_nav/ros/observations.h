// Sensor messages -> costmap observations in the global frame (the costmap core is ROS-free).
#pragma once

#include <Eigen/Geometry>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>

#include "footpath_nav/costmap/obstacle_layer.h"

namespace footpath_nav {

// Returns in range_min..range_max become points; with inf_is_valid, +inf (no return) and beams
// past range_max become clear-only points at raytrace_range along the beam, as costmap_2d's
// inf_is_valid. NaN, -inf (REP-117: too close) and too-short returns are dropped.
void scanToObservation(const sensor_msgs::LaserScan& scan, const Eigen::Isometry3f& global_from_sensor,
                       bool inf_is_valid, double raytrace_range, costmap::Observation& out);

// Every valid x, y, z point; throws std::invalid_argument for clouds it cannot read.
void cloudToObservation(const sensor_msgs::PointCloud2& cloud, const Eigen::Isometry3f& global_from_sensor,
                        costmap::Observation& out);

}  // namespace footpath_nav
