#include "FormatList.h"

#include <iomanip>

namespace hes {

namespace {
std::string capabilities(const sg::FormatInfo& f) {
  std::string s;
  auto add = [&s](bool on, const char* what) {
    if (!on) return;
    if (!s.empty()) s += ", ";
    s += what;
  };
  add(f.readsNodes, "reads scenes");
  add(f.writesNodes, "writes scenes");
  add(f.readsImages, "reads images");
  add(f.writesImages, "writes images");
  return s;
}
}  // namespace

void printFormats(sg::Registry& registry, std::ostream& out) {
  const auto& plugins = registry.plugins();
  out << "Plugin folders searched, in order:\n";
  for (const auto& folder : registry.searchFolders())
    out << "  " << folder.string() << '\n';
  out << '\n';
  if (plugins.empty()) out << "No plugins found.\n";
  for (const auto& p : plugins) {
    out << p.name << " (" << sg::pluginKindName(p.kind) << ")";
    if (!p.description.empty()) out << ": " << p.description;
    out << "\n  loaded from " << (p.path.empty() ? std::string("code") : p.path.string()) << '\n';
    if (auto* rw = dynamic_cast<sg::ReaderWriter*>(p.instance.get())) {
      for (const auto& f : rw->formats())
        out << "  ." << std::left << std::setw(6) << f.extension << ' ' << std::setw(40)
            << f.description << ' ' << capabilities(f) << '\n';
    } else {
      out << "  handles:";
      for (const auto& h : p.handles)
        out << ' ' << h;
      out << '\n';
    }
  }
  for (const auto& problem : registry.problems())
    out << "refused: " << problem << '\n';
  for (const auto& s : registry.shadowed())
    out << "not used: " << s << '\n';
}

}  // namespace hes
