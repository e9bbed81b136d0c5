#include "core/io/pcd_io.h"

#include <sys/stat.h>

#include <cstring>
#include <limits>
#include <set>

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "core/io/text_formats.h"

namespace floorwatch {
namespace {

// Reads field `f` of point `i` as double (any PCL datatype).
double FieldValue(const pcl::PCLPointCloud2& c, const pcl::PCLPointField& f, size_t i) {
  const uint8_t* p = c.data.data() + i * c.point_step + f.offset;
  switch (f.datatype) {
    case pcl::PCLPointField::INT8: { int8_t v; std::memcpy(&v, p, 1); return v; }
    case pcl::PCLPointField::UINT8: { uint8_t v; std::memcpy(&v, p, 1); return v; }
    case pcl::PCLPointField::INT16: { int16_t v; std::memcpy(&v, p, 2); return v; }
    case pcl::PCLPointField::UINT16: { uint16_t v; std::memcpy(&v, p, 2); return v; }
    case pcl::PCLPointField::INT32: { int32_t v; std::memcpy(&v, p, 4); return v; }
    case pcl::PCLPointField::UINT32: { uint32_t v; std::memcpy(&v, p, 4); return v; }
    case pcl::PCLPointField::FLOAT32: { float v; std::memcpy(&v, p, 4); return v; }
    case pcl::PCLPointField::FLOAT64: { double v; std::memcpy(&v, p, 8); return v; }
    default: return std::numeric_limits<double>::quiet_NaN();
  }
}

const pcl::PCLPointField* FindField(const pcl::PCLPointCloud2& c, const std::string& name) {
  for (const auto& f : c.fields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

// PCL's PCDReader trusts the header and crashes on some malformed files
// (garbage text, truncated binary data). This checks the header and the data
// size first, so bad input gets an error instead of a crash.
absl::Status ValidatePcdFile(const std::string& path) {
  auto text = ReadFileToString(path);
  if (!text.ok()) return text.status();
  const std::string& data = *text;
  size_t pos = 0;
  std::vector<std::string> fields, sizes, types, counts;
  long width = -1, height = -1, points = -1;
  std::string encoding;
  std::set<std::string> seen_keys;
  auto bad = [&](const std::string& why) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": not a valid PCD file (", why, ")"));
  };
  while (pos < data.size() && encoding.empty()) {
    size_t eol = data.find('\n', pos);
    if (eol == std::string::npos) eol = data.size();
    std::string line = data.substr(pos, eol - pos);
    pos = eol + 1;
    if (line.empty()) continue;
    // A header line of nothing but blanks (" ", a tab, a lone "\r") makes
    // PCL's PCDReader end the header there and then read through a null
    // pointer (found by tests/fuzz, pcd; an empty line is fine).
    if (line.find_first_not_of(" \t\r") == std::string::npos) return bad("a header line of only blanks");
    if (line.back() == '\r') line.pop_back();
    if (line[0] == '#') continue;
    std::vector<std::string> tok = absl::StrSplit(line, absl::ByAnyChar(" \t"), absl::SkipEmpty());
    const std::string& key = tok[0];
    std::vector<std::string> rest(tok.begin() + 1, tok.end());
    // Each keyword once (this check and PCL's reader must read the same
    // header: with a keyword twice this took the last, PCL may not), and
    // SIZE, TYPE and COUNT after the FIELDS they describe, as PCD v0.7
    // orders them.
    const std::string canonical = key == "COLUMNS" ? "FIELDS" : key;
    if (!seen_keys.insert(canonical).second) return bad(absl::StrCat(canonical, " given twice"));
    if ((key == "SIZE" || key == "TYPE" || key == "COUNT") && fields.empty()) {
      return bad(absl::StrCat(key, " before FIELDS"));
    }
    if (key == "VERSION" || key == "VIEWPOINT") {
    } else if (key == "FIELDS" || key == "COLUMNS") {
      fields = rest;
    } else if (key == "SIZE") {
      sizes = rest;
    } else if (key == "TYPE") {
      types = rest;
    } else if (key == "COUNT") {
      counts = rest;
    } else if (key == "WIDTH" && rest.size() == 1) {
      if (!absl::SimpleAtoi(rest[0], &width)) return bad("WIDTH");
    } else if (key == "HEIGHT" && rest.size() == 1) {
      if (!absl::SimpleAtoi(rest[0], &height)) return bad("HEIGHT");
    } else if (key == "POINTS" && rest.size() == 1) {
      if (!absl::SimpleAtoi(rest[0], &points)) return bad("POINTS");
    } else if (key == "DATA" && rest.size() == 1) {
      encoding = rest[0];
    } else {
      return bad(absl::StrCat("unexpected header line '", line.substr(0, 40), "'"));
    }
  }
  if (encoding != "ascii" && encoding != "binary" && encoding != "binary_compressed") {
    return bad("no DATA ascii|binary|binary_compressed line");
  }
  if (fields.empty() || sizes.size() != fields.size() || types.size() != fields.size() ||
      (!counts.empty() && counts.size() != fields.size())) {
    return bad("FIELDS, SIZE, TYPE and COUNT disagree");
  }
  if (width < 0 || height < 1) return bad("WIDTH/HEIGHT");
  if (points >= 0 && points != width * height) return bad("POINTS != WIDTH * HEIGHT");
  if (width * height > 100'000'000) return bad("too many points");
  long point_step = 0, values_per_point = 0;
  for (size_t i = 0; i < fields.size(); ++i) {
    int size = 0, count = 1;
    if (!absl::SimpleAtoi(sizes[i], &size) || (size != 1 && size != 2 && size != 4 && size != 8)) {
      return bad("SIZE");
    }
    if (!counts.empty() && (!absl::SimpleAtoi(counts[i], &count) || count < 1)) return bad("COUNT");
    if (types[i] != "F" && types[i] != "I" && types[i] != "U") return bad("TYPE");
    point_step += static_cast<long>(size) * count;
    values_per_point += count;
  }
  const size_t remaining = pos <= data.size() ? data.size() - pos : 0;
  if (encoding == "ascii") {
    // PCL reads a short line's missing values as 0 and a missing line as a
    // point at the origin: count values per line and lines here.
    long line_no = 0, seen = 0;
    while (pos < data.size() && seen < width * height) {
      size_t eol = data.find('\n', pos);
      if (eol == std::string::npos) eol = data.size();
      const absl::string_view line(data.data() + pos, eol - pos);
      pos = eol + 1;
      ++line_no;
      const std::vector<absl::string_view> values =
          absl::StrSplit(line, absl::ByAnyChar(" \t\r"), absl::SkipEmpty());
      if (values.empty()) continue;
      if (static_cast<long>(values.size()) != values_per_point) {
        return bad(absl::StrCat("data line ", line_no, " has ", values.size(), " values, the header needs ",
                                values_per_point));
      }
      ++seen;
    }
    if (seen < width * height) {
      return absl::DataLossError(absl::StrCat(path, ": PCD ascii data truncated: ", seen, " of ",
                                              width * height, " points"));
    }
  } else if (encoding == "binary") {
    if (remaining < static_cast<size_t>(point_step * width * height)) {
      return absl::DataLossError(absl::StrCat(path, ": PCD binary data truncated"));
    }
  } else if (encoding == "binary_compressed") {
    if (remaining < 8) return absl::DataLossError(absl::StrCat(path, ": PCD compressed data truncated"));
    uint32_t compressed = 0, uncompressed = 0;
    std::memcpy(&compressed, data.data() + pos, 4);
    std::memcpy(&uncompressed, data.data() + pos + 4, 4);
    if (remaining - 8 < compressed ||
        uncompressed != static_cast<uint64_t>(point_step * width * height)) {
      return absl::DataLossError(absl::StrCat(path, ": PCD compressed data truncated or inconsistent"));
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<PointCloud> ReadPcd(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return absl::NotFoundError(absl::StrCat(path, ": no such file"));
  const absl::Status valid = ValidatePcdFile(path);
  if (!valid.ok()) return valid;
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  int result;
  try {
    result = reader.read(path, blob);
  } catch (const std::exception& e) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": unreadable PCD (", e.what(), ")"));
  }
  if (result < 0) return absl::InvalidArgumentError(absl::StrCat(path, ": unreadable or truncated PCD"));
  const pcl::PCLPointField* fx = FindField(blob, "x");
  const pcl::PCLPointField* fy = FindField(blob, "y");
  const pcl::PCLPointField* fz = FindField(blob, "z");
  for (auto [f, name] : {std::pair{fx, "x"}, std::pair{fy, "y"}, std::pair{fz, "z"}}) {
    if (f == nullptr) {
      return absl::InvalidArgumentError(absl::StrCat(path, ": PCD has no '", name, "' field"));
    }
    if (f->datatype != pcl::PCLPointField::FLOAT32 && f->datatype != pcl::PCLPointField::FLOAT64) {
      return absl::InvalidArgumentError(absl::StrCat(path, ": PCD field '", name, "' is not float"));
    }
  }
  const pcl::PCLPointField* fl = FindField(blob, "label");
  const size_t n = static_cast<size_t>(blob.width) * blob.height;
  if (blob.data.size() < n * blob.point_step) {
    return absl::DataLossError(absl::StrCat(path, ": PCD data shorter than its header says"));
  }
  PointCloud cloud;
  cloud.width = static_cast<int>(blob.width);
  cloud.height = static_cast<int>(blob.height);
  cloud.points.resize(n);
  if (fl) cloud.labels.resize(n);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (size_t i = 0; i < n; ++i) {
    Eigen::Vector3f p(static_cast<float>(FieldValue(blob, *fx, i)),
                      static_cast<float>(FieldValue(blob, *fy, i)),
                      static_cast<float>(FieldValue(blob, *fz, i)));
    if (!IsFinite(p)) p = Eigen::Vector3f(nan, nan, nan);
    cloud.points[i] = p;
    if (fl) {
      const double l = FieldValue(blob, *fl, i);
      cloud.labels[i] = (std::isfinite(l) && l > 0) ? static_cast<uint32_t>(l) : 0u;
    }
  }
  return cloud;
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
