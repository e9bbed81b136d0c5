#include "core/detect/detector.h"

#include <filesystem>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "core/features/cluster_features.h"
#include "core/features/feature_defs.h"
#include "core/io/sequence.h"
#include "tests/core/detect/synthetic_scene.h"

namespace floorwatch {
namespace {

using testing::AddLyingPerson;
using testing::LevelCamera;
using testing::RenderFrame;
using testing::Scene;

bool HasDiagnostic(const DetectionResult& r) { return !r.diagnostics.empty(); }

// Patch/cluster training samples from synthetic frames, as the training
// code does it: patches by majority label, clusters by containing a person.
void CollectSamples(DetectorInterface* det, const Frame& f, std::vector<std::vector<float>>* x,
                    std::vector<int>* y) {
  DetectRequest req;
  req.keep_features = true;
  auto r = det->Detect(f, req);
  ASSERT_TRUE(r.ok()) << r.status();
  for (size_t i = 0; i < r->patches.size(); ++i) {
    x->push_back(r->patch_features[i]);
    y->push_back(r->patches[i].label != 0 && r->patches[i].label_fraction > 0.5f ? 1 : -1);
  }
}

// A ModelSet with only a patch SVM (as training has it when it collects the
// cluster SVM's samples), trained on the patches the bare detector makes of
// `frames`; `positives` gets the number of positive patch samples. Call as
// ASSERT_NO_FATAL_FAILURE(TrainPatchSvm(...)).
void TrainPatchSvm(const std::vector<Frame>& frames, ModelSet* models, double c = 62.5,
                   double gamma = 0.51, int* positives = nullptr) {
  auto bare = CreateSupervoxelDetector({}, {});
  std::vector<std::vector<float>> px;
  std::vector<int> py;
  for (const Frame& f : frames) {
    ASSERT_NO_FATAL_FAILURE(CollectSamples(bare.get(), f, &px, &py));
  }
  if (positives != nullptr) *positives = static_cast<int>(std::count(py.begin(), py.end(), 1));
  auto patch = SvmClassifier::Train(px, py, c, gamma);
  ASSERT_TRUE(patch.ok()) << patch.status();
  models->patch = std::make_shared<SvmClassifier>(*std::move(patch));
}

std::vector<Frame> TrainingFrames() {
  std::vector<Frame> frames;
  for (int k = 0; k < 4; ++k) {
    Scene s;
    AddLyingPerson(&s, 2.0 + 0.4 * k, -0.3 + 0.2 * k, 1);
    s.boxes.push_back({{1.6, 0.9, 0}, {2.1, 1.4, 0.45}, 0});         // a box
    s.boxes.push_back({{3.0 - 0.2 * k, -1.6, 0}, {3.1 - 0.2 * k, -1.5, 0.66}, 0});  // a leg
    s.boxes.push_back({{2.6, 1.2, 0.40}, {3.4, 1.9, 0.45}, 0});      // a table top
    frames.push_back(RenderFrame(s, LevelCamera(1.16)));
  }
  return frames;
}

TEST(DetectorRobustnessTest, OptionsOutOfRangeAreInvalidArgumentNamingTheOption) {
  EXPECT_TRUE(ValidateDetectorOptions(v1::DetectorOptions()).ok());
  struct Case {
    const char* name;
    std::function<void(v1::DetectorOptions*)> set;
  };
  const std::vector<Case> cases = {
      // Once an abort in PCL's octree, and an uncaught bad_alloc.
      {"supervoxels.voxel_resolution_m", [](auto* o) { o->mutable_supervoxels()->set_voxel_resolution_m(1e-9); }},
      {"preprocess.outlier_window_radius_px", [](auto* o) { o->mutable_preprocess()->set_outlier_window_radius_px(100000); }},
      {"preprocess.depth_smoothing_radius_px", [](auto* o) { o->mutable_preprocess()->set_depth_smoothing_radius_px(-1); }},
      {"preprocess.depth_smoothing_sigma_at_1m_m", [](auto* o) { o->mutable_preprocess()->set_depth_smoothing_sigma_at_1m_m(0); }},
      // Once accepted with 0 detections.
      {"preprocess.outlier_mean_k", [](auto* o) { o->mutable_preprocess()->set_outlier_mean_k(-1); }},
      {"preprocess.max_range_m", [](auto* o) {
         o->mutable_preprocess()->set_min_range_m(5);
         o->mutable_preprocess()->set_max_range_m(1);
       }},
      {"classifier.cluster_tolerance_m", [](auto* o) { o->mutable_classifier()->set_cluster_tolerance_m(-1); }},
      {"supervoxels.seed_resolution_m", [](auto* o) { o->mutable_supervoxels()->set_seed_resolution_m(0.01); }},
      {"baseline.cluster_tolerance_m", [](auto* o) { o->mutable_baseline()->set_cluster_tolerance_m(0); }},
      {"classifier.rejected_split_tolerance_m", [](auto* o) { o->mutable_classifier()->set_rejected_split_tolerance_m(-0.25); }},
      {"classifier.cut_cluster_edge_px", [](auto* o) { o->mutable_classifier()->set_cut_cluster_edge_px(0); }},
      // Once accepted: decision values of 1e40 squared overflowed into NaN positions.
      {"classifier.patch_decision_offset", [](auto* o) { o->mutable_classifier()->set_patch_decision_offset(1e40); }},
      {"preprocess.outlier_window_k_slack", [](auto* o) { o->mutable_preprocess()->set_outlier_window_k_slack(-1); }},
      {"preprocess.outlier_window_k_slack", [](auto* o) { o->mutable_preprocess()->set_outlier_window_k_slack(50); }},
      // Once accepted and nothing found, silently.
      {"classifier.min_positive_neighbours", [](auto* o) { o->mutable_classifier()->set_min_positive_neighbours(2000000000); }},
      {"classifier.min_cluster_patches", [](auto* o) { o->mutable_classifier()->set_min_cluster_patches(1001); }},
      {"classifier.min_cluster_patches", [](auto* o) { o->mutable_classifier()->set_min_cluster_patches(0); }},
      {"classifier.cluster_threshold", [](auto* o) { o->mutable_classifier()->set_cluster_threshold(1e300); }},
      {"classifier.patch_threshold", [](auto* o) { o->mutable_classifier()->set_patch_threshold(-101); }},
      // Once unchecked: NaN made the baseline find nothing, min > max the same.
      {"baseline.max_length_m", [](auto* o) { o->mutable_baseline()->set_max_length_m(std::nan("")); }},
      {"baseline.min_width_m", [](auto* o) {
         o->mutable_baseline()->set_min_width_m(0.9);
         o->mutable_baseline()->set_max_width_m(0.5);
       }},
      {"baseline.max_bottom_height_m", [](auto* o) { o->mutable_baseline()->set_max_bottom_height_m(-1); }},
      {"classifier.cut_cluster_threshold_offset", [](auto* o) {
         o->mutable_classifier()->set_cut_cluster_threshold_offset(std::numeric_limits<double>::infinity());
       }},
  };
  Scene s;
  AddLyingPerson(&s, 2.5, 0.0, 1);
  const Frame frame = RenderFrame(s, LevelCamera(1.16));
  for (const Case& c : cases) {
    v1::DetectorOptions o;
    c.set(&o);
    const absl::Status v = ValidateDetectorOptions(o);
    EXPECT_EQ(v.code(), absl::StatusCode::kInvalidArgument) << c.name;
    EXPECT_NE(v.message().find(c.name), std::string::npos) << v.message();
    // Every detector checks before it runs.
    auto baseline = CreateBaselineDetector(o)->Detect(frame, DetectRequest());
    EXPECT_EQ(baseline.status().code(), absl::StatusCode::kInvalidArgument) << c.name;
    auto sv = CreateSupervoxelDetector(o, ModelSet())->Detect(frame, DetectRequest());
    EXPECT_EQ(sv.status().code(), absl::StatusCode::kInvalidArgument) << c.name;
  }
}

TEST(DetectorRobustnessTest, EmptyFrameGivesADiagnostic) {
  auto det = CreateSupervoxelDetector({}, {});
  Frame f;
  DepthImage d;
  d.intrinsics = CameraIntrinsics::KinectV2();
  d.data.assign(512 * 424, 0);
  f.depth = d;
  f.T_map_camera = LevelCamera(1.16);
  auto r = det->Detect(f);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_TRUE(r->detections.empty());
  EXPECT_TRUE(HasDiagnostic(*r));
  Frame none;
  none.cloud = PointCloud{};
  auto r2 = det->Detect(none);
  ASSERT_TRUE(r2.ok());
  EXPECT_TRUE(HasDiagnostic(*r2));
}

TEST(DetectorRobustnessTest, AllNanCloudGivesADiagnostic) {
  PointCloud c;
  c.width = 64;
  c.height = 48;
  c.points.assign(64 * 48, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  Frame f;
  f.cloud = c;
  for (auto* det : {CreateSupervoxelDetector({}, {}).release(), CreateBaselineDetector({}).release(),
                    CreateReferenceDetector({}, {}).release()}) {
    std::unique_ptr<DetectorInterface> owned(det);
    auto r = det->Detect(f);
    ASSERT_TRUE(r.ok()) << det->name() << ": " << r.status();
    EXPECT_TRUE(HasDiagnostic(*r)) << det->name();
    f.T_map_camera = LevelCamera(1.0);
  }
}

TEST(DetectorRobustnessTest, OnlyFloorLeavesNothingAboveIt) {
  Scene s;
  auto r = CreateSupervoxelDetector({}, {})->Detect(RenderFrame(s, LevelCamera(1.16)));
  ASSERT_TRUE(r.ok());
  EXPECT_LT(r->roi_points, 50u);  // the floor is removed
  EXPECT_TRUE(r->detections.empty());
  EXPECT_TRUE(HasDiagnostic(*r));
  EXPECT_NEAR(r->floor.normal.z(), 1.0, 1e-3);
  EXPECT_NEAR(r->floor.d, 0.0, 0.01);
}

TEST(DetectorRobustnessTest, WallThirtyCentimetresAwayDoesNotCrash) {
  Scene s;
  s.wall_x = 0.3;
  auto r = CreateSupervoxelDetector({}, {})->Detect(RenderFrame(s, LevelCamera(1.16)));
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->detections.empty());
  EXPECT_TRUE(HasDiagnostic(*r));  // nothing within range: below min_range
}

TEST(DetectorRobustnessTest, PoseWithTheFloorOutOfViewGivesADiagnostic) {
  Scene s;
  AddLyingPerson(&s, 2.5, 0.0, 1);
  // Pose claims the camera looks 70 degrees up: every point is far above
  // the floor it implies.
  Frame f = RenderFrame(s, LevelCamera(1.16));
  f.T_map_camera = LevelCamera(1.16, -70.0);
  auto r = CreateSupervoxelDetector({}, {})->Detect(f);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->detections.empty());
  EXPECT_TRUE(HasDiagnostic(*r));
}

TEST(DetectorRobustnessTest, TenTimesThePointsFinishes) {
  Scene s;
  AddLyingPerson(&s, 2.5, 0.0, 1);
  const Frame f = RenderFrame(s, LevelCamera(1.16));
  const PointCloud base = FrameCloud(f);
  PointCloud big;
  big.width = static_cast<int>(base.size() * 10);
  big.height = 1;
  std::mt19937 rng(3);
  std::normal_distribution<float> jitter(0.0f, 0.002f);
  for (int k = 0; k < 10; ++k) {
    for (const auto& p : base.points) {
      big.points.push_back(p + Eigen::Vector3f(jitter(rng), jitter(rng), jitter(rng)));
    }
  }
  Frame fb;
  fb.cloud = big;
  fb.T_map_camera = f.T_map_camera;
  auto r = CreateSupervoxelDetector({}, {})->Detect(fb);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_GT(r->roi_points, 10000u);
  EXPECT_FALSE(r->patches.empty());
}

TEST(DetectorRobustnessTest, FloorHiddenRealFrameGivesADiagnostic) {
  auto seq = Sequence::Open(std::string(FLOORWATCH_SHARED_DIR) + "/data/real/pcl-real-floor-hidden");
  ASSERT_TRUE(seq.ok()) << seq.status();
  auto f = seq->LoadFrame(0);
  ASSERT_TRUE(f.ok());
  auto r = CreateSupervoxelDetector({}, {})->Detect(*f);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_TRUE(r->detections.empty());
  EXPECT_TRUE(HasDiagnostic(*r));
}

TEST(DetectorTest, NoPoseFindsTheFloorAndReportsInTheCameraFrame) {
  Scene s;
  AddLyingPerson(&s, 2.5, 0.0, 1);
  const Pose T = LevelCamera(1.16, 10.0);
  auto r = CreateSupervoxelDetector({}, {})->Detect(RenderFrame(s, T, /*with_pose=*/false));
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->in_map_frame);
  // The floor in the camera frame is the map's z = 0 seen from T.
  const Plane truth = Plane{Eigen::Vector3d::UnitZ(), 0.0}.Transformed(T.inverse());
  EXPECT_GT(r->floor.normal.dot(truth.normal), std::cos(1.0 * M_PI / 180));
  EXPECT_NEAR(r->floor.d, truth.d, 0.02);
  EXPECT_FALSE(r->patches.empty());
}

