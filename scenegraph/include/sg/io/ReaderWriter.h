#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sg/core/Inherit.h"
#include "sg/core/Object.h"
#include "sg/io/Options.h"
#include "sg/io/ReadResult.h"

namespace sg {

class Node;
class Image;

struct FormatInfo {
  std::string extension;  // lower case, without the dot
  std::string description;
  bool readsNodes = false;
  bool writesNodes = false;
  bool readsImages = false;
  bool writesImages = false;
};

// A file format plugin. Every method is noexcept in spirit: failures are results, and nothing is
// thrown across the plugin boundary. Writers are handed the final path's temporary twin by the
// Registry, which renames it only on success, so a failed write never leaves a file behind.
class ReaderWriter : public Inherit<Object, ReaderWriter> {
 public:
  virtual std::vector<FormatInfo> formats() const = 0;

  virtual NodeResult readNode(const std::filesystem::path& file, const Options& options) const;
  virtual ImageResult readImage(const std::filesystem::path& file, const Options& options) const;
  virtual WriteResult writeNode(const Node& node, const std::filesystem::path& file,
                                const Options& options) const;
  virtual WriteResult writeImage(const Image& image, const std::filesystem::path& file,
                                 const Options& options) const;
};

}  // namespace sg
