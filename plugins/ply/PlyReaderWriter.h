#pragma once

#include "sg/io/ReaderWriter.h"
#include "sg/nodes/Node.h"

namespace hes::ply {

// The "ply" plugin: Stanford polygon files, read (ASCII and both binary byte orders) and written.
class PlyReaderWriter : public sg::Inherit<sg::ReaderWriter, PlyReaderWriter> {
 public:
  std::vector<sg::FormatInfo> formats() const override;
  sg::NodeResult readNode(const std::filesystem::path& file,
                          const sg::Options& options) const override;
  sg::WriteResult writeNode(const sg::Node& node, const std::filesystem::path& file,
                            const sg::Options& options) const override;
};

}  // namespace hes::ply
