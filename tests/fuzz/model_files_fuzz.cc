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

#include "absl/strings/str_cat.h"
#include "core/classify/model_set.h"
#include "core/features/feature_defs.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

std::string ValidModel() {
  std::string m =
      "svm_type c_svc\nkernel_type rbf\ngamma 0.5\nnr_class 2\ntotal_sv 2\nrho 0.1\n"
      "label 1 -1\nnr_sv 1 1\nSV\n";
  for (int sign : {1, -1}) {
    absl::StrAppend(&m, sign);
    for (int i = 1; i <= floorwatch::kPatchFeatureCount; ++i) absl::StrAppend(&m, " ", i, ":", 0.05 * sign * i);
    m += "\n";
  }
  return m;
}

std::string ValidScale() {
  std::string s = absl::StrCat("floorwatch-scale v1\n", floorwatch::kPatchFeatureCount, "\n");
  for (int i = 0; i < floorwatch::kPatchFeatureCount; ++i) absl::StrAppend(&s, "0 ", i + 1, "\n");
  return s;
}

std::string ValidMetadata() { return absl::StrCat("feature_version: ", floorwatch::kFeatureVersion, "\n"); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const std::string body(reinterpret_cast<const char*>(data) + 1, size - 1);
  const int which = data[0] % 3;
  floorwatch::fuzz::WriteScratch("patch.svm", which == 0 ? body : ValidModel());
  floorwatch::fuzz::WriteScratch("patch.scale", which == 1 ? body : ValidScale());
  floorwatch::fuzz::WriteScratch("metadata.yaml", which == 2 ? body : ValidMetadata());
  auto models = floorwatch::LoadModelSet(floorwatch::fuzz::ScratchDir());
  floorwatch::fuzz::Report("LoadModelSet", models);
  if (!models.ok() || !models->has_patch()) return 0;
  const std::vector<float> x(models->patch->dimensions(), 0.5f);
  const double d = models->patch->DecisionValue(x);
  // A loaded model is usable: a NaN here would be a NaN score downstream.
  if (std::isnan(d)) std::abort();
  return 0;
}