TEST(DetectorTest, TrainedOnSyntheticFramesFindsTheLyingPerson) {
  const std::vector<Frame> frames = TrainingFrames();
  ModelSet models;
  int positives = 0;
  ASSERT_NO_FATAL_FAILURE(TrainPatchSvm(frames, &models, 62.5, 0.51, &positives));
  ASSERT_GT(positives, 10);

  // Clusters with the patch SVM only: positive when a person is within 1 m.
  auto stage2 = CreateSupervoxelDetector({}, models);
  std::vector<std::vector<float>> cx;
  std::vector<int> cy;
  for (int k = 0; k < 4; ++k) {
    DetectRequest req;
    req.keep_features = true;
    auto r = stage2->Detect(frames[k], req);
    ASSERT_TRUE(r.ok());
    EXPECT_TRUE(r->detections.empty());
    const Eigen::Vector3d person(2.0 + 0.4 * k, -0.3 + 0.2 * k, 0.1);
    for (size_t c = 0; c < r->clusters.size(); ++c) {
      cx.push_back(r->cluster_features[c]);
      cy.push_back((r->clusters[c].centroid - person).head<2>().norm() < 1.0 ? 1 : -1);
    }
  }
  ASSERT_GE(std::count(cy.begin(), cy.end(), 1), 3);
  // A few negatives so the cluster SVM has two classes.
  for (int k = 0; k < 3; ++k) {
    cx.push_back({0.3f + 0.1f * k, 0.6f, 0.2f, 4, 0.3f, 3, 1, 0, 0});
    cy.push_back(-1);
  }
  auto cluster = SvmClassifier::Train(cx, cy, 312.5, 0.05);
  ASSERT_TRUE(cluster.ok());
  models.cluster = std::make_shared<SvmClassifier>(*std::move(cluster));

  Scene test;
  AddLyingPerson(&test, 2.8, 0.4, 1);
  auto r = CreateSupervoxelDetector({}, models)->Detect(RenderFrame(test, LevelCamera(1.16)));
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->detections.size(), 1u);
  EXPECT_NEAR(r->detections[0].centroid.x(), 2.8, 0.3);
  EXPECT_NEAR(r->detections[0].centroid.y(), 0.4, 0.3);
  EXPECT_GT(r->timings.total_ms, 0.0);

  // patch_decision_offset (training's cluster augmentation) adds to every
  // patch decision, and a patch is positive by its shifted decision: every
  // patch at -0.5 or more before turns (or stays) positive.
  v1::DetectorOptions shifted;
  shifted.mutable_classifier()->set_patch_decision_offset(0.5);
  const Frame frame = RenderFrame(test, LevelCamera(1.16));
  auto base = CreateSupervoxelDetector({}, models)->Detect(frame);
  auto more = CreateSupervoxelDetector(shifted, models)->Detect(frame);
  ASSERT_TRUE(base.ok() && more.ok());
  ASSERT_EQ(base->patches.size(), more->patches.size());
  int pos_base = 0, pos_more = 0, within_offset = 0;
  for (size_t i = 0; i < base->patches.size(); ++i) {
    EXPECT_NEAR(more->patches[i].decision, base->patches[i].decision + 0.5, 1e-4);
    EXPECT_EQ(more->patches[i].positive, base->patches[i].decision + 0.5 >= 0.0) << "patch " << i;
    pos_base += base->patches[i].positive;
    pos_more += more->patches[i].positive;
    within_offset += base->patches[i].decision >= -0.5;
  }
  EXPECT_GE(pos_more, pos_base);
  EXPECT_EQ(pos_more, within_offset);
  EXPECT_GT(pos_base, 0);

  // The models' own cluster threshold (metadata.yaml) replaces the options'
  // default; a threshold set explicitly in the options wins over it.
  const double score = r->detections[0].score;
  ModelSet strict = models;
  strict.cluster_threshold = score + 0.01;
  auto none = CreateSupervoxelDetector({}, strict)->Detect(frame);
  ASSERT_TRUE(none.ok());
  EXPECT_TRUE(none->detections.empty());
  v1::DetectorOptions explicit_zero;
  explicit_zero.mutable_classifier()->set_cluster_threshold(0.0);
  auto again = CreateSupervoxelDetector(explicit_zero, strict)->Detect(frame);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->detections.size(), 1u);

  // The models' detector options (those they were trained with) apply
  // when the caller leaves a field unset, and the caller's win when set:
  // the models' offset 0.5 shifts every decision as `shifted` did above,
  // an explicit 0 cancels it, and other fields stay the paper's.
  ModelSet trained_shifted = models;
  trained_shifted.detector_options = shifted;
  auto via_models = CreateSupervoxelDetector({}, trained_shifted)->Detect(frame);
  ASSERT_TRUE(via_models.ok());
  ASSERT_EQ(via_models->patches.size(), base->patches.size());
  for (size_t i = 0; i < base->patches.size(); ++i) {
    EXPECT_NEAR(via_models->patches[i].decision, base->patches[i].decision + 0.5, 1e-4);
  }
  v1::DetectorOptions no_offset;
  no_offset.mutable_classifier()->set_patch_decision_offset(0.0);
  auto overridden = CreateSupervoxelDetector(no_offset, trained_shifted)->Detect(frame);
  ASSERT_TRUE(overridden.ok());
  for (size_t i = 0; i < base->patches.size(); ++i) {
    EXPECT_NEAR(overridden->patches[i].decision, base->patches[i].decision, 1e-4);
  }
  const v1::DetectorOptions eff = EffectiveDetectorOptions(no_offset, trained_shifted);
  EXPECT_EQ(eff.classifier().patch_decision_offset(), 0.0);
  EXPECT_EQ(eff.classifier().min_positive_neighbours(), 5);
  EXPECT_FALSE(eff.classifier().has_min_positive_neighbours());
}

