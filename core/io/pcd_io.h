// PCD v0.7 clouds through PCL's reader/writer: ascii, binary and
// binary_compressed; fields x y z (float32 or float64) required, `label`
// (any integer type) optional. Organised when HEIGHT > 1. Invalid points NaN.
#ifndef FLOORWATCH_CORE_IO_PCD_IO_H_
#define FLOORWATCH_CORE_IO_PCD_IO_H_

#include <string>

#include "absl/status/statusor.h"
#include "core/geometry/types.h"

namespace floorwatch {

// NOT_FOUND when the file is missing, INVALID_ARGUMENT when it is not a
// readable PCD or lacks x, y or z (naming the missing field).
absl::StatusOr<PointCloud> ReadPcd(const std::string& path);

enum class PcdEncoding { kAscii, kBinary, kBinaryCompressed };
// Writes x y z (and label when the cloud has labels).
absl::Status WritePcd(const std::string& path, const PointCloud& cloud,
                      PcdEncoding encoding = PcdEncoding::kBinaryCompressed);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_IO_PCD_IO_H_
