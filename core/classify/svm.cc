#include "core/classify/svm.h"

#include <libsvm/svm.h>

#include <Eigen/Core>

#include <algorithm>
#include <map>
#include <clocale>
#include <cstdlib>
#include <limits>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/classify/rbf_kernel.h"
#include "core/common/status_macros.h"

namespace floorwatch {
namespace {

void SilentPrint(const char*) {}

void SilenceLibsvmOnce() {
  static std::once_flag once;
  std::call_once(once, [] { svm_set_print_string_function(&SilentPrint); });
}

// Serialises locale changes: setlocale is process-wide.
std::mutex& LocaleMutex() {
  static std::mutex m;
  return m;
}

class CNumericLocale {
 public:
  CNumericLocale() : lock_(LocaleMutex()) {
    const char* old = std::setlocale(LC_NUMERIC, nullptr);
    old_ = old ? old : "C";
    std::setlocale(LC_NUMERIC, "C");
  }
  ~CNumericLocale() { std::setlocale(LC_NUMERIC, old_.c_str()); }

 private:
  std::lock_guard<std::mutex> lock_;
  std::string old_;
};

absl::Status ValidateTrainingSet(const std::vector<std::vector<float>>& features,
                                 const std::vector<int>& labels) {
  if (features.empty()) return absl::InvalidArgumentError("svm: no training samples");
  if (features.size() != labels.size()) {
    return absl::InvalidArgumentError(absl::StrCat("svm: ", features.size(), " samples but ",
                                                   labels.size(), " labels"));
  }
  const size_t dims = features[0].size();
  if (dims == 0) return absl::InvalidArgumentError("svm: zero-length feature vectors");
  bool pos = false, neg = false;
  for (size_t i = 0; i < features.size(); ++i) {
    if (features[i].size() != dims) {
      return absl::InvalidArgumentError(
          absl::StrCat("svm: sample ", i, " has ", features[i].size(), " features, expected ", dims));
    }
    for (float v : features[i]) {
      if (!std::isfinite(v)) {
        return absl::InvalidArgumentError(absl::StrCat("svm: sample ", i, " has a non-finite feature"));
      }
    }
    if (labels[i] == 1) {
      pos = true;
    } else if (labels[i] == -1) {
      neg = true;
    } else {
      return absl::InvalidArgumentError(
          absl::StrCat("svm: label of sample ", i, " is ", labels[i], ", expected +1 or -1"));
    }
  }
  if (!pos || !neg) return absl::InvalidArgumentError("svm: training needs both classes (+1 and -1)");
  return absl::OkStatus();
}

}  // namespace

// ---------------------------------------------------------------- scaling

namespace {

inline double MapLog1p(double v) { return std::log1p(std::max(v, 0.0)); }

constexpr int kQuantileIntervals = 32;  // 33 knots: the 0th, 1/32th, ..., 100th percentile

// x's place among nondecreasing knots, 0..knots.size() - 1: linear between
// neighbouring knots, the middle of a run of knots equal to x, clamped at
// the ends.
double QuantilePosition(const std::vector<double>& k, double x) {
  const auto lo = std::lower_bound(k.begin(), k.end(), x);
  const auto hi = std::upper_bound(lo, k.end(), x);
  const double n = static_cast<double>(k.size() - 1);
  if (lo != hi) return 0.5 * (static_cast<double>(lo - k.begin()) + static_cast<double>(hi - k.begin()) - 1);
  if (lo == k.begin()) return 0.0;
  if (lo == k.end()) return n;
  const size_t i = static_cast<size_t>(lo - k.begin()) - 1;
  return static_cast<double>(i) + (x - k[i]) / (k[i + 1] - k[i]);
}

}  // namespace

absl::StatusOr<FeatureScaling> FeatureScaling::Fit(const std::vector<std::vector<float>>& features,
                                                   const std::vector<ScaleMode>& modes) {
  if (features.empty()) return absl::InvalidArgumentError("scaling: no samples");
  const size_t dims = features[0].size();
  if (!modes.empty() && modes.size() != dims) {
    return absl::InvalidArgumentError(absl::StrCat("scaling: ", modes.size(),
                                                   " scale modes for ", dims, " features"));
  }
  FeatureScaling s;
  if (std::any_of(modes.begin(), modes.end(), [](ScaleMode m) { return m != ScaleMode::kMinMax; })) {
    s.modes_ = modes;
    s.knots_.resize(dims);
  }
  s.min_.assign(dims, std::numeric_limits<double>::infinity());
  s.max_.assign(dims, -std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < features.size(); ++i) {
    if (features[i].size() != dims) {
      return absl::InvalidArgumentError(absl::StrCat("scaling: sample ", i, " has ",
                                                     features[i].size(), " features, expected ", dims));
    }
    for (size_t j = 0; j < dims; ++j) {
      if (!std::isfinite(features[i][j])) {
        return absl::InvalidArgumentError(absl::StrCat("scaling: sample ", i, " feature ", j, " not finite"));
      }
      const double v = s.mode(j) == ScaleMode::kLog1p ? MapLog1p(features[i][j]) : features[i][j];
      s.min_[j] = std::min(s.min_[j], v);
      s.max_[j] = std::max(s.max_[j], v);
    }
  }
  for (size_t j = 0; j < dims; ++j) {
    if (s.mode(j) != ScaleMode::kQuantile) continue;
    std::vector<double> col(features.size());
    for (size_t i = 0; i < features.size(); ++i) col[i] = features[i][j];
    std::sort(col.begin(), col.end());
    std::vector<double>& k = s.knots_[j];
    k.resize(kQuantileIntervals + 1);
    for (int q = 0; q <= kQuantileIntervals; ++q) {
      k[q] = col[static_cast<size_t>(std::llround(static_cast<double>(q) * (col.size() - 1) /
                                                  kQuantileIntervals))];
    }
    // Quantile dimensions come out in [-1, 1] already; the min/max stage
    // is then the identity (or 0 for a constant dimension).
    s.min_[j] = -1.0;
    s.max_[j] = k.front() < k.back() ? 1.0 : -1.0;
  }
  return s;
}

double FeatureScaling::Map(size_t j, double x) const {
  switch (mode(j)) {
    case ScaleMode::kLog1p:
      return MapLog1p(x);
    case ScaleMode::kQuantile: {
      const std::vector<double>& k = knots_[j];
      return -1.0 + 2.0 * QuantilePosition(k, x) / static_cast<double>(k.size() - 1);
    }
    case ScaleMode::kMinMax:
      break;
  }
  return x;
}

void FeatureScaling::Apply(const float* x, double* out) const {
  const bool plain = modes_.empty();
  for (size_t j = 0; j < min_.size(); ++j) {
    const double range = max_[j] - min_[j];
    const double v = plain ? static_cast<double>(x[j]) : Map(j, x[j]);
    out[j] = range > 0 ? -1.0 + 2.0 * (v - min_[j]) / range : 0.0;
  }
}

absl::Status FeatureScaling::Save(const std::string& path) const {
  const bool v2 = !modes_.empty();
  std::string text = v2 ? "floorwatch-scale v2\n" : "floorwatch-scale v1\n";
  {
    CNumericLocale c_locale;
    absl::StrAppend(&text, min_.size(), "\n");
    for (size_t j = 0; j < min_.size(); ++j) {
      absl::StrAppendFormat(&text, "%.17g %.17g", min_[j], max_[j]);
      if (v2) absl::StrAppend(&text, " ", static_cast<int>(modes_[j]));
      if (mode(j) == ScaleMode::kQuantile) {
        absl::StrAppend(&text, " ", knots_[j].size());
        for (double k : knots_[j]) absl::StrAppendFormat(&text, " %.9g", k);
      }
      absl::StrAppend(&text, "\n");
    }
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return absl::InternalError(absl::StrCat(path, ": cannot open for writing"));
  out << text;
  out.close();
  if (!out) return absl::InternalError(absl::StrCat(path, ": write failed"));
  return absl::OkStatus();
}

absl::StatusOr<FeatureScaling> FeatureScaling::Load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat(path, ": cannot open scaling file"));
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::istringstream lines(buffer.str());
  lines.imbue(std::locale::classic());
  std::string magic1, magic2;
  lines >> magic1 >> magic2;
  if (magic1 != "floorwatch-scale" || (magic2 != "v1" && magic2 != "v2")) {
    return absl::DataLossError(absl::StrCat(path, ": not a floorwatch-scale v1 or v2 file"));
  }
  const bool v2 = magic2 == "v2";
  long dims = -1;
  lines >> dims;
  if (!lines || dims <= 0 || dims > 100000) {
    return absl::DataLossError(absl::StrCat(path, ": bad dimension count"));
  }
  FeatureScaling s;
  s.min_.resize(dims);
  s.max_.resize(dims);
  if (v2) {
    s.modes_.assign(dims, ScaleMode::kMinMax);
    s.knots_.resize(dims);
  }
  for (long j = 0; j < dims; ++j) {
    lines >> s.min_[j] >> s.max_[j];
    // max - min must be finite too: -1e308 1e308 scaled every value to -1.
    if (!lines || !std::isfinite(s.min_[j]) || !std::isfinite(s.max_[j]) || s.max_[j] < s.min_[j] ||
        !std::isfinite(s.max_[j] - s.min_[j])) {
      return absl::DataLossError(absl::StrCat(path, ": bad min/max on line ", j + 3));
    }
    if (!v2) continue;
    int mode = -1;
    lines >> mode;
    if (!lines || mode < 0 || mode > 2) {
      return absl::DataLossError(
          absl::StrCat(path, ": bad scale mode (0 min/max, 1 log1p, 2 quantile) on line ", j + 3));
    }
    s.modes_[j] = static_cast<ScaleMode>(mode);
    if (s.modes_[j] != ScaleMode::kQuantile) continue;
    long n = -1;
    lines >> n;
    if (!lines || n < 2 || n > 10000) {
      return absl::DataLossError(absl::StrCat(path, ": bad quantile knot count on line ", j + 3));
    }
    std::vector<double>& k = s.knots_[j];
    k.resize(n);
    for (long q = 0; q < n; ++q) {
      lines >> k[q];
      if (!lines || !std::isfinite(k[q]) || (q > 0 && k[q] < k[q - 1])) {
        return absl::DataLossError(absl::StrCat(path, ": bad quantile knots on line ", j + 3));
      }
    }
  }
  // More than the count says: which of the two is right cannot be told.
  lines >> std::ws;
  if (!lines.eof()) {
    return absl::DataLossError(absl::StrCat(path, ": more values than its ", dims, " dimensions after line ",
                                            dims + 2));
  }
  return s;
}

