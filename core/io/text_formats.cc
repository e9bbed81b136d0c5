#include "core/io/text_formats.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "core/common/options_io.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "absl/strings/ascii.h"
#include "core/common/status_macros.h"

namespace floorwatch {
namespace {

absl::Status LineError(const std::string& path, int line, const std::string& what) {
  return absl::InvalidArgumentError(absl::StrCat(path, ":", line, ": ", what));
}

// Splits a text file into (line number, fields) of its non-empty,
// non-comment lines.
struct TextLine {
  int number;
  std::vector<std::string> fields;
};

absl::StatusOr<std::vector<TextLine>> ReadTable(const std::string& path) {
  FW_ASSIGN_OR_RETURN(std::string text, ReadFileToString(path));
  std::vector<TextLine> lines;
  int number = 0;
  for (absl::string_view raw : absl::StrSplit(text, '\n')) {
    ++number;
    const size_t hash = raw.find('#');
    if (hash != absl::string_view::npos) raw = raw.substr(0, hash);
    raw = absl::StripAsciiWhitespace(raw);
    if (raw.empty()) continue;
    TextLine line{number, {}};
    for (absl::string_view f : absl::StrSplit(raw, absl::ByAnyChar(" \t,"), absl::SkipEmpty())) {
      line.fields.emplace_back(f);
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

bool ParseDouble(const std::string& s, double* out) {
  return absl::SimpleAtod(s, out) && std::isfinite(*out);
}

}  // namespace

const char* SequenceKindName(SequenceKind kind) {
  return kind == SequenceKind::kPatrol ? "patrol" : "static";
}

absl::StatusOr<std::string> ReadFileToString(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat(path, ": cannot open (", std::strerror(errno), ")"));
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return absl::DataLossError(absl::StrCat(path, ": read error"));
  return ss.str();
}

absl::Status WriteStringToFile(const std::string& path, const std::string& contents) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      return absl::PermissionDeniedError(
          absl::StrCat(path, ": cannot write (", std::strerror(errno), ")"));
    }
    out << contents;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      return absl::InternalError(absl::StrCat(path, ": write failed"));
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(tmp.c_str());  // leave nothing behind (e.g. `path` is a folder)
    return absl::InternalError(absl::StrCat(path, ": rename failed (", std::strerror(error), ")"));
  }
  return absl::OkStatus();
}

// ---- sequence.yaml ---------------------------------------------------------

