// A binary RBF support-vector classifier on top of libsvm, with its feature
// scaling, as used for the patch SVM and the cluster SVM of §III-A.
//
//   std::vector<std::vector<float>> x = ...;  // one feature vector per sample
//   std::vector<int> y = ...;                 // +1 = person, -1 = not a person
//   FW_ASSIGN_OR_RETURN(SvmClassifier svm, SvmClassifier::Train(x, y, 62.5, 0.51));
//   double d = svm.DecisionValue(x[0]);       // > 0: class +1
//   FW_RETURN_IF_ERROR(svm.Save("patch.svm", "patch.scale"));
//   FW_ASSIGN_OR_RETURN(CvMetrics cv, CrossValidate(x, y, 62.5, 0.51, 10, 42));
//
// Conventions:
//  * labels are +1 (person) and -1 (not a person); Train needs both classes.
//  * features are scaled per dimension from the training set's [min, max] to
//    [-1, 1] (svm-scale's default), optionally after a per-dimension mapping
//    (ScaleMode: log1p or the training quantiles, opt-in at training); a
//    dimension constant in training maps to 0. The scaling is saved beside the model (FeatureScaling::Save) and
//    applied by DecisionValue, so callers always pass raw features.
//  * C-SVC, RBF kernel exp(-gamma |u - v|^2), no probability estimates (-b 0).
//  * DecisionValue is libsvm's svm_predict_values value with its sign fixed
//    by model->label[0], so positive always means class +1 whatever label
//    order libsvm stored. Its magnitude is the (unnormalised) distance to the
//    hyperplane the paper's cluster histogram bins.
//  * Files: the model in libsvm's own text format, the scaling in a small
//    text format ("floorwatch-scale v1", then one "min max" line per
//    dimension). Both are written and read with C numerics (LC_NUMERIC "C"
//    set around the I/O under a process-wide mutex), so a comma-decimal
//    locale cannot corrupt them.
//  * libsvm's training chatter is silenced (once per process).
//
// Thread-safety: a trained/loaded SvmClassifier is immutable and may be used
// for prediction from several threads. Train/CrossValidate are reentrant.
#ifndef FLOORWATCH_CORE_CLASSIFY_SVM_H_
#define FLOORWATCH_CORE_CLASSIFY_SVM_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

struct svm_model;
struct svm_node;

namespace floorwatch {

// How one feature dimension is mapped before the min/max to [-1, 1].
//  * kMinMax: as is (svm-scale's default, the paper's).
//  * kLog1p: log(1 + max(x, 0)), for heavy-tailed counts: the cluster SVM's
//    patch counts run from 3 to ~200, and min/max puts every partly seen
//    body's 5-20 patches within 0.15 of each other, where an RBF kernel
//    hardly tells them apart.
//  * kQuantile: the training values' empirical distribution, 33 knots (the
//    0th, 1/32nd, ..., 100th percentile), linear between knots and clamped
//    beyond the ends, to [-1, 1]: each dimension's samples spread evenly
//    whatever its tails (a patch's elongation h/d has median 1.7 and
//    maximum 176).
enum class ScaleMode : uint8_t { kMinMax = 0, kLog1p = 1, kQuantile = 2 };

// Per-dimension scaling to [-1, 1]: each dimension's ScaleMode, then the
// min/max of the mapped training values. A scaling with every dimension
// kMinMax is written as "floorwatch-scale v1" exactly as before ("min max"
// per line); any other as "floorwatch-scale v2", a mode column (0, 1, 2)
// after min and max and, for kQuantile, the knot count and the knots.
class FeatureScaling {
 public:
  FeatureScaling() = default;
  // INVALID_ARGUMENT on no samples, ragged vectors or non-finite values, or
  // a non-empty `modes` whose size is not the features'. Empty `modes` = all
  // kMinMax.
  static absl::StatusOr<FeatureScaling> Fit(const std::vector<std::vector<float>>& features,
                                            const std::vector<ScaleMode>& modes = {});
  // Maps and scales one vector; the size must be dimensions() (checked by
  // callers).
  void Apply(const float* x, double* out) const;
  int dimensions() const { return static_cast<int>(min_.size()); }
  const std::vector<double>& min() const { return min_; }
  const std::vector<double>& max() const { return max_; }
  // Per dimension (empty = every dimension kMinMax).
  const std::vector<ScaleMode>& modes() const { return modes_; }
  ScaleMode mode(size_t j) const { return modes_.empty() ? ScaleMode::kMinMax : modes_[j]; }

