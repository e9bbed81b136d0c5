// A temporary directory removed at the end of a test.
#ifndef FLOORWATCH_TESTS_TESTING_TEMP_DIR_H_
#define FLOORWATCH_TESTS_TESTING_TEMP_DIR_H_

#include <cstdlib>
#include <filesystem>
#include <string>

namespace floorwatch::testing {

class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "floorwatch-test-XXXXXX").string();
    char* made = ::mkdtemp(tmpl.data());
    path_ = made ? made : "/tmp";
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

// Writes `contents` to `path` (test helper; aborts the test on failure is
// left to the caller's later reads).
void WriteTextFile(const std::string& path, const std::string& contents);

// The shared data folder (../shared beside the repository).
inline std::string SharedDir() { return FLOORWATCH_SHARED_DIR; }
inline std::string SourceDir() { return FLOORWATCH_SOURCE_DIR; }

}  // namespace floorwatch::testing

#endif  // FLOORWATCH_TESTS_TESTING_TEMP_DIR_H_
