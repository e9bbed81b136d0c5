// A nav2 map: the input up to its first NUL is map.yaml, the rest the
// image, written as both map.pgm and map.png so that whichever the YAML
// names is the fuzzed one. LoadMapYaml must return a map or an error.
#include <cstddef>
#include <cstdint>

#include "core/io/map_io.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto [yaml, image] = floorwatch::fuzz::SplitAtNul(data, size);
  floorwatch::fuzz::WriteScratch("map.pgm", image);
  floorwatch::fuzz::WriteScratch("map.png", image);
  floorwatch::fuzz::Report("map", floorwatch::LoadMapYaml(floorwatch::fuzz::WriteScratch("map.yaml", yaml)));
  return 0;
}
