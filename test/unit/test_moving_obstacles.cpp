// The moving-obstacle tracker and the predicted-motion marks: a walker's velocity from LiDAR-like
// arcs of points, statics that stay static, and the swept cells a planner must keep out of.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "footpath_nav/costmap/cost_values.h"
#include "footpath_nav/costmap/moving_obstacle_tracker.h"
#include "footpath_nav/costmap/predicted_motion_layer.h"
#include "footpath_nav/costmap/walker_motion.h"

using namespace footpath_nav::costmap;
using Eigen::Vector2f;

namespace {

// The half of a person-sized cylinder (radius r at c) that a sensor at `eye` sees, as points.
std::vector<Vector2f> visibleArc(Vector2f c, float r, Vector2f eye, std::mt19937* rng = nullptr, int n = 24) {
  std::vector<Vector2f> out;
  const float towards = std::atan2(eye.y() - c.y(), eye.x() - c.x());
  std::normal_distribution<float> noise(0.f, 0.01f);
  for (int i = 0; i < n; ++i) {
    const float a = towards - float(M_PI / 2) + float(M_PI) * float(i) / float(n - 1);
    Vector2f p = c + r * Vector2f(std::cos(a), std::sin(a));
    if (rng) p += Vector2f(noise(*rng), noise(*rng));
    out.push_back(p);
  }
  return out;
}

std::vector<Vector2f> wall(Vector2f a, Vector2f b, float step = 0.03f) {
  std::vector<Vector2f> out;
  const int n = int((b - a).norm() / step);
  for (int i = 0; i <= n; ++i) out.push_back(a + (b - a) * (float(i) / float(n)));
  return out;
}

// costmap_velodyne_scan's pacer (indoor_glass's now): y from -0.8 to 0.8 m in 2 s (0.8 m/s), 4 s
// standing, back in 2 s, 4 s standing; period 12 s.
double standingPacerY(double t) {
  const double u = std::fmod(t, 12.0);
  return u < 2.0 ? -0.8 + 0.8 * u : (u < 6.0 ? 0.8 : (u < 8.0 ? 0.8 - 0.8 * (u - 6.0) : -0.8));
}

}  // namespace

TEST(MovingObstacleTracker, ClustersPeopleAndSkipsWalls) {
  MovingObstacleTracker tracker;
  auto pts = visibleArc({3, 0}, 0.25f, {0, 0});
  auto b = visibleArc({3, 1.0f}, 0.25f, {0, 0});
  pts.insert(pts.end(), b.begin(), b.end());
  auto w = wall({0, 1.55f}, {8, 1.55f});  // a wall 0.3 m beyond the second person's far side
  pts.insert(pts.end(), w.begin(), w.end());
  pts.push_back({6, -2});  // one stray return: too few points to be anything
  // A wall seen only out to the range: its visible end moves with the sensor, not tracked.
  auto far = wall({4.6f, -1.5f}, {6.f, -1.5f});  // 0.17 m of it inside 5 m
  pts.insert(pts.end(), far.begin(), far.end());
  const auto clusters = tracker.cluster(pts, {0, 0}, 5.0);
  ASSERT_EQ(clusters.size(), 2u);
  for (const auto& c : clusters) {
    EXPECT_NEAR(c.centre.x(), 3.0, 0.03);
    EXPECT_TRUE(std::abs(c.centre.y()) < 0.03 || std::abs(c.centre.y() - 1.0) < 0.03) << c.centre.transpose();
    EXPECT_NEAR(c.radius, 0.25, 0.03);
  }
}

// The sensor sees a walker's near half: the middle of those points lies ~0.1 m short of its centre
// and the farthest of them ~0.35 m from that middle. The cluster gives the walker's own centre and
// radius wherever it stands, from a dense arc (a cloud) or a sparse one (a cloud flattened into a
// scan), with range noise; a thing seen end-on (a bench's side) is centred on its middle.
TEST(MovingObstacleTracker, ClusterIsTheWalkerItselfNotTheSideItSees) {
  MovingObstacleTracker tracker;
  std::mt19937 rng(11);
  for (int n : {24, 12})
    for (float bearing = -2.5f; bearing <= 2.5f; bearing += 0.5f)
      for (float range : {1.0f, 2.5f, 4.0f}) {
        const Vector2f eye(0.3f, -0.2f), c = eye + range * Vector2f(std::cos(bearing), std::sin(bearing));
        const auto clusters = tracker.cluster(visibleArc(c, 0.25f, eye, &rng, n), eye, 5.0);
        ASSERT_EQ(clusters.size(), 1u) << "bearing " << bearing << " range " << range;
        EXPECT_LT((clusters[0].centre - c).norm(), 0.05f)
            << "bearing " << bearing << " range " << range << " n " << n << ": " << clusters[0].centre.transpose();
        EXPECT_NEAR(clusters[0].radius, 0.25, 0.05) << "bearing " << bearing << " range " << range << " n " << n;
      }
  const auto side = tracker.cluster(wall({2.f, 0.f}, {2.8f, 0.f}), {0, 0}, 5.0);
  ASSERT_EQ(side.size(), 1u);
  EXPECT_LT((side[0].centre - Vector2f(2.4f, 0.f)).norm(), 0.02f) << side[0].centre.transpose();
  EXPECT_NEAR(side[0].radius, 0.4, 0.02);
}