TEST(DetectorTest, HeightFeaturesFollowTheOptionAndThenTheClusterModel) {
  const std::vector<Frame> frames = TrainingFrames();
  ModelSet models;
  ASSERT_NO_FATAL_FAILURE(TrainPatchSvm(frames, &models));

  // Patch SVM only (as training collects cluster samples): the option says.
  v1::DetectorOptions heights;
  heights.mutable_classifier()->set_cluster_height_features(true);
  DetectRequest req;
  req.keep_features = true;
  std::vector<std::vector<float>> cx;
  std::vector<int> cy;
  for (int k = 0; k < 4; ++k) {
    auto paper = CreateSupervoxelDetector({}, models)->Detect(frames[k], req);
    auto more = CreateSupervoxelDetector(heights, models)->Detect(frames[k], req);
    ASSERT_TRUE(paper.ok() && more.ok());
    ASSERT_EQ(paper->clusters.size(), more->clusters.size());
    for (size_t c = 0; c < more->clusters.size(); ++c) {
      const std::vector<float>& f = more->cluster_features[c];
      ASSERT_EQ(paper->cluster_features[c].size(), static_cast<size_t>(kClusterFeatureCount));
      ASSERT_EQ(f.size(), static_cast<size_t>(kClusterFeatureCountWithHeights));
      for (int i = 0; i < kClusterFeatureCount; ++i) EXPECT_EQ(f[i], paper->cluster_features[c][i]);
      // A body on the floor: its points lie in the cropped band, most low.
      EXPECT_GT(f[9], 0.0f);
      EXPECT_LT(f[9], 0.35f);
      EXPECT_LE(f[10], 0.7f);
      EXPECT_NEAR(f[11] + f[12] + f[13] + f[14], 1.0f, 1e-5);
      cx.push_back(f);
      cy.push_back(1);
    }
  }
  ASSERT_FALSE(cx.empty());
  // A floating seat: the height features alone tell it apart.
  for (int k = 0; k < 4; ++k) {
    std::vector<float> seat = cx[k % cx.size()];
    seat[9] = 0.45f + 0.01f * k;
    seat[10] = 0.5f;
    seat[11] = seat[12] = seat[13] = 0.0f;
    seat[14] = 1.0f;
    cx.push_back(seat);
    cy.push_back(-1);
  }
  auto cluster = SvmClassifier::Train(cx, cy, 10, 0.1);
  ASSERT_TRUE(cluster.ok());
  models.cluster = std::make_shared<SvmClassifier>(*std::move(cluster));
  // With a 15-feature cluster SVM the detector computes 15 features, even
  // with options that do not ask for them.
  auto r = CreateSupervoxelDetector({}, models)->Detect(frames[0], req);
  ASSERT_TRUE(r.ok());
  ASSERT_FALSE(r->clusters.empty());
  EXPECT_EQ(r->cluster_features[0].size(), static_cast<size_t>(kClusterFeatureCountWithHeights));
  EXPECT_FALSE(r->detections.empty());
}

