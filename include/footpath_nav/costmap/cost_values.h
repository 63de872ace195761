// costmap_2d's cell values, so our grids read the same in rviz and to move_base users.
#pragma once

#include <cstdint>

namespace footpath_nav {
namespace costmap {

constexpr std::uint8_t FREE_SPACE = 0;
constexpr std::uint8_t INSCRIBED_INFLATED_OBSTACLE = 253;  // the footprint's centre here = collision
constexpr std::uint8_t LETHAL_OBSTACLE = 254;
constexpr std::uint8_t NO_INFORMATION = 255;

// nav_msgs/OccupancyGrid value of a cost, as costmap_2d's publisher maps it: 0 free, 100 lethal,
// 99 inscribed, 1..98 scaled, -1 unknown.
inline std::int8_t occupancyOf(std::uint8_t cost) {
  if (cost == NO_INFORMATION) return -1;
  if (cost == LETHAL_OBSTACLE) return 100;
  if (cost == INSCRIBED_INFLATED_OBSTACLE) return 99;
  if (cost == FREE_SPACE) return 0;
  return std::int8_t(1 + (97 * (cost - 1)) / 251);
}

// The inverse, for a planner reading a published costmap: exact for free, inscribed, lethal and
// unknown; the scaled band comes back to within one step.
inline std::uint8_t costOf(std::int8_t occupancy) {
  if (occupancy < 0) return NO_INFORMATION;
  if (occupancy >= 100) return LETHAL_OBSTACLE;
  if (occupancy == 99) return INSCRIBED_INFLATED_OBSTACLE;
  if (occupancy == 0) return FREE_SPACE;
  return std::uint8_t(1 + (251 * (occupancy - 1) + 96) / 97);
}

}  // namespace costmap
}  // namespace footpath_nav
