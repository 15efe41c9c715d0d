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
  return sg::parseFile<sg::NodeResult>(file,
                                       [&](const std::string& bytes, const std::string& name) {
                                         return readPly(bytes, name, options);
                                       });
}

sg::WriteResult PlyReaderWriter::writeNode(const sg::Node& node, const std::filesystem::path& file,
                                           const sg::Options& options) const {
  return writePly(node, file, options);
}

}  // namespace hes::ply

HES_PLUGIN(HES_PLUGIN_READER_WRITER, "ply", "ply", "Stanford polygon file",
           hes::ply::PlyReaderWriter)