TEST(DetectorTest, PatchContextFeaturesFollowTheOptionAndThenThePatchModel) {
  const std::vector<Frame> frames = TrainingFrames();
  DetectRequest req;
  req.keep_features = true;
  v1::DetectorOptions ctx;
  ctx.mutable_classifier()->set_patch_context_features(true);
  // Without models the option decides: 21 features, Table I's 16 unchanged.
  auto plain = CreateSupervoxelDetector({}, {})->Detect(frames[0], req);
  auto more = CreateSupervoxelDetector(ctx, {})->Detect(frames[0], req);
  ASSERT_TRUE(plain.ok() && more.ok());
  ASSERT_FALSE(plain->patch_features.empty());
  ASSERT_EQ(plain->patch_features.size(), more->patch_features.size());
  for (size_t i = 0; i < more->patch_features.size(); ++i) {
    ASSERT_EQ(plain->patch_features[i].size(), static_cast<size_t>(kPatchFeatureCount));
    ASSERT_EQ(more->patch_features[i].size(), static_cast<size_t>(PatchFeatureCount(true)));
    for (int k = 0; k < kPatchFeatureCount; ++k) EXPECT_EQ(more->patch_features[i][k], plain->patch_features[i][k]);
    EXPECT_GE(more->patch_features[i][16], 1.0f);                                   // itself at least
    EXPECT_GE(more->patch_features[i][17], more->patch_features[i][5] - 1e-6f);   // max top >= own top
  }
  // With a patch SVM, its size decides: a 21-feature SVM gets 21 with the
  // option off, a 16-feature one 16 with it on.
  std::vector<std::vector<float>> px;
  std::vector<int> py;
  auto collector = CreateSupervoxelDetector(ctx, {});
  for (const Frame& f : frames) CollectSamples(collector.get(), f, &px, &py);
  ModelSet models;
  auto patch = SvmClassifier::Train(px, py, 1, 0.1);
  ASSERT_TRUE(patch.ok());
  models.patch = std::make_shared<SvmClassifier>(*std::move(patch));
  auto by_model = CreateSupervoxelDetector({}, models)->Detect(frames[0], req);
  ASSERT_TRUE(by_model.ok()) << by_model.status();
  ASSERT_FALSE(by_model->patch_features.empty());
  EXPECT_EQ(by_model->patch_features[0].size(), static_cast<size_t>(PatchFeatureCount(true)));
  std::vector<std::vector<float>> px16;
  std::vector<int> py16;
  auto bare = CreateSupervoxelDetector({}, {});
  for (const Frame& f : frames) CollectSamples(bare.get(), f, &px16, &py16);
  ModelSet models16;
  auto patch16 = SvmClassifier::Train(px16, py16, 1, 0.1);
  ASSERT_TRUE(patch16.ok());
  models16.patch = std::make_shared<SvmClassifier>(*std::move(patch16));
  auto by_model16 = CreateSupervoxelDetector(ctx, models16)->Detect(frames[0], req);
  ASSERT_TRUE(by_model16.ok()) << by_model16.status();
  ASSERT_FALSE(by_model16->patch_features.empty());
  EXPECT_EQ(by_model16->patch_features[0].size(), static_cast<size_t>(kPatchFeatureCount));
}

