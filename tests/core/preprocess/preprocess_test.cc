#include "core/preprocess/preprocess.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <random>

#include <gtest/gtest.h>

namespace floorwatch {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(FitFloorPlaneTest, FindsATiltedPlaneAmongClutter) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  std::normal_distribution<float> noise(0.0f, 0.005f);
  const Eigen::Vector3d n = Eigen::AngleAxisd(4 * kDeg, Eigen::Vector3d::UnitX()) * Eigen::Vector3d::UnitZ();
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 3000; ++i) {
    const float x = u(rng), y = u(rng);
    const float z = static_cast<float>(-(n.x() * x + n.y() * y + 0.02) / n.z()) + noise(rng);
    pts.emplace_back(x, y, z);
  }
  for (int i = 0; i < 1000; ++i) pts.emplace_back(u(rng), u(rng), 0.3f + 0.1f * u(rng));  // clutter
  auto fit = FitFloorPlane(pts, Eigen::Vector3d::UnitZ(), 0.02, 100, 8.0, 300, 1);
  ASSERT_TRUE(fit.ok()) << fit.status();
  EXPECT_GT(fit->plane.normal.dot(n), std::cos(0.3 * kDeg));
  EXPECT_NEAR(fit->plane.d, 0.02, 0.005);
  // Too tilted for the limit: refused.
  EXPECT_FALSE(FitFloorPlane(pts, Eigen::Vector3d::UnitZ(), 0.02, 100, 2.0, 1500, 1).ok());
  // Anchored far from the plane: refused.
  const Eigen::Vector3d anchor(0, 0, 0.5);
  EXPECT_FALSE(FitFloorPlane(pts, Eigen::Vector3d::UnitZ(), 0.02, 100, 8.0, 1500, 1, &anchor, 0.08).ok());
}

// An organised cloud of a floor seen from a camera 1.2 m up, pitched down
// 20 degrees, plus a 0.3 m cube, in the optical frame.
PointCloud FloorCloud(Pose* T_map_camera, bool with_cube) {
  const int w = 160, h = 120;
  const double f = 120;
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(0, -1, 0);
  R.col(1) = Eigen::Vector3d(0, 0, -1);
  R.col(2) = Eigen::Vector3d(1, 0, 0);
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(20 * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix() * R;
  T.translation() = Eigen::Vector3d(0, 0, 1.2);
  *T_map_camera = T;
  PointCloud c;
  c.width = w;
  c.height = h;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector3d ray((u - w / 2.0) / f, (v - h / 2.0) / f, 1.0);
      const Eigen::Vector3d d = T.linear() * ray;
      double t = d.z() < 0 ? -1.2 / d.z() : -1;
      if (with_cube && d.x() > 0) {
        const double tc = (2.0 - 0.0) / d.x();  // front face x = 2
        const Eigen::Vector3d p = T.translation() + tc * d;
        if (std::abs(p.y()) < 0.15 && p.z() >= 0 && p.z() <= 0.3 && (t < 0 || tc < t)) t = tc;
      }
      c.points.push_back(t > 0 && t < 6 ? Eigen::Vector3f((t * ray).cast<float>())
                                        : Eigen::Vector3f::Constant(NAN));
    }
  }
  return c;
}

TEST(PreprocessTest, RemovesTheFloorAndKeepsTheObjectWithHeights) {
  Pose T;
  const PointCloud c = FloorCloud(&T, true);
  auto roi = Preprocess(c, T, v1::PreprocessOptions());
  ASSERT_TRUE(roi.ok()) << roi.status();
  EXPECT_TRUE(roi->near_floor.fitted);
  EXPECT_GT(roi->floor_points, 1000u);
  ASSERT_GT(roi->points.size(), 50u);
  for (size_t i = 0; i < roi->points.size(); ++i) {
    EXPECT_NEAR(roi->points[i].x(), 2.0f, 0.02f);
    EXPECT_GT(roi->height[i], 0.03f);
    EXPECT_LE(roi->height[i], 0.66f);
    EXPECT_NEAR(roi->height[i], roi->points[i].z(), 0.01f);
  }
}