TEST(MovingObstacleTracker, WalkerGetsItsVelocityAndStaticsStayStatic) {
  MovingObstacleTracker tracker;
  std::mt19937 rng(7);
  // A walker crossing at 1.2 m/s in +y, a pole, and a robot (the sensor) driving +x at 0.5 m/s:
  // the pole's visible arc turns as the robot passes, its centroid must not read as motion.
  for (int k = 0; k <= 12; ++k) {
    const float t = 0.1f * float(k);
    const Vector2f eye(0.5f * t, 0);
    auto pts = visibleArc({4, -1.5f + 1.2f * t}, 0.25f, eye, &rng);
    auto pole = visibleArc({2, 1.0f}, 0.1f, eye, &rng, 10);
    pts.insert(pts.end(), pole.begin(), pole.end());
    ASSERT_TRUE(tracker.update(pts, 100.0 + t));
  }
  const auto moving = tracker.moving();
  ASSERT_EQ(moving.size(), 1u);
  EXPECT_NEAR(moving[0].velocity.x(), 0.0, 0.15);
  EXPECT_NEAR(moving[0].velocity.y(), 1.2, 0.15);
  EXPECT_NEAR(moving[0].position.y(), -1.5 + 1.2 * 1.2, 0.1);
  EXPECT_EQ(tracker.tracks().size(), 2u);
  // An older scan (a bag looping) is ignored.
  EXPECT_FALSE(tracker.update({}, 100.5));
  // Unseen for longer than track_timeout: dropped.
  tracker.update({}, 102.0);
  EXPECT_TRUE(tracker.tracks().empty());
}

// The prediction's uncertainty, on tracks of several kinds seen at 10 Hz: walking steadily,
// swaying (a gait's 0.1 m side-to-side at 1 Hz), on a bend (1 m radius at 1 m/s) and speeding up
// (0.5 -> 1.5 m/s over 1 s). The steady walker's sigmas are the sensor's scatter (the fit's
// standard error for 1 cm noise on 10 centres over 1 s is ~1 cm/s); the others' are larger, and
// the velocity's standard error is the position's over the fit's time spread.
TEST(MovingObstacleTracker, UncertaintyGrowsWithHowFarATrackIsFromAStraightLine) {
  const auto track = [](auto centre_at) {
    MovingObstacleTracker tracker;
    std::mt19937 rng(3);
    for (int k = 0; k <= 15; ++k) {
      const double t = 0.1 * k;
      tracker.update(visibleArc(centre_at(t), 0.25f, {0, 0}, &rng), 50.0 + t);
    }
    EXPECT_EQ(tracker.moving().size(), 1u);
    return tracker.moving().empty() ? MovingObstacle{} : tracker.moving()[0];
  };
  const MovingObstacle steady = track([](double t) { return Vector2f(4.f, float(-1.0 + 1.2 * t)); });
  const MovingObstacle swaying =
      track([](double t) { return Vector2f(float(4.0 + 0.1 * std::sin(2 * M_PI * t)), float(-1.0 + 1.2 * t)); });
  const MovingObstacle bending =
      track([](double t) { return Vector2f(float(4.0 + std::cos(t)), float(-1.0 + std::sin(t))); });
  const MovingObstacle speeding = track([](double t) {
    const double u = std::min(t, 1.0);
    return Vector2f(4.f, float(-1.0 + 0.5 * u + 0.5 * u * u + 1.5 * std::max(0.0, t - 1.0)));
  });
  EXPECT_GT(steady.position_sigma, 0.f);
  EXPECT_LT(steady.position_sigma, 0.03f);
  EXPECT_LT(steady.velocity_sigma, 0.05f);
  for (const MovingObstacle* o : {&swaying, &bending, &speeding}) {
    EXPECT_GT(o->position_sigma, 2.f * steady.position_sigma);
    EXPECT_GT(o->velocity_sigma, 2.f * steady.velocity_sigma);
  }
  // The sway's residuals about the fitted line, per axis of two: 0.040 m for these 11 centres
  // (the line takes up part of the sine; the rest is its RMS, 0.071 m, on one axis).
  EXPECT_NEAR(swaying.position_sigma, 0.040, 0.01);
  // 11 centres over 1 s: the fit's time spread is 1.1 s^2.
  EXPECT_NEAR(swaying.velocity_sigma / swaying.position_sigma, 1.0 / std::sqrt(1.1), 0.2);
}