// ---------------------------------------------------------------- metrics

void CvMetrics::Finish() {
  const int total = tp + fp + fn + tn;
  accuracy = total > 0 ? static_cast<double>(tp + tn) / total : 0.0;
  precision = tp + fp > 0 ? static_cast<double>(tp) / (tp + fp) : 0.0;
  recall = tp + fn > 0 ? static_cast<double>(tp) / (tp + fn) : 0.0;
  const double b2 = 0.25;
  f05 = precision + recall > 0 ? (1 + b2) * precision * recall / (b2 * precision + recall) : 0.0;
}

CvMetrics ScoreDecisions(const std::vector<double>& decisions, const std::vector<int>& labels,
                         double threshold) {
  CvMetrics m;
  const size_t n = std::min(decisions.size(), labels.size());
  for (size_t i = 0; i < n; ++i) {
    const bool predicted = decisions[i] >= threshold;
    const bool actual = labels[i] == 1;
    if (predicted && actual) ++m.tp;
    else if (predicted) ++m.fp;
    else if (actual) ++m.fn;
    else ++m.tn;
  }
  m.Finish();
  return m;
}

// ---------------------------------------------------------------- classifier

struct SvmClassifier::Storage {
  std::vector<svm_node> nodes;
  std::vector<svm_node*> rows;
  std::vector<double> y;
};