absl::StatusOr<SequenceInfo> ParseSequenceYaml(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    return absl::InvalidArgumentError(
        absl::StrCat(source, ":", e.mark.line + 1, ": YAML syntax error: ", e.msg));
  }
  if (!root.IsMap()) {
    return absl::InvalidArgumentError(absl::StrCat(source, ": must be a YAML mapping"));
  }
  if (absl::Status s = CheckYamlKeysUnique(root, source); !s.ok()) return s;
  SequenceInfo info;
  bool have_format = false, have_camera = false;
  auto where = [&](const YAML::Node& n) {
    return absl::StrCat(source, ":", n.Mark().line + 1);
  };
  try {
    for (const auto& kv : root) {
      // Every key is a scalar: CheckYamlKeysUnique refused the others.
      const std::string key = kv.first.Scalar();
      const YAML::Node& value = kv.second;
      if (key == "format") {
        const std::string f = value.as<std::string>();
        if (f != kSequenceFormat) {
          return absl::InvalidArgumentError(absl::StrCat(
              where(kv.first), ": unsupported format '", f, "' (expected ", kSequenceFormat, ")"));
        }
        have_format = true;
      } else if (key == "name") {
        info.name = value.as<std::string>();
      } else if (key == "kind") {
        const std::string k = value.as<std::string>();
        if (k == "static") {
          info.kind = SequenceKind::kStatic;
        } else if (k == "patrol") {
          info.kind = SequenceKind::kPatrol;
        } else {
          return absl::InvalidArgumentError(
              absl::StrCat(where(kv.first), ": kind must be 'static' or 'patrol', got '", k, "'"));
        }
      } else if (key == "camera") {
        if (!value.IsMap()) {
          return absl::InvalidArgumentError(absl::StrCat(where(kv.first), ": camera must be a mapping"));
        }
        std::set<std::string> seen;
        for (const auto& c : value) {
          const std::string ck = c.first.Scalar();
          if (ck == "width") {
            info.camera.width = c.second.as<int>();
          } else if (ck == "height") {
            info.camera.height = c.second.as<int>();
          } else if (ck == "fx") {
            info.camera.fx = c.second.as<double>();
          } else if (ck == "fy") {
            info.camera.fy = c.second.as<double>();
          } else if (ck == "cx") {
            info.camera.cx = c.second.as<double>();
          } else if (ck == "cy") {
            info.camera.cy = c.second.as<double>();
          } else {
            return absl::InvalidArgumentError(
                absl::StrCat(where(c.first), ": unknown key 'camera.", ck, "'"));
          }
          seen.insert(ck);
        }
        for (const char* need : {"width", "height", "fx", "fy", "cx", "cy"}) {
          if (!seen.count(need)) {
            return absl::InvalidArgumentError(
                absl::StrCat(where(kv.first), ": camera lacks '", need, "'"));
          }
        }
        have_camera = true;
      } else if (key == "depth_scale") {
        info.depth_scale = value.as<double>();
        if (absl::Status s = ValidateDepthScale(info.depth_scale); !s.ok()) {
          return absl::InvalidArgumentError(absl::StrCat(where(kv.first), ": ", s.message()));
        }
      } else if (key == "map") {
        info.map = value.IsNull() ? "" : value.as<std::string>();
      } else {
        return absl::InvalidArgumentError(absl::StrCat(where(kv.first), ": unknown key '", key, "'"));
      }
    }
  } catch (const YAML::Exception& e) {
    return absl::InvalidArgumentError(
        absl::StrCat(source, ":", e.mark.line + 1, ": bad value: ", e.msg));
  }
  if (!have_format) return absl::InvalidArgumentError(absl::StrCat(source, ": missing 'format'"));
  if (!have_camera) return absl::InvalidArgumentError(absl::StrCat(source, ": missing 'camera'"));
  const absl::Status cam = info.camera.Validate();
  if (!cam.ok()) return Annotate(cam, source);
  return info;
}

absl::StatusOr<SequenceInfo> ReadSequenceYaml(const std::string& path) {
  FW_ASSIGN_OR_RETURN(std::string text, ReadFileToString(path));
  return ParseSequenceYaml(text, path);
}

absl::Status WriteSequenceYaml(const std::string& path, const SequenceInfo& info) {
  std::string s = absl::StrFormat(
      "format: %s\nname: %s\nkind: %s\ncamera:\n  width: %d\n  height: %d\n  fx: %.6g\n"
      "  fy: %.6g\n  cx: %.6g\n  cy: %.6g\ndepth_scale: %.6g\n",
      kSequenceFormat, info.name.empty() ? "unnamed" : info.name, SequenceKindName(info.kind),
      info.camera.width, info.camera.height, info.camera.fx, info.camera.fy, info.camera.cx,
      info.camera.cy, info.depth_scale);
  if (!info.map.empty()) absl::StrAppend(&s, "map: ", info.map, "\n");
  return WriteStringToFile(path, s);
}

// ---- depth.txt -------------------------------------------------------------

absl::StatusOr<std::vector<FrameEntry>> ReadDepthList(const std::string& path) {
  FW_ASSIGN_OR_RETURN(std::vector<TextLine> lines, ReadTable(path));
  std::vector<FrameEntry> out;
  out.reserve(lines.size());
  for (const TextLine& l : lines) {
    if (l.fields.size() != 2) {
      return LineError(path, l.number, "expected 'timestamp path'");
    }
    FrameEntry e;
    if (!ParseDouble(l.fields[0], &e.timestamp)) {
      return LineError(path, l.number, absl::StrCat("bad timestamp '", l.fields[0], "'"));
    }
    if (!out.empty() && e.timestamp <= out.back().timestamp) {
      return LineError(path, l.number,
                       absl::StrFormat("timestamp %.6f is not after the previous one (%.6f)",
                                       e.timestamp, out.back().timestamp));
    }
    e.path = l.fields[1];
    out.push_back(std::move(e));
  }
  return out;
}

