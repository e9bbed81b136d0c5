#include "core/classify/svm.h"

#include <clocale>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/classify/model_set.h"
#include "core/features/feature_defs.h"

namespace floorwatch {
namespace {

class ScopedDir {
 public:
  ScopedDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "fw-svm-XXXXXX").string();
    path_ = ::mkdtemp(tmpl.data());
  }
  ~ScopedDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Two Gaussian blobs in `dims` dimensions, centred at +-2 on feature 0 (and
// with feature 1 on a very different scale, so scaling matters).
void MakeBlobs(int n, int dims, uint32_t seed, std::vector<std::vector<float>>* x,
               std::vector<int>* y) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, 0.5f);
  for (int i = 0; i < n; ++i) {
    const int label = i % 2 == 0 ? 1 : -1;
    std::vector<float> f(dims);
    for (int j = 0; j < dims; ++j) f[j] = noise(rng);
    f[0] += 2.0f * label;
    if (dims > 1) f[1] = 1000.0f * f[1];
    x->push_back(f);
    y->push_back(label);
  }
}

TEST(SvmClassifierTest, SeparatesToyBlobsWithPositiveMeaningClassPlusOne) {
  std::vector<std::vector<float>> x;
  std::vector<int> y;
  MakeBlobs(200, 4, 1, &x, &y);
  auto svm = SvmClassifier::Train(x, y, 62.5, 0.51);
  ASSERT_TRUE(svm.ok()) << svm.status();
  const CvMetrics m = ScoreDecisions(svm->DecisionValues(x), y);
  EXPECT_GE(m.accuracy, 0.98);
  EXPECT_GT(svm->DecisionValue({3.0f, 0.0f, 0.0f, 0.0f}), 0.0);
  EXPECT_LT(svm->DecisionValue({-3.0f, 0.0f, 0.0f, 0.0f}), 0.0);
}

TEST(SvmClassifierTest, DenseEvaluationEqualsLibsvm) {
  std::vector<std::vector<float>> x;
  std::vector<int> y;
  MakeBlobs(150, 6, 9, &x, &y);
  auto svm = SvmClassifier::Train(x, y, 62.5, 0.51);
  ASSERT_TRUE(svm.ok());
  for (size_t i = 0; i < x.size(); i += 5) {
    EXPECT_NEAR(svm->DecisionValue(x[i]), svm->LibsvmDecisionValue(x[i]), 1e-9);
  }
}

TEST(SvmClassifierTest, BatchedFloatEvaluationMatchesOneAtATime) {
  std::vector<std::vector<float>> x;
  std::vector<int> y;
  MakeBlobs(400, 16, 12, &x, &y);  // 16 features as the patch SVM
  for (const double C : {0.5, 62.5}) {
    auto trained = SvmClassifier::Train(x, y, C, 0.51);
    ASSERT_TRUE(trained.ok());
    // Through a move assignment, as models are held.
    std::optional<SvmClassifier> svm(std::in_place);
    *svm = std::move(*trained);
    // 77 samples: two full blocks of 32 and a partial one; also new points.
    std::vector<std::vector<float>> q(x.begin(), x.begin() + 70);
    std::mt19937 rng(3);
    std::normal_distribution<float> n(0.0f, 2.0f);
    for (int i = 0; i < 7; ++i) {
      std::vector<float> f(16);
      for (float& v : f) v = n(rng);
      q.push_back(f);
    }
    const std::vector<double> batch = svm->DecisionValues(q);
    ASSERT_EQ(batch.size(), q.size());
    for (size_t i = 0; i < q.size(); ++i) {
      const double one = svm->DecisionValue(q[i]);
      EXPECT_NEAR(one, svm->LibsvmDecisionValue(q[i]), 1e-9);
      EXPECT_NEAR(batch[i], one, 1e-3 * std::max(1.0, std::abs(one))) << "sample " << i << " C " << C;
      if (std::abs(one) > 1e-2) {
        EXPECT_EQ(batch[i] > 0, one > 0);
      }
    }
  }
  EXPECT_TRUE(SvmClassifier().DecisionValues({{1.0f}}).size() == 1);
}

TEST(SvmClassifierTest, SignDoesNotDependOnWhichLabelComesFirst) {
  std::vector<std::vector<float>> x;
  std::vector<int> y;
  MakeBlobs(100, 3, 2, &x, &y);
  // Put a negative first so libsvm stores label[0] = -1.
  std::swap(x[0], x[1]);
  std::swap(y[0], y[1]);
  ASSERT_EQ(y[0], -1);
  auto svm = SvmClassifier::Train(x, y, 10, 0.5);
  ASSERT_TRUE(svm.ok());
  EXPECT_GT(svm->DecisionValue({3.0f, 0.0f, 0.0f}), 0.0);
  EXPECT_LT(svm->DecisionValue({-3.0f, 0.0f, 0.0f}), 0.0);
  EXPECT_NEAR(svm->DecisionValue({1.0f, 0.0f, 0.0f}), svm->LibsvmDecisionValue({1.0f, 0.0f, 0.0f}), 1e-9);
}

TEST(SvmClassifierTest, SaveAndLoadGiveTheSameDecisionValuesUnderACommaLocale) {
  std::vector<std::vector<float>> x;
  std::vector<int> y;
  MakeBlobs(120, 5, 3, &x, &y);
  auto svm = SvmClassifier::Train(x, y, 62.5, 0.51);
  ASSERT_TRUE(svm.ok());
  ScopedDir dir;
  // A comma-decimal locale when one is installed; otherwise this still tests
  // the round trip.
  const char* had = std::setlocale(LC_NUMERIC, "de_DE.UTF-8");
  ASSERT_TRUE(svm->Save(dir.file("m.svm"), dir.file("m.scale")).ok());
  auto loaded = SvmClassifier::Load(dir.file("m.svm"), dir.file("m.scale"));
  std::setlocale(LC_NUMERIC, "C");
  (void)had;
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  EXPECT_EQ(loaded->dimensions(), 5);
  for (size_t i = 0; i < x.size(); i += 7) {
    EXPECT_NEAR(loaded->DecisionValue(x[i]), svm->DecisionValue(x[i]), 1e-6);  // libsvm writes SVs with 8 digits
  }
}

