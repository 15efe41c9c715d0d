#pragma once

#include <filesystem>
#include <string>

#include "PlyMesh.h"
#include "sg/io/Options.h"
#include "sg/io/ReadResult.h"

namespace sg {
class Node;
}

namespace hes::ply {

// Writes every geometry under `node` as one PLY mesh (Transforms applied to positions and
// normals). Binary little endian unless the option "ply.ascii" (or "ply.bigEndian") is set.
// Vertex properties: float x y z; float nx ny nz; uchar red green blue alpha; float texture_u
// texture_v (the names MeshLab, VTK and OpenSceneGraph read), each only when every geometry has
// it per vertex. Faces: "list uchar int vertex_indices", triangles only. Never throws.
sg::WriteResult writePly(const sg::Node& node, const std::filesystem::path& file,
                         const sg::Options& options);

// Encodes one PlyMesh; the header and the body share the choice of format made here.
class PlyWriter {
 public:
  enum class Encoding { Ascii, BinaryLittleEndian, BinaryBigEndian };

  explicit PlyWriter(Encoding encoding) : encoding_(encoding) {}

  // The whole file, or an empty string and `error` set when the mesh cannot be written.
  std::string encode(const PlyMesh& mesh, std::string& error) const;

 private:
  std::string header(const PlyMesh& mesh) const;
  void appendFloat(std::string& out, float value) const;
  void appendInt(std::string& out, std::int32_t value) const;
  void appendByte(std::string& out, std::uint8_t value) const;
  void endRecord(std::string& out) const;

  Encoding encoding_;
};

}  // namespace hes::ply
