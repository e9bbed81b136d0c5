// floorwatch bench SEQUENCE [--json FILE] [--frames N] [--models DIR]
//   [--reference-frames M] [--config FILE] [--filter-agreement]
// Measures the single-view detector on one thread, frame by frame: the
// median and 99th percentile of every stage and the frame rate, and, in the
// same run on the same frames, the stock-PCL reference build of the same
// detector (crop -> SACSegmentation x2 -> StatisticalOutlierRemoval on the
// full-resolution cloud -> SupervoxelClustering -> same classifiers) and the
// speed-up. JSON per ../shared/docs/reports.md.
//
// --reference-frames M (default 0 = every run of --frames): the reference is
// slow, so it may run on the first M frames only; the speed-up always
// compares the same frames (`speedup_frames` in the JSON). With the default
// it equals pipeline fps / reference fps, as reports.md defines it; with a
// smaller M the pipeline's fps is of all its runs and the speed-up of the
// first M.
//
// --filter-agreement: on the reference frames, also runs the fast
// pre-processing twice, once with the window outlier filter and once with
// pcl::StatisticalOutlierRemoval on the same crop and floor removal, and
// prints how far the two kept-point sets agree (all points and person
// points, near and far of the floor split): the fast filter's fidelity to
// the paper's, measured directly rather than through F0.5.
#include <time.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <utility>

#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "client/commands.h"
#include "core/classify/model_set.h"
#include "core/classify/rbf_kernel.h"
#include "core/common/options_io.h"
#include "core/common/percentile.h"
#include "core/common/timer.h"
#include "core/detect/detector.h"
#include "core/io/sequence.h"
#include "core/preprocess/k_smallest.h"
#include "core/preprocess/preprocess.h"

