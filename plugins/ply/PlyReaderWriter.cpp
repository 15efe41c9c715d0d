#include "PlyReaderWriter.h"

#include "PlyReader.h"
#include "PlyWriter.h"
#include "sg/io/FileIO.h"
#include "sg/io/Plugin.h"

namespace hes::ply {

std::vector<sg::FormatInfo> PlyReaderWriter::formats() const {
  sg::FormatInfo info;
  info.extension = "ply";
  info.description = "Stanford polygon file";
  info.readsNodes = true;
  info.writesNodes = true;
  return {info};
}

sg::NodeResult PlyReaderWriter::readNode(const std::filesystem::path& file,
                                         const sg::Options& options) const {
  try {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return sg::NodeResult::notFound(file.string());
    auto bytes = sg::readFileBytes(file);
    if (auto* error = std::get_if<sg::Diagnostic>(&bytes)) return sg::NodeResult::failure(*error);
    return readPly(std::get<std::string>(bytes), file.string(), options);
  } catch (const std::exception& e) {
    return sg::NodeResult::failure(sg::Diagnostic::inFile(file.string(), e.what()));
  }
}

sg::WriteResult PlyReaderWriter::writeNode(const sg::Node& node, const std::filesystem::path& file,
                                           const sg::Options& options) const {
  return writePly(node, file, options);
}

}  // namespace hes::ply

HES_PLUGIN(HES_PLUGIN_READER_WRITER, "ply", "ply", "Stanford polygon file",
           hes::ply::PlyReaderWriter)
