#include "core/classify/model_set.h"

#include <cmath>

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "core/common/options_io.h"
#include "core/features/feature_defs.h"

namespace floorwatch {
namespace {

namespace fs = std::filesystem;

}  // namespace

absl::StatusOr<ModelSet> LoadModelSet(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return absl::NotFoundError(absl::StrCat(dir, ": no models folder"));
  ModelSet set;
  set.source = dir;
  const std::string meta_path = dir + "/metadata.yaml";
  // Without it the models would run without the options they were trained
  // with (another pre-processing, another neighbour rule) and no feature
  // version could be checked: refused rather than run differently.
  if (!fs::exists(meta_path, ec)) {
    return absl::FailedPreconditionError(absl::StrCat(
        meta_path, ": missing (floorwatch train writes it beside the SVMs: feature version and "
                   "the detector options the models were trained with)"));
  }
  {
    // A folder, an unreadable or empty file, or a document that is not a
    // mapping once loaded as "no metadata": the models then ran without the
    // detector options they were trained with and unchecked.
    if (fs::is_directory(meta_path, ec)) {
      return absl::DataLossError(absl::StrCat(meta_path, ": is a folder, not the models' metadata"));
    }
    std::ifstream in(meta_path, std::ios::binary);
    if (!in) return absl::DataLossError(absl::StrCat(meta_path, ": cannot be read"));
    std::stringstream ss;
    ss << in.rdbuf();
    set.metadata_yaml = ss.str();
    // The key being read, for a conversion error's message.
    std::string key;
    try {
      const YAML::Node meta = YAML::Load(set.metadata_yaml);
      if (!meta.IsMap()) {
        return absl::DataLossError(absl::StrCat(
            meta_path, ": not a YAML mapping (floorwatch train writes feature_version and the "
                       "detector options the models were trained with)"));
      }
      // A key given twice: yaml-cpp's lookup quietly takes one of them.
      if (absl::Status s = CheckYamlKeysUnique(meta, meta_path); !s.ok()) {
        return absl::DataLossError(s.message());
      }
      {
        key = "feature_version (an integer)";
        if (meta["feature_version"]) set.feature_version = meta["feature_version"].as<int>();
        key = "patch_threshold (a number)";
        if (meta["patch_threshold"]) set.patch_threshold = meta["patch_threshold"].as<double>();
        key = "cluster_threshold (a number)";
        if (meta["cluster_threshold"]) set.cluster_threshold = meta["cluster_threshold"].as<double>();
        key.clear();
        if (const YAML::Node d = meta["detector"]; d && !d.IsNull()) {
          if (absl::Status s = MergeOptionsFromYamlNode(d, &set.detector_options, meta_path + ": detector");
              !s.ok()) {
            return absl::FailedPreconditionError(absl::StrCat(
                s.message(), " (the models were trained with detector options this build cannot "
                             "apply; use a build that knows them or retrain)"));
          }
        }
      }
    } catch (const YAML::Exception& e) {
      if (!key.empty()) {
        return absl::DataLossError(absl::StrCat(meta_path, ":", e.mark.line + 1, ": ", key,
                                                " cannot be read: ", e.msg));
      }
      return absl::DataLossError(absl::StrCat(meta_path, ": ", e.what()));
    }
    for (const auto& [name, value] : {std::pair{"patch_threshold", set.patch_threshold},
                                      std::pair{"cluster_threshold", set.cluster_threshold}}) {
      if (value.has_value() && !(std::abs(*value) <= 100)) {
        return absl::DataLossError(
            absl::StrCat(meta_path, ": ", name, " ", *value, " is not a number in [-100, 100]"));
      }
    }
    if (set.feature_version != 0 && set.feature_version != kFeatureVersion) {
      return absl::FailedPreconditionError(
          absl::StrCat(meta_path, ": models use feature_version ", set.feature_version,
                       ", this build computes version ", kFeatureVersion, "; retrain them"));
    }
  }
  auto patch = SvmClassifier::Load(dir + "/patch.svm", dir + "/patch.scale");
  if (!patch.ok()) return patch.status();
  {
    // Table I's 16 features, 21 with the context, one more with the range;
    // the metadata must say which.
    const auto& co = set.detector_options.classifier();
    const bool context = co.patch_context_features();
    const bool range = co.patch_range_feature();
    const int expected = PatchFeatureCount(context, range);
    if (patch->dimensions() != expected) {
      return absl::FailedPreconditionError(absl::StrCat(
          dir, "/patch.svm has ", patch->dimensions(), " features, but its metadata.yaml says ",
          expected, " (detector.classifier.patch_context_features: ", context ? "true" : "false",
          ", patch_range_feature: ", range ? "true" : "false", "); this build knows ",
          PatchFeatureCount(false), " (Table I), ", PatchFeatureCount(true), " (with the context), ",
          PatchFeatureCount(false, true), " (with the range) or ", PatchFeatureCount(true, true),
          " (both)"));
    }
  }
  set.patch = std::make_shared<const SvmClassifier>(*std::move(patch));
  if (fs::exists(dir + "/cluster.svm", ec)) {
    auto cluster = SvmClassifier::Load(dir + "/cluster.svm", dir + "/cluster.scale");
    if (!cluster.ok()) return cluster.status();
    // Table II's 9 features, 15 with the height profile, 12 with the
    // context, 18 with both, one more with the range, two more with the
    // cut, seven more with the spread; the models' metadata (detector
    // options) must say the same.
    const auto& co = set.detector_options.classifier();
    const bool heights = co.cluster_height_features();
    const bool context = co.cluster_context_features();
    const bool range = co.cluster_range_feature();
    const bool cut = co.cluster_cut_features();
    const bool spread = co.cluster_spread_features();
    const int expected = ClusterFeatureCount(heights, context, range, cut, spread);
    if (cluster->dimensions() != expected) {
      return absl::FailedPreconditionError(absl::StrCat(
          dir, "/cluster.svm has ", cluster->dimensions(), " features, but its metadata.yaml says ",
          expected, " (detector.classifier.cluster_height_features: ", heights ? "true" : "false",
          ", cluster_context_features: ", context ? "true" : "false",
          ", cluster_range_feature: ", range ? "true" : "false",
          ", cluster_cut_features: ", cut ? "true" : "false",
          ", cluster_spread_features: ", spread ? "true" : "false", "); this build knows ",
          ClusterFeatureCount(false, false), " (the paper's), ", ClusterFeatureCount(true, false),
          " (with the height profile), ", ClusterFeatureCount(false, true), " (with the context), ",
          ClusterFeatureCount(true, true), " (both), one more of each with the range, two more "
          "with the cut and seven more with the spread"));
    }
    set.cluster = std::make_shared<const SvmClassifier>(*std::move(cluster));
  }
  return set;
}

absl::Status SaveModelSet(const ModelSet& models, const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return absl::InternalError(absl::StrCat(dir, ": cannot create: ", ec.message()));
  if (models.has_patch()) {
    if (absl::Status s = models.patch->Save(dir + "/patch.svm", dir + "/patch.scale"); !s.ok()) return s;
  }
  if (models.has_cluster()) {
    if (absl::Status s = models.cluster->Save(dir + "/cluster.svm", dir + "/cluster.scale"); !s.ok()) {
      return s;
    }
  }
  std::string meta = models.metadata_yaml;
  bool has_version = false;
  try {
    const YAML::Node node = meta.empty() ? YAML::Node() : YAML::Load(meta);
    has_version = node.IsMap() && node["feature_version"];
  } catch (const YAML::Exception& e) {
    return absl::InvalidArgumentError(absl::StrCat("metadata_yaml: ", e.what()));
  }
  if (!has_version) {
    if (!meta.empty() && meta.back() != '\n') meta.push_back('\n');
    absl::StrAppend(&meta, "feature_version: ", kFeatureVersion, "\n");
  }
  std::ofstream out(dir + "/metadata.yaml", std::ios::binary | std::ios::trunc);
  out << meta;
  out.close();
  if (!out) return absl::InternalError(absl::StrCat(dir, "/metadata.yaml: write failed"));
  return absl::OkStatus();
}

}  // namespace floorwatch
