#include "footpath_nav/ros/walker_markers.h"

#include <boost/make_shared.hpp>
#include <cstdio>

namespace footpath_nav {
namespace {
const char* const kArrows = "moving_obstacles";
const char* const kTurns = "walker_turns";
const char* const kWait = "walker_wait";
const char* const kTurnWait = "walker_turn_wait";

geometry_msgs::Point point(double x, double y, double z) {
  geometry_msgs::Point p;
  p.x = x, p.y = y, p.z = z;
  return p;
}

// A TEXT_VIEW_FACING marker `text` in `ns`, `height` m over the walker of `arrow` (same id).
visualization_msgs::Marker textOver(const visualization_msgs::Marker& arrow, const char* ns, double height,
                                    const char* text) {
  visualization_msgs::Marker m = arrow;
  m.ns = ns;
  m.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
  m.points.clear();
  m.pose.position = point(arrow.points[0].x, arrow.points[0].y, height);
  m.text = text;
  m.scale.x = m.scale.y = 0.0, m.scale.z = 0.3;
  return m;
}
}  // namespace

visualization_msgs::MarkerArray::Ptr encodeWalkers(const std::vector<std::pair<int, planning::MovingDisc>>& walkers,
                                                   const std::string& frame, const ros::Time& stamp) {
  auto msg = boost::make_shared<visualization_msgs::MarkerArray>();
  visualization_msgs::Marker clear;
  clear.header.frame_id = frame;
  clear.header.stamp = stamp;
  clear.ns = kArrows;
  clear.action = visualization_msgs::Marker::DELETEALL;
  msg->markers.push_back(clear);
  for (const auto& [id, d] : walkers) {
    visualization_msgs::Marker m;
    m.header = clear.header;
    m.ns = kArrows;
    m.id = id;
    m.type = visualization_msgs::Marker::ARROW;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.points = {point(d.x, d.y, 0.5), point(d.x + d.vx, d.y + d.vy, 0.5)};
    m.scale.x = 2.0 * d.radius, m.scale.y = 2.0 * d.radius + 0.1, m.scale.z = 0.2;
    m.color.r = 1.0f, m.color.g = 0.4f, m.color.a = 0.8f;
    m.lifetime = ros::Duration(1.0);
    msg->markers.push_back(m);
    char text[40];
    if (d.wait > 0.0) {
      std::snprintf(text, sizeof(text), "waits %.2f s", d.wait);
      msg->markers.push_back(textOver(m, kWait, 1.2, text));
    }
    if (d.turn_wait > 0.0) {
      std::snprintf(text, sizeof(text), "stands %.2f s at turns", d.turn_wait);
      msg->markers.push_back(textOver(m, kTurnWait, 1.5, text));
    }
    if (!d.turns.empty()) {
      visualization_msgs::Marker turns = m;
      turns.ns = kTurns;
      turns.type = visualization_msgs::Marker::SPHERE_LIST;
      turns.points.clear();
      for (const auto& t : d.turns) turns.points.push_back(point(t.x(), t.y(), 0.5));
      turns.scale.x = turns.scale.y = turns.scale.z = 0.2;
      turns.color.r = 1.0f, turns.color.g = 0.8f, turns.color.b = 0.0f, turns.color.a = 0.8f;
      msg->markers.push_back(turns);
    }
  }
  return msg;
}

}  // namespace footpath_nav
