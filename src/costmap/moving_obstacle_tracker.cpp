#include "footpath_nav/costmap/moving_obstacle_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>
#include <unordered_map>

namespace footpath_nav {
namespace costmap {

MovingObstacleTracker::MovingObstacleTracker(const MovingObstacleConfig& c) : config_(c) {
  if (!(c.cluster_cell > 0.0)) throw std::invalid_argument("cluster_cell must be > 0");
  if (c.min_points < 1) throw std::invalid_argument("min_points must be >= 1");
  if (!(c.max_radius > 0.0)) throw std::invalid_argument("max_radius must be > 0");
  if (!(c.max_speed > 0.0)) throw std::invalid_argument("max_speed must be > 0");
  if (!(c.min_speed >= 0.0)) throw std::invalid_argument("min_speed must be >= 0");
  if (!(c.history > 0.0) || !(c.min_history > 0.0) || c.min_history > c.history)
    throw std::invalid_argument("need 0 < min_history <= history");
  if (!(c.track_timeout > 0.0)) throw std::invalid_argument("track_timeout must be > 0");
  if (!(c.turn_memory >= 0.0)) throw std::invalid_argument("turn_memory must be >= 0");
  if (!(c.first_stand >= 0.0)) throw std::invalid_argument("first_stand must be >= 0");
}

void MovingObstacleTracker::clear() {
  track_state_.clear();
  lost_.clear();
  tracks_.clear();
  last_stamp_ = -1e18;
}

std::vector<MovingObstacleTracker::Cluster> MovingObstacleTracker::cluster(const std::vector<Eigen::Vector2f>& points,
                                                                           const Eigen::Vector2f& origin,
                                                                           double range) const {
  // Cells keyed by (ix, iy) with their point counts; flood fill labels each with its cluster.
  const double s = config_.cluster_cell;
  auto key = [](long long ix, long long iy) { return (ix << 32) ^ (iy & 0xffffffffLL); };
  auto cellCentre = [s](const std::pair<long long, long long>& m) {
    return Eigen::Vector2f(float((m.first + 0.5) * s), float((m.second + 0.5) * s));
  };
  std::unordered_map<long long, int> count;
  std::vector<std::pair<long long, long long>> cells;
  std::vector<std::pair<long long, int>> kept;  // (cell key, index in points)
  const float range2 = float(range * range);
  for (int i = 0; i < int(points.size()); ++i) {
    const auto& p = points[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || (p - origin).squaredNorm() > range2) continue;
    const long long ix = std::llround(std::floor(p.x() / s)), iy = std::llround(std::floor(p.y() / s));
    if (count[key(ix, iy)]++ == 0) cells.emplace_back(ix, iy);
    kept.emplace_back(key(ix, iy), i);
  }
  // Components of 8-connected cells, each with its points.
  std::unordered_map<long long, int> label;  // cell -> component
  std::vector<std::vector<std::pair<long long, long long>>> component_cells;
  std::vector<std::pair<long long, long long>> stack;
  for (const auto& c0 : cells) {
    if (label.count(key(c0.first, c0.second))) continue;
    const int id = int(component_cells.size());
    component_cells.emplace_back();
    stack.assign(1, c0);
    label[key(c0.first, c0.second)] = id;
    while (!stack.empty()) {
      const auto c = stack.back();
      stack.pop_back();
      component_cells[id].push_back(c);
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy) {
          const long long k = key(c.first + dx, c.second + dy);
          if (!count.count(k) || label.count(k)) continue;
          label[k] = id;
          stack.emplace_back(c.first + dx, c.second + dy);
        }
    }
  }
  std::vector<std::vector<int>> component_points(component_cells.size());
  for (const auto& [k, i] : kept) component_points[label[k]].push_back(i);

  std::vector<std::vector<int>> members_of;
  std::vector<Eigen::Vector2f> middles;  // of each cluster's cells
  const float edge = float(range - 2.0 * s);
  for (int id = 0; id < int(component_cells.size()); ++id) {
    const auto& cells_of = component_cells[id];
    if (int(component_points[id].size()) < config_.min_points) continue;
    if (std::any_of(cells_of.begin(), cells_of.end(),
                    [&](const auto& m) { return (cellCentre(m) - origin).norm() > edge; }))
      continue;  // cut by the range: its visible part moves with the sensor
    Eigen::Vector2f middle = Eigen::Vector2f::Zero();
    for (const auto& m : cells_of) middle += cellCentre(m);
    middles.push_back(middle / float(cells_of.size()));
    members_of.push_back(std::move(component_points[id]));
  }