SvmClassifier::SvmClassifier() = default;

SvmClassifier::~SvmClassifier() {
  if (model_ != nullptr) svm_free_and_destroy_model(&model_);
}

SvmClassifier::SvmClassifier(SvmClassifier&& o) noexcept
    : model_(o.model_),
      storage_(std::move(o.storage_)),
      scaling_(std::move(o.scaling_)),
      sign_(o.sign_),
      C_(o.C_),
      gamma_(o.gamma_) {
  dense_sv_ = std::move(o.dense_sv_);
  dense_coef_ = std::move(o.dense_coef_);
  sv_f_ = std::move(o.sv_f_);
  sv_norm_f_ = std::move(o.sv_norm_f_);
  coef_f_ = std::move(o.coef_f_);
  rho_ = o.rho_;
  o.model_ = nullptr;
}

SvmClassifier& SvmClassifier::operator=(SvmClassifier&& o) noexcept {
  if (this != &o) {
    if (model_ != nullptr) svm_free_and_destroy_model(&model_);
    model_ = o.model_;
    o.model_ = nullptr;
    storage_ = std::move(o.storage_);
    scaling_ = std::move(o.scaling_);
    sign_ = o.sign_;
    C_ = o.C_;
    gamma_ = o.gamma_;
    dense_sv_ = std::move(o.dense_sv_);
    dense_coef_ = std::move(o.dense_coef_);
    sv_f_ = std::move(o.sv_f_);
    sv_norm_f_ = std::move(o.sv_norm_f_);
    coef_f_ = std::move(o.coef_f_);
    rho_ = o.rho_;
  }
  return *this;
}

void SvmClassifier::BuildDense() {
  dense_sv_.clear();
  dense_coef_.clear();
  if (model_ == nullptr) return;
  const int dims = scaling_.dimensions();
  dense_sv_.assign(static_cast<size_t>(model_->l) * dims, 0.0);
  dense_coef_.assign(model_->l, 0.0);
  for (int i = 0; i < model_->l; ++i) {
    for (const svm_node* p = model_->SV[i]; p->index != -1; ++p) {
      if (p->index >= 1 && p->index <= dims) dense_sv_[static_cast<size_t>(i) * dims + p->index - 1] = p->value;
    }
    dense_coef_[i] = model_->sv_coef[0][i];
  }
  rho_ = model_->rho[0];
  sv_f_.assign(dense_sv_.begin(), dense_sv_.end());
  coef_f_.assign(dense_coef_.begin(), dense_coef_.end());
  sv_norm_f_.assign(model_->l, 0.0f);
  for (int i = 0; i < model_->l; ++i) {
    float s = 0;
    for (int j = 0; j < dims; ++j) s += sv_f_[static_cast<size_t>(i) * dims + j] * sv_f_[static_cast<size_t>(i) * dims + j];
    sv_norm_f_[i] = s;
  }
}

int SvmClassifier::num_support_vectors() const { return model_ ? model_->l : 0; }

