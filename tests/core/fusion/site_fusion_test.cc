#include "core/fusion/fusion.h"

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/core/fusion/test_views.h"

namespace floorwatch {
namespace {

using testing::ConstantDepth;
using testing::LookingAlong;
using testing::MakeView;

Detection At(double x, double y) {
  Detection d;
  d.centroid = {x, y, 0.15};
  d.obb.center = d.centroid;
  d.obb.extents = {1.6, 0.4, 0.3};
  d.score = 1.0;
  return d;
}

FrameObservation Obs(double t, std::vector<Detection> detections = {}) {
  FrameObservation o;
  o.timestamp = t;
  o.detections = std::move(detections);
  return o;
}

std::unique_ptr<SiteFusion> MakeSite(const v1::FusionOptions& options = {},
                                     std::optional<OccupancyMap> map = std::nullopt) {
  absl::StatusOr<std::unique_ptr<SiteFusion>> site =
      SiteFusion::Create(options, v1::MapVerificationOptions(), std::move(map));
  EXPECT_TRUE(site.ok()) << site.status();
  return std::move(*site);
}

std::vector<AlertEvent> Add(SiteFusion& site, const std::string& robot,
                            const FrameObservation& obs) {
  absl::StatusOr<std::vector<AlertEvent>> events = site.AddFrame(robot, obs);
  EXPECT_TRUE(events.ok()) << events.status();
  return events.ok() ? *events : std::vector<AlertEvent>{};
}

// Feeds one detection at (x, y) per second for t in [from, to); collects events.
std::vector<AlertEvent> FeedPerson(SiteFusion& site, double from, double to, double x, double y,
                                   const std::string& robot = "r1") {
  std::vector<AlertEvent> all;
  for (double t = from; t < to; t += 1.0) {
    for (AlertEvent& e : Add(site, robot, Obs(t, {At(x, y)}))) all.push_back(std::move(e));
  }
  return all;
}

TEST(SiteFusionTest, MinDetectionsAboveMaxDetectionsIsRefused) {
  // Once accepted: a site keeps at most max_detections, so no cluster ever
  // reached min_detections and no one was validated, without a word.
  v1::FusionOptions o;
  o.set_min_detections(50);
  o.set_max_detections(10);
  absl::Status s = ValidateFusionOptions(o);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("min_detections = 50"), std::string::npos) << s;
  EXPECT_NE(s.message().find("max_detections = 10"), std::string::npos) << s;
  o.set_max_detections(50);
  EXPECT_TRUE(ValidateFusionOptions(o).ok());
}

TEST(SiteFusionTest, ValidatesEveryPeriodOfSensorTime) {
  auto site = MakeSite();
  // t0 = 0: validations at 10, 20, ...
  std::vector<AlertEvent> before = FeedPerson(*site, 0, 10, 2.0, 0.0);  // t = 0..9
  EXPECT_TRUE(before.empty());
  EXPECT_DOUBLE_EQ(site->Snapshot().next_validation, 10.0);
  std::vector<AlertEvent> at10 = Add(*site, "r1", Obs(10.0));
  ASSERT_EQ(at10.size(), 1u);
  EXPECT_EQ(at10[0].type, AlertEventType::kConfirmed);
  EXPECT_DOUBLE_EQ(at10[0].timestamp, 10.0);
  EXPECT_EQ(at10[0].robot_id, "r1");
  EXPECT_EQ(at10[0].person.id, 1u);
  EXPECT_EQ(at10[0].person.detection_count, 10);
  EXPECT_DOUBLE_EQ(at10[0].person.first_seen, 0.0);
  EXPECT_DOUBLE_EQ(at10[0].person.last_seen, 9.0);
  EXPECT_NEAR(at10[0].person.location.x(), 2.0, 1e-12);
  EXPECT_NEAR(at10[0].person.confidence, 1.0 - std::exp2(-2.0), 1e-12);
  EXPECT_EQ(site->People().size(), 1u);
  EXPECT_DOUBLE_EQ(site->Snapshot().next_validation, 20.0);
}

TEST(SiteFusionTest, ValidationPeriodIsRelativeToTheFirstFrame) {
  auto site = MakeSite();
  Add(*site, "r1", Obs(100.5));  // t0
  EXPECT_TRUE(FeedPerson(*site, 101.5, 110.5, 1.0, 1.0).empty());
  std::vector<AlertEvent> events = Add(*site, "r1", Obs(110.5));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_DOUBLE_EQ(events[0].timestamp, 110.5);
}

TEST(SiteFusionTest, DetectionsOfTheTriggeringFrameWaitForTheNextValidation) {
  auto site = MakeSite();
  FeedPerson(*site, 0, 4, 2.0, 0.0);  // 4 detections: one short of n^
  // The fifth arrives exactly at the validation time: not part of it.
  EXPECT_TRUE(Add(*site, "r1", Obs(10.0, {At(2.0, 0.0)})).empty());
  EXPECT_TRUE(site->People().empty());
}

TEST(SiteFusionTest, TooFewOrTooSparseDetectionsAreNotConfirmed) {
  auto site = MakeSite();
  std::vector<AlertEvent> events;
  // 4 detections at 1 Hz at A; 6 detections every 3 s at B (0.36 Hz).
  for (int i = 0; i < 18; ++i) {
    std::vector<Detection> ds;
    if (i < 4) ds.push_back(At(0.0, 0.0));
    if (i % 3 == 0) ds.push_back(At(5.0, 0.0));
    for (auto& e : Add(*site, "r1", Obs(i, ds))) events.push_back(e);
  }
  for (auto& e : Add(*site, "r1", Obs(30))) events.push_back(e);
  EXPECT_TRUE(events.empty());
  EXPECT_TRUE(site->People().empty());
}

TEST(SiteFusionTest, AGapRunsTheDueValidationBeforeTheNewFrame) {
  auto site = MakeSite();
  FeedPerson(*site, 0, 5, 2.0, 0.0);
  std::vector<AlertEvent> events = Add(*site, "r1", Obs(35.0, {At(-3.0, 0.0)}));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, AlertEventType::kConfirmed);
  EXPECT_DOUBLE_EQ(events[0].timestamp, 10.0);  // the validation's sensor time
  EXPECT_DOUBLE_EQ(site->Snapshot().next_validation, 40.0);
  EXPECT_EQ(site->Snapshot().validations, 2u);  // 10 and 30 (20 changes nothing)
}