  // A sensor sees the near side of a walker only: the middle of those points lies ~0.4 radii
  // short of its centre. Its width across the line of sight is its diameter, so the centre lies
  // half that beyond the nearest point (half the depth, for a thing seen end-on that is deeper
  // than wide). The radius then covers every point.
  std::vector<Cluster> out;
  for (int ci = 0; ci < int(middles.size()); ++ci) {
    Eigen::Vector2f u = middles[ci] - origin;
    u = u.norm() > 1e-6f ? Eigen::Vector2f(u.normalized()) : Eigen::Vector2f(1.f, 0.f);
    const Eigen::Vector2f across(-u.y(), u.x());
    float near = 1e30f, far = -1e30f, lo = 1e30f, hi = -1e30f;
    for (int i : members_of[ci]) {
      const Eigen::Vector2f d = points[i] - origin;
      near = std::min(near, d.dot(u)), far = std::max(far, d.dot(u));
      lo = std::min(lo, d.dot(across)), hi = std::max(hi, d.dot(across));
    }
    const float half = 0.5f * std::max(hi - lo, far - near);
    const Eigen::Vector2f centre = origin + u * (near + half) + across * (0.5f * (lo + hi));
    float radius = 0.f;
    for (int i : members_of[ci]) radius = std::max(radius, (points[i] - centre).norm());
    if (radius > config_.max_radius) continue;
    out.push_back({centre, radius, int(members_of[ci].size())});
  }
  return out;
}

namespace {
// Velocity of the least-squares line through the centres stamped `since` or later (one noisy
// centre moves it little); false with fewer than 3 of them. With `sigma`: the residuals' standard
// deviation per axis (m) and the velocity's standard error per axis (m/s), the line's two
// parameters per axis taken from the n points' degrees of freedom.
bool lineVelocity(const std::vector<std::pair<double, Eigen::Vector2f>>& h, double since, Eigen::Vector2d* v,
                  Eigen::Vector2d* sigma = nullptr) {
  double mt = 0;
  Eigen::Vector2d mp = Eigen::Vector2d::Zero();
  int n = 0;
  for (const auto& e : h)
    if (e.first >= since) mt += e.first, mp += e.second.cast<double>(), ++n;
  if (n < 3) return false;
  mt /= n, mp /= double(n);
  double stt = 0;
  Eigen::Vector2d stp = Eigen::Vector2d::Zero();
  for (const auto& e : h)
    if (e.first >= since)
      stt += (e.first - mt) * (e.first - mt), stp += (e.first - mt) * (e.second.cast<double>() - mp);
  if (stt <= 0) return false;
  *v = stp / stt;
  if (sigma) {
    double sse = 0;
    for (const auto& e : h)
      if (e.first >= since) sse += (e.second.cast<double>() - mp - *v * (e.first - mt)).squaredNorm();
    const double s = n > 2 ? std::sqrt(sse / (2.0 * (n - 2))) : 0.0;
    *sigma = Eigen::Vector2d(s, s / std::sqrt(stt));
  }
  return true;
}
}  // namespace

bool MovingObstacleTracker::fitVelocity(Track& t) const {
  auto& h = t.history;
  const double span = h.back().first - h.front().first;
  t.state.velocity.setZero();
  t.state.moving = false;
  t.state.position_sigma = t.state.velocity_sigma = 0.f;
  Eigen::Vector2d v, sigma;
  if (span < config_.min_history || !lineVelocity(h, h.front().first, &v, &sigma)) return false;
  if (!(v.norm() <= config_.max_speed)) return false;
  t.state.velocity = v.cast<float>();
  t.state.position_sigma = float(sigma.x()), t.state.velocity_sigma = float(sigma.y());
  t.state.moving = v.norm() >= config_.min_speed;
  return t.state.moving;
}

void MovingObstacleTracker::publishTurns(Track& t) {
  t.state.turns.clear();
  for (const auto& e : t.turns) t.state.turns.push_back(e.second);
}

void MovingObstacleTracker::fit(Track& t) const {
  const double now = t.history.back().first;
  t.state.wait = 0.0;
  // Still on the same leg: moving at the last fit or the one before (a single slow fit is
  // noise; counted in fits, not seconds, as scans come at any rate).
  const bool was_moving = t.moving_fits > 0;
  const bool moving_fit = fitVelocity(t);
  t.moving_fits = moving_fit ? 2 : std::max(0, t.moving_fits - 1);
  if (moving_fit) {
    if (t.standing) {
      // Off again after standing: how long it stood (the fit's lag is about the same stopping
      // and starting, so the gap in "moving" measures it).
      const double stood = now - t.moving_stamp;
      t.stand = std::max(t.stand, stood);
      // The shortest real stand (a fit window or more; shorter are turns and noise) is what it is
      // expected to stand next: the longest would have the robot start across its way as it
      // set off after a short one.
      if (stood >= config_.history)
        t.shortest_stand = t.shortest_stand < 0.0 ? stood : std::min(t.shortest_stand, stood);
      t.standing = false;
    }
    if (!was_moving) t.leg_start = now, t.speed = 0.f;
    const Eigen::Vector2f heading = t.state.velocity.normalized();
    if (t.heading.squaredNorm() > 0.f && heading.dot(t.heading) < -0.5f) {
      // Turned back: it turned at the centre furthest along the old heading. The fit over the
      // turn lags (it averages both ways), so refit from there on.
      std::size_t at = 0;
      for (std::size_t i = 1; i < t.history.size(); ++i)
        if (t.history[i].second.dot(t.heading) > t.history[at].second.dot(t.heading)) at = i;
      const Eigen::Vector2f place = t.history[at].second;
      // The same end again replaces its older record; a pacer keeps its two ends.
      t.turns.erase(std::remove_if(t.turns.begin(), t.turns.end(),
                                   [&](const auto& e) { return (e.second - place).norm() < 1.0f; }),
                    t.turns.end());
      t.turns.emplace_back(t.history[at].first, place);
      if (t.turns.size() > 2) t.turns.erase(t.turns.begin());
      t.history.erase(t.history.begin(), t.history.begin() + long(at));
      fitVelocity(t);
      t.speed = 0.f, t.leg_start = now;  // a new leg
    }
    t.heading = heading;
    // The leg's top speed: the fit reads slower as it nears a turn.
    if (t.state.moving) t.speed = std::max(t.speed, t.state.velocity.norm()), t.moving_stamp = now;
  } else if (t.speed > 0.f && t.moving_stamp - t.leg_start >= 1.0) {
    // Stopped (or turning: the fit reads slow for half a second over a turn, in which the
    // planner would think the way clear) after walking a second or more: it is expected to walk
    // back the way it came at the speed it went, to the other end of a pacer's two when it is at
    // one. A walker seen to stand before is expected to stand as long as its shortest stand, less
    // a fit window (the fit sees it stop about half a window late; the other half is margin);
    // after first_stand s (or twice its longest stand + 1 s) it is static.
    const double stood = now - t.moving_stamp;
    if (stood < std::max(config_.first_stand, 2.0 * t.stand + 1.0)) {
      Eigen::Vector2f back = -t.heading;
      if (t.turns.size() == 2)
        for (int i = 0; i < 2; ++i) {
          const Eigen::Vector2f to = t.turns[1 - i].second - t.turns[i].second;
          if ((t.turns[i].second - t.state.position).norm() < 0.6f && to.norm() > 0.5f) back = to.normalized();
        }
      if (back.squaredNorm() > 0.f) {
        t.state.velocity = back * t.speed;
        t.state.moving = true;
        t.standing = true;
        t.state.wait = std::max(0.0, t.shortest_stand - stood - config_.history);
      }
    }
  }
  // Turning back, seen early: the fit over `history` flips 0.8 s after a walker turns (it
  // averages both ways), and indoor_corridors' walker came head-on at the robot in that time. The
  // last turn_window s alone already head back (their noise, ~0.2 m/s over 0.35 s, is far below a
  // walker's speed).
  Eigen::Vector2d recent;
  if (config_.turn_window > 0.0 && t.speed > 0.f && t.heading.squaredNorm() > 0.f &&
      lineVelocity(t.history, now - config_.turn_window, &recent) &&
      recent.dot(t.heading.cast<double>()) < -std::max(0.5 * t.speed, config_.min_speed)) {
    t.state.velocity = -t.heading * t.speed;
    t.state.moving = true;
    t.state.wait = 0.0;
  }
  t.turns.erase(std::remove_if(t.turns.begin(), t.turns.end(),
                               [&](const auto& e) { return now - e.first > config_.turn_memory; }),
                t.turns.end());
  t.state.turn_wait = t.shortest_stand > 0.0 ? std::max(0.0, t.shortest_stand - config_.history) : 0.0;
  publishTurns(t);
}

bool MovingObstacleTracker::update(const std::vector<Eigen::Vector2f>& points, double stamp,
                                   const Eigen::Vector2f& origin, double range) {
  if (stamp <= last_stamp_) return false;
  last_stamp_ = stamp;
  const auto clusters = cluster(points, origin, range);

  // Greedy nearest-first association inside a gate that grows with the time since each track
  // was last seen.
  std::vector<std::tuple<float, int, int>> pairs;
  for (int ti = 0; ti < int(track_state_.size()); ++ti) {
    const auto& st = track_state_[ti].state;
    const double since = stamp - st.last_seen;
    const Eigen::Vector2f predicted = st.position + st.velocity * float(since);
    const float gate = float(0.3 + config_.max_speed * since);
    for (int ci = 0; ci < int(clusters.size()); ++ci) {
      const float d = (clusters[ci].centre - predicted).norm();
      if (d <= gate) pairs.emplace_back(d, ti, ci);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<char> track_used(track_state_.size(), 0), cluster_used(clusters.size(), 0);
  for (const auto& [d, ti, ci] : pairs) {
    if (track_used[ti] || cluster_used[ci]) continue;
    track_used[ti] = cluster_used[ci] = 1;
    auto& t = track_state_[ti];
    t.state.position = clusters[ci].centre;
    t.state.radius = clusters[ci].radius;
    t.state.last_seen = stamp;
    t.history.emplace_back(stamp, clusters[ci].centre);
    while (t.history.size() > 2 && stamp - t.history.front().first > config_.history)
      t.history.erase(t.history.begin());
    fit(t);
  }
  // Tracks unseen too long go (those that turned or stood are kept a while as lost); new
  // clusters start tracks, taking a lost track's turns and stands when it could have walked
  // there since it was last seen. Not handed to a live track at the timeout: wall pieces sliding
  // with the robot read as young walkers and could take a pacer's memory, leaving the pacer,
  // found again, knowing nothing.
  for (auto it = track_state_.begin(); it != track_state_.end();) {
    if (stamp - it->state.last_seen <= config_.track_timeout) {
      ++it;
      continue;
    }
    if (!it->turns.empty() || it->stand > 0.0) lost_.push_back(std::move(*it));
    it = track_state_.erase(it);
  }
  lost_.erase(std::remove_if(lost_.begin(), lost_.end(),
                             [&](const Track& t) { return stamp - t.state.last_seen > config_.turn_memory; }),
              lost_.end());
  for (int ci = 0; ci < int(clusters.size()); ++ci) {
    if (cluster_used[ci]) continue;
    Track t;
    t.state.id = next_id_++;
    t.state.position = clusters[ci].centre;
    t.state.radius = clusters[ci].radius;
    t.state.last_seen = stamp;
    t.history.emplace_back(stamp, clusters[ci].centre);
    // The same walker: no farther from where it was lost than it walks in the time (at its leg's
    // speed + 0.3 m/s) and on its beat's line (within 1 m of the line from its last turn through
    // where it was lost): a turn inherited by another walker would foresee a turn it never makes.
    auto found = lost_.end();
    float best = std::numeric_limits<float>::infinity();
    for (auto it = lost_.begin(); it != lost_.end(); ++it) {
      const Eigen::Vector2f from = it->state.position, to = t.state.position;
      const float d = (to - from).norm();
      if (d > float(0.3 + (it->speed + 0.3) * (stamp - it->state.last_seen)) || d >= best) continue;
      if (!it->turns.empty()) {
        const Eigen::Vector2f line = from - it->turns.back().second;
        if (line.norm() > 0.3f &&
            std::abs(line.x() * (to - from).y() - line.y() * (to - from).x()) / line.norm() > 1.0f)
          continue;
      }
      best = d, found = it;
    }
    if (found != lost_.end()) {
      t.turns = found->turns;
      t.stand = found->stand, t.shortest_stand = found->shortest_stand;
      publishTurns(t);
      lost_.erase(found);
    }
    track_state_.push_back(std::move(t));
  }
  tracks_.clear();
  for (const auto& t : track_state_) tracks_.push_back(t.state);
  return true;
}

std::vector<MovingObstacle> MovingObstacleTracker::moving() const {
  std::vector<MovingObstacle> out;
  for (const auto& t : tracks_)
    if (t.moving) out.push_back(t);
  return out;
}

}  // namespace costmap
}  // namespace footpath_nav
