#include "core/io/pcd_io.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/lzf.h>
#include <pcl/io/pcd_io.h>

#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "core/io/text_formats.h"

namespace floorwatch {
namespace {

// The header of a PCD v0.7 file, as ParsePcdHeader read it.
struct PcdField {
  std::string name;
  int size = 4;      // bytes per value: 1, 2, 4 or 8
  char type = 'F';   // F (float), I (signed), U (unsigned)
  int count = 1;     // values per point
  size_t offset = 0; // bytes from the start of a point (binary)
};
struct PcdHeader {
  std::vector<PcdField> fields;
  long width = -1, height = -1;
  std::string encoding;
  size_t point_step = 0;        // bytes per point (binary)
  size_t values_per_point = 0;  // numbers per point (ascii)
  size_t data_pos = 0;          // first byte after the DATA line
  size_t points() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
  const PcdField* Find(const std::string& name) const {
    for (const PcdField& f : fields) {
      if (f.name == name) return &f;
    }
    return nullptr;
  }
};

// Reads the header of `data` (the whole file) and checks it against the
// data's size. The data is decoded here too (DecodePcd), not by PCL's
// PCDReader: tests/fuzz found three inputs that crashed PCL's reader (a
// header line of only blanks read through a null pointer; a binary body
// PCL took for a 100 TB string) where this refuses them with an error.
absl::StatusOr<PcdHeader> ParsePcdHeader(const std::string& path, const std::string& data) {
  PcdHeader h;
  size_t pos = 0;
  std::vector<std::string> names, sizes, types, counts;
  std::set<std::string> seen_keys;
  long points = -1;
  auto bad = [&](const std::string& why) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": not a valid PCD file (", why, ")"));
  };
  while (pos < data.size() && h.encoding.empty()) {
    size_t eol = data.find('\n', pos);
    if (eol == std::string::npos) eol = data.size();
    std::string line = data.substr(pos, eol - pos);
    pos = eol + 1;
    if (line.empty()) continue;
    // PCL's reader ended the header at a line of only blanks and then read
    // through a null pointer; PCD writers never write one.
    if (line.find_first_not_of(" \t\r") == std::string::npos) return bad("a header line of only blanks");
    if (line.back() == '\r') line.pop_back();
    if (line[0] == '#') continue;
    std::vector<std::string> tok = absl::StrSplit(line, absl::ByAnyChar(" \t"), absl::SkipEmpty());
    const std::string& key = tok[0];
    std::vector<std::string> rest(tok.begin() + 1, tok.end());
    // Each keyword once, and SIZE, TYPE and COUNT after the FIELDS they
    // describe, as PCD v0.7 orders them.
    const std::string canonical = key == "COLUMNS" ? "FIELDS" : key;
    if (!seen_keys.insert(canonical).second) return bad(absl::StrCat(canonical, " given twice"));
    if ((key == "SIZE" || key == "TYPE" || key == "COUNT") && names.empty()) {
      return bad(absl::StrCat(key, " before FIELDS"));
    }
    if (key == "VERSION" || key == "VIEWPOINT") {
    } else if (key == "FIELDS" || key == "COLUMNS") {
      names = rest;
    } else if (key == "SIZE") {
      sizes = rest;
    } else if (key == "TYPE") {
      types = rest;
    } else if (key == "COUNT") {
      counts = rest;
    } else if (key == "WIDTH" && rest.size() == 1) {
      if (!absl::SimpleAtoi(rest[0], &h.width)) return bad("WIDTH");
    } else if (key == "HEIGHT" && rest.size() == 1) {
      if (!absl::SimpleAtoi(rest[0], &h.height)) return bad("HEIGHT");
    } else if (key == "POINTS" && rest.size() == 1) {
      if (!absl::SimpleAtoi(rest[0], &points)) return bad("POINTS");
    } else if (key == "DATA" && rest.size() == 1) {
      h.encoding = rest[0];
    } else {
      return bad(absl::StrCat("unexpected header line '", line.substr(0, 40), "'"));
    }
  }
  h.data_pos = std::min(pos, data.size());
  if (h.encoding != "ascii" && h.encoding != "binary" && h.encoding != "binary_compressed") {
    return bad("no DATA ascii|binary|binary_compressed line");
  }
  if (names.empty() || sizes.size() != names.size() || types.size() != names.size() ||
      (!counts.empty() && counts.size() != names.size())) {
    return bad("FIELDS, SIZE, TYPE and COUNT disagree");
  }
  if (h.width < 0 || h.height < 1) return bad("WIDTH/HEIGHT");
  if (h.width > 100'000'000 || h.height > 100'000'000 || h.width * h.height > 100'000'000) {
    return bad("too many points");
  }
  if (points >= 0 && points != h.width * h.height) return bad("POINTS != WIDTH * HEIGHT");
  if (names.size() > 1000) return bad("too many fields");
  for (size_t i = 0; i < names.size(); ++i) {
    PcdField f;
    f.name = names[i];
    if (!absl::SimpleAtoi(sizes[i], &f.size) || (f.size != 1 && f.size != 2 && f.size != 4 && f.size != 8)) {
      return bad("SIZE");
    }
    if (!counts.empty() && (!absl::SimpleAtoi(counts[i], &f.count) || f.count < 1 || f.count > 100000)) {
      return bad("COUNT");
    }
    if (types[i] != "F" && types[i] != "I" && types[i] != "U") return bad("TYPE");
    f.type = types[i][0];
    if (f.type == 'F' && f.size != 4 && f.size != 8) return bad("a TYPE F field must have SIZE 4 or 8");
    f.offset = h.point_step;
    h.point_step += static_cast<size_t>(f.size) * f.count;
    h.values_per_point += f.count;
    h.fields.push_back(f);
  }
  for (const char* name : {"x", "y", "z"}) {
    const PcdField* f = h.Find(name);
    if (f == nullptr) return absl::InvalidArgumentError(absl::StrCat(path, ": PCD has no '", name, "' field"));
    if (f->type != 'F') return absl::InvalidArgumentError(absl::StrCat(path, ": PCD field '", name, "' is not float"));
  }
  const size_t remaining = data.size() - h.data_pos;
  if (h.encoding == "binary") {
    if (remaining < h.point_step * h.points()) {
      return absl::DataLossError(absl::StrCat(path, ": PCD binary data truncated"));
    }
  } else if (h.encoding == "binary_compressed") {
    if (remaining < 8) return absl::DataLossError(absl::StrCat(path, ": PCD compressed data truncated"));
    uint32_t compressed = 0, uncompressed = 0;
    std::memcpy(&compressed, data.data() + h.data_pos, 4);
    std::memcpy(&uncompressed, data.data() + h.data_pos + 4, 4);
    if (remaining - 8 < compressed || uncompressed != h.point_step * h.points()) {
      return absl::DataLossError(absl::StrCat(path, ": PCD compressed data truncated or inconsistent"));
    }
  }
  return h;
}

