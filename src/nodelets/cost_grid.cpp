#include "footpath_nav/ros/cost_grid.h"

#include <cmath>

#include <boost/make_shared.hpp>

#include "footpath_nav/costmap/cost_values.h"

namespace footpath_nav {

nav_msgs::MapMetaData mapMetaData(const costmap::CostmapGrid& grid, const ros::Time& stamp) {
  nav_msgs::MapMetaData info;
  info.map_load_time = stamp;
  info.resolution = float(grid.resolution());
  info.width = grid.sizeX();
  info.height = grid.sizeY();
  info.origin.position.x = grid.originX();
  info.origin.position.y = grid.originY();
  info.origin.orientation.w = 1.0;
  return info;
}

CostGrid::Ptr toCostGrid(const costmap::CostmapGrid& grid, const std::string& frame, const ros::Time& stamp) {
  auto msg = boost::make_shared<CostGrid>();
  msg->header.frame_id = frame;
  msg->header.stamp = stamp;
  msg->info = mapMetaData(grid, stamp);
  msg->data = grid.cells();
  return msg;
}

bool fromCostGrid(const CostGrid& msg, costmap::CostmapGrid& grid, std::string& error) {
  const auto& info = msg.info;
  if (info.width == 0 || info.height == 0) return error = "it has no cells", false;
  if (!(info.resolution > 0.f) || !std::isfinite(info.resolution))
    return error = "its resolution is " + std::to_string(info.resolution) + ", not > 0", false;
  if (msg.data.size() != std::size_t(info.width) * info.height)
    return error = std::to_string(msg.data.size()) + " cells for " + std::to_string(info.width) + " x " +
                   std::to_string(info.height),
           false;
  if (!std::isfinite(info.origin.position.x) || !std::isfinite(info.origin.position.y))
    return error = "its origin is not finite", false;
  grid = costmap::CostmapGrid(info.width, info.height, info.resolution, info.origin.position.x, info.origin.position.y,
                              costmap::NO_INFORMATION);
  grid.cells() = msg.data;
  return true;
}

}  // namespace footpath_nav