TEST(SiteFusionTest, SamePlaceKeepsItsIdAndMovingIsReported) {
  auto site = MakeSite();
  std::vector<AlertEvent> events = FeedPerson(*site, 0, 21, 2.0, 0.0);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].type, AlertEventType::kConfirmed);
  EXPECT_EQ(events[1].type, AlertEventType::kUpdated);
  EXPECT_DOUBLE_EQ(events[1].timestamp, 20.0);
  EXPECT_EQ(events[1].person.id, events[0].person.id);
  EXPECT_FALSE(events[1].moved);
  EXPECT_EQ(events[1].person.detection_count, 20);
  EXPECT_EQ(events[1].person.validations, 2);
  EXPECT_GT(events[1].person.confidence, events[0].person.confidence);

  // Shifted by 0.5 m (> moved_distance_m 0.3, < same_person_distance_m 1).
  // The cluster validated at 30 holds the detection of t = 20 at x = 2.0 (it
  // came after the validation at 20) and nine at x = 2.5: mean 2.45.
  std::vector<AlertEvent> moved = FeedPerson(*site, 21, 31, 2.5, 0.0);
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_EQ(moved[0].type, AlertEventType::kUpdated);
  EXPECT_EQ(moved[0].person.id, events[0].person.id);
  EXPECT_TRUE(moved[0].moved);
  EXPECT_NEAR(moved[0].moved_m, 0.45, 1e-9);
  EXPECT_NEAR(moved[0].person.location.x(), 2.45, 1e-9);
}

TEST(SiteFusionTest, ClustersOfOnePersonInOneValidationMakeOneEvent) {
  // Detections cycling over x = 0, 0.6, 1.2 split into two complete-linkage
  // clusters (means 0.3 and 1.2, 0.9 m apart: the same person).
  auto site = MakeSite();
  std::vector<AlertEvent> events;
  const double xs[3] = {0.0, 0.6, 1.2};
  for (int i = 0; i <= 30; ++i) {
    std::vector<Detection> ds;
    if (i < 30) ds.push_back(At(xs[i % 3], 0.0));
    for (auto& e : Add(*site, "r1", Obs(i / 3.0, ds))) events.push_back(e);
  }
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, AlertEventType::kConfirmed);
  EXPECT_EQ(events[0].person.detection_count, 30);
  EXPECT_EQ(events[0].person.validations, 1);
  EXPECT_NEAR(events[0].person.location.x(), 0.6, 1e-9);  // weighted mean of both
  EXPECT_EQ(site->People().size(), 1u);
}

TEST(SiteFusionTest, PeopleThatComeCloseAreMergedIntoTheOlder) {
  auto site = MakeSite();
  std::vector<AlertEvent> events = FeedPerson(*site, 0, 10, 0.0, 0.0);      // A at x = 0
  std::vector<AlertEvent> b = FeedPerson(*site, 10, 20, 1.1, 0.0);          // 1.1 m away
  std::vector<AlertEvent> c = FeedPerson(*site, 20, 30, 0.7, 0.0);          // B moves closer
  std::vector<AlertEvent> at30 = Add(*site, "r1", Obs(30));
  ASSERT_EQ(b.size(), 1u);  // A confirmed at 10
  ASSERT_EQ(c.size(), 1u);  // B confirmed at 20
  EXPECT_EQ(c[0].type, AlertEventType::kConfirmed);
  const uint64_t a_id = b[0].person.id, b_id = c[0].person.id;
  ASSERT_LT(a_id, b_id);
  // At 30 B's new cluster (x = 0.7) moves B within 1 m of A: one person left.
  ASSERT_EQ(at30.size(), 2u);
  EXPECT_EQ(at30[0].type, AlertEventType::kUpdated);
  EXPECT_EQ(at30[0].person.id, a_id);
  EXPECT_EQ(at30[0].person.detection_count, 30);
  EXPECT_NEAR(at30[0].person.location.x(), 0.7 * 20 / 30, 1e-9);  // detection-weighted
  EXPECT_TRUE(at30[0].moved);
  EXPECT_EQ(at30[1].type, AlertEventType::kCleared);
  EXPECT_EQ(at30[1].person.id, b_id);
  EXPECT_EQ(at30[1].merged_into, a_id);
  ASSERT_EQ(site->People().size(), 1u);
  EXPECT_EQ(site->People()[0].id, a_id);
}

TEST(SiteFusionTest, APersonConfirmedAndMergedInOneValidationIsNeverReported) {
  auto site = MakeSite();
  FeedPerson(*site, 0, 10, 0.0, 0.0);  // P at (0, 0)
  std::vector<AlertEvent> at10 = Add(*site, "r1", Obs(10));
  ASSERT_EQ(at10.size(), 1u);
  const uint64_t p_id = at10[0].person.id;
  // Three clusters: X at (1.35, 0) (1.35 m from P: a new person), Y1 and Y2
  // at (0.5, -+0.6) (0.78 m from P, 1.2 m from each other, 1.04 m from X).
  // Both update P, which ends at (0.5, 0), 0.85 m from X: merged.
  std::vector<AlertEvent> events;
  for (int t = 11; t <= 20; ++t) {
    std::vector<Detection> ds;
    if (t < 20) ds = {At(1.35, 0.0), At(0.5, -0.6), At(0.5, 0.6)};
    for (auto& e : Add(*site, "r1", Obs(t, ds))) events.push_back(e);
  }
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, AlertEventType::kUpdated);
  EXPECT_EQ(events[0].person.id, p_id);
  EXPECT_EQ(events[0].person.detection_count, 10 + 9 + 9 + 9);
  EXPECT_EQ(site->People().size(), 1u);
}

TEST(SiteFusionTest, AnotherPlaceIsAnotherPerson) {
  auto site = MakeSite();
  std::vector<AlertEvent> events;
  for (int i = 0; i <= 10; ++i) {
    for (auto& e : Add(*site, "r1", Obs(i, {At(0.0, 0.0), At(4.0, 0.0)}))) events.push_back(e);
  }
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].person.id, 1u);
  EXPECT_EQ(events[1].person.id, 2u);
  EXPECT_NEAR(events[0].person.location.x(), 0.0, 1e-12);  // clusters in creation order
  EXPECT_NEAR(events[1].person.location.x(), 4.0, 1e-12);
  EXPECT_EQ(site->People().size(), 2u);
}

