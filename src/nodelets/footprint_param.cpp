#include "footpath_nav/ros/footprint_param.h"
#include "footpath_nav/ros/param_defaults.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace footpath_nav {

costmap::Polygon readFootprint(ros::NodeHandle& nh, costmap::Polygon* body) {
  costmap::Polygon footprint;
  XmlRpc::XmlRpcValue value;
  if (nh.getParam("footprint", value)) {
    std::ostringstream text;
    if (value.getType() == XmlRpc::XmlRpcValue::TypeString) {
      text << std::string(value);
    } else if (value.getType() == XmlRpc::XmlRpcValue::TypeArray) {
      // A YAML list of [x, y] pairs: write it in the string form and parse that.
      text << '[';
      for (int i = 0; i < value.size(); ++i) {
        if (value[i].getType() != XmlRpc::XmlRpcValue::TypeArray || value[i].size() != 2)
          throw std::invalid_argument(nh.resolveName("footprint") + ": point " + std::to_string(i) + " is not [x, y]");
        text << (i ? ", [" : "[");
        for (int j = 0; j < 2; ++j) {
          const auto& c = value[i][j];
          if (c.getType() != XmlRpc::XmlRpcValue::TypeDouble && c.getType() != XmlRpc::XmlRpcValue::TypeInt)
            throw std::invalid_argument(nh.resolveName("footprint") + ": point " + std::to_string(i) +
                                        " is not numeric");
          text << (j ? ", " : "") << (c.getType() == XmlRpc::XmlRpcValue::TypeInt ? double(int(c)) : double(c));
        }
        text << ']';
      }
      text << ']';
    } else {
      throw std::invalid_argument(nh.resolveName("footprint") + " must be a list of [x, y] points or its string form");
    }
    try {
      footprint = costmap::parseFootprint(text.str());
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(nh.resolveName("footprint") + ": " + e.what());
    }
  } else {
    double radius;
    readParam(nh, "robot_radius", radius, 0.46);
    try {
      footprint = costmap::circleFootprint(radius);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(nh.resolveName("robot_radius") + ": " + e.what());
    }
  }
  double padding;
  readParam(nh, "footprint_padding", padding, 0.1);
  if (!std::isfinite(padding) || padding < 0.0)
    throw std::invalid_argument(nh.resolveName("footprint_padding") + " must be a finite distance >= 0 (m)");
  if (body) *body = footprint;
  return costmap::padFootprint(footprint, padding);
}

}  // namespace footpath_nav
