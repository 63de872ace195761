// Reads costmap_2d's footprint params: `footprint` (string "[[x, y], ...]" or a list of pairs) or
// `robot_radius`, then `footprint_padding`.
#pragma once

#include <ros/node_handle.h>

#include "footpath_nav/costmap/footprint.h"

namespace footpath_nav {

// The padded footprint, which the costmap and the planner plan with; `body`, when given, gets the
// footprint before padding: the robot itself, for the planner's touching-an-obstacle stop.
// Throws std::invalid_argument naming the param and the problem.
costmap::Polygon readFootprint(ros::NodeHandle& nh, costmap::Polygon* body = nullptr);

}  // namespace footpath_nav
