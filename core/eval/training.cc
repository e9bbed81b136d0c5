#include "core/eval/training.h"

#include "core/common/version.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <map>
#include <mutex>
#include <numeric>
#include <random>
#include <thread>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "core/common/options_io.h"
#include "core/common/status_macros.h"
#include "core/detect/detector.h"
#include "core/features/feature_defs.h"


namespace floorwatch {

size_t SampleSet::positives() const {
  return static_cast<size_t>(std::count(y.begin(), y.end(), 1));
}

void SampleSet::Append(const SampleSet& other) {
  x.insert(x.end(), other.x.begin(), other.x.end());
  y.insert(y.end(), other.y.begin(), other.y.end());
  group.insert(group.end(), other.group.begin(), other.group.end());
}

namespace {

// Indices of a random subset of `indices` of size n (all when n >= size),
// kept in their original order.
std::vector<size_t> Subsample(std::vector<size_t> indices, size_t n, std::mt19937_64* rng) {
  if (indices.size() <= n) return indices;
  std::shuffle(indices.begin(), indices.end(), *rng);
  indices.resize(n);
  std::sort(indices.begin(), indices.end());
  return indices;
}

SampleSet Select(const SampleSet& s, const std::vector<size_t>& idx) {
  SampleSet out;
  out.x.reserve(idx.size());
  for (size_t i : idx) out.Add(s.x[i], s.y[i], i < s.group.size() ? s.group[i] : 0);
  return out;
}

// Stratified subsample of at most n samples keeping the class ratio.
SampleSet StratifiedSubsample(const SampleSet& s, size_t n, uint64_t seed) {
  if (s.y.size() <= n) return s;
  std::vector<size_t> pos, neg;
  for (size_t i = 0; i < s.y.size(); ++i) (s.y[i] == 1 ? pos : neg).push_back(i);
  std::mt19937_64 rng(seed);
  const size_t np = std::max<size_t>(1, n * pos.size() / s.y.size());
  std::vector<size_t> idx = Subsample(pos, np, &rng);
  std::vector<size_t> nidx = Subsample(neg, n - idx.size(), &rng);
  idx.insert(idx.end(), nidx.begin(), nidx.end());
  std::sort(idx.begin(), idx.end());
  return Select(s, idx);
}

bool Better(const GridPoint& a, const GridPoint& b) {
  if (a.cv.f05 != b.cv.f05) return a.cv.f05 > b.cv.f05;
  if (a.cv.accuracy != b.cv.accuracy) return a.cv.accuracy > b.cv.accuracy;
  if (a.C != b.C) return a.C < b.C;
  return a.gamma < b.gamma;
}

// The simplest point within `tolerance` of the top F0.5.
GridPoint SelectSimplest(const std::vector<GridPoint>& grid, const GridPoint& top,
                         double tolerance) {
  GridPoint best = top;
  for (const GridPoint& p : grid) {
    if (p.cv.f05 + 1e-12 < top.cv.f05 - tolerance) continue;
    if (p.C < best.C || (p.C == best.C && p.gamma < best.gamma)) best = p;
  }
  return best;
}

size_t DistinctGroups(const SampleSet& s) {
  std::vector<int64_t> g = s.group;
  std::sort(g.begin(), g.end());
  return static_cast<size_t>(std::unique(g.begin(), g.end()) - g.begin());
}

}  // namespace

namespace {

// Balance's choice as indices: the positives and the random negatives.
void BalanceIndices(const SampleSet& samples, double negatives_per_positive, size_t max_positives,
                    uint64_t seed, std::vector<size_t>* pos, std::vector<size_t>* neg) {
  pos->clear();
  neg->clear();
  for (size_t i = 0; i < samples.y.size(); ++i) (samples.y[i] == 1 ? pos : neg)->push_back(i);
  std::mt19937_64 rng(seed);
  *pos = Subsample(*pos, max_positives, &rng);
  const size_t want_neg = static_cast<size_t>(std::ceil(negatives_per_positive * pos->size()));
  *neg = Subsample(*neg, std::max<size_t>(want_neg, 1), &rng);
}

}  // namespace

SampleSet Balance(const SampleSet& samples, double negatives_per_positive, size_t max_positives,
                  uint64_t seed) {
  std::vector<size_t> pos, neg;
  BalanceIndices(samples, negatives_per_positive, max_positives, seed, &pos, &neg);
  std::vector<size_t> idx = pos;
  idx.insert(idx.end(), neg.begin(), neg.end());
  std::sort(idx.begin(), idx.end());
  return Select(samples, idx);
}

SampleSet BalanceWithHardNegatives(const SampleSet& samples, double negatives_per_positive,
                                   size_t max_positives, uint64_t seed, const SvmClassifier& model,
                                   double share, size_t* mined) {
  std::vector<size_t> pos, neg;
  BalanceIndices(samples, negatives_per_positive, max_positives, seed, &pos, &neg);
  if (mined) *mined = 0;
  const size_t budget = static_cast<size_t>(std::floor(std::clamp(share, 0.0, 1.0) * neg.size()));
  if (budget > 0) {
    // Score every negative (in blocks, to bound the memory of the copies).
    std::vector<std::pair<double, size_t>> scored;
    constexpr size_t kBlock = 8192;
    std::vector<size_t> all_neg;
    for (size_t i = 0; i < samples.y.size(); ++i) {
      if (samples.y[i] != 1) all_neg.push_back(i);
    }
    for (size_t b = 0; b < all_neg.size(); b += kBlock) {
      const size_t e = std::min(all_neg.size(), b + kBlock);
      std::vector<std::vector<float>> x;
      x.reserve(e - b);
      for (size_t k = b; k < e; ++k) x.push_back(samples.x[all_neg[k]]);
      const std::vector<double> d = model.DecisionValues(x);
      for (size_t k = b; k < e; ++k) {
        if (d[k - b] > 0.0) scored.emplace_back(d[k - b], all_neg[k]);
      }
    }
    // Highest first; ties by index, so the choice is deterministic.
    std::sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    if (scored.size() > budget) scored.resize(budget);
    std::vector<size_t> hard;
    for (const auto& [d, i] : scored) hard.push_back(i);
    std::sort(hard.begin(), hard.end());
    // Keep random negatives that are not among the hard ones, up to the
    // balance; their order is random (Subsample sorted them: reshuffle).
    std::vector<size_t> random_rest;
    for (size_t i : neg) {
      if (!std::binary_search(hard.begin(), hard.end(), i)) random_rest.push_back(i);
    }
    std::mt19937_64 rng(seed + 0x4A5D);
    std::shuffle(random_rest.begin(), random_rest.end(), rng);
    const size_t keep = neg.size() > hard.size() ? neg.size() - hard.size() : 0;
    if (random_rest.size() > keep) random_rest.resize(keep);
    neg = hard;
    neg.insert(neg.end(), random_rest.begin(), random_rest.end());
    if (mined) *mined = hard.size();
  }
  std::vector<size_t> idx = pos;
  idx.insert(idx.end(), neg.begin(), neg.end());
  std::sort(idx.begin(), idx.end());
  return Select(samples, idx);
}

absl::StatusOr<GridSearchResult> GridSearch(const SampleSet& samples,
                                            const GridSearchOptions& options,
                                            const ProgressFn& progress, const std::string& stage) {
  GridSearchResult result;
  // Checked before the grid is built: a step of 1e-300 would fill memory.
  constexpr double kMaxGridPoints = 10000;
  const auto span = [](double lo, double hi, double step) {
    return std::isfinite(lo) && std::isfinite(hi) && step > 0 && std::isfinite(step) && hi >= lo
               ? std::floor((hi - lo) / step + 1e-9) + 1
               : -1.0;
  };
  const double nc = span(options.log2c_min, options.log2c_max, options.log2c_step);
  const double ng = span(options.log2g_min, options.log2g_max, options.log2g_step);
  if (nc < 1 || ng < 1) {
    return absl::InvalidArgumentError(
        "grid search: each log2 range needs finite MIN <= MAX and a finite STEP > 0");
  }
  if (nc * ng > kMaxGridPoints) {
    return absl::InvalidArgumentError(absl::StrCat("grid search: ", nc, " x ", ng,
                                                   " points, more than ", kMaxGridPoints,
                                                   " (use a coarser STEP)"));
  }
  for (double lc = options.log2c_min; lc <= options.log2c_max + 1e-9; lc += options.log2c_step) {
    for (double lg = options.log2g_min; lg <= options.log2g_max + 1e-9; lg += options.log2g_step) {
      GridPoint p;
      p.C = std::exp2(lc);
      p.gamma = std::exp2(lg);
      result.grid.push_back(p);
    }
  }
  if (result.grid.empty() || options.log2c_step <= 0 || options.log2g_step <= 0) {
    return absl::InvalidArgumentError("grid search: empty grid");
  }
  const SampleSet cv = StratifiedSubsample(samples, options.max_cv_samples, options.seed);
  result.cv_samples = cv.y.size();
  result.cv_groups = cv.group.size() == cv.y.size() ? DistinctGroups(cv) : 0;
  result.grouped = options.grouped && result.cv_groups >= static_cast<size_t>(options.folds);
  auto cross_validate = [&](double C, double gamma) {
    return result.grouped
               ? CrossValidateGrouped(cv.x, cv.y, cv.group, C, gamma, options.folds, options.seed,
                                      options.scale_modes)
               : CrossValidate(cv.x, cv.y, C, gamma, options.folds, options.seed,
                               options.scale_modes);
  };
  // Fail fast on data that cannot be cross-validated.
  FW_RETURN_IF_ERROR(cross_validate(result.grid[0].C, result.grid[0].gamma).status());
  std::atomic<size_t> next{0}, done{0};
  std::mutex mu;
  std::vector<absl::Status> errors(result.grid.size());
  auto worker = [&] {
    for (;;) {
      const size_t i = next.fetch_add(1);
      if (i >= result.grid.size()) break;
      auto m = cross_validate(result.grid[i].C, result.grid[i].gamma);
      if (m.ok()) {
        result.grid[i].cv = *m;
      } else {
        errors[i] = m.status();
      }
      const size_t d = done.fetch_add(1) + 1;
      if (progress) {
        std::lock_guard<std::mutex> lock(mu);
        progress(stage, d, result.grid.size());
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, options.threads); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  for (const auto& s : errors) FW_RETURN_IF_ERROR(s);
  result.top = result.grid[0];
  for (const GridPoint& p : result.grid) {
    if (Better(p, result.top)) result.top = p;
  }
  result.best = SelectSimplest(result.grid, result.top, options.select_tolerance);
  return result;
}

void CollectPatchSamples(const DetectionResult& result, double positive_fraction,
                         double negative_fraction, SampleSet* out) {
  const size_t n = std::min(result.patches.size(), result.patch_features.size());
  for (size_t i = 0; i < n; ++i) {
    const PatchResult& p = result.patches[i];
    const float person = p.label != 0 ? p.label_fraction : 0.0f;
    if (person >= positive_fraction) {
      out->Add(result.patch_features[i], 1);
    } else if (person <= negative_fraction) {
      out->Add(result.patch_features[i], -1);
    }
  }
}

constexpr double kClusterMinPersonShare = 0.2;
constexpr double kClusterPositivePersonShare = 0.5;

void CollectClusterSamples(const DetectionResult& result,
                           const std::vector<Eigen::Vector2d>& people_xy, SampleSet* out) {
  const size_t n = std::min(result.clusters.size(), result.cluster_features.size());
  // The detector's own clusters are matched one to one; a part
  // (DetectRequest::part_clusters_tolerance_m) is matched on its own, to
  // the nearest person within 1 m, since it shares its body with the
  // cluster it was cut from.
  const bool with_parts = result.cluster_parent.size() == n && result.cluster_members.size() == n;
  auto is_part = [&](size_t i) { return with_parts && result.cluster_parent[i] >= 0; };
  bool frame_labelled = false;
  for (const PatchResult& p : result.patches) frame_labelled = frame_labelled || p.label_fraction > 0.0f;
  std::vector<Eigen::Vector2d> xy;
  std::vector<size_t> own;
  for (size_t i = 0; i < n; ++i) {
    if (is_part(i)) continue;
    own.push_back(i);
    xy.push_back(result.clusters[i].centroid.head<2>());
  }
  std::vector<int> own_match;
  MatchOneToOne(xy, people_xy, 1.0, &own_match);
  std::vector<int> match(n, -1);
  for (size_t k = 0; k < own.size(); ++k) match[own[k]] = own_match[k];
  for (size_t i = 0; i < n; ++i) {
    if (!is_part(i)) continue;
    double best = 1.0;
    for (size_t p = 0; p < people_xy.size(); ++p) {
      const double d = (people_xy[p] - result.clusters[i].centroid.head<2>()).norm();
      if (d <= best) {
        best = d;
        match[i] = static_cast<int>(p);
      }
    }
  }
  for (size_t i = 0; i < n; ++i) {
    // A cluster whose footprint (grown by 0.3 m) holds two or more people
    // is several bodies merged: neither a person nor a non-person example,
    // so it is not used (as a positive it would teach that a 3 m blob of
    // positive patches is one person).
    const OrientedBox& box = result.clusters[i].obb;
    int inside = 0;
    for (const Eigen::Vector2d& p : people_xy) {
      const Eigen::Vector3d local =
          box.axes.transpose() * (Eigen::Vector3d(p.x(), p.y(), box.center.z()) - box.center);
      inside += std::abs(local.x()) <= box.extents.x() / 2 + 0.3 &&
                std::abs(local.y()) <= box.extents.y() / 2 + 0.3;
    }
    if (inside >= 2) continue;
    // Purity: a cluster matched to a person is a positive example only when
    // most of its patches are that body. A person lying against a sofa can
    // pull 3 m of sofa patches into one cluster whose centroid is still
    // within 1 m; as a positive it teaches that a big blob of furniture is a
    // person. Mostly-other clusters are negatives; mixed ones are not used.
    int members = 0, person = 0;
    bool labelled = false;
    auto count = [&](const PatchResult& p) {
      ++members;
      if (p.label != 0) labelled = true;
      person += p.label != 0 && p.label_fraction >= 0.5f;
    };
    if (with_parts) {
      for (int m : result.cluster_members[i]) {
        if (m >= 0 && static_cast<size_t>(m) < result.patches.size()) count(result.patches[m]);
      }
      // A part with no person patch in a labelled frame is clutter cut
      // from beside a body (within 1 m of it, so matched), a negative.
      if (is_part(i)) labelled = labelled || frame_labelled;
    } else {
      for (const PatchResult& p : result.patches) {
        if (p.cluster == static_cast<int>(i)) count(p);
      }
    }
    int label = match[i] >= 0 ? 1 : -1;
    if (label == 1 && labelled && members > 0) {
      const double share = static_cast<double>(person) / members;
      if (share < kClusterMinPersonShare) {
        label = -1;
      } else if (share < kClusterPositivePersonShare) {
        continue;
      }
    }
    out->Add(result.cluster_features[i], label);
  }
}

namespace {

// Runs `detector_for_thread` over every frame and collects samples with
// `collect`, per frame, merged in frame order.
using CollectFn = std::function<void(const OpenedSequence&, const Frame&, const DetectionResult&,
                                     SampleSet*)>;

// The cross-validation group of a frame (TrainingOptions::cv_group_frames).
int64_t GroupOf(const FrameRef& ref, int group_frames) {
  return static_cast<int64_t>(ref.sequence) * 1000000 +
         static_cast<int64_t>(ref.frame / static_cast<size_t>(std::max(1, group_frames)));
}

absl::StatusOr<SampleSet> CollectSamples(
    const std::vector<std::unique_ptr<OpenedSequence>>& seqs, const std::vector<FrameRef>& refs,
    int threads, int group_frames,
    const std::function<std::unique_ptr<DetectorInterface>()>& make_detector,
    const CollectFn& collect, const ProgressFn& progress, const std::string& stage,
    double part_clusters_tolerance_m = 0.0) {
  threads = std::max(1, threads);
  std::vector<std::unique_ptr<DetectorInterface>> detectors;
  for (int t = 0; t < threads; ++t) detectors.push_back(make_detector());
  std::vector<SampleSet> per_frame(refs.size());
  DetectRequest request;
  request.keep_patches = true;
  request.keep_features = true;
  request.part_clusters_tolerance_m = part_clusters_tolerance_m;
  FW_RETURN_IF_ERROR(ForEachFrame(
      seqs, refs, threads,
      [&](int thread, size_t i, const OpenedSequence& seq, const Frame& frame) -> absl::Status {
        FW_RETURN_IF_ERROR(CheckGroundTruth(seq.sequence, frame, VisibilityOptions()));
        auto r = detectors[thread]->Detect(frame, request);
        if (!r.ok()) return Annotate(r.status(), frame.source);
        collect(seq, frame, *r, &per_frame[i]);
        per_frame[i].group.assign(per_frame[i].y.size(), GroupOf(refs[i], group_frames));
        return absl::OkStatus();
      },
      progress, stage));
  SampleSet all;
  for (const SampleSet& s : per_frame) all.Append(s);
  return all;
}

// The balanced training set, with hard negatives mined by a first SVM of
// the paper's C and gamma when `hard_share` > 0.
absl::StatusOr<SampleSet> TrainingSet(const SampleSet& samples, double neg_ratio,
                                      double default_C, double default_gamma,
                                      size_t max_positives, uint64_t seed, double hard_share,
                                      const ProgressFn& progress, const std::string& name,
                                      size_t* mined) {
  SampleSet balanced = Balance(samples, neg_ratio, max_positives, seed);
  if (mined) *mined = 0;
  if (hard_share <= 0.0) return balanced;
  if (progress) progress(absl::StrCat(name, " hard-negative mining"), 0, 1);
  FW_ASSIGN_OR_RETURN(SvmClassifier first,
                      SvmClassifier::Train(balanced.x, balanced.y, default_C, default_gamma));
  SampleSet mined_set = BalanceWithHardNegatives(samples, neg_ratio, max_positives, seed, first,
                                                 hard_share, mined);
  if (progress) progress(absl::StrCat(name, " hard-negative mining"), 1, 1);
  return mined_set;
}

// Seeds of the bags after the first (which uses the recipe's own seed, so
// one bag is the unbagged recipe exactly).
constexpr uint64_t kBagSeedStride = 1000003;

// The final SVM of a recipe with C and gamma chosen: one model on `first`
// (the balanced set of `seed`) when bags == 1; otherwise `bags` members,
// the k-th on the balanced set of seed + k * kBagSeedStride, trained with one
// scaling fitted on all of their samples and averaged into one model
// (SvmClassifier::Average), `threads` members at a time.
absl::StatusOr<SvmClassifier> TrainFinal(const SampleSet& samples, const SampleSet& first,
                                         double neg_ratio, double default_C, double default_gamma,
                                         size_t max_positives, uint64_t seed, double hard_share,
                                         double C, double gamma,
                                         const std::vector<ScaleMode>& scale_modes, int bags,
                                         int threads, const ProgressFn& progress,
                                         const std::string& name) {
  if (bags <= 1) return SvmClassifier::Train(first.x, first.y, C, gamma, scale_modes);
  std::vector<SampleSet> sets;
  sets.push_back(first);
  for (int k = 1; k < bags; ++k) {
    FW_ASSIGN_OR_RETURN(SampleSet set,
                        TrainingSet(samples, neg_ratio, default_C, default_gamma, max_positives,
                                    seed + static_cast<uint64_t>(k) * kBagSeedStride, hard_share,
                                    nullptr, "", nullptr));
    sets.push_back(std::move(set));
  }
  std::vector<std::vector<float>> all;
  for (const SampleSet& set : sets) all.insert(all.end(), set.x.begin(), set.x.end());
  FW_ASSIGN_OR_RETURN(const FeatureScaling scaling, FeatureScaling::Fit(all, scale_modes));
  all.clear();
  all.shrink_to_fit();
  std::vector<absl::StatusOr<SvmClassifier>> members;
  for (int k = 0; k < bags; ++k) members.emplace_back(absl::UnknownError("not trained"));
  std::atomic<int> next{0}, done{0};
  std::mutex progress_mutex;
  const std::string stage = absl::StrCat(name, " bags");
  if (progress) progress(stage, 0, bags);
  auto worker = [&] {
    for (int k = next++; k < bags; k = next++) {
      members[k] = SvmClassifier::Train(sets[k].x, sets[k].y, C, gamma, scaling);
      const int n = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress(stage, n, bags);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(std::max(1, threads), bags); ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  std::vector<const SvmClassifier*> trained;
  for (int k = 0; k < bags; ++k) {
    if (!members[k].ok()) {
      return absl::Status(members[k].status().code(),
                          absl::StrCat(name, " bag ", k + 1, ": ", members[k].status().message()));
    }
    trained.push_back(&*members[k]);
  }
  return SvmClassifier::Average(trained);
}

absl::Status TrainOne(const SampleSet& samples, const TrainingOptions& options, double neg_ratio,
                      double default_C, double default_gamma, size_t max_positives,
                      uint64_t seed, double hard_share, double select_tolerance,
                      const ProgressFn& progress, const std::string& name,
                      SvmTrainingSummary* summary, SvmClassifier* model,
                      const std::vector<ScaleMode>& scale_modes = {}, int bags = 1,
                      const std::optional<GridRange>& range = std::nullopt) {
  summary->samples = samples.y.size();
  summary->positives = samples.positives();
  if (summary->positives == 0 || summary->positives == summary->samples) {
    return absl::FailedPreconditionError(absl::StrCat(
        name, ": the training data has ", summary->positives, " positive and ",
        summary->samples - summary->positives,
        " negative samples; both classes are needed (are the frames labelled?)"));
  }
  FW_ASSIGN_OR_RETURN(const SampleSet balanced,
                      TrainingSet(samples, neg_ratio, default_C, default_gamma, max_positives, seed,
                                  hard_share, progress, name, &summary->hard_negatives));
  summary->used = balanced.y.size();
  summary->used_positives = balanced.positives();
  summary->C = default_C;
  summary->gamma = default_gamma;
  if (options.search) {
    GridSearchOptions grid = options.grid;
    grid.seed = seed;
    grid.select_tolerance = select_tolerance;
    grid.scale_modes = scale_modes;
    if (range) {
      grid.log2c_min = range->log2c_min;
      grid.log2c_max = range->log2c_max;
      grid.log2c_step = range->log2c_step;
      grid.log2g_min = range->log2g_min;
      grid.log2g_max = range->log2g_max;
      grid.log2g_step = range->log2g_step;
    }
    FW_ASSIGN_OR_RETURN(summary->search,
                        GridSearch(balanced, grid, progress, absl::StrCat(name, " grid search")));
    summary->C = summary->search.best.C;
    summary->gamma = summary->search.best.gamma;
  }
  FW_ASSIGN_OR_RETURN(*model, TrainFinal(samples, balanced, neg_ratio, default_C, default_gamma,
                                         max_positives, seed, hard_share, summary->C,
                                         summary->gamma, scale_modes, bags, options.threads,
                                         progress, name));
  summary->bags = std::max(1, bags);
  summary->support_vectors = static_cast<size_t>(model->num_support_vectors());
  summary->training_fit = ScoreDecisions(model->DecisionValues(balanced.x), balanced.y);
  return absl::OkStatus();
}

std::string SummaryYaml(const std::string& name, const SvmTrainingSummary& s) {
  std::string out = absl::StrFormat(
      "%s:\n  samples: %d\n  positives: %d\n  used: %d\n  used_positives: %d\n"
      "  hard_negatives: %d\n  C: %.6g\n"
      "  gamma: %.6g\n  bags: %d\n  support_vectors: %d\n"
      "  training_fit: {accuracy: %.4f, precision: %.4f, recall: %.4f, f05: %.4f}\n",
      name, s.samples, s.positives, s.used, s.used_positives, s.hard_negatives, s.C, s.gamma,
      s.bags, s.support_vectors, s.training_fit.accuracy, s.training_fit.precision,
      s.training_fit.recall, s.training_fit.f05);
  if (!s.search.grid.empty()) {
    absl::StrAppendFormat(&out,
                          "  cross_validation:\n    samples: %d\n    best: {C: %.6g, gamma: %.6g, "
                          "accuracy: %.4f, precision: %.4f, recall: %.4f, f05: %.4f}\n"
                          "    top: {C: %.6g, gamma: %.6g, f05: %.4f}\n"
                          "    groups: %d\n    grouped: %s\n    grid:\n",
                          s.search.cv_samples, s.search.best.C, s.search.best.gamma,
                          s.search.best.cv.accuracy, s.search.best.cv.precision,
                          s.search.best.cv.recall, s.search.best.cv.f05, s.search.top.C,
                          s.search.top.gamma, s.search.top.cv.f05, s.search.cv_groups,
                          s.search.grouped ? "true" : "false");
    for (const GridPoint& p : s.search.grid) {
      absl::StrAppendFormat(&out, "      - {log2c: %.2f, log2g: %.2f, accuracy: %.4f, f05: %.4f}\n",
                            std::log2(p.C), std::log2(p.gamma), p.cv.accuracy, p.cv.f05);
    }
  }
  return out;
}

}  // namespace

absl::StatusOr<TrainingReport> TrainModels(const TrainingOptions& options, ModelSet* models,
                                           const ProgressFn& progress) {
  const auto start = std::chrono::steady_clock::now();
  if (options.datasets.empty()) return absl::InvalidArgumentError("train: no --data given");
  FW_ASSIGN_OR_RETURN(auto seqs, OpenDatasets(options.datasets));
  TrainingReport report;
  for (const auto& s : seqs) report.sequences.push_back(s->sequence.dir());
  const std::vector<FrameRef> refs =
      ListFrames(seqs, options.frame_stride, options.max_frames_per_sequence);
  report.frames = refs.size();
  if (refs.empty()) return absl::InvalidArgumentError("train: the datasets have no frames");

  // 1. Patch samples: the pipeline without models gives patches, their
  //    features and their ground-truth labels.
  const v1::DetectorOptions det_options = options.detector;
  FW_ASSIGN_OR_RETURN(
      SampleSet patch_samples,
      CollectSamples(
          seqs, refs, options.threads, options.cv_group_frames,
          [&] { return CreateSupervoxelDetector(det_options, ModelSet{}); },
          [&](const OpenedSequence&, const Frame&, const DetectionResult& r, SampleSet* out) {
            CollectPatchSamples(r, options.patch_positive_fraction,
                                options.patch_negative_fraction, out);
          },
          progress, "patch samples"));
  auto patch_model = std::make_shared<SvmClassifier>();
  std::vector<ScaleMode> patch_modes;
  if (options.patch_quantile_scaling && !patch_samples.x.empty()) {
    patch_modes.assign(patch_samples.x[0].size(), ScaleMode::kQuantile);
  }
  FW_RETURN_IF_ERROR(TrainOne(patch_samples, options, options.negatives_per_positive, 62.5, 0.51,
                              options.max_patch_positives,
                              options.seed, options.hard_negative_share,
                              options.grid.select_tolerance, progress, "patch SVM", &report.patch,
                              patch_model.get(), patch_modes, options.patch_bags));

  // 2. Cluster samples: the pipeline with a patch SVM gives the clusters of
  //    positive patches and their features. Cross-fitting: the frames are
  //    split into folds of whole groups, and each fold's clusters come from a
  //    patch SVM (the chosen C and gamma) trained without that fold.
  std::vector<int64_t> groups;
  for (const FrameRef& r : refs) groups.push_back(GroupOf(r, options.cv_group_frames));
  std::vector<int64_t> distinct = groups;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  int folds = std::max(1, options.crossfit_folds);
  if (static_cast<int>(distinct.size()) < folds) folds = 1;
  report.crossfit_folds = folds;
  std::map<int64_t, int> fold_of_group;
  {
    std::mt19937_64 rng(options.seed + 7);
    std::shuffle(distinct.begin(), distinct.end(), rng);
    for (size_t k = 0; k < distinct.size(); ++k) fold_of_group[distinct[k]] = static_cast<int>(k % folds);
  }
  SampleSet cluster_samples;
  // Frame numbers, not positions in `refs`: with --stride the kept frames
  // are those that are multiples of both.
  const int stride_patrol = std::max(1, options.cluster_patrol_stride);
  const std::vector<double> offsets =
      options.cluster_decision_offsets.empty() ? std::vector<double>{0.0} : options.cluster_decision_offsets;
  for (int f = 0; f < folds; ++f) {
    std::shared_ptr<SvmClassifier> fold_model = patch_model;
    std::vector<FrameRef> fold_refs;
    for (size_t i = 0; i < refs.size(); ++i) {
      if (fold_of_group[groups[i]] != f) continue;
      const bool patrol = seqs[refs[i].sequence]->sequence.info().kind == SequenceKind::kPatrol;
      if (patrol && stride_patrol > 1 && refs[i].frame % static_cast<size_t>(stride_patrol) != 0) {
        continue;
      }
      fold_refs.push_back(refs[i]);
    }
    if (fold_refs.empty()) continue;
    if (folds > 1) {
      std::vector<size_t> keep;
      for (size_t i = 0; i < patch_samples.y.size(); ++i) {
        if (fold_of_group[patch_samples.group[i]] != f) keep.push_back(i);
      }
      const SampleSet rest = Select(patch_samples, keep);
      if (rest.positives() == 0 || rest.negatives() == 0) {
        return absl::FailedPreconditionError(absl::StrCat(
            "patch SVM cross-fit fold ", f + 1, " of ", folds,
            ": the other folds lack a class; use fewer --crossfit-folds"));
      }
      // The same recipe as the final patch SVM: balance (and mining), then
      // the chosen C and gamma.
      FW_ASSIGN_OR_RETURN(
          const SampleSet balanced,
          TrainingSet(rest, options.negatives_per_positive, 62.5, 0.51, options.max_patch_positives,
                      options.seed + 11 + f, options.hard_negative_share, nullptr, "", nullptr));
      const std::string stage = absl::StrCat("patch SVM cross-fit ", f + 1, "/", folds);
      if (progress) progress(stage, 0, 1);
      FW_ASSIGN_OR_RETURN(
          SvmClassifier m,
          TrainFinal(rest, balanced, options.negatives_per_positive, 62.5, 0.51,
                     options.max_patch_positives, options.seed + 11 + f,
                     options.hard_negative_share, report.patch.C, report.patch.gamma, patch_modes,
                     options.patch_bags, options.threads, progress, stage));
      fold_model = std::make_shared<SvmClassifier>(std::move(m));
    }
    ModelSet with_patch;
    with_patch.patch = fold_model;
    with_patch.feature_version = kFeatureVersion;
    for (const double offset : offsets) {
      v1::DetectorOptions shifted = det_options;
      shifted.mutable_classifier()->set_patch_decision_offset(
          det_options.classifier().patch_decision_offset() + offset);
      std::string stage =
          folds > 1 ? absl::StrCat("cluster samples (fold ", f + 1, "/", folds) : "cluster samples (";
      if (offsets.size() > 1) absl::StrAppend(&stage, folds > 1 ? ", " : "", "offset ", offset);
      absl::StrAppend(&stage, ")");
      FW_ASSIGN_OR_RETURN(
          SampleSet fold_samples,
          CollectSamples(
              seqs, fold_refs, options.threads, options.cv_group_frames,
              [&] { return CreateSupervoxelDetector(shifted, with_patch); },
              [&](const OpenedSequence& seq, const Frame& frame, const DetectionResult& r,
                  SampleSet* out) {
                CollectClusterSamples(r, VisiblePeopleXY(seq.sequence, frame, options.visibility),
                                      out);
              },
              progress, stage, options.cluster_part_samples_tolerance_m));
      cluster_samples.Append(fold_samples);
    }
  }
  auto cluster_model = std::make_shared<SvmClassifier>();
  std::vector<ScaleMode> cluster_modes;
  if (!cluster_samples.x.empty()) {
    const size_t dims = cluster_samples.x[0].size();
    if (options.cluster_quantile_scaling) {
      cluster_modes.assign(dims, ScaleMode::kQuantile);
    } else if (options.cluster_log_counts) {
      cluster_modes.assign(dims, ScaleMode::kMinMax);
      for (const int d : kClusterLog1pFeatures) cluster_modes[d] = ScaleMode::kLog1p;
    }
  }
  FW_RETURN_IF_ERROR(TrainOne(cluster_samples, options,
                              options.cluster_negatives_per_positive.value_or(
                                  options.negatives_per_positive),
                              312.5, 2.25e-3,
                              options.max_cluster_positives, options.seed + 1, /*hard_share=*/0.0,
                              options.cluster_select_tolerance.value_or(options.grid.select_tolerance),
                              progress, "cluster SVM", &report.cluster, cluster_model.get(),
                              cluster_modes, /*bags=*/1, options.cluster_grid));

  report.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  models->patch = patch_model;
  models->cluster = cluster_model;
  models->feature_version = kFeatureVersion;
  std::string meta = absl::StrFormat(
      "# Written by floorwatch train.\nfeature_version: %d\ngit_revision: %s\n", kFeatureVersion,
      GitRevision());
  if (!options.command_line.empty()) absl::StrAppend(&meta, "command: \"", options.command_line, "\"\n");
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof(date), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  absl::StrAppendFormat(&meta, "trained_at: %s\ntraining_seconds: %.1f\nseed: %d\n", date,
                        report.seconds, options.seed);
  absl::StrAppendFormat(&meta, "frames: %d\nframe_stride: %d\ndatasets:\n", report.frames,
                        options.frame_stride);
  for (const std::string& d : options.datasets) absl::StrAppend(&meta, "  - \"", d, "\"\n");
  absl::StrAppend(&meta, "sequences: ", report.sequences.size(), "\n");
  absl::StrAppendFormat(&meta,
                        "labels: {patch_positive_fraction: %.2f, patch_negative_fraction: %.2f, "
                        "negatives_per_positive: %.2f, cluster_negatives_per_positive: %.2f, "
                        "hard_negative_share: %.2f}\n",
                        options.patch_positive_fraction, options.patch_negative_fraction,
                        options.negatives_per_positive,
                        options.cluster_negatives_per_positive.value_or(
                            options.negatives_per_positive),
                        options.hard_negative_share);
  absl::StrAppendFormat(&meta,
                        "cross_validation: {folds: %d, grouped: %s, group_frames: %d, "
                        "select_tolerance: %.4f, cluster_select_tolerance: %.4f, "
                        "cluster_crossfit_folds: %d}\n",
                        options.grid.folds, options.grid.grouped ? "true" : "false",
                        options.cv_group_frames, options.grid.select_tolerance,
                        options.cluster_select_tolerance.value_or(options.grid.select_tolerance),
                        report.crossfit_folds);
  if (options.cluster_log_counts) absl::StrAppend(&meta, "cluster_log_counts: true\n");
  if (options.patch_quantile_scaling) absl::StrAppend(&meta, "patch_quantile_scaling: true\n");
  if (options.cluster_quantile_scaling) absl::StrAppend(&meta, "cluster_quantile_scaling: true\n");
  if (options.cluster_patrol_stride > 1) {
    absl::StrAppendFormat(&meta, "cluster_patrol_stride: %d\n", options.cluster_patrol_stride);
  }
  if (options.cluster_part_samples_tolerance_m > 0) {
    absl::StrAppendFormat(&meta, "cluster_part_samples_tolerance_m: %.3g\n",
                          options.cluster_part_samples_tolerance_m);
  }
  absl::StrAppend(&meta, "cluster_decision_offsets: [",
                  absl::StrJoin(offsets, ", ", [](std::string* o, double v) {
                    absl::StrAppendFormat(o, "%.3g", v);
                  }),
                  "]\n");
  if (options.cluster_threshold) {
    absl::StrAppendFormat(&meta,
                          "# The cluster SVM's decision threshold, chosen on validation data (not "
                          "by training).\ncluster_threshold: %.6g\n",
                          *options.cluster_threshold);
    models->cluster_threshold = options.cluster_threshold;
  }
  // The detector options the samples were made with (only the fields set,
  // e.g. by --config): the detectors apply them whenever these models are
  // loaded, so detection runs the pipeline the SVMs were trained on.
  if (const std::string set = SetOptionsToJson(options.detector); set != "{}") {
    absl::StrAppend(&meta,
                    "# Detector options the models were trained with; detection applies them\n"
                    "# under any the caller sets (core/classify/model_set.h).\ndetector: ",
                    set, "\n");
    models->detector_options = options.detector;
  }
  absl::StrAppend(&meta, SummaryYaml("patch", report.patch), SummaryYaml("cluster", report.cluster));
  models->metadata_yaml = meta;
  return report;
}

}  // namespace floorwatch