// Value `k` of field `f` at `p` (binary, little-endian as PCL writes it).
double BinaryValue(const uint8_t* p, const PcdField& f) {
  switch (f.type) {
    case 'F':
      if (f.size == 4) { float v; std::memcpy(&v, p, 4); return v; }
      { double v; std::memcpy(&v, p, 8); return v; }
    case 'I':
      switch (f.size) {
        case 1: { int8_t v; std::memcpy(&v, p, 1); return v; }
        case 2: { int16_t v; std::memcpy(&v, p, 2); return v; }
        case 4: { int32_t v; std::memcpy(&v, p, 4); return v; }
        default: { int64_t v; std::memcpy(&v, p, 8); return static_cast<double>(v); }
      }
    default:
      switch (f.size) {
        case 1: { uint8_t v; std::memcpy(&v, p, 1); return v; }
        case 2: { uint16_t v; std::memcpy(&v, p, 2); return v; }
        case 4: { uint32_t v; std::memcpy(&v, p, 4); return v; }
        default: { uint64_t v; std::memcpy(&v, p, 8); return static_cast<double>(v); }
      }
  }
}

// The cloud's x, y, z and label from the validated header and the file.
absl::StatusOr<PointCloud> DecodePcd(const std::string& path, const PcdHeader& h, const std::string& data) {
  const size_t n = h.points();
  const PcdField* fields[4] = {h.Find("x"), h.Find("y"), h.Find("z"), h.Find("label")};
  // values[k][i]: the first value of field k of point i.
  std::vector<double> values[4];
  for (int k = 0; k < 4; ++k) {
    if (fields[k] != nullptr) values[k].resize(n);
  }
  if (h.encoding == "ascii") {
    // PCL reads a short line's missing values as 0 and a missing line as a
    // point at the origin: every line must hold the header's count.
    std::vector<int> value_index(4, -1);  // index of each wanted field's first value on a line
    int index = 0;
    for (const PcdField& f : h.fields) {
      for (int k = 0; k < 4; ++k) {
        if (fields[k] == &f) value_index[k] = index;
      }
      index += f.count;
    }
    size_t pos = h.data_pos, line_no = 0, seen = 0;
    while (pos < data.size() && seen < n) {
      size_t eol = data.find('\n', pos);
      if (eol == std::string::npos) eol = data.size();
      const absl::string_view line(data.data() + pos, eol - pos);
      pos = eol + 1;
      ++line_no;
      const std::vector<absl::string_view> tokens =
          absl::StrSplit(line, absl::ByAnyChar(" \t\r"), absl::SkipEmpty());
      if (tokens.empty()) continue;
      if (tokens.size() != h.values_per_point) {
        return absl::InvalidArgumentError(absl::StrCat(path, ": not a valid PCD file (data line ", line_no,
                                                       " has ", tokens.size(), " values, the header needs ",
                                                       h.values_per_point, ")"));
      }
      for (int k = 0; k < 4; ++k) {
        if (fields[k] == nullptr) continue;
        const absl::string_view t = tokens[value_index[k]];
        double v = 0;
        if (absl::EqualsIgnoreCase(t, "nan") || absl::EqualsIgnoreCase(t, "-nan")) {
          v = std::numeric_limits<double>::quiet_NaN();
        } else if (!absl::SimpleAtod(t, &v)) {
          return absl::InvalidArgumentError(absl::StrCat(path, ": not a valid PCD file (data line ", line_no,
                                                         ": '", t.substr(0, 20), "' is not a number)"));
        }
        values[k][seen] = v;
      }
      ++seen;
    }
    if (seen < n) {
      return absl::DataLossError(absl::StrCat(path, ": PCD ascii data truncated: ", seen, " of ", n, " points"));
    }
  } else if (h.encoding == "binary") {
    const uint8_t* base = reinterpret_cast<const uint8_t*>(data.data()) + h.data_pos;
    for (int k = 0; k < 4; ++k) {
      if (fields[k] == nullptr) continue;
      for (size_t i = 0; i < n; ++i) values[k][i] = BinaryValue(base + i * h.point_step + fields[k]->offset, *fields[k]);
    }
  } else {
    // binary_compressed: LZF over the fields one after the other, each
    // field's values for all points together.
    uint32_t compressed = 0, uncompressed = 0;
    std::memcpy(&compressed, data.data() + h.data_pos, 4);
    std::memcpy(&uncompressed, data.data() + h.data_pos + 4, 4);
    std::vector<char> raw(uncompressed);
    const unsigned int got =
        uncompressed == 0 ? 0
                          : pcl::lzfDecompress(data.data() + h.data_pos + 8, compressed, raw.data(), uncompressed);
    if (got != uncompressed) {
      return absl::DataLossError(absl::StrCat(path, ": PCD compressed data corrupt (", got, " of ", uncompressed,
                                              " bytes decompressed)"));
    }
    size_t block = 0;
    for (const PcdField& f : h.fields) {
      const size_t stride = static_cast<size_t>(f.size) * f.count;
      for (int k = 0; k < 4; ++k) {
        if (fields[k] != &f) continue;
        const uint8_t* base = reinterpret_cast<const uint8_t*>(raw.data()) + block;
        for (size_t i = 0; i < n; ++i) values[k][i] = BinaryValue(base + i * stride, f);
      }
      block += stride * n;
    }
  }
  PointCloud cloud;
  cloud.width = static_cast<int>(h.width);
  cloud.height = static_cast<int>(h.height);
  cloud.points.resize(n);
  if (fields[3] != nullptr) cloud.labels.resize(n);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (size_t i = 0; i < n; ++i) {
    Eigen::Vector3f p(static_cast<float>(values[0][i]), static_cast<float>(values[1][i]),
                      static_cast<float>(values[2][i]));
    if (!IsFinite(p)) p = Eigen::Vector3f(nan, nan, nan);
    cloud.points[i] = p;
    if (fields[3] != nullptr) {
      const double l = values[3][i];
      cloud.labels[i] = (std::isfinite(l) && l > 0 && l <= 4294967295.0) ? static_cast<uint32_t>(l) : 0u;
    }
  }
  return cloud;
}

}  // namespace