TEST(SiteFusionTest, MapRejectedDetectionsDoNotCountButStayVisible) {
  OccupancyMap map;
  map.width = 100;
  map.height = 100;
  map.resolution = 0.1;
  map.origin_x = -5;
  map.origin_y = -5;
  map.data.assign(10000, OccupancyMap::kFree);
  int col = 0, row = 0;
  ASSERT_TRUE(map.WorldToCell(2.0, 0.0, &col, &row));
  map.at(col, row) = 100;  // a sofa under (2, 0)
  auto site = MakeSite({}, map);
  ASSERT_NE(site->map_verifier(), nullptr);
  std::vector<AlertEvent> events;
  for (int i = 0; i <= 10; ++i) {
    std::vector<Detection> verified;
    absl::StatusOr<std::vector<AlertEvent>> r =
        site->AddFrame("r1", Obs(i, {At(2.0, 0.0), At(-2.0, 0.0)}), &verified);
    ASSERT_TRUE(r.ok());
    for (auto& e : *r) events.push_back(e);
    ASSERT_EQ(verified.size(), 2u);
    EXPECT_FALSE(verified[0].map_ok);
    EXPECT_EQ(verified[0].map_reason, "occupied 100%");
    EXPECT_TRUE(verified[1].map_ok);
  }
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NEAR(events[0].person.location.x(), -2.0, 1e-12);
  EXPECT_EQ(site->Snapshot().rejected_detections, 11u);
}

TEST(SiteFusionTest, DetectionsWithoutAPoseAreRejected) {
  auto site = MakeSite();
  std::vector<AlertEvent> events;
  for (int i = 0; i <= 10; ++i) {
    FrameObservation o = Obs(i, {At(2.0, 0.0)});
    o.in_map_frame = false;
    std::vector<Detection> verified;
    absl::StatusOr<std::vector<AlertEvent>> r = site->AddFrame("r1", o, &verified);
    ASSERT_TRUE(r.ok());
    EXPECT_TRUE(r->empty());
    ASSERT_EQ(verified.size(), 1u);
    EXPECT_FALSE(verified[0].map_ok);
  }
  EXPECT_TRUE(site->People().empty());
}

// --- The clearing rule -----------------------------------------------------

class ClearingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    site_ = MakeSite();
    std::vector<AlertEvent> e = FeedPerson(*site_, 0, 10, 2.0, 0.0);
    std::vector<AlertEvent> c = Add(*site_, "r1", Obs(10.0));
    ASSERT_EQ(c.size(), 1u);
    ASSERT_EQ(c[0].type, AlertEventType::kConfirmed);
    id_ = c[0].person.id;
  }
  // A frame at t with a view from (0, 0, 0.5) along `yaw` seeing `depth`.
  std::vector<AlertEvent> Look(double t, double yaw, const DepthImage* depth,
                               std::vector<Detection> ds = {}) {
    FrameObservation o = Obs(t, std::move(ds));
    o.view = MakeView(t, LookingAlong({0, 0, 0.5}, yaw), depth);
    return Add(*site_, "r1", o);
  }
  std::unique_ptr<SiteFusion> site_;
  uint64_t id_ = 0;
};

TEST_F(ClearingTest, SeenEmptyForTenSecondsIsCleared) {
  auto floor_behind = ConstantDepth(5.0);
  std::vector<AlertEvent> cleared;
  double cleared_at = -1;
  for (double t = 10.5; t < 30; t += 0.5) {
    for (AlertEvent& e : Look(t, 0.0, floor_behind.get())) {
      if (e.type == AlertEventType::kCleared) {
        cleared.push_back(e);
        cleared_at = t;
      }
    }
    if (!cleared.empty()) break;
  }
  ASSERT_EQ(cleared.size(), 1u);
  EXPECT_EQ(cleared[0].person.id, id_);
  EXPECT_DOUBLE_EQ(cleared_at, 20.5);  // first look at 10.5, 10 s of looking
  EXPECT_DOUBLE_EQ(cleared[0].timestamp, 20.5);
  EXPECT_GE(cleared[0].person.looked_empty_s, 10.0);
  EXPECT_TRUE(site_->People().empty());
}

TEST_F(ClearingTest, OutOfViewIsKept) {
  auto floor_behind = ConstantDepth(5.0);
  for (double t = 10.5; t < 60; t += 0.5) {
    for (AlertEvent& e : Look(t, M_PI, floor_behind.get())) {  // looking away
      EXPECT_NE(e.type, AlertEventType::kCleared);
    }
  }
  ASSERT_EQ(site_->People().size(), 1u);
  EXPECT_DOUBLE_EQ(site_->People()[0].looked_empty_s, 0.0);
}

TEST_F(ClearingTest, OccludedIsKept) {
  auto obstacle = ConstantDepth(1.0);  // something 1 m in front hides the place at 2 m
  for (double t = 10.5; t < 60; t += 0.5) {
    for (AlertEvent& e : Look(t, 0.0, obstacle.get())) EXPECT_NE(e.type, AlertEventType::kCleared);
  }
  EXPECT_EQ(site_->People().size(), 1u);
}

TEST_F(ClearingTest, FramesWithoutAViewNeverClear) {
  for (double t = 10.5; t < 60; t += 0.5) Add(*site_, "r1", Obs(t));
  EXPECT_EQ(site_->People().size(), 1u);
}

TEST_F(ClearingTest, ADetectionThereRestartsTheClock) {
  auto floor_behind = ConstantDepth(5.0);
  for (double t = 10.5; t < 18.5; t += 0.5) Look(t, 0.0, floor_behind.get());
  EXPECT_NEAR(site_->People()[0].looked_empty_s, 7.5, 1e-9);
  Look(18.5, 0.0, floor_behind.get(), {At(2.1, 0.0)});  // seen again
  EXPECT_DOUBLE_EQ(site_->People()[0].looked_empty_s, 0.0);
  EXPECT_DOUBLE_EQ(site_->People()[0].last_seen, 18.5);
  for (double t = 19.0; t < 28.0; t += 0.5) {
    for (AlertEvent& e : Look(t, 0.0, floor_behind.get())) {
      EXPECT_NE(e.type, AlertEventType::kCleared);
    }
  }
  EXPECT_EQ(site_->People().size(), 1u);
}