TEST(PreprocessTest, APoseTranslationBeyondTheLimitIsInvalidArgument) {
  Pose T;
  const PointCloud c = FloorCloud(&T, true);
  // 4e38 is a finite double but beyond float: the work frame would be inf.
  for (double x : {2e6, 4e38, -1e300}) {
    Pose far = T;
    far.translation().x() = x;
    auto roi = Preprocess(c, far, v1::PreprocessOptions());
    EXPECT_EQ(roi.status().code(), absl::StatusCode::kInvalidArgument) << x;
    EXPECT_EQ(PreprocessReference(c, far, v1::PreprocessOptions()).status().code(),
              absl::StatusCode::kInvalidArgument)
        << x;
  }
  Pose shifted = T;
  shifted.translation().x() += 1e3;  // a large site is fine
  EXPECT_TRUE(Preprocess(c, shifted, v1::PreprocessOptions()).ok());
}

TEST(PreprocessTest, ToleratesAPitchErrorOfThePose) {
  Pose T;
  const PointCloud c = FloorCloud(&T, true);
  // The pose is 2 degrees off in pitch: far floor points are ~0.1 m off.
  Pose wrong = T;
  wrong.linear() = Eigen::AngleAxisd(2 * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix() * T.linear();
  auto roi = Preprocess(c, wrong, v1::PreprocessOptions());
  ASSERT_TRUE(roi.ok());
  EXPECT_TRUE(roi->near_floor.fitted);
  // The floor is refitted: no floor point survives, the cube does.
  EXPECT_GT(roi->points.size(), 50u);
  for (size_t i = 0; i < roi->points.size(); ++i) EXPECT_GT(roi->height[i], 0.03f);
  size_t near_cube = 0;
  for (const auto& p : roi->points) near_cube += std::abs(p.x() - 2.0f) < 0.15f;
  EXPECT_GT(near_cube, roi->points.size() * 9 / 10);
}

TEST(PreprocessTest, WithoutPoseFindsTheFloorFromTheLevelPrior) {
  Pose T;
  const PointCloud c = FloorCloud(&T, true);
  auto roi = Preprocess(c, std::nullopt, v1::PreprocessOptions());
  ASSERT_TRUE(roi.ok());
  EXPECT_TRUE(roi->floor_found);
  EXPECT_FALSE(roi->has_pose);
  // Camera height above the found floor.
  EXPECT_NEAR(roi->T_work_camera.translation().z(), 1.2, 0.02);
  EXPECT_GT(roi->points.size(), 50u);
}

TEST(PreprocessTest, ReferenceAgreesWithTheFastPath) {
  Pose T;
  const PointCloud c = FloorCloud(&T, true);
  auto fast = Preprocess(c, T, v1::PreprocessOptions());
  auto ref = PreprocessReference(c, T, v1::PreprocessOptions());
  ASSERT_TRUE(fast.ok() && ref.ok());
  EXPECT_TRUE(ref->near_floor.fitted);
  // Both keep the cube's face (x = 2 m). On this noise-free toy every point
  // has nearly the same window statistic, so the fast filter's threshold
  // (mean + outlier_window_stddev_mul = 0 std, calibrated on noisy frames
  // to remove what the stock 0.3 std test removes) drops more of the face's
  // edge points than the stock test: at least half survive.
  auto on_cube = [](const Roi& r) {
    int n = 0;
    for (const auto& p : r.points) n += std::abs(p.x() - 2.0f) < 0.05f;
    return n;
  };
  EXPECT_GT(on_cube(*ref), 100);
  EXPECT_GE(on_cube(*fast), on_cube(*ref) / 2);
  EXPECT_LE(fast->points.size(), ref->points.size() * 5 / 4);
}

TEST(WindowOutlierFilterTest, DropsAnIsolatedPointAndKeepsASurface) {
  const int w = 40, h = 40;
  std::vector<Eigen::Vector3f> pts;
  std::vector<int> index(w * h, -1);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      index[v * w + u] = static_cast<int>(pts.size());
      pts.emplace_back(0.005f * u, 0.005f * v, 2.0f);
    }
  }
  pts[20 * w + 20].z() = 1.5f;  // a flying pixel in the middle
  const auto keep = WindowOutlierFilter(pts, index, w, h, 50, 0.3, 6, 3);
  EXPECT_FALSE(keep[20 * w + 20]);
  int kept = 0;
  for (bool k : keep) kept += k;
  EXPECT_GT(kept, w * h * 3 / 4);
}