TEST(DetectorTest, RangeFeaturesAreTheDistanceFromTheCameraAppendedLast) {
  const std::vector<Frame> frames = TrainingFrames();
  ASSERT_TRUE(frames[0].T_map_camera.has_value());
  const Eigen::Vector3d camera = frames[0].T_map_camera->translation();
  DetectRequest req;
  req.keep_features = true;
  req.skip_cluster_svm = true;
  v1::DetectorOptions ranged;
  ranged.mutable_classifier()->set_patch_range_feature(true);
  ranged.mutable_classifier()->set_cluster_range_feature(true);
  // A patch SVM trained on Table I's 16, so that there are clusters to
  // describe; the options then add the range to the clusters only.
  ModelSet models;
  ASSERT_NO_FATAL_FAILURE(TrainPatchSvm(frames, &models, 1, 0.1));
  auto plain = CreateSupervoxelDetector({}, models)->Detect(frames[0], req);
  auto more = CreateSupervoxelDetector(ranged, models)->Detect(frames[0], req);
  ASSERT_TRUE(plain.ok() && more.ok());
  ASSERT_FALSE(more->clusters.empty());
  ASSERT_EQ(plain->cluster_features.size(), more->cluster_features.size());
  for (size_t c = 0; c < more->cluster_features.size(); ++c) {
    ASSERT_EQ(more->cluster_features[c].size(), static_cast<size_t>(ClusterFeatureCount(false, false, true)));
    for (int k = 0; k < kClusterFeatureCount; ++k) {
      EXPECT_EQ(more->cluster_features[c][k], plain->cluster_features[c][k]);
    }
    // Everything the sensor sees lies 0.5-4.5 m from it.
    EXPECT_GT(more->cluster_features[c][kClusterFeatureCount], 0.5f);
    EXPECT_LT(more->cluster_features[c][kClusterFeatureCount], 4.6f);
  }
  // The patch SVM (16 inputs) decides its own set: no range for the patches.
  EXPECT_EQ(more->patch_features[0].size(), static_cast<size_t>(kPatchFeatureCount));

  // Without a patch SVM the option decides: 17 features, the last the
  // distance from the camera to the patch centroid.
  auto patches = CreateSupervoxelDetector(ranged, {})->Detect(frames[0], req);
  ASSERT_TRUE(patches.ok());
  ASSERT_EQ(patches->patch_features.size(), patches->patches.size());
  ASSERT_FALSE(patches->patches.empty());
  for (size_t i = 0; i < patches->patches.size(); ++i) {
    ASSERT_EQ(patches->patch_features[i].size(), static_cast<size_t>(PatchFeatureCount(false, true)));
    const Eigen::Vector3d centroid = patches->patches[i].centroid.cast<double>();
    EXPECT_NEAR(patches->patch_features[i][kPatchFeatureCount], (centroid - camera).norm(), 1e-4);
  }
}

TEST(DetectorTest, SpreadFeaturesComeLastAndTheModelsMetadataDecides) {
  const std::vector<Frame> frames = TrainingFrames();
  DetectRequest req;
  req.keep_features = true;
  req.skip_cluster_svm = true;
  ModelSet models;
  ASSERT_NO_FATAL_FAILURE(TrainPatchSvm(frames, &models));

  v1::DetectorOptions spread;
  spread.mutable_classifier()->set_cluster_spread_features(true);
  std::vector<std::vector<float>> cx;
  std::vector<int> cy;
  float largest = 0.0f;
  for (const Frame& f : frames) {
    auto plain = CreateSupervoxelDetector({}, models)->Detect(f, req);
    auto more = CreateSupervoxelDetector(spread, models)->Detect(f, req);
    ASSERT_TRUE(plain.ok() && more.ok());
    ASSERT_EQ(plain->cluster_features.size(), more->cluster_features.size());
    ASSERT_EQ(more->patch_features.size(), more->patches.size());
    for (size_t c = 0; c < more->cluster_features.size(); ++c) {
      const std::vector<float>& g = more->cluster_features[c];
      // Table II's 9, then the 7 spread features of the cluster's members.
      ASSERT_EQ(g.size(), static_cast<size_t>(ClusterFeatureCount(false, false, false, false, true)));
      for (int k = 0; k < kClusterFeatureCount; ++k) EXPECT_EQ(g[k], plain->cluster_features[c][k]);
      std::vector<int> members;
      for (size_t i = 0; i < more->patches.size(); ++i) {
        if (more->patches[i].cluster == static_cast<int>(c)) members.push_back(static_cast<int>(i));
      }
      ASSERT_EQ(static_cast<int>(members.size()), more->clusters[c].num_positive);
      const std::vector<float> expected = ClusterSpread(more->patch_features, members);
      for (int k = 0; k < kClusterSpreadFeatureCount; ++k) {
        EXPECT_FLOAT_EQ(g[kClusterFeatureCount + k], expected[k]);
        largest = std::max(largest, g[kClusterFeatureCount + k]);
      }
      cx.push_back(g);
      cy.push_back(c % 2 == 0 ? 1 : -1);
    }
  }
  EXPECT_GT(largest, 0.0f);  // real clusters' patches differ
  ASSERT_GE(cx.size(), 2u);
  cy[0] = 1;
  cy[1] = -1;

  // A 16-feature cluster SVM is the height profile and the range by its
  // size; with the models' metadata saying spread it is the spread, even
  // when the caller's options say no spread.
  auto cluster = SvmClassifier::Train(cx, cy, 1, 0.1);
  ASSERT_TRUE(cluster.ok());
  models.cluster = std::make_shared<SvmClassifier>(*std::move(cluster));
  models.detector_options = spread;
  DetectRequest classify;
  classify.keep_features = true;
  auto r = CreateSupervoxelDetector({}, models)->Detect(frames[0], classify);
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_FALSE(r->cluster_features.empty());
  for (const auto& g : r->cluster_features) {
    ASSERT_EQ(g.size(), cx[0].size());
  }
  std::vector<int> members;
  for (size_t i = 0; i < r->patches.size(); ++i) {
    if (r->patches[i].cluster == 0) members.push_back(static_cast<int>(i));
  }
  const std::vector<float> expected = ClusterSpread(r->patch_features, members);
  EXPECT_FLOAT_EQ(r->cluster_features[0][kClusterFeatureCount], expected[0]);  // not a mean height
}

