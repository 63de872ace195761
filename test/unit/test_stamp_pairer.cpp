// StampPairer: masks and clouds paired by stamp, through time going back as a looping bag makes it.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <string>

#include <message_filters/sync_policies/exact_time.h>
#include <message_filters/synchronizer.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>

#include "footpath_nav/perception/stamp_pairer.h"

using footpath_nav::StampPairer;

namespace {

constexpr std::int64_t ms(int t) { return std::int64_t(t) * 1000000; }

// One loop of a bag like rosbags/sim_outdoor_grass.bag: images every 100 ms from 4.0 to 6.5 s,
// a cloud with every tenth; the mask of an image comes after the cloud of the same stamp.
// Returns the pairs made.
template <class Add>
int playLoop(Add add) {
  int pairs = 0;
  for (int t = 4000; t <= 6500; t += 100) {
    if (t % 1000 == 0) pairs += add(false, t);
    pairs += add(true, t);
  }
  return pairs;
}

}  // namespace

TEST(StampPairer, PairsEqualStampsInEitherOrder) {
  StampPairer<int, char> p(5);
  EXPECT_FALSE(p.addFirst(ms(100), 1));
  EXPECT_EQ(p.addSecond(ms(100), 'a'), 1);
  EXPECT_FALSE(p.addSecond(ms(200), 'b'));
  EXPECT_FALSE(p.addFirst(ms(150), 2));  // no partner of that stamp
  EXPECT_EQ(p.addFirst(ms(200), 3), 'b');
  EXPECT_EQ(p.waitingFirsts(), 1u);
  EXPECT_EQ(p.waitingSeconds(), 0u);
}

TEST(StampPairer, SumsWhatTheWaitingSecondsHold) {
  // What MaskToCloud's ~status reports as clouds_waiting_mb: the bytes of the clouds it holds.
  StampPairer<int, std::string> p(5);
  EXPECT_EQ(p.waitingSecondsSize([](const std::string& s) { return s.size(); }), 0u);
  p.addSecond(ms(100), std::string(300, 'a'));
  p.addSecond(ms(200), std::string(20, 'b'));
  EXPECT_EQ(p.waitingSecondsSize([](const std::string& s) { return s.size(); }), 320u);
  p.addFirst(ms(100), 1);  // pairs the first: no longer held
  EXPECT_EQ(p.waitingSecondsSize([](const std::string& s) { return s.size(); }), 20u);
}

TEST(StampPairer, ForgetsTheOldestArrivalNotTheOldestStamp) {
  StampPairer<int, char> p(2);
  p.addFirst(ms(900), 1);  // from before a jump back
  p.addFirst(ms(100), 2);
  p.addFirst(ms(200), 3);  // pushes out 900, which arrived first
  EXPECT_EQ(p.dropped(), 1u);
  EXPECT_FALSE(p.addSecond(ms(900), 'x'));
  EXPECT_TRUE(p.addSecond(ms(100), 'y'));
}

TEST(StampPairer, ARepeatedStampReplacesTheWaitingOne) {
  StampPairer<int, char> p(5);
  p.addFirst(ms(100), 1);
  p.addFirst(ms(100), 2);  // the same frame stamp in the next loop of a bag
  EXPECT_EQ(p.waitingFirsts(), 1u);
  EXPECT_EQ(p.addSecond(ms(100), 'a'), 2);
  EXPECT_EQ(p.waitingFirsts(), 0u);
}

TEST(StampPairer, EveryLoopOfABagPairsItsClouds) {
  StampPairer<int, int> p(5);
  for (int loop = 0; loop < 10; ++loop) {
    const int pairs = playLoop(
        [&](bool mask, int t) { return int(mask ? bool(p.addFirst(ms(t), t)) : bool(p.addSecond(ms(t), t))); });
    EXPECT_EQ(pairs, 3) << "loop " << loop;
  }
}

// Why: message_filters' ExactTime, fed the same loops, pairs the first loop only. The masks of
// 6.1-6.5 s have no cloud; they wait with stamps after the next loop's, and ExactTime drops the
// oldest stamp first, which is then always the newest arrival.
TEST(StampPairer, ExactTimeStallsWhereThePairerDoesNot) {
  ros::Time::init();
  using Policy = message_filters::sync_policies::ExactTime<sensor_msgs::Image, sensor_msgs::PointCloud2>;
  message_filters::Synchronizer<Policy> sync{Policy(5)};
  struct Counter {
    int signals = 0;
    void cb(const sensor_msgs::Image::ConstPtr&, const sensor_msgs::PointCloud2::ConstPtr&) { ++signals; }
  } counter;
  sync.registerCallback(&Counter::cb, &counter);
  const int& signals = counter.signals;
  std::vector<int> per_loop;
  for (int loop = 0; loop < 3; ++loop) {
    const int before = signals;
    playLoop([&](bool mask, int t) {
      const ros::Time stamp(t / 1000, (t % 1000) * 1000000);
      if (mask) {
        auto m = boost::make_shared<sensor_msgs::Image>();
        m->header.stamp = stamp;
        sync.add<0>(m);
      } else {
        auto c = boost::make_shared<sensor_msgs::PointCloud2>();
        c->header.stamp = stamp;
        sync.add<1>(c);
      }
      return 0;
    });
    per_loop.push_back(signals - before);
  }
  EXPECT_EQ(per_loop, (std::vector<int>{3, 0, 0}));
}

