// TimeJumpDetector: when a tf listener must clear its buffer, on the timelines a looping bag and
// a restarted simulator make.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "footpath_nav/timing/time_jump_detector.h"

using footpath_nav::TimeJumpDetector;
using Stamps = std::vector<std::pair<std::string, double>>;

TEST(TimeJumpDetector, SteadyTimeIsNoJump) {
  TimeJumpDetector d;
  for (double t = 4.0; t < 6.5; t += 0.02) EXPECT_FALSE(d.observe(t, Stamps{{"base_link", t}}));
  EXPECT_EQ(d.jumps(), 0u);
}

TEST(TimeJumpDetector, TheClockGoingBackIsAJump) {
  TimeJumpDetector d;
  d.observe(6.5, Stamps{{"base_link", 6.5}});
  EXPECT_TRUE(d.observe(4.0, Stamps{}));
  EXPECT_EQ(d.jumps(), 1u);
}

// A looping bag sends the next loop's first transforms while /clock still says 6.5 s.
TEST(TimeJumpDetector, ATransformFromTheNextLoopIsAJumpBeforeTheClockRestarts) {
  TimeJumpDetector d;
  d.observe(6.5, Stamps{{"base_link", 6.5}});
  EXPECT_TRUE(d.observe(6.5, Stamps{{"base_link", 4.0}}));
  // The clock then restarts: no second jump, the transform of 4.0 s is this timeline's.
  EXPECT_FALSE(d.observe(4.0, Stamps{{"base_link", 4.02}}));
  EXPECT_EQ(d.jumps(), 1u);
}

TEST(TimeJumpDetector, LateTransformsWithinTheToleranceAreNoJump) {
  TimeJumpDetector d(1.0);
  d.observe(10.0, Stamps{{"base_link", 10.0}});
  EXPECT_FALSE(d.observe(10.0, Stamps{{"base_link", 9.2}}));  // a slow publisher, out of order
  EXPECT_TRUE(d.observe(10.0, Stamps{{"base_link", 8.9}}));
}

TEST(TimeJumpDetector, FramesAreJudgedApart) {
  TimeJumpDetector d;
  d.observe(10.0, Stamps{{"base_link", 10.0}});
  // A frame whose publisher lags 5 s (first seen now) is not a jump; the next loop's is.
  EXPECT_FALSE(d.observe(10.0, Stamps{{"velodyne_stamped", 5.0}}));
  EXPECT_FALSE(d.observe(10.1, Stamps{{"base_link", 10.1}, {"velodyne_stamped", 5.1}}));
}

TEST(TimeJumpDetector, EveryLoopOfABagIsOneJump) {
  TimeJumpDetector d;
  for (int loop = 0; loop < 5; ++loop)
    for (double t = 4.0; t <= 6.5; t += 0.02) d.observe(t, Stamps{{"base_link", t}});
  EXPECT_EQ(d.jumps(), 4u);
}

TEST(TimeJumpDetector, RejectsANegativeTolerance) { EXPECT_THROW(TimeJumpDetector(-1.0), std::invalid_argument); }

// A restarted simulator: the clock goes back first, the transforms follow.
TEST(TimeJumpDetector, TheClockGoingBackThenItsTransformsIsOneJump) {
  TimeJumpDetector d;
  d.observe(100.0, Stamps{{"base_link", 100.0}});
  EXPECT_TRUE(d.observe(0.5, Stamps{}));
  EXPECT_FALSE(d.observe(0.52, Stamps{{"base_link", 0.5}}));
  EXPECT_FALSE(d.observe(0.54, Stamps{{"base_link", 0.54}}));
  EXPECT_EQ(d.jumps(), 1u);
}

// The old clock keeps ticking for a while after the next loop's first transform.
TEST(TimeJumpDetector, TheOldClockTickingOnIsTheSameJump) {
  TimeJumpDetector d;
  d.observe(6.5, Stamps{{"base_link", 6.5}});
  EXPECT_TRUE(d.observe(6.5, Stamps{{"base_link", 4.0}}));
  EXPECT_FALSE(d.observe(6.51, Stamps{{"base_link", 4.02}}));
  EXPECT_FALSE(d.observe(4.0, Stamps{{"base_link", 4.04}}));
  EXPECT_FALSE(d.observe(4.06, Stamps{{"base_link", 4.06}}));
  EXPECT_TRUE(d.observe(2.0, Stamps{{"base_link", 2.0}}));  // settled: a real jump again
  EXPECT_EQ(d.jumps(), 2u);
}
