#include "MeshQuality.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ParallelRange.h"

namespace hes::pipeline {
namespace {

struct Partial {
  double volume6 = 0.0;
  double minAngle = std::numbers::pi;
  double sumMin = 0.0;
};

Partial measureFaces(const TriMesh& mesh, const TriMesh::Point& origin, std::size_t begin,
                     std::size_t end) {
  Partial q;
  for (std::size_t i = begin; i < end; ++i) {
    auto h = mesh.halfedge_handle(OpenMesh::FaceHandle{int(i)});
    const auto a = mesh.point(mesh.from_vertex_handle(h)) - origin;
    h = mesh.next_halfedge_handle(h);
    const auto b = mesh.point(mesh.from_vertex_handle(h)) - origin;
    const auto c = mesh.point(mesh.to_vertex_handle(h)) - origin;
    q.volume6 += OpenMesh::dot(a, OpenMesh::cross(b, c));
    // The smallest angle lies opposite the shortest side: one atan2 per triangle, which stays
    // accurate for slivers where acos would not.
    const auto ab = b - a, bc = c - b, ca = a - c;
    const double lab = ab.sqrnorm(), lbc = bc.sqrnorm(), lca = ca.sqrnorm();
    TriMesh::Point u, v;  // the two sides meeting at the smallest angle
    if (lab <= lbc && lab <= lca) {
      u = -bc, v = ca;  // at c
    } else if (lbc <= lca) {
      u = -ca, v = ab;  // at a
    } else {
      u = -ab, v = bc;  // at b
    }
    const double smallest = std::atan2(OpenMesh::cross(u, v).norm(), OpenMesh::dot(u, v));
    q.minAngle = std::min(q.minAngle, smallest);
    q.sumMin += smallest;
  }
  return q;
}

}  // namespace

MeshQuality measureQuality(const TriMesh& mesh) {
  MeshQuality q;
  const std::size_t faces = mesh.n_faces();
  if (faces == 0 || mesh.n_vertices() == 0) return q;
  const auto origin = mesh.point(OpenMesh::VertexHandle{0});
  // Two halves, always the same split, so the sums do not depend on the machine's threads; the
  // two parts run on two threads only for large meshes (a minimum of 3 keeps them inline).
  const std::size_t half = faces / 2;
  Partial parts[2];
  smooth::parallelRange(2, faces >= 40000 ? 2 : 3, [&](std::size_t begin, std::size_t end) {
    for (std::size_t part = begin; part < end; ++part) {
      parts[part] = measureFaces(mesh, origin, part == 0 ? 0 : half, part == 0 ? half : faces);
    }
  });
  const double toDeg = 180.0 / std::numbers::pi;
  q.volumeMm3 = (parts[0].volume6 + parts[1].volume6) / 6.0;
  q.minAngleDeg = std::min(parts[0].minAngle, parts[1].minAngle) * toDeg;
  q.meanMinAngleDeg = (parts[0].sumMin + parts[1].sumMin) / double(faces) * toDeg;
  return q;
}

}  // namespace hes::pipeline
