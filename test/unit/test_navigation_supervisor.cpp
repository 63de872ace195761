#include <gtest/gtest.h>

#include "footpath_nav/planning/navigation_supervisor.h"

using namespace footpath_nav::planning;
using Action = Decision::Action;

namespace {

SupervisorInputs driving(double now, double x) {
  SupervisorInputs in;
  in.now = now;
  in.pose.x = x;
  in.command.status = Command::Status::kFollowing;
  in.command.velocity.linear = 0.4;
  return in;
}

}  // namespace

TEST(NavigationSupervisor, IdleWithoutAGoal) {
  NavigationSupervisor s;
  EXPECT_EQ(s.step(driving(0, 0)).action, Action::kIdle);
}

TEST(NavigationSupervisor, DrivesThenSucceeds) {
  NavigationSupervisor s;
  s.start(0, Pose2{});
  const Decision d = s.step(driving(0.1, 0.05));
  EXPECT_EQ(d.action, Action::kDrive);
  EXPECT_DOUBLE_EQ(d.velocity.linear, 0.4);
  auto in = driving(0.2, 0.1);
  in.goal_reached = true;
  EXPECT_EQ(s.step(in).action, Action::kSucceeded);
  EXPECT_FALSE(s.active());
}

TEST(NavigationSupervisor, ZeroVelocityOnStaleData) {
  NavigationSupervisor s;
  s.start(0, Pose2{});
  auto in = driving(0.1, 0);
  in.data_current = false;
  in.stale_reason = "velodyne has sent nothing for 1.3 s";
  const Decision d = s.step(in);
  EXPECT_EQ(d.action, Action::kSafetyStop);
  EXPECT_EQ(d.velocity.linear, 0.0);
  EXPECT_EQ(d.velocity.angular, 0.0);
  EXPECT_EQ(d.reason, "velodyne has sent nothing for 1.3 s");
  // Waiting for data for a long time is no reason to recover or abort: the robot just waits.
  for (double t = 0.2; t < 60; t += 0.1) {
    in.now = t;
    ASSERT_EQ(s.step(in).action, Action::kSafetyStop);
  }
  EXPECT_EQ(s.step(driving(60.1, 0.05)).action, Action::kDrive);
}

TEST(NavigationSupervisor, StopsWhenTheFootprintIsInALethalCell) {
  NavigationSupervisor s;
  s.start(0, Pose2{});
  auto in = driving(0.1, 0.05);
  in.footprint_in_collision = true;
  const Decision d = s.step(in);
  EXPECT_EQ(d.action, Action::kSafetyStop);
  EXPECT_EQ(d.velocity.linear, 0.0);
  EXPECT_NE(d.reason.find("lethal"), std::string::npos);
}

