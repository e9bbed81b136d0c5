// Helpers shared by the fuzz targets (tests/fuzz/README.md).
#ifndef FLOORWATCH_TESTS_FUZZ_FUZZ_UTIL_H_
#define FLOORWATCH_TESTS_FUZZ_FUZZ_UTIL_H_

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <utility>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/classify/model_set.h"
#include "core/geometry/types.h"
#include "tests/testing/temp_dir.h"

namespace floorwatch::fuzz {

// One scratch folder per process, removed at exit: the path-based readers
// (sequence files, maps, PCD, images, models) read what a target wrote.
inline const std::string& ScratchDir() {
  static auto* dir = new floorwatch::testing::TempDir();  // lives to exit
  static const bool registered = [] {
    std::atexit([] { delete dir; });
    return true;
  }();
  (void)registered;
  return dir->path();
}

// Writes `bytes` to ScratchDir()/name and returns the path; aborts when the
// file cannot be written (a broken scratch folder is not a finding).
inline std::string WriteScratch(const std::string& name, std::string_view bytes) {
  const std::string path = ScratchDir() + "/" + name;
  FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr || std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size()) std::abort();
  std::fclose(f);
  return path;
}

// The input cut at its first NUL byte: {before, after}; no NUL: {all, ""}.
inline std::pair<std::string_view, std::string_view> SplitAtNul(const uint8_t* data, size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const size_t nul = all.find('\0');
  if (nul == std::string_view::npos) return {all, {}};
  return {all.substr(0, nul), all.substr(nul + 1)};
}

// With FLOORWATCH_FUZZ_VERBOSE set, prints what a stage returned (for
// checking that the seeds reach the code behind the parsers, and for
// triage); silent otherwise, as fuzzing wants.
void Report(const char* stage, const absl::Status& status);
template <typename T>
void Report(const char* stage, const absl::StatusOr<T>& value) {
  Report(stage, value.status());
}

// A depth frame of a small scene, ray cast analytically: a floor, a
// body-sized box lying on it 2 m ahead and a low cabinet beside it, seen
// from 0.9 m up, pitched 20 degrees down, with its pose. `width` x `height`
// pixels at the Kinect v2's field of view. The seed of the frame targets and
// the fixed input of the option target.
Frame SyntheticFrame(int width, int height);
// The same frame as an organised XYZ cloud (NaN where there is no return).
Frame SyntheticCloudFrame(int width, int height);

// A small valid model folder's files: a 2-support-vector patch SVM over
// the patch features, its scaling and a metadata.yaml (the model_files
// target's fixed files and seeds).
std::string TinyPatchModel();
std::string TinyPatchScale();
std::string TinyMetadata();

// models/default, loaded once (aborts when missing: the targets need it).
const ModelSet& DefaultModels();

}  // namespace floorwatch::fuzz

#endif  // FLOORWATCH_TESTS_FUZZ_FUZZ_UTIL_H_
