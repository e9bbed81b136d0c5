// Google Benchmark of the patch SVM's inner loop (rbf_kernel.h): the kernel
// values of one patch against the support vectors from their dot products,
// at the default model's size (about 7,700 support vectors; 16 features
// scaled to [-1, 1], gamma 0.5), and the exp alone. Run:
//
//   build/core/classify/rbf_kernel_benchmark
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <vector>

#include "core/classify/rbf_kernel.h"

namespace floorwatch {
namespace {

constexpr int kSupportVectors = 7748, kFeatures = 16;

struct Inputs {
  std::vector<float> dots, sv_norms;
  float x_norm = 0;
};

Inputs MakeInputs() {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> x(kFeatures);
  Inputs in;
  for (float& v : x) v = u(rng), in.x_norm += v * v;
  for (int j = 0; j < kSupportVectors; ++j) {
    float dot = 0, norm = 0;
    for (int f = 0; f < kFeatures; ++f) {
      const float s = u(rng);
      dot += s * x[f], norm += s * s;
    }
    in.dots.push_back(dot);
    in.sv_norms.push_back(norm);
  }
  return in;
}

void BM_RbfFromDots(benchmark::State& state) {
  const Inputs in = MakeInputs();
  std::vector<float> work(in.dots.size());
  for (auto _ : state) {
    std::copy(in.dots.begin(), in.dots.end(), work.begin());  // 31 kB, timed too
    RbfFromDots(work.data(), in.sv_norms.data(), kSupportVectors, in.x_norm, 0.5f);
    benchmark::DoNotOptimize(work.data());
  }
  state.SetItemsProcessed(state.iterations() * kSupportVectors);
}
BENCHMARK(BM_RbfFromDots);

void BM_ExpNonPositive(benchmark::State& state) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-20.0f, 0.0f);
  std::vector<float> args(kSupportVectors), work(kSupportVectors);
  for (float& v : args) v = u(rng);
  for (auto _ : state) {
    std::copy(args.begin(), args.end(), work.begin());  // timed too
    ExpNonPositive(work.data(), kSupportVectors);
    benchmark::DoNotOptimize(work.data());
  }
  state.SetItemsProcessed(state.iterations() * kSupportVectors);
}
BENCHMARK(BM_ExpNonPositive);

}  // namespace
}  // namespace floorwatch

BENCHMARK_MAIN();
