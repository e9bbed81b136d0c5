#include "tests/testing/temp_dir.h"

#include <fstream>

namespace floorwatch::testing {

void WriteTextFile(const std::string& path, const std::string& contents) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << contents;
}

}  // namespace floorwatch::testing
