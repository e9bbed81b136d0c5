#include "core/common/options_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace floorwatch
