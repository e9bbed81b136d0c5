#include "core/io/image_io.h"

#include <csetjmp>
#include <filesystem>
#include <limits>
#include <cstdio>
#include <cstring>
#include <memory>

#include <png.h>

#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "core/common/status_macros.h"
#include "core/io/text_formats.h"

namespace floorwatch {
namespace {

struct FileCloser {
  void operator()(FILE* f) const {
    if (f) std::fclose(f);
  }
};
using FilePtr = std::unique_ptr<FILE, FileCloser>;

struct PngErrorState {
  char message[256] = {0};
};

void PngError(png_structp png, png_const_charp msg) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof(state->message), "%s", msg);
  png_longjmp(png, 1);
}
void PngWarning(png_structp, png_const_charp) {}

}  // namespace

absl::StatusOr<RasterImage> ReadPng(const std::string& path) {
  FilePtr file(std::fopen(path.c_str(), "rb"));
  if (!file) return absl::NotFoundError(absl::StrCat(path, ": cannot open"));
  std::error_code size_error;
  const uint64_t size = std::filesystem::file_size(path, size_error);
  const uint64_t file_bytes = size_error ? std::numeric_limits<uint32_t>::max() : size;
  unsigned char sig[8];
  if (std::fread(sig, 1, 8, file.get()) != 8 || png_sig_cmp(sig, 0, 8) != 0) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": not a PNG file"));
  }
  PngErrorState err;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &err, PngError, PngWarning);
  if (!png) return absl::InternalError("png_create_read_struct failed");
  png_infop info = png_create_info_struct(png);
  RasterImage image;
  // Everything that may longjmp lives between here and the destroy call; no
  // C++ objects with destructors are created after setjmp in this frame
  // except `image`, created before it.
  std::vector<png_bytep> rows;
  std::vector<unsigned char> buffer;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return absl::DataLossError(absl::StrCat(path, ": corrupt or truncated PNG (", err.message, ")"));
  }
  png_init_io(png, file.get());
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  const png_byte color = png_get_color_type(png, info);
  const png_byte depth = png_get_bit_depth(png, info);
  image.file_bit_depth = depth;
  image.file_channels = png_get_channels(png, info);
  image.file_palette = color == PNG_COLOR_TYPE_PALETTE;
  if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (depth == 16) png_set_swap(png);  // PNG is big-endian; we read host order
  png_read_update_info(png, info);
  image.width = static_cast<int>(png_get_image_width(png, info));
  image.height = static_cast<int>(png_get_image_height(png, info));
  image.channels = png_get_channels(png, info);
  image.bit_depth = png_get_bit_depth(png, info);
  image.max_value = image.bit_depth == 16 ? 65535 : 255;
  const size_t rowbytes = png_get_rowbytes(png, info);
  // The header is checked before anything is allocated: a few bytes can
  // claim 100000 x 100000 pixels. zlib inflates at most ~1032:1, so the
  // file cannot hold more than that many bytes of rows (plus the pixel cap).
  if (static_cast<uint64_t>(image.width) * image.height > kMaxImagePixels ||
      static_cast<uint64_t>(rowbytes) * image.height > 1100ull * file_bytes + (1u << 16)) {
    png_destroy_read_struct(&png, &info, nullptr);
    return absl::InvalidArgumentError(absl::StrCat(
        path, ": PNG header claims ", image.width, "x", image.height, " pixels, more than ",
        file_bytes, " bytes of file can hold (or above ", kMaxImagePixels, " pixels)"));
  }
  buffer.resize(rowbytes * image.height);
  rows.resize(image.height);
  for (int y = 0; y < image.height; ++y) rows[y] = buffer.data() + y * rowbytes;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);

  const size_t n = static_cast<size_t>(image.width) * image.height * image.channels;
  image.samples.resize(n);
  if (image.bit_depth == 16) {
    std::memcpy(image.samples.data(), buffer.data(), n * 2);
  } else {
    for (size_t i = 0; i < n; ++i) image.samples[i] = buffer[i];
  }
  return image;
}

absl::StatusOr<RasterImage> ReadGray16Png(const std::string& path) {
  FW_ASSIGN_OR_RETURN(RasterImage img, ReadPng(path));
  if (img.channels != 1 || img.bit_depth != 16) {
    return absl::InvalidArgumentError(absl::StrCat(
        path, ": a depth PNG must be 16-bit single channel, this one is ", img.file_bit_depth,
        "-bit with ", img.file_channels, " channel(s)", img.file_palette ? " (a palette image)" : ""));
  }
  return img;
}

