#pragma once

#include "sg/io/ReaderWriter.h"

namespace hesdemo {

// Reads and writes `.hesdemo` (see CMakeLists.txt for the format). A reader/writer is one object
// the registry keeps for the life of the program; it holds no state, so the registry may call it
// from several threads at once.
class DemoReaderWriter : public sg::ReaderWriter {
 public:
  std::vector<sg::FormatInfo> formats() const override;
  sg::NodeResult readNode(const std::filesystem::path& file,
                          const sg::Options& options) const override;
  sg::WriteResult writeNode(const sg::Node& node, const std::filesystem::path& file,
                            const sg::Options& options) const override;
};

}  // namespace hesdemo