  // The same mapping: dimensions, modes, min/max and knots all equal.
  bool operator==(const FeatureScaling& o) const {
    return min_ == o.min_ && max_ == o.max_ && modes_ == o.modes_ && knots_ == o.knots_;
  }
  bool operator!=(const FeatureScaling& o) const { return !(*this == o); }

  // Text file I/O; INTERNAL / NOT_FOUND / DATA_LOSS naming the path.
  absl::Status Save(const std::string& path) const;
  static absl::StatusOr<FeatureScaling> Load(const std::string& path);

 private:
  double Map(size_t j, double x) const;  // the mode's mapping of dimension j
  std::vector<double> min_;
  std::vector<double> max_;
  std::vector<ScaleMode> modes_;             // empty or dimensions() entries
  std::vector<std::vector<double>> knots_;   // per kQuantile dimension
};

// Binary classification figures; precision/recall/F0.5 are for class +1 and
// 0 when undefined (no predicted / no actual positives).
struct CvMetrics {
  int tp = 0, fp = 0, fn = 0, tn = 0;
  double accuracy = 0, precision = 0, recall = 0, f05 = 0;
  // Fills the ratios from the counts.
  void Finish();
};

class SvmClassifier {
 public:
  SvmClassifier();  // untrained; DecisionValue returns 0
  ~SvmClassifier();
  SvmClassifier(SvmClassifier&&) noexcept;
  SvmClassifier& operator=(SvmClassifier&&) noexcept;
  SvmClassifier(const SvmClassifier&) = delete;
  SvmClassifier& operator=(const SvmClassifier&) = delete;

  // Trains a C-SVC with an RBF kernel. INVALID_ARGUMENT on empty/ragged/
  // non-finite input, labels other than +1/-1, a single class, C <= 0 or
  // gamma <= 0.
  // `modes`: FeatureScaling's (empty = plain min/max).
  static absl::StatusOr<SvmClassifier> Train(const std::vector<std::vector<float>>& features,
                                             const std::vector<int>& labels, double C,
                                             double gamma,
                                             const std::vector<ScaleMode>& modes = {});

  // The same with a given scaling instead of one fitted on `features` (the
  // members of a bag share one, so that Average can sum them). INVALID_ARGUMENT
  // as above, or when the scaling's dimensions are not the features'.
  static absl::StatusOr<SvmClassifier> Train(const std::vector<std::vector<float>>& features,
                                             const std::vector<int>& labels, double C,
                                             double gamma, FeatureScaling scaling);

  // Bagging: the one RBF SVM whose decision value is the mean of the
  // members' decision values, sum_k (sum_i a_ki K(x, s_ki) - rho_k) / K. With
  // one gamma and one scaling that is again a libsvm RBF C-SVC: the union of
  // the support vectors (one that several members share once, its
  // coefficients summed) with coefficients a_ki / K and rho the mean rho.
  // So it saves, loads and runs as any other model (the detector, the
  // files and the server need no change); it costs the sum of the members'
  // support vectors. INVALID_ARGUMENT when `members` is empty, one is
  // untrained, or their gammas or scalings differ. C() is the members'
  // (their common C, or 0 when they differ).
  static absl::StatusOr<SvmClassifier> Average(const std::vector<const SvmClassifier*>& members);

