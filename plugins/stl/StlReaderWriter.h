#pragma once

#include "sg/io/ReaderWriter.h"

namespace hes::stl {

// The "stl" plugin: reads ASCII and binary STL, writes binary (ASCII with "stl.ascii").
class StlReaderWriter : public sg::Inherit<sg::ReaderWriter, StlReaderWriter> {
 public:
  std::vector<sg::FormatInfo> formats() const override;
  sg::NodeResult readNode(const std::filesystem::path& file,
                          const sg::Options& options) const override;
  sg::WriteResult writeNode(const sg::Node& node, const std::filesystem::path& file,
                            const sg::Options& options) const override;
};

}  // namespace hes::stl