TEST_F(ClearingTest, AMapRejectedDetectionThereHoldsTheAlert) {
  // The same site with a map where the person's place is on furniture.
  OccupancyMap map;
  map.width = 200;
  map.height = 200;
  map.resolution = 0.05;
  map.origin_x = -5;
  map.origin_y = -5;
  map.data.assign(40000, OccupancyMap::kFree);
  int col = 0, row = 0;
  ASSERT_TRUE(map.WorldToCell(2.3, 0.0, &col, &row));
  map.at(col, row) = 100;
  auto site = MakeSite({}, map);
  FeedPerson(*site, 0, 11, 2.0, 0.0);
  ASSERT_EQ(site->People().size(), 1u);
  auto floor_behind = ConstantDepth(5.0);
  for (double t = 11; t < 40; t += 0.5) {
    FrameObservation o = Obs(t, {At(2.3, 0.0)});  // on the furniture: rejected
    o.view = MakeView(t, LookingAlong({0, 0, 0.5}, 0.0), floor_behind.get());
    std::vector<Detection> verified;
    absl::StatusOr<std::vector<AlertEvent>> r = site->AddFrame("r1", o, &verified);
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(verified.size(), 1u);
    EXPECT_FALSE(verified[0].map_ok);
    for (const AlertEvent& e : *r) EXPECT_NE(e.type, AlertEventType::kCleared);
  }
  ASSERT_EQ(site->People().size(), 1u);
  EXPECT_DOUBLE_EQ(site->People()[0].last_seen, 10.0);  // accepted detections only
  // The rejected detections are not clustered: only the accepted one of t = 10
  // (added after the validation at 10) is pending.
  ASSERT_EQ(site->Snapshot().clusters.size(), 1u);
  EXPECT_EQ(site->Snapshot().clusters[0].num_detections, 1);
  EXPECT_EQ(site->Snapshot().rejected_detections, 58u);
}

TEST_F(ClearingTest, SeparateGlimpsesDoNotAddUpToALongLook) {
  auto floor_behind = ConstantDepth(5.0);
  // One look every 5 s: each gap counts max_view_gap_s = 1 s.
  for (double t = 11; t <= 51; t += 5) Look(t, 0.0, floor_behind.get());
  ASSERT_EQ(site_->People().size(), 1u);
  EXPECT_NEAR(site_->People()[0].looked_empty_s, 8.0, 1e-9);
}

TEST_F(ClearingTest, AClearedPersonFoundAgainIsANewAlert) {
  auto floor_behind = ConstantDepth(5.0);
  for (double t = 10.5; t <= 21; t += 0.5) Look(t, 0.0, floor_behind.get());
  ASSERT_TRUE(site_->People().empty());
  std::vector<AlertEvent> again = FeedPerson(*site_, 21, 41, 2.0, 0.0);
  ASSERT_FALSE(again.empty());
  EXPECT_EQ(again[0].type, AlertEventType::kConfirmed);
  EXPECT_NE(again[0].person.id, id_);
}

// --- Resolved by an operator ------------------------------------------------

TEST(SiteFusionTest, AResolvedPersonIsRemovedWithTheDetectionsPendingThere) {
  auto site = MakeSite();
  std::vector<AlertEvent> first = FeedPerson(*site, 0, 11, 2.0, 0.0);  // confirmed at 10
  ASSERT_EQ(first.size(), 1u);
  const uint64_t id = first[0].person.id;
  // Detections after the confirmation, at the person's place and elsewhere:
  // pending clusters until the validation at 20.
  for (double t = 11; t < 17; t += 1.0) {
    EXPECT_TRUE(Add(*site, "r1", Obs(t, {At(2.0, 0.3), At(6.0, 0.0)})).empty());
  }
  std::optional<Person> resolved = site->Resolve(id);
  ASSERT_TRUE(resolved.has_value());
  EXPECT_EQ(resolved->id, id);
  EXPECT_NEAR(resolved->location.x(), 2.0, 1e-9);
  EXPECT_TRUE(site->People().empty());
  ASSERT_EQ(site->Snapshot().clusters.size(), 1u);  // only the one at x = 6 is left
  EXPECT_NEAR(site->Snapshot().clusters[0].location.x(), 6.0, 1e-9);
  // The validation at 20: the cluster at x = 6 is a new person; nothing is
  // confirmed again at x = 2 (its detections were dropped), no UPDATED for
  // the resolved person.
  std::vector<AlertEvent> at20 = Add(*site, "r1", Obs(20.0));
  ASSERT_EQ(at20.size(), 1u);
  EXPECT_EQ(at20[0].type, AlertEventType::kConfirmed);
  EXPECT_NEAR(at20[0].person.location.x(), 6.0, 1e-9);
  EXPECT_NE(at20[0].person.id, id);
  // Still lying there: new detections confirm a new person, never the old id.
  std::vector<AlertEvent> again = FeedPerson(*site, 21, 31, 2.0, 0.0);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].type, AlertEventType::kConfirmed);
  EXPECT_NEAR(again[0].person.location.x(), 2.0, 1e-9);
  EXPECT_NE(again[0].person.id, id);
  EXPECT_NE(again[0].person.id, at20[0].person.id);
}

