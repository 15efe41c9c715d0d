#include "render/ShaderLibrary.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#ifndef HES_SOURCE_SHADER_DIR
#define HES_SOURCE_SHADER_DIR ""
#endif
#ifndef HES_SHADER_DIR_FROM_LIB
#define HES_SHADER_DIR_FROM_LIB "../share/hes/shaders"
#endif

namespace fs = std::filesystem;

namespace hes::render {
namespace {

// The folder of the shared object this function is compiled into: libhes_render itself.
fs::path libraryFolder() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&libraryFolder), &info) == 0 || !info.dli_fname) return {};
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::path(info.dli_fname), ec);
  return ec ? fs::path(info.dli_fname).parent_path() : p.parent_path();
}

}  // namespace

ShaderLibrary::ShaderLibrary() : folders_(defaultSearchFolders()) {}
ShaderLibrary::ShaderLibrary(std::vector<fs::path> folders) : folders_(std::move(folders)) {}

std::vector<fs::path> ShaderLibrary::defaultSearchFolders() {
  std::vector<fs::path> folders;
  auto add = [&folders](const fs::path& p) {
    if (p.empty()) return;
    const fs::path norm = p.lexically_normal();
    if (std::find(folders.begin(), folders.end(), norm) == folders.end()) folders.push_back(norm);
  };
  if (const char* env = std::getenv("HES_SHADER_PATH")) {
    std::stringstream list(env);
    for (std::string entry; std::getline(list, entry, ':');) {
      // Relative entries would make the result depend on the current directory: never.
      if (fs::path(entry).is_absolute()) add(entry);
    }
  }
  if (fs::path lib = libraryFolder(); !lib.empty()) {
    std::error_code ec;
    if (fs::is_directory(lib / HES_SHADER_DIR_FROM_LIB, ec)) add(lib / HES_SHADER_DIR_FROM_LIB);
  }
  add(fs::path(HES_SOURCE_SHADER_DIR));
  return folders;
}

std::optional<fs::path> ShaderLibrary::find(const std::string& name) const {
  const fs::path relative(name);
  if (name.empty() || relative.has_parent_path() || name == "." || name == "..") return {};
  for (const fs::path& folder : folders_) {
    std::error_code ec;
    if (fs::is_regular_file(folder / relative, ec)) return folder / relative;
  }
  return {};
}

std::optional<std::string> ShaderLibrary::load(const std::string& name, std::string& error) const {
  const auto file = find(name);
  if (!file) {
    error = "shader '" + name + "' not found in";
    for (const fs::path& folder : folders_)
      error += " " + folder.string();
    if (folders_.empty()) error += " (no folders)";
    return {};
  }
  std::ifstream in(*file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) {
    error = file->string() + ": cannot be read";
    return {};
  }
  return text.str();
}

}  // namespace hes::render
