// The image decoders (PNG through libpng, PGM by hand): maps, depth PNGs
// and label PNGs. ReadImage picks the decoder by magic number;
// ReadGray16Png is the depth-frame reader.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/image_io.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = floorwatch::fuzz::WriteScratch(
      "image", std::string_view(reinterpret_cast<const char*>(data), size));
  floorwatch::fuzz::Report("ReadImage", floorwatch::ReadImage(path));
  floorwatch::fuzz::Report("ReadGray16Png", floorwatch::ReadGray16Png(path));
  return 0;
}
