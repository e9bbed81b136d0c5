// The renderer and the sensor model against analytic scenes.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/sim/mesh.h"
#include "core/sim/patrol.h"
#include "core/sim/renderer.h"
#include "core/sim/sensor.h"

namespace floorwatch::sim {
namespace {

CameraIntrinsics SmallCamera() { return {80, 60, 60.0, 60.0, 39.5, 29.5}; }

v1::SimSensorOptions SmallSensor() {
  v1::SimSensorOptions s;
  const CameraIntrinsics k = SmallCamera();
  s.set_width(k.width);
  s.set_height(k.height);
  s.set_fx(k.fx);
  s.set_fy(k.fy);
  s.set_cx(k.cx);
  s.set_cy(k.cy);
  return s;
}

// A camera at the origin looking along +x (map), level, 1 m up.
Pose LevelCamera() { return CameraPose(0, 0, 0, 1.0, 0, 0); }

// A large wall perpendicular to the optical axis at distance d.
void AddWall(Renderer* r, double d, Material m = Material::kDiffuse) {
  TriangleMesh wall = MakeBox({0.02f, 40.f, 40.f});
  wall.Transform(Eigen::Affine3f(Eigen::Translation3f(static_cast<float>(d) + 0.01f, 0.f, 1.f)));
  r->AddMesh(wall, m, 0);
}

TEST(RendererTest, PlaneAtKnownDistanceGivesThatDepthAtEveryPixel) {
  Renderer r;
  AddWall(&r, 2.5);
  r.Commit();
  const RayImage img = r.RenderIdeal(SmallCamera(), LevelCamera());
  for (size_t i = 0; i < img.depth.size(); ++i) {
    ASSERT_NEAR(img.depth[i], 2.5f, 1e-4f) << "pixel " << i;
    ASSERT_GE(img.geometry[i], 0);
  }
  // The centre pixel looks straight at the wall.
  EXPECT_NEAR(img.cos_incidence[29 * 80 + 39], 1.0f, 0.01f);
}

TEST(RendererTest, NoiselessSensorQuantisesThePlaneToMillimetres) {
  Renderer r;
  AddWall(&r, 1.8);
  r.Commit();
  DepthSensor sensor(SmallSensor(), v1::SimNoiseOptions());
  sensor.set_noise_enabled(false);
  DepthImage depth;
  LabelImage labels;
  sensor.Capture(r, LevelCamera(), 1, &depth, &labels);
  ASSERT_EQ(depth.data.size(), 80u * 60u);
  for (uint16_t v : depth.data) ASSERT_EQ(v, 1800);
}

TEST(RendererTest, BoxSilhouetteAndDepthMatchTheProjection) {
  Renderer r;
  // Box of 1.0 (y) x 0.5 (z) front face 2 m ahead, centred on the axis.
  TriangleMesh box = MakeBox({0.4f, 1.0f, 0.5f});
  box.Transform(Eigen::Affine3f(Eigen::Translation3f(2.2f, 0.f, 1.f)));
  r.AddMesh(box, Material::kDiffuse, 7);
  r.Commit();
  const CameraIntrinsics k = SmallCamera();
  const RayImage img = r.RenderIdeal(k, LevelCamera());
  int inside = 0, outside = 0;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      // Optical x right = map -y, optical y down = map -z: the face spans
      // |x| < 0.5 and |y| < 0.25 at z = 2.
      const double x = (u - k.cx) / k.fx * 2.0, y = (v - k.cy) / k.fy * 2.0;
      const size_t i = static_cast<size_t>(v) * k.width + u;
      if (std::abs(x) < 0.48 && std::abs(y) < 0.23) {
        EXPECT_NEAR(img.depth[i], 2.0f, 1e-4f);
        EXPECT_EQ(r.surface(img.geometry[i]).label, 7);
        ++inside;
      } else if (std::abs(x) > 0.52 || std::abs(y) > 0.27) {
        EXPECT_EQ(img.geometry[i], -1) << u << "," << v;
        EXPECT_EQ(img.depth[i], 0.0f);
        ++outside;
      }
    }
  }
  EXPECT_GT(inside, 100);
  EXPECT_GT(outside, 1000);
}