absl::StatusOr<SvmClassifier> SvmClassifier::Train(const std::vector<std::vector<float>>& features,
                                                   const std::vector<int>& labels, double C,
                                                   double gamma,
                                                   const std::vector<ScaleMode>& modes) {
  SilenceLibsvmOnce();
  if (!(C > 0) || !std::isfinite(C)) return absl::InvalidArgumentError(absl::StrCat("svm: C must be > 0, got ", C));
  if (!(gamma > 0) || !std::isfinite(gamma)) {
    return absl::InvalidArgumentError(absl::StrCat("svm: gamma must be > 0, got ", gamma));
  }
  if (absl::Status s = ValidateTrainingSet(features, labels); !s.ok()) return s;
  auto scaling = FeatureScaling::Fit(features, modes);
  if (!scaling.ok()) return scaling.status();
  return Train(features, labels, C, gamma, *std::move(scaling));
}

absl::StatusOr<SvmClassifier> SvmClassifier::Train(const std::vector<std::vector<float>>& features,
                                                   const std::vector<int>& labels, double C,
                                                   double gamma, FeatureScaling fixed_scaling) {
  SilenceLibsvmOnce();
  if (!(C > 0) || !std::isfinite(C)) return absl::InvalidArgumentError(absl::StrCat("svm: C must be > 0, got ", C));
  if (!(gamma > 0) || !std::isfinite(gamma)) {
    return absl::InvalidArgumentError(absl::StrCat("svm: gamma must be > 0, got ", gamma));
  }
  if (absl::Status s = ValidateTrainingSet(features, labels); !s.ok()) return s;
  if (fixed_scaling.dimensions() != static_cast<int>(features[0].size())) {
    return absl::InvalidArgumentError(absl::StrCat("svm: a scaling of ", fixed_scaling.dimensions(),
                                                   " dimensions for ", features[0].size(),
                                                   " features"));
  }
  std::optional<FeatureScaling> scaling(std::move(fixed_scaling));

  const int dims = scaling->dimensions();
  auto storage = std::make_shared<Storage>();
  storage->nodes.resize(features.size() * (dims + 1));
  storage->rows.resize(features.size());
  storage->y.resize(features.size());
  std::vector<double> scaled(dims);
  for (size_t i = 0; i < features.size(); ++i) {
    scaling->Apply(features[i].data(), scaled.data());
    svm_node* row = &storage->nodes[i * (dims + 1)];
    for (int j = 0; j < dims; ++j) row[j] = svm_node{j + 1, scaled[j]};
    row[dims] = svm_node{-1, 0.0};
    storage->rows[i] = row;
    storage->y[i] = labels[i];
  }
  svm_problem prob;
  prob.l = static_cast<int>(features.size());
  prob.y = storage->y.data();
  prob.x = storage->rows.data();

  svm_parameter param{};
  param.svm_type = C_SVC;
  param.kernel_type = RBF;
  param.degree = 3;
  param.gamma = gamma;
  param.coef0 = 0;
  param.cache_size = 100;
  param.eps = 1e-3;
  param.C = C;
  param.nr_weight = 0;
  param.weight_label = nullptr;
  param.weight = nullptr;
  param.nu = 0.5;
  param.p = 0.1;
  param.shrinking = 1;
  param.probability = 0;
  if (const char* err = svm_check_parameter(&prob, &param)) {
    return absl::InvalidArgumentError(absl::StrCat("svm: ", err));
  }
  SvmClassifier out;
  out.model_ = svm_train(&prob, &param);
  if (out.model_ == nullptr) return absl::InternalError("svm: svm_train returned no model");
  out.storage_ = std::move(storage);
  out.scaling_ = *std::move(scaling);
  out.sign_ = (out.model_->label != nullptr && out.model_->label[0] == 1) ? 1.0 : -1.0;
  out.C_ = C;
  out.gamma_ = gamma;
  out.BuildDense();
  return out;
}

