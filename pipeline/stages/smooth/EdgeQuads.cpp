#include "EdgeQuads.h"

namespace hes::pipeline::smooth {

EdgeQuad EdgeQuads::read(const TriMesh& mesh, OpenMesh::EdgeHandle edge) {
  const auto h0 = mesh.halfedge_handle(edge, 0);
  const auto h1 = mesh.halfedge_handle(edge, 1);
  const auto opposite = [&](OpenMesh::HalfedgeHandle h) {
    return mesh.is_boundary(h)
               ? kNone
               : std::uint32_t(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)).idx());
  };
  return {std::uint32_t(mesh.to_vertex_handle(h1).idx()),
          std::uint32_t(mesh.to_vertex_handle(h0).idx()), opposite(h0), opposite(h1)};
}

void EdgeQuads::build(const TriMesh& mesh) {
  const std::size_t edges = mesh.n_edges();
  quads.resize(edges);
  for (std::size_t e = 0; e < edges; ++e)
    quads[e] = read(mesh, OpenMesh::EdgeHandle{int(e)});
}

}  // namespace hes::pipeline::smooth
