#include "core/common/options_io.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include "floorwatch/v1/options.pb.h"

namespace floorwatch {
namespace {

TEST(OptionsTest, DefaultsAreThePapersValues) {
  v1::DetectorOptions o;
  EXPECT_DOUBLE_EQ(o.preprocess().max_height_m(), 0.66);
  EXPECT_DOUBLE_EQ(o.preprocess().floor_split_m(), 3.0);
  EXPECT_EQ(o.preprocess().outlier_mean_k(), 50);
  EXPECT_DOUBLE_EQ(o.preprocess().outlier_stddev_mul(), 0.3);
  EXPECT_DOUBLE_EQ(o.supervoxels().voxel_resolution_m(), 0.06);
  EXPECT_DOUBLE_EQ(o.supervoxels().seed_resolution_m(), 0.12);
  EXPECT_DOUBLE_EQ(o.supervoxels().normal_importance(), 4.0);
  EXPECT_EQ(o.classifier().min_positive_neighbours(), 5);
  EXPECT_DOUBLE_EQ(o.classifier().neighbour_radius_m(), 0.5);
  EXPECT_DOUBLE_EQ(o.classifier().cluster_tolerance_m(), 1.0);
  EXPECT_DOUBLE_EQ(o.baseline().cluster_tolerance_m(), 0.10);
  v1::FusionOptions f;
  EXPECT_DOUBLE_EQ(f.linkage_distance_m(), 1.0);
  EXPECT_DOUBLE_EQ(f.max_age_s(), 60.0);
  EXPECT_DOUBLE_EQ(f.min_frequency_hz(), 1.0);
  EXPECT_EQ(f.min_detections(), 5);
  EXPECT_DOUBLE_EQ(f.validation_period_s(), 10.0);
  EXPECT_DOUBLE_EQ(v1::MapVerificationOptions().occupied_threshold(), 0.30);
}

TEST(OptionsTest, YamlOverridesOnlyWhatItNames) {
  v1::DetectorOptions o;
  const auto s = MergeOptionsFromYaml(
      "preprocess:\n  max_height_m: 0.5\nclassifier: {min_positive_neighbours: 3}\n", &o, "t.yaml");
  ASSERT_TRUE(s.ok()) << s;
  EXPECT_DOUBLE_EQ(o.preprocess().max_height_m(), 0.5);
  EXPECT_DOUBLE_EQ(o.preprocess().floor_split_m(), 3.0);
  EXPECT_EQ(o.classifier().min_positive_neighbours(), 3);
}

TEST(OptionsTest, FillDefaultsSetsWhatIsUnsetAndKeepsWhatIsSet) {
  v1::DetectorOptions o;
  o.mutable_preprocess()->set_max_height_m(0.5);
  ASSERT_FALSE(o.preprocess().has_floor_split_m());
  FillDefaults(&o);
  EXPECT_TRUE(o.preprocess().has_floor_split_m());
  EXPECT_DOUBLE_EQ(o.preprocess().floor_split_m(), 3.0);
  EXPECT_DOUBLE_EQ(o.preprocess().max_height_m(), 0.5);  // set: kept
  EXPECT_TRUE(o.classifier().has_min_positive_neighbours());
  EXPECT_EQ(o.classifier().min_positive_neighbours(), 5);
}

TEST(OptionsTest, OptionsToJsonPrintsEveryDefaultAndReadsBackTheSame) {
  // Unset proto2 fields are printed with their declared defaults (the JSON
  // printer alone prints none of them), and the output is an options file
  // the loader takes back as the same message.
  v1::DetectorOptions o;
  o.mutable_classifier()->set_min_positive_neighbours(3);
  const std::string json = OptionsToJson(o);
  EXPECT_THAT(json, testing::HasSubstr("\"floor_split_m\": 3"));
  EXPECT_THAT(json, testing::HasSubstr("\"max_height_m\": 0.66"));
  EXPECT_THAT(json, testing::HasSubstr("\"min_positive_neighbours\": 3"));
  v1::DetectorOptions back;
  ASSERT_TRUE(MergeOptionsFromYaml(json, &back, "printed.json").ok()) << json;
  v1::DetectorOptions full = o;
  FillDefaults(&full);
  EXPECT_EQ(back.SerializeAsString(), full.SerializeAsString());
  EXPECT_EQ(OptionsToJson(back), json);
  // The input is not changed.
  EXPECT_FALSE(o.preprocess().has_floor_split_m());
}

TEST(OptionsTest, UnknownKeyIsAnError) {
  v1::DetectorOptions o;
  const auto s = MergeOptionsFromYaml("preprocess:\n  max_heigth_m: 0.5\n", &o, "t.yaml");
  ASSERT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), ::testing::HasSubstr("t.yaml"));
  EXPECT_DOUBLE_EQ(o.preprocess().max_height_m(), 0.66);  // untouched
}

TEST(OptionsTest, AKeyGivenTwiceIsAnError) {
  v1::DetectorOptions o;
  const auto s = MergeOptionsFromYaml(
      "classifier:\n  min_positive_neighbours: 3\n  min_positive_neighbours: 5\n", &o, "t.yaml");
  ASSERT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), ::testing::HasSubstr("t.yaml:3"));
  EXPECT_THAT(s.message(), ::testing::HasSubstr("min_positive_neighbours"));
}

