// PCD v0.7 clouds: ascii, binary and binary_compressed; fields x y z
// (float32 or float64) required, `label` (any integer type) optional, other
// fields skipped. Organised when HEIGHT > 1. Invalid points NaN.
// Written by PCL's PCDWriter. Read by this file's own decoder (with PCL's
// LZF decompressor), not PCL's PCDReader: fuzzing (tests/fuzz, pcd) found
// files that crashed PCL's reader — a header line of only blanks, a binary
// body it rescanned for header keywords — which this refuses with an error
// or reads as its header says.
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