absl::StatusOr<SvmClassifier> SvmClassifier::Average(
    const std::vector<const SvmClassifier*>& members) {
  if (members.empty()) return absl::InvalidArgumentError("svm: no models to average");
  for (size_t k = 0; k < members.size(); ++k) {
    if (members[k] == nullptr || !members[k]->trained()) {
      return absl::InvalidArgumentError(absl::StrCat("svm: model ", k + 1, " to average is not trained"));
    }
    if (members[k]->gamma_ != members[0]->gamma_) {
      return absl::InvalidArgumentError(absl::StrCat("svm: the models to average differ in gamma (",
                                                     members[0]->gamma_, " and ", members[k]->gamma_,
                                                     ")"));
    }
    if (members[k]->scaling_ != members[0]->scaling_) {
      return absl::InvalidArgumentError(
          absl::StrCat("svm: model ", k + 1, " to average has another feature scaling"));
    }
  }
  const int dims = members[0]->scaling_.dimensions();
  const double share = 1.0 / static_cast<double>(members.size());
  // Support vectors by value (their scaled features), coefficients summed in
  // the +1-first sign convention.
  std::map<std::vector<double>, double> coef_of;
  std::vector<std::vector<double>> order;  // first-seen order, for a stable file
  double rho = 0.0;
  for (const SvmClassifier* m : members) {
    rho += m->sign_ * m->rho_ * share;
    for (size_t i = 0; i < m->dense_coef_.size(); ++i) {
      std::vector<double> sv(m->dense_sv_.begin() + static_cast<std::ptrdiff_t>(i * dims),
                             m->dense_sv_.begin() + static_cast<std::ptrdiff_t>((i + 1) * dims));
      auto [it, inserted] = coef_of.emplace(sv, 0.0);
      if (inserted) order.push_back(std::move(sv));
      it->second += m->sign_ * m->dense_coef_[i] * share;
    }
  }
  // libsvm lists the first label's support vectors first: +1 (positive
  // coefficients), then -1. A coefficient that cancelled to 0 is dropped.
  std::vector<const std::vector<double>*> pos, neg;
  for (const auto& sv : order) {
    const double c = coef_of[sv];
    if (c > 0) pos.push_back(&sv);
    if (c < 0) neg.push_back(&sv);
  }
  const int l = static_cast<int>(pos.size() + neg.size());
  auto storage = std::make_shared<Storage>();
  storage->nodes.resize(static_cast<size_t>(l) * (dims + 1));
  storage->rows.resize(l);
  // The model's arrays are malloc'ed: svm_free_and_destroy_model frees them
  // (but not the nodes, free_sv = 0, which `storage` owns).
  auto* model = static_cast<svm_model*>(std::calloc(1, sizeof(svm_model)));
  if (model == nullptr) return absl::ResourceExhaustedError("svm: out of memory averaging models");
  model->param = members[0]->model_->param;
  model->param.C = members[0]->C_;
  model->nr_class = 2;
  model->l = l;
  model->SV = static_cast<svm_node**>(std::malloc(sizeof(svm_node*) * std::max(l, 1)));
  model->sv_coef = static_cast<double**>(std::malloc(sizeof(double*)));
  model->sv_coef[0] = static_cast<double*>(std::malloc(sizeof(double) * std::max(l, 1)));
  model->rho = static_cast<double*>(std::malloc(sizeof(double)));
  model->rho[0] = rho;
  model->label = static_cast<int*>(std::malloc(sizeof(int) * 2));
  model->label[0] = 1;
  model->label[1] = -1;
  model->nSV = static_cast<int*>(std::malloc(sizeof(int) * 2));
  model->nSV[0] = static_cast<int>(pos.size());
  model->nSV[1] = static_cast<int>(neg.size());
  model->free_sv = 0;
  int i = 0;
  for (const auto* group : {&pos, &neg}) {
    for (const std::vector<double>* sv : *group) {
      svm_node* row = &storage->nodes[static_cast<size_t>(i) * (dims + 1)];
      for (int j = 0; j < dims; ++j) row[j] = svm_node{j + 1, (*sv)[j]};
      row[dims] = svm_node{-1, 0.0};
      storage->rows[i] = row;
      model->SV[i] = row;
      model->sv_coef[0][i] = coef_of[*sv];
      ++i;
    }
  }
  SvmClassifier out;
  out.model_ = model;
  out.storage_ = std::move(storage);
  out.scaling_ = members[0]->scaling_;
  out.sign_ = 1.0;
  out.C_ = members[0]->C_;
  for (const SvmClassifier* m : members) {
    if (m->C_ != out.C_) out.C_ = 0.0;
  }
  out.gamma_ = members[0]->gamma_;
  out.BuildDense();
  return out;
}

double SvmClassifier::DecisionValue(const float* x, int n) const {
  if (model_ == nullptr) return 0.0;
  const int dims = scaling_.dimensions();
  if (n != dims) {  // programmer error: wrong feature layout
    std::fprintf(stderr, "SvmClassifier: feature vector of %d for a model of %d\n", n, dims);
    std::abort();
  }
  constexpr int kStack = 64;
  svm_node stack_nodes[kStack + 1];
  double stack_scaled[kStack];
  std::vector<svm_node> heap_nodes;
  std::vector<double> heap_scaled;
  svm_node* nodes = stack_nodes;
  double* scaled = stack_scaled;
  if (dims > kStack) {
    heap_nodes.resize(dims + 1);
    heap_scaled.resize(dims);
    nodes = heap_nodes.data();
    scaled = heap_scaled.data();
  }
  scaling_.Apply(x, scaled);
  (void)nodes;
  // sum_i coef_i exp(-gamma |x - sv_i|^2) - rho, as libsvm's RBF C-SVC.
  const double g = model_->param.gamma;
  const size_t l = dense_coef_.size();
  const double* sv = dense_sv_.data();
  double sum = 0.0;
  for (size_t i = 0; i < l; ++i, sv += dims) {
    double d2 = 0.0;
    for (int j = 0; j < dims; ++j) {
      const double t = scaled[j] - sv[j];
      d2 += t * t;
    }
    sum += dense_coef_[i] * std::exp(-g * d2);
  }
  return sign_ * (sum - rho_);
}