TEST(MovingObstacleTracker, YoungTracksHaveNoVelocity) {
  MovingObstacleTracker tracker;
  tracker.update(visibleArc({3, 0}, 0.25f, {0, 0}), 1.0);
  tracker.update(visibleArc({3.12f, 0}, 0.25f, {0, 0}), 1.1);
  EXPECT_TRUE(tracker.moving().empty());  // 0.1 s of history < min_history
}

// indoor_glass's pacer: across the corridor 3 m ahead between y = -0.9 and 0.9 at 0.8 m/s. The
// track keeps its id through the turns, remembers both ends, and heads the new way soon after
// each turn (the fit restarts there instead of averaging both ways).
TEST(MovingObstacleTracker, RemembersWhereAPacerTurnsBack) {
  MovingObstacleTracker tracker;
  std::mt19937 rng(3);
  auto pacerY = [](double t) {  // starts at -0.9 going +y; period 4.5 s
    const double u = std::fmod(0.8 * t, 3.6);
    return u < 1.8 ? -0.9 + u : 0.9 - (u - 1.8);
  };
  int id = -1;
  for (int k = 0; k <= 75; ++k) {  // 7.5 s: turns at 2.25, 4.5 and 6.75 s
    const double t = 0.1 * k;
    ASSERT_TRUE(tracker.update(visibleArc({3, float(pacerY(t))}, 0.25f, {0, 0}, &rng), 50.0 + t));
    ASSERT_EQ(tracker.tracks().size(), 1u) << "t " << t;
    const auto& now = tracker.tracks()[0];
    if (id < 0) id = now.id;
    EXPECT_EQ(now.id, id) << "one track through the turns, t " << t;
    // Once both ends are known it is a walker all the way, through the turn at 6.75 s too
    // (heading the new way as it turns), and never heading the wrong way.
    if (t > 5.5) {  // both ends known from 5.2 s
      EXPECT_TRUE(now.moving) << "t " << t;
      const double truth = pacerY(t + 0.1) - pacerY(t - 0.1);
      if (now.moving && std::abs(pacerY(t) - pacerY(6.75)) > 0.3) {
        EXPECT_GT(now.velocity.y() * truth, 0.0) << "t " << t;
      }
    }
  }
  const auto& track = tracker.tracks()[0];
  ASSERT_EQ(track.turns.size(), 2u);
  const float lo = std::min(track.turns[0].y(), track.turns[1].y()),
              hi = std::max(track.turns[0].y(), track.turns[1].y());
  EXPECT_NEAR(lo, -0.9, 0.15);
  EXPECT_NEAR(hi, 0.9, 0.15);
  // 0.75 s after the turn at 6.75 s it is moving -y again at about its speed.
  ASSERT_TRUE(track.moving);
  EXPECT_LT(track.velocity.y(), -0.5f);
  // A walker that never turns back has no turns.
  MovingObstacleTracker straight;
  for (int k = 0; k <= 20; ++k) straight.update(visibleArc({3, -1.5f + 0.1f * float(k)}, 0.25f, {0, 0}, &rng), 0.1 * k);
  ASSERT_EQ(straight.moving().size(), 1u);
  EXPECT_TRUE(straight.moving()[0].turns.empty());
}

