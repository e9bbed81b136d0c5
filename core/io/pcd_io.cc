#include "core/io/pcd_io.h"

#include <sys/stat.h>

#include <cstring>
#include <limits>

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include "absl/strings/str_cat.h"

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

}  // namespace

absl::StatusOr<PointCloud> ReadPcd(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return absl::NotFoundError(absl::StrCat(path, ": no such file"));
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
