#include "sg/io/Registry.h"

#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <system_error>

#include "sg/io/FileIO.h"
#include "sg/nodes/Node.h"
#include "sg/state/Image.h"

#ifndef HES_BUILD_PLUGIN_DIR
#define HES_BUILD_PLUGIN_DIR ""
#endif
#ifndef HES_PLUGIN_SUBDIR
#define HES_PLUGIN_SUBDIR "hes/plugins"
#endif

namespace fs = std::filesystem;

namespace sg {

namespace {

constexpr const char* kPluginPrefix = "hesplugin_";

const char* kindName(std::uint32_t kind) {
  switch (kind) {
    case HES_PLUGIN_READER_WRITER:
      return "reader/writer";
    case HES_PLUGIN_STAGE:
      return "stage";
    case HES_PLUGIN_DEVICE:
      return "device";
    default:
      return nullptr;
  }
}

std::vector<std::string> splitWords(const char* text) {
  std::vector<std::string> words;
  std::istringstream in(text ? text : "");
  for (std::string w; in >> w;)
    words.push_back(w);
  return words;
}

// The folder of the shared object this function is compiled into: libsg itself.
fs::path libraryFolder() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&libraryFolder), &info) == 0 || !info.dli_fname) return {};
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::path(info.dli_fname), ec);
  return ec ? fs::path(info.dli_fname).parent_path() : p.parent_path();
}

template <class Result>
Result guarded(const PluginRecord& plugin, const fs::path& file, auto&& call) {
  try {
    return call();
  } catch (const std::exception& e) {
    return Result::failure(Diagnostic::inFile(
        file.string(), "plugin '" + plugin.name + "' failed: " + std::string(e.what())));
  } catch (...) {
    return Result::failure(
        Diagnostic::inFile(file.string(), "plugin '" + plugin.name + "' failed"));
  }
}

}  // namespace

std::string extensionOf(const fs::path& file) {
  std::string ext = file.extension().string();
  if (!ext.empty() && ext.front() == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

std::vector<fs::path> Registry::defaultSearchFolders() {
  std::vector<fs::path> folders;
  auto add = [&folders](const fs::path& p) {
    if (p.empty()) return;
    std::error_code ec;
    fs::path norm = fs::weakly_canonical(p, ec);
    if (ec) norm = p.lexically_normal();
    if (std::find(folders.begin(), folders.end(), norm) == folders.end()) folders.push_back(norm);
  };
  if (const char* env = std::getenv("HES_PLUGIN_PATH")) {
    std::string list(env);
    std::size_t start = 0;
    while (start <= list.size()) {
      std::size_t end = list.find(':', start);
      if (end == std::string::npos) end = list.size();
      fs::path entry(list.substr(start, end - start));
      // Relative entries would make loading depend on the current directory: never.
      if (entry.is_absolute()) add(entry);
      start = end + 1;
    }
  }
  if (fs::path lib = libraryFolder(); !lib.empty()) add(lib / HES_PLUGIN_SUBDIR);
  add(fs::path(HES_BUILD_PLUGIN_DIR));
  return folders;
}

Registry::Registry() : folders_(defaultSearchFolders()) {}
Registry::Registry(std::vector<fs::path> folders) : folders_(std::move(folders)) {}
// Plugin libraries stay loaded for the life of the process: objects they made may outlive us.
Registry::~Registry() = default;

Registry& Registry::instance() {
  static Registry registry;
  return registry;
}

void Registry::addReaderWriter(const std::string& name, ref_ptr<ReaderWriter> readerWriter) {
  std::lock_guard lock(mutex_);
  PluginRecord record;
  record.name = name;
  record.kind = HES_PLUGIN_READER_WRITER;
  for (const auto& f : readerWriter->formats())
    record.handles.push_back(f.extension);
  record.description = "registered in code";
  record.instance = readerWriter;
  plugins_.insert(plugins_.begin(), std::move(record));
}

const std::vector<PluginRecord>& Registry::plugins() {
  ensureLoaded();
  return plugins_;
}

const std::vector<std::string>& Registry::problems() {
  ensureLoaded();
  return problems_;
}

void Registry::ensureLoaded() {
  std::lock_guard lock(mutex_);
  if (loaded_) return;
  loaded_ = true;
  for (const auto& folder : folders_)
    loadFolder(folder);
}

void Registry::loadFolder(const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(kPluginPrefix, 0) == 0 && entry.path().extension() == ".so")
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files)
    loadLibrary(f);
}