namespace floorwatch::cli {
namespace {

struct BenchArgs {
  std::string sequence;
  std::string json;
  std::string models = kDefaultModelsDir;
  std::string config;
  int frames = 100;
  int reference_frames = 0;  // 0 = all of `frames`
  bool filter_agreement = false;
};

// Kept-point sets of the window filter and of the stock filter on the same
// crop and floor removal, summed over frames. Index 0: range < floor split,
// 1: farther.
struct FilterAgreement {
  int frames = 0;
  double both[2] = {0, 0}, fast_only[2] = {0, 0}, stock_only[2] = {0, 0};
  double person_both[2] = {0, 0}, person_fast_only[2] = {0, 0}, person_stock_only[2] = {0, 0};
};

// One band's figures: mean points per frame kept by both filters, by the
// window filter only and by the stock one only, and the agreement
// both / (both + either only); all points, then person points.
struct BandFigures {
  double both, window_only, stock_only, agreement;
  double person_both, person_window_only, person_stock_only, person_agreement;
};

BandFigures Band(const FilterAgreement& g, int b) {
  const double n = std::max(1, g.frames);
  const double all = g.both[b] + g.fast_only[b] + g.stock_only[b];
  const double pall = g.person_both[b] + g.person_fast_only[b] + g.person_stock_only[b];
  return {g.both[b] / n,        g.fast_only[b] / n,        g.stock_only[b] / n,
          all > 0 ? g.both[b] / all : 1.0,
          g.person_both[b] / n, g.person_fast_only[b] / n, g.person_stock_only[b] / n,
          pall > 0 ? g.person_both[b] / pall : 1.0};
}

// {"frames": F, "near": {...}, "far": {...}} with BandFigures' fields.
std::string AgreementJson(const FilterAgreement& g) {
  std::string out = absl::StrFormat("{\"frames\": %d", g.frames);
  const char* kBand[] = {"near", "far"};
  for (int b = 0; b < 2; ++b) {
    const BandFigures f = Band(g, b);
    absl::StrAppendFormat(
        &out,
        ", \"%s\": {\"both\": %.1f, \"window_only\": %.1f, \"stock_only\": %.1f, \"agreement\": %.4f, "
        "\"person_both\": %.1f, \"person_window_only\": %.1f, \"person_stock_only\": %.1f, "
        "\"person_agreement\": %.4f}",
        kBand[b], f.both, f.window_only, f.stock_only, f.agreement, f.person_both,
        f.person_window_only, f.person_stock_only, f.person_agreement);
  }
  return out + "}";
}

void AddAgreement(const Frame& frame, const v1::PreprocessOptions& o, FilterAgreement* a) {
  const PointCloud cloud = FrameCloud(frame);
  auto fast = Preprocess(cloud, frame.T_map_camera, o, OutlierFilter::kFast);
  auto stock = Preprocess(cloud, frame.T_map_camera, o, OutlierFilter::kStock);
  auto none = Preprocess(cloud, frame.T_map_camera, o, OutlierFilter::kNone);
  if (!fast.ok() || !stock.ok() || !none.ok()) return;
  std::vector<uint8_t> in(cloud.points.size(), 0);  // bit 0 fast, bit 1 stock
  for (int px : fast->pixel) in[px] |= 1;
  for (int px : stock->pixel) in[px] |= 2;
  const Eigen::Vector3d cam = none->T_work_camera.translation();
  for (size_t i = 0; i < none->pixel.size(); ++i) {
    const int px = none->pixel[i];
    const uint8_t f = in[px];
    if (f == 0) continue;
    const Eigen::Vector3d p = none->points[i].cast<double>();
    const int band = (p - cam).head<2>().norm() < o.floor_split_m() ? 0 : 1;
    const bool person = none->has_labels() && none->labels[i] != 0;
    double* cell = f == 3 ? a->both : f == 1 ? a->fast_only : a->stock_only;
    double* pcell = f == 3 ? a->person_both : f == 1 ? a->person_fast_only : a->person_stock_only;
    cell[band] += 1;
    if (person) pcell[band] += 1;
  }
  ++a->frames;
}

const char* const kStages[] = {"preprocess",       "supervoxels", "patch_features", "patch_svm",
                               "clustering",       "cluster_features", "cluster_svm", "total"};

double StageMs(const StageTimings& t, int s) {
  const double v[] = {t.preprocess_ms,  t.supervoxels_ms,       t.patch_features_ms,
                      t.patch_svm_ms,   t.clustering_ms,        t.cluster_features_ms,
                      t.cluster_svm_ms, t.total_ms};
  return v[s];
}

double Percentile(const std::vector<double>& v, double q) { return InterpolatedPercentile(v, q); }

double ThreadCpuMs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

double LoadAverage() {
  std::ifstream in("/proc/loadavg");
  double l = 0;
  in >> l;
  return l;
}

struct RunStats {
  int frames = 0;
  double wall_ms = 0;
  double cpu_ms = 0;
  double fps = 0;
  double cpu_fps = 0;
  std::vector<std::vector<double>> stage_ms = std::vector<std::vector<double>>(8);
  std::vector<double> run_wall_ms, run_cpu_ms;  // per run, in order
  double patches = 0, roi_points = 0, detections = 0;
  absl::Status first_error;  // of the first run that failed
};

// Wall and CPU time of the first `n` runs.
std::pair<double, double> FirstRunsMs(const RunStats& s, int n) {
  double wall = 0, cpu = 0;
  for (int i = 0; i < n && i < static_cast<int>(s.run_wall_ms.size()); ++i) {
    wall += s.run_wall_ms[i];
    cpu += s.run_cpu_ms[i];
  }
  return {wall, cpu};
}

RunStats Run(DetectorInterface* det, const std::vector<Frame>& frames, int n) {
  RunStats s;
  if (!frames.empty()) (void)det->Detect(frames[0], DetectRequest{false, false, false});  // warm-up
  for (int i = 0; i < n; ++i) {
    const Frame& f = frames[i % frames.size()];
    Stopwatch w;
    const double c0 = ThreadCpuMs();
    auto r = det->Detect(f, DetectRequest{true, false, false});
    const double cpu = ThreadCpuMs() - c0, wall = w.ElapsedMs();
    s.cpu_ms += cpu;
    s.wall_ms += wall;
    s.run_wall_ms.push_back(wall);
    s.run_cpu_ms.push_back(cpu);
    if (!r.ok()) {
      if (s.first_error.ok()) s.first_error = r.status();
      continue;
    }
    ++s.frames;
    for (int k = 0; k < 8; ++k) s.stage_ms[k].push_back(StageMs(r->timings, k));
    s.patches += r->patches.size();
    s.roi_points += r->roi_points;
    s.detections += r->detections.size();
  }
  s.fps = s.wall_ms > 0 ? 1000.0 * s.frames / s.wall_ms : 0.0;
  s.cpu_fps = s.cpu_ms > 0 ? 1000.0 * s.frames / s.cpu_ms : 0.0;
  return s;
}

std::string StagesJson(const RunStats& s) {
  std::vector<std::string> items;
  for (int k = 0; k < 7; ++k) {
    items.push_back(absl::StrFormat("\"%s\": {\"median_ms\": %.3f, \"p99_ms\": %.3f}", kStages[k],
                                    Percentile(s.stage_ms[k], 0.5), Percentile(s.stage_ms[k], 0.99)));
  }
  return absl::StrFormat(
      "{\"fps\": %.2f, \"cpu_fps\": %.2f, \"frames\": %d, \"total\": {\"median_ms\": %.3f, \"p99_ms\": %.3f}, "
      "\"mean_patches\": %.1f, \"mean_roi_points\": %.0f, \"stages\": {%s}}",
      s.fps, s.cpu_fps, s.frames, Percentile(s.stage_ms[7], 0.5), Percentile(s.stage_ms[7], 0.99),
      s.frames ? s.patches / s.frames : 0.0, s.frames ? s.roi_points / s.frames : 0.0,
      absl::StrJoin(items, ", "));
}

int RunBench(const BenchArgs& a) {
  v1::DetectorOptions options;
  if (!a.config.empty()) {
    if (auto s = MergeOptionsFromYamlFile(a.config, &options); !s.ok()) {
      std::cerr << "floorwatch bench: " << s.message() << "\n";
      return 1;
    }
  }
  ModelSet models;
  if (auto m = LoadModelSet(a.models); m.ok()) {
    models = *std::move(m);
  } else {
    std::cerr << "floorwatch bench: warning: no models (" << m.status().message()
              << "): the SVM and cluster stages are not exercised\n";
  }
  auto dirs = FindSequences(a.sequence);
  if (!dirs.ok()) {
    std::cerr << "floorwatch bench: " << dirs.status().message() << "\n";
    return 1;
  }
  std::vector<Frame> frames;
  int width = 0, height = 0;
  for (const std::string& dir : *dirs) {
    auto seq = Sequence::Open(dir);
    if (!seq.ok()) {
      std::cerr << "floorwatch bench: " << seq.status().message() << "\n";
      return 1;
    }
    for (size_t i = 0; i < seq->size() && static_cast<int>(frames.size()) < a.frames; ++i) {
      auto f = seq->LoadFrame(i);
      if (!f.ok()) {
        std::cerr << "floorwatch bench: " << f.status().message() << "\n";
        return 1;
      }
      width = seq->info().camera.width;
      height = seq->info().camera.height;
      frames.push_back(*std::move(f));
    }
  }
  if (frames.empty()) {
    std::cerr << "floorwatch bench: no frames in " << a.sequence << "\n";
    return 1;
  }
  const int n = std::max<int>(a.frames, 1);
  const int nref = a.reference_frames == 0 ? n : std::min(a.reference_frames, n);
  auto fast = CreateSupervoxelDetector(options, models);
  auto ref = CreateReferenceDetector(options, models);
  const double load_before = LoadAverage();
  // The hot passes' SIMD path (k_smallest.h, rbf_kernel.h): both follow the
  // same rule (the CPU, FLOORWATCH_SIMD), and give the same results.
  const std::string simd = KSmallestUsesAvx2() == RbfKernelUsesAvx2()
                               ? (KSmallestUsesAvx2() ? "avx2" : "sse2")
                               : "mixed";
  std::cout << absl::StrFormat(
      "bench: %d distinct frames %dx%d, %d runs (reference %d), 1 thread, %s paths, load "
      "average %.2f\n",
      frames.size(), width, height, n, nref, simd, load_before);
  const RunStats ps = Run(fast.get(), frames, n);
  const RunStats rs = Run(ref.get(), frames, nref);
  // A benchmark of runs that failed measures nothing.
  for (const RunStats* s : {&ps, &rs}) {
    if (!s->first_error.ok()) {
      std::cerr << "floorwatch bench: a run failed: " << s->first_error << "\n";
      return 1;
    }
  }
  // The speed-up compares the same frames: the reference ran on the first
  // nref of the fast run's frames, so the fast time of those runs is used.
  const auto [fast_wall, fast_cpu] = FirstRunsMs(ps, nref);
  const auto [ref_wall, ref_cpu] = FirstRunsMs(rs, nref);
  const double speedup = fast_wall > 0 ? ref_wall / fast_wall : 0.0;
  const double cpu_speedup = fast_cpu > 0 ? ref_cpu / fast_cpu : 0.0;
  const double load_after = LoadAverage();
  FilterAgreement agreement;
  if (a.filter_agreement) {
    // The pre-processing the detector runs: the models' recorded options
    // under --config's.
    const v1::PreprocessOptions pre = EffectiveDetectorOptions(options, models).preprocess();
    for (int i = 0; i < nref; ++i) AddAgreement(frames[i % frames.size()], pre, &agreement);
  }
  std::cout << absl::StrFormat("%-18s %12s %10s %12s %10s\n", "stage", "fast median", "fast p99",
                               "ref median", "ref p99");
  for (int k = 0; k < 8; ++k) {
    std::cout << absl::StrFormat("%-18s %9.2f ms %7.2f ms %9.2f ms %7.2f ms\n", kStages[k],
                                 Percentile(ps.stage_ms[k], 0.5), Percentile(ps.stage_ms[k], 0.99),
                                 Percentile(rs.stage_ms[k], 0.5), Percentile(rs.stage_ms[k], 0.99));
  }
  std::cout << absl::StrFormat(
      "fast: %.2f fps wall, %.2f fps of thread CPU time (%.0f roi points, %.1f patches, %.2f "
      "detections per frame)\n"
      "reference: %.2f fps wall, %.2f fps CPU\n"
      "speed-up on the same %d frames: %.2fx wall, %.2fx CPU\n"
      "load average %.2f -> %.2f (wall figures include waiting for a core on a busy machine)\n",
      ps.fps, ps.cpu_fps, ps.frames ? ps.roi_points / ps.frames : 0.0,
      ps.frames ? ps.patches / ps.frames : 0.0, ps.frames ? ps.detections / ps.frames : 0.0, rs.fps,
      rs.cpu_fps, nref, speedup, cpu_speedup, load_before, load_after);
  if (a.filter_agreement && agreement.frames > 0) {
    const FilterAgreement& g = agreement;
    std::cout << absl::StrFormat(
        "outlier filter against pcl::StatisticalOutlierRemoval on the same ROI, %d frames, "
        "points per frame kept by both / window only / stock only:\n",
        g.frames);
    const char* kBand[] = {"nearer than the floor split", "farther"};
    for (int b = 0; b < 2; ++b) {
      const BandFigures f = Band(g, b);
      std::cout << absl::StrFormat(
          "  %-28s all %8.0f / %6.0f / %6.0f (agreement %.3f)   person %7.0f / %5.0f / %5.0f "
          "(agreement %.3f)\n",
          kBand[b], f.both, f.window_only, f.stock_only, f.agreement, f.person_both,
          f.person_window_only, f.person_stock_only, f.person_agreement);
    }
  }
  if (!a.json.empty()) {
    std::ofstream out(a.json, std::ios::trunc);
    out << absl::StrFormat(
        "{\"frames\": %d, \"width\": %d, \"height\": %d, \"threads\": 1, \"models\": \"%s\", "
        "\"pipeline\": %s, \"reference\": %s, \"speedup\": %.3f, \"cpu_speedup\": %.3f, "
        "\"speedup_frames\": %d, \"simd\": \"%s\", \"load_average\": [%.2f, %.2f]%s}\n",
        ps.frames, width, height, models.has_patch() ? a.models : "", StagesJson(ps),
        StagesJson(rs), speedup, cpu_speedup, nref, simd, load_before, load_after,
        a.filter_agreement ? ", \"filter_agreement\": " + AgreementJson(agreement) : "");
    if (!out) {
      std::cerr << "floorwatch bench: cannot write " << a.json << "\n";
      return 1;
    }
  }
  return 0;
}

}  // namespace

void RegisterBenchCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<BenchArgs>();
  auto* sub = app.add_subcommand("bench", "Measure the detector's speed against the stock-PCL build");
  sub->add_option("sequence", args->sequence, "Sequence folder (or dataset)")->required();
  sub->add_option("--json", args->json, "Write the figures as JSON to FILE");
  sub->add_option("--frames", args->frames, "Frames to run (cycled if the sequence is shorter)")
      ->check(CLI::Range(1, 1000000));
  sub->add_option("--reference-frames", args->reference_frames,
                  "Frames for the (slow) reference, the first of --frames (default 0 = all: the "
                  "speed-up is then pipeline fps / reference fps)")
      ->check(CLI::Range(0, 1000000));
  sub->add_option("--models", args->models, "Models folder (default models/default)");
  sub->add_option("--config", args->config, "YAML DetectorOptions");
  sub->add_flag("--filter-agreement", args->filter_agreement,
                "On the reference frames, compare the points the window outlier filter and "
                "the stock StatisticalOutlierRemoval keep");
  sub->callback([args, exit_code] { *exit_code = RunBench(*args); });
}

}  // namespace floorwatch::cli
