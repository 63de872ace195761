// footpath_nav/WalkerArray, the Costmap's tracked walkers as the Planner reads them (msg/Walker.msg).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <ros/time.h>

#include "footpath_nav/WalkerArray.h"
#include "footpath_nav/planning/trajectory_rollout.h"

namespace footpath_nav {

// (track id, walker) pairs, already moved on to `stamp`, in `frame`.
WalkerArray::Ptr toWalkerArray(const std::vector<std::pair<int, planning::MovingDisc>>& walkers,
                               const std::string& frame, const ros::Time& stamp);

struct DecodedWalkers {
  std::vector<planning::MovingDisc> walkers;
  ros::Time stamp;  // the walkers are where they are at it
  std::string foreign_frame;  // the array's frame when it is not the one asked for (then no walkers)
  std::size_t malformed = 0;  // walkers dropped: a value not finite, a radius not > 0, a wait or sigma < 0
};

// The walkers of `msg` when it is in `frame`.
DecodedWalkers fromWalkerArray(const WalkerArray& msg, const std::string& frame);

}  // namespace footpath_nav