// Bagging: the averaged model's decision is the mean of its members', through
// every evaluation path and after a save and load; a support vector that two
// members share is stored once.
TEST(SvmClassifierTest, AverageOfModelsIsTheMeanOfTheirDecisionValues) {
  std::vector<std::vector<float>> x_all;
  std::vector<int> y_all;
  MakeBlobs(600, 5, 21, &x_all, &y_all);
  auto scaling = FeatureScaling::Fit(x_all);
  ASSERT_TRUE(scaling.ok());
  // Three overlapping draws (members share samples 100..299), one with a
  // negative first so that libsvm stores its labels the other way round.
  std::vector<std::vector<std::vector<float>>> xs(3);
  std::vector<std::vector<int>> ys(3);
  for (int i = 0; i < 300; ++i) {
    xs[0].push_back(x_all[i]);
    ys[0].push_back(y_all[i]);
    xs[1].push_back(x_all[i + 100]);
    ys[1].push_back(y_all[i + 100]);
    xs[2].push_back(x_all[i + 300]);
    ys[2].push_back(y_all[i + 300]);
  }
  std::swap(xs[2][0], xs[2][1]);
  std::swap(ys[2][0], ys[2][1]);
  ASSERT_EQ(ys[2][0], -1);
  std::vector<SvmClassifier> members;
  for (int k = 0; k < 3; ++k) {
    auto m = SvmClassifier::Train(xs[k], ys[k], 2.0, 0.5, *scaling);
    ASSERT_TRUE(m.ok()) << m.status();
    EXPECT_TRUE(m->scaling() == *scaling);
    members.push_back(*std::move(m));
  }
  auto avg = SvmClassifier::Average({&members[0], &members[1], &members[2]});
  ASSERT_TRUE(avg.ok()) << avg.status();
  const int sum_sv = members[0].num_support_vectors() + members[1].num_support_vectors() +
                     members[2].num_support_vectors();
  EXPECT_LT(avg->num_support_vectors(), sum_sv);  // members 0 and 1 share samples
  EXPECT_GT(avg->num_support_vectors(), sum_sv / 2);
  EXPECT_DOUBLE_EQ(avg->gamma(), 0.5);
  EXPECT_DOUBLE_EQ(avg->C(), 2.0);
  ScopedDir dir;
  ASSERT_TRUE(avg->Save(dir.file("bag.svm"), dir.file("bag.scale")).ok());
  auto loaded = SvmClassifier::Load(dir.file("bag.svm"), dir.file("bag.scale"));
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  EXPECT_EQ(loaded->num_support_vectors(), avg->num_support_vectors());
  const std::vector<double> batch = avg->DecisionValues(x_all);
  for (size_t i = 0; i < x_all.size(); i += 3) {
    const double mean = (members[0].DecisionValue(x_all[i]) + members[1].DecisionValue(x_all[i]) +
                         members[2].DecisionValue(x_all[i])) /
                        3.0;
    EXPECT_NEAR(avg->DecisionValue(x_all[i]), mean, 1e-9) << "sample " << i;
    EXPECT_NEAR(avg->LibsvmDecisionValue(x_all[i]), mean, 1e-9) << "sample " << i;
    EXPECT_NEAR(batch[i], mean, 1e-3 * std::max(1.0, std::abs(mean))) << "sample " << i;
    EXPECT_NEAR(loaded->DecisionValue(x_all[i]), mean, 1e-5) << "sample " << i;
  }
  // One member: the same model.
  auto one = SvmClassifier::Average({&members[2]});
  ASSERT_TRUE(one.ok());
  EXPECT_EQ(one->num_support_vectors(), members[2].num_support_vectors());
  EXPECT_NEAR(one->DecisionValue(x_all[7]), members[2].DecisionValue(x_all[7]), 1e-9);
}

