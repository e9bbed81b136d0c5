#include "core/fusion/multi_view.h"

#include <cmath>

#include <gtest/gtest.h>

namespace floorwatch {
namespace {

TimedDetection D(double x, double y, double t, const std::string& robot = "r1") {
  TimedDetection d;
  d.location = {x, y, 0.15};
  d.timestamp = t;
  d.robot_id = robot;
  d.score = 1.0;
  return d;
}

TEST(MultiViewAnalyserTest, CompleteLinkageRequiresEveryPairWithinThreshold) {
  MultiViewAnalyser a{v1::FusionOptions()};
  const uint64_t c0 = a.Add(D(0.0, 0.0, 0));
  EXPECT_EQ(a.Add(D(0.9, 0.0, 1)), c0);  // 0.9 m from the only member
  // 0.9 m from the second member but 1.8 m from the first: single linkage
  // would join, complete linkage starts a new cluster.
  const uint64_t c1 = a.Add(D(1.8, 0.0, 2));
  EXPECT_NE(c1, c0);
  ASSERT_EQ(a.clusters().size(), 2u);
  EXPECT_EQ(a.clusters()[0].detections.size(), 2u);
  EXPECT_EQ(a.clusters()[1].detections.size(), 1u);
}

TEST(MultiViewAnalyserTest, ThresholdIsStrict) {
  MultiViewAnalyser a{v1::FusionOptions()};
  const uint64_t c0 = a.Add(D(0.0, 0.0, 0));
  EXPECT_NE(a.Add(D(1.0, 0.0, 1)), c0);  // exactly th apart: ||.|| < th fails
}

TEST(MultiViewAnalyserTest, DistanceIsPlanar) {
  MultiViewAnalyser a{v1::FusionOptions()};
  const uint64_t c0 = a.Add(D(0.0, 0.0, 0));
  TimedDetection high = D(0.5, 0.0, 1);
  high.location.z() = 5.0;
  EXPECT_EQ(a.Add(high), c0);
}

TEST(MultiViewAnalyserTest, JoinsTheNearestEligibleCluster) {
  MultiViewAnalyser a{v1::FusionOptions()};
  const uint64_t left = a.Add(D(0.0, 0.0, 0));
  const uint64_t right = a.Add(D(1.2, 0.0, 0));
  ASSERT_NE(left, right);
  EXPECT_EQ(a.Add(D(0.7, 0.0, 1)), right);  // 0.5 m from right, 0.7 m from left
  EXPECT_EQ(a.Add(D(0.5, 0.0, 1)), left);   // right now has 1.2 and 0.7: farthest 0.7 > 0.5
  // Equidistant: the older cluster wins.
  MultiViewAnalyser b{v1::FusionOptions()};
  const uint64_t first = b.Add(D(0.0, 0.0, 0));
  b.Add(D(1.2, 0.0, 0));
  EXPECT_EQ(b.Add(D(0.6, 0.0, 1)), first);
}

TEST(MultiViewAnalyserTest, CountGateNeedsFiveDetections) {
  MultiViewAnalyser a{v1::FusionOptions()};
  for (int i = 0; i < 4; ++i) a.Add(D(0.0, 0.0, i));  // 4 detections at 1 Hz
  EXPECT_TRUE(a.Validate(10).empty());
  EXPECT_EQ(a.clusters().size(), 1u);
  a.Add(D(0.0, 0.0, 4));  // the fifth: 5 / 4 s = 1.25 Hz
  std::vector<ValidatedCluster> v = a.Validate(20);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].num_detections, 5);
  EXPECT_DOUBLE_EQ(v[0].frequency_hz, 1.25);
}

TEST(MultiViewAnalyserTest, ScoreGateHoldsClustersOfLowMeanScoreAndIsOffByDefault) {
  auto run = [](double min_mean_score, double score) {
    v1::FusionOptions o;
    if (min_mean_score != 0) o.set_min_mean_score(min_mean_score);
    MultiViewAnalyser a{o};
    for (int i = 0; i < 5; ++i) {
      TimedDetection d = D(0.0, 0.0, i);
      d.score = i == 0 ? score + 0.4 : score - 0.1;  // mean: score
      a.Add(d);
    }
    return a.Validate(10);
  };
  EXPECT_EQ(run(0.0, 0.05).size(), 1u);   // off: any score
  EXPECT_EQ(run(0.5, 0.49).size(), 0u);   // mean below the gate
  std::vector<ValidatedCluster> v = run(0.5, 0.5);  // inclusive
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NEAR(v[0].mean_score, 0.5, 1e-12);
  EXPECT_EQ(run(-1.0, 0.05).size(), 1u);  // 0 or below: off
}

TEST(MultiViewAnalyserTest, FrequencyGateIsInclusiveAtOneHertz) {
  MultiViewAnalyser a{v1::FusionOptions()};
  for (int i = 0; i < 5; ++i) a.Add(D(0.0, 0.0, 1.25 * i));  // 5 over 5 s = 1 Hz
  ASSERT_EQ(a.Validate(10).size(), 1u);

  MultiViewAnalyser b{v1::FusionOptions()};
  for (int i = 0; i < 6; ++i) b.Add(D(0.0, 0.0, 1.3 * i));  // 6 over 6.5 s < 1 Hz
  EXPECT_TRUE(b.Validate(10).empty());
}

