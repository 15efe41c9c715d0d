#pragma once

#include "sg/io/ReaderWriter.h"

namespace hesdemo {

// Reads `.hesdemo`, a made-up text format small enough to show a whole plugin:
//   hesdemo 1
//   vertex X Y Z        (any number, before the triangles that use them)
//   triangle A B C      (0-based vertex indices)
class DemoReaderWriter : public sg::ReaderWriter {
 public:
  std::vector<sg::FormatInfo> formats() const override;
  sg::NodeResult readNode(const std::filesystem::path& file,
                          const sg::Options& options) const override;
};

}  // namespace hesdemo