double DepthStdMm(double distance, const v1::SimNoiseOptions& noise) {
  Renderer r;
  AddWall(&r, distance);
  r.Commit();
  DepthSensor sensor(SmallSensor(), noise);
  DepthImage depth;
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int f = 0; f < 4; ++f) {
    sensor.Capture(r, LevelCamera(), 100 + f, &depth, nullptr);
    for (int v = 20; v < 40; ++v) {
      for (int u = 30; u < 50; ++u) {
        const uint16_t d = depth.at(u, v);
        if (d == 0) continue;
        // Depth error of a fronto-parallel plane, mm.
        const double e = d - distance * 1000.0;
        sum += e;
        sum2 += e * e;
        ++n;
      }
    }
  }
  const double mean = sum / n;
  return std::sqrt(sum2 / n - mean * mean);
}

TEST(SensorTest, NoiseGrowsFromMillimetresAtOneMetreToCentimetresAtFour) {
  v1::SimNoiseOptions noise;
  noise.set_flying_pixel_probability(0);
  const double s1 = DepthStdMm(1.0, noise);
  const double s4 = DepthStdMm(4.2, noise);
  EXPECT_GT(s1, 0.8);
  EXPECT_LT(s1, 2.5);
  EXPECT_GT(s4, 8.0);
  EXPECT_LT(s4, 25.0);
}

// Depth of a wall at 2 m with only the correlated error (no axial noise,
// no dropouts): statistics over the central pixels, mm.
struct WallStats {
  double std_mm = 0;          // spread of the depth over the pixels
  double step_std_mm = 0;     // spread of the difference of horizontal neighbours
};
WallStats CorrelatedWall(double correlated_sigma_1m_mm) {
  v1::SimNoiseOptions noise;
  noise.set_sigma_1m_mm(0.0);
  noise.set_dropout_probability(0.0);
  noise.set_flying_pixel_probability(0.0);
  noise.set_correlated_sigma_1m_mm(correlated_sigma_1m_mm);
  noise.set_correlated_cell_px(8);
  Renderer r;
  AddWall(&r, 2.0);
  r.Commit();
  DepthSensor sensor(SmallSensor(), noise);
  DepthImage depth;
  sensor.Capture(r, LevelCamera(), 7, &depth, nullptr);
  double s = 0, s2 = 0, d = 0, d2 = 0;
  int n = 0, m = 0;
  for (int v = 10; v < 50; ++v) {
    for (int u = 10; u < 70; ++u) {
      const double z = depth.at(u, v);
      s += z;
      s2 += z * z;
      ++n;
      const double step = depth.at(u + 1, v) - z;
      d += step;
      d2 += step * step;
      ++m;
    }
  }
  WallStats w;
  w.std_mm = std::sqrt(std::max(0.0, s2 / n - (s / n) * (s / n)));
  w.step_std_mm = std::sqrt(std::max(0.0, d2 / m - (d / m) * (d / m)));
  return w;
}

TEST(SensorTest, CorrelatedErrorBendsAFlatWallSmoothly) {
  const WallStats flat = CorrelatedWall(0.0);
  EXPECT_LT(flat.std_mm, 1.0);  // only the mm rounding of the oblique rays
  // 3 mm at 1 m -> about 8.5 mm at 2 m of smooth error: a large spread over
  // the wall, small differences between neighbouring pixels.
  const WallStats bent = CorrelatedWall(3.0);
  EXPECT_GT(bent.std_mm, 3.0);
  EXPECT_LT(bent.step_std_mm, bent.std_mm / 3);
}

