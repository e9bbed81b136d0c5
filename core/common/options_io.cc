#include "core/common/options_io.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>

#include <google/protobuf/util/json_util.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include "absl/strings/str_cat.h"

namespace floorwatch {
namespace {

void AppendJsonString(const std::string& s, std::string* out) {
  out->push_back('"');
  for (char c : s) {
    switch (c) {
      case '"': out->append("\\\""); break;
      case '\\': out->append("\\\\"); break;
      case '\n': out->append("\\n"); break;
      case '\t': out->append("\\t"); break;
      case '\r': out->append("\\r"); break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", c);
          out->append(buf);
        } else {
          out->push_back(c);
        }
    }
  }
  out->push_back('"');
}

bool LooksLikeNumber(const std::string& s) {
  if (s.empty()) return false;
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return end != nullptr && *end == '\0' && s.find_first_of("xXnN") == std::string::npos;
}

constexpr char kNotAPlainKey[] = "a key must be a plain name, not a mapping, list or null";

void ToJson(const YAML::Node& node, std::string* out) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      out->push_back('{');
      bool first = true;
      for (const auto& kv : node) {
        if (!first) out->push_back(',');
        first = false;
        // A key that is a mapping, a list or null (YAML's `? {a: 1} : v`)
        // names no option. Refused here: as<std::string>() threw
        // TypedBadConversion, and naming it by its own JSON grew the
        // escaped text exponentially with the nesting (both found by
        // tests/fuzz).
        if (!kv.first.IsScalar()) throw YAML::Exception(kv.first.Mark(), kNotAPlainKey);
        AppendJsonString(kv.first.Scalar(), out);
        out->push_back(':');
        ToJson(kv.second, out);
      }
      out->push_back('}');
      break;
    }
    case YAML::NodeType::Sequence: {
      out->push_back('[');
      bool first = true;
      for (const auto& item : node) {
        if (!first) out->push_back(',');
        first = false;
        ToJson(item, out);
      }
      out->push_back(']');
      break;
    }
    case YAML::NodeType::Scalar: {
      const std::string s = node.Scalar();
      if (node.Tag() != "!" && (s == "true" || s == "false")) {
        out->append(s);
      } else if (node.Tag() != "!" && LooksLikeNumber(s)) {
        out->append(s);
      } else {
        AppendJsonString(s, out);
      }
      break;
    }
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      out->append("null");
      break;
  }
}

// Walks the node as its users do (aliases expanded, each time they occur)
// and stops at kMaxYamlDepth levels or kMaxYamlNodes nodes: a few lines of
// anchors and aliases expand to 10^12 nodes (a hang), and an anchor used
// inside itself makes a cycle (a stack overflow).
absl::Status CheckYamlBounded(const YAML::Node& node, const std::string& source, int depth,
                              size_t* visited) {
  if (depth > kMaxYamlDepth) {
    return absl::InvalidArgumentError(absl::StrCat(source, ":", node.Mark().line + 1,
                                                   ": YAML nested deeper than ", kMaxYamlDepth,
                                                   " levels (or an alias used inside its anchor)"));
  }
  if (++*visited > kMaxYamlNodes) {
    return absl::InvalidArgumentError(absl::StrCat(
        source, ": YAML has more than ", kMaxYamlNodes, " values (aliases counted each time they are used)"));
  }
  if (node.IsMap()) {
    for (const auto& kv : node) {
      if (absl::Status s = CheckYamlBounded(kv.first, source, depth + 1, visited); !s.ok()) return s;
      if (absl::Status s = CheckYamlBounded(kv.second, source, depth + 1, visited); !s.ok()) return s;
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) {
      if (absl::Status s = CheckYamlBounded(item, source, depth + 1, visited); !s.ok()) return s;
    }
  }
  return absl::OkStatus();
}

absl::Status CheckYamlKeysUniqueWithin(const YAML::Node& node, const std::string& source) {
  if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) {
        return absl::InvalidArgumentError(
            absl::StrCat(source, ":", kv.first.Mark().line + 1, ": ", kNotAPlainKey));
      }
      const std::string& key = kv.first.Scalar();
      if (!seen.insert(key).second) {
        return absl::InvalidArgumentError(absl::StrCat(source, ":", kv.first.Mark().line + 1,
                                                       ": key '", key, "' given twice"));
      }
      if (absl::Status s = CheckYamlKeysUniqueWithin(kv.second, source); !s.ok()) return s;
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) {
      if (absl::Status s = CheckYamlKeysUniqueWithin(item, source); !s.ok()) return s;
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status CheckYamlBounded(const YAML::Node& node, const std::string& source) {
  size_t visited = 0;
  return CheckYamlBounded(node, source, 0, &visited);
}

std::string YamlToJson(const YAML::Node& node) {
  std::string out;
  ToJson(node, &out);
  return out;
}

absl::Status MergeOptionsFromYamlNode(const YAML::Node& node, google::protobuf::Message* message,
                                      const std::string& source) {
  if (!node || node.IsNull()) return absl::OkStatus();
  if (!node.IsMap()) {
    return absl::InvalidArgumentError(absl::StrCat(source, ": options must be a YAML mapping"));
  }
  if (absl::Status s = CheckYamlBounded(node, source); !s.ok()) return s;
  std::string json;
  try {
    json = YamlToJson(node);
  } catch (const YAML::Exception& e) {
    return absl::InvalidArgumentError(absl::StrCat(source, ": ", e.what()));
  }
  std::unique_ptr<google::protobuf::Message> parsed(message->New());
  google::protobuf::util::JsonParseOptions opts;
  opts.ignore_unknown_fields = false;
  const auto status = google::protobuf::util::JsonStringToMessage(json, parsed.get(), opts);
  if (!status.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat(source, ": invalid options: ", std::string(status.message())));
  }
  message->MergeFrom(*parsed);
  return absl::OkStatus();
}

