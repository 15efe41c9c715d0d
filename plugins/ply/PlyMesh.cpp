#include "PlyMesh.h"

#include <limits>

#include "sg/nodes/Geometry.h"
#include "sg/visitors/GeometryInstances.h"

namespace hes::ply {

namespace {

// Per-vertex values of an attribute, expanding an overall one; empty when it has no usable
// binding for a PLY vertex.
template <class V>
bool perVertex(const std::vector<V>& values, sg::Binding binding, std::size_t vertices) {
  if (binding == sg::Binding::PerVertex) return values.size() == vertices && vertices > 0;
  return binding == sg::Binding::Overall && !values.empty();
}

template <class V>
void append(std::vector<V>& out, const std::vector<V>& values, sg::Binding binding,
            std::size_t vertices) {
  if (binding == sg::Binding::Overall)
    out.insert(out.end(), vertices, values.front());
  else
    out.insert(out.end(), values.begin(), values.end());
}

}  // namespace

std::variant<PlyMesh, std::string> mergeMesh(const sg::Node& node) {
  const std::vector<sg::GeometryInstance> pieces = sg::collectGeometryInstances(node);
  if (pieces.empty()) return std::string("nothing to write: the scene holds no geometry");
  bool normals = true, colors = true, texCoords = true;
  std::uint64_t total = 0;
  for (const sg::GeometryInstance& piece : pieces) {
    const sg::Geometry& g = *piece.geometry;
    if (std::string why = g.validate(); !why.empty()) return "geometry '" + g.name + "': " + why;
    const std::size_t n = g.vertices.size();
    total += n;
    if (n == 0) continue;
    normals = normals && perVertex(g.normals, g.normalBinding, n);
    colors = colors && perVertex(g.colors, g.colorBinding, n);
    texCoords = texCoords && !g.texCoords.empty() && g.texCoords[0].size() == n;
  }
  // Faces are written as "list uchar int", so every index must fit an int.
  if (total > std::uint64_t(std::numeric_limits<std::int32_t>::max()))
    return "too many vertices for a PLY file with int indices: " + std::to_string(total);
  if (total == 0) normals = colors = texCoords = false;

  PlyMesh mesh;
  mesh.positions.reserve(total);
  for (const sg::GeometryInstance& piece : pieces) {
    const sg::Geometry& g = *piece.geometry;
    const std::size_t n = g.vertices.size();
    if (n == 0) continue;
    const auto base = std::uint32_t(mesh.positions.size());
    // Identity is common and kept bit-exact, so a written file reads back equal.
    const bool identity = piece.matrix == glm::dmat4(1.0);
    const glm::dmat3 normalMatrix = sg::normalMatrix(piece.matrix);
    for (const glm::vec3& v : g.vertices)
      mesh.positions.push_back(identity ? v : glm::vec3(piece.matrix * glm::dvec4(v, 1.0)));
    if (normals) {
      const std::size_t first = mesh.normals.size();
      append(mesh.normals, g.normals, g.normalBinding, n);
      if (!identity)
        for (std::size_t i = first; i < mesh.normals.size(); ++i) {
          const glm::dvec3 t = normalMatrix * glm::dvec3(mesh.normals[i]);
          const double length = glm::length(t);
          mesh.normals[i] = glm::vec3(length > 0.0 ? t / length : t);
        }
    }
    if (colors) append(mesh.colors, g.colors, g.colorBinding, n);
    if (texCoords)
      mesh.texCoords.insert(mesh.texCoords.end(), g.texCoords[0].begin(), g.texCoords[0].end());
    for (const sg::PrimitiveSet& set : g.primitives)
      sg::forEachTriangle(set, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        mesh.triangles.insert(mesh.triangles.end(), {base + a, base + b, base + c});
      });
  }
  return mesh;
}

}  // namespace hes::ply