TEST(SensorTest, CorrelatedErrorIsDrawnFromItsRangesPerSequence) {
  v1::SimNoiseOptions noise;
  noise.set_correlated_sigma_1m_mm(1.0);
  noise.set_correlated_cell_px(4);
  // Off: the fixed values, and no random number used.
  {
    Rng rng(3), untouched(3);
    const CorrelatedError e = DrawCorrelatedError(noise, &rng);
    EXPECT_DOUBLE_EQ(e.sigma_1m_mm, 1.0);
    EXPECT_EQ(e.cell_px, 4);
    EXPECT_EQ(rng.Next(), untouched.Next());
  }
  // On: sigma log-uniform in [1, 8] mm (median near the geometric mean,
  // sqrt 8 = 2.83), cells uniform over 4..12 px, every size drawn.
  noise.set_correlated_sigma_max_1m_mm(8.0);
  noise.set_correlated_cell_px_max(12);
  Rng rng(5);
  std::vector<double> sigmas;
  std::vector<int> cells(13, 0);
  for (int i = 0; i < 2000; ++i) {
    const CorrelatedError e = DrawCorrelatedError(noise, &rng);
    ASSERT_GE(e.sigma_1m_mm, 1.0);
    ASSERT_LE(e.sigma_1m_mm, 8.0);
    ASSERT_GE(e.cell_px, 4);
    ASSERT_LE(e.cell_px, 12);
    sigmas.push_back(e.sigma_1m_mm);
    ++cells[e.cell_px];
  }
  std::sort(sigmas.begin(), sigmas.end());
  EXPECT_NEAR(sigmas[sigmas.size() / 2], std::sqrt(8.0), 0.35);
  for (int c = 4; c <= 12; ++c) EXPECT_GT(cells[c], 2000 / 9 / 2) << c;
}

TEST(SensorTest, NoiseExponentsAreDrawnFromTheirRangesOnlyWhenOn) {
  v1::SimNoiseOptions noise;  // defaults: 1.5 and 0.5, no ranges
  {
    Rng rng(3), untouched(3);
    const CorrelatedError e = DrawCorrelatedError(noise, &rng);
    EXPECT_DOUBLE_EQ(e.sigma_exponent, 1.5);
    EXPECT_DOUBLE_EQ(e.incidence_exponent, 0.5);
    EXPECT_EQ(rng.Next(), untouched.Next());  // data made without ranges is unchanged
  }
  noise.set_sigma_exponent_max(2.2);
  noise.set_incidence_exponent_max(1.2);
  Rng rng(7);
  double lo_s = 9, hi_s = 0, lo_i = 9, hi_i = 0, sum_s = 0;
  for (int i = 0; i < 2000; ++i) {
    const CorrelatedError e = DrawCorrelatedError(noise, &rng);
    lo_s = std::min(lo_s, e.sigma_exponent);
    hi_s = std::max(hi_s, e.sigma_exponent);
    lo_i = std::min(lo_i, e.incidence_exponent);
    hi_i = std::max(hi_i, e.incidence_exponent);
    sum_s += e.sigma_exponent;
  }
  EXPECT_GE(lo_s, 1.5);
  EXPECT_LE(hi_s, 2.2);
  EXPECT_LT(lo_s, 1.55);  // uniform: both ends reached
  EXPECT_GT(hi_s, 2.15);
  EXPECT_NEAR(sum_s / 2000, 1.85, 0.03);
  EXPECT_GE(lo_i, 0.5);
  EXPECT_LE(hi_i, 1.2);
  EXPECT_LT(lo_i, 0.55);
  EXPECT_GT(hi_i, 1.15);
}

TEST(SensorTest, DisparityQuantisationPutsDepthsOnEqualDisparitySteps) {
  v1::SimNoiseOptions noise;
  noise.set_sigma_1m_mm(0.0);
  noise.set_dropout_probability(0.0);
  noise.set_flying_pixel_probability(0.0);
  noise.set_correlated_sigma_1m_mm(0.0);
  const double q = 0.0029;
  noise.set_disparity_step_per_m(q);
  for (const double wall : {1.5, 2.0, 3.1}) {
    Renderer r;
    AddWall(&r, wall);
    r.Commit();
    DepthSensor sensor(SmallSensor(), noise);
    DepthImage depth;
    sensor.Capture(r, LevelCamera(), 3, &depth, nullptr);
    const uint16_t centre = depth.at(40, 30);
    ASSERT_GT(centre, 0);
    // The nearest step of equal disparity to the true depth, in mm.
    const double expected = 1000.0 / (std::round(1.0 / (q * wall)) * q);
    EXPECT_NEAR(centre, expected, 1.0) << "wall at " << wall << " m";
    EXPECT_GT(std::abs(expected - wall * 1000.0), 0.0);
  }
}