TEST(WindowOutlierFilterTest, AClumpWithoutNeighboursIsDroppedWhenThePitchIsKnown) {
  const int w = 40, h = 40;
  std::vector<Eigen::Vector3f> pts;
  std::vector<int> index(w * h, -1);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < 20; ++u) {  // a surface on the left half
      index[v * w + u] = static_cast<int>(pts.size());
      pts.emplace_back(0.005f * u, 0.005f * v, 2.0f);
    }
  }
  // A 4x4 clump of stray points on the right (a speck nearer the camera,
  // 4 mm apart), nothing else near it.
  std::vector<int> clump;
  for (int v = 28; v < 32; ++v) {
    for (int u = 32; u < 36; ++u) {
      index[v * w + u] = static_cast<int>(pts.size());
      clump.push_back(static_cast<int>(pts.size()));
      pts.emplace_back(0.004f * u, 0.004f * v, 1.2f);
    }
  }
  // Alone, the clump's few close companions make its mean distance small.
  // (The 4 inner points see no sampled candidate at 3 px steps and go.)
  const auto plain = WindowOutlierFilter(pts, index, w, h, 50, 0.0, 6, 3);
  int clump_kept = 0;
  for (int i : clump) clump_kept += plain[i];
  EXPECT_GE(clump_kept, 8);
  // With the pitch (5 mm per pixel here), the neighbours it lacks count at
  // the window's edge: the clump goes, the surface stays.
  const std::vector<float> pitch(pts.size(), 0.005f);
  const auto padded = WindowOutlierFilter(pts, index, w, h, 50, 0.0, 6, 3, &pitch);
  for (int i : clump) EXPECT_FALSE(padded[i]);
  int kept = 0;
  for (size_t i = 0; i < 20 * h; ++i) kept += padded[i];
  EXPECT_GT(kept, 20 * h / 2);
}

// A camera 1.2 m up pitched down 10 degrees (Kinect-like 512 x 424,
// f = 365.5), a floor and two identical 0.3 m high, 0.8 m wide boxes whose
// front faces stand 1.5 m and 4.0 m ahead, and a speck of 9 stray points
// floating 0.3 m in front of the far box (a flying-pixel clump).
PointCloud TwoBoxCloud(Pose* T_map_camera, std::vector<int>* speck) {
  const int w = 512, h = 424;
  const double f = 365.5;
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(0, -1, 0);
  R.col(1) = Eigen::Vector3d(0, 0, -1);
  R.col(2) = Eigen::Vector3d(1, 0, 0);
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(10 * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix() * R;
  T.translation() = Eigen::Vector3d(0, 0, 1.2);
  *T_map_camera = T;
  PointCloud c;
  c.width = w;
  c.height = h;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector3d ray((u - w / 2.0) / f, (v - h / 2.0) / f, 1.0);
      const Eigen::Vector3d d = T.linear() * ray;
      double t = d.z() < 0 ? -1.2 / d.z() : -1;
      for (double face : {1.5, 4.0}) {
        if (d.x() <= 0) continue;
        const double tc = face / d.x();
        const Eigen::Vector3d p = T.translation() + tc * d;
        if (std::abs(p.y()) < 0.4 && p.z() >= 0 && p.z() <= 0.3 && (t < 0 || tc < t)) t = tc;
      }
      c.points.push_back(t > 0 && t < 6 ? Eigen::Vector3f((t * ray).cast<float>())
                                        : Eigen::Vector3f::Constant(NAN));
    }
  }
  // The speck: 3 x 3 pixels 12 px left of the image centre column, at the
  // far box's mid height, put 0.3 m in front of the face.
  const Eigen::Vector3d mid = T.inverse() * Eigen::Vector3d(3.7, 0.0, 0.15);
  const int u0 = static_cast<int>(std::lround(f * mid.x() / mid.z() + w / 2.0));
  const int v0 = static_cast<int>(std::lround(f * mid.y() / mid.z() + h / 2.0));
  for (int dv = -1; dv <= 1; ++dv) {
    for (int du = -1; du <= 1; ++du) {
      const int u = u0 + du, v = v0 + dv;
      const Eigen::Vector3d ray((u - w / 2.0) / f, (v - h / 2.0) / f, 1.0);
      c.points[static_cast<size_t>(v) * w + u] = (mid.z() * ray).cast<float>();
      speck->push_back(v * w + u);
    }
  }
  return c;
}

