// A reader/writer for the made-up extensions `.hestest` (reads and writes a one-line text file
// holding a node name) and `.hesfail` (every read is an error at line 3, column 7), used by the
// registry tests.

#include <fstream>
#include <string>

#include "sg/io/Plugin.h"
#include "sg/io/ReaderWriter.h"
#include "sg/nodes/Group.h"

namespace {

class TestReaderWriter : public sg::Inherit<sg::ReaderWriter, TestReaderWriter> {
 public:
  std::vector<sg::FormatInfo> formats() const override {
    return {{"hestest", "registry test format", true, true, false, false},
            {"hesfail", "always fails", true, true, false, false}};
  }
  sg::NodeResult readNode(const std::filesystem::path& file, const sg::Options&) const override {
    if (file.extension() == ".hesfail")
      return sg::NodeResult::failure(sg::Diagnostic::at(file.string(), 3, 7, "bad token"));
    std::ifstream in(file);
    std::string name;
    std::getline(in, name);
    auto group = sg::Group::create();
    group->name = name;
    return sg::NodeResult::loaded(group);
  }
  sg::WriteResult writeNode(const sg::Node& node, const std::filesystem::path& file,
                            const sg::Options&) const override {
    std::ofstream out(file);
    out << node.name << '\n';
    out.close();
    // Writes something first and then fails, to prove the registry leaves nothing behind.
    if (node.name == "fail")
      return sg::WriteResult::failure(sg::Diagnostic::inFile(file.string(), "refused"));
    return sg::WriteResult::written();
  }
};

}  // namespace

HES_PLUGIN(HES_PLUGIN_READER_WRITER, "registrytest", "hestest hesfail", "registry test plugin",
           TestReaderWriter)
