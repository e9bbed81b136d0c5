// PCD v0.7 clouds (ascii, binary, binary_compressed): ReadPcd checks the
// header and the data size itself before it decodes the data. With
// FLOORWATCH_FUZZ_VERBOSE the cloud read is summarised (size, finite
// points, sums), to compare two builds of the reader on the same files.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "core/io/pcd_io.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto cloud = floorwatch::ReadPcd(floorwatch::fuzz::WriteScratch(
      "cloud.pcd", std::string_view(reinterpret_cast<const char*>(data), size)));
  floorwatch::fuzz::Report("ReadPcd", cloud);
  if (cloud.ok() && std::getenv("FLOORWATCH_FUZZ_VERBOSE") != nullptr) {
    size_t finite = 0;
    double sum = 0, label_sum = 0;
    for (size_t i = 0; i < cloud->points.size(); ++i) {
      if (floorwatch::IsFinite(cloud->points[i])) {
        ++finite;
        sum += cloud->points[i].cast<double>().sum();
      }
      if (cloud->has_labels()) label_sum += cloud->labels[i];
    }
    std::fprintf(stderr, "  cloud %dx%d, %zu finite, sum %.9g, labels %s sum %.0f\n", cloud->width,
                 cloud->height, finite, sum, cloud->has_labels() ? "yes" : "no", label_sum);
  }
  return 0;
}
