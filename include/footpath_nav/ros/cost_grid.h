// footpath_nav/CostGrid, the Costmap's exact 0-255 cells (msg/CostGrid.msg), to and from the
// ROS-free grid.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <ros/time.h>

#include "footpath_nav/CostGrid.h"
#include "footpath_nav/costmap/costmap_grid.h"

namespace footpath_nav {

// The grid's geometry as nav_msgs/MapMetaData (what CostGrid and OccupancyGrid both carry).
nav_msgs::MapMetaData mapMetaData(const costmap::CostmapGrid& grid, const ros::Time& stamp);

// `footpath`, when given, the per-cell seen-as-footpath flags (the grid's size).
CostGrid::Ptr toCostGrid(const costmap::CostmapGrid& grid, const std::string& frame, const ros::Time& stamp,
                         const std::vector<std::uint8_t>* footpath = nullptr);

// The grid of `msg`, or false with `error` naming what is wrong (no cells, a resolution not > 0,
// a cell count other than width * height, an origin not finite, footpath flags of another count).
// `footpath`, when given, gets the footpath flags as a grid of the same geometry: FREE_SPACE where
// the camera has seen footpath, LETHAL_OBSTACLE elsewhere; no cells when the message has none.
bool fromCostGrid(const CostGrid& msg, costmap::CostmapGrid& grid, std::string& error,
                  costmap::CostmapGrid* footpath = nullptr);

}  // namespace footpath_nav
