#include "TestShapes.h"

#include <cmath>

namespace hes_test {

namespace hp = hes::pipeline;

sg::ref_ptr<hp::LabelVolume> voxelise(const hp::VolumeGeometry& grid,
                                      const std::function<bool(const glm::dvec3& mm)>& inside) {
  auto mask = hp::LabelVolume::create(grid, std::uint8_t(0));
  for (int k = 0; k < grid.dims.z; ++k) {
    for (int j = 0; j < grid.dims.y; ++j) {
      for (int i = 0; i < grid.dims.x; ++i) {
        if (inside(grid.indexToPhysical({i, j, k}))) mask->at(i, j, k) = 1;
      }
    }
  }
  return mask;
}

MeshStats measure(const hp::TriMesh& mesh) {
  MeshStats s;
  s.vertices = mesh.n_vertices();
  s.edges = mesh.n_edges();
  s.faces = mesh.n_faces();
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) ++s.boundaryEdges;
  }
  for (auto v : mesh.vertices()) {
    if (!mesh.is_manifold(v)) ++s.nonManifoldVertices;
  }
  // About the first point, so that far-off patient origins cost no precision.
  const auto origin = s.vertices ? mesh.point(*mesh.vertices_begin()) : hp::TriMesh::Point(0, 0, 0);
  std::vector<double> areas;
  for (auto f : mesh.faces()) {
    hp::TriMesh::Point p[3];
    int n = 0;
    for (auto v : mesh.fv_range(f))
      p[n++] = mesh.point(v) - origin;
    const auto c = OpenMesh::cross(p[1] - p[0], p[2] - p[0]);
    areas.push_back(0.5 * c.norm());
    s.area += areas.back();
    s.signedVolume += OpenMesh::dot(p[0], OpenMesh::cross(p[1], p[2])) / 6.0;
  }
  const double mean = s.faces ? s.area / double(s.faces) : 0.0;
  for (double a : areas) {
    if (a < 1e-9 * mean) ++s.degenerateFaces;
  }
  return s;
}

}  // namespace hes_test
