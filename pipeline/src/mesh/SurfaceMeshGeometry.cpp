#include "pipeline/mesh/SurfaceMeshGeometry.h"

namespace hes::pipeline {

sg::ref_ptr<sg::Geometry> toGeometry(const SurfaceMesh& surface) {
  TriMesh mesh = surface.mesh;  // a copy: normals are computed without touching the stage's data
  mesh.request_face_normals();
  mesh.request_vertex_normals();
  mesh.update_normals();
  auto geometry = sg::Geometry::create();
  geometry->vertices.reserve(mesh.n_vertices());
  geometry->normals.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    const auto& n = mesh.normal(v);
    geometry->vertices.emplace_back(float(p[0]), float(p[1]), float(p[2]));
    geometry->normals.emplace_back(float(n[0]), float(n[1]), float(n[2]));
  }
  std::vector<std::uint32_t> indices;
  indices.reserve(mesh.n_faces() * 3);
  for (auto f : mesh.faces()) {
    if (mesh.status(f).deleted()) continue;
    for (auto v : mesh.fv_range(f))
      indices.push_back(std::uint32_t(v.idx()));
  }
  geometry->normalBinding = sg::Binding::PerVertex;
  geometry->primitives.push_back(
      sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, std::move(indices)));
  geometry->dirty();
  return geometry;
}

}  // namespace hes::pipeline