TEST(MultiViewAnalyserTest, FrequencyUsesTheClusterSizeNotTheNumberOfClusters) {
  MultiViewAnalyser a{v1::FusionOptions()};
  for (int i = 0; i < 5; ++i) a.Add(D(0.0, 0.0, 2.0 * i));  // 5 over 8 s = 0.625 Hz
  // Twenty other clusters far away: ||C|| / 8 s would be 21 / 8 = 2.6 Hz.
  for (int k = 0; k < 20; ++k) a.Add(D(10.0 + 3.0 * k, 0.0, 4.0));
  EXPECT_EQ(a.clusters().size(), 21u);
  EXPECT_TRUE(a.Validate(10).empty());
}

TEST(MultiViewAnalyserTest, SimultaneousDetectionsHaveInfiniteFrequency) {
  MultiViewAnalyser a{v1::FusionOptions()};
  for (int i = 0; i < 5; ++i) a.Add(D(0.1 * i, 0.0, 3.0));
  std::vector<ValidatedCluster> v = a.Validate(10);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_TRUE(std::isinf(v[0].frequency_hz));
}

TEST(MultiViewAnalyserTest, AgePruningDropsDetectionsOlderThanMaxAgeWithinACluster) {
  MultiViewAnalyser a{v1::FusionOptions()};
  // Three early detections, then five at 1 Hz more than 60 s later.
  for (int i = 0; i < 3; ++i) a.Add(D(0.0, 0.0, i));
  for (int i = 0; i < 5; ++i) a.Add(D(0.4, 0.0, 70 + i));
  ASSERT_EQ(a.clusters().size(), 1u);  // all within 1 m of each other
  // Without pruning: 8 detections over 74 s = 0.11 Hz, rejected.
  std::vector<ValidatedCluster> v = a.Validate(80);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].num_detections, 5);
  EXPECT_DOUBLE_EQ(v[0].first_time, 70.0);
  EXPECT_NEAR(v[0].location.x(), 0.4, 1e-12);  // mean of the kept ones only
}

TEST(MultiViewAnalyserTest, PruningKeepsDetectionsExactlyMaxAgeApart) {
  MultiViewAnalyser a{v1::FusionOptions()};
  a.Add(D(0.0, 0.0, 0));
  a.Add(D(0.0, 0.0, 60));  // |60 - 0| > 60 is false: both stay
  EXPECT_TRUE(a.Validate(61).empty());
  ASSERT_EQ(a.clusters().size(), 1u);
  EXPECT_EQ(a.clusters()[0].detections.size(), 2u);
}

TEST(MultiViewAnalyserTest, StaleClustersAreDroppedAtValidation) {
  MultiViewAnalyser a{v1::FusionOptions()};
  a.Add(D(0.0, 0.0, 0));
  a.Add(D(5.0, 0.0, 50));
  EXPECT_TRUE(a.Validate(70).empty());  // the first is older than 70 - 60
  ASSERT_EQ(a.clusters().size(), 1u);
  EXPECT_DOUBLE_EQ(a.clusters()[0].LastTime(), 50.0);
  EXPECT_EQ(a.num_detections(), 1u);
}

TEST(MultiViewAnalyserTest, ValidatedClustersLeaveTheSet) {
  MultiViewAnalyser a{v1::FusionOptions()};
  for (int i = 0; i < 5; ++i) a.Add(D(2.0, 1.0, i, i % 2 ? "b" : "a"));
  std::vector<ValidatedCluster> v = a.Validate(10);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].robot_ids, (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(a.clusters().empty());
  EXPECT_EQ(a.num_detections(), 0u);
  // A later detection at the same place starts a new cluster.
  const uint64_t next = a.Add(D(2.0, 1.0, 11));
  EXPECT_NE(next, v[0].cluster_id);
}

TEST(MultiViewAnalyserTest, MaxDetectionsBoundsMemoryByDroppingTheOldest) {
  v1::FusionOptions options;
  options.set_max_detections(10);
  MultiViewAnalyser a{options};
  for (int i = 0; i < 15; ++i) a.Add(D(3.0 * i, 0.0, i));  // 15 singleton clusters
  EXPECT_EQ(a.num_detections(), 10u);
  EXPECT_EQ(a.num_evicted(), 5u);
  ASSERT_EQ(a.clusters().size(), 10u);
  EXPECT_DOUBLE_EQ(a.clusters().front().FirstTime(), 5.0);
}

// --- min_detection_ratio (beyond the paper) --------------------------------

// Five detections at (0, 0) over 4 s, then `extra_looks` frames that looked
// at the place without a detection.
MultiViewAnalyser RatioCase(double min_ratio, int extra_looks) {
  v1::FusionOptions o;
  o.set_min_detection_ratio(min_ratio);
  MultiViewAnalyser a(o);
  const auto sees_everything = [](const Eigen::Vector3d&) { return true; };
  for (int i = 0; i < 5; ++i) {
    const uint64_t id = a.Add(D(0.0, 0.0, i));
    a.CountLooks(i, {id}, sees_everything);
  }
  for (int i = 0; i < extra_looks; ++i) a.CountLooks(4.0 + 0.1 * (i + 1), {}, sees_everything);
  return a;
}