// Points of a ROI on the box face `x` metres ahead, and on the speck.
int OnFace(const Roi& r, double x) {
  int n = 0;
  for (const auto& p : r.points) n += std::abs(p.x() - x) < 0.05;
  return n;
}
int OnSpeck(const Roi& r, const std::vector<int>& speck) {
  int n = 0;
  for (int px : r.pixel) n += std::count(speck.begin(), speck.end(), px) > 0;
  return n;
}

// The paper's test removes points that are sparse in metres, so everything
// far; range-normalised, it removes what is sparse for its range. Each
// filter on an organised cloud (fast window, stock-PCL reference): without
// the option the far face goes, with it the far face keeps most of its
// points, as the near one does; the speck goes either way. The voxel-centroid
// test of unorganised clouds keeps the far face already and ignores the
// option.
TEST(PreprocessTest, RangeNormalisedOutlierTestKeepsFarSurfacesAndDropsStrayPoints) {
  Pose T;
  std::vector<int> speck;
  const PointCloud organised = TwoBoxCloud(&T, &speck);
  // The same points unorganised (NaNs dropped), with each point's original
  // pixel kept aside to find the speck.
  PointCloud flat;
  std::vector<int> flat_speck;
  for (size_t i = 0; i < organised.points.size(); ++i) {
    if (!std::isfinite(organised.points[i].z())) continue;
    if (std::count(speck.begin(), speck.end(), static_cast<int>(i)) > 0) {
      flat_speck.push_back(static_cast<int>(flat.points.size()));
    }
    flat.points.push_back(organised.points[i]);
  }
  flat.width = static_cast<int>(flat.points.size());
  flat.height = 1;

  v1::PreprocessOptions paper;
  v1::PreprocessOptions normalised;
  normalised.set_outlier_range_normalised(true);
  // The fast window filter's calibrated threshold (the shipped models').
  paper.set_outlier_window_stddev_mul(0.05);
  normalised.set_outlier_window_stddev_mul(0.05);

  struct Case {
    const char* name;
    std::function<absl::StatusOr<Roi>(const v1::PreprocessOptions&)> run;
    const std::vector<int>* speck;
  };
  const std::vector<Case> cases = {
      {"fast", [&](const v1::PreprocessOptions& o) { return Preprocess(organised, T, o); }, &speck},
      {"unorganised", [&](const v1::PreprocessOptions& o) { return Preprocess(flat, T, o); },
       &flat_speck},
      {"reference",
       [&](const v1::PreprocessOptions& o) { return PreprocessReference(organised, T, o); },
       &speck},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    auto without = c.run(paper);
    auto with = c.run(normalised);
    ASSERT_TRUE(without.ok() && with.ok());
    // The faces' points before any outlier filter, for the shares.
    v1::PreprocessOptions none = normalised;
    none.set_outlier_range_normalised(false);
    none.set_outlier_stddev_mul(1e6);
    none.set_outlier_window_stddev_mul(1e6);
    auto all = c.run(none);
    ASSERT_TRUE(all.ok());
    const double near_all = OnFace(*all, 1.5), far_all = OnFace(*all, 4.0);
    ASSERT_GT(near_all, 1000);
    ASSERT_GT(far_all, 100);
    EXPECT_EQ(OnSpeck(*all, *c.speck), 9);
    const double far_without = OnFace(*without, 4.0) / far_all;
    const double far_with = OnFace(*with, 4.0) / far_all;
    const double near_with = OnFace(*with, 1.5) / near_all;
    EXPECT_EQ(OnSpeck(*without, *c.speck), 0);
    EXPECT_EQ(OnSpeck(*with, *c.speck), 0);
    if (c.speck == &flat_speck) {
      // 2 cm voxel centroids are 2 cm apart at every range up to where the
      // pixel pitch outgrows them (7 m at f = 365.5): the test already keeps
      // the far face, and the option leaves it as it is.
      EXPECT_GT(far_without, 0.7);
      EXPECT_EQ(with->points.size(), without->points.size());
      continue;
    }
    EXPECT_LT(far_without, 0.05);
    EXPECT_GT(far_with, 0.7);
    EXPECT_GT(near_with, 0.8);
  }
}