absl::Status WritePng(const std::string& path, const RasterImage& image) {
  if (image.width <= 0 || image.height <= 0 || image.channels < 1 || image.channels > 4 ||
      (image.bit_depth != 8 && image.bit_depth != 16) ||
      image.samples.size() != static_cast<size_t>(image.width) * image.height * image.channels) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": inconsistent image to write"));
  }
  const std::string tmp = path + ".tmp";
  FilePtr file(std::fopen(tmp.c_str(), "wb"));
  if (!file) return absl::PermissionDeniedError(absl::StrCat(path, ": cannot write"));
  PngErrorState err;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &err, PngError, PngWarning);
  png_infop info = png_create_info_struct(png);
  const int bytes = image.bit_depth / 8;
  const size_t rowbytes = static_cast<size_t>(image.width) * image.channels * bytes;
  std::vector<unsigned char> buffer(rowbytes * image.height);
  const size_t n = image.samples.size();
  if (bytes == 2) {
    for (size_t i = 0; i < n; ++i) {  // big-endian
      buffer[2 * i] = static_cast<unsigned char>(image.samples[i] >> 8);
      buffer[2 * i + 1] = static_cast<unsigned char>(image.samples[i] & 0xff);
    }
  } else {
    for (size_t i = 0; i < n; ++i) buffer[i] = static_cast<unsigned char>(image.samples[i]);
  }
  std::vector<png_bytep> rows(image.height);
  for (int y = 0; y < image.height; ++y) rows[y] = buffer.data() + y * rowbytes;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return absl::InternalError(absl::StrCat(path, ": PNG write failed (", err.message, ")"));
  }
  static const int kColor[] = {0, PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA,
                               PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
  png_init_io(png, file.get());
  png_set_IHDR(png, info, image.width, image.height, image.bit_depth, kColor[image.channels],
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 3);  // fast; depth images compress well anyway
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  file.reset();
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    return absl::InternalError(absl::StrCat(path, ": rename failed"));
  }
  return absl::OkStatus();
}

// PGM is read by hand: the format is a short header and raw samples, and
// Debian's libnetpbm reports errors by exiting the process, which a server
// must not do.
absl::StatusOr<RasterImage> ReadPgm(const std::string& path) {
  FW_ASSIGN_OR_RETURN(std::string data, ReadFileToString(path));
  size_t pos = 0;
  auto next_token = [&](std::string* tok) -> bool {
    while (pos < data.size()) {
      if (data[pos] == '#') {
        while (pos < data.size() && data[pos] != '\n') ++pos;
      } else if (absl::ascii_isspace(static_cast<unsigned char>(data[pos]))) {
        ++pos;
      } else {
        break;
      }
    }
    const size_t start = pos;
    while (pos < data.size() && !absl::ascii_isspace(static_cast<unsigned char>(data[pos])) &&
           data[pos] != '#') {
      ++pos;
    }
    *tok = data.substr(start, pos - start);
    return !tok->empty();
  };
  std::string magic, ws, hs, ms;
  if (!next_token(&magic) || (magic != "P5" && magic != "P2")) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": not a PGM file (P5/P2)"));
  }
  RasterImage img;
  if (!next_token(&ws) || !next_token(&hs) || !next_token(&ms) ||
      !absl::SimpleAtoi(ws, &img.width) || !absl::SimpleAtoi(hs, &img.height) ||
      !absl::SimpleAtoi(ms, &img.max_value) || img.width <= 0 || img.height <= 0 ||
      img.max_value <= 0 || img.max_value > 65535 || img.width > 100000 || img.height > 100000) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": bad PGM header"));
  }
  img.channels = 1;
  img.bit_depth = img.max_value > 255 ? 16 : 8;
  const size_t n = static_cast<size_t>(img.width) * img.height;
  // Checked before allocating: the header alone can claim 10^10 samples.
  const size_t bytes = img.max_value > 255 ? 2 : 1;
  const size_t min_data = magic == "P5" ? n * bytes : 2 * n - 1;  // P2: a digit and a space each
  if (data.size() < pos + 1 + min_data || n > kMaxImagePixels) {
    return absl::DataLossError(absl::StrCat(path, ": truncated PGM data (", data.size() - pos,
                                            " bytes for ", img.width, "x", img.height, " samples)"));
  }
  img.samples.resize(n);
  if (magic == "P5") {
    ++pos;  // exactly one whitespace after maxval
    const auto* p = reinterpret_cast<const unsigned char*>(data.data() + pos);
    for (size_t i = 0; i < n; ++i) {
      img.samples[i] = bytes == 2 ? static_cast<uint16_t>(p[2 * i] << 8 | p[2 * i + 1]) : p[i];
    }
  } else {
    std::string tok;
    for (size_t i = 0; i < n; ++i) {
      int v;
      if (!next_token(&tok) || !absl::SimpleAtoi(tok, &v) || v < 0 || v > img.max_value) {
        return absl::DataLossError(absl::StrCat(path, ": truncated or bad PGM sample ", i));
      }
      img.samples[i] = static_cast<uint16_t>(v);
    }
  }
  return img;
}

absl::StatusOr<RasterImage> ReadImage(const std::string& path) {
  FilePtr file(std::fopen(path.c_str(), "rb"));
  if (!file) return absl::NotFoundError(absl::StrCat(path, ": cannot open image"));
  unsigned char magic[8] = {0};
  const size_t got = std::fread(magic, 1, 8, file.get());
  file.reset();
  if (got == 8 && png_sig_cmp(magic, 0, 8) == 0) return ReadPng(path);
  if (got >= 2 && magic[0] == 'P' && (magic[1] == '5' || magic[1] == '2')) return ReadPgm(path);
  return absl::InvalidArgumentError(absl::StrCat(path, ": unsupported image format (PNG or PGM)"));
}

absl::Status WritePgm(const std::string& path, const RasterImage& image) {
  if (image.channels != 1 || image.samples.size() != static_cast<size_t>(image.width) * image.height) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": PGM needs a single-channel image"));
  }
  std::string out = absl::StrCat("P5\n", image.width, " ", image.height, "\n255\n");
  out.reserve(out.size() + image.samples.size());
  for (uint16_t s : image.samples) out.push_back(static_cast<char>(std::min<uint16_t>(s, 255)));
  return WriteStringToFile(path, out);
}

}  // namespace floorwatch