// Lateral smoothing rounds a convex vertical edge (a box turned 45 degrees,
// its corner towards the camera) and leaves the flat faces beside it and a
// jump edge to the wall behind as they were.
TEST(SensorTest, LateralSmoothingRoundsACornerButKeepsAJumpEdge) {
  v1::SimNoiseOptions noise;
  noise.set_sigma_1m_mm(0.0);
  noise.set_dropout_probability(0.0);
  noise.set_flying_pixel_probability(0.0);
  noise.set_correlated_sigma_1m_mm(0.0);
  Renderer r;
  AddWall(&r, 3.0);
  TriangleMesh box = MakeBox({1.0f, 1.0f, 3.0f});
  // Corner (the +x+y edge turned towards -x) at 1.5 m on the optical axis.
  box.Transform(Eigen::Translation3f(1.5f + 0.5f * std::sqrt(2.0f), 0.f, 1.f) *
                Eigen::AngleAxisf(static_cast<float>(M_PI / 4), Eigen::Vector3f::UnitZ()));
  r.AddMesh(box, Material::kDiffuse, 0);
  r.Commit();
  auto row = [&](double sigma_px) {
    v1::SimNoiseOptions o = noise;
    o.set_lateral_smoothing_px(sigma_px);
    DepthSensor sensor(SmallSensor(), o);
    DepthImage depth;
    sensor.Capture(r, LevelCamera(), 3, &depth, nullptr);
    std::vector<int> v(80);
    for (int u = 0; u < 80; ++u) v[u] = depth.at(u, 29);
    return v;
  };
  const std::vector<int> sharp = row(0.0), smooth = row(2.0);
  // The apex: the nearest pixel of the row.
  const int apex = static_cast<int>(std::min_element(sharp.begin(), sharp.end()) - sharp.begin());
  ASSERT_NEAR(sharp[apex], 1500, 15);
  EXPECT_GT(smooth[apex], sharp[apex] + 3) << "the corner is rounded";
  // On the faces, well away from the apex and from the box's outline, the
  // depth is a linear ramp, which a symmetric average keeps.
  int outline_left = apex, outline_right = apex;
  while (outline_left > 0 && sharp[outline_left - 1] < 2500) --outline_left;
  while (outline_right < 79 && sharp[outline_right + 1] < 2500) ++outline_right;
  ASSERT_GT(apex - outline_left, 14);
  ASSERT_GT(outline_right - apex, 14);
  EXPECT_NEAR(smooth[apex - 8], sharp[apex - 8], 2);
  EXPECT_NEAR(smooth[apex + 8], sharp[apex + 8], 2);
  // The jump edge to the wall 1.3+ m behind: no pixel in between.
  for (int u = 0; u < 80; ++u) {
    EXPECT_TRUE(smooth[u] < 2500 || std::abs(smooth[u] - sharp[u]) <= 2) << "u " << u;
    EXPECT_TRUE(smooth[u] > 2500 || std::abs(smooth[u] - sharp[u]) <= 30) << "u " << u;
  }
}

TEST(SensorTest, NoReturnsNearerThanTheMinimumOrBeyondTheFarRange) {
  for (double d : {0.3, 9.0}) {
    Renderer r;
    AddWall(&r, d);
    r.Commit();
    DepthSensor sensor(SmallSensor(), v1::SimNoiseOptions());
    DepthImage depth;
    sensor.Capture(r, LevelCamera(), 3, &depth, nullptr);
    for (uint16_t v : depth.data) ASSERT_EQ(v, 0) << "distance " << d;
  }
}

TEST(SensorTest, GlassGivesFewerAndWrongerReturnsThanAWall) {
  Renderer glass, wall;
  AddWall(&glass, 2.0, Material::kGlass);
  AddWall(&wall, 2.0, Material::kDiffuse);
  glass.Commit();
  wall.Commit();
  DepthSensor sensor(SmallSensor(), v1::SimNoiseOptions());
  DepthImage dg, dw;
  sensor.Capture(glass, LevelCamera(), 5, &dg, nullptr);
  sensor.Capture(wall, LevelCamera(), 5, &dw, nullptr);
  int valid_g = 0, valid_w = 0;
  double err_g = 0;
  for (size_t i = 0; i < dg.data.size(); ++i) {
    valid_w += dw.data[i] > 0;
    if (dg.data[i] > 0) {
      ++valid_g;
      err_g += std::abs(dg.data[i] - 2000.0);
    }
  }
  EXPECT_GT(valid_w, static_cast<int>(0.95 * dw.data.size()));
  EXPECT_LT(valid_g, static_cast<int>(0.6 * dg.data.size()));
  ASSERT_GT(valid_g, 0);
  EXPECT_GT(err_g / valid_g, 20.0);  // mm: glass returns are far off the pane
}

