// The local planner's critics and walker policy, one concern each: what each charges a candidate,
// and when the policy vetoes, yields or evades.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "footpath_nav/planning/trajectory_critics.h"
#include "footpath_nav/planning/walker_policy.h"

using namespace footpath_nav::planning;
using footpath_nav::costmap::Polygon;

namespace {

// An L-shaped path: (0, 0) -> (4, 0) -> (4, 3).
const Path kPath = {{0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, {4.0, 0.0, 0.0}, {4.0, 1.5, M_PI / 2}, {4.0, 3.0, M_PI / 2}};

Candidate endingAt(double x, double y, double yaw = 0.0, double occupancy = 0.0, double clearance = 1e9) {
  return {{0.3, 0.0}, {x, y, yaw}, occupancy, clearance};
}

Polygon jackal() { return {{0.25, 0.22}, {0.25, -0.22}, {-0.25, -0.22}, {-0.25, 0.22}}; }

MovingDisc walker(double x, double y, double vx, double vy) {
  MovingDisc d;
  d.x = x, d.y = y, d.vx = vx, d.vy = vy, d.radius = 0.25;
  return d;
}

}  // namespace

TEST(TrajectoryCritics, PathInUseMeasuresToThePolylineUpToTheLocalGoal) {
  const PathInUse all{&kPath, 0, 4}, first_leg{&kPath, 0, 2};
  EXPECT_DOUBLE_EQ(all.distanceTo(3.0, 0.5), 0.5);
  EXPECT_DOUBLE_EQ(all.distanceTo(4.5, 2.0), 0.5);  // beside the second leg
  EXPECT_DOUBLE_EQ(first_leg.distanceTo(4.5, 2.0), std::hypot(0.5, 2.0));  // that leg is not in use
  EXPECT_EQ(all.localGoal().y, 3.0);
}

TEST(TrajectoryCritics, PathAndGoalDistanceChargeTheirBiasPerMetre) {
  const PathInUse in_use{&kPath, 0, 4};
  const PathDistanceCritic path(32.0, in_use);
  const GoalDistanceCritic goal(24.0, in_use);
  EXPECT_DOUBLE_EQ(path.cost(endingAt(1.0, 0.25)), 32.0 * 0.25);
  EXPECT_DOUBLE_EQ(goal.cost(endingAt(4.0, 2.0)), 24.0 * 1.0);
  EXPECT_STREQ(path.name(), "path_distance");
}

TEST(TrajectoryCritics, ObstacleChargesTheHighestCellCost) {
  const ObstacleCritic obstacle(0.02);
  EXPECT_DOUBLE_EQ(obstacle.cost(endingAt(0, 0, 0, 200.0)), 4.0);
  EXPECT_DOUBLE_EQ(obstacle.cost(endingAt(0, 0, 0, 0.0)), 0.0);
}

TEST(TrajectoryCritics, WalkerComfortChargesOnlyWhatIsShortOfComfort) {
  const WalkerComfortCritic comfort(32.0, 0.95);
  EXPECT_DOUBLE_EQ(comfort.cost(endingAt(0, 0, 0, 0, 2.0)), 0.0);
  EXPECT_DOUBLE_EQ(comfort.cost(endingAt(0, 0, 0, 0, 0.45)), 32.0 * 0.5);
  EXPECT_FALSE(comfort.scoresStanding());
}

TEST(TrajectoryCritics, WalkerLaneChargesEndingBehindAWalkerInItsLane) {
  // A walker at (3, 0) walking along +x; its lane 0.8 m to either side.
  const WalkerLaneCritic lane(48.0, {{3.0, 0.0, 1.0, 0.0, 0.8}});
  EXPECT_DOUBLE_EQ(lane.cost(endingAt(2.0, 0.0)), 48.0 * 0.8);  // behind it, on its line
  EXPECT_DOUBLE_EQ(lane.cost(endingAt(2.0, 0.5)), 48.0 * 0.3);
  EXPECT_DOUBLE_EQ(lane.cost(endingAt(2.0, 1.0)), 0.0);  // out of its lane
  EXPECT_DOUBLE_EQ(lane.cost(endingAt(3.5, 0.0)), 0.0);  // ahead of it
}

TEST(TrajectoryCritics, PassingSideChargesSwitchingSidesInFrontOfAWalker) {
  const PassingSideCritic coming(16.0, true, {0.3, 0.4}), clear(16.0, false, {0.3, 0.4}),
      straight(16.0, true, {0.3, 0.0});
  Candidate other_way = endingAt(1, 0);
  other_way.velocity = {0.3, -0.5};
  Candidate same_way = other_way;
  same_way.velocity.angular = 0.5;
  EXPECT_DOUBLE_EQ(coming.cost(other_way), 16.0);
  EXPECT_DOUBLE_EQ(coming.cost(same_way), 0.0);
  EXPECT_DOUBLE_EQ(clear.cost(other_way), 0.0);
  EXPECT_DOUBLE_EQ(straight.cost(other_way), 0.0);  // not yet turning either way
}

TEST(TrajectoryCritics, AlignmentPrefersFacingThePath) {
  const PathInUse in_use{&kPath, 0, 4};
  const AlignmentCritic alignment(32.0, 0.325, in_use);
  EXPECT_DOUBLE_EQ(alignment.cost(endingAt(1.0, 0.0, 0.0)), 0.0);
  EXPECT_NEAR(alignment.cost(endingAt(1.0, 0.0, M_PI / 2)), 32.0 * 0.325, 1e-12);
}

TEST(TrajectoryCritics, ASetSumsItsCriticsAndScoresStandingByThoseThatDo) {
  const PathInUse in_use{&kPath, 0, 4};
  const PathDistanceCritic path(32.0, in_use);
  const WalkerComfortCritic comfort(32.0, 0.95);
  CriticSet set;
  set.add(&path);
  set.add(&comfort);
  const Candidate c = endingAt(1.0, 0.25, 0.0, 0.0, 0.45);
  EXPECT_DOUBLE_EQ(set.cost(c), 32.0 * 0.25 + 32.0 * 0.5);
  EXPECT_DOUBLE_EQ(set.standingCost(c), 32.0 * 0.25);
}

TEST(WalkerPolicy, NoWalkersNoVetoAndNothingToEvade) {
  const TrajectoryRollout rollout;
  const Polygon fp = jackal();
  WalkerPolicy policy(rollout, fp, {0, 0, 0}, {});
  EXPECT_FALSE(policy.active());
  EXPECT_FALSE(policy.walkerComing());
  EXPECT_FALSE(policy.mayStand());
  const auto c = policy.clearance({0.5, 0.0});
  EXPECT_FALSE(policy.vetoes(c, {0.5, 0.0}, {{0, 0, 0}}));
  EXPECT_EQ(policy.whenNoneMayBeDriven({0, 0, 0}).status, Command::Status::kNoValidTrajectory);
}

TEST(WalkerPolicy, VetoesDrivingIntoAWalkerAndEvadesWhenStandingWouldBeWalkedInto) {
  const TrajectoryRollout rollout;
  const Polygon fp = jackal();
  // Head-on at 1.2 m/s from 2.5 m: standing is walked into within dynamic_sim_time.
  WalkerPolicy policy(rollout, fp, {0, 0, 0}, {walker(2.5, 0.0, -1.2, 0.0)});
  EXPECT_TRUE(policy.active());
  EXPECT_TRUE(policy.walkerComing());
  EXPECT_FALSE(policy.mayStand());
  const Twist2 ahead{0.5, 0.0}, aside{0.5, 1.0};
  const auto straight = policy.clearance(ahead), turning = policy.clearance(aside);
  EXPECT_LT(straight.allowed, rollout.config().walker_clearance);
  EXPECT_GT(turning.allowed, straight.allowed);
  EXPECT_TRUE(policy.vetoes(straight, ahead, rollout.simulate({0, 0, 0}, ahead)));
  EXPECT_TRUE(policy.walkerInTheWay());
  const bool aside_vetoed = policy.vetoes(turning, aside, rollout.simulate({0, 0, 0}, aside));
  EXPECT_EQ(aside_vetoed, turning.allowed < rollout.config().walker_clearance);
  // Of the vetoed samples, the one keeping the most clearance, when it keeps more than standing.
  const double best = aside_vetoed ? turning.allowed : straight.allowed;
  const Command cmd = policy.whenNoneMayBeDriven({0, 0, 0});
  if (best > policy.standingClearance()) {
    EXPECT_EQ(cmd.status, Command::Status::kEvading);
    EXPECT_DOUBLE_EQ(cmd.velocity.angular, aside_vetoed ? 1.0 : 0.0);
  } else {
    EXPECT_EQ(cmd.status, Command::Status::kYielding);
    EXPECT_EQ(cmd.velocity.linear, 0.0);
  }
}

TEST(WalkerPolicy, AWalkerAheadWalkingAwayHasALaneAndOneCrossingAwayMayTurnBack) {
  const TrajectoryRollout rollout;
  const Polygon fp = jackal();
  WalkerPolicy same_way(rollout, fp, {0, 0, 0}, {walker(2.0, 0.1, 1.0, 0.0)});
  ASSERT_EQ(same_way.lanes().size(), 1u);
  EXPECT_NEAR(same_way.lanes()[0].half, 0.25 + 0.22 + rollout.config().walker_clearance, 1e-12);
  // Crossing 1 m ahead, walking away from the robot's line: the robot driving on at once meets it
  // if it turns back, so that sample keeps less clearance than against the walker alone.
  const MovingDisc crossing = walker(1.2, 0.6, 0.0, 1.0);
  WalkerPolicy across(rollout, fp, {0, 0, 0}, {crossing});
  EXPECT_TRUE(across.lanes().empty());
  const double alone = rollout.walkerClearance(fp, {0, 0, 0}, {0.5, 0.0}, {crossing});
  EXPECT_LT(across.clearance({0.5, 0.0}).comfort, alone);
}