double SvmClassifier::LibsvmDecisionValue(const std::vector<float>& x) const {
  if (model_ == nullptr) return 0.0;
  const int dims = scaling_.dimensions();
  std::vector<double> scaled(dims);
  std::vector<svm_node> nodes(dims + 1);
  scaling_.Apply(x.data(), scaled.data());
  for (int j = 0; j < dims; ++j) nodes[j] = svm_node{j + 1, scaled[j]};
  nodes[dims] = svm_node{-1, 0.0};
  double dec = 0.0;
  svm_predict_values(model_, nodes.data(), &dec);
  return sign_ * dec;
}

double SvmClassifier::DecisionValue(const std::vector<float>& x) const {
  return DecisionValue(x.data(), static_cast<int>(x.size()));
}

std::vector<double> SvmClassifier::DecisionValues(const std::vector<std::vector<float>>& features) const {
  std::vector<double> out(features.size(), 0.0);
  if (model_ == nullptr || features.empty()) return out;
  const int dims = scaling_.dimensions();
  const int l = static_cast<int>(coef_f_.size());
  if (l == 0) {  // no support vectors: the sum is empty
    std::fill(out.begin(), out.end(), -sign_ * rho_);
    return out;
  }
  using RowMat = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::Map<const RowMat> sv(sv_f_.data(), l, dims);
  const Eigen::Map<const Eigen::VectorXf> coef(coef_f_.data(), l);
  const float g = static_cast<float>(model_->param.gamma);
  // Samples are taken kBlock at a time and the support vectors kTile at a
  // time, so the kernel tile (32 x 256 floats, 32 KB) stays in L1/L2
  // between the product that makes it, the exp and the product with the
  // coefficients.
  constexpr int kBlock = 32;
  constexpr int kTile = 256;
  std::vector<double> scaled(dims);
  RowMat x(kBlock, dims);
  Eigen::VectorXf x_norm(kBlock);
  std::vector<float> k_buf(static_cast<size_t>(kBlock) * std::min(kTile, l));
  Eigen::VectorXf sums(kBlock);
  for (size_t start = 0; start < features.size(); start += kBlock) {
    const int m = static_cast<int>(std::min<size_t>(kBlock, features.size() - start));
    for (int r = 0; r < m; ++r) {
      const std::vector<float>& f = features[start + r];
      if (static_cast<int>(f.size()) != dims) {  // programmer error, as DecisionValue
        std::fprintf(stderr, "SvmClassifier: feature vector of %zu for a model of %d\n", f.size(), dims);
        std::abort();
      }
      scaling_.Apply(f.data(), scaled.data());
      for (int j = 0; j < dims; ++j) x(r, j) = static_cast<float>(scaled[j]);
      x_norm(r) = x.row(r).squaredNorm();
    }
    sums.head(m).setZero();
    for (int t0 = 0; t0 < l; t0 += kTile) {
      const int n = std::min(kTile, l - t0);
      Eigen::Map<RowMat> kt(k_buf.data(), m, n);
      kt.noalias() = x.topRows(m) * sv.middleRows(t0, n).transpose();
      // exp(-g max(0, |x|^2 + |s|^2 - 2 x.s)), a row at a time (rbf_kernel.h).
      for (int r = 0; r < m; ++r) {
        RbfFromDots(kt.row(r).data(), sv_norm_f_.data() + t0, n, x_norm(r), g);
      }
      sums.head(m).noalias() += kt * coef.segment(t0, n);
    }
    for (int r = 0; r < m; ++r) out[start + r] = sign_ * (static_cast<double>(sums(r)) - rho_);
  }
  return out;
}

absl::Status SvmClassifier::Save(const std::string& model_path, const std::string& scale_path) const {
  if (model_ == nullptr) return absl::FailedPreconditionError("svm: cannot save an untrained model");
  {
    CNumericLocale c_locale;
    if (svm_save_model(model_path.c_str(), model_) != 0) {
      return absl::InternalError(absl::StrCat(model_path, ": cannot write libsvm model"));
    }
  }
  return scaling_.Save(scale_path);
}