absl::Status CheckYamlKeysUnique(const YAML::Node& node, const std::string& source) {
  if (absl::Status s = CheckYamlBounded(node, source); !s.ok()) return s;
  try {
    return CheckYamlKeysUniqueWithin(node, source);
  } catch (const YAML::Exception& e) {
    return absl::InvalidArgumentError(absl::StrCat(source, ": ", e.what()));
  }
}

absl::Status MergeOptionsFromYaml(const std::string& yaml_text, google::protobuf::Message* message,
                                  const std::string& source) {
  YAML::Node node;
  try {
    node = YAML::Load(yaml_text);
  } catch (const YAML::DeepRecursion& e) {  // its message says "bad file"
    return absl::InvalidArgumentError(absl::StrCat(source, ":", e.mark.line + 1,
                                                   ": YAML nested too deeply"));
  } catch (const YAML::Exception& e) {
    return absl::InvalidArgumentError(absl::StrCat(source, ": YAML error at line ", e.mark.line + 1,
                                                   ": ", e.msg));
  }
  if (absl::Status s = CheckYamlKeysUnique(node, source); !s.ok()) return s;
  return MergeOptionsFromYamlNode(node, message, source);
}

absl::Status MergeOptionsFromYamlFile(const std::string& path, google::protobuf::Message* message) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": is a folder, not a YAML options file"));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return absl::NotFoundError(
        absl::StrCat(path, ": cannot open options file (", std::strerror(errno), ")"));
  }
  // Read in pieces, at most kMaxYamlFileBytes (a device such as /dev/zero
  // never ends).
  std::string text;
  char buf[65536];
  while (in.read(buf, sizeof(buf)) || in.gcount() > 0) {
    text.append(buf, static_cast<size_t>(in.gcount()));
    if (text.size() > kMaxYamlFileBytes) {
      return absl::InvalidArgumentError(absl::StrCat(
          path, ": larger than ", kMaxYamlFileBytes / (1 << 20), " MiB, not an options file"));
    }
  }
  if (in.bad()) return absl::DataLossError(absl::StrCat(path, ": read error"));
  return MergeOptionsFromYaml(text, message, path);
}

void FillDefaults(google::protobuf::Message* message) {
  using google::protobuf::FieldDescriptor;
  const google::protobuf::Descriptor* d = message->GetDescriptor();
  const google::protobuf::Reflection* r = message->GetReflection();
  for (int i = 0; i < d->field_count(); ++i) {
    const FieldDescriptor* f = d->field(i);
    if (f->is_repeated() || f->containing_oneof() != nullptr) continue;
    if (f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
      FillDefaults(r->MutableMessage(message, f));
      continue;
    }
    if (r->HasField(*message, f)) continue;
    switch (f->cpp_type()) {
      case FieldDescriptor::CPPTYPE_INT32: r->SetInt32(message, f, f->default_value_int32()); break;
      case FieldDescriptor::CPPTYPE_INT64: r->SetInt64(message, f, f->default_value_int64()); break;
      case FieldDescriptor::CPPTYPE_UINT32: r->SetUInt32(message, f, f->default_value_uint32()); break;
      case FieldDescriptor::CPPTYPE_UINT64: r->SetUInt64(message, f, f->default_value_uint64()); break;
      case FieldDescriptor::CPPTYPE_DOUBLE: r->SetDouble(message, f, f->default_value_double()); break;
      case FieldDescriptor::CPPTYPE_FLOAT: r->SetFloat(message, f, f->default_value_float()); break;
      case FieldDescriptor::CPPTYPE_BOOL: r->SetBool(message, f, f->default_value_bool()); break;
      case FieldDescriptor::CPPTYPE_ENUM: r->SetEnum(message, f, f->default_value_enum()); break;
      case FieldDescriptor::CPPTYPE_STRING: r->SetString(message, f, f->default_value_string()); break;
      case FieldDescriptor::CPPTYPE_MESSAGE: break;
    }
  }
}

std::string OptionsToJson(const google::protobuf::Message& message) {
  // proto2 fields that were never set are not printed by the JSON printer
  // (always_print_primitive_fields is for proto3 fields without presence),
  // so a copy with every declared default set is printed.
  std::unique_ptr<google::protobuf::Message> full(message.New());
  full->CopyFrom(message);
  FillDefaults(full.get());
  std::string out;
  google::protobuf::util::JsonPrintOptions opts;
  opts.always_print_primitive_fields = true;
  opts.preserve_proto_field_names = true;
  opts.add_whitespace = true;
  (void)google::protobuf::util::MessageToJsonString(*full, &out, opts);
  return out;
}

std::string SetOptionsToJson(const google::protobuf::Message& message) {
  std::string out;
  google::protobuf::util::JsonPrintOptions opts;
  opts.preserve_proto_field_names = true;
  (void)google::protobuf::util::MessageToJsonString(message, &out, opts);
  return out.empty() ? "{}" : out;
}

}  // namespace floorwatch