// A pacer that stands 5 s at each end (indoor_glass's): while it stands it is expected to set off
// back the way it came, at once the first time (for first_stand s; after that it is static), and
// once it has been seen to stand and set off, as late as it did, a little earlier (wait counts
// down to about when it sets off, never past it).
TEST(MovingObstacleTracker, ExpectsAStoppedWalkerToWalkBackAfterItsUsualStand) {
  auto pacerY = [](double t) {  // from -0.9 going +y at 0.8 m/s: 2.25 s walking, 5 s standing
    const double u = std::fmod(t, 14.5);
    if (u < 2.25) return -0.9 + 0.8 * u;
    if (u < 7.25) return 0.9;
    if (u < 9.5) return 0.9 - 0.8 * (u - 7.25);
    return -0.9;
  };
  for (double first_stand : {6.0, 3.0}) {
    MovingObstacleConfig config;
    config.first_stand = first_stand;
    MovingObstacleTracker tracker(config);
    std::mt19937 rng(5);
    for (int k = 0; k <= 150; ++k) {
      const double t = 0.1 * k;
      ASSERT_TRUE(tracker.update(visibleArc({3, float(pacerY(t))}, 0.25f, {0, 0}, &rng), 100.0 + t));
      ASSERT_EQ(tracker.tracks().size(), 1u) << "t " << t;
      const auto& now = tracker.tracks()[0];
      if (t > 2.9 && t < 7.2) {  // its first stand (the fit lags 0.6 s): no stand seen yet
        EXPECT_DOUBLE_EQ(now.wait, 0.0) << "t " << t;
        if (first_stand > 5.0 || t < 2.25 + first_stand) {
          EXPECT_TRUE(now.moving) << "t " << t;
          EXPECT_LT(now.velocity.y(), -0.5f) << "about to walk back, t " << t;
        } else if (t > 2.25 + first_stand + 0.7) {
          EXPECT_FALSE(now.moving) << "stood longer than first_stand: static, t " << t;
        }
      }
      if (first_stand > 5.0 && t > 10.1 && t < 14.5) {  // the next stand, 9.5 to 14.5 s: learnt
        ASSERT_TRUE(now.moving) << "t " << t;
        EXPECT_GT(now.velocity.y(), 0.5f) << "t " << t;
        EXPECT_LE(t + now.wait, 14.5) << "never expected to stand past when it sets off";
        if (t < 12.5) EXPECT_GT(t + now.wait, 12.5) << "expected to stand most of its 5 s, t " << t;
      }
      // And as long at each of its turns, once it has stood once (its 5 s, less the fit's 1 s).
      if (t < 7.2) EXPECT_EQ(now.turn_wait, 0.0) << "t " << t;
      if (first_stand > 5.0 && t > 8.0) EXPECT_NEAR(now.turn_wait, 4.0, 0.3) << "t " << t;
    }
  }
}

// A pacer standing 5 s at one end and 1.5 s at the other: once it has stood at both, it is
// expected to stand no longer than its shortest stand (the longest would have the robot start
// across its way as it leaves after a short one).
TEST(MovingObstacleTracker, ExpectsAWalkerToStandNoLongerThanItsShortestStand) {
  auto pacerY = [](double t) {  // -0.9 -> 0.9 (2.25 s), stands 5 s; back (2.25 s), stands 1.5 s
    const double u = std::fmod(t, 11.0);
    if (u < 2.25) return -0.9 + 0.8 * u;
    if (u < 7.25) return 0.9;
    if (u < 9.5) return 0.9 - 0.8 * (u - 7.25);
    return -0.9;
  };
  MovingObstacleTracker tracker;
  std::mt19937 rng(9);
  bool checked = false;
  for (int k = 0; k <= 200; ++k) {  // stands 2.25-7.25, 9.5-11, 13.25-18.25 s
    const double t = 0.1 * k;
    ASSERT_TRUE(tracker.update(visibleArc({3, float(pacerY(t))}, 0.25f, {0, 0}, &rng), 50.0 + t));
    ASSERT_EQ(tracker.tracks().size(), 1u) << "t " << t;
    const auto& now = tracker.tracks()[0];
    if (t > 13.9 && t < 18.2) {  // its third stand, after a 5 s and a 1.5 s one
      if (now.wait > 0.0) EXPECT_LE(t + now.wait, 13.25 + 1.5) << "expected to stand past its shortest stand, t " << t;
      checked = true;
    }
  }
  EXPECT_TRUE(checked);
}

// A walker turning back for the first time (indoor_corridors' at the end of its first leg, head
// on at the robot following it): the fit reads slow over the turn; instead of static for that
// half second it is expected to be walking back, and it is seen heading back within 0.3 s (the
// fit over 1 s flips 0.8 s late).
TEST(MovingObstacleTracker, AWalkerTurningBackIsNeverStaticOverItsTurn) {
  MovingObstacleTracker tracker;
  std::mt19937 rng(11);
  for (int k = 0; k <= 50; ++k) {  // +x at 1 m/s to x = 3 at 3 s, then back
    const double t = 0.1 * k;
    const float x = float(t < 3.0 ? t : 6.0 - t);
    ASSERT_TRUE(tracker.update(visibleArc({x, 3}, 0.25f, {0, 0}, &rng), 10.0 + t));
    ASSERT_EQ(tracker.tracks().size(), 1u);
    const auto& now = tracker.tracks()[0];
    if (t > 1.0) EXPECT_TRUE(now.moving) << "t " << t;
    if (t > 3.25) EXPECT_LT(now.velocity.x(), -0.5f) << "heading back within 0.3 s, t " << t;
  }
}

