// Google Benchmark of the window outlier filter's kernels (k_smallest.h) and
// of the whole filter (WindowOutlierFilter) on a synthetic organised frame,
// the detector's hottest code (docs/performance.md). Run:
//
//   build/core/preprocess/k_smallest_benchmark [--benchmark_filter=CountBand]
//
// Inputs are like the detector's: the 120 window distances of points on a
// surface 1-4 m away, laid out as the filter lays them out (11 rows of 12
// lanes = 132 values, the 12th lane and the centre "no value"), seen at
// 365 px focal length, tilted away from the camera by up to 70 degrees, with 2 mm noise;
// the trial thresholds are each window's own k-th distance scaled by a
// factor near 1 (the previous pixel's, as the filter passes it on).
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/preprocess/k_smallest.h"
#include "core/preprocess/preprocess.h"

namespace floorwatch {
namespace {

constexpr int kRadius = 5, kSide = 2 * kRadius + 1, kLanes = 12, kPadded = kSide * kLanes,
              kK = 50;
constexpr int kWindows = 1024;

struct Windows {
  std::vector<float> values;  // kWindows x kPadded
  std::vector<int> valid;
  std::vector<float> kth;    // each window's k-th smallest value
  std::vector<float> guess;  // a trial near it
};

const Windows& SurfaceWindows() {
  static const Windows w = [] {
    Windows out;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> range(1.0f, 4.0f), tilt(0.0f, 1.2f), u01(0.0f, 1.0f);
    std::normal_distribution<float> noise(0.0f, 0.002f);
    for (int n = 0; n < kWindows; ++n) {
      const float z = range(rng), pitch = z / 365.0f, stretch = 1.0f / std::cos(tilt(rng));
      std::vector<float> v(kPadded, kNoValue), sorted;
      for (int dv = -kRadius; dv <= kRadius; ++dv) {
        for (int du = -kRadius; du <= kRadius; ++du) {
          if (du == 0 && dv == 0) continue;
          if (u01(rng) < 0.05f) continue;  // no return there
          const float dx = du * pitch, dy = dv * pitch * stretch, dz = noise(rng);
          const float d = std::sqrt(dx * dx + dy * dy + dz * dz);
          v[(dv + kRadius) * kLanes + du + kRadius] = d;
          sorted.push_back(d);
        }
      }
      std::sort(sorted.begin(), sorted.end());
      out.kth.push_back(sorted[kK - 1]);
      out.guess.push_back(sorted[kK - 1] * (0.97f + 0.06f * u01(rng)));
      out.valid.push_back(static_cast<int>(sorted.size()));
      out.values.insert(out.values.end(), v.begin(), v.end());
    }
    return out;
  }();
  return w;
}

void BM_CountAndSumBelow(benchmark::State& state) {
  const Windows& w = SurfaceWindows();
  int n = 0;
  for (auto _ : state) {
    int c;
    float s;
    CountAndSumBelow(&w.values[n * kPadded], kPadded, w.guess[n], &c, &s);
    benchmark::DoNotOptimize(c);
    benchmark::DoNotOptimize(s);
    n = (n + 1) % kWindows;
  }
}
BENCHMARK(BM_CountAndSumBelow);

void BM_CountBand(benchmark::State& state) {
  const Windows& w = SurfaceWindows();
  int n = 0;
  for (auto _ : state) {
    int c, cb, ca;
    float s;
    const float t = w.guess[n];
    CountBand(&w.values[n * kPadded], kPadded, t, 0.98f * t, 1.02f * t, &c, &s, &cb, &ca);
    benchmark::DoNotOptimize(c + cb + ca);
    benchmark::DoNotOptimize(s);
    n = (n + 1) % kWindows;
  }
}
BENCHMARK(BM_CountBand);

void BM_SumOfKSmallest(benchmark::State& state) {
  const Windows& w = SurfaceWindows();
  int n = 0;
  for (auto _ : state) {
    float t;
    benchmark::DoNotOptimize(
        SumOfKSmallest(&w.values[n * kPadded], kPadded, w.valid[n], kK, w.guess[n], &t));
    n = (n + 1) % kWindows;
  }
}
BENCHMARK(BM_SumOfKSmallest);

void BM_SumOfKSmallestWithin(benchmark::State& state) {
  const Windows& w = SurfaceWindows();
  int n = 0;
  for (auto _ : state) {
    float t;
    benchmark::DoNotOptimize(SumOfKSmallestWithin(&w.values[n * kPadded], kPadded, w.valid[n], kK,
                                                  /*slack=*/2, /*band=*/0.02f, w.guess[n], &t));
    n = (n + 1) % kWindows;
  }
}
BENCHMARK(BM_SumOfKSmallestWithin);

// One point's window distances: 11 rows of 12 lanes from planar images.
void BM_WindowDistances(benchmark::State& state) {
  const int width = 64, height = 32;
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.0f, 0.002f);
  std::vector<float> X(width * height), Y(width * height), Z(width * height);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const float z = 2.0f + noise(rng);
      X[v * width + u] = z * (u - 32) / 365.0f;
      Y[v * width + u] = z * (v - 16) / 365.0f;
      Z[v * width + u] = z;
    }
  }
  std::vector<uint32_t> lane_ok(kSide * kLanes, 0);
  for (int j = 0; j < kSide; ++j) {
    for (int i = 0; i < kSide; ++i)
      lane_ok[j * kLanes + i] = (i == kRadius && j == kRadius) ? 0 : ~0u;
  }
  std::vector<float> out(kSide * kLanes);
  int u = kRadius;
  for (auto _ : state) {
    const int first = (16 - kRadius) * width + (u - kRadius);
    const int centre = 16 * width + u;
    int count;
    float sum;
    WindowDistances(X.data() + first, Y.data() + first, Z.data() + first, width, kSide, kLanes,
                    lane_ok.data(), X[centre], Y[centre], Z[centre], out.data(), &count, &sum);
    benchmark::DoNotOptimize(out.data());
    benchmark::DoNotOptimize(sum);
    u = u + 1 < width - kRadius - 1 ? u + 1 : kRadius;
  }
}
BENCHMARK(BM_WindowDistances);

