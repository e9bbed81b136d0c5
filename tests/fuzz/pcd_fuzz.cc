// PCD v0.7 clouds (ascii, binary, binary_compressed): ReadPcd checks the
// header and the data size itself before PCL's PCDReader sees the file.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/pcd_io.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  floorwatch::fuzz::Report("ReadPcd", floorwatch::ReadPcd(floorwatch::fuzz::WriteScratch(
      "cloud.pcd", std::string_view(reinterpret_cast<const char*>(data), size))));
  return 0;
}