void Registry::loadLibrary(const fs::path& file) {
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    problems_.push_back(file.string() + ": cannot load: " + (why ? why : "unknown error"));
    return;
  }
  auto entry = reinterpret_cast<HesPluginEntry>(dlsym(handle, HES_PLUGIN_ENTRY_SYMBOL));
  if (!entry) {
    problems_.push_back(file.string() + ": not a HES plugin (no " HES_PLUGIN_ENTRY_SYMBOL ")");
    dlclose(handle);
    return;
  }
  const HesPluginDescriptor* d = entry();
  if (!d) {
    problems_.push_back(file.string() + ": returned no descriptor");
    return;
  }
  if (d->abiVersion != HES_PLUGIN_ABI_VERSION) {
    problems_.push_back(file.string() + ": built for plugin ABI version " +
                        std::to_string(d->abiVersion) + ", this HES uses version " +
                        std::to_string(HES_PLUGIN_ABI_VERSION) + "; rebuild the plugin");
    dlclose(handle);
    return;
  }
  if (!kindName(d->kind) || !d->name || !d->create) {
    problems_.push_back(file.string() + ": malformed descriptor");
    return;
  }
  for (const auto& p : plugins_)
    if (p.kind == d->kind && p.name == d->name) {
      problems_.push_back(file.string() + ": plugin '" + d->name + "' already loaded from " +
                          (p.path.empty() ? std::string("code") : p.path.string()) +
                          "; this one is ignored");
      return;
    }
  PluginRecord record;
  record.name = d->name;
  record.kind = HesPluginKind(d->kind);
  record.handles = splitWords(d->handles);
  record.description = d->description ? d->description : "";
  record.path = file;
  record.create = d->create;
  if (record.kind == HES_PLUGIN_READER_WRITER) {
    Object* made = d->create();
    auto* rw = dynamic_cast<ReaderWriter*>(made);
    if (!rw) {
      problems_.push_back(file.string() + ": its factory made no reader/writer");
      ref_ptr<Object> discard(made);  // adopt and release
      return;
    }
    record.instance = ref_ptr<Object>(made);
  }
  plugins_.push_back(std::move(record));
}

const PluginRecord* Registry::findPlugin(HesPluginKind kind, const std::string& handled) {
  ensureLoaded();
  for (const auto& p : plugins_) {
    if (p.kind != kind) continue;
    if (p.name == handled) return &p;
    if (std::find(p.handles.begin(), p.handles.end(), handled) != p.handles.end()) return &p;
  }
  return nullptr;
}

ReaderWriter* Registry::findReaderWriter(const std::string& extension, bool forWriting,
                                         bool forImages) {
  ensureLoaded();
  for (const auto& p : plugins_) {
    auto* rw = dynamic_cast<ReaderWriter*>(p.instance.get());
    if (!rw) continue;
    for (const auto& f : rw->formats()) {
      if (f.extension != extension) continue;
      const bool can = forImages ? (forWriting ? f.writesImages : f.readsImages)
                                 : (forWriting ? f.writesNodes : f.readsNodes);
      if (can) return rw;
    }
  }
  return nullptr;
}

std::string Registry::describeSearch() const {
  std::ostringstream out;
  out << "folders searched for plugins:";
  if (folders_.empty()) out << " none";
  for (const auto& f : folders_) {
    std::error_code ec;
    out << "\n  " << f.string() << (fs::is_directory(f, ec) ? "" : " (does not exist)");
  }
  out << "\nplugins found:";
  if (plugins_.empty()) out << " none";
  for (const auto& p : plugins_) {
    out << "\n  " << p.name << " (" << kindName(p.kind) << ":";
    for (const auto& h : p.handles)
      out << ' ' << h;
    out << ")";
  }
  for (const auto& problem : problems_)
    out << "\nrefused: " << problem;
  return out.str();
}

