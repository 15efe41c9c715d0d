#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hes::render {

// Finds GLSL sources by name ("default.vert") in a list of folders, first match wins. The default
// folders: HES_SHADER_PATH (absolute folders, ':'-separated), then the shaders installed beside
// libhes_render (../share/hes/shaders), then the source tree's shaders/ (a build-tree run).
class ShaderLibrary {
 public:
  ShaderLibrary();
  explicit ShaderLibrary(std::vector<std::filesystem::path> folders);

  static std::vector<std::filesystem::path> defaultSearchFolders();
  const std::vector<std::filesystem::path>& folders() const { return folders_; }

  // The file a name resolves to; names with a folder part or ".." are refused.
  std::optional<std::filesystem::path> find(const std::string& name) const;
  // The source of a shader, or nothing with `error` saying which folders were searched.
  std::optional<std::string> load(const std::string& name, std::string& error) const;

 private:
  std::vector<std::filesystem::path> folders_;
};

}  // namespace hes::render