namespace {

// libsvm's reader trusts the file: a model cut short loads as a smaller
// model (wrong decisions, no error), and one cut inside its header reads
// past its buffers. So the file's shape is checked first: a header ending
// in "SV", `total_sv N` and the `nr_sv` counts summing to N, then exactly N
// support-vector lines (a coefficient and index:value pairs, increasing
// indices), each ended by a newline.
absl::Status CheckLibsvmFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat(path, ": cannot open libsvm model"));
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  auto bad = [&](const std::string& why) {
    return absl::DataLossError(absl::StrCat(path, ": not a complete libsvm model (", why, ")"));
  };
  std::istringstream lines(text);
  std::string line;
  long total_sv = -1, nr_sv_sum = -1;
  bool sv = false, have_gamma = false, have_rho = false, have_labels = false;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "SV") {
      sv = true;
      break;
    }
    if (key == "total_sv") {
      if (!(words >> total_sv) || total_sv < 1) return bad("bad total_sv");
    } else if (key == "nr_sv") {
      long a = 0, sum = 0;
      while (words >> a) sum += a;
      nr_sv_sum = sum;
    } else if (key == "nr_class") {
      // Before libsvm allocates for it: this detector's models have 2.
      long n = 0;
      if (!(words >> n) || n != 2) return bad("nr_class is not 2");
    } else if (key == "gamma") {
      double g = 0;
      if (!(words >> g) || !(g > 0) || !std::isfinite(g)) return bad("gamma is not a positive number");
      have_gamma = true;
    } else if (key == "rho") {
      // Read as text: a stream does not parse "nan".
      std::string v;
      words >> v;
      char* end = nullptr;
      const double rho = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !std::isfinite(rho)) return bad("rho is not one finite number");
      if (words >> v) return bad("more than one rho (a 2-class model has one)");
      have_rho = true;
    } else if (key == "label") {
      long a = 0, b = 0;
      if (!(words >> a >> b) || !((a == 1 && b == -1) || (a == -1 && b == 1))) {
        return bad("label is not 1 and -1");
      }
      have_labels = true;
    }
  }
  if (!sv) return bad("no SV section");
  if (total_sv < 1) return bad("no total_sv");
  if (!have_gamma) return bad("no gamma line");
  if (!have_rho) return bad("no rho line");
  if (!have_labels) return bad("no label line");
  if (nr_sv_sum < 0) return bad("no nr_sv line");
  if (nr_sv_sum != total_sv) return bad("nr_sv does not add up to total_sv");
  long count = 0;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    char* end = nullptr;
    const double coef = std::strtod(line.c_str(), &end);
    if (end == line.c_str()) return bad(absl::StrCat("support vector ", count + 1, " has no coefficient"));
    if (!std::isfinite(coef)) return bad(absl::StrCat("support vector ", count + 1, " has a coefficient that is not finite"));
    int last_index = 0;
    for (const char* p = end; *p != '\0';) {
      while (*p == ' ' || *p == '\t' || *p == '\r') ++p;
      if (*p == '\0') break;
      char* after = nullptr;
      const long index = std::strtol(p, &after, 10);
      if (after == p || *after != ':' || index <= last_index) {
        return bad(absl::StrCat("support vector ", count + 1, " is malformed"));
      }
      last_index = static_cast<int>(index);
      p = after + 1;
      const double value = std::strtod(p, &after);
      if (after == p) return bad(absl::StrCat("support vector ", count + 1, " is malformed"));
      if (!std::isfinite(value)) return bad(absl::StrCat("support vector ", count + 1, " has a value that is not finite"));
      p = after;
    }
    ++count;
  }
  if (count != total_sv) {
    return bad(absl::StrCat(count, " support vectors where total_sv says ", total_sv));
  }
  if (text.empty() || text.back() != '\n') return bad("the last line is cut off");
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<SvmClassifier> SvmClassifier::Load(const std::string& model_path,
                                                  const std::string& scale_path) {
  SilenceLibsvmOnce();
  {
    std::ifstream probe(model_path);
    if (!probe) return absl::NotFoundError(absl::StrCat(model_path, ": cannot open libsvm model"));
  }
  {
    CNumericLocale c_locale;
    FW_RETURN_IF_ERROR(CheckLibsvmFile(model_path));
  }
  auto scaling = FeatureScaling::Load(scale_path);
  if (!scaling.ok()) return scaling.status();
  SvmClassifier out;
  {
    CNumericLocale c_locale;
    out.model_ = svm_load_model(model_path.c_str());
  }
  if (out.model_ == nullptr) return absl::DataLossError(absl::StrCat(model_path, ": not a libsvm model"));
  const svm_model* m = out.model_;
  if (m->param.svm_type != C_SVC || m->param.kernel_type != RBF || m->nr_class != 2 ||
      m->label == nullptr) {
    return absl::FailedPreconditionError(
        absl::StrCat(model_path, ": expected a 2-class RBF C-SVC model"));
  }
  int max_index = 0;
  for (int i = 0; i < m->l; ++i) {
    for (const svm_node* p = m->SV[i]; p->index != -1; ++p) max_index = std::max(max_index, p->index);
  }
  if (max_index > scaling->dimensions()) {
    return absl::FailedPreconditionError(absl::StrCat(model_path, ": uses feature ", max_index,
                                                      " but ", scale_path, " has ",
                                                      scaling->dimensions()));
  }
  // A trained model of this size uses every feature it was trained on; one
  // that never uses the last features of its scaling is another model (a
  // cluster SVM copied over a patch SVM).
  constexpr int kManySupportVectors = 50;
  if (m->l >= kManySupportVectors && max_index < scaling->dimensions()) {
    return absl::FailedPreconditionError(absl::StrCat(
        model_path, ": its ", m->l, " support vectors use features 1..", max_index, " but ",
        scale_path, " scales ", scaling->dimensions(), ": the model and the scaling do not belong together"));
  }
  if (!(m->param.gamma > 0) || !std::isfinite(m->param.gamma)) {
    return absl::DataLossError(absl::StrCat(model_path, ": gamma ", m->param.gamma,
                                            " (an RBF model needs gamma > 0)"));
  }
  out.scaling_ = *std::move(scaling);
  out.sign_ = m->label[0] == 1 ? 1.0 : -1.0;
  out.C_ = m->param.C;  // not stored by libsvm (0 after load)
  out.gamma_ = m->param.gamma;
  out.BuildDense();
  return out;
}

