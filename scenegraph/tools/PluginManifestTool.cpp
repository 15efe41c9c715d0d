// hes-plugin-manifest PLUGIN.so [OUT.manifest]: writes the manifest that lets the registry
// know a plugin without loading it. Run by hes_add_plugin() after each plugin is linked.

#include <cstdio>
#include <fstream>
#include <iostream>

#include "sg/io/Plugin.h"
#include "sg/io/PluginManifest.h"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: hes-plugin-manifest PLUGIN.so [OUT.manifest]\n";
    return 2;
  }
  const std::filesystem::path library = argv[1];
  auto described = sg::describePluginLibrary(library);
  if (auto* why = std::get_if<std::string>(&described)) {
    std::cerr << "hes-plugin-manifest: " << library.string() << ": " << *why << '\n';
    return 1;
  }
  const auto& manifest = std::get<sg::PluginManifest>(described);
  if (manifest.abiVersion != HES_PLUGIN_ABI_VERSION) {
    std::cerr << "hes-plugin-manifest: " << library.string() << ": built for plugin ABI version "
              << manifest.abiVersion << ", this HES uses version " << HES_PLUGIN_ABI_VERSION
              << '\n';
    return 1;
  }
  const std::filesystem::path out = argc == 3 ? argv[2] : sg::manifestPathFor(library);
  const std::filesystem::path tmp = out.string() + ".tmp";
  {
    std::ofstream file(tmp, std::ios::binary | std::ios::trunc);
    file << sg::formatManifest(manifest);
    if (!file.flush()) {
      std::cerr << "hes-plugin-manifest: cannot write " << out.string() << '\n';
      return 1;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, out, ec);
  if (ec) {
    std::cerr << "hes-plugin-manifest: cannot write " << out.string() << ": " << ec.message()
              << '\n';
    std::filesystem::remove(tmp, ec);
    return 1;
  }
  return 0;
}