  // Signed decision value, positive = class +1. `x` must have dimensions()
  // entries (aborts otherwise: a programmer error). 0 when not trained.
  double DecisionValue(const std::vector<float>& x) const;
  double DecisionValue(const float* x, int n) const;
  // The same through libsvm's svm_predict_values (for tests).
  double LibsvmDecisionValue(const std::vector<float>& x) const;
  // Many at once (the patch SVM's use): the RBF sum as a float matrix
  // product, |x - s|^2 = |x|^2 + |s|^2 - 2 x.s over tiles of 32 samples x
  // 256 support vectors, and the SSE2 exp of rbf_kernel.h. Equal to
  // DecisionValue up to float rounding (|diff| < 1e-3 of the decision
  // scale, tested); 193 patches x 7,748 SVs take 3.5 ms a frame
  // (docs/performance.md).
  std::vector<double> DecisionValues(const std::vector<std::vector<float>>& features) const;
  // +1 / -1 by DecisionValue >= threshold.
  int Predict(const std::vector<float>& x, double threshold = 0.0) const {
    return DecisionValue(x) >= threshold ? 1 : -1;
  }

  bool trained() const { return model_ != nullptr; }
  int dimensions() const { return scaling_.dimensions(); }
  int num_support_vectors() const;
  double C() const { return C_; }
  double gamma() const { return gamma_; }
  const FeatureScaling& scaling() const { return scaling_; }

  // Writes the libsvm model file and the scaling file. FAILED_PRECONDITION
  // when untrained, INTERNAL when a file cannot be written.
  absl::Status Save(const std::string& model_path, const std::string& scale_path) const;
  // NOT_FOUND when a file is missing, DATA_LOSS when unreadable, and
  // FAILED_PRECONDITION when the model is not a 2-class RBF C-SVC or its
  // dimensions disagree with the scaling.
  static absl::StatusOr<SvmClassifier> Load(const std::string& model_path,
                                            const std::string& scale_path);

 private:
  struct Storage;  // the training nodes a freshly trained model points into
  // Dense copy of the support vectors (row-major, dimensions() per SV) and
  // their coefficients, for a faster RBF evaluation than libsvm's sparse one;
  // the same sum, so the same decision value up to rounding.
  void BuildDense();
  std::vector<double> dense_sv_;
  std::vector<double> dense_coef_;
  std::vector<float> sv_f_;       // support vectors, row-major float
  std::vector<float> sv_norm_f_;  // |s|^2 per support vector
  std::vector<float> coef_f_;
  double rho_ = 0;
  svm_model* model_ = nullptr;
  std::shared_ptr<Storage> storage_;
  FeatureScaling scaling_;
  double sign_ = 1.0;  // +1 when model->label[0] == +1, else -1
  double C_ = 0, gamma_ = 0;
};

// k-fold cross-validation of Train(C, gamma): samples are shuffled with
// std::mt19937(seed) and dealt into `folds` stratified folds (each class
// spread evenly), each fold scored by a model trained on the others (with its
// own scaling fitted on the training part). Deterministic for a given seed.
// INVALID_ARGUMENT as Train, or when folds < 2 or a class has fewer samples
// than folds.
absl::StatusOr<CvMetrics> CrossValidate(const std::vector<std::vector<float>>& features,
                                        const std::vector<int>& labels, double C, double gamma,
                                        int folds, uint64_t seed,
                                        const std::vector<ScaleMode>& modes = {});

// The same with the folds made of whole groups (`groups[i]` = the group of
// sample i, e.g. a stretch of frames of one sequence): every group is in
// exactly one fold, groups dealt largest first into the fold with the fewest
// samples after a seeded shuffle. This measures generalisation to unseen
// scenes, where sample-wise folds let neighbouring patches of one frame sit
// on both sides of a split. INVALID_ARGUMENT when there are fewer groups than
// folds or `groups` does not match `labels` in size.
absl::StatusOr<CvMetrics> CrossValidateGrouped(const std::vector<std::vector<float>>& features,
                                               const std::vector<int>& labels,
                                               const std::vector<int64_t>& groups, double C,
                                               double gamma, int folds, uint64_t seed,
                                               const std::vector<ScaleMode>& modes = {});

// Scores already-computed decision values against +1/-1 labels.
CvMetrics ScoreDecisions(const std::vector<double>& decisions, const std::vector<int>& labels,
                         double threshold = 0.0);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_CLASSIFY_SVM_H_