// ---------------------------------------------------------------- CV

namespace {

// Trains on every fold but one and scores the held-out one, for each fold.
absl::StatusOr<CvMetrics> RunFolds(const std::vector<std::vector<float>>& features,
                                   const std::vector<int>& labels, const std::vector<int>& fold_of,
                                   int folds, double C, double gamma,
                                   const std::vector<ScaleMode>& modes) {
  CvMetrics total;
  for (int f = 0; f < folds; ++f) {
    std::vector<std::vector<float>> train_x, test_x;
    std::vector<int> train_y, test_y;
    for (size_t i = 0; i < labels.size(); ++i) {
      if (fold_of[i] == f) {
        test_x.push_back(features[i]);
        test_y.push_back(labels[i]);
      } else {
        train_x.push_back(features[i]);
        train_y.push_back(labels[i]);
      }
    }
    if (test_y.empty()) continue;
    auto model = SvmClassifier::Train(train_x, train_y, C, gamma, modes);
    if (!model.ok()) return model.status();
    const CvMetrics m = ScoreDecisions(model->DecisionValues(test_x), test_y);
    total.tp += m.tp;
    total.fp += m.fp;
    total.fn += m.fn;
    total.tn += m.tn;
  }
  total.Finish();
  return total;
}

}  // namespace

absl::StatusOr<CvMetrics> CrossValidate(const std::vector<std::vector<float>>& features,
                                        const std::vector<int>& labels, double C, double gamma,
                                        int folds, uint64_t seed,
                                        const std::vector<ScaleMode>& modes) {
  if (absl::Status s = ValidateTrainingSet(features, labels); !s.ok()) return s;
  if (folds < 2) return absl::InvalidArgumentError(absl::StrCat("cv: folds must be >= 2, got ", folds));
  std::vector<size_t> pos, neg;
  for (size_t i = 0; i < labels.size(); ++i) (labels[i] == 1 ? pos : neg).push_back(i);
  if (static_cast<int>(pos.size()) < folds || static_cast<int>(neg.size()) < folds) {
    return absl::InvalidArgumentError(absl::StrCat("cv: ", pos.size(), " positives and ", neg.size(),
                                                   " negatives cannot fill ", folds, " folds"));
  }
  std::mt19937_64 rng(seed);
  std::shuffle(pos.begin(), pos.end(), rng);
  std::shuffle(neg.begin(), neg.end(), rng);
  std::vector<int> fold_of(labels.size());
  for (size_t k = 0; k < pos.size(); ++k) fold_of[pos[k]] = static_cast<int>(k % folds);
  for (size_t k = 0; k < neg.size(); ++k) fold_of[neg[k]] = static_cast<int>(k % folds);
  return RunFolds(features, labels, fold_of, folds, C, gamma, modes);
}

absl::StatusOr<CvMetrics> CrossValidateGrouped(const std::vector<std::vector<float>>& features,
                                               const std::vector<int>& labels,
                                               const std::vector<int64_t>& groups, double C,
                                               double gamma, int folds, uint64_t seed,
                                               const std::vector<ScaleMode>& modes) {
  if (absl::Status s = ValidateTrainingSet(features, labels); !s.ok()) return s;
  if (folds < 2) return absl::InvalidArgumentError(absl::StrCat("cv: folds must be >= 2, got ", folds));
  if (groups.size() != labels.size()) {
    return absl::InvalidArgumentError(absl::StrCat("cv: ", groups.size(), " group ids for ",
                                                   labels.size(), " samples"));
  }
  std::map<int64_t, std::vector<size_t>> members;
  for (size_t i = 0; i < groups.size(); ++i) members[groups[i]].push_back(i);
  if (static_cast<int>(members.size()) < folds) {
    return absl::InvalidArgumentError(absl::StrCat("cv: ", members.size(),
                                                   " groups cannot fill ", folds, " folds"));
  }
  std::vector<const std::vector<size_t>*> order;
  for (const auto& [g, idx] : members) order.push_back(&idx);
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  std::stable_sort(order.begin(), order.end(),
                   [](const auto* a, const auto* b) { return a->size() > b->size(); });
  std::vector<size_t> fill(folds, 0);
  std::vector<int> fold_of(labels.size());
  for (const auto* idx : order) {
    const int f = static_cast<int>(std::min_element(fill.begin(), fill.end()) - fill.begin());
    fill[f] += idx->size();
    for (size_t i : *idx) fold_of[i] = f;
  }
  return RunFolds(features, labels, fold_of, folds, C, gamma, modes);
}

}  // namespace floorwatch
