// footpath_nav/CostGrid, the Costmap's exact 0-255 cells (msg/CostGrid.msg), to and from the
// ROS-free grid.
#pragma once

#include <string>

#include <ros/time.h>

#include "footpath_nav/CostGrid.h"
#include "footpath_nav/costmap/costmap_grid.h"

namespace footpath_nav {

// The grid's geometry as nav_msgs/MapMetaData (what CostGrid and OccupancyGrid both carry).
nav_msgs::MapMetaData mapMetaData(const costmap::CostmapGrid& grid, const ros::Time& stamp);

CostGrid::Ptr toCostGrid(const costmap::CostmapGrid& grid, const std::string& frame, const ros::Time& stamp);

// The grid of `msg`, or false with `error` naming what is wrong (no cells, a resolution not > 0,
// a cell count other than width * height, an origin not finite).
bool fromCostGrid(const CostGrid& msg, costmap::CostmapGrid& grid, std::string& error);

}  // namespace footpath_nav