// A lost pacer's memory waits for the pacer: unseen 13.0-14.6 s (behind something, or against a
// wall), with a post 0.6 m from where it was lost seen from 12.9 s on (a younger track). Handed
// to a live track at the timeout, the post would take the pacer's turns, and the robot would
// take the pacer found again for a walker that may turn anywhere (in indoor_corners with
// pedestrians it stood, and was walked into).
TEST(MovingObstacleTracker, ALostPacersMemoryGoesToThePacerFoundAgainNotToAnotherTrack) {
  MovingObstacleTracker tracker;
  std::mt19937 rng(13);
  const Vector2f post(3.0f, 0.3f);
  for (int k = 0; k <= 150; ++k) {
    const double t = 0.1 * k;
    std::vector<Vector2f> pts;
    if (t < 12.95 || t > 14.55) pts = visibleArc({2.5f, float(standingPacerY(t))}, 0.25f, {0, 0}, &rng);
    if (t > 12.85)
      for (const auto& p : visibleArc(post, 0.1f, {0, 0}, &rng, 10)) pts.push_back(p);
    ASSERT_TRUE(tracker.update(pts, 10.0 + t));
    if (k == 125) ASSERT_EQ(tracker.tracks()[0].turns.size(), 2u);
  }
  bool walker = false;
  for (const auto& track : tracker.tracks()) {
    if ((track.position - post).norm() < 0.2f) {
      EXPECT_TRUE(track.turns.empty()) << "the post";
    } else {
      walker = true;
      EXPECT_EQ(track.turns.size(), 2u) << "the pacer found again at " << track.position.transpose();
      EXPECT_NEAR(track.turn_wait, 3.0, 0.5);
    }
  }
  EXPECT_TRUE(walker);
}

TEST(WalkerMotion, ItsUncertaintyGrowsWithTheHorizonWalkingOrStanding) {
  WalkerMotion w{{0, 0}, {1, 0}, {}, 0.5, 0.0, 0.05, 0.2};
  EXPECT_NEAR(w.sigma(), 0.05, 1e-12);
  w.advance(0.5);  // standing out its wait: where it will set off is no surer
  EXPECT_NEAR(w.sigma(), std::hypot(0.05, 0.1), 1e-12);
  w.advance(0.1), w.advance(0.4);  // in steps or at once, the same
  EXPECT_NEAR(w.sigma(), std::hypot(0.05, 0.2), 1e-12);
  EXPECT_NEAR(w.position.x(), 0.5, 1e-12);
  w.advance(2.0);
  EXPECT_NEAR(w.sigma(), std::hypot(0.05, 0.6), 1e-12);
  WalkerMotion certain{{0, 0}, {1, 0}};
  certain.advance(3.0);
  EXPECT_EQ(certain.sigma(), 0.0);
}

TEST(WalkerMotion, StandsOutItsWaitThenWalks) {
  WalkerMotion stander{{0, 0}, {-1, 0}, {{0.0, 0.0}, {-2.0, 0.0}}, 1.5};
  stander.advance(1.0);
  EXPECT_NEAR(stander.position.x(), 0.0, 1e-12);
  EXPECT_NEAR(stander.wait, 0.5, 1e-12);
  stander.advance(1.0);  // 0.5 s more standing, then 0.5 m on
  EXPECT_NEAR(stander.position.x(), -0.5, 1e-12);
  EXPECT_NEAR(stander.wait, 0.0, 1e-12);
  stander.advance(2.0);  // to its far end at -2 and 0.5 m back
  EXPECT_NEAR(stander.position.x(), -1.5, 1e-9);
  EXPECT_GT(stander.velocity.x(), 0.0);
}

// A pacer seen to stand at its ends stands at the next one too: walking 1 m to its turn, standing
// 2 s there, walking back.
TEST(WalkerMotion, StandsAtItsTurnsAsLongAsItStoodBefore) {
  WalkerMotion pacer{{0, 0}, {1, 0}, {{1.0, 0.0}, {-1.0, 0.0}}, 0.0, 2.0};
  pacer.advance(2.0);  // 1 s to the turn, 1 s of its 2 s stand
  EXPECT_NEAR(pacer.position.x(), 1.0, 1e-9);
  EXPECT_LT(pacer.velocity.x(), 0.0);
  EXPECT_NEAR(pacer.wait, 1.0, 1e-9);
  pacer.advance(1.5);  // the stand's last 1 s, then 0.5 m back
  EXPECT_NEAR(pacer.position.x(), 0.5, 1e-9);
  pacer.advance(2.0);  // to the other end (1.5 m), and 0.5 s of standing there
  EXPECT_NEAR(pacer.position.x(), -1.0, 1e-9);
  EXPECT_NEAR(pacer.wait, 1.5, 1e-9);
  WalkerMotion brisk{{0, 0}, {1, 0}, {{1.0, 0.0}, {-1.0, 0.0}}};  // none seen: straight back
  brisk.advance(2.0);
  EXPECT_NEAR(brisk.position.x(), 0.0, 1e-9);
}