TEST(SvmClassifierTest, AverageRefusesNoModelsAnUntrainedOneOrMismatchedGammaOrScaling) {
  std::vector<std::vector<float>> x;
  std::vector<int> y;
  MakeBlobs(100, 3, 4, &x, &y);
  auto scaling = FeatureScaling::Fit(x);
  ASSERT_TRUE(scaling.ok());
  auto a = SvmClassifier::Train(x, y, 1.0, 0.5, *scaling);
  auto b = SvmClassifier::Train(x, y, 1.0, 0.25, *scaling);
  // Its own scaling, fitted on half the samples: another mapping.
  const std::vector<std::vector<float>> half(x.begin(), x.begin() + 50);
  const std::vector<int> half_y(y.begin(), y.begin() + 50);
  auto c = SvmClassifier::Train(half, half_y, 1.0, 0.5);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  const SvmClassifier untrained;
  EXPECT_EQ(SvmClassifier::Average({}).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(SvmClassifier::Average({&*a, &untrained}).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(SvmClassifier::Average({&*a, nullptr}).status().code(),
            absl::StatusCode::kInvalidArgument);
  auto gamma = SvmClassifier::Average({&*a, &*b});
  EXPECT_EQ(gamma.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(gamma.status().message()), testing::HasSubstr("gamma"));
  auto scale = SvmClassifier::Average({&*a, &*c});
  EXPECT_EQ(scale.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(scale.status().message()), testing::HasSubstr("scaling"));
  // A scaling of other dimensions than the features is refused at training.
  auto other = FeatureScaling::Fit({{1.0f, 2.0f}, {3.0f, 4.0f}});
  ASSERT_TRUE(other.ok());
  EXPECT_EQ(SvmClassifier::Train(x, y, 1.0, 0.5, *other).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(SvmClassifierTest, ATruncatedOrMismatchedModelFileIsRefused) {
  std::vector<std::vector<float>> x;
  std::vector<int> y;
  MakeBlobs(400, 5, 4, &x, &y);
  auto svm = SvmClassifier::Train(x, y, 0.5, 2.0);  // a soft margin: many support vectors
  ASSERT_TRUE(svm.ok());
  ScopedDir dir;
  ASSERT_TRUE(svm->Save(dir.file("m.svm"), dir.file("m.scale")).ok());
  std::ifstream in(dir.file("m.svm"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(text.size(), 600u);
  // libsvm itself loads each of these as a smaller model, or reads past its
  // buffers on the header-only one.
  const size_t sv = text.find("SV\n") + 3;
  for (size_t cut : {text.size() - 1, text.size() / 2, sv, sv - 3, size_t{40}}) {
    std::ofstream(dir.file("cut.svm")) << text.substr(0, cut);
    auto loaded = SvmClassifier::Load(dir.file("cut.svm"), dir.file("m.scale"));
    EXPECT_EQ(loaded.status().code(), absl::StatusCode::kDataLoss) << cut;
    EXPECT_THAT(loaded.status().message(), ::testing::HasSubstr("cut.svm")) << cut;
  }
  // The whole file loads.
  EXPECT_TRUE(SvmClassifier::Load(dir.file("m.svm"), dir.file("m.scale")).ok());
  // A model of 5 features with the scaling of 7: another model's scaling.
  std::vector<std::vector<float>> x7;
  std::vector<int> y7;
  MakeBlobs(400, 7, 5, &x7, &y7);
  auto svm7 = SvmClassifier::Train(x7, y7, 0.5, 2.0);
  ASSERT_TRUE(svm7.ok());
  ASSERT_TRUE(svm7->Save(dir.file("m7.svm"), dir.file("m7.scale")).ok());
  auto mixed = SvmClassifier::Load(dir.file("m.svm"), dir.file("m7.scale"));
  EXPECT_EQ(mixed.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(mixed.status().message(), ::testing::HasSubstr("do not belong together"));
}

TEST(SvmClassifierTest, AModelFileWithoutAPositiveGammaIsRefused) {
  std::vector<std::vector<float>> x;
  std::vector<int> y;
  MakeBlobs(200, 4, 6, &x, &y);
  auto svm = SvmClassifier::Train(x, y, 0.5, 2.0);
  ASSERT_TRUE(svm.ok());
  ScopedDir dir;
  ASSERT_TRUE(svm->Save(dir.file("m.svm"), dir.file("m.scale")).ok());
  std::ifstream in(dir.file("m.svm"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find("gamma ");
  ASSERT_NE(at, std::string::npos);
  const size_t end = text.find('\n', at);
  // The kernel's exp is written for arguments <= 0 (rbf_kernel.h).
  for (const char* g : {"0", "-0.5", "inf", "nan"}) {
    std::ofstream(dir.file("g.svm")) << text.substr(0, at) << "gamma " << g << text.substr(end);
    auto loaded = SvmClassifier::Load(dir.file("g.svm"), dir.file("m.scale"));
    EXPECT_EQ(loaded.status().code(), absl::StatusCode::kDataLoss) << g;
    EXPECT_THAT(loaded.status().message(), ::testing::HasSubstr("gamma")) << g;
  }
}

TEST(SvmClassifierTest, AModelFileWithAMissingOrNonFiniteHeaderOrValueIsRefused) {
  // Once: no rho line crashed the dense copy; nr_class 100000 made libsvm
  // allocate unchecked; nan coefficients and values loaded and detected
  // nothing; labels 0 and 2 flipped the sign.
  std::vector<std::vector<float>> x;
  std::vector<int> y;
  MakeBlobs(200, 4, 6, &x, &y);
  auto svm = SvmClassifier::Train(x, y, 0.5, 2.0);
  ASSERT_TRUE(svm.ok());
  ScopedDir dir;
  ASSERT_TRUE(svm->Save(dir.file("m.svm"), dir.file("m.scale")).ok());
  std::ifstream in(dir.file("m.svm"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto line_of = [&](const std::string& key) {
    const size_t at = text.find("\n" + key + " ") + 1;
    return std::pair{at, text.find('\n', at) + 1};
  };
  auto without = [&](const std::string& key) {
    auto [at, end] = line_of(key);
    return text.substr(0, at) + text.substr(end);
  };
  auto with = [&](const std::string& key, const std::string& line) {
    auto [at, end] = line_of(key);
    return text.substr(0, at) + line + "\n" + text.substr(end);
  };
  const size_t sv = text.find("SV\n") + 3;
  const size_t first_space = text.find(' ', sv);
  struct Case {
    std::string name, file, says;
  };
  for (const Case& c : std::vector<Case>{
           {"no rho", without("rho"), "rho"},
           {"rho nan", with("rho", "rho nan"), "rho"},
           {"two rho", with("rho", "rho 0.1 0.2"), "rho"},
           {"no gamma", without("gamma"), "gamma"},
           {"nr_class 100000", with("nr_class", "nr_class 100000"), "nr_class"},
           {"labels 0 2", with("label", "label 0 2"), "label"},
           {"no nr_sv", without("nr_sv"), "nr_sv"},
           {"coefficient nan", text.substr(0, sv) + "nan" + text.substr(first_space), "coefficient"},
           {"value nan", text.substr(0, text.find(':', sv) + 1) + "nan" + text.substr(text.find(' ', text.find(':', sv))), "value"},
       }) {
    std::ofstream(dir.file("bad.svm")) << c.file;
    auto loaded = SvmClassifier::Load(dir.file("bad.svm"), dir.file("m.scale"));
    EXPECT_EQ(loaded.status().code(), absl::StatusCode::kDataLoss) << c.name << ": " << loaded.status();
    EXPECT_THAT(loaded.status().message(), ::testing::HasSubstr(c.says)) << c.name;
  }
  EXPECT_TRUE(SvmClassifier::Load(dir.file("m.svm"), dir.file("m.scale")).ok());
}

TEST(SvmClassifierTest, BatchedEvaluationOverSeveralSupportVectorTiles) {
  // Overlapping blobs and a soft margin: most samples become support
  // vectors, more than one 256-wide tile of DecisionValues and not a
  // multiple of it (nor of the 4 SSE lanes, for the scalar tail).
  std::vector<std::vector<float>> x;
  std::vector<int> y;
  std::mt19937 rng(21);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  for (int i = 0; i < 1400; ++i) {
    const int label = i % 2 == 0 ? 1 : -1;
    std::vector<float> f(16);
    for (float& v : f) v = noise(rng);
    f[0] += 0.4f * label;
    x.push_back(f);
    y.push_back(label);
  }
  auto svm = SvmClassifier::Train(x, y, 0.5, 0.51);
  ASSERT_TRUE(svm.ok());
  const int l = svm->num_support_vectors();
  ASSERT_GT(l, 2 * 256) << "the test needs several tiles";
  const std::vector<std::vector<float>> q(x.begin(), x.begin() + 75);
  const std::vector<double> batch = svm->DecisionValues(q);
  for (size_t i = 0; i < q.size(); ++i) {
    const double one = svm->DecisionValue(q[i]);
    EXPECT_NEAR(batch[i], one, 1e-3 * std::max(1.0, std::abs(one))) << "sample " << i << " of l " << l;
  }
  // A non-finite feature gives a NaN decision (never positive), whether the
  // support vectors end in whole SSE lanes or in the scalar tail.
  std::vector<std::vector<float>> bad = {q[0], q[1]};
  bad[1][3] = NAN;
  const std::vector<double> d = svm->DecisionValues(bad);
  EXPECT_NEAR(d[0], svm->DecisionValue(q[0]), 1e-3);
  EXPECT_TRUE(std::isnan(d[1])) << d[1];
}

TEST(SvmClassifierTest, RejectsBadTrainingInput) {
  std::vector<std::vector<float>> x = {{1, 2}, {3, 4}};
  EXPECT_EQ(SvmClassifier::Train(x, {1, 1}, 1, 1).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(SvmClassifier::Train(x, {1, 0}, 1, 1).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(SvmClassifier::Train(x, {1, -1}, 0, 1).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(SvmClassifier::Train({{1, 2}, {3}}, {1, -1}, 1, 1).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(SvmClassifier::Train({{1, NAN}, {3, 4}}, {1, -1}, 1, 1).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(SvmClassifierTest, LoadReportsMissingAndCorruptFiles) {
  ScopedDir dir;
  EXPECT_EQ(SvmClassifier::Load(dir.file("none.svm"), dir.file("none.scale")).status().code(),
            absl::StatusCode::kNotFound);
  std::ofstream(dir.file("bad.svm")) << "garbage\n";
  std::ofstream(dir.file("bad.scale")) << "floorwatch-scale v1\n2\n0 1\n0 1\n";
  EXPECT_EQ(SvmClassifier::Load(dir.file("bad.svm"), dir.file("bad.scale")).status().code(),
            absl::StatusCode::kDataLoss);
}

TEST(FeatureScalingTest, MapsTrainingRangeToMinusOneOne) {
  auto s = FeatureScaling::Fit({{0.0f, 5.0f}, {10.0f, 5.0f}, {5.0f, 5.0f}});
  ASSERT_TRUE(s.ok());
  double out[2];
  const float a[2] = {0.0f, 5.0f};
  s->Apply(a, out);
  EXPECT_DOUBLE_EQ(out[0], -1.0);
  EXPECT_DOUBLE_EQ(out[1], 0.0);  // constant dimension
  const float b[2] = {7.5f, 9.0f};
  s->Apply(b, out);
  EXPECT_DOUBLE_EQ(out[0], 0.5);
}

TEST(FeatureScalingTest, Log1pDimensionsAreMappedBeforeTheMinMax) {
  // Dimension 0 a count from 0 to e^3 - 1, dimension 1 plain.
  const float top = static_cast<float>(std::exp(3.0) - 1.0);
  auto s = FeatureScaling::Fit({{0.0f, 0.0f}, {top, 10.0f}}, {ScaleMode::kLog1p, ScaleMode::kMinMax});
  ASSERT_TRUE(s.ok()) << s.status();
  ASSERT_EQ(s->modes(), (std::vector<ScaleMode>{ScaleMode::kLog1p, ScaleMode::kMinMax}));
  EXPECT_DOUBLE_EQ(s->min()[0], 0.0);
  EXPECT_NEAR(s->max()[0], 3.0, 1e-6);
  double out[2];
  const float mid[2] = {static_cast<float>(std::exp(1.5) - 1.0), 5.0f};
  s->Apply(mid, out);
  EXPECT_NEAR(out[0], 0.0, 1e-6);  // log1p puts e^1.5 - 1 half-way, not near -1
  EXPECT_DOUBLE_EQ(out[1], 0.0);
  const float negative[2] = {-4.0f, 0.0f};  // a count cannot be negative: read as 0
  s->Apply(negative, out);
  EXPECT_DOUBLE_EQ(out[0], -1.0);
  // Flags of the wrong size, and no flag set (plain min/max, written as v1).
  EXPECT_EQ(FeatureScaling::Fit({{0.0f, 0.0f}}, {ScaleMode::kLog1p}).status().code(),
            absl::StatusCode::kInvalidArgument);
  auto plain = FeatureScaling::Fit({{0.0f, 0.0f}, {1.0f, 1.0f}}, {ScaleMode::kMinMax, ScaleMode::kMinMax});
  ASSERT_TRUE(plain.ok());
  EXPECT_TRUE(plain->modes().empty());
}

TEST(FeatureScalingTest, Log1pScalingIsSavedAsVersion2AndPlainAsVersion1) {
  ScopedDir dir;
  auto logged = FeatureScaling::Fit({{0.0f, 1.0f}, {100.0f, 2.0f}}, {ScaleMode::kLog1p, ScaleMode::kMinMax});
  ASSERT_TRUE(logged.ok());
  ASSERT_TRUE(logged->Save(dir.file("v2.scale")).ok());
  std::ifstream in(dir.file("v2.scale"));
  std::string magic, version;
  in >> magic >> version;
  EXPECT_EQ(version, "v2");
  auto back = FeatureScaling::Load(dir.file("v2.scale"));
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->modes(), logged->modes());
  const float x[2] = {7.0f, 1.5f};
  double a[2], b[2];
  logged->Apply(x, a);
  back->Apply(x, b);
  EXPECT_DOUBLE_EQ(a[0], b[0]);
  EXPECT_DOUBLE_EQ(a[1], b[1]);

  auto plain = FeatureScaling::Fit({{0.0f, 1.0f}, {100.0f, 2.0f}});
  ASSERT_TRUE(plain.ok());
  ASSERT_TRUE(plain->Save(dir.file("v1.scale")).ok());
  std::ifstream in1(dir.file("v1.scale"));
  in1 >> magic >> version;
  EXPECT_EQ(version, "v1");

  // A v2 file whose flag is not 0 or 1, or is missing: DATA_LOSS naming the file.
  std::ofstream(dir.file("bad2.scale")) << "floorwatch-scale v2\n2\n0 1 1\n0 1 3\n";
  auto bad = FeatureScaling::Load(dir.file("bad2.scale"));
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kDataLoss);
  EXPECT_THAT(bad.status().message(), ::testing::HasSubstr("scale mode"));
  // Quantile knots that decrease, or fewer than the count says.
  std::ofstream(dir.file("knots.scale")) << "floorwatch-scale v2\n1\n-1 1 2 3 0 2 1\n";
  EXPECT_THAT(FeatureScaling::Load(dir.file("knots.scale")).status().message(),
              ::testing::HasSubstr("quantile knots"));
  std::ofstream(dir.file("few.scale")) << "floorwatch-scale v2\n1\n-1 1 2 3 0 2\n";
  EXPECT_EQ(FeatureScaling::Load(dir.file("few.scale")).status().code(),
            absl::StatusCode::kDataLoss);
  std::ofstream(dir.file("short2.scale")) << "floorwatch-scale v2\n1\n0 1\n";
  EXPECT_EQ(FeatureScaling::Load(dir.file("short2.scale")).status().code(),
            absl::StatusCode::kDataLoss);
  std::ofstream(dir.file("v3.scale")) << "floorwatch-scale v3\n1\n0 1\n";
  EXPECT_EQ(FeatureScaling::Load(dir.file("v3.scale")).status().code(),
            absl::StatusCode::kDataLoss);
}

TEST(FeatureScalingTest, ARangeThatOverflowsOrValuesBeyondTheCountAreRefused) {
  ScopedDir dir;
  // max - min = inf: every value scaled to -1, the SVM saw one constant.
  std::ofstream(dir.file("huge.scale")) << "floorwatch-scale v1\n1\n-1e308 1e308\n";
  EXPECT_EQ(FeatureScaling::Load(dir.file("huge.scale")).status().code(), absl::StatusCode::kDataLoss);
  // A line more than the count: one of the two is wrong.
  std::ofstream(dir.file("long.scale")) << "floorwatch-scale v1\n1\n0 1\n0 2\n";
  auto s = FeatureScaling::Load(dir.file("long.scale"));
  EXPECT_EQ(s.status().code(), absl::StatusCode::kDataLoss);
  EXPECT_THAT(s.status().message(), ::testing::HasSubstr("more values"));
  std::ofstream(dir.file("ok.scale")) << "floorwatch-scale v1\n1\n0 1\n\n";  // a trailing blank line is fine
  EXPECT_TRUE(FeatureScaling::Load(dir.file("ok.scale")).ok());
}

TEST(FeatureScalingTest, QuantileDimensionsSpreadTheSamplesEvenlyWhateverTheirTails) {
  // 0..99 and one far outlier: min/max would put every ordinary sample
  // within 0.02 of -1; the quantiles spread them over [-1, 1].
  std::vector<std::vector<float>> x;
  for (int i = 0; i < 100; ++i) x.push_back({static_cast<float>(i), 3.0f});
  x.push_back({10000.0f, 3.0f});
  auto s = FeatureScaling::Fit(x, {ScaleMode::kQuantile, ScaleMode::kQuantile});
  ASSERT_TRUE(s.ok()) << s.status();
  double out[2];
  const float mid[2] = {50.0f, 3.0f};
  s->Apply(mid, out);
  EXPECT_NEAR(out[0], 0.0, 0.05);
  EXPECT_DOUBLE_EQ(out[1], 0.0);  // a constant dimension, as with min/max
  const float low[2] = {-5.0f, 3.0f}, high[2] = {1e6f, 3.0f};
  s->Apply(low, out);
  EXPECT_DOUBLE_EQ(out[0], -1.0);  // clamped beyond the training range
  s->Apply(high, out);
  EXPECT_DOUBLE_EQ(out[0], 1.0);
  // Monotonic between knots.
  double prev = -2;
  for (float v = 0; v < 100; v += 0.5f) {
    const float p[2] = {v, 3.0f};
    s->Apply(p, out);
    EXPECT_GE(out[0], prev);
    prev = out[0];
  }
  // A value many samples share maps to the middle of its run of knots.
  std::vector<std::vector<float>> ties;
  for (int i = 0; i < 50; ++i) ties.push_back({0.0f});
  for (int i = 0; i < 50; ++i) ties.push_back({static_cast<float>(i + 1)});
  auto t = FeatureScaling::Fit(ties, {ScaleMode::kQuantile});
  ASSERT_TRUE(t.ok());
  const float zero = 0.0f;
  t->Apply(&zero, out);
  EXPECT_NEAR(out[0], -0.5, 0.05);  // half the samples are 0: the middle of [-1, 0]
  // Saved as v2 with its knots, and read back the same.
  ScopedDir dir;
  ASSERT_TRUE(s->Save(dir.file("q.scale")).ok());
  auto back = FeatureScaling::Load(dir.file("q.scale"));
  ASSERT_TRUE(back.ok()) << back.status();
  for (float v : {-3.0f, 0.0f, 17.25f, 63.0f, 99.0f, 5000.0f}) {
    const float p[2] = {v, 3.0f};
    double a[2], b[2];
    s->Apply(p, a);
    back->Apply(p, b);
    EXPECT_NEAR(a[0], b[0], 1e-7) << v;
    EXPECT_DOUBLE_EQ(a[1], b[1]);
  }
}

TEST(SvmClassifierTest, AModelTrainedWithLog1pCountsTakesRawCountsAfterSaveAndLoad) {
  // Positives have few counts (1-9), negatives many (10-400); after log1p a
  // small gamma separates them, and the loaded model must map raw inputs
  // the same way.
  std::vector<std::vector<float>> x;
  std::vector<int> y;
  std::mt19937 rng(7);
  for (int i = 0; i < 200; ++i) {
    const bool pos = i % 2 == 0;
    std::uniform_real_distribution<float> count(pos ? 1.0f : 10.0f, pos ? 9.0f : 400.0f);
    std::normal_distribution<float> other(0.0f, 1.0f);
    x.push_back({count(rng), other(rng)});
    y.push_back(pos ? 1 : -1);
  }
  auto svm = SvmClassifier::Train(x, y, 8.0, 1.0, {ScaleMode::kLog1p, ScaleMode::kMinMax});
  ASSERT_TRUE(svm.ok()) << svm.status();
  EXPECT_EQ(svm->scaling().modes(), (std::vector<ScaleMode>{ScaleMode::kLog1p, ScaleMode::kMinMax}));
  EXPECT_GT(svm->DecisionValue({3.0f, 0.0f}), 0.0);
  EXPECT_LT(svm->DecisionValue({60.0f, 0.0f}), 0.0);
  ScopedDir dir;
  ASSERT_TRUE(svm->Save(dir.file("m.svm"), dir.file("m.scale")).ok());
  auto loaded = SvmClassifier::Load(dir.file("m.svm"), dir.file("m.scale"));
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  for (size_t i = 0; i < x.size(); i += 9) {
    EXPECT_NEAR(loaded->DecisionValue(x[i]), svm->DecisionValue(x[i]), 1e-6);
  }
  // Cross-validation passes the flags to every fold's model.
  auto cv = CrossValidate(x, y, 8.0, 1.0, 5, 1, {ScaleMode::kLog1p, ScaleMode::kMinMax});
  ASSERT_TRUE(cv.ok()) << cv.status();
  EXPECT_GT(cv->accuracy, 0.95);
}

TEST(CrossValidateTest, IsReproducibleBySeedAndScoresSeparableDataHigh) {
  std::vector<std::vector<float>> x;
  std::vector<int> y;
  MakeBlobs(200, 3, 4, &x, &y);
  auto a = CrossValidate(x, y, 10, 0.5, 10, 7);
  auto b = CrossValidate(x, y, 10, 0.5, 10, 7);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->tp, b->tp);
  EXPECT_EQ(a->fp, b->fp);
  EXPECT_EQ(a->tp + a->fp + a->fn + a->tn, 200);
  EXPECT_GE(a->accuracy, 0.95);
  EXPECT_GE(a->f05, 0.95);
  EXPECT_FALSE(CrossValidate(x, y, 10, 0.5, 1, 7).ok());
}

TEST(CrossValidateGroupedTest, KeepsEachGroupInOneFoldAndRejectsTooFewGroups) {
  std::vector<std::vector<float>> x;
  std::vector<int> y;
  MakeBlobs(200, 3, 4, &x, &y);
  std::vector<int64_t> groups;
  for (size_t i = 0; i < y.size(); ++i) groups.push_back(static_cast<int64_t>(i / 10));  // 20 groups
  auto a = CrossValidateGrouped(x, y, groups, 10, 0.5, 10, 7);
  auto b = CrossValidateGrouped(x, y, groups, 10, 0.5, 10, 7);
  ASSERT_TRUE(a.ok() && b.ok()) << a.status();
  EXPECT_EQ(a->tp, b->tp);
  EXPECT_EQ(a->tp + a->fp + a->fn + a->tn, 200);  // every sample scored once
  EXPECT_GE(a->accuracy, 0.95);
  std::vector<int64_t> few(y.size());
  for (size_t i = 0; i < y.size(); ++i) few[i] = static_cast<int64_t>(i % 3);
  auto c = CrossValidateGrouped(x, y, few, 10, 0.5, 10, 7);
  EXPECT_EQ(c.status().code(), absl::StatusCode::kInvalidArgument);
  std::vector<int64_t> short_groups(5, 0);
  EXPECT_EQ(CrossValidateGrouped(x, y, short_groups, 10, 0.5, 10, 7).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(CvMetricsTest, FHalfOnHandComputedCounts) {
  CvMetrics m;
  m.tp = 6;
  m.fp = 2;
  m.fn = 4;
  m.tn = 8;
  m.Finish();
  EXPECT_DOUBLE_EQ(m.accuracy, 0.7);
  EXPECT_DOUBLE_EQ(m.precision, 0.75);
  EXPECT_DOUBLE_EQ(m.recall, 0.6);
  // 1.25 * 0.75 * 0.6 / (0.25 * 0.75 + 0.6)
  EXPECT_NEAR(m.f05, 0.5625 / 0.7875, 1e-12);
}

TEST(ModelSetTest, SavesAndLoadsBothModelsAndMetadata) {
  std::vector<std::vector<float>> px, cx;
  std::vector<int> py, cy;
  MakeBlobs(60, kPatchFeatureCount, 5, &px, &py);
  MakeBlobs(60, kClusterFeatureCount, 6, &cx, &cy);
  ModelSet set;
  set.patch = std::make_shared<SvmClassifier>(*SvmClassifier::Train(px, py, 62.5, 0.51));
  set.cluster = std::make_shared<SvmClassifier>(*SvmClassifier::Train(cx, cy, 312.5, 2.25e-3));
  set.metadata_yaml = "command: test\ncluster_threshold: 0.25\n";
  ScopedDir dir;
  ASSERT_TRUE(SaveModelSet(set, dir.path()).ok());
  auto loaded = LoadModelSet(dir.path());
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  EXPECT_TRUE(loaded->has_patch());
  EXPECT_TRUE(loaded->has_cluster());
  EXPECT_EQ(loaded->feature_version, kFeatureVersion);
  ASSERT_TRUE(loaded->cluster_threshold.has_value());
  EXPECT_DOUBLE_EQ(*loaded->cluster_threshold, 0.25);
  EXPECT_NEAR(loaded->patch->DecisionValue(px[3]), set.patch->DecisionValue(px[3]), 1e-6);  // libsvm writes SVs with 8 digits
  EXPECT_FALSE(loaded->detector_options.has_classifier());  // none recorded: the paper's
}

TEST(ModelSetTest, AThresholdThatIsNotANumberInPlusMinus100IsRefused) {
  std::vector<std::vector<float>> px;
  std::vector<int> py;
  MakeBlobs(60, kPatchFeatureCount, 5, &px, &py);
  ModelSet set;
  set.patch = std::make_shared<SvmClassifier>(*SvmClassifier::Train(px, py, 62.5, 0.51));
  for (const char* meta : {"cluster_threshold: .nan\n", "patch_threshold: .inf\n", "cluster_threshold: 1e300\n"}) {
    set.metadata_yaml = meta;
    ScopedDir dir;
    ASSERT_TRUE(SaveModelSet(set, dir.path()).ok());
    auto loaded = LoadModelSet(dir.path());
    EXPECT_EQ(loaded.status().code(), absl::StatusCode::kDataLoss) << meta;
    EXPECT_THAT(loaded.status().message(), ::testing::HasSubstr("threshold")) << meta;
  }
}

TEST(ModelSetTest, MetadataThatIsAFolderEmptyNotAMappingOrHasAKeyTwiceIsRefused) {
  // Once each loaded as "no metadata": the models ran without the detector
  // options they were trained with, their feature version unchecked; of a
  // key given twice, yaml-cpp's lookup took the first.
  std::vector<std::vector<float>> px;
  std::vector<int> py;
  MakeBlobs(60, kPatchFeatureCount, 5, &px, &py);
  ModelSet set;
  set.patch = std::make_shared<SvmClassifier>(*SvmClassifier::Train(px, py, 62.5, 0.51));
  for (const std::string& meta : {std::string(""), std::string("- 1\n- 2\n"), std::string("just text\n"),
                                  std::string("feature_version: 1\nfeature_version: 7\n"), std::string("folder")}) {
    ScopedDir dir;
    ASSERT_TRUE(SaveModelSet(set, dir.path()).ok());
    const std::string path = dir.path() + "/metadata.yaml";
    std::filesystem::remove(path);
    if (meta == "folder") {
      std::filesystem::create_directory(path);
    } else {
      std::ofstream(path) << meta;
    }
    auto loaded = LoadModelSet(dir.path());
    EXPECT_EQ(loaded.status().code(), absl::StatusCode::kDataLoss) << meta;
    EXPECT_THAT(loaded.status().message(), ::testing::HasSubstr("metadata.yaml")) << meta;
  }
}

TEST(ModelSetTest, AMetadataValueOfTheWrongTypeNamesItsKey) {
  std::vector<std::vector<float>> px;
  std::vector<int> py;
  MakeBlobs(60, kPatchFeatureCount, 5, &px, &py);
  ModelSet set;
  set.patch = std::make_shared<SvmClassifier>(*SvmClassifier::Train(px, py, 62.5, 0.51));
  set.metadata_yaml = "feature_version: one\n";
  ScopedDir dir;
  ASSERT_TRUE(SaveModelSet(set, dir.path()).ok());
  auto loaded = LoadModelSet(dir.path());
  EXPECT_EQ(loaded.status().code(), absl::StatusCode::kDataLoss);
  EXPECT_THAT(loaded.status().message(), ::testing::HasSubstr("feature_version (an integer)"));
}

TEST(ModelSetTest, LoadsTheDetectorOptionsTheModelsWereTrainedWith) {
  std::vector<std::vector<float>> px;
  std::vector<int> py;
  MakeBlobs(40, kPatchFeatureCount, 9, &px, &py);
  ModelSet set;
  set.patch = std::make_shared<SvmClassifier>(*SvmClassifier::Train(px, py, 1, 0.1));
  // As `floorwatch train --config` writes it: only the fields set.
  set.metadata_yaml =
      "detector: {\"classifier\": {\"min_positive_neighbours\": 3}, "
      "\"supervoxels\": {\"seed_resolution_m\": 0.1}}\n";
  ScopedDir dir;
  ASSERT_TRUE(SaveModelSet(set, dir.path()).ok());
  auto loaded = LoadModelSet(dir.path());
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  const v1::DetectorOptions& d = loaded->detector_options;
  ASSERT_TRUE(d.classifier().has_min_positive_neighbours());
  EXPECT_EQ(d.classifier().min_positive_neighbours(), 3);
  EXPECT_FALSE(d.classifier().has_neighbour_radius_m());
  EXPECT_DOUBLE_EQ(d.supervoxels().seed_resolution_m(), 0.1);
  EXPECT_FALSE(d.has_preprocess());

  // A key this build does not know: the models need options it cannot
  // apply, so they are refused rather than run with the wrong pipeline.
  std::ofstream(dir.file("metadata.yaml")) << "detector: {classifier: {min_positive_neighbors: 3}}\n";
  const auto refused = LoadModelSet(dir.path());
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(std::string(refused.status().message()), ::testing::HasSubstr("min_positive_neighbors"));
  // A wrong type is refused too.
  std::ofstream(dir.file("metadata.yaml")) << "detector: {classifier: {min_positive_neighbours: many}}\n";
  EXPECT_EQ(LoadModelSet(dir.path()).status().code(), absl::StatusCode::kFailedPrecondition);
}

TEST(ModelSetTest, LoadsWithoutClusterModelAndRefusesOtherFeatureVersions) {
  std::vector<std::vector<float>> px;
  std::vector<int> py;
  MakeBlobs(40, kPatchFeatureCount, 8, &px, &py);
  ModelSet set;
  set.patch = std::make_shared<SvmClassifier>(*SvmClassifier::Train(px, py, 1, 0.1));
  ScopedDir dir;
  ASSERT_TRUE(SaveModelSet(set, dir.path()).ok());
  auto loaded = LoadModelSet(dir.path());
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  EXPECT_FALSE(loaded->has_cluster());

  std::filesystem::remove(dir.file("metadata.yaml"));
  const auto no_meta = LoadModelSet(dir.path());
  EXPECT_EQ(no_meta.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(std::string(no_meta.status().message()), ::testing::HasSubstr("metadata.yaml: missing"));
  std::ofstream(dir.file("metadata.yaml")) << "feature_version: " << kFeatureVersion + 1 << "\n";
  EXPECT_EQ(LoadModelSet(dir.path()).status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(LoadModelSet(dir.file("nope")).status().code(), absl::StatusCode::kNotFound);
}

TEST(ModelSetTest, ClusterSvmDimensionsMustMatchTheHeightFeatureOption) {
  std::vector<std::vector<float>> px, c9, c15;
  std::vector<int> py, y9, y15;
  MakeBlobs(40, kPatchFeatureCount, 3, &px, &py);
  MakeBlobs(40, kClusterFeatureCount, 4, &c9, &y9);
  MakeBlobs(40, kClusterFeatureCountWithHeights, 5, &c15, &y15);
  ModelSet set;
  set.patch = std::make_shared<SvmClassifier>(*SvmClassifier::Train(px, py, 1, 0.1));
  set.cluster = std::make_shared<SvmClassifier>(*SvmClassifier::Train(c15, y15, 1, 0.1));
  set.metadata_yaml = "detector: {\"classifier\": {\"cluster_height_features\": true}}\n";
  ScopedDir dir;
  ASSERT_TRUE(SaveModelSet(set, dir.path()).ok());
  auto loaded = LoadModelSet(dir.path());
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  EXPECT_EQ(loaded->cluster->dimensions(), kClusterFeatureCountWithHeights);
  EXPECT_TRUE(loaded->detector_options.classifier().cluster_height_features());

  // 15-feature cluster SVM, metadata without the option: refused, saying why.
  std::ofstream(dir.file("metadata.yaml")) << "feature_version: " << kFeatureVersion << "\n";
  auto refused = LoadModelSet(dir.path());
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(std::string(refused.status().message()), ::testing::HasSubstr("cluster_height_features"));

  // A 9-feature cluster SVM with the option set: refused too.
  set.cluster = std::make_shared<SvmClassifier>(*SvmClassifier::Train(c9, y9, 1, 0.1));
  ScopedDir dir9;
  ASSERT_TRUE(SaveModelSet(set, dir9.path()).ok());
  EXPECT_EQ(LoadModelSet(dir9.path()).status().code(), absl::StatusCode::kFailedPrecondition);
}


TEST(ModelSetTest, ClusterSvmDimensionsMustMatchTheContextFeatureOption) {
  std::vector<std::vector<float>> px, c12, c18;
  std::vector<int> py, y12, y18;
  MakeBlobs(40, kPatchFeatureCount, 3, &px, &py);
  MakeBlobs(40, ClusterFeatureCount(false, true), 4, &c12, &y12);
  MakeBlobs(40, ClusterFeatureCount(true, true), 5, &c18, &y18);
  ModelSet set;
  set.patch = std::make_shared<SvmClassifier>(*SvmClassifier::Train(px, py, 1, 0.1));
  set.cluster = std::make_shared<SvmClassifier>(*SvmClassifier::Train(c12, y12, 1, 0.1));
  set.metadata_yaml = "detector: {\"classifier\": {\"cluster_context_features\": true}}\n";
  ScopedDir dir;
  ASSERT_TRUE(SaveModelSet(set, dir.path()).ok());
  auto loaded = LoadModelSet(dir.path());
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  EXPECT_EQ(loaded->cluster->dimensions(), 12);

  // 18 = heights and context: needs both options.
  set.cluster = std::make_shared<SvmClassifier>(*SvmClassifier::Train(c18, y18, 1, 0.1));
  ScopedDir dir18;
  ASSERT_TRUE(SaveModelSet(set, dir18.path()).ok());
  auto refused = LoadModelSet(dir18.path());
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(std::string(refused.status().message()), ::testing::HasSubstr("cluster_context_features"));
  set.metadata_yaml =
      "detector: {\"classifier\": {\"cluster_context_features\": true, \"cluster_height_features\": true}}\n";
  ScopedDir both;
  ASSERT_TRUE(SaveModelSet(set, both.path()).ok());
  EXPECT_TRUE(LoadModelSet(both.path()).ok());
}

TEST(ModelSetTest, PatchSvmDimensionsMustMatchThePatchContextOption) {
  std::vector<std::vector<float>> p16, p21, c9;
  std::vector<int> y16, y21, y9;
  MakeBlobs(40, kPatchFeatureCount, 3, &p16, &y16);
  MakeBlobs(40, PatchFeatureCount(true), 4, &p21, &y21);
  MakeBlobs(40, kClusterFeatureCount, 5, &c9, &y9);
  ModelSet set;
  set.patch = std::make_shared<SvmClassifier>(*SvmClassifier::Train(p21, y21, 1, 0.1));
  set.cluster = std::make_shared<SvmClassifier>(*SvmClassifier::Train(c9, y9, 1, 0.1));
  set.metadata_yaml = "detector: {\"classifier\": {\"patch_context_features\": true}}\n";
  ScopedDir dir;
  ASSERT_TRUE(SaveModelSet(set, dir.path()).ok());
  auto loaded = LoadModelSet(dir.path());
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  EXPECT_EQ(loaded->patch->dimensions(), 21);

  // 21 features, metadata without the option: refused, naming it.
  std::ofstream(dir.file("metadata.yaml")) << "feature_version: " << kFeatureVersion << "\n";
  auto refused = LoadModelSet(dir.path());
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(std::string(refused.status().message()), ::testing::HasSubstr("patch_context_features"));

  // Table I's 16 with the option set: refused too.
  set.patch = std::make_shared<SvmClassifier>(*SvmClassifier::Train(p16, y16, 1, 0.1));
  ScopedDir dir16;
  ASSERT_TRUE(SaveModelSet(set, dir16.path()).ok());
  EXPECT_EQ(LoadModelSet(dir16.path()).status().code(), absl::StatusCode::kFailedPrecondition);
}

}  // namespace
TEST(ModelSetTest, RangeFeatureSizesMustMatchTheOptions) {
  std::vector<std::vector<float>> p17, c10;
  std::vector<int> y17, y10;
  MakeBlobs(40, PatchFeatureCount(false, true), 3, &p17, &y17);
  MakeBlobs(40, ClusterFeatureCount(false, false, true), 5, &c10, &y10);
  ModelSet set;
  set.patch = std::make_shared<SvmClassifier>(*SvmClassifier::Train(p17, y17, 1, 0.1));
  set.cluster = std::make_shared<SvmClassifier>(*SvmClassifier::Train(c10, y10, 1, 0.1));
  set.metadata_yaml =
      "detector: {\"classifier\": {\"patch_range_feature\": true, \"cluster_range_feature\": true}}\n";
  ScopedDir dir;
  ASSERT_TRUE(SaveModelSet(set, dir.path()).ok());
  auto loaded = LoadModelSet(dir.path());
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  EXPECT_EQ(loaded->patch->dimensions(), 17);
  EXPECT_EQ(loaded->cluster->dimensions(), 10);

  // The cluster option missing: the 10-feature cluster SVM is refused, naming it.
  std::ofstream(dir.file("metadata.yaml"))
      << "feature_version: " << kFeatureVersion << "\n"
      << "detector: {\"classifier\": {\"patch_range_feature\": true}}\n";
  auto refused = LoadModelSet(dir.path());
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(std::string(refused.status().message()), ::testing::HasSubstr("cluster_range_feature"));

  // The patch option missing: the 17-feature patch SVM is refused.
  std::ofstream(dir.file("metadata.yaml")) << "feature_version: " << kFeatureVersion << "\n";
  auto refused_patch = LoadModelSet(dir.path());
  EXPECT_EQ(refused_patch.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(std::string(refused_patch.status().message()), ::testing::HasSubstr("patch_range_feature"));
}

TEST(FeatureDefsTest, EveryFeatureSetHasItsOwnSize) {
  for (int dims = 0; dims < 40; ++dims) {
    PatchFeatureSet p;
    if (PatchFeatureSetOf(dims, &p)) {
      EXPECT_EQ(PatchFeatureCount(p.context, p.range), dims);
    }
    for (bool cut : {false, true}) {
      for (bool spread : {false, true}) {
        ClusterFeatureSet c;
        if (ClusterFeatureSetOf(dims, cut, spread, &c)) {
          EXPECT_EQ(c.cut, cut);
          EXPECT_EQ(c.spread, spread);
          EXPECT_EQ(ClusterFeatureCount(c.heights, c.context, c.range, c.cut, c.spread), dims);
        }
      }
    }
  }
  int patch_sets = 0, cluster_sets = 0, cut_sets = 0;
  PatchFeatureSet p;
  ClusterFeatureSet c;
  for (int dims = 0; dims < 40; ++dims) {
    patch_sets += PatchFeatureSetOf(dims, &p);
    cluster_sets += ClusterFeatureSetOf(dims, false, &c);
    cut_sets += ClusterFeatureSetOf(dims, true, &c);
  }
  EXPECT_EQ(patch_sets, 4);    // no two sets share a size
  EXPECT_EQ(cluster_sets, 8);  // ... once it is known whether the cut is in
  EXPECT_EQ(cut_sets, 8);
  // Which is why the metadata must say: 12 is the context set and the range
  // with the cut.
  ASSERT_TRUE(ClusterFeatureSetOf(12, false, &c));
  EXPECT_TRUE(c.context);
  EXPECT_FALSE(c.range);
  ASSERT_TRUE(ClusterFeatureSetOf(12, true, &c));
  EXPECT_FALSE(c.context);
  EXPECT_TRUE(c.range);
  EXPECT_FALSE(ClusterFeatureSetOf(9, true, &c));
  // And 16 is the height profile and the range, or the spread.
  ASSERT_TRUE(ClusterFeatureSetOf(16, false, false, &c));
  EXPECT_TRUE(c.heights && c.range && !c.spread);
  ASSERT_TRUE(ClusterFeatureSetOf(16, false, true, &c));
  EXPECT_TRUE(!c.heights && !c.range && c.spread);
  int spread_sets = 0;
  for (int dims = 0; dims < 50; ++dims) spread_sets += ClusterFeatureSetOf(dims, true, true, &c);
  EXPECT_EQ(spread_sets, 8);
}

TEST(ModelSetTest, CutFeatureSizeMustMatchTheOptions) {
  std::vector<std::vector<float>> p16, c11;
  std::vector<int> y16, y11;
  MakeBlobs(40, kPatchFeatureCount, 3, &p16, &y16);
  MakeBlobs(40, ClusterFeatureCount(false, false, false, true), 5, &c11, &y11);
  ModelSet set;
  set.patch = std::make_shared<SvmClassifier>(*SvmClassifier::Train(p16, y16, 1, 0.1));
  set.cluster = std::make_shared<SvmClassifier>(*SvmClassifier::Train(c11, y11, 1, 0.1));
  set.metadata_yaml = "detector: {\"classifier\": {\"cluster_cut_features\": true}}\n";
  ScopedDir dir;
  ASSERT_TRUE(SaveModelSet(set, dir.path()).ok());
  auto loaded = LoadModelSet(dir.path());
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  EXPECT_EQ(loaded->cluster->dimensions(), 11);
  EXPECT_TRUE(loaded->detector_options.classifier().cluster_cut_features());

  // Without the option an 11-feature cluster SVM is no set: refused, naming it.
  std::ofstream(dir.file("metadata.yaml")) << "feature_version: " << kFeatureVersion << "\n";
  auto refused = LoadModelSet(dir.path());
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(std::string(refused.status().message()), ::testing::HasSubstr("cluster_cut_features: false"));

  // The option on a 9-feature cluster SVM is refused too.
  std::vector<std::vector<float>> c9;
  std::vector<int> y9;
  MakeBlobs(40, kClusterFeatureCount, 5, &c9, &y9);
  set.cluster = std::make_shared<SvmClassifier>(*SvmClassifier::Train(c9, y9, 1, 0.1));
  ScopedDir nine;
  ASSERT_TRUE(SaveModelSet(set, nine.path()).ok());
  auto refused_nine = LoadModelSet(nine.path());
  EXPECT_EQ(refused_nine.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(std::string(refused_nine.status().message()), ::testing::HasSubstr("cluster_cut_features: true"));
}

TEST(ModelSetTest, SpreadFeatureSizeMustMatchTheOptions) {
  std::vector<std::vector<float>> p16, c16;
  std::vector<int> y16, yc;
  MakeBlobs(40, kPatchFeatureCount, 3, &p16, &y16);
  MakeBlobs(40, ClusterFeatureCount(false, false, false, false, true), 5, &c16, &yc);
  ModelSet set;
  set.patch = std::make_shared<SvmClassifier>(*SvmClassifier::Train(p16, y16, 1, 0.1));
  set.cluster = std::make_shared<SvmClassifier>(*SvmClassifier::Train(c16, yc, 1, 0.1));
  set.metadata_yaml = "detector: {\"classifier\": {\"cluster_spread_features\": true}}\n";
  ScopedDir dir;
  ASSERT_TRUE(SaveModelSet(set, dir.path()).ok());
  auto loaded = LoadModelSet(dir.path());
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  EXPECT_EQ(loaded->cluster->dimensions(), 16);
  EXPECT_TRUE(loaded->detector_options.classifier().cluster_spread_features());

  // The same 16 without the option are the heights and the range: the
  // metadata must say so, else refused, naming the spread.
  std::ofstream(dir.file("metadata.yaml")) << "feature_version: " << kFeatureVersion << "\n";
  auto refused = LoadModelSet(dir.path());
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(std::string(refused.status().message()),
              ::testing::HasSubstr("cluster_spread_features: false"));

  // The option on a 9-feature cluster SVM is refused too.
  std::vector<std::vector<float>> c9;
  std::vector<int> y9;
  MakeBlobs(40, kClusterFeatureCount, 5, &c9, &y9);
  set.cluster = std::make_shared<SvmClassifier>(*SvmClassifier::Train(c9, y9, 1, 0.1));
  ScopedDir nine;
  ASSERT_TRUE(SaveModelSet(set, nine.path()).ok());
  auto refused_nine = LoadModelSet(nine.path());
  EXPECT_EQ(refused_nine.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(std::string(refused_nine.status().message()),
              ::testing::HasSubstr("cluster_spread_features: true"));
}

}  // namespace floorwatch
