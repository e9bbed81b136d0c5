// TracePerson: where the single-view detector lost a visible person, on
// hand-built detector results (floorwatch eval --frames-log).
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "core/eval/evaluation.h"

namespace floorwatch {
namespace {

PatchResult Patch(uint32_t label, float fraction, bool positive, bool kept, int cluster) {
  PatchResult p;
  p.label = label;
  p.label_fraction = fraction;
  p.positive = positive;
  p.kept = kept;
  p.cluster = cluster;
  return p;
}

Detection Cluster(double score, bool positive) {
  Detection d;
  d.score = score;
  d.positive = positive;
  return d;
}

TEST(TracePersonTest, EachStageInTheDetectorsOrder) {
  DetectionResult r;
  EXPECT_EQ(TracePerson(r, 3, false).stage, SingleViewStage::kNoPatches);
  // A patch only 40 % the person's is not theirs; one of person 4 neither.
  r.patches = {Patch(3, 0.4f, true, true, -1), Patch(4, 1.0f, true, true, -1)};
  PersonTrace t = TracePerson(r, 3, false);
  EXPECT_EQ(t.stage, SingleViewStage::kNoPatches);
  EXPECT_EQ(t.patches, 0);
  r.patches.push_back(Patch(3, 0.9f, false, false, -1));
  t = TracePerson(r, 3, false);
  EXPECT_EQ(t.stage, SingleViewStage::kPatchSvm);
  EXPECT_EQ(t.patches, 1);
  EXPECT_FALSE(t.best_cluster_score.has_value());
  r.patches.push_back(Patch(3, 0.8f, true, false, -1));
  EXPECT_EQ(TracePerson(r, 3, false).stage, SingleViewStage::kNeighbourFilter);
  r.patches.push_back(Patch(3, 0.8f, true, true, -1));
  EXPECT_EQ(TracePerson(r, 3, false).stage, SingleViewStage::kClustering);
  r.clusters = {Cluster(-0.7, false), Cluster(0.4, true)};
  r.patches.push_back(Patch(3, 0.7f, true, true, 0));
  t = TracePerson(r, 3, false);
  EXPECT_EQ(t.stage, SingleViewStage::kClusterSvm);
  ASSERT_TRUE(t.best_cluster_score.has_value());
  EXPECT_DOUBLE_EQ(*t.best_cluster_score, -0.7);
  r.patches.push_back(Patch(3, 0.7f, true, true, 1));
  t = TracePerson(r, 3, false);
  EXPECT_EQ(t.stage, SingleViewStage::kMatching);
  EXPECT_DOUBLE_EQ(*t.best_cluster_score, 0.4);
  // The best cluster (1) has that one patch of person 3 and one of person 4.
  r.patches.push_back(Patch(4, 1.0f, true, true, 1));
  t = TracePerson(r, 3, false);
  EXPECT_EQ(t.cluster_patches, 2);
  EXPECT_DOUBLE_EQ(t.cluster_own_share, 0.5);
  EXPECT_EQ(t.patches, 5);
  EXPECT_EQ(t.positive, 4);
  EXPECT_EQ(t.kept, 3);
  // Matched is found, whatever the patches say; the counts stay.
  t = TracePerson(r, 3, true);
  EXPECT_EQ(t.stage, SingleViewStage::kFound);
  EXPECT_EQ(t.patches, 5);
  // A stricter share of the points makes the 0.7 and 0.8 patches not theirs.
  EXPECT_EQ(TracePerson(r, 3, false, 0.85).stage, SingleViewStage::kPatchSvm);
}

TEST(TracePersonTest, ACorruptClusterIndexIsIgnoredAndIdZeroHasNoPatches) {
  DetectionResult r;
  r.patches = {Patch(5, 1.0f, true, true, 7), Patch(0, 1.0f, true, true, -1)};
  EXPECT_EQ(TracePerson(r, 5, false).stage, SingleViewStage::kClustering);
  EXPECT_EQ(TracePerson(r, 0, false).stage, SingleViewStage::kNoPatches);
}

TEST(TracePersonTest, StageNamesAreDistinct) {
  std::set<std::string> names;
  for (int k = 0; k < kSingleViewStages; ++k) names.insert(SingleViewStageName(static_cast<SingleViewStage>(k)));
  EXPECT_EQ(names.size(), static_cast<size_t>(kSingleViewStages));
  EXPECT_EQ(names.count("unknown"), 0u);
}

}  // namespace
}  // namespace floorwatch
