#pragma once

#include <filesystem>
#include <string>

namespace hes_test {

// Folders the test run is given through the environment (see tests/CMakeLists.txt).
std::filesystem::path sharedData();  // ../shared/data
std::filesystem::path sourceDir();
std::filesystem::path binDir();  // build/bin, where hes-conv is

// A fresh, empty folder for one test, removed when the object goes.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

void writeText(const std::filesystem::path& file, const std::string& text);
std::string readText(const std::filesystem::path& file);

// Skips the calling test when a program (osgconv) is not installed.
bool haveProgram(const std::string& name);

}  // namespace hes_test