TEST(WalkerMotion, TurnsBackOnlyAtItsTurns) {
  WalkerMotion free{{0, 0}, {1, 0}, {}};
  for (int i = 0; i < 30; ++i) free.advance(0.1);
  EXPECT_NEAR(free.position.x(), 3.0, 1e-9);
  // A turn 1.05 m ahead: reached within the 11th step, then walked back.
  WalkerMotion pacer{{0, 0}, {1, 0}, {{1.05, 0.1}, {-1.0, 0.0}}};
  for (int i = 0; i < 11; ++i) pacer.advance(0.1);
  EXPECT_NEAR(pacer.position.x(), 1.05 - 0.05, 1e-9);
  EXPECT_NEAR(pacer.velocity.x(), -1.0, 1e-12);
  // Over a long while it stays between its ends.
  for (int i = 0; i < 200; ++i) {
    pacer.advance(0.1);
    EXPECT_GE(pacer.position.x(), -1.0 - 1e-9);
    EXPECT_LE(pacer.position.x(), 1.05 + 1e-9);
  }
  // A turn beside its way (beyond kTurnGate) or behind it is not reached.
  WalkerMotion past{{0, 0}, {1, 0}, {{1.0, 0.8}, {-0.5, 0.0}}};
  for (int i = 0; i < 20; ++i) past.advance(0.1);
  EXPECT_NEAR(past.position.x(), 2.0, 1e-9);
}

// indoor_glass's corridor: a wall (the LiDAR's marks) across y = -1.4 m. A walker 0.84 m from it
// walking at it will turn at the wall, less its radius; walking away, along it, or too far from it
// for `reach`, it meets none; its own marks about it are not a wall.
TEST(WalkerMotion, AWallAheadIsWhereAWalkerTurns) {
  CostmapGrid walls(200, 200, 0.05, -5.0, -5.0, FREE_SPACE);
  for (unsigned x = 0; x < 200; ++x) walls.setCost(x, 72, LETHAL_OBSTACLE);  // y in [-1.4, -1.35)
  const double r = 0.3;
  const auto at = wallAhead({0.0, -0.56}, {0.0, -0.7}, r, walls, 2.1);
  ASSERT_TRUE(at.has_value());
  EXPECT_NEAR(at->x(), 0.0, 1e-9);
  EXPECT_NEAR(at->y(), -1.35 + r, 0.03);
  EXPECT_FALSE(wallAhead({0.0, -0.56}, {0.0, 0.7}, r, walls, 2.1)) << "walking away from it";
  EXPECT_FALSE(wallAhead({0.0, -0.56}, {0.7, 0.0}, r, walls, 2.1)) << "walking along it";
  EXPECT_FALSE(wallAhead({0.0, 1.5}, {0.0, -0.7}, r, walls, 2.1)) << "2.85 m off: beyond reach";
  EXPECT_FALSE(wallAhead({0.0, -0.56}, {0.0, 0.0}, r, walls, 2.1)) << "standing";
  for (unsigned x = 95; x < 105; ++x) walls.setCost(x, 86, LETHAL_OBSTACLE);  // its own marks, y = -0.7
  ASSERT_TRUE(wallAhead({0.0, -0.56}, {0.0, -0.7}, r, walls, 2.1).has_value());
  EXPECT_NEAR(wallAhead({0.0, -0.56}, {0.0, -0.7}, r, walls, 2.1)->y(), -1.35 + r, 0.03);
}

TEST(MovingObstacleTracker, RejectsBadConfig) {
  MovingObstacleConfig c;
  c.cluster_cell = 0;
  EXPECT_THROW(MovingObstacleTracker{c}, std::invalid_argument);
  c = {};
  c.min_history = 2.0;  // > history
  EXPECT_THROW(MovingObstacleTracker{c}, std::invalid_argument);
  c = {};
  c.turn_memory = -1.0;
  EXPECT_THROW(MovingObstacleTracker{c}, std::invalid_argument);
  c = {};
  c.first_stand = -1.0;
  EXPECT_THROW(MovingObstacleTracker{c}, std::invalid_argument);
}