absl::StatusOr<PointCloud> ReadPcd(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return absl::NotFoundError(absl::StrCat(path, ": no such file"));
  auto data = ReadFileToString(path);
  if (!data.ok()) return data.status();
  auto header = ParsePcdHeader(path, *data);
  if (!header.ok()) return header.status();
  return DecodePcd(path, *header, *data);
}

absl::Status WritePcd(const std::string& path, const PointCloud& cloud, PcdEncoding encoding) {
  const size_t n = cloud.points.size();
  if (static_cast<size_t>(cloud.width) * std::max(cloud.height, 1) != n) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": cloud width*height != size"));
  }
  pcl::PCLPointCloud2 blob;
  blob.width = cloud.width;
  blob.height = std::max(cloud.height, 1);
  blob.is_dense = false;
  const bool labels = cloud.has_labels();
  const char* names[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    pcl::PCLPointField f;
    f.name = names[i];
    f.offset = 4 * i;
    f.datatype = pcl::PCLPointField::FLOAT32;
    f.count = 1;
    blob.fields.push_back(f);
  }
  if (labels) {
    pcl::PCLPointField f;
    f.name = "label";
    f.offset = 12;
    f.datatype = pcl::PCLPointField::UINT32;
    f.count = 1;
    blob.fields.push_back(f);
  }
  blob.point_step = labels ? 16 : 12;
  blob.row_step = blob.point_step * blob.width;
  blob.data.resize(n * blob.point_step);
  for (size_t i = 0; i < n; ++i) {
    std::memcpy(blob.data.data() + i * blob.point_step, cloud.points[i].data(), 12);
    if (labels) std::memcpy(blob.data.data() + i * blob.point_step + 12, &cloud.labels[i], 4);
  }
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  pcl::PCDWriter writer;
  int result;
  try {
    switch (encoding) {
      case PcdEncoding::kAscii:
        result = writer.writeASCII(path, blob);
        break;
      case PcdEncoding::kBinary:
        result = writer.writeBinary(path, blob);
        break;
      case PcdEncoding::kBinaryCompressed:
      default:
        result = writer.writeBinaryCompressed(path, blob);
        break;
    }
  } catch (const std::exception& e) {
    return absl::InternalError(absl::StrCat(path, ": PCD write failed (", e.what(), ")"));
  }
  if (result < 0) return absl::PermissionDeniedError(absl::StrCat(path, ": cannot write PCD"));
  return absl::OkStatus();
}

}  // namespace floorwatch
