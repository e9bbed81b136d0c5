// The trained models of the single-view detector as one folder:
//
//   models/<name>/patch.svm      libsvm model of the patch SVM (16 features)
//   models/<name>/patch.scale    its feature scaling
//   models/<name>/cluster.svm    libsvm model of the cluster SVM (9 features)
//   models/<name>/cluster.scale  its feature scaling
//   models/<name>/metadata.yaml  free-form YAML written by training; the keys
//                                read here are `feature_version` (int) and,
//                                optionally, `patch_threshold` and
//                                `cluster_threshold` (doubles) and
//                                `detector` (DetectorOptions the models
//                                were trained with, only the fields
//                                `floorwatch train --config` set).
//
//   FW_ASSIGN_OR_RETURN(ModelSet models, LoadModelSet("models/default"));
//   if (!models.has_cluster()) { ... only the patch SVM (training stage) ... }
//   FW_RETURN_IF_ERROR(SaveModelSet(models, "out/models/try1"));
//
// The cluster SVM is optional: a folder with only patch.{svm,scale} loads
// (the detector then returns clusters with their features, unclassified).
// Failure modes of LoadModelSet: NOT_FOUND (folder or patch model missing),
// DATA_LOSS (unreadable file or YAML; a metadata.yaml that is a folder,
// empty or not a mapping, has a key twice or a value of the wrong type,
// naming the key; a scale file whose max - min overflows or with more
// lines than its count), FAILED_PRECONDITION (feature_version
// or dimensions differ from core/features/feature_defs.h, or `detector`
// holds a key this build does not know).
//
// The detector options of a model set are part of it: a cluster SVM trained
// on clusters made with, say, 3 positive neighbours has never seen what the
// paper's 5 make. The detectors (core/detect/detector.h) therefore start
// from `detector_options` and apply the caller's options over it: a field
// the caller sets explicitly wins, every other field is the models', then
// the paper's default.
#ifndef FLOORWATCH_CORE_CLASSIFY_MODEL_SET_H_
#define FLOORWATCH_CORE_CLASSIFY_MODEL_SET_H_

#include <memory>
#include <optional>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/classify/svm.h"
#include "floorwatch/v1/options.pb.h"

namespace floorwatch {

struct ModelSet {
  std::shared_ptr<const SvmClassifier> patch;    // required for detection
  std::shared_ptr<const SvmClassifier> cluster;  // may be null
  std::string metadata_yaml;                     // metadata.yaml verbatim
  int feature_version = 0;                       // from metadata (0 = absent)
  std::optional<double> patch_threshold;         // overrides of the options
  std::optional<double> cluster_threshold;
  v1::DetectorOptions detector_options;          // metadata `detector`: set fields only
  std::string source;                            // folder it was loaded from

  bool has_patch() const { return patch && patch->trained(); }
  bool has_cluster() const { return cluster && cluster->trained(); }
};

absl::StatusOr<ModelSet> LoadModelSet(const std::string& dir);

// Creates `dir` if needed and writes the files of the models present. When
// metadata_yaml is empty a minimal one (feature_version) is written; when
// it lacks `feature_version`, that key is appended.
absl::Status SaveModelSet(const ModelSet& models, const std::string& dir);

// The default models folder relative to the repository root.
inline constexpr char kDefaultModelsDir[] = "models/default";

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_CLASSIFY_MODEL_SET_H_