TEST(DetectorTest, CutFeaturesComeLastAndTheModelsMetadataDecides) {
  const std::vector<Frame> frames = TrainingFrames();
  DetectRequest req;
  req.keep_features = true;
  req.skip_cluster_svm = true;
  ModelSet models;
  ASSERT_NO_FATAL_FAILURE(TrainPatchSvm(frames, &models));

  v1::DetectorOptions cut;
  cut.mutable_classifier()->set_cluster_cut_features(true);
  v1::DetectorOptions ranged_cut = cut;
  ranged_cut.mutable_classifier()->set_cluster_range_feature(true);
  std::vector<std::vector<float>> cx;
  std::vector<int> cy;
  float most_cut = 0.0f;
  for (const Frame& f : frames) {
    auto plain = CreateSupervoxelDetector({}, models)->Detect(f, req);
    auto more = CreateSupervoxelDetector(ranged_cut, models)->Detect(f, req);
    ASSERT_TRUE(plain.ok() && more.ok());
    ASSERT_EQ(plain->cluster_features.size(), more->cluster_features.size());
    for (size_t c = 0; c < more->cluster_features.size(); ++c) {
      const std::vector<float>& g = more->cluster_features[c];
      // 9, the range, then the 2 cut features.
      ASSERT_EQ(g.size(), static_cast<size_t>(ClusterFeatureCount(false, false, true, true)));
      for (int k = 0; k < kClusterFeatureCount; ++k) EXPECT_EQ(g[k], plain->cluster_features[c][k]);
      EXPECT_GT(g[kClusterFeatureCount], 0.5f);  // the range, metres
      for (int k = kClusterFeatureCount + 1; k < static_cast<int>(g.size()); ++k) {
        EXPECT_GE(g[k], 0.0f);
        EXPECT_LE(g[k], 1.0f);
      }
      most_cut = std::max(most_cut, g[kClusterFeatureCount + 1]);
      cx.push_back(g);
      cy.push_back(c % 2 == 0 ? 1 : -1);
    }
  }
  // The level camera at 1.16 m sees the floor from 2 m out: the body lying
  // at 2 m goes on past the bottom edge.
  EXPECT_GT(most_cut, 0.0f);
  ASSERT_GE(cx.size(), 2u);
  cy[0] = 1;
  cy[1] = -1;

  // A 12-feature cluster SVM is the context set by its size; with the
  // models' metadata saying cut it is the range and the cut, even when the
  // caller's options say no cut.
  auto cluster = SvmClassifier::Train(cx, cy, 1, 0.1);
  ASSERT_TRUE(cluster.ok());
  models.cluster = std::make_shared<SvmClassifier>(*std::move(cluster));
  models.detector_options = ranged_cut;
  v1::DetectorOptions caller;
  caller.mutable_classifier()->set_cluster_cut_features(false);
  DetectRequest classify;
  classify.keep_features = true;
  auto r = CreateSupervoxelDetector(caller, models)->Detect(frames[0], classify);
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_FALSE(r->cluster_features.empty());
  EXPECT_EQ(r->cluster_features[0].size(), cx[0].size());
  EXPECT_GT(r->cluster_features[0][kClusterFeatureCount], 0.5f);  // the range, not a context share

  // The cut on an unorganised cloud: 0, with a diagnostic.
  Frame flat = frames[0];
  PointCloud points = FrameCloud(frames[0]);
  points.width = static_cast<int>(points.points.size());
  points.height = 1;
  flat.cloud = std::move(points);
  flat.depth.reset();
  flat.labels.reset();
  models.cluster.reset();
  models.detector_options.Clear();
  auto unorganised = CreateSupervoxelDetector(cut, models)->Detect(flat, req);
  ASSERT_TRUE(unorganised.ok()) << unorganised.status();
  ASSERT_FALSE(unorganised->cluster_features.empty());
  for (const auto& g : unorganised->cluster_features) {
    ASSERT_EQ(g.size(), static_cast<size_t>(ClusterFeatureCount(false, false, false, true)));
    EXPECT_EQ(g[kClusterFeatureCount] + g[kClusterFeatureCount + 1], 0.0f);
  }
  bool told = false;
  for (const auto& d : unorganised->diagnostics) told = told || d.find("cut features") != std::string::npos;
  EXPECT_TRUE(told);
}

TEST(DetectorTest, ContextFeaturesFollowTheOptionAndThenTheClusterModel) {
  const std::vector<Frame> frames = TrainingFrames();
  ModelSet models;
  ASSERT_NO_FATAL_FAILURE(TrainPatchSvm(frames, &models));

  v1::DetectorOptions both;
  both.mutable_classifier()->set_cluster_height_features(true);
  both.mutable_classifier()->set_cluster_context_features(true);
  DetectRequest req;
  req.keep_features = true;
  std::vector<std::vector<float>> cx;
  std::vector<int> cy;
  for (int k = 0; k < 4; ++k) {
    auto heights_only = CreateSupervoxelDetector([] {
      v1::DetectorOptions o;
      o.mutable_classifier()->set_cluster_height_features(true);
      return o;
    }(), models)->Detect(frames[k], req);
    auto more = CreateSupervoxelDetector(both, models)->Detect(frames[k], req);
    ASSERT_TRUE(heights_only.ok() && more.ok());
    ASSERT_EQ(heights_only->clusters.size(), more->clusters.size());
    for (size_t c = 0; c < more->clusters.size(); ++c) {
      const std::vector<float>& f = more->cluster_features[c];
      ASSERT_EQ(f.size(), static_cast<size_t>(ClusterFeatureCount(true, true)));
      // The context comes after the others, which it leaves alone.
      for (int i = 0; i < kClusterFeatureCountWithHeights; ++i) {
        EXPECT_EQ(f[i], heights_only->cluster_features[c][i]);
      }
      // A body alone on the floor of a depth image: shares in 0..1, nothing
      // nearer in front of it (the nearest ones are cut by the image's
      // bottom edge, so their border share is not 0).
      float sum = 0.0f;
      for (int i = kClusterFeatureCountWithHeights; i < static_cast<int>(f.size()); ++i) {
        EXPECT_GE(f[i], 0.0f);
        sum += f[i];
      }
      EXPECT_LE(sum, 1.0f + 1e-5f);
      EXPECT_LT(f[kClusterFeatureCountWithHeights + 2], 0.05f);
      cx.push_back(f);
      cy.push_back(1);
    }
  }
  ASSERT_FALSE(cx.empty());
  for (int k = 0; k < 4; ++k) {
    std::vector<float> chair = cx[k % cx.size()];
    chair[kClusterFeatureCountWithHeights + 2] = 0.3f + 0.05f * k;  // behind a nearer thing
    cx.push_back(chair);
    cy.push_back(-1);
  }
  auto cluster = SvmClassifier::Train(cx, cy, 10, 0.1);
  ASSERT_TRUE(cluster.ok());
  models.cluster = std::make_shared<SvmClassifier>(*std::move(cluster));
  // An 18-feature cluster SVM: the detector computes 18 with default options.
  auto r = CreateSupervoxelDetector({}, models)->Detect(frames[0], req);
  ASSERT_TRUE(r.ok());
  ASSERT_FALSE(r->clusters.empty());
  EXPECT_EQ(r->cluster_features[0].size(), static_cast<size_t>(ClusterFeatureCount(true, true)));
  EXPECT_FALSE(r->detections.empty());
}

