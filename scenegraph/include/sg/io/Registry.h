#pragma once

#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "sg/core/ref_ptr.h"
#include "sg/io/Options.h"
#include "sg/io/Plugin.h"
#include "sg/io/ReadResult.h"
#include "sg/io/ReaderWriter.h"

namespace sg {

class Node;
class Image;
class Object;

struct PluginRecord {
  std::string name;
  HesPluginKind kind = HES_PLUGIN_READER_WRITER;
  std::vector<std::string> handles;
  std::string description;
  std::filesystem::path path;  // empty for a plugin registered in code
  sg::Object* (*create)() = nullptr;
  ref_ptr<Object> instance;  // reader/writers: the one instance the registry uses
  // False while the plugin is known only from its manifest; the library is opened on first use.
  bool loaded = false;
  bool failed = false;  // opening it was tried and refused (see problems())
};

// Finds, loads and dispatches to plugins. A default registry exists (instance()); tests make
// their own with chosen folders. Plugins are found once, on first use, in the folders of
// searchFolders() in order; the first plugin of a name wins. A plugin with an up-to-date manifest
// beside it is opened only when a file it handles is read or written; one without is opened at
// once.
class Registry {
 public:
  // Folders from HES_PLUGIN_PATH (absolute only), then beside the installed libsg, then the
  // build tree's plugin folder.
  Registry();
  explicit Registry(std::vector<std::filesystem::path> folders);
  ~Registry();
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  static Registry& instance();
  static std::vector<std::filesystem::path> defaultSearchFolders();

  const std::vector<std::filesystem::path>& searchFolders() const { return folders_; }

  // Registers an object made in code (tests, static builds) ahead of those found on disk.
  void addReaderWriter(const std::string& name, ref_ptr<ReaderWriter> readerWriter);

  // Every plugin, each loaded (so that a refusal shows in problems()); those refused are dropped.
  const std::vector<PluginRecord>& plugins();
  // Plugins that were found but refused (another ABI version, no entry point, failed dlopen).
  const std::vector<std::string>& problems();
  // Plugins found in a later folder under the name of one already found: not loaded.
  const std::vector<std::string>& shadowed() {
    ensureLoaded();
    return shadowed_;
  }

  const PluginRecord* findPlugin(HesPluginKind kind, const std::string& handled);
  ReaderWriter* findReaderWriter(const std::string& extension, bool forWriting, bool forImages);
  // The reader/writers whose descriptors name `extension`, loading just those, with their names.
  std::vector<std::pair<std::string, ReaderWriter*>> readerWritersFor(const std::string& extension);
  // The plugin records as they stand, without loading anything.
  const std::vector<PluginRecord>& knownPlugins() {
    ensureLoaded();
    return plugins_;
  }

  NodeResult readNode(const std::filesystem::path& file, const Options& options = {});
  ImageResult readImage(const std::filesystem::path& file, const Options& options = {});
  WriteResult writeNode(const Node& node, const std::filesystem::path& file,
                        const Options& options = {});
  WriteResult writeImage(const Image& image, const std::filesystem::path& file,
                         const Options& options = {});

  // The "nothing handles this" text: the folders searched and the plugins found in them.
  std::string describeSearch() const;

 private:
  void ensureLoaded();
  void loadFolder(const std::filesystem::path& folder);
  void loadLibrary(const std::filesystem::path& file);
  bool describeFromManifest(const std::filesystem::path& file);
  void addRecord(PluginRecord record);
  const HesPluginDescriptor* openLibrary(const std::filesystem::path& file);
  bool instantiate(PluginRecord& record, const HesPluginDescriptor& descriptor);
  bool realize(PluginRecord& record);
  static bool handles(const PluginRecord& record, HesPluginKind kind, const std::string& handled);

  std::vector<std::filesystem::path> folders_;
  std::vector<PluginRecord> plugins_;
  std::vector<std::string> problems_;
  std::vector<std::string> shadowed_;
  bool loaded_ = false;
  // Mutable so that describeSearch() can take it too: readers run on several threads (the
  // OSGT reader decodes a scene's images in parallel) and may all fail at once.
  mutable std::recursive_mutex mutex_;
};

// "reader/writer", "stage" or "device"; null for a kind this HES does not know.
const char* pluginKindName(std::uint32_t kind);

// Lower-case extension of a path without the dot ("liver.PLY" -> "ply").
std::string extensionOf(const std::filesystem::path& file);

}  // namespace sg
