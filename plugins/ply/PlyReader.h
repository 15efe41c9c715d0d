#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "PlyHeader.h"
#include "sg/io/Options.h"
#include "sg/io/ReadResult.h"
#include "sg/nodes/Node.h"

namespace sg {
class Geometry;
}

namespace hes::ply {

class PlyBodyCursor;

// Parses a whole PLY file held in memory into one sg::Geometry named after the file's stem.
// `fileName` is used for that name and in every diagnostic. Options: "ply.noSmooth" leaves
// normals out when the file has none (by default they are computed as OpenSceneGraph's PLY
// reader does, with sg::smooth at a crease angle of pi/2). Never throws.
sg::NodeResult readPly(std::string_view bytes, const std::string& fileName,
                       const sg::Options& options);

// One read of one file: the header, then each element in the order the header declares them.
class PlyReader {
 public:
  PlyReader(std::string_view bytes, std::string fileName, const sg::Options& options);
  ~PlyReader();

  sg::NodeResult read();

 private:
  std::optional<sg::Diagnostic> checkCounts() const;
  std::optional<sg::Diagnostic> readVertices(const PlyElement& element);
  std::optional<sg::Diagnostic> readFaces(const PlyElement& element, int indexProperty);
  std::optional<sg::Diagnostic> skipElement(const PlyElement& element);
  // Reads (and discards) the items of a list property after checking its count is plausible.
  std::optional<sg::Diagnostic> skipList(const PlyProperty& property, std::string_view element,
                                         std::uint64_t record);
  sg::Diagnostic failed(std::string_view element, std::uint64_t record) const;

  std::string_view bytes_;
  std::string file_;
  const sg::Options& options_;
  PlyHeader header_;
  std::unique_ptr<PlyBodyCursor> cursor_;
  sg::Geometry* geometry_ = nullptr;
  std::uint64_t vertexCount_ = 0;
  std::vector<std::uint32_t> triangles_;
  std::uint64_t degenerateFaces_ = 0;
  std::size_t degenerateWarning_ = 0;
  std::vector<sg::Diagnostic> warnings_;
};

}  // namespace hes::ply