TEST(NavigationSupervisor, RecoversInMoveBaseOrderThenAborts) {
  SupervisorConfig c;
  c.planner_patience = 1.0;
  NavigationSupervisor s(c);
  s.start(0, Pose2{});
  auto in = driving(0, 0);
  in.plan_usable = false;
  in.plan_problem = "goal enclosed";
  std::vector<Action> seen;
  double yaw = 0;
  for (double t = 0.1; t < 40 && s.active(); t += 0.1) {
    in.now = t;
    in.pose.yaw = yaw;
    const Decision d = s.step(in);
    if (d.action == Action::kRotate) yaw += d.velocity.angular * 0.1;  // the robot turns
    if (seen.empty() || seen.back() != d.action) seen.push_back(d.action);
    if (d.action == Action::kAborted) {
      EXPECT_NE(d.reason.find("goal enclosed"), std::string::npos) << d.reason;
      EXPECT_NE(d.reason.find("after every recovery"), std::string::npos) << d.reason;
    }
  }
  // As move_base, it keeps following the last path while the planner has patience left.
  const std::vector<Action> want = {Action::kDrive, Action::kConservativeReset, Action::kDrive, Action::kRotate,
                                    Action::kDrive, Action::kAggressiveReset,   Action::kDrive, Action::kAborted};
  ASSERT_EQ(seen.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(seen[i], want[i]) << i << ": " << actionName(seen[i]);
  EXPECT_GT(yaw, 2 * M_PI - 0.2) << "the rotate recovery turns a full circle";
}

TEST(NavigationSupervisor, NoProgressTriggersRecovery) {
  SupervisorConfig c;
  c.oscillation_timeout = 2.0;
  NavigationSupervisor s(c);
  s.start(0, Pose2{});
  Decision d;
  double t = 0.1;
  for (; t < 5 && d.action != Action::kConservativeReset; t += 0.1)
    d = s.step(driving(t, 0.01 * std::sin(t)));  // wiggling on the spot
  EXPECT_EQ(d.action, Action::kConservativeReset);
  EXPECT_NEAR(t, 2.1, 0.15) << "after oscillation_timeout";
  EXPECT_NE(d.reason.find("no progress"), std::string::npos);
}

TEST(NavigationSupervisor, ProgressEarnsTheRecoveriesBack) {
  SupervisorConfig c;
  c.controller_patience = 0.5;
  NavigationSupervisor s(c);
  s.start(0, Pose2{});
  auto stuck = driving(0, 0);
  stuck.command.status = Command::Status::kNoValidTrajectory;
  Decision d;
  double t = 0;
  for (; d.action != Action::kConservativeReset; t += 0.1) stuck.now = t, d = s.step(stuck);
  // Then it drives 1 m: the next failure starts the sequence again from the conservative reset.
  for (double x = 0; x < 1.0; x += 0.05, t += 0.1) s.step(driving(t, x));
  stuck.pose.x = 1.0;
  for (d = Decision{}; d.action == Action::kSafetyStop || d.action == Action::kIdle || d.action == Action::kDrive;
       t += 0.1)
    stuck.now = t, d = s.step(stuck);
  EXPECT_EQ(d.action, Action::kConservativeReset);
}

TEST(NavigationSupervisor, RecoveriesCanBeDisabled) {
  SupervisorConfig c;
  c.recovery_behavior_enabled = false;
  c.planner_patience = 0.5;
  NavigationSupervisor s(c);
  s.start(0, Pose2{});
  auto in = driving(0, 0);
  in.plan_usable = false;
  Decision d;
  for (double t = 0.1; t < 1.0 && s.active(); t += 0.1) in.now = t, d = s.step(in);
  EXPECT_EQ(d.action, Action::kAborted);
  EXPECT_NE(d.reason.find("disabled"), std::string::npos);
}

TEST(NavigationSupervisor, RotateRecoveryIsSkippedOrStoppedWhereTurningWouldHitSomething) {
  SupervisorConfig c;
  c.planner_patience = 1.0;
  // Beside a pole: turning in place would swing a corner into it. The rotation is skipped.
  {
    NavigationSupervisor s(c);
    s.start(0, Pose2{});
    auto in = driving(0, 0);
    in.plan_usable = false;
    in.rotation_clear = false;
    std::vector<Action> seen;
    for (double t = 0.1; t < 40 && s.active(); t += 0.1) {
      in.now = t;
      const Decision d = s.step(in);
      if (seen.empty() || seen.back() != d.action) seen.push_back(d.action);
      if (d.action == Action::kAggressiveReset) {
        EXPECT_NE(d.reason.find("rotate recovery skipped"), std::string::npos);
      }
    }
    const std::vector<Action> want = {Action::kDrive, Action::kConservativeReset,
                                      Action::kDrive, Action::kAggressiveReset,
                                      Action::kDrive, Action::kAborted};
    ASSERT_EQ(seen.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(seen[i], want[i]) << i << ": " << actionName(seen[i]);
  }
  // Clear when the turn starts, blocked part way: it stops turning.
  {
    NavigationSupervisor s(c);
    s.start(0, Pose2{});
    auto in = driving(0, 0);
    in.plan_usable = false;
    double yaw = 0;
    int rotating = 0;
    for (double t = 0.1; t < 40 && s.active(); t += 0.1) {
      in.now = t;
      in.pose.yaw = yaw;
      in.rotation_clear = yaw < 1.0;
      const Decision d = s.step(in);
      if (d.action == Action::kRotate) yaw += d.velocity.angular * 0.1, ++rotating;
    }
    EXPECT_GT(rotating, 0);
    EXPECT_LT(yaw, 1.0 + 0.06) << "kept turning into the obstacle";
  }
}

TEST(NavigationSupervisor, YieldingToAWalkerIsNoFailureToFindAVelocity) {
  NavigationSupervisor s;  // controller_patience 5 s, oscillation_timeout 10 s
  s.start(0, Pose2{});
  auto in = driving(0.1, 0.0);
  in.command.status = Command::Status::kYielding;
  in.command.velocity = {};
  // Eight seconds of standing for a walker: no controller recovery (a walker pacing across the
  // path takes a while), zero velocity throughout.
  for (double t = 0.1; t < 8.0; t += 0.1) {
    in.now = t;
    const Decision d = s.step(in);
    ASSERT_EQ(d.action, Action::kDrive) << "t = " << t << ": " << d.reason;
    ASSERT_EQ(d.velocity.linear, 0.0);
  }
  // The same time with no valid trajectory at all is a failure: recovery after 5 s.
  NavigationSupervisor f;
  f.start(0, Pose2{});
  in.command.status = Command::Status::kNoValidTrajectory;
  bool recovered = false;
  for (double t = 0.1; t < 8.0 && !recovered; t += 0.1) {
    in.now = t;
    recovered = f.step(in).action == Action::kConservativeReset;
  }
  EXPECT_TRUE(recovered);
}
