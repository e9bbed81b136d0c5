#include "server/detector_factory.h"

#include "absl/strings/str_cat.h"

#if defined(FLOORWATCH_HAVE_DETECT)
#include "core/classify/model_set.h"
#include "core/detect/detector.h"
#endif

namespace floorwatch::server {

absl::StatusOr<ServiceDeps> MakeDefaultDeps(const ServerConfig& config) {
#if defined(FLOORWATCH_HAVE_DETECT)
  auto models = LoadModelSet(config.models_dir());
  if (!models.ok()) return models.status();
  auto shared = std::make_shared<const ModelSet>(std::move(*models));
  ServiceDeps deps;
  const v1::DetectorOptions options = config.detector();
  // Checked here, once, with the models' own options under them: a bad
  // `detector:` block must stop the server at startup, not fail every
  // robot's frames with an error that blames the frame.
  if (absl::Status s = ValidateDetectorOptions(EffectiveDetectorOptions(options, *shared)); !s.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("config: ", s.message()));
  }
  deps.detector_factory = [shared, options]() { return CreateSupervoxelDetector(options, *shared); };
  v1::ModelInfo patch;
  patch.set_name("patch_svm");
  patch.set_path(config.models_dir() + "/patch.svm");
  (*patch.mutable_metadata())["metadata.yaml"] = shared->metadata_yaml;
  deps.models.push_back(patch);
  if (shared->has_cluster()) {
    v1::ModelInfo cluster;
    cluster.set_name("cluster_svm");
    cluster.set_path(config.models_dir() + "/cluster.svm");
    deps.models.push_back(cluster);
  }
  return deps;
#else
  return absl::UnimplementedError("this build has no single-view detector (core/detect)");
#endif
}

}  // namespace floorwatch::server