// Found by tests/fuzz: complex keys (YAML's `? key : value` with a
// mapping or a list as the key) threw out of the duplicate-key check and
// the JSON conversion.
TEST(OptionsTest, AKeyThatIsAMappingOrAListIsAnErrorNotACrash) {
  v1::DetectorOptions o;
  for (const char* text : {"? {? {a: 1} : 2} : 3\n", "classifier:\n  ? [1, 2]\n  : 3\n",
                           "? {a: 1}\n: 2\n? {a: 1}\n: 3\n"}) {
    const auto s = MergeOptionsFromYaml(text, &o, "t.yaml");
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << text;
    EXPECT_THAT(s.message(), ::testing::HasSubstr("t.yaml")) << text;
  }
  const YAML::Node twice = YAML::Load("? {a: 1}\n: 2\n? {a: 1}\n: 3\n");
  const auto s = CheckYamlKeysUnique(twice, "t.yaml");
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), ::testing::HasSubstr("t.yaml:1: a key must be a plain name"));
  // Keys nested in keys 40 deep: refused at the first, not named by their
  // JSON (whose escaping doubled with each level: the fuzzer's timeout).
  std::string deep = "x";
  for (int i = 0; i < 40; ++i) deep += " ? -";
  const auto d = MergeOptionsFromYaml(deep + "\n", &o, "t.yaml");
  EXPECT_EQ(d.code(), absl::StatusCode::kInvalidArgument);
}

TEST(OptionsTest, WrongTypeAndBadSyntaxAreErrors) {
  v1::DetectorOptions o;
  EXPECT_EQ(MergeOptionsFromYaml("preprocess: {outlier_mean_k: many}\n", &o).code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(MergeOptionsFromYaml("preprocess: [1, 2\n", &o).code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(MergeOptionsFromYaml("- 1\n- 2\n", &o).code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(MergeOptionsFromYamlFile("/nonexistent.yaml", &o).code(), absl::StatusCode::kNotFound);
}

TEST(OptionsTest, EmptyDocumentChangesNothing) {
  v1::DetectorOptions o;
  EXPECT_TRUE(MergeOptionsFromYaml("", &o).ok());
  EXPECT_DOUBLE_EQ(o.preprocess().max_height_m(), 0.66);
}

TEST(OptionsTest, AliasesThatExpandWithoutEndAreRefusedNotWalked) {
  // 12 lines whose aliases expand to 10^12 values: walked, a hang.
  std::string laughs = "a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int i = 1; i < 12; ++i) {
    laughs += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int j = 0; j < 10; ++j) laughs += (j ? ", *a" : "*a") + std::to_string(i - 1);
    laughs += "]\n";
  }
  v1::DetectorOptions o;
  const auto s = MergeOptionsFromYaml(laughs, &o, "t.yaml");
  ASSERT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), ::testing::HasSubstr("t.yaml"));
  EXPECT_THAT(s.message(), ::testing::HasSubstr("values"));
  // The check the dataset readers use on their own documents is bounded too.
  EXPECT_EQ(CheckYamlKeysUnique(YAML::Load(laughs), "t.yaml").code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(OptionsTest, AnAliasInsideItsOwnAnchorIsAnErrorNotAStackOverflow) {
  v1::DetectorOptions o;
  const auto s = MergeOptionsFromYaml("preprocess: &x [*x]\n", &o, "t.yaml");
  ASSERT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), ::testing::HasSubstr("nested deeper"));
  const auto t = MergeOptionsFromYaml("a: &x {b: *x}\n", &o, "t.yaml");
  EXPECT_EQ(t.code(), absl::StatusCode::kInvalidArgument);
}

TEST(OptionsTest, DeepNestingIsNamedAsSuch) {
  v1::DetectorOptions o;
  const auto s =
      MergeOptionsFromYaml("a: " + std::string(5000, '[') + std::string(5000, ']') + "\n", &o, "t.yaml");
  ASSERT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), ::testing::HasSubstr("nested"));
  EXPECT_THAT(s.message(), ::testing::Not(::testing::HasSubstr("bad file")));
  // Aliases used properly still work.
  v1::FusionOptions f;
  ASSERT_TRUE(MergeOptionsFromYaml("max_age_s: &t 30\nclear_after_s: *t\n", &f).ok());
  EXPECT_DOUBLE_EQ(f.clear_after_s(), 30);
}

TEST(OptionsTest, AFolderOrAnEndlessFileIsNotAnEmptyOptionsFile) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "options_io_dir";
  std::filesystem::create_directories(dir);
  v1::DetectorOptions o;
  const auto s = MergeOptionsFromYamlFile(dir.string(), &o);
  ASSERT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), ::testing::HasSubstr("folder"));
  EXPECT_THAT(s.message(), ::testing::HasSubstr(dir.string()));
  const auto z = MergeOptionsFromYamlFile("/dev/zero", &o);
  ASSERT_EQ(z.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(z.message(), ::testing::HasSubstr("MiB"));
  const std::string file = (dir / "ok.yaml").string();
  std::ofstream(file) << "preprocess: {max_height_m: 0.5}\n";
  ASSERT_TRUE(MergeOptionsFromYamlFile(file, &o).ok());
  EXPECT_DOUBLE_EQ(o.preprocess().max_height_m(), 0.5);
}

}  // namespace
}  // namespace floorwatch