TEST(DetectorTest, DetectionCentreFollowsTheOption) {
  const std::vector<Frame> frames = TrainingFrames();
  ModelSet models;
  ASSERT_NO_FATAL_FAILURE(TrainPatchSvm(frames, &models));
  DetectRequest req;
  req.keep_patches = true;
  auto run = [&](v1::ClassifierOptions::DetectionCentre how) {
    v1::DetectorOptions o;
    o.mutable_classifier()->set_detection_centre(how);
    auto r = CreateSupervoxelDetector(o, models)->Detect(frames[1], req);
    EXPECT_TRUE(r.ok()) << r.status();
    return *r;
  };
  const DetectionResult points = run(v1::ClassifierOptions::POINT_MEAN);
  const DetectionResult patches = run(v1::ClassifierOptions::PATCH_MEAN);
  const DetectionResult weighted = run(v1::ClassifierOptions::DECISION_WEIGHTED);
  ASSERT_FALSE(points.clusters.empty());
  ASSERT_EQ(points.clusters.size(), patches.clusters.size());
  ASSERT_EQ(points.clusters.size(), weighted.clusters.size());
  double moved = 0.0;
  for (size_t c = 0; c < points.clusters.size(); ++c) {
    // Expected from the member patches the result reports.
    Eigen::Vector3d mean = Eigen::Vector3d::Zero(), wmean = Eigen::Vector3d::Zero();
    double n = 0, wsum = 0;
    for (const PatchResult& p : patches.patches) {
      if (p.cluster != static_cast<int>(c)) continue;
      mean += p.centroid.cast<double>();
      n += 1;
      const double v = std::max(0.0f, p.decision);
      wmean += v * v * p.centroid.cast<double>();
      wsum += v * v;
    }
    ASSERT_GT(n, 0);
    EXPECT_LT((patches.clusters[c].centroid - mean / n).norm(), 1e-4);
    const Eigen::Vector3d expect_w = wsum > 0 ? Eigen::Vector3d(wmean / wsum) : Eigen::Vector3d(mean / n);
    EXPECT_LT((weighted.clusters[c].centroid - expect_w).norm(), 1e-4);
    // The scores and boxes do not depend on where the cluster is placed.
    EXPECT_EQ(points.clusters[c].num_patches, weighted.clusters[c].num_patches);
    EXPECT_LT((points.clusters[c].obb.center - weighted.clusters[c].obb.center).norm(), 1e-9);
    moved = std::max(moved, (points.clusters[c].centroid - patches.clusters[c].centroid).norm());
  }
  // The point mean is another estimate (near points are denser).
  EXPECT_GT(moved, 1e-3);
}

// rejected_split_tolerance_m (0.25 m by default): two people lying end to end 0.5 m apart make
// one 3.7 m cluster at the paper's 1.0 m; with the long-cluster split off,
// a cluster SVM that knows one body but not two rejects it. Clustered again
// at 0.25 m it falls into the two bodies, which it accepts.
TEST(DetectorTest, ARejectedClusterSplitAgainFindsThePeopleInIt) {
  const std::vector<Frame> frames = TrainingFrames();
  ModelSet models;
  ASSERT_NO_FATAL_FAILURE(TrainPatchSvm(frames, &models));

  v1::DetectorOptions paper;
  paper.mutable_classifier()->set_max_cluster_length_m(0);
  paper.mutable_classifier()->set_rejected_split_tolerance_m(0);
  DetectRequest req;
  req.keep_features = true;
  // One body per cluster are the positives; two bodies' worth (twice as
  // long, twice the patches and histogram) the negatives.
  std::vector<std::vector<float>> cx;
  std::vector<int> cy;
  for (const Frame& f : frames) {
    auto r = CreateSupervoxelDetector(paper, models)->Detect(f, req);
    ASSERT_TRUE(r.ok()) << r.status();
    for (size_t c = 0; c < r->clusters.size(); ++c) {
      const std::vector<float>& one = r->cluster_features[c];
      if (one[0] < 1.2f) continue;  // a body, not a leg or the box
      cx.push_back(one);
      cy.push_back(1);
      std::vector<float> two = one;
      two[0] = 2 * one[0] + 0.5f;
      for (int i : {3, 5, 6, 7, 8}) two[i] = 2 * one[i];
      cx.push_back(two);
      cy.push_back(-1);
    }
  }
  ASSERT_GE(std::count(cy.begin(), cy.end(), 1), 3);
  Scene s;
  AddLyingPerson(&s, 3.2, -1.1, 1);  // y -1.95 .. -0.25
  AddLyingPerson(&s, 3.2, 1.1, 2);   // y 0.25 .. 1.95
  const Frame frame = RenderFrame(s, LevelCamera(1.16));

  // Training (no cluster SVM yet) with part_clusters_tolerance_m: the
  // cluster is reported, then its two parts, which name it as parent; the
  // patches keep the cluster's index.
  {
    DetectRequest parts_req = req;
    parts_req.part_clusters_tolerance_m = 0.25;
    auto t = CreateSupervoxelDetector(paper, models)->Detect(frame, parts_req);
    ASSERT_TRUE(t.ok()) << t.status();
    ASSERT_EQ(t->clusters.size(), 3u);
    ASSERT_EQ(t->cluster_features.size(), 3u);
    EXPECT_EQ(t->cluster_parent, (std::vector<int>{-1, 0, 0}));
    ASSERT_EQ(t->cluster_members.size(), 3u);
    EXPECT_EQ(t->cluster_members[1].size() + t->cluster_members[2].size(), t->cluster_members[0].size());
    for (const PatchResult& p : t->patches) EXPECT_LE(p.cluster, 0);
    // Without the request: the detector's own clusters only, no records.
    auto plain = CreateSupervoxelDetector(paper, models)->Detect(frame, req);
    ASSERT_TRUE(plain.ok());
    EXPECT_EQ(plain->clusters.size(), 1u);
    EXPECT_TRUE(plain->cluster_parent.empty());
  }

  auto cluster = SvmClassifier::Train(cx, cy, 10, 0.5);
  ASSERT_TRUE(cluster.ok());
  models.cluster = std::make_shared<SvmClassifier>(*std::move(cluster));
  auto off = CreateSupervoxelDetector(paper, models)->Detect(frame, req);
  ASSERT_TRUE(off.ok()) << off.status();
  ASSERT_EQ(off->clusters.size(), 1u);
  EXPECT_GT(off->clusters[0].obb.extents.maxCoeff(), 3.0);
  EXPECT_TRUE(off->detections.empty());

  v1::DetectorOptions split = paper;
  split.mutable_classifier()->set_rejected_split_tolerance_m(0.25);
  auto on = CreateSupervoxelDetector(split, models)->Detect(frame, req);
  ASSERT_TRUE(on.ok()) << on.status();
  // The parts replace the cluster, in `clusters` and in the patches'
  // cluster index, and both pass.
  ASSERT_EQ(on->clusters.size(), 2u);
  ASSERT_EQ(on->detections.size(), 2u);
  std::vector<double> ys;
  for (const Detection& d : on->detections) {
    EXPECT_NEAR(d.centroid.x(), 3.2, 0.35);
    ys.push_back(d.centroid.y());
  }
  std::sort(ys.begin(), ys.end());
  EXPECT_NEAR(ys[0], -1.1, 0.5);
  EXPECT_NEAR(ys[1], 1.1, 0.5);
  int members = 0;
  for (const PatchResult& p : on->patches) members += p.cluster >= 0;
  EXPECT_EQ(members, on->clusters[0].num_positive + on->clusters[1].num_positive);
}