TEST(MultiViewAnalyserTest, RatioGateIsOffByDefault) {
  MultiViewAnalyser a = RatioCase(0.0, 95);  // 5 detections in 100 looks
  std::vector<ValidatedCluster> v = a.Validate(10);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].num_looks, 100);
}

TEST(MultiViewAnalyserTest, RatioGateCountsDetectionsPerLook) {
  // 5 of 20 looks = 0.25: passes a 0.25 gate (inclusive), fails 0.3.
  MultiViewAnalyser at = RatioCase(0.25, 15);
  EXPECT_EQ(at.Validate(10).size(), 1u);
  MultiViewAnalyser above = RatioCase(0.3, 15);
  EXPECT_TRUE(above.Validate(10).empty());
  EXPECT_EQ(above.clusters().size(), 1u);  // kept: more detections may come
  // 5 of 21 looks: just below 0.25.
  MultiViewAnalyser below = RatioCase(0.25, 16);
  EXPECT_TRUE(below.Validate(10).empty());
}

TEST(MultiViewAnalyserTest, RatioGateDoesNotHoldAClusterNoViewLookedAt) {
  v1::FusionOptions o;
  o.set_min_detection_ratio(1.0);
  MultiViewAnalyser a(o);
  for (int i = 0; i < 5; ++i) a.Add(D(0.0, 0.0, i));  // frames without views: no CountLooks
  std::vector<ValidatedCluster> v = a.Validate(10);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].num_looks, 0);
}

TEST(MultiViewAnalyserTest, CountLooksCountsOneLookPerFrameAndOnlyWhereItLooked) {
  MultiViewAnalyser a{v1::FusionOptions()};
  const uint64_t here = a.Add(D(0.0, 0.0, 0));
  const uint64_t there = a.Add(D(5.0, 0.0, 0));
  a.Add(D(0.2, 0.0, 0));  // a second detection of `here` in the same frame
  // The frame joined `here` twice; the view sees nothing at x > 2.
  const auto sees_near = [](const Eigen::Vector3d& p) { return p.x() < 2.0; };
  a.CountLooks(0, {here, here}, sees_near);
  // A later frame without detections that sees only near places.
  a.CountLooks(1, {}, sees_near);
  // A detection joining a place the view says it does not observe is a look
  // there (and the view still sees `here`).
  a.CountLooks(2, {there}, sees_near);
  ASSERT_EQ(a.clusters().size(), 2u);
  EXPECT_EQ(a.clusters()[0].id, here);
  EXPECT_EQ(a.clusters()[0].looks, (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(a.clusters()[1].looks, (std::vector<double>{2}));
}

TEST(MultiViewAnalyserTest, LooksPerDetectionAreBounded) {
  MultiViewAnalyser a{v1::FusionOptions()};
  const uint64_t id = a.Add(D(0.0, 0.0, 0));
  const auto sees_everything = [](const Eigen::Vector3d&) { return true; };
  a.CountLooks(0, {id}, sees_everything);
  for (int i = 1; i < 1000; ++i) a.CountLooks(0.01 * i, {}, sees_everything);
  ASSERT_EQ(a.clusters().size(), 1u);
  const std::vector<double>& looks = a.clusters()[0].looks;
  ASSERT_EQ(looks.size(), MultiViewAnalyser::kMaxLooksPerDetection);
  EXPECT_DOUBLE_EQ(looks.back(), 9.99);  // the newest are kept
  a.Add(D(0.1, 0.0, 10));                // a second detection: room for twice as many
  for (int i = 0; i < 1000; ++i) a.CountLooks(10 + 0.01 * i, {}, sees_everything);
  EXPECT_EQ(a.clusters()[0].looks.size(), 2 * MultiViewAnalyser::kMaxLooksPerDetection);
}

TEST(MultiViewAnalyserTest, LooksAreAgedOutWithTheDetections) {
  v1::FusionOptions o;
  o.set_min_detection_ratio(0.5);
  MultiViewAnalyser a(o);
  const auto sees_everything = [](const Eigen::Vector3d&) { return true; };
  // 100 empty looks at the place long ago, older than t^ = 60 s before the
  // detections: they do not count against them.
  const uint64_t id = a.Add(D(0.0, 0.0, 0));
  a.CountLooks(0, {id}, sees_everything);
  for (int i = 1; i <= 100; ++i) a.CountLooks(0.1 * i, {}, sees_everything);
  for (int i = 0; i < 6; ++i) {
    const uint64_t j = a.Add(D(0.0, 0.0, 100 + i));
    ASSERT_EQ(j, id);
    a.CountLooks(100 + i, {j}, sees_everything);
  }
  std::vector<ValidatedCluster> v = a.Validate(110);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].num_detections, 6);  // the detection at t = 0 aged out too
  EXPECT_EQ(v[0].num_looks, 6);
}

}  // namespace
}  // namespace floorwatch
