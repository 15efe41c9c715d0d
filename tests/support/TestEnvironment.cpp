#include "hes_test/TestEnvironment.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

namespace fs = std::filesystem;

namespace hes_test {

namespace {
fs::path fromEnv(const char* name, const fs::path& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? fs::path(v) : fallback;
}
}  // namespace

fs::path sharedData() {
  return fromEnv("HES_SHARED_DATA", HES_DEFAULT_SHARED_DATA);
}
fs::path sourceDir() {
  return fromEnv("HES_SOURCE_DIR", HES_DEFAULT_SOURCE_DIR);
}
fs::path binDir() {
  return fromEnv("HES_BIN_DIR", HES_DEFAULT_BIN_DIR);
}

TempDir::TempDir() {
  std::random_device rd;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string stem = info ? std::string(info->test_suite_name()) + "." + info->name() : "hes";
  for (char& c : stem)
    if (c == '/') c = '_';
  path_ = fs::temp_directory_path() /
          ("hes-test-" + stem + "-" + std::to_string(::getpid()) + "-" + std::to_string(rd()));
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
}

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool haveProgram(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && ::access((fs::path(dir) / name).c_str(), X_OK) == 0) return true;
  return false;
}

}  // namespace hes_test
