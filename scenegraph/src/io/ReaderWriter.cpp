#include "sg/io/ReaderWriter.h"

#include "sg/nodes/Node.h"
#include "sg/state/Image.h"

namespace sg {

const char* toString(ReadStatus status) {
  switch (status) {
    case ReadStatus::Loaded:
      return "loaded";
    case ReadStatus::NotHandled:
      return "not handled";
    case ReadStatus::NotFound:
      return "not found";
    case ReadStatus::Error:
      return "error";
  }
  return "unknown";
}

NodeResult ReaderWriter::readNode(const std::filesystem::path& file, const Options&) const {
  return NodeResult::notHandled(Diagnostic::inFile(file.string(), "does not read scenes"));
}
ImageResult ReaderWriter::readImage(const std::filesystem::path& file, const Options&) const {
  return ImageResult::notHandled(Diagnostic::inFile(file.string(), "does not read images"));
}
WriteResult ReaderWriter::writeNode(const Node&, const std::filesystem::path& file,
                                    const Options&) const {
  return WriteResult::notHandled(Diagnostic::inFile(file.string(), "does not write scenes"));
}
WriteResult ReaderWriter::writeImage(const Image&, const std::filesystem::path& file,
                                     const Options&) const {
  return WriteResult::notHandled(Diagnostic::inFile(file.string(), "does not write images"));
}

}  // namespace sg
