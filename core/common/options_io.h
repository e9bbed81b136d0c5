// Loading option messages (proto/floorwatch/v1/options.proto) from YAML.
//
// The YAML document is converted to JSON and parsed with protobuf's JSON
// parser, which rejects unknown fields: a misspelt key is an error, never a
// silently ignored setting (see the Cartographer options style).
//
//   floorwatch::v1::DetectorOptions opts;   // the paper's defaults
//   FW_RETURN_IF_ERROR(MergeOptionsFromYamlFile("detector.yaml", &opts));
#ifndef FLOORWATCH_CORE_COMMON_OPTIONS_IO_H_
#define FLOORWATCH_CORE_COMMON_OPTIONS_IO_H_

#include <cstddef>
#include <string>

#include <google/protobuf/message.h>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace YAML {
class Node;
}

namespace floorwatch {

// Merges the fields present in `yaml_text` into `message` (fields absent
// keep their current value). INVALID_ARGUMENT on a YAML syntax error, an
// unknown key or a value of the wrong type; `source` names the input in the
// message.
absl::Status MergeOptionsFromYaml(const std::string& yaml_text, google::protobuf::Message* message,
                                  const std::string& source = "options");
absl::Status MergeOptionsFromYamlNode(const YAML::Node& node, google::protobuf::Message* message,
                                      const std::string& source = "options");
// As above from a file: NOT_FOUND when it cannot be opened, INVALID_ARGUMENT
// when it is a folder or larger than kMaxYamlFileBytes.
absl::Status MergeOptionsFromYamlFile(const std::string& path, google::protobuf::Message* message);

// Sets every singular field that is not set, in the message and its
// sub-messages, to its declared default (proto2 [default = ...]); repeated
// fields and oneof members are left as they are. The getters return what
// they did, but has_*() becomes true: code that falls back to another value
// when a field is unset (a models' threshold, a preset's pitch) no longer
// does, and the message used as an overlay (MergeFrom) sets every field.
// So fill only a copy that has already had every such fallback applied,
// for printing (OptionsToJson).
void FillDefaults(google::protobuf::Message* message);

// The message as YAML-compatible JSON, every field with its value (declared
// defaults included, as FillDefaults), for printing the effective
// configuration.
std::string OptionsToJson(const google::protobuf::Message& message);

// Only the fields set in the message (proto2 presence), as one line of
// JSON ("{}" when none is set): what a YAML options file that produced it
// would say, e.g. {"classifier": {"min_positive_neighbours": 3}}.
std::string SetOptionsToJson(const google::protobuf::Message& message);

// Limits of an options (or dataset) YAML document: file size, nesting and
// values with aliases expanded each time they are used (a few lines of
// anchors expand to 10^12 values; an alias inside its own anchor is a cycle).
inline constexpr size_t kMaxYamlFileBytes = 16u << 20;
inline constexpr int kMaxYamlDepth = 64;
inline constexpr size_t kMaxYamlNodes = 1000000;

// INVALID_ARGUMENT naming `source` when the document nests deeper than
// kMaxYamlDepth or holds more than kMaxYamlNodes values, aliases expanded.
absl::Status CheckYamlBounded(const YAML::Node& node, const std::string& source);

// INVALID_ARGUMENT naming `source`, the key and its line when a mapping in
// `node` (at any depth) has the same key twice: yaml-cpp keeps both and a
// lookup quietly takes one of them. Checks CheckYamlBounded first.
absl::Status CheckYamlKeysUnique(const YAML::Node& node, const std::string& source);

// Converts a YAML node to JSON text (maps, sequences, scalars: numbers and
// booleans are emitted bare, other scalars quoted).
std::string YamlToJson(const YAML::Node& node);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_COMMON_OPTIONS_IO_H_
