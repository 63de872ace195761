// The costmap's ~moving_obstacles MarkerArray: its walkers as rviz draws them (the Planner reads
// ~walkers, ros/walker_array.h). Per walker (all in one frame, lifetime 1 s):
// - ARROW, ns moving_obstacles, from where it is to where it will be in 1 s; scale.x its diameter;
// - SPHERE_LIST, ns walker_turns, same id: where it turned back before (a pacer's ends) or will
//   turn (a wall ahead on its way, costmap/walker_motion.h);
// - TEXT_VIEW_FACING "waits T s", ns walker_wait, same id: the s it is expected to stand yet;
// - TEXT_VIEW_FACING "stands T s at turns", ns walker_turn_wait, same id: the s it is expected to
//   stand at each turn (a pacer seen to stand at its ends).
// A DELETEALL first clears the last array's markers in rviz.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include "footpath_nav/planning/trajectory_rollout.h"

namespace footpath_nav {

// (track id, walker) pairs, already moved on to `stamp`.
visualization_msgs::MarkerArray::Ptr encodeWalkers(const std::vector<std::pair<int, planning::MovingDisc>>& walkers,
                                                   const std::string& frame, const ros::Time& stamp);

}  // namespace footpath_nav