namespace {

template <class Result, class Call>
Result readWith(Registry& registry, std::vector<PluginRecord> const& plugins, const fs::path& file,
                bool images, Call&& call) {
  std::error_code ec;
  if (!fs::exists(file, ec)) return Result::notFound(file.string());
  const std::string ext = extensionOf(file);
  for (const auto& p : plugins) {
    auto* rw = dynamic_cast<ReaderWriter*>(p.instance.get());
    if (!rw) continue;
    bool handles = false;
    for (const auto& f : rw->formats())
      if (f.extension == ext && (images ? f.readsImages : f.readsNodes)) handles = true;
    if (!handles) continue;
    Result r = guarded<Result>(p, file, [&] { return call(*rw); });
    if (r.status() != ReadStatus::NotHandled) return r;
  }
  return Result::notHandled(Diagnostic::inFile(
      file.string(), "no plugin reads " +
                         (ext.empty() ? std::string("files without an extension")
                                      : "'." + ext + "' " + (images ? "images" : "scenes")) +
                         "\n" + registry.describeSearch()));
}

template <class Call>
WriteResult writeWith(Registry& registry, const std::vector<PluginRecord>& plugins,
                      const fs::path& file, bool images, Call&& call) {
  const std::string ext = extensionOf(file);
  for (const auto& p : plugins) {
    auto* rw = dynamic_cast<ReaderWriter*>(p.instance.get());
    if (!rw) continue;
    bool handles = false;
    for (const auto& f : rw->formats())
      if (f.extension == ext && (images ? f.writesImages : f.writesNodes)) handles = true;
    if (!handles) continue;
    // Write beside the target and rename on success, so a failure leaves no half-written file.
    const fs::path tmp = temporarySibling(file);
    WriteResult r = guarded<WriteResult>(p, file, [&] { return call(*rw, tmp); });
    std::error_code ec;
    if (r.ok()) {
      fs::rename(tmp, file, ec);
      if (ec) {
        fs::remove(tmp, ec);
        return WriteResult::failure(
            Diagnostic::inFile(file.string(), "cannot move the written file into place"));
      }
      return r;
    }
    fs::remove(tmp, ec);
    if (r.status() == WriteStatus::NotHandled) continue;
    Diagnostic d = r.error();
    if (d.file == tmp.string()) d.file = file.string();
    WriteResult failed = WriteResult::failure(d);
    failed.warnings = r.warnings;
    return failed;
  }
  return WriteResult::notHandled(Diagnostic::inFile(
      file.string(), "no plugin writes " +
                         (ext.empty() ? std::string("files without an extension")
                                      : "'." + ext + "' " + (images ? "images" : "scenes")) +
                         "\n" + registry.describeSearch()));
}

}  // namespace

NodeResult Registry::readNode(const fs::path& file, const Options& options) {
  ensureLoaded();
  return readWith<NodeResult>(*this, plugins_, file, false,
                              [&](ReaderWriter& rw) { return rw.readNode(file, options); });
}

ImageResult Registry::readImage(const fs::path& file, const Options& options) {
  ensureLoaded();
  return readWith<ImageResult>(*this, plugins_, file, true,
                               [&](ReaderWriter& rw) { return rw.readImage(file, options); });
}

WriteResult Registry::writeNode(const Node& node, const fs::path& file, const Options& options) {
  ensureLoaded();
  return writeWith(*this, plugins_, file, false, [&](ReaderWriter& rw, const fs::path& tmp) {
    return rw.writeNode(node, tmp, options);
  });
}

WriteResult Registry::writeImage(const Image& image, const fs::path& file, const Options& options) {
  ensureLoaded();
  return writeWith(*this, plugins_, file, true, [&](ReaderWriter& rw, const fs::path& tmp) {
    return rw.writeImage(image, tmp, options);
  });
}

}  // namespace sg