absl::Status WriteDepthList(const std::string& path, const std::vector<FrameEntry>& frames) {
  std::string s = "# timestamp path\n";
  for (const FrameEntry& f : frames) absl::StrAppendFormat(&s, "%.6f %s\n", f.timestamp, f.path);
  return WriteStringToFile(path, s);
}

// ---- poses.txt -------------------------------------------------------------

absl::StatusOr<std::vector<TimedPose>> ReadPoses(const std::string& path) {
  FW_ASSIGN_OR_RETURN(std::vector<TextLine> lines, ReadTable(path));
  std::vector<TimedPose> out;
  out.reserve(lines.size());
  for (const TextLine& l : lines) {
    if (l.fields.size() != 8) {
      return LineError(path, l.number, "expected 'timestamp tx ty tz qx qy qz qw'");
    }
    double v[8];
    for (int i = 0; i < 8; ++i) {
      if (!ParseDouble(l.fields[i], &v[i])) {
        return LineError(path, l.number, absl::StrCat("bad number '", l.fields[i], "'"));
      }
    }
    const Eigen::Vector3d t(v[1], v[2], v[3]);
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);  // w, x, y, z
    const absl::Status ok = ValidatePose(t, q);
    if (!ok.ok()) return LineError(path, l.number, std::string(ok.message()));
    if (!out.empty() && v[0] <= out.back().timestamp) {
      return LineError(path, l.number, "timestamps must be strictly increasing");
    }
    out.push_back({v[0], MakePose(t, q)});
  }
  return out;
}

absl::Status WritePoses(const std::string& path, const std::vector<TimedPose>& poses) {
  std::string s = "# timestamp tx ty tz qx qy qz qw  (T_map_camera)\n";
  for (const TimedPose& p : poses) {
    const Eigen::Quaterniond q(p.T_map_camera.linear());
    const Eigen::Vector3d& t = p.T_map_camera.translation();
    absl::StrAppendFormat(&s, "%.6f %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n", p.timestamp, t.x(), t.y(),
                          t.z(), q.x(), q.y(), q.z(), q.w());
  }
  return WriteStringToFile(path, s);
}

const TimedPose* FindPose(const std::vector<TimedPose>& poses, double timestamp,
                          double tolerance_s) {
  auto it = std::lower_bound(poses.begin(), poses.end(), timestamp - tolerance_s,
                             [](const TimedPose& p, double t) { return p.timestamp < t; });
  if (it != poses.end() && std::abs(it->timestamp - timestamp) <= tolerance_s) return &*it;
  return nullptr;
}

// ---- people.txt ------------------------------------------------------------

absl::StatusOr<std::vector<PersonLocation>> ReadPeople(const std::string& path) {
  FW_ASSIGN_OR_RETURN(std::vector<TextLine> lines, ReadTable(path));
  std::vector<PersonLocation> out;
  std::set<int> ids;
  for (const TextLine& l : lines) {
    if (l.fields.size() != 3) return LineError(path, l.number, "expected 'id x y'");
    PersonLocation p;
    if (!absl::SimpleAtoi(l.fields[0], &p.id) || p.id <= 0) {
      return LineError(path, l.number, absl::StrCat("bad person id '", l.fields[0], "'"));
    }
    if (!ParseDouble(l.fields[1], &p.x) || !ParseDouble(l.fields[2], &p.y)) {
      return LineError(path, l.number, "bad coordinates");
    }
    if (!ids.insert(p.id).second) {
      return LineError(path, l.number, absl::StrCat("duplicate person id ", p.id));
    }
    out.push_back(p);
  }
  return out;
}

absl::Status WritePeople(const std::string& path, const std::vector<PersonLocation>& people) {
  std::string s = "# id x y  (map frame, metres)\n";
  for (const PersonLocation& p : people) absl::StrAppendFormat(&s, "%d %.4f %.4f\n", p.id, p.x, p.y);
  return WriteStringToFile(path, s);
}

}  // namespace floorwatch