TEST(SensorTest, SameSeedSameImageOtherSeedOtherNoise) {
  Renderer r;
  AddWall(&r, 3.0);
  r.Commit();
  DepthSensor sensor(SmallSensor(), v1::SimNoiseOptions());
  DepthImage a, b, c;
  sensor.Capture(r, LevelCamera(), 11, &a, nullptr);
  sensor.Capture(r, LevelCamera(), 11, &b, nullptr);
  sensor.Capture(r, LevelCamera(), 12, &c, nullptr);
  EXPECT_EQ(a.data, b.data);
  EXPECT_NE(a.data, c.data);
}

TEST(CameraPoseTest, LevelCameraLooksAlongTheHeadingWithYDown) {
  const Pose T = CameraPose(1.0, 2.0, M_PI / 2, 1.16, 0, 0);
  EXPECT_NEAR(T.translation().z(), 1.16, 1e-12);
  EXPECT_TRUE((T.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitY(), 1e-9));
  EXPECT_TRUE((T.linear() * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitZ(), 1e-9));
  EXPECT_TRUE((T.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitX(), 1e-9));
  // Negative pitch looks down.
  const Pose D = CameraPose(0, 0, 0, 1.0, -10, 0);
  EXPECT_LT((D.linear() * Eigen::Vector3d::UnitZ()).z(), -0.1);
}


TEST(SensorTest, SurfaceReliefIsFixedToTheSurfaceAndBoundedByItsAmplitude) {
  const SurfaceRelief relief{0.004f, 0.1f};
  double lo = 1, hi = -1;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3f p(0.013f * i, 0.5f + 0.007f * i, 0.3f);
    const float a = SurfaceReliefAt(relief, p, 3);
    // Deterministic: the same point of the same surface, the same bump.
    ASSERT_EQ(a, SurfaceReliefAt(relief, p, 3));
    ASSERT_LE(std::abs(a), 1.2f * relief.amplitude_m + 1e-6f);
    lo = std::min<double>(lo, a);
    hi = std::max<double>(hi, a);
  }
  // It does vary, by a good part of its amplitude, and other surfaces get
  // other bumps; no amplitude, no relief.
  EXPECT_GT(hi - lo, relief.amplitude_m);
  const Eigen::Vector3f p(0.31f, 0.72f, 0.2f);
  EXPECT_NE(SurfaceReliefAt(relief, p, 3), SurfaceReliefAt(relief, p, 4));
  EXPECT_EQ(SurfaceReliefAt(SurfaceRelief{0.0f, 0.1f}, p, 3), 0.0f);
}

TEST(SensorTest, ReliefMakesAFlatWallBumpyInNoiseFreeRendersToo) {
  // Noise-free capture of a wall with 5 mm relief: the depth varies by
  // millimetres, smoothly (neighbouring pixels differ little), and the
  // same in two captures (geometry, not noise).
  Renderer r;
  TriangleMesh wall = MakeBox({0.02f, 40.f, 40.f});
  wall.Transform(Eigen::Affine3f(Eigen::Translation3f(2.01f, 0.f, 1.f)));
  r.AddMesh(wall, Material::kDiffuse, 0, SurfaceRelief{0.005f, 0.15f});
  r.Commit();
  DepthSensor sensor(SmallSensor(), v1::SimNoiseOptions());
  sensor.set_noise_enabled(false);
  DepthImage a, b;
  sensor.Capture(r, LevelCamera(), 1, &a, nullptr);
  sensor.Capture(r, LevelCamera(), 2, &b, nullptr);
  EXPECT_EQ(a.data, b.data);
  int lo = 1 << 30, hi = 0;
  for (uint16_t v : a.data) {
    ASSERT_GT(v, 0);
    lo = std::min<int>(lo, v);
    hi = std::max<int>(hi, v);
  }
  EXPECT_GE(hi - lo, 4);   // mm
  EXPECT_LE(hi - lo, 14);  // 2 x 1.2 x 5 mm plus rounding
}

}  // namespace
}  // namespace floorwatch::sim
