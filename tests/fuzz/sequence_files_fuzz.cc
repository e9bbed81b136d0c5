// The text files of a sequence (../shared/docs/dataset-format.md): the
// first byte picks sequence.yaml, depth.txt, poses.txt or people.txt, the
// rest is the file. Each parser must return a value or an error, never
// crash, hang or read out of bounds.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/io/text_formats.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 4) {
    case 0:
      floorwatch::fuzz::Report("sequence.yaml", floorwatch::ParseSequenceYaml(std::string(text), "sequence.yaml"));
      break;
    case 1:
      floorwatch::fuzz::Report("depth.txt", floorwatch::ReadDepthList(floorwatch::fuzz::WriteScratch("depth.txt", text)));
      break;
    case 2: {
      auto poses = floorwatch::ReadPoses(floorwatch::fuzz::WriteScratch("poses.txt", text));
      floorwatch::fuzz::Report("poses.txt", poses);
      if (poses.ok() && !poses->empty()) {
        (void)floorwatch::FindPose(*poses, poses->front().timestamp);
      }
      break;
    }
    default:
      floorwatch::fuzz::Report("people.txt", floorwatch::ReadPeople(floorwatch::fuzz::WriteScratch("people.txt", text)));
      break;
  }
  return 0;
}