// PreprocessOptions::outlier_window_k_slack reaches the fast filter: on the
// two boxes, the exact search (0) and the default slack (2) keep nearly the
// same points, and not exactly the same ones.
TEST(PreprocessTest, TheKSlackOptionReachesTheWindowFilter) {
  Pose T;
  std::vector<int> speck;
  PointCloud cloud = TwoBoxCloud(&T, &speck);
  // Depth noise along the rays (a fixed seed), so the window distances are
  // not the regular grid's ties.
  std::mt19937 rng(3);
  std::normal_distribution<float> noise(0.0f, 0.004f);
  for (Eigen::Vector3f& p : cloud.points) {
    if (std::isfinite(p.z())) p *= 1.0f + noise(rng) / p.z();
  }
  v1::PreprocessOptions exact, slack;
  exact.set_outlier_range_normalised(true);
  slack.set_outlier_range_normalised(true);
  exact.set_outlier_window_k_slack(0);
  ASSERT_EQ(slack.outlier_window_k_slack(), 2);  // the default
  auto a = Preprocess(cloud, T, exact);
  auto b = Preprocess(cloud, T, slack);
  ASSERT_TRUE(a.ok() && b.ok());
  std::vector<int> pa = a->pixel, pb = b->pixel, only;
  std::sort(pa.begin(), pa.end());
  std::sort(pb.begin(), pb.end());
  std::set_symmetric_difference(pa.begin(), pa.end(), pb.begin(), pb.end(),
                                std::back_inserter(only));
  // 3 of 7,661 kept points when this test was written.
  EXPECT_GE(only.size(), 1u) << "the option changed nothing: is it passed on?";
  EXPECT_LT(only.size(), pa.size() / 200);
  EXPECT_GT(pa.size(), 5000u);
}

// A wall 2 m away on the left half of the image and 3 m away on the right,
// with depth noise of 5 mm along the rays (a fixed seed).
PointCloud StepWall(double noise_m, uint32_t seed) {
  PointCloud c;
  c.width = 40;
  c.height = 30;
  const double f = 60;
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, noise_m);
  for (int v = 0; v < c.height; ++v) {
    for (int u = 0; u < c.width; ++u) {
      const double z = (u < c.width / 2 ? 2.0 : 3.0) + n(rng);
      c.points.emplace_back(static_cast<float>((u - 19.5) / f * z), static_cast<float>((v - 14.5) / f * z),
                            static_cast<float>(z));
    }
  }
  return c;
}

double Rms(const std::vector<double>& e) {
  double s = 0;
  for (double x : e) s += x * x;
  return std::sqrt(s / static_cast<double>(e.size()));
}

TEST(SmoothedDepthsTest, AveragesTheNoiseAndKeepsADepthStep) {
  const PointCloud c = StepWall(0.005, 7);
  std::vector<int> pixels(c.points.size());
  for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<int>(i);
  // 5x5 window; the range weight at 2 m is 0.003 * 4 = 12 mm, at 3 m 27 mm,
  // far below the 1 m step.
  const std::vector<float> z = SmoothedDepths(c, pixels, 2, 0.003);
  ASSERT_EQ(z.size(), pixels.size());
  std::vector<double> raw, smooth;
  for (int v = 2; v < c.height - 2; ++v) {
    for (int u = 0; u < c.width; ++u) {
      const size_t i = static_cast<size_t>(v * c.width + u);
      const double truth = u < c.width / 2 ? 2.0 : 3.0;
      ASSERT_TRUE(std::isfinite(z[i]));
      // Beside the step each side keeps its own depth.
      EXPECT_NEAR(z[i], truth, 0.02) << u << "," << v;
      if (u >= 2 && u < c.width - 2 && std::abs(u - c.width / 2) > 2) {
        raw.push_back(c.points[i].z() - truth);
        smooth.push_back(z[i] - truth);
      }
    }
  }
  // A Gaussian window of 1 px over 5x5: the noise falls by more than half.
  EXPECT_LT(Rms(smooth), 0.5 * Rms(raw)) << Rms(smooth) << " vs " << Rms(raw);
  // Radius 0: the depth itself.
  const std::vector<float> same = SmoothedDepths(c, pixels, 0, 0.003);
  for (size_t i = 0; i < same.size(); ++i) EXPECT_EQ(same[i], c.points[i].z());
}

