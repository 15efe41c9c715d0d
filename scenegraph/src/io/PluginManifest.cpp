#include "sg/io/PluginManifest.h"

#include <dlfcn.h>

#include <sstream>

#include "sg/io/Plugin.h"

namespace sg {

namespace {
std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string w; in >> w;)
    out.push_back(w);
  return out;
}
}  // namespace

std::string formatManifest(const PluginManifest& m) {
  std::ostringstream out;
  out << "# HES plugin manifest: a copy of the plugin's descriptor, made at build time\n";
  out << "abi " << m.abiVersion << "\nkind " << m.kind << "\nname " << m.name << "\nhandles";
  for (const auto& h : m.handles)
    out << ' ' << h;
  out << "\ndescription " << m.description << '\n';
  return out.str();
}

std::optional<PluginManifest> parseManifest(const std::string& text) {
  PluginManifest m;
  bool abi = false, kind = false, name = false;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto space = line.find(' ');
    const std::string key = line.substr(0, space);
    const std::string value = space == std::string::npos ? "" : line.substr(space + 1);
    try {
      if (key == "abi") {
        m.abiVersion = std::uint32_t(std::stoul(value));
        abi = true;
      } else if (key == "kind") {
        m.kind = std::uint32_t(std::stoul(value));
        kind = true;
      } else if (key == "name") {
        m.name = value;
        name = !value.empty();
      } else if (key == "handles") {
        m.handles = words(value);
      } else if (key == "description") {
        m.description = value;
      }
    } catch (...) {
      return std::nullopt;
    }
  }
  if (!abi || !kind || !name) return std::nullopt;
  return m;
}

std::variant<PluginManifest, std::string> describePluginLibrary(const std::filesystem::path& file) {
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    return std::string("cannot load: ") + (why ? why : "unknown error");
  }
  auto entry = reinterpret_cast<HesPluginEntry>(dlsym(handle, HES_PLUGIN_ENTRY_SYMBOL));
  if (!entry) return std::string("not a HES plugin (no " HES_PLUGIN_ENTRY_SYMBOL ")");
  const HesPluginDescriptor* d = entry();
  if (!d) return std::string("returned no descriptor");
  PluginManifest m;
  m.abiVersion = d->abiVersion;
  if (d->abiVersion != HES_PLUGIN_ABI_VERSION) return m;  // the other fields may differ in layout
  m.kind = d->kind;
  m.name = d->name ? d->name : "";
  std::istringstream in(d->handles ? d->handles : "");
  for (std::string w; in >> w;)
    m.handles.push_back(w);
  m.description = d->description ? d->description : "";
  return m;
}

std::filesystem::path manifestPathFor(const std::filesystem::path& library) {
  std::filesystem::path p = library;
  p.replace_extension(".manifest");
  return p;
}

}  // namespace sg