TEST(SiteFusionTest, ResolvingMeasuresOnTheFloorAndLeavesANeighboursSupport) {
  auto site = MakeSite();
  // Two people 1.6 m apart (same_person_distance_m = linkage = 1.0 m).
  for (double t = 0; t < 10; t += 1.0) {
    EXPECT_TRUE(Add(*site, "r1", Obs(t, {At(2.0, 0.0), At(3.6, 0.0)})).empty());
  }
  // Pending after the validation at 10: a cluster 0.8 m from A on the floor
  // but 0.7 m higher (1.06 m in 3-D: still A's for the fusion, which
  // matches on the floor), and one within 1 m of both people, 0.85 m from A
  // and 0.75 m from B: B's.
  std::vector<AlertEvent> confirmed;
  for (double t = 10; t < 16; t += 1.0) {
    Detection high = At(2.0, 0.8);
    high.centroid.z() = 0.85;
    high.obb.center = high.centroid;
    for (AlertEvent& e : Add(*site, "r1", Obs(t, {high, At(2.85, 0.0)}))) confirmed.push_back(e);
  }
  ASSERT_EQ(confirmed.size(), 2u);
  const uint64_t a = confirmed[0].person.location.x() < 3 ? confirmed[0].person.id
                                                           : confirmed[1].person.id;
  ASSERT_EQ(site->Snapshot().clusters.size(), 2u);
  ASSERT_TRUE(site->Resolve(a).has_value());
  // The high cluster went with A; the one nearer to B stays B's support.
  ASSERT_EQ(site->Snapshot().clusters.size(), 1u);
  EXPECT_NEAR(site->Snapshot().clusters[0].location.x(), 2.85, 1e-9);
  std::vector<AlertEvent> at20 = Add(*site, "r1", Obs(20.0));
  ASSERT_EQ(at20.size(), 1u);
  EXPECT_EQ(at20[0].type, AlertEventType::kUpdated);  // B, not a new person
  EXPECT_NE(at20[0].person.id, a);
}

TEST(SiteFusionTest, ResolvingAnUnknownOrResolvedPersonChangesNothing) {
  auto site = MakeSite();
  ASSERT_EQ(FeedPerson(*site, 0, 11, 2.0, 0.0).size(), 1u);
  const uint64_t id = site->People().at(0).id;
  EXPECT_FALSE(site->Resolve(id + 7).has_value());
  EXPECT_EQ(site->People().size(), 1u);
  EXPECT_TRUE(site->Resolve(id).has_value());
  EXPECT_FALSE(site->Resolve(id).has_value());
  EXPECT_TRUE(site->People().empty());
}

// --- Adopted from an earlier server run -----------------------------------

TEST(SiteFusionTest, AnAdoptedPersonSeenAgainIsUpdatedNotConfirmedAgain) {
  auto site = MakeSite();
  absl::StatusOr<uint64_t> adopted = site->Adopt({2.0, 0.0, 0.15}, 12);
  ASSERT_TRUE(adopted.ok()) << adopted.status();
  EXPECT_EQ(*adopted, 1u);
  ASSERT_EQ(site->People().size(), 1u);
  EXPECT_EQ(site->People()[0].carried_detections, 12);
  EXPECT_NEAR(site->People()[0].confidence, 1.0 - std::exp2(-12.0 / 5), 1e-12);
  // Its times are unknown until this run detects it.
  EXPECT_TRUE(std::isinf(site->People()[0].first_seen) && site->People()[0].first_seen > 0);
  EXPECT_TRUE(std::isinf(site->People()[0].last_seen) && site->People()[0].last_seen < 0);
  std::vector<AlertEvent> events = FeedPerson(*site, 100, 111, 2.3, 0.0);  // validation at 110
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, AlertEventType::kUpdated);
  EXPECT_EQ(events[0].person.id, *adopted);
  EXPECT_EQ(events[0].person.detection_count, 12 + 10);
  EXPECT_EQ(events[0].person.carried_detections, 12);
  EXPECT_DOUBLE_EQ(events[0].person.first_seen, 100.0);
  EXPECT_DOUBLE_EQ(events[0].person.last_seen, 109.0);
  EXPECT_DOUBLE_EQ(events[0].person.confirmed_at, 0.0);  // the site's clock when adopted
  EXPECT_NEAR(events[0].person.location.x(), 2.3, 1e-9);  // the new cluster's mean
  // A new person elsewhere takes the next id.
  std::vector<AlertEvent> other = FeedPerson(*site, 111, 121, 6.0, 0.0);
  ASSERT_EQ(other.size(), 1u);
  EXPECT_EQ(other[0].type, AlertEventType::kConfirmed);
  EXPECT_EQ(other[0].person.id, 2u);
}

TEST(SiteFusionTest, AnAdoptedPersonWhosePlaceIsSeenEmptyIsCleared) {
  auto site = MakeSite();
  auto floor_behind = ConstantDepth(5.0);
  ASSERT_TRUE(site->Adopt({2.0, 0.0, 0.15}, 8).ok());
  std::vector<AlertEvent> cleared;
  for (double t = 50; t < 70 && cleared.empty(); t += 0.5) {
    FrameObservation o = Obs(t);
    o.view = MakeView(t, LookingAlong({0, 0, 0.5}, 0.0), floor_behind.get());
    for (AlertEvent& e : Add(*site, "r1", o)) {
      if (e.type == AlertEventType::kCleared) cleared.push_back(e);
    }
  }
  ASSERT_EQ(cleared.size(), 1u);
  EXPECT_EQ(cleared[0].person.id, 1u);
  EXPECT_EQ(cleared[0].merged_into, 0u);
  EXPECT_TRUE(site->People().empty());
}

TEST(SiteFusionTest, ANewPersonNearAnAdoptedOneIsMergedIntoIt) {
  auto site = MakeSite();
  // Adopted while the site already runs.
  EXPECT_TRUE(Add(*site, "r1", Obs(5.0)).empty());
  ASSERT_TRUE(site->Adopt({2.0, 0.0, 0.15}, 6).ok());
  EXPECT_DOUBLE_EQ(site->People().at(0).confirmed_at, 5.0);
  // A cluster 1.2 m away (farther than same_person_distance_m) is a new
  // person; a later one between them brings the two within 1 m of each
  // other, and the newer is merged into the adopted one.
  std::vector<AlertEvent> second = FeedPerson(*site, 6, 16, 3.2, 0.0);  // validation at 15
  ASSERT_EQ(second.size(), 1u);
  ASSERT_EQ(second[0].type, AlertEventType::kConfirmed);
  const uint64_t newer = second[0].person.id;
  std::vector<AlertEvent> merge = FeedPerson(*site, 16, 26, 2.6, 0.0);
  bool cleared_into_adopted = false;
  for (const AlertEvent& e : merge) {
    if (e.type == AlertEventType::kCleared && e.person.id == newer) {
      cleared_into_adopted = e.merged_into == 1u;
    }
  }
  EXPECT_TRUE(cleared_into_adopted);
  ASSERT_EQ(site->People().size(), 1u);
  EXPECT_EQ(site->People()[0].id, 1u);
  EXPECT_EQ(site->People()[0].carried_detections, 6);
}

