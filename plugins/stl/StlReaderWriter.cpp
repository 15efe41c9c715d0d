#include "StlReaderWriter.h"

#include <exception>
#include <variant>

#include "StlReader.h"
#include "sg/io/FileIO.h"
#include "sg/io/Plugin.h"
#include "sg/nodes/Node.h"

namespace hes::stl {

std::vector<sg::FormatInfo> StlReaderWriter::formats() const {
  sg::FormatInfo stl;
  stl.extension = "stl";
  stl.description = "Stereolithography (ASCII and binary)";
  stl.readsNodes = true;
  stl.writesNodes = true;
  return {stl};
}

sg::NodeResult StlReaderWriter::readNode(const std::filesystem::path& file,
                                         const sg::Options& options) const {
  return sg::parseFile<sg::NodeResult>(file,
                                       [&](const std::string& bytes, const std::string& name) {
                                         return readStl(bytes, name, options);
                                       });
}

sg::WriteResult StlReaderWriter::writeNode(const sg::Node& node, const std::filesystem::path& file,
                                           const sg::Options& options) const {
  return writeStl(node, file, options);
}

}  // namespace hes::stl

HES_PLUGIN(HES_PLUGIN_READER_WRITER, "stl", "stl", "Stereolithography", hes::stl::StlReaderWriter)
