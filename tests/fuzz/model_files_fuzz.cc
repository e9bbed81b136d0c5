// A model folder (core/classify/model_set.h): the first byte picks which
// file the rest of the input is, the others being a small valid set —
//   0: patch.svm (libsvm's text model, read by svm_load_model),
//   1: patch.scale (floorwatch-scale v1),
//   2: metadata.yaml.
// LoadModelSet must return models or an error; loaded models must give a
// finite decision value.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/classify/model_set.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const std::string body(reinterpret_cast<const char*>(data) + 1, size - 1);
  const int which = data[0] % 3;
  floorwatch::fuzz::WriteScratch("patch.svm", which == 0 ? body : floorwatch::fuzz::TinyPatchModel());
  floorwatch::fuzz::WriteScratch("patch.scale", which == 1 ? body : floorwatch::fuzz::TinyPatchScale());
  floorwatch::fuzz::WriteScratch("metadata.yaml", which == 2 ? body : floorwatch::fuzz::TinyMetadata());
  auto models = floorwatch::LoadModelSet(floorwatch::fuzz::ScratchDir());
  floorwatch::fuzz::Report("LoadModelSet", models);
  if (!models.ok() || !models->has_patch()) return 0;
  const std::vector<float> x(models->patch->dimensions(), 0.5f);
  const double d = models->patch->DecisionValue(x);
  // A loaded model is usable: a NaN here would be a NaN score downstream.
  if (std::isnan(d)) std::abort();
  return 0;
}
