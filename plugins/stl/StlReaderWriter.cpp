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
  try {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return sg::NodeResult::notFound(file.string());
    auto bytes = sg::readFileBytes(file);
    if (auto* error = std::get_if<sg::Diagnostic>(&bytes))
      return sg::NodeResult::failure(std::move(*error));
    return readStl(std::get<std::string>(bytes), file.string(), options);
  } catch (const std::exception& e) {
    return sg::NodeResult::failure(
        sg::Diagnostic::inFile(file.string(), std::string("cannot read STL: ") + e.what()));
  }
}

sg::WriteResult StlReaderWriter::writeNode(const sg::Node& node, const std::filesystem::path& file,
                                           const sg::Options& options) const {
  return writeStl(node, file, options);
}

}  // namespace hes::stl

HES_PLUGIN(HES_PLUGIN_READER_WRITER, "stl", "stl", "Stereolithography", hes::stl::StlReaderWriter)
