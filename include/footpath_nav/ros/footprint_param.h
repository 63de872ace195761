// Reads costmap_2d's footprint params: `footprint` (string "[[x, y], ...]" or a list of pairs) or
// `robot_radius`, then `footprint_padding`.
#pragma once

#include <ros/node_handle.h>

#include "footpath_nav/costmap/footprint.h"

namespace footpath_nav {

// Throws std::invalid_argument naming the param and the problem.
costmap::Polygon readFootprint(ros::NodeHandle& nh);

}  // namespace footpath_nav