// A fast replay: a cloud with every image (40 a second at 4x), a mask for one image in ten. In
// order, only the clouds newer than the newest mask wait, whatever queue_size allows.
TEST(StampPairer, InOrderHoldsOnlyWhatCanStillPair) {
  StampPairer<int, int> in_order(40, true), by_arrival(40);
  int pairs_in_order = 0, pairs_by_arrival = 0;
  for (int loop = 0; loop < 3; ++loop) {
    in_order.clear(), by_arrival.clear();  // as MaskToCloud does when time goes back
    for (int t = 4000; t <= 6500; t += 25) {
      pairs_in_order += bool(in_order.addSecond(ms(t), t));
      pairs_by_arrival += bool(by_arrival.addSecond(ms(t), t));
      // The segmenter's mask of the image 100 ms back comes now (its latency).
      if (t >= 4100 && t % 250 == 100) {
        pairs_in_order += bool(in_order.addFirst(ms(t - 100), t));
        pairs_by_arrival += bool(by_arrival.addFirst(ms(t - 100), t));
        EXPECT_LE(in_order.waitingSeconds(), 4u) << "t " << t;  // 100 ms of clouds after the mask
      }
    }
  }
  EXPECT_EQ(pairs_in_order, pairs_by_arrival);
  EXPECT_EQ(pairs_in_order, 3 * 10);
  EXPECT_EQ(by_arrival.waitingSeconds(), 40u);
}

// The same replay with a segmenter as Segmentation is: 100 ms an image, a queue of one (it
// starts on the newest image once free, the others are never segmented). Told which image it
// started on, the pairer drops at once the clouds it skipped: only those since it started wait.
TEST(StampPairer, ExpectedFirstsDropTheCloudsASegmenterSkipped) {
  StampPairer<int, int> told(40, true), untold(40, true);
  int pairs_told = 0, pairs_untold = 0;
  std::size_t most_told = 0, most_untold = 0;
  std::optional<int> queued, in_segmentation;
  int busy_until = 0;
  for (int t = 4000; t <= 6500; t += 25) {
    if (in_segmentation && t >= busy_until) {  // its mask comes
      pairs_told += bool(told.addFirst(ms(*in_segmentation), 0));
      pairs_untold += bool(untold.addFirst(ms(*in_segmentation), 0));
      in_segmentation.reset();
    }
    queued = t;  // the camera's image replaces the one waiting
    if (!in_segmentation) {
      in_segmentation = queued, queued.reset(), busy_until = t + 100;
      told.expectFirst(ms(*in_segmentation));
    }
    pairs_told += bool(told.addSecond(ms(t), t));
    pairs_untold += bool(untold.addSecond(ms(t), t));
    most_told = std::max(most_told, told.waitingSeconds());
    most_untold = std::max(most_untold, untold.waitingSeconds());
  }
  EXPECT_EQ(pairs_told, pairs_untold);  // the same frames pair
  EXPECT_GE(pairs_told, 20);
  EXPECT_LE(most_told, 5u);  // the one in segmentation and 100 ms of clouds since
  EXPECT_GT(most_untold, most_told);
}

TEST(StampPairer, AnExpectedFirstKeepsItsCloudWhateverCameBefore) {
  StampPairer<int, char> p(5, true);
  p.addSecond(ms(100), 'a');
  p.addSecond(ms(200), 'b');
  p.expectFirst(ms(100));
  p.expectFirst(ms(300));  // 200 was skipped: its cloud goes, 100's stays
  EXPECT_EQ(p.waitingSeconds(), 1u);
  EXPECT_FALSE(p.addSecond(ms(250), 'c'));  // skipped too: never waits
  EXPECT_EQ(p.waitingSeconds(), 1u);
  EXPECT_EQ(p.addSecond(ms(300), 'd'), std::nullopt);  // expected: waits for its mask
  EXPECT_EQ(p.addFirst(ms(100), 1), 'a');
  EXPECT_EQ(p.addFirst(ms(300), 2), 'd');
  EXPECT_EQ(p.dropped(), 2u);
  // Time goes back (the next loop): clear() forgets the expectations too.
  p.clear();
  EXPECT_FALSE(p.addSecond(ms(150), 'e'));
  EXPECT_EQ(p.waitingSeconds(), 1u);
}

TEST(StampPairer, InOrderDropsAMaskWhoseCloudCanNoLongerCome) {
  StampPairer<int, char> p(5, true);
  p.addFirst(ms(100), 1);  // its cloud was lost
  p.addFirst(ms(200), 2);
  EXPECT_EQ(p.addSecond(ms(200), 'b'), 2);
  EXPECT_EQ(p.waitingFirsts(), 0u);  // 100 went: clouds come in order, 200 came
  EXPECT_EQ(p.dropped(), 1u);
  // Time goes back (the next loop): the new, older stamps pair as before.
  p.addSecond(ms(100), 'c');
  EXPECT_EQ(p.addFirst(ms(100), 3), 'c');
}