// The whole filter on a 512 x 424 organised frame: a floor seen from 1.16 m,
// a wall at 4 m, a box, 3 % flying pixels (k = 50, 0.3 std, 11 x 11 window,
// range-normalised, slack 0 and 2 as PreprocessOptions sets them).
void BM_WindowOutlierFilter(benchmark::State& state) {
  const int w = 512, h = 424;
  const float fx = 365.5f, cx = 254.9f, cy = 205.4f, cam_h = 1.16f;
  std::mt19937 rng(11);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  std::vector<Eigen::Vector3f> points;
  std::vector<int> index(w * h, -1);
  std::vector<float> pitch, depth;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const float ry = (v - cy) / fx, rx = (u - cx) / fx;
      float z = 4.0f;                                                   // the wall
      if (ry > 0) z = std::min(z, cam_h / ry);                          // the floor
      if (rx > 0.1f && rx < 0.4f && ry > 0.05f) z = std::min(z, 2.0f);  // a box
      if (u01(rng) < 0.03f) z = 0.5f + 4.0f * u01(rng);                 // flying pixels
      if (z > 4.5f) continue;
      z += noise(rng) * 0.0015f * z * z;
      index[v * w + u] = static_cast<int>(points.size());
      points.emplace_back(rx * z, ry * z, z);
      pitch.push_back(z / fx);
      depth.push_back(z);
    }
  }
  const int slack = static_cast<int>(state.range(0));
  for (auto _ : state) {
    std::vector<bool> keep =
        WindowOutlierFilter(points, index, w, h, kK, 0.3, kRadius, 1, &pitch, &depth, slack);
    benchmark::DoNotOptimize(keep);
  }
  state.counters["points"] = static_cast<double>(points.size());
}
BENCHMARK(BM_WindowOutlierFilter)->Arg(0)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace floorwatch

BENCHMARK_MAIN();
