#pragma once

#include <vector>

#include "sg/io/ReaderWriter.h"

namespace hes::osgt {

// The plugin object: reads and writes .osgt, HES's native format (see OsgtReader.h and
// OsgtWriter.h).
class OsgtReaderWriter : public sg::Inherit<sg::ReaderWriter, OsgtReaderWriter> {
 public:
  std::vector<sg::FormatInfo> formats() const override;
  sg::NodeResult readNode(const std::filesystem::path& file,
                          const sg::Options& options) const override;
  sg::WriteResult writeNode(const sg::Node& node, const std::filesystem::path& file,
                            const sg::Options& options) const override;
};

}  // namespace hes::osgt
