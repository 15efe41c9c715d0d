#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace sg {

// What a plugin's descriptor says, kept in a small text file beside the plugin
// (`hesplugin_x.manifest`, written at build time by hes-plugin-manifest). The registry reads
// manifests instead of loading every library up front: loading the OpenImageIO plugin alone costs
// half a second, which a conversion that never touches an image should not pay.
struct PluginManifest {
  std::uint32_t abiVersion = 0;
  std::uint32_t kind = 0;
  std::string name;
  std::vector<std::string> handles;
  std::string description;
};

std::string formatManifest(const PluginManifest& manifest);
std::optional<PluginManifest> parseManifest(const std::string& text);

// Loads a plugin library and copies its descriptor; the error says why it is not a plugin.
std::variant<PluginManifest, std::string> describePluginLibrary(const std::filesystem::path& file);

// The manifest file that belongs to a plugin library.
std::filesystem::path manifestPathFor(const std::filesystem::path& library);

}  // namespace sg
