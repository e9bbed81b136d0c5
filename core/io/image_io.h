// Image files: PNG through libpng, PGM (netpbm P5/P2) for nav2 maps.
//
// Depth PNGs must be 16-bit single channel (an 8-bit one is an error: the
// depth would silently be wrong); label PNGs may be 8- or 16-bit.
#ifndef FLOORWATCH_CORE_IO_IMAGE_IO_H_
#define FLOORWATCH_CORE_IO_IMAGE_IO_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace floorwatch {

// A decoded image: 1 (gray), 2 (gray+alpha), 3 (RGB) or 4 (RGBA) channels
// of `bit_depth` 8 or 16, row-major, first row at the top. `max_value` is
// the largest representable sample (255, 65535, or a PGM's maxval).
// Largest image read, pixels (8192 x 8192: far above a depth camera's or a
// home's occupancy map); a header claiming more is refused before anything
// is allocated.
inline constexpr uint64_t kMaxImagePixels = 1ull << 26;

struct RasterImage {
  int width = 0;
  int height = 0;
  int channels = 1;
  int bit_depth = 8;
  int max_value = 255;
  // As stored in the file, before palette and 1/2/4-bit expansion (for messages).
  int file_bit_depth = 8;
  int file_channels = 1;
  bool file_palette = false;
  std::vector<uint16_t> samples;  // width * height * channels
  uint16_t at(int x, int y, int c = 0) const {
    return samples[(static_cast<size_t>(y) * width + x) * channels + c];
  }
};

// Any PNG (palette and low bit depths are expanded to 8-bit; transparency
// becomes an alpha channel). INVALID_ARGUMENT/DATA_LOSS for corrupt or
// truncated data, NOT_FOUND when the file cannot be opened.
absl::StatusOr<RasterImage> ReadPng(const std::string& path);
// PGM (P5 binary or P2 ascii), maxval up to 65535.
absl::StatusOr<RasterImage> ReadPgm(const std::string& path);
// By the file's magic bytes: PNG or PGM. INVALID_ARGUMENT for anything else.
absl::StatusOr<RasterImage> ReadImage(const std::string& path);

// A 16-bit single-channel PNG, as depth PNGs need. INVALID_ARGUMENT for any
// other kind of PNG, naming what it is.
absl::StatusOr<RasterImage> ReadGray16Png(const std::string& path);

// Writes 8- or 16-bit PNG with 1..4 channels (samples must fit bit_depth).
absl::Status WritePng(const std::string& path, const RasterImage& image);
// Writes an 8-bit binary PGM (P5).
absl::Status WritePgm(const std::string& path, const RasterImage& image);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_IO_IMAGE_IO_H_
