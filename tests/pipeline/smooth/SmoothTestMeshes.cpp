#include "SmoothTestMeshes.h"

#include <cmath>
#include <random>

#include "SurfaceExtraction.h"
#include "TestShapes.h"

namespace hes_test {

namespace hp = hes::pipeline;

sg::ref_ptr<hp::SurfaceMesh> marchingCubesSphere(double radiusMm, double sigmaMm) {
  hp::VolumeGeometry g;
  const int n = int(std::ceil(2.0 * radiusMm)) + 8;
  g.dims = {n, n, n};
  g.origin = {-12.0, 40.0, 250.0};  // off the origin, as patient coordinates are
  const glm::dvec3 c =
      g.indexToPhysical(glm::dvec3(g.dims - 1) * 0.5 + glm::dvec3(0.31, 0.17, 0.23));
  auto mask = voxelise(g, [&](const glm::dvec3& p) { return glm::distance(p, c) <= radiusMm; });
  hp::SurfaceOptions options;
  options.smoothingSigmaMm = sigmaMm;
  options.isoValue = sigmaMm > 0.0 ? 0.47 : 0.5;
  auto result = hp::extractSurface(*mask, options);
  if (!std::holds_alternative<sg::ref_ptr<hp::SurfaceMesh>>(result)) return nullptr;
  return std::get<sg::ref_ptr<hp::SurfaceMesh>>(result);
}

void jitterRadially(hp::TriMesh& mesh, const glm::dvec3& centre, double amplitudeMm,
                    unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> offset(-amplitudeMm, amplitudeMm);
  const hp::TriMesh::Point c(centre.x, centre.y, centre.z);
  for (auto v : mesh.vertices()) {
    const auto d = mesh.point(v) - c;
    const double r = d.norm();
    if (r > 0.0) mesh.set_point(v, c + d * ((r + offset(random)) / r));
  }
}

RadiusStats radiusStats(const hp::TriMesh& mesh) {
  hp::TriMesh::Point c(0, 0, 0);
  for (auto v : mesh.vertices())
    c += mesh.point(v);
  c /= double(mesh.n_vertices());
  RadiusStats s;
  double sum2 = 0.0;
  for (auto v : mesh.vertices()) {
    const double r = (mesh.point(v) - c).norm();
    s.mean += r;
    sum2 += r * r;
  }
  const double n = double(mesh.n_vertices());
  s.mean /= n;
  s.stddev = std::sqrt(std::max(sum2 / n - s.mean * s.mean, 0.0));
  return s;
}

hp::TriMesh makeMesh(const std::vector<glm::dvec3>& points,
                     const std::vector<glm::ivec3>& triangles) {
  hp::TriMesh mesh;
  std::vector<hp::TriMesh::VertexHandle> v;
  for (const auto& p : points)
    v.push_back(mesh.add_vertex({p.x, p.y, p.z}));
  for (const auto& t : triangles)
    mesh.add_face(v[std::size_t(t.x)], v[std::size_t(t.y)], v[std::size_t(t.z)]);
  return mesh;
}

bool allPointsFinite(const hp::TriMesh& mesh) {
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) return false;
  }
  return true;
}

}  // namespace hes_test
