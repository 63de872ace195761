#include "footpath_nav/ros/walker_array.h"

#include <cmath>

#include <boost/make_shared.hpp>

namespace footpath_nav {

WalkerArray::Ptr toWalkerArray(const std::vector<std::pair<int, planning::MovingDisc>>& walkers,
                               const std::string& frame, const ros::Time& stamp) {
  auto msg = boost::make_shared<WalkerArray>();
  msg->header.frame_id = frame;
  msg->header.stamp = stamp;
  msg->walkers.reserve(walkers.size());
  for (const auto& [id, d] : walkers) {
    Walker w;
    w.id = id;
    w.position.x = d.x, w.position.y = d.y;
    w.velocity.x = d.vx, w.velocity.y = d.vy;
    w.radius = d.radius;
    for (const auto& t : d.turns) {
      geometry_msgs::Point p;
      p.x = t.x(), p.y = t.y();
      w.turns.push_back(p);
    }
    w.wait = d.wait;
    w.turn_wait = d.turn_wait;
    w.position_sigma = d.position_sigma, w.velocity_sigma = d.velocity_sigma;
    msg->walkers.push_back(std::move(w));
  }
  return msg;
}

DecodedWalkers fromWalkerArray(const WalkerArray& msg, const std::string& frame) {
  DecodedWalkers out;
  out.stamp = msg.header.stamp;
  if (msg.header.frame_id != frame) {
    out.foreign_frame = msg.header.frame_id;
    return out;
  }
  for (const auto& w : msg.walkers) {
    bool ok = std::isfinite(w.position.x) && std::isfinite(w.position.y) && std::isfinite(w.velocity.x) &&
              std::isfinite(w.velocity.y) && std::isfinite(w.radius) && w.radius > 0.0 && std::isfinite(w.wait) &&
              w.wait >= 0.0 && std::isfinite(w.turn_wait) && w.turn_wait >= 0.0 && std::isfinite(w.position_sigma) &&
              w.position_sigma >= 0.0 && std::isfinite(w.velocity_sigma) && w.velocity_sigma >= 0.0;
    for (const auto& t : w.turns) ok = ok && std::isfinite(t.x) && std::isfinite(t.y);
    if (!ok) {
      ++out.malformed;
      continue;
    }
    planning::MovingDisc d;
    d.x = w.position.x, d.y = w.position.y;
    d.vx = w.velocity.x, d.vy = w.velocity.y;
    d.radius = w.radius;
    for (const auto& t : w.turns) d.turns.emplace_back(t.x, t.y);
    d.wait = w.wait;
    d.turn_wait = w.turn_wait;
    d.position_sigma = w.position_sigma, d.velocity_sigma = w.velocity_sigma;
    out.walkers.push_back(std::move(d));
  }
  return out;
}

}  // namespace footpath_nav