TEST(SiteFusionTest, TwoAdoptedPeopleWithinReachAreMergedAtTheFirstValidation) {
  // Two alerts an earlier run left active 0.6 m apart (it would have merged
  // them had they come that close there): the first validation of this
  // run merges the newer into the older, an UPDATED and a CLEARED with
  // merged_into, without any detection.
  auto site = MakeSite();
  ASSERT_EQ(*site->Adopt({2.0, 0.0, 0.15}, 6), 1u);
  ASSERT_EQ(*site->Adopt({2.6, 0.0, 0.15}, 4), 2u);
  EXPECT_TRUE(Add(*site, "r1", Obs(0.0)).empty());
  std::vector<AlertEvent> at10 = Add(*site, "r1", Obs(10.0));
  ASSERT_EQ(at10.size(), 2u);
  EXPECT_EQ(at10[0].type, AlertEventType::kUpdated);
  EXPECT_EQ(at10[0].person.id, 1u);
  EXPECT_EQ(at10[1].type, AlertEventType::kCleared);
  EXPECT_EQ(at10[1].person.id, 2u);
  EXPECT_EQ(at10[1].merged_into, 1u);
  ASSERT_EQ(site->People().size(), 1u);
  const Person kept = site->People()[0];
  EXPECT_EQ(kept.detection_count, 10);
  EXPECT_EQ(kept.carried_detections, 10);  // both counts carried, none of this run
  EXPECT_NEAR(kept.location.x(), (2.0 * 6 + 2.6 * 4) / 10, 1e-9);
  EXPECT_TRUE(std::isinf(kept.first_seen));  // still not detected in this run
}