namespace {
MovingObstacle walker(float x, float y, float vx, float vy) {
  MovingObstacle o;
  o.position = {x, y}, o.velocity = {vx, vy}, o.radius = 0.25f, o.moving = true;
  return o;
}
// A swept cell: the sweep's cost (200), below inscribed.
bool sweptAt(const CostmapGrid& g, double x, double y) {
  unsigned mx, my;
  return g.worldToMap(x, y, mx, my) && g.cost(mx, my) == PredictedMotionConfig{}.cost;
}
}  // namespace

TEST(PredictedMotion, CrossingWalkerBlocksTheLaneAheadOfIt) {
  CostmapGrid g(200, 200, 0.05, -5, -5, FREE_SPACE);
  PredictedMotionConfig c;
  c.prediction_time = 2.0, c.padding = 0.1;
  EXPECT_GT(markPredictedMotion({walker(2, -1.5f, 0, 1.0f)}, c, 0.0, 0, 0, 0.34, g, g), 0u);
  EXPECT_TRUE(sweptAt(g, 2, 0));  // crosses the robot's lane at x = 2 within 1.5 s
  EXPECT_TRUE(sweptAt(g, 2, 0.45));  // at 2 s, plus radius and padding
  EXPECT_FALSE(sweptAt(g, 2, 0.9));  // beyond the horizon
  EXPECT_FALSE(sweptAt(g, 2, -1.9));  // behind the walker
  EXPECT_FALSE(sweptAt(g, 2.5, 0));  // not wider than the walker's disc
  // Seen 0.5 s ago: the sweep starts where it is now and reaches 0.5 m further.
  CostmapGrid h(200, 200, 0.05, -5, -5, FREE_SPACE);
  auto late = walker(2, -1.5f, 0, 1.0f);
  late.last_seen = -0.5;
  markPredictedMotion({late}, c, 0.0, 0, 0, 0.34, h, h);
  EXPECT_TRUE(sweptAt(h, 2, 0.9));
  EXPECT_FALSE(sweptAt(h, 2, -1.3));
}

TEST(PredictedMotion, SweepStopsShortOfTheRobot) {
  CostmapGrid g(200, 200, 0.05, -5, -5, FREE_SPACE);
  PredictedMotionConfig c;
  // Head-on at 1.3 m/s from 2.5 m: it would reach the robot inside the horizon.
  markPredictedMotion({walker(2.5f, 0, -1.3f, 0)}, c, 0.0, 0, 0, 0.34, g, g);
  EXPECT_TRUE(sweptAt(g, 1.5, 0));
  for (unsigned my = 0; my < g.sizeY(); ++my)
    for (unsigned mx = 0; mx < g.sizeX(); ++mx) {
      double x, y;
      g.mapToWorld(mx, my, x, y);
      if (std::hypot(x, y) <= 0.34) { EXPECT_EQ(g.cost(mx, my), FREE_SPACE) << x << " " << y; }
    }
  // Static tracks mark nothing.
  CostmapGrid h(200, 200, 0.05, -5, -5, FREE_SPACE);
  auto still = walker(2, 0, 0, 0);
  still.moving = false;
  EXPECT_EQ(markPredictedMotion({still}, c, 0.0, 0, 0, 0.34, h, h), 0u);
}

TEST(PredictedMotion, SweepEndsAtAWall) {
  CostmapGrid g(200, 200, 0.05, -5, -5, FREE_SPACE);
  for (unsigned mx = 0; mx < 200; ++mx) {
    unsigned my;
    unsigned ignored;
    g.worldToMap(0, 1.4, ignored, my);
    g.setCost(mx, my, LETHAL_OBSTACLE);  // a wall along y = 1.4
  }
  // Its own marks (the LiDAR's hits on its front) do not stop it.
  for (double y : {-0.28, -0.23, -0.18}) {
    unsigned mx, my;
    g.worldToMap(2, y, mx, my);
    g.setCost(mx, my, LETHAL_OBSTACLE);
  }
  markPredictedMotion({walker(2, -0.5f, 0, 1.2f)}, PredictedMotionConfig{}, 0.0, 0, 0, 0.34, g, g);
  EXPECT_TRUE(sweptAt(g, 2, 0.5));
  EXPECT_FALSE(sweptAt(g, 2, 2.0)) << "a walker does not walk through the wall";
}

