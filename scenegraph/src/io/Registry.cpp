#include "sg/io/Registry.h"

#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <system_error>

#include "sg/io/FileIO.h"
#include "sg/io/PluginManifest.h"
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

}  // namespace

const char* pluginKindName(std::uint32_t kind) {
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

namespace {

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
Result guarded(const std::string& plugin, const fs::path& file, auto&& call) {
  try {
    return call();
  } catch (const std::exception& e) {
    return Result::failure(Diagnostic::inFile(
        file.string(), "plugin '" + plugin + "' failed: " + std::string(e.what())));
  } catch (...) {
    return Result::failure(Diagnostic::inFile(file.string(), "plugin '" + plugin + "' failed"));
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
  record.loaded = true;
  plugins_.insert(plugins_.begin(), std::move(record));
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
    if (!describeFromManifest(f)) loadLibrary(f);
}

bool Registry::describeFromManifest(const fs::path& file) {
  const fs::path manifestFile = manifestPathFor(file);
  std::error_code ec;
  const auto libraryTime = fs::last_write_time(file, ec);
  if (ec) return false;
  const auto manifestTime = fs::last_write_time(manifestFile, ec);
  // A manifest older than its library may describe another build of it: load the library.
  if (ec || manifestTime < libraryTime) return false;
  auto bytes = readFileBytes(manifestFile, 1 << 16);
  if (!std::holds_alternative<std::string>(bytes)) return false;
  const auto manifest = parseManifest(std::get<std::string>(bytes));
  if (!manifest || manifest->abiVersion != HES_PLUGIN_ABI_VERSION ||
      !pluginKindName(manifest->kind))
    return false;  // loading it gives the precise refusal
  PluginRecord record;
  record.name = manifest->name;
  record.kind = HesPluginKind(manifest->kind);
  record.handles = manifest->handles;
  record.description = manifest->description;
  record.path = file;
  addRecord(std::move(record));
  return true;
}

void Registry::addRecord(PluginRecord record) {
  for (const auto& p : plugins_)
    if (p.kind == record.kind && p.name == record.name) {
      shadowed_.push_back(record.path.string() + " (plugin '" + record.name + "' of " +
                          (p.path.empty() ? std::string("code") : p.path.string()) +
                          " comes first)");
      return;
    }
  plugins_.push_back(std::move(record));
}

const HesPluginDescriptor* Registry::openLibrary(const fs::path& file) {
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    problems_.push_back(file.string() + ": cannot load: " + (why ? why : "unknown error"));
    return nullptr;
  }
  auto entry = reinterpret_cast<HesPluginEntry>(dlsym(handle, HES_PLUGIN_ENTRY_SYMBOL));
  if (!entry) {
    problems_.push_back(file.string() + ": not a HES plugin (no " HES_PLUGIN_ENTRY_SYMBOL ")");
    dlclose(handle);
    return nullptr;
  }
  const HesPluginDescriptor* d = entry();
  if (!d) {
    problems_.push_back(file.string() + ": returned no descriptor");
    return nullptr;
  }
  if (d->abiVersion != HES_PLUGIN_ABI_VERSION) {
    problems_.push_back(file.string() + ": built for plugin ABI version " +
                        std::to_string(d->abiVersion) + ", this HES uses version " +
                        std::to_string(HES_PLUGIN_ABI_VERSION) + "; rebuild the plugin");
    dlclose(handle);
    return nullptr;
  }
  if (!pluginKindName(d->kind) || !d->name || !d->create) {
    problems_.push_back(file.string() + ": malformed descriptor");
    return nullptr;
  }
  return d;
}

bool Registry::instantiate(PluginRecord& record, const HesPluginDescriptor& d) {
  record.create = d.create;
  if (record.kind == HES_PLUGIN_READER_WRITER) {
    Object* made = d.create();
    if (!dynamic_cast<ReaderWriter*>(made)) {
      problems_.push_back(record.path.string() + ": its factory made no reader/writer");
      ref_ptr<Object> discard(made);  // adopt and release
      return false;
    }
    record.instance = ref_ptr<Object>(made);
  }
  record.loaded = true;
  return true;
}

void Registry::loadLibrary(const fs::path& file) {
  const HesPluginDescriptor* d = openLibrary(file);
  if (!d) return;
  PluginRecord record;
  record.name = d->name;
  record.kind = HesPluginKind(d->kind);
  record.handles = splitWords(d->handles);
  record.description = d->description ? d->description : "";
  record.path = file;
  for (const auto& p : plugins_)
    if (p.kind == record.kind && p.name == record.name) {
      addRecord(std::move(record));  // records the refusal
      return;
    }
  if (instantiate(record, *d)) plugins_.push_back(std::move(record));
}

bool Registry::realize(PluginRecord& record) {
  if (record.loaded) return true;
  if (record.failed) return false;
  record.failed = true;
  const HesPluginDescriptor* d = openLibrary(record.path);
  if (!d) return false;
  if (record.name != d->name || record.kind != d->kind) {
    problems_.push_back(record.path.string() + ": its manifest describes another plugin ('" +
                        record.name + "'); rebuild it");
    return false;
  }
  if (!instantiate(record, *d)) return false;
  record.failed = false;
  return true;
}

bool Registry::handles(const PluginRecord& record, HesPluginKind kind, const std::string& handled) {
  return record.kind == kind &&
         (record.name == handled ||
          std::find(record.handles.begin(), record.handles.end(), handled) != record.handles.end());
}

const std::vector<PluginRecord>& Registry::plugins() {
  ensureLoaded();
  std::lock_guard lock(mutex_);
  for (auto& p : plugins_)
    realize(p);
  std::erase_if(plugins_, [](const PluginRecord& p) { return !p.loaded; });
  return plugins_;
}

const PluginRecord* Registry::findPlugin(HesPluginKind kind, const std::string& handled) {
  ensureLoaded();
  std::lock_guard lock(mutex_);
  for (auto& p : plugins_)
    if (handles(p, kind, handled) && realize(p)) return &p;
  return nullptr;
}

std::vector<std::pair<std::string, ReaderWriter*>> Registry::readerWritersFor(
    const std::string& extension) {
  ensureLoaded();
  std::lock_guard lock(mutex_);
  std::vector<std::pair<std::string, ReaderWriter*>> found;
  for (auto& p : plugins_)
    if (handles(p, HES_PLUGIN_READER_WRITER, extension) && realize(p))
      if (auto* rw = dynamic_cast<ReaderWriter*>(p.instance.get())) found.emplace_back(p.name, rw);
  return found;
}

namespace {
bool supports(const ReaderWriter& rw, const std::string& extension, bool images, bool writing) {
  for (const auto& f : rw.formats())
    if (f.extension == extension && (images ? (writing ? f.writesImages : f.readsImages)
                                            : (writing ? f.writesNodes : f.readsNodes)))
      return true;
  return false;
}
}  // namespace

ReaderWriter* Registry::findReaderWriter(const std::string& extension, bool forWriting,
                                         bool forImages) {
  for (const auto& candidate : readerWritersFor(extension))
    if (supports(*candidate.second, extension, forImages, forWriting)) return candidate.second;
  return nullptr;
}

std::string Registry::describeSearch() const {
  std::lock_guard lock(mutex_);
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
    out << "\n  " << p.name << " (" << pluginKindName(p.kind) << ":";
    for (const auto& h : p.handles)
      out << ' ' << h;
    out << ")";
  }
  for (const auto& problem : problems_)
    out << "\nrefused: " << problem;
  for (const auto& s : shadowed_)
    out << "\nnot used: " << s;
  return out.str();
}

namespace {

template <class Result, class Call>
Result readWith(Registry& registry, const fs::path& file, bool images, Call&& call) {
  std::error_code ec;
  if (!fs::exists(file, ec)) return Result::notFound(file.string());
  const std::string ext = extensionOf(file);
  for (const auto& [name, rw] : registry.readerWritersFor(ext)) {
    if (!supports(*rw, ext, images, false)) continue;
    ReaderWriter& reader = *rw;
    Result r = guarded<Result>(name, file, [&] { return call(reader); });
    if (r.status() != ReadStatus::NotHandled) return r;
  }
  return Result::notHandled(Diagnostic::inFile(
      file.string(), "no plugin reads " +
                         (ext.empty() ? std::string("files without an extension")
                                      : "'." + ext + "' " + (images ? "images" : "scenes")) +
                         "\n" + registry.describeSearch()));
}

template <class Call>
WriteResult writeWith(Registry& registry, const fs::path& file, bool images, Call&& call) {
  const std::string ext = extensionOf(file);
  for (const auto& [name, rw] : registry.readerWritersFor(ext)) {
    if (!supports(*rw, ext, images, true)) continue;
    ReaderWriter& writer = *rw;
    // Write beside the target and rename on success, so a failure leaves no half-written file.
    const fs::path tmp = temporarySibling(file);
    WriteResult r = guarded<WriteResult>(name, file, [&] { return call(writer, tmp); });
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
  return readWith<NodeResult>(*this, file, false,
                              [&](ReaderWriter& rw) { return rw.readNode(file, options); });
}

ImageResult Registry::readImage(const fs::path& file, const Options& options) {
  ensureLoaded();
  return readWith<ImageResult>(*this, file, true,
                               [&](ReaderWriter& rw) { return rw.readImage(file, options); });
}

WriteResult Registry::writeNode(const Node& node, const fs::path& file, const Options& options) {
  ensureLoaded();
  return writeWith(*this, file, false, [&](ReaderWriter& rw, const fs::path& tmp) {
    return rw.writeNode(node, tmp, options);
  });
}

WriteResult Registry::writeImage(const Image& image, const fs::path& file, const Options& options) {
  ensureLoaded();
  return writeWith(*this, file, true, [&](ReaderWriter& rw, const fs::path& tmp) {
    return rw.writeImage(image, tmp, options);
  });
}

}  // namespace sg
