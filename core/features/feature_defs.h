// Feature-vector layout constants shared by the feature extractors
// (core/features) and the classifiers/model files (core/classify).
//
// kFeatureVersion is written into models/<name>/metadata.yaml by training and
// checked on load: a model trained on another feature definition is refused.
// Bump it whenever a formula, an order or a unit in patch_features.h or
// cluster_features.h changes.
#ifndef FLOORWATCH_CORE_FEATURES_FEATURE_DEFS_H_
#define FLOORWATCH_CORE_FEATURES_FEATURE_DEFS_H_

namespace floorwatch {

inline constexpr int kFeatureVersion = 1;
inline constexpr int kPatchFeatureCount = 16;   // Table I of the paper
inline constexpr int kClusterFeatureCount = 9;  // Table II of the paper
// Table II's 9 and 6 of the cluster's height profile (ClassifierOptions::
// cluster_height_features; cluster_features.h). A model's cluster SVM takes
// either count; its dimensions say which set it was trained on.
inline constexpr int kClusterHeightFeatureCount = 6;
inline constexpr int kClusterFeatureCountWithHeights = kClusterFeatureCount + kClusterHeightFeatureCount;
// And 3 of what surrounds the cluster in the depth image, after the others
// (ClassifierOptions::cluster_context_features; cluster_context.h).
inline constexpr int kClusterContextFeatureCount = 3;
// Beyond the paper: 5 patch features of the patch's surroundings, after
// Table I's 16 (ClassifierOptions::patch_context_features;
// PatchContextFeatures in patch_features.h).
inline constexpr int kPatchContextFeatureCount = 5;
// Beyond the paper: the range of a patch or a cluster, metres from the
// camera, appended last (ClassifierOptions::patch_range_feature and
// cluster_range_feature).
inline constexpr int kRangeFeatureCount = 1;
// Beyond the paper: 2 cluster features of how far the image's edges cut the
// cluster off, after all the others, the range included
// (ClassifierOptions::cluster_cut_features; ClusterCut in cluster_context.h).
inline constexpr int kClusterCutFeatureCount = 2;
// Beyond the paper: 7 cluster features of how the member patches differ,
// the standard deviation over the members of the Table I features listed in
// kClusterSpreadSources, after all the others, the cut included
// (ClassifierOptions::cluster_spread_features; ClusterSpread in
// cluster_features.h).
inline constexpr int kClusterSpreadFeatureCount = 7;
inline constexpr int kClusterSpreadSources[kClusterSpreadFeatureCount] = {3, 5, 6, 7, 8, 9, 13};
constexpr int PatchFeatureCount(bool context, bool range = false) {
  return kPatchFeatureCount + (context ? kPatchContextFeatureCount : 0) + (range ? kRangeFeatureCount : 0);
}
// The cluster features that are counts of patches (num_positive and the
// four decision bins), which TrainingOptions::cluster_log_counts scales as
// log(1 + n).
inline constexpr int kClusterLog1pFeatures[] = {3, 5, 6, 7, 8};
// The cluster feature count of a set: 9, 15 (heights), 12 (context) or 18,
// each one more with the range, two more with the cut and seven more with
// the spread.
constexpr int ClusterFeatureCount(bool heights, bool context, bool range = false, bool cut = false,
                                  bool spread = false) {
  return kClusterFeatureCount + (heights ? kClusterHeightFeatureCount : 0) +
         (context ? kClusterContextFeatureCount : 0) + (range ? kRangeFeatureCount : 0) +
         (cut ? kClusterCutFeatureCount : 0) + (spread ? kClusterSpreadFeatureCount : 0);
}

// Which optional sets a patch SVM of `dims` inputs takes; false when no set
// has that many. The counts are distinct: 16, 17, 21, 22.
struct PatchFeatureSet {
  bool context = false;
  bool range = false;
};
constexpr bool PatchFeatureSetOf(int dims, PatchFeatureSet* set) {
  for (int c = 0; c < 2; ++c) {
    for (int r = 0; r < 2; ++r) {
      if (PatchFeatureCount(c != 0, r != 0) == dims) {
        *set = {c != 0, r != 0};
        return true;
      }
    }
  }
  return false;
}
// The same for a cluster SVM, given whether it takes the cut features and
// the spread features: without them 9, 10, 12, 13, 15, 16, 18, 19; with the
// cut 2 more each, with the spread 7 more. The size alone cannot say
// whether the cut or the spread is in (9 + 1 + 2 = 12 = 9 + 3, 9 + 7 =
// 9 + 6 + 1), so the models' metadata says
// (`detector.classifier.cluster_cut_features`, `cluster_spread_features`,
// which LoadModelSet checks against the size).
struct ClusterFeatureSet {
  bool heights = false;
  bool context = false;
  bool range = false;
  bool cut = false;
  bool spread = false;
};
constexpr bool ClusterFeatureSetOf(int dims, bool cut, bool spread, ClusterFeatureSet* set) {
  for (int h = 0; h < 2; ++h) {
    for (int c = 0; c < 2; ++c) {
      for (int r = 0; r < 2; ++r) {
        if (ClusterFeatureCount(h != 0, c != 0, r != 0, cut, spread) == dims) {
          *set = {h != 0, c != 0, r != 0, cut, spread};
          return true;
        }
      }
    }
  }
  return false;
}
constexpr bool ClusterFeatureSetOf(int dims, bool cut, ClusterFeatureSet* set) {
  return ClusterFeatureSetOf(dims, cut, false, set);
}

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_FEATURES_FEATURE_DEFS_H_