// A pacer's sweep turns back at its ends: nothing beyond its far end, and its way back is marked.
TEST(PredictedMotion, SweepOfAPacerTurnsBackAtItsEnds) {
  CostmapGrid g(200, 200, 0.05, -5, -5, FREE_SPACE);
  PredictedMotionConfig c;
  c.prediction_time = 3.0;
  auto pacer = walker(2, 0.5f, 0, 0.8f);
  pacer.turns = {{2.f, 0.9f}, {2.f, -0.9f}};
  markPredictedMotion({pacer}, c, 0.0, -3, 0, 0.34, g, g);
  EXPECT_TRUE(sweptAt(g, 2, 0.9));
  EXPECT_FALSE(sweptAt(g, 2, 1.5));  // straight on it would reach y = 2.9
  EXPECT_TRUE(sweptAt(g, 2, -0.5));  // on its way back
  CostmapGrid h(200, 200, 0.05, -5, -5, FREE_SPACE);
  markPredictedMotion({walker(2, 0.5f, 0, 0.8f)}, c, 0.0, -3, 0, 0.34, h, h);
  EXPECT_TRUE(sweptAt(h, 2, 1.5));
  EXPECT_FALSE(sweptAt(h, 2, -0.5));
}

// The wall's turn is added only where no known turn comes first on the walker's way.
TEST(WalkerMotion, AWallTurnIsAddedUnlessAKnownTurnComesFirst) {
  CostmapGrid walls(200, 200, 0.05, -5.0, -5.0, FREE_SPACE);
  for (unsigned x = 0; x < 200; ++x) walls.setCost(x, 72, LETHAL_OBSTACLE);  // y in [-1.4, -1.35)
  WalkerMotion fresh{{0.0, -0.56}, {0.0, -0.7}, {}};
  fresh.addWallTurn(0.3, walls, 2.1);
  ASSERT_EQ(fresh.turns.size(), 1u);
  EXPECT_NEAR(fresh.turns[0].y(), -1.35 + 0.3, 0.03);
  WalkerMotion pacer{{0.0, -0.56}, {0.0, -0.7}, {{0.1, -0.9}}};  // its end, seen, before the wall
  pacer.addWallTurn(0.3, walls, 2.1);
  EXPECT_EQ(pacer.turns.size(), 1u);
  WalkerMotion behind{{0.0, -0.56}, {0.0, -0.7}, {{0.0, 0.9}}};  // its other end, behind it
  behind.addWallTurn(0.3, walls, 2.1);
  EXPECT_EQ(behind.turns.size(), 2u);
  WalkerMotion unseen{{0.0, -0.56}, {0.0, -0.7}, {}};
  unseen.addWallTurn(0.3, CostmapGrid(), 2.1);  // no costmap yet: no walls known
  EXPECT_TRUE(unseen.turns.empty());
}

// outdoor_materials: a pacer at x = 3 walking between y = -2 and y = 5 at 1.2 m/s,
// seen only within 2.8 m of the robot's line: lost beyond, its turn at y = 5 unseen. Found again
// coming back, it is the same walker and keeps the turn it was seen to make at y = -2; a walker
// found elsewhere (across the robot's way at x = 6) does not get it.
TEST(MovingObstacleTracker, APacerLostAtItsFarEndKeepsItsTurnsWhenFoundAgain) {
  MovingObstacleTracker tracker;
  std::mt19937 rng(5);
  auto pacerY = [](double t) {  // from y = 0 going -y: turns at -2 (t 1.67 s) and 5 (t 7.5 s)
    const double u = std::fmod(1.2 * t, 14.0);
    return u < 2.0 ? -u : (u < 9.0 ? -2.0 + (u - 2.0) : 5.0 - (u - 9.0));
  };
  int first_id = -1;
  bool refound = false;
  for (int k = 0; k <= 100; ++k) {  // 10 s: out of view from 4.0 s to 8.7 s
    const double t = 0.1 * k;
    const float y = float(pacerY(t));
    std::vector<Vector2f> points;
    if (std::abs(y) < 2.8f) points = visibleArc({3, y}, 0.25f, {0, 0}, &rng);
    if (t > 9.0) {
      for (const auto& p : visibleArc({6, float(-1.5 + (t - 9.0))}, 0.25f, {0, 0}, &rng)) points.push_back(p);
    }
    tracker.update(points, 100.0 + t);
    if (t < 3.5) {
      ASSERT_EQ(tracker.tracks().size(), 1u);
      if (first_id < 0) first_id = tracker.tracks()[0].id;
    }
    if (t > 9.5) {
      for (const auto& track : tracker.tracks()) {
        if (track.position.x() < 4.5f) {
          refound = true;
          EXPECT_NE(track.id, first_id) << "it was lost while out of view";
          ASSERT_EQ(track.turns.size(), 1u) << "t " << t;
          EXPECT_NEAR(track.turns[0].y(), -2.0f, 0.2f);
        } else {
          EXPECT_TRUE(track.turns.empty()) << "another walker, t " << t;
        }
      }
    }
  }
  EXPECT_TRUE(refound);
}