// cut_cluster_threshold_offset (off by default): a body lying 1.85 m in
// front of a level Kinect v2 at 1.16 m is cut by the image's bottom edge
// (its lower ray meets the floor 2.0 m out); one at 3.0 m is seen whole.
// With the threshold above both clusters' scores, only the cut one passes
// at the lowered threshold.
TEST(DetectorTest, AClusterTheBottomEdgeCutsPassesAtTheLoweredThreshold) {
  const std::vector<Frame> frames = TrainingFrames();
  ModelSet models;
  ASSERT_NO_FATAL_FAILURE(TrainPatchSvm(frames, &models));
  // Any cluster SVM: the test sets the thresholds from its scores.
  DetectRequest req;
  req.keep_features = true;
  std::vector<std::vector<float>> cx;
  std::vector<int> cy;
  for (const Frame& f : frames) {
    auto r = CreateSupervoxelDetector({}, models)->Detect(f, req);
    ASSERT_TRUE(r.ok()) << r.status();
    for (const std::vector<float>& one : r->cluster_features) {
      cx.push_back(one);
      cy.push_back(1);
      std::vector<float> other = one;
      other[0] = 3 * one[0] + 0.5f;
      cx.push_back(other);
      cy.push_back(-1);
    }
  }
  ASSERT_FALSE(cx.empty());
  auto cluster = SvmClassifier::Train(cx, cy, 10, 0.5);
  ASSERT_TRUE(cluster.ok());
  models.cluster = std::make_shared<SvmClassifier>(*std::move(cluster));

  Scene s;
  AddLyingPerson(&s, 1.85, -0.6, 1);
  AddLyingPerson(&s, 3.0, 0.9, 2);
  const Frame frame = RenderFrame(s, LevelCamera(1.16));
  v1::DetectorOptions o;
  auto plain = CreateSupervoxelDetector(o, models)->Detect(frame, req);
  ASSERT_TRUE(plain.ok()) << plain.status();
  ASSERT_EQ(plain->clusters.size(), 2u);
  double lo = 1e9, hi = -1e9;
  for (const Detection& c : plain->clusters) {
    lo = std::min(lo, c.score);
    hi = std::max(hi, c.score);
  }
  // Above both: nothing passes, with or without the rule at 0.
  o.mutable_classifier()->set_cluster_threshold(hi + 1);
  auto none = CreateSupervoxelDetector(o, models)->Detect(frame, req);
  ASSERT_TRUE(none.ok());
  EXPECT_TRUE(none->detections.empty());
  // Lowered for the cut cluster to below both scores: the near body only.
  o.mutable_classifier()->set_cut_cluster_threshold_offset(hi - lo + 2);
  auto cut = CreateSupervoxelDetector(o, models)->Detect(frame, req);
  ASSERT_TRUE(cut.ok()) << cut.status();
  ASSERT_EQ(cut->detections.size(), 1u);
  EXPECT_NEAR(cut->detections[0].centroid.x(), 1.85, 0.4);
  // The rule needs the image: the same points as an unorganised cloud are
  // never cut.
  Frame unorganised = frame;
  PointCloud cloud = FrameCloud(frame);
  cloud.width = static_cast<int>(cloud.points.size());
  cloud.height = 1;
  unorganised.depth.reset();
  unorganised.labels.reset();
  unorganised.cloud = cloud;
  auto flat = CreateSupervoxelDetector(o, models)->Detect(unorganised, req);
  ASSERT_TRUE(flat.ok()) << flat.status();
  EXPECT_TRUE(flat->detections.empty());
}

TEST(BaselineTest, AcceptsAPersonSizedLowBoxAndRejectsATallOne) {
  Scene s;
  AddLyingPerson(&s, 2.5, 0.0, 1);
  s.boxes.push_back({{2.0, 1.5, 0.0}, {2.5, 2.0, 0.9}, 0});  // cabinet taller than the ROI
  // The camera sees the boxes' front faces only (their tops are at grazing
  // angles and thinned by the outlier filter), so the depth rule is relaxed.
  v1::DetectorOptions options;
  options.mutable_baseline()->set_min_width_m(0.03);
  auto r = CreateBaselineDetector(options)->Detect(RenderFrame(s, LevelCamera(1.16)));
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->clusters.size(), 2u);
  ASSERT_EQ(r->detections.size(), 1u);
  EXPECT_NEAR(r->detections[0].centroid.y(), 0.0, 0.3);
  EXPECT_NEAR(r->detections[0].centroid.x(), 2.4, 0.3);
  EXPECT_GT(r->detections[0].obb.extents.x(), 0.9);
}

TEST(ReferenceTest, MatchesTheFastPipelineOnPatchCount) {
  Scene s;
  AddLyingPerson(&s, 2.5, 0.0, 1);
  const Frame f = RenderFrame(s, LevelCamera(1.16));
  auto fast = CreateSupervoxelDetector({}, {})->Detect(f);
  auto ref = CreateReferenceDetector({}, {})->Detect(f);
  ASSERT_TRUE(fast.ok() && ref.ok());
  ASSERT_GT(ref->patches.size(), 5u);
  EXPECT_NEAR(static_cast<double>(fast->patches.size()), static_cast<double>(ref->patches.size()),
              0.3 * ref->patches.size());
}

}  // namespace
}  // namespace floorwatch
