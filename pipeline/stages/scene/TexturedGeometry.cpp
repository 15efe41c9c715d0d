#include "TexturedGeometry.h"

#include <cmath>
#include <cstdint>

namespace hes::pipeline {

std::variant<sg::ref_ptr<sg::Geometry>, sg::Diagnostic> toTexturedGeometry(
    const SurfaceMesh& surface) {
  const TriMesh& mesh = surface.mesh;
  if (!mesh.has_halfedge_texcoords2D()) {
    return sg::Diagnostic::inFile("scene",
                                  "the mesh has no texture coordinates: run the uv stage first");
  }
  if (mesh.n_faces() == 0) return sg::Diagnostic::inFile("scene", "the mesh has no triangles");
  auto geometry = sg::Geometry::create();
  geometry->texCoords.resize(1);
  auto& uvs = geometry->texCoords[0];
  geometry->vertices.reserve(mesh.n_vertices() * 5 / 4);
  uvs.reserve(mesh.n_vertices() * 5 / 4);
  // Per mesh vertex, the first copy made of it; further copies chain through `nextCopy`.
  constexpr std::uint32_t kNone = UINT32_MAX;
  std::vector<std::uint32_t> firstCopy(mesh.n_vertices(), kNone), nextCopy;
  nextCopy.reserve(mesh.n_vertices() * 5 / 4);
  std::vector<std::uint32_t> indices;
  indices.reserve(mesh.n_faces() * 3);
  for (auto f : mesh.faces()) {
    if (mesh.status(f).deleted()) continue;
    for (auto h : mesh.fh_range(f)) {
      const auto v = mesh.to_vertex_handle(h);
      const auto t = mesh.texcoord2D(h);
      const glm::vec2 uv(t[0], t[1]);
      if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) {
        return sg::Diagnostic::inFile("scene", "a texture coordinate is not a number");
      }
      std::uint32_t at = firstCopy[std::size_t(v.idx())];
      while (at != kNone && uvs[at] != uv)
        at = nextCopy[at];
      if (at == kNone) {
        at = std::uint32_t(geometry->vertices.size());
        const auto& p = mesh.point(v);
        geometry->vertices.emplace_back(float(p[0]), float(p[1]), float(p[2]));
        uvs.push_back(uv);
        nextCopy.push_back(firstCopy[std::size_t(v.idx())]);
        firstCopy[std::size_t(v.idx())] = at;
      }
      indices.push_back(at);
    }
  }
  geometry->primitives.push_back(
      sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, std::move(indices)));
  geometry->dirty();
  return geometry;
}

}  // namespace hes::pipeline
