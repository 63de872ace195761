// Parameters read as NodeHandle::param reads them, with the code's default recorded beside them
// under the handle's `defaults/` namespace (e.g. /costmap/inflation/defaults/inflation_radius), so
// that `rosparam get` shows what an unset parameter falls back to and a test can hold every shipped
// yaml to the code (test/rostest/test_param_defaults.py).
#pragma once

#include <ros/node_handle.h>

#include <string>

namespace footpath_nav {

template <class T>
struct Identity {
  using type = T;
};

// As nh.param(name, value, fallback); the fallback converts to the value's type (0 for a double).
template <class T>
void readParam(const ros::NodeHandle& nh, const std::string& name, T& value,
               const typename Identity<T>::type& fallback) {
  nh.param(name, value, fallback);
  nh.setParam("defaults/" + name, fallback);
}

}  // namespace footpath_nav
