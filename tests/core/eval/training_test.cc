#include "core/eval/training.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <limits>

#include <gtest/gtest.h>

namespace floorwatch {
namespace {

SampleSet TwoBlobs(int pos, int neg, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> n(0.0f, 0.4f);
  SampleSet s;
  for (int i = 0; i < pos; ++i) s.Add({1.0f + n(rng), 1.0f + n(rng), n(rng)}, 1);
  for (int i = 0; i < neg; ++i) s.Add({-1.0f + n(rng), -1.0f + n(rng), n(rng)}, -1);
  return s;
}

TEST(BalanceTest, SubsamplesNegativesToTheRatioAndCapsPositives) {
  const SampleSet s = TwoBlobs(50, 500, 1);
  const SampleSet b = Balance(s, 1.0, 1000, 7);
  EXPECT_EQ(b.positives(), 50u);
  EXPECT_EQ(b.negatives(), 50u);
  const SampleSet c = Balance(s, 2.0, 20, 7);
  EXPECT_EQ(c.positives(), 20u);
  EXPECT_EQ(c.negatives(), 40u);
  // Same seed, same subset.
  const SampleSet d = Balance(s, 2.0, 20, 7);
  EXPECT_EQ(c.x, d.x);
}

TEST(BalanceTest, HardNegativeMiningSwapsRandomNegativesForTheOnesTheModelCallsPositive) {
  // 50 positives near (1, 1, 0); 2000 easy negatives near (-1, -1, 0); 40
  // hard negatives among the positives in features 0 and 1 but at 0.8 in
  // feature 2, where no positive is (positives stay below 0.6 there).
  std::mt19937_64 rng(4);
  std::normal_distribution<float> n(0.0f, 0.2f);
  auto clip = [](float v) { return std::clamp(v, -0.6f, 0.6f); };
  SampleSet s;
  for (int i = 0; i < 50; ++i) s.Add({1.0f + n(rng), 1.0f + n(rng), clip(n(rng))}, 1);
  for (int i = 0; i < 2000; ++i) s.Add({-1.0f + n(rng), -1.0f + n(rng), clip(n(rng))}, -1);
  auto is_hard = [](const std::vector<float>& x) { return x[2] > 0.7f; };
  for (int i = 0; i < 40; ++i) s.Add({1.0f + n(rng), 1.0f + n(rng), 0.8f + 0.02f * n(rng)}, -1);
  // A model trained on the random balance alone (which holds about one hard
  // negative) calls most hard negatives positive.
  const SampleSet random = Balance(s, 1.0, 1000, 7);
  auto model = SvmClassifier::Train(random.x, random.y, 1.0, 0.5);
  ASSERT_TRUE(model.ok()) << model.status();
  size_t mined = 0;
  const SampleSet hard = BalanceWithHardNegatives(s, 1.0, 1000, 7, *model, 0.5, &mined);
  // The balance is unchanged; mining fills up to half the negatives (25),
  // all of them hard ones (the easy negatives score far below 0).
  EXPECT_EQ(hard.positives(), 50u);
  EXPECT_EQ(hard.negatives(), 50u);
  EXPECT_EQ(mined, 25u);
  int hard_in_mined = 0, hard_in_random = 0;
  for (size_t i = 0; i < hard.y.size(); ++i) hard_in_mined += hard.y[i] == -1 && is_hard(hard.x[i]);
  for (size_t i = 0; i < random.y.size(); ++i) hard_in_random += random.y[i] == -1 && is_hard(random.x[i]);
  EXPECT_GE(hard_in_mined, 25);
  EXPECT_LE(hard_in_random, 5);
  // Deterministic; share 0 is the random balance.
  EXPECT_EQ(hard.x, BalanceWithHardNegatives(s, 1.0, 1000, 7, *model, 0.5).x);
  EXPECT_EQ(random.x, BalanceWithHardNegatives(s, 1.0, 1000, 7, *model, 0.0).x);
  // Retrained on the mined set, the SVM rejects most hard negatives.
  auto retrained = SvmClassifier::Train(hard.x, hard.y, 1.0, 0.5);
  ASSERT_TRUE(retrained.ok());
  std::vector<std::vector<float>> hx;
  for (size_t i = 0; i < s.y.size(); ++i) {
    if (s.y[i] == -1 && is_hard(s.x[i])) hx.push_back(s.x[i]);
  }
  int before = 0, after = 0;
  for (double d : model->DecisionValues(hx)) before += d > 0;
  for (double d : retrained->DecisionValues(hx)) after += d > 0;
  EXPECT_GE(before, 30);
  EXPECT_LE(after, 10);
}

TEST(GridSearchTest, AGridTooFineOrNotFiniteIsInvalidArgumentBeforeItIsBuilt) {
  const SampleSet s = TwoBlobs(20, 20, 3);
  GridSearchOptions g;
  g.log2c_min = 0;
  g.log2c_max = 1;
  g.log2c_step = 1e-300;  // once: a grid that filled memory
  EXPECT_EQ(GridSearch(s, g).status().code(), absl::StatusCode::kInvalidArgument);
  g.log2c_step = 1;
  g.log2g_max = std::numeric_limits<double>::infinity();
  EXPECT_EQ(GridSearch(s, g).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(GridSearchTest, IsReproducibleBySeedAndFindsASeparatingModel) {
  const SampleSet s = TwoBlobs(60, 60, 3);
  GridSearchOptions g;
  g.log2c_min = -1;
  g.log2c_max = 5;
  g.log2c_step = 3;
  g.log2g_min = -3;
  g.log2g_max = 1;
  g.log2g_step = 2;
  g.folds = 5;
  g.seed = 11;
  auto a = GridSearch(s, g);
  ASSERT_TRUE(a.ok()) << a.status();
  EXPECT_EQ(a->grid.size(), 9u);
  auto b = GridSearch(s, g);
  ASSERT_TRUE(b.ok());
  for (size_t i = 0; i < a->grid.size(); ++i) {
    EXPECT_EQ(a->grid[i].cv.tp, b->grid[i].cv.tp);
    EXPECT_EQ(a->grid[i].cv.fp, b->grid[i].cv.fp);
  }
  EXPECT_EQ(a->best.C, b->best.C);
  EXPECT_EQ(a->best.gamma, b->best.gamma);
  EXPECT_GT(a->best.cv.f05, 0.9);
  for (const GridPoint& p : a->grid) EXPECT_LE(p.cv.f05, a->top.cv.f05);
  // The chosen point is within the tolerance of the top, and no simpler
  // point (smaller C, or the same C and a smaller gamma) is.
  EXPECT_GE(a->best.cv.f05, a->top.cv.f05 - g.select_tolerance - 1e-12);
  for (const GridPoint& p : a->grid) {
    const bool simpler = p.C < a->best.C || (p.C == a->best.C && p.gamma < a->best.gamma);
    if (simpler) {
      EXPECT_LT(p.cv.f05, a->top.cv.f05 - g.select_tolerance);
    }
  }
}

TEST(GridSearchTest, ToleranceZeroPicksTheTopAndToleranceOnePicksTheSimplest) {
  const SampleSet s = TwoBlobs(60, 60, 5);
  GridSearchOptions g;
  g.log2c_min = -1;
  g.log2c_max = 5;
  g.log2c_step = 3;
  g.log2g_min = -3;
  g.log2g_max = 1;
  g.log2g_step = 2;
  g.folds = 5;
  g.select_tolerance = 0.0;
  auto top = GridSearch(s, g);
  ASSERT_TRUE(top.ok()) << top.status();
  EXPECT_EQ(top->best.cv.f05, top->top.cv.f05);
  g.select_tolerance = 1.0;
  auto simplest = GridSearch(s, g);
  ASSERT_TRUE(simplest.ok());
  EXPECT_DOUBLE_EQ(simplest->best.C, std::exp2(-1.0));
  EXPECT_DOUBLE_EQ(simplest->best.gamma, std::exp2(-3.0));
}

// Groups of near-copies with a random label per group: a sample-wise split
// puts copies of every group on both sides and "learns" the labels; a split
// by group cannot, and scores near chance. This is the leak grouped
// cross-validation exists to remove (neighbouring patches of one frame).
TEST(GridSearchTest, GroupedFoldsDoNotLeakNearCopiesOfAGroup) {
  std::mt19937_64 rng(9);
  std::normal_distribution<float> centre(0.0f, 1.0f), jitter(0.0f, 0.01f);
  SampleSet s;
  for (int g = 0; g < 60; ++g) {
    const int label = g % 2 == 0 ? 1 : -1;
    const float cx = centre(rng), cy = centre(rng);
    for (int k = 0; k < 8; ++k) s.Add({cx + jitter(rng), cy + jitter(rng)}, label, g);
  }
  GridSearchOptions g;
  g.log2c_min = g.log2c_max = 5;
  g.log2g_min = g.log2g_max = 5;  // narrow kernel: memorises each group
  g.folds = 5;
  g.grouped = false;
  auto leaky = GridSearch(s, g);
  ASSERT_TRUE(leaky.ok()) << leaky.status();
  EXPECT_FALSE(leaky->grouped);
  EXPECT_GT(leaky->best.cv.accuracy, 0.95);
  g.grouped = true;
  auto honest = GridSearch(s, g);
  ASSERT_TRUE(honest.ok()) << honest.status();
  EXPECT_TRUE(honest->grouped);
  EXPECT_EQ(honest->cv_groups, 60u);
  EXPECT_LT(honest->best.cv.accuracy, 0.75);
}

TEST(GridSearchTest, FewerGroupsThanFoldsFallsBackToSampleWiseFolds) {
  SampleSet s = TwoBlobs(40, 40, 2);  // every sample in group 0
  GridSearchOptions g;
  g.log2c_min = g.log2c_max = 1;
  g.log2g_min = g.log2g_max = -1;
  g.folds = 5;
  auto r = GridSearch(s, g);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_FALSE(r->grouped);
  EXPECT_EQ(r->cv_groups, 1u);
}

TEST(GridSearchTest, OneClassIsAnError) {
  SampleSet s;
  for (int i = 0; i < 20; ++i) s.Add({static_cast<float>(i)}, 1);
  EXPECT_EQ(GridSearch(s, GridSearchOptions{}).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(CollectTest, PatchLabelsFollowTheMajorityRuleAndDropAmbiguousPatches) {
  DetectionResult r;
  auto patch = [](uint32_t label, float frac) {
    PatchResult p;
    p.label = label;
    p.label_fraction = frac;
    return p;
  };
  r.patches = {patch(1, 0.9f), patch(1, 0.5f), patch(2, 0.3f), patch(0, 0.0f), patch(3, 0.05f)};
  for (int i = 0; i < 5; ++i) r.patch_features.push_back({static_cast<float>(i)});
  SampleSet s;
  CollectPatchSamples(r, 0.5, 0.1, &s);
  ASSERT_EQ(s.y.size(), 4u);  // the 0.3 patch is ambiguous
  EXPECT_EQ(s.y, (std::vector<int>{1, 1, -1, -1}));
  EXPECT_EQ(s.x[2][0], 3.0f);
}

TEST(CollectTest, ClustersArePositiveOnlyWhenMatchedOneToOne) {
  DetectionResult r;
  for (const Eigen::Vector3d& c : {Eigen::Vector3d(0, 0, 0.1), Eigen::Vector3d(0.4, 0, 0.1),
                                   Eigen::Vector3d(5, 5, 0.1)}) {
    Detection d;
    d.centroid = c;
    r.clusters.push_back(d);
    r.cluster_features.push_back({static_cast<float>(c.x())});
  }
  SampleSet s;
  CollectClusterSamples(r, {{0.1, 0.0}}, &s);
  ASSERT_EQ(s.y.size(), 3u);
  EXPECT_EQ(s.positives(), 1u);  // two clusters on one person: one is a false detection
  EXPECT_EQ(s.y[2], -1);
}

TEST(CollectTest, AMatchedClusterIsPositiveOnlyWhenMostlyPersonPatches) {
  DetectionResult r;
  // Three clusters, each within 1 m of its own person; 10 patches each with
  // 8, 3 and 1 person patches.
  const int person_patches[3] = {8, 3, 1};
  std::vector<Eigen::Vector2d> people;
  for (int c = 0; c < 3; ++c) {
    Detection d;
    d.centroid = d.obb.center = Eigen::Vector3d(5.0 * c, 0, 0.2);
    d.obb.extents = Eigen::Vector3d(1.0, 0.5, 0.3);
    r.clusters.push_back(d);
    r.cluster_features.push_back({static_cast<float>(c)});
    people.emplace_back(5.0 * c + 0.2, 0.0);
    for (int k = 0; k < 10; ++k) {
      PatchResult p;
      p.cluster = c;
      p.label = k < person_patches[c] ? 1 : 0;
      p.label_fraction = k < person_patches[c] ? 0.9f : 0.0f;
      r.patches.push_back(p);
    }
  }
  SampleSet s;
  CollectClusterSamples(r, people, &s);
  ASSERT_EQ(s.y.size(), 2u);  // the 30 % one is neither class
  EXPECT_EQ(s.x[0][0], 0.0f);
  EXPECT_EQ(s.y[0], 1);       // 80 % person: positive
  EXPECT_EQ(s.x[1][0], 2.0f);
  EXPECT_EQ(s.y[1], -1);      // 10 % person: furniture near a person, negative
}

TEST(CollectTest, AClusterOverTwoPeopleIsNotUsed) {
  DetectionResult r;
  Detection merged;  // 3 m x 0.6 m along x, over people at x = -0.8 and x = +0.8
  merged.centroid = Eigen::Vector3d(0, 0, 0.2);
  merged.obb.center = merged.centroid;
  merged.obb.extents = Eigen::Vector3d(3.0, 0.6, 0.4);
  r.clusters.push_back(merged);
  r.cluster_features.push_back({1.0f});
  Detection single = merged;  // the same box over one person only
  single.centroid = single.obb.center = Eigen::Vector3d(10, 0, 0.2);
  r.clusters.push_back(single);
  r.cluster_features.push_back({2.0f});
  SampleSet s;
  CollectClusterSamples(r, {{-0.8, 0.0}, {0.8, 0.0}, {10.3, 0.1}}, &s);
  ASSERT_EQ(s.y.size(), 1u);
  EXPECT_EQ(s.x[0][0], 2.0f);
  EXPECT_EQ(s.y[0], 1);
}

// TrainingOptions::cluster_part_samples_tolerance_m: the parts the
// detector reports after its own clusters are labelled each on its own
// (not one to one with the cluster they were cut from), by their own
// member patches.
TEST(CollectTest, PartsOfAClusterAreLabelledByTheirOwnPatches) {
  DetectionResult r;
  // A cluster of 10 patches, 6 on the person at (0.2, 0) and 4 on a chair
  // beside it; cut into the body (patches 0-5) and the chair (6-9).
  for (int k = 0; k < 10; ++k) {
    PatchResult p;
    p.cluster = 0;
    p.label = k < 6 ? 1 : 0;
    p.label_fraction = k < 6 ? 0.9f : 0.0f;
    r.patches.push_back(p);
  }
  auto add = [&](double x, int parent, std::vector<int> members) {
    Detection d;
    d.centroid = d.obb.center = Eigen::Vector3d(x, 0, 0.2);
    d.obb.extents = Eigen::Vector3d(0.8, 0.5, 0.3);
    r.clusters.push_back(d);
    r.cluster_features.push_back({static_cast<float>(r.clusters.size())});
    r.cluster_parent.push_back(parent);
    r.cluster_members.push_back(std::move(members));
  };
  add(0.5, -1, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9});
  add(0.1, 0, {0, 1, 2, 3, 4, 5});
  add(1.0, 0, {6, 7, 8, 9});
  SampleSet s;
  CollectClusterSamples(r, {{0.2, 0.0}}, &s);
  ASSERT_EQ(s.y.size(), 3u);
  EXPECT_EQ(s.y[0], 1);   // the whole: 60 % person, matched
  EXPECT_EQ(s.y[1], 1);   // the body: matched too, though the whole took the person
  EXPECT_EQ(s.y[2], -1);  // the chair: 0.8 m from the person, no person patch

  // Without the parts' records the three are one-to-one candidates for the
  // one person: only one of them can be positive.
  r.cluster_parent.clear();
  r.cluster_members.clear();
  SampleSet plain;
  CollectClusterSamples(r, {{0.2, 0.0}}, &plain);
  EXPECT_EQ(plain.positives(), 1u);
}

}  // namespace
}  // namespace floorwatch