TEST(SiteFusionTest, AdoptRefusesABadLocationOrCount) {
  auto site = MakeSite();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(site->Adopt({nan, 0, 0}, 1).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(site->Adopt({2e6, 0, 0}, 1).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(site->Adopt({2, 0, 0}, -1).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_TRUE(site->People().empty());
  EXPECT_EQ(*site->Adopt({2, 0, 0}, 0), 1u);  // refused calls took no id
}

// --- Several robots ---------------------------------------------------------

TEST(SiteFusionTest, TwoRobotsMergeIntoOnePerson) {
  // Each robot alone sees the person every 2 s: 5 detections over 8 s
  // = 0.625 Hz < f^. Together: 10 over 9 s.
  auto alone = MakeSite();
  std::vector<AlertEvent> alone_events;
  for (int i = 0; i < 5; ++i) {
    for (auto& e : Add(*alone, "a", Obs(2 * i, {At(2.0, 0.0)}))) alone_events.push_back(e);
  }
  for (auto& e : Add(*alone, "a", Obs(10))) alone_events.push_back(e);
  EXPECT_TRUE(alone_events.empty());

  auto site = MakeSite();
  std::vector<AlertEvent> events;
  for (int i = 0; i < 5; ++i) {
    for (auto& e : Add(*site, "a", Obs(2 * i, {At(2.0, 0.0)}))) events.push_back(e);
    for (auto& e : Add(*site, "b", Obs(2 * i + 1, {At(2.3, 0.2)}))) events.push_back(e);
  }
  for (auto& e : Add(*site, "a", Obs(10))) events.push_back(e);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, AlertEventType::kConfirmed);
  EXPECT_EQ(events[0].person.robot_ids, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(events[0].person.detection_count, 10);
  EXPECT_NEAR(events[0].person.location.x(), 2.15, 1e-9);
}

TEST(SiteFusionTest, OneRobotCanClearWhatAnotherFound) {
  auto site = MakeSite();
  FeedPerson(*site, 0, 11, 2.0, 0.0, "a");
  ASSERT_EQ(site->People().size(), 1u);
  auto floor_behind = ConstantDepth(5.0);
  std::vector<AlertEvent> cleared;
  for (double t = 11; t <= 22; t += 0.5) {
    FrameObservation o = Obs(t);
    o.view = MakeView(t, LookingAlong({4.0, 0.0, 0.5}, M_PI), floor_behind.get());
    for (auto& e : Add(*site, "b", o)) cleared.push_back(e);
  }
  ASSERT_EQ(cleared.size(), 1u);
  EXPECT_EQ(cleared[0].type, AlertEventType::kCleared);
  EXPECT_EQ(cleared[0].robot_id, "b");
}

TEST(SiteFusionTest, RejectsBadFramesWithoutChangingState) {
  auto site = MakeSite();
  ASSERT_TRUE(site->AddFrame("a", Obs(5.0)).ok());
  EXPECT_EQ(site->AddFrame("a", Obs(4.0)).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(site->AddFrame("", Obs(6.0)).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(site->AddFrame("a", Obs(NAN)).status().code(), absl::StatusCode::kInvalidArgument);
  FrameObservation bad_view = Obs(6.0);
  bad_view.view = CameraView();
  EXPECT_EQ(site->AddFrame("a", bad_view).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(site->Snapshot().frames, 1u);
  // Another robot may lag behind the site clock.
  EXPECT_TRUE(site->AddFrame("b", Obs(4.0)).ok());
}

TEST(SiteFusionTest, TimestampsBeyondTheLimitAreInvalidAndHugeJumpsAreBounded) {
  auto site = MakeSite();
  // Milliseconds or nanoseconds since the epoch are not seconds.
  EXPECT_EQ(site->AddFrame("a", Obs(1.7e12)).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(site->AddFrame("a", Obs(-1e30)).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(site->AdvanceTo(1e30).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(site->Snapshot().frames, 0u);
  // From the lowest to the highest accepted time in one step: the schedule
  // moves on without counting 2e9 periods one by one (this test would hang).
  FeedPerson(*site, -kMaxTimestampS, -kMaxTimestampS + 6, 2.0, 0.0);
  ASSERT_TRUE(site->AddFrame("a", Obs(kMaxTimestampS)).ok());
  EXPECT_GT(site->Snapshot().next_validation, kMaxTimestampS);
  v1::FusionOptions tiny;
  tiny.set_validation_period_s(1e-6);
  EXPECT_EQ(SiteFusion::Create(tiny).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(SiteFusionTest, ARobotWhoseClockWasResetIsAcceptedAfterResetRobotClock) {
  auto site = MakeSite();
  ASSERT_TRUE(site->AddFrame("a", Obs(100.0)).ok());
  EXPECT_EQ(site->AddFrame("a", Obs(0.0)).status().code(), absl::StatusCode::kInvalidArgument);
  site->ResetRobotClock("a");
  EXPECT_TRUE(site->FrameTooOld(0.0));   // 100 s behind the site's clock (max_age 60 s)
  EXPECT_FALSE(site->FrameTooOld(50.0));
  EXPECT_TRUE(site->AddFrame("a", Obs(0.0)).ok());
  EXPECT_DOUBLE_EQ(site->now(), 100.0);  // the site's clock does not go back
}

TEST(SiteFusionTest, AFrameResentInANewSessionIsNotFusedTwice) {
  // Robot a sends 4 frames with a detection (below n^ = 5), reconnects and
  // resends the last two before going on. Counted twice, they would make 6
  // detections and a confirmation at the validation at 10 s.
  auto site = MakeSite();
  std::vector<AlertEvent> events;
  for (int i = 0; i < 4; ++i) {
    for (auto& e : Add(*site, "a", Obs(1.0 + i, {At(2.0, 0.0)}))) events.push_back(e);
  }
  site->ResetRobotClock("a");  // the new session
  EXPECT_TRUE(site->AlreadyFused("a", 3.0));
  EXPECT_TRUE(site->AlreadyFused("a", 4.0));
  EXPECT_FALSE(site->AlreadyFused("a", 4.5));
  EXPECT_FALSE(site->AlreadyFused("b", 3.0));  // another robot's frame at that time is its own
  for (double t : {3.0, 4.0}) {
    std::vector<Detection> verified;
    auto r = site->AddFrame("a", Obs(t, {At(2.0, 0.0)}), &verified);
    ASSERT_TRUE(r.ok()) << r.status();
    EXPECT_TRUE(r->empty());
    EXPECT_EQ(verified.size(), 1u);  // still map-verified for the caller
  }
  const FusionSnapshot snap = site->Snapshot();
  EXPECT_EQ(snap.duplicate_frames, 2u);
  EXPECT_EQ(snap.frames, 4u);
  EXPECT_EQ(snap.detections, 4u);
  // Frames after the resent ones go on; nothing was confirmed with 4 + 1.
  for (auto& e : Add(*site, "a", Obs(11.0))) events.push_back(e);
  EXPECT_TRUE(events.empty());
  // A fifth real detection confirms at the next validation (20 s).
  for (auto& e : Add(*site, "a", Obs(12.0, {At(2.0, 0.0)}))) events.push_back(e);
  for (auto& e : Add(*site, "a", Obs(21.0))) events.push_back(e);
  EXPECT_TRUE(events.empty());  // 5 over 11 s: below f^ = 1 Hz, as without the resend
}

TEST(SiteFusionTest, FrameTimesOfDuplicatesAreForgottenAfterMaxAge) {
  auto site = MakeSite();
  ASSERT_TRUE(site->AddFrame("a", Obs(1.0)).ok());
  EXPECT_TRUE(site->AlreadyFused("a", 1.0));
  ASSERT_TRUE(site->AddFrame("a", Obs(100.0)).ok());  // validations ran, 1.0 is older than 60 s
  EXPECT_FALSE(site->AlreadyFused("a", 1.0));
  EXPECT_TRUE(site->AlreadyFused("a", 100.0));
}

TEST(SiteFusionTest, ALaggingRobotStillContributesUnlessItsFramesAreTooOld) {
  // Robot a runs at t = 100.., robot b's frames arrive 70 s behind: older
  // than now - max_age_s, so they are counted but not clustered.
  auto site = MakeSite();
  std::vector<AlertEvent> events;
  for (int i = 0; i <= 10; ++i) {
    for (auto& e : Add(*site, "a", Obs(100 + i))) events.push_back(e);
    for (auto& e : Add(*site, "b", Obs(30 + i, {At(2.0, 0.0)}))) events.push_back(e);
  }
  EXPECT_TRUE(events.empty());
  EXPECT_EQ(site->Snapshot().detections, 11u);
  EXPECT_TRUE(site->Snapshot().clusters.empty());

  // 2 s behind: its detections join the clusters with their own timestamps.
  auto recent = MakeSite();
  std::vector<AlertEvent> found;
  for (int i = 0; i <= 12; ++i) {
    for (auto& e : Add(*recent, "a", Obs(100 + i))) found.push_back(e);
    for (auto& e : Add(*recent, "b", Obs(98 + i, {At(2.0, 0.0)}))) found.push_back(e);
  }
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].type, AlertEventType::kConfirmed);
  EXPECT_DOUBLE_EQ(found[0].timestamp, 110.0);
  EXPECT_EQ(found[0].robot_id, "a");  // a's frame at 110 triggered the validation
  EXPECT_DOUBLE_EQ(found[0].person.first_seen, 98.0);
}

TEST(SiteFusionTest, InvalidOptionsNameTheField) {
  v1::FusionOptions options;
  options.set_min_detections(0);
  absl::StatusOr<std::unique_ptr<SiteFusion>> site = SiteFusion::Create(options);
  EXPECT_EQ(site.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(site.status().message().find("min_detections"), std::string::npos);
  v1::FusionOptions period;
  period.set_validation_period_s(0);
  EXPECT_NE(SiteFusion::Create(period).status().message().find("validation_period_s"),
            std::string::npos);
}

TEST(SiteFusionTest, MinMeanScoreMustBeFinite) {
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    v1::FusionOptions options;
    options.set_min_mean_score(bad);
    absl::StatusOr<std::unique_ptr<SiteFusion>> site = SiteFusion::Create(options);
    EXPECT_EQ(site.status().code(), absl::StatusCode::kInvalidArgument) << bad;
    EXPECT_NE(site.status().message().find("min_mean_score"), std::string::npos);
  }
}

TEST(SiteFusionTest, MinDetectionRatioMustBeAFraction) {
  for (double bad : {-0.1, 1.5, std::nan("")}) {
    v1::FusionOptions options;
    options.set_min_detection_ratio(bad);
    absl::StatusOr<std::unique_ptr<SiteFusion>> site = SiteFusion::Create(options);
    EXPECT_EQ(site.status().code(), absl::StatusCode::kInvalidArgument) << bad;
    EXPECT_NE(site.status().message().find("min_detection_ratio"), std::string::npos);
  }
}

// Something that fires on one frame in five while the robot looks at it for
// 10 s at 5 fps: the paper's gates confirm it (10 detections at 1 Hz), the
// ratio gate at 0.25 does not; a place detected in every frame it is seen
// passes; frames without a view leave the paper's behaviour.
TEST(SiteFusionTest, MinDetectionRatioTurnsDownWhatFiresOnFewOfTheFramesThatSawIt) {
  auto floor_behind = ConstantDepth(5.0);
  auto run = [&](double ratio, int every, bool views) {
    v1::FusionOptions options;
    options.set_min_detection_ratio(ratio);
    auto site = MakeSite(options);
    int confirmed = 0;
    for (int i = 0; i <= 52; ++i) {
      const double t = 0.2 * i;
      FrameObservation o = Obs(t);
      if (i % every == 0 && t < 10.0) o.detections.push_back(At(2.0, 0.0));
      if (views) o.view = MakeView(t, LookingAlong({0, 0, 0.5}, 0.0), floor_behind.get());
      for (const AlertEvent& e : Add(*site, "r1", o)) {
        confirmed += e.type == AlertEventType::kConfirmed;
      }
    }
    return confirmed;
  };
  EXPECT_EQ(run(0.0, 5, true), 1);   // the paper's gates alone
  EXPECT_EQ(run(0.25, 5, true), 0);  // 10 detections in 50 looks
  EXPECT_EQ(run(0.25, 1, true), 1);  // detected in every frame that saw it
  EXPECT_EQ(run(0.25, 5, false), 1); // no views: nothing to count looks with
}

TEST(SiteFusionTest, AdvanceToRunsPendingValidations) {
  auto site = MakeSite();
  FeedPerson(*site, 0, 6, 2.0, 0.0);
  absl::StatusOr<std::vector<AlertEvent>> e = site->AdvanceTo(9.0, "clock");
  ASSERT_TRUE(e.ok());
  EXPECT_TRUE(e->empty());
  e = site->AdvanceTo(10.0, "clock");
  ASSERT_TRUE(e.ok());
  ASSERT_EQ(e->size(), 1u);
  EXPECT_EQ((*e)[0].robot_id, "clock");
  EXPECT_DOUBLE_EQ((*e)[0].timestamp, 10.0);
}

// --- Determinism ------------------------------------------------------------

// A pseudo-random two-robot patrol: a person at (2, 1), a few stray false
// positives, robot b looking at the place late in the run with nothing there.
std::vector<std::pair<std::string, FrameObservation>> RandomPatrol(
    unsigned seed, std::vector<std::shared_ptr<DepthImage>>* keep) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-0.2, 0.2), stray(-6.0, 6.0), u01(0.0, 1.0);
  std::vector<std::pair<std::string, FrameObservation>> frames;
  auto background = std::make_shared<DepthImage>(*ConstantDepth(6.0));
  keep->push_back(background);
  for (int i = 0; i < 240; ++i) {
    const double t = 0.25 * i;
    const std::string robot = (i % 2 == 0) ? "a" : "b";
    FrameObservation o = Obs(t);
    if (t < 30 && u01(rng) < 0.7) o.detections.push_back(At(2 + noise(rng), 1 + noise(rng)));
    if (u01(rng) < 0.05) o.detections.push_back(At(stray(rng), stray(rng)));
    if (t >= 35 && robot == "b") {
      o.view = MakeView(t, LookingAlong({0, 1, 0.5}, 0.0), background.get());
    }
    frames.emplace_back(robot, std::move(o));
  }
  return frames;
}

std::string EventLog(const std::vector<std::pair<std::string, FrameObservation>>& frames) {
  auto site = MakeSite();
  std::string log;
  for (const auto& [robot, obs] : frames) {
    for (const AlertEvent& e : Add(*site, robot, obs)) {
      char line[200];
      std::snprintf(line, sizeof line, "%s %.3f %s id=%llu at=(%.6f,%.6f) n=%d\n",
                    AlertEventTypeName(e.type), e.timestamp, e.robot_id.c_str(),
                    static_cast<unsigned long long>(e.person.id), e.person.location.x(),
                    e.person.location.y(), e.person.detection_count);
      log += line;
    }
  }
  return log;
}

TEST(SiteFusionTest, ReplayGivesTheSameEvents) {
  std::vector<std::shared_ptr<DepthImage>> keep;
  auto frames = RandomPatrol(7, &keep);
  const std::string first = EventLog(frames);
  const std::string second = EventLog(frames);
  EXPECT_EQ(first, second);
  // The patrol is not trivial: the person is confirmed and later cleared.
  EXPECT_NE(first.find("CONFIRMED"), std::string::npos) << first;
  EXPECT_NE(first.find("CLEARED"), std::string::npos) << first;
}

TEST(SiteFusionTest, EventsOfOneCallAreInTimeOrder) {
  auto site = MakeSite();
  FeedPerson(*site, 0, 10, 2.0, 0.0);
  Add(*site, "r1", Obs(10));  // confirmed
  auto floor_behind = ConstantDepth(5.0);
  // Look at it from 10.5 to 19.5 (9 s), then a frame at 21 both completes
  // the clearing and is past the validation at 20, which confirms a second
  // person fed meanwhile.
  for (double t = 10.5; t < 20; t += 0.5) {
    FrameObservation o = Obs(t, {At(-3.0, 0.0)});
    o.view = MakeView(t, LookingAlong({0, 0, 0.5}, 0.0), floor_behind.get());
    Add(*site, "r1", o);
  }
  FrameObservation o = Obs(20.5);
  o.view = MakeView(20.5, LookingAlong({0, 0, 0.5}, 0.0), floor_behind.get());
  std::vector<AlertEvent> events = Add(*site, "r1", o);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].type, AlertEventType::kConfirmed);
  EXPECT_DOUBLE_EQ(events[0].timestamp, 20.0);
  EXPECT_EQ(events[1].type, AlertEventType::kCleared);
  EXPECT_DOUBLE_EQ(events[1].timestamp, 20.5);
}

}  // namespace
}  // namespace floorwatch