TEST(SmoothedDepthsTest, InvalidPixelsAreSkippedAndUnorganisedCloudsGetNaN) {
  PointCloud c = StepWall(0.0, 1);
  const int centre = 10 * c.width + 5;
  for (int du = -1; du <= 1; ++du) c.points[centre + c.width + du] = Eigen::Vector3f::Constant(NAN);
  const std::vector<float> z = SmoothedDepths(c, {centre, centre + c.width, -1, 1 << 30}, 2, 0.003);
  EXPECT_NEAR(z[0], 2.0f, 1e-5f);   // its invalid neighbours do not count
  EXPECT_TRUE(std::isnan(z[1]));    // an invalid pixel
  EXPECT_TRUE(std::isnan(z[2]));    // indices outside the image
  EXPECT_TRUE(std::isnan(z[3]));
  PointCloud flat = c;
  flat.width = static_cast<int>(c.points.size());
  flat.height = 1;
  EXPECT_TRUE(std::isnan(SmoothedDepths(flat, {centre}, 2, 0.003)[0]));
}

TEST(PreprocessTest, DepthSmoothingMovesPointsAlongTheirRaysAndTakesHeightsAgain) {
  Pose T;
  PointCloud c = FloorCloud(&T, true);
  // Depth noise of 8 mm along every ray.
  std::mt19937 rng(3);
  std::normal_distribution<float> n(0.0f, 0.008f);
  const PointCloud clean = c;
  for (auto& q : c.points) {
    if (IsFinite(q)) q *= 1.0f + n(rng) / q.norm();
  }
  v1::PreprocessOptions o;
  auto plain = Preprocess(c, T, o);
  o.set_depth_smoothing_radius_px(2);
  auto smoothed = Preprocess(c, T, o);
  ASSERT_TRUE(plain.ok() && smoothed.ok());
  ASSERT_GT(smoothed->points.size(), 50u);
  ASSERT_EQ(smoothed->points.size(), plain->points.size());  // same points kept, then moved
  std::vector<double> e_plain, e_smooth;
  const Eigen::Isometry3f T_camera_work = smoothed->T_work_camera.inverse().cast<float>();
  for (size_t i = 0; i < smoothed->points.size(); ++i) {
    ASSERT_EQ(smoothed->pixel[i], plain->pixel[i]);
    // Along the ray of its pixel.
    const Eigen::Vector3f ray = clean.points[smoothed->pixel[i]].normalized();
    const Eigen::Vector3f q = T_camera_work * smoothed->points[i];
    EXPECT_GT(q.normalized().dot(ray), 1.0f - 1e-5f);
    // Heights from the floor plane again (the floor is z = 0 here).
    EXPECT_NEAR(smoothed->height[i], smoothed->points[i].z(), 0.01f);
    e_plain.push_back(plain->points[i].x() - 2.0);  // the cube's front face, x = 2
    e_smooth.push_back(smoothed->points[i].x() - 2.0);
  }
  EXPECT_LT(Rms(e_smooth), 0.7 * Rms(e_plain)) << Rms(e_smooth) << " vs " << Rms(e_plain);
  // Off by default, and unorganised clouds are left as they are.
  PointCloud flat = c;
  flat.width = static_cast<int>(c.points.size());
  flat.height = 1;
  auto a = Preprocess(flat, T, o);
  o.set_depth_smoothing_radius_px(0);
  auto b = Preprocess(flat, T, o);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->points.size(), b->points.size());
  for (size_t i = 0; i < a->points.size(); ++i) EXPECT_EQ(a->points[i], b->points[i]);
}

TEST(EstimateFocalLengthTest, RecoversFxOfAnOrganisedCloud) {
  PointCloud c;
  c.width = 64;
  c.height = 48;
  const double fx = 365.5, cx = 31.5, cy = 23.5;
  for (int v = 0; v < c.height; ++v) {
    for (int u = 0; u < c.width; ++u) {
      const float z = 1.5f + 0.01f * u;
      c.points.emplace_back(static_cast<float>((u - cx) / fx * z), static_cast<float>((v - cy) / fx * z), z);
    }
  }
  EXPECT_NEAR(EstimateFocalLength(c), fx, 0.5);
  PointCloud flat;  // unorganised: unknown
  flat.points = c.points;
  flat.width = static_cast<int>(c.points.size());
  flat.height = 1;
  EXPECT_EQ(EstimateFocalLength(flat), 0.0);
}

}  // namespace
}  // namespace floorwatch
