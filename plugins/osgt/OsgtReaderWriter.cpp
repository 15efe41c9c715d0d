#include "OsgtReaderWriter.h"

#include <exception>
#include <system_error>

#include "OsgtReader.h"
#include "OsgtWriter.h"
#include "sg/io/FileIO.h"
#include "sg/io/Plugin.h"

namespace hes::osgt {

std::vector<sg::FormatInfo> OsgtReaderWriter::formats() const {
  sg::FormatInfo info;
  info.extension = "osgt";
  info.description = "OpenSceneGraph ASCII scene (native format)";
  info.readsNodes = true;
  info.writesNodes = true;
  return {info};
}

sg::NodeResult OsgtReaderWriter::readNode(const std::filesystem::path& file,
                                          const sg::Options& options) const {
  return sg::parseFile<sg::NodeResult>(file,
                                       [&](const std::string& bytes, const std::string& name) {
                                         return readOsgt(bytes, name, options);
                                       });
}

sg::WriteResult OsgtReaderWriter::writeNode(const sg::Node& node, const std::filesystem::path& file,
                                            const sg::Options& options) const {
  try {
    return writeOsgt(node, file, options);
  } catch (const std::exception& e) {
    return sg::WriteResult::failure(sg::Diagnostic::inFile(file.string(), e.what()));
  } catch (...) {
    return sg::WriteResult::failure(sg::Diagnostic::inFile(file.string(), "unexpected failure"));
  }
}

}  // namespace hes::osgt

HES_PLUGIN(HES_PLUGIN_READER_WRITER, "osgt", "osgt", "OpenSceneGraph ASCII scene (native format)",
           hes::osgt::OsgtReaderWriter)
