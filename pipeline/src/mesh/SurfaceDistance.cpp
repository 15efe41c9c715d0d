#include "pipeline/mesh/SurfaceDistance.h"

#include <algorithm>
#include <array>
#include <glm/glm.hpp>
#include <vector>

#include "pipeline/mesh/SurfaceProjector.h"

namespace hes::pipeline {

namespace {

using Triangle = std::array<glm::dvec3, 3>;

glm::dvec3 toGlm(const TriMesh::Point& p) {
  return {p[0], p[1], p[2]};
}

SurfaceDistance distanceOf(const std::vector<Triangle>& from, const TriMesh& to) {
  SurfaceDistance result;
  SurfaceProjector projector(to);
  if (projector.empty()) return result;
  std::vector<std::pair<double, double>> samples;  // distance, area
  samples.reserve(from.size());
  double area = 0.0;
  for (const auto& t : from) {
    const double a = 0.5 * glm::length(glm::cross(t[1] - t[0], t[2] - t[0]));
    const glm::dvec3 c = (t[0] + t[1] + t[2]) / 3.0;
    samples.emplace_back(projector.closest(TriMesh::Point(c.x, c.y, c.z)).distance, a);
    area += a;
  }
  if (samples.empty() || !(area > 0.0)) return result;
  std::sort(samples.begin(), samples.end());
  double sum = 0.0, below = 0.0;
  bool p95Found = false;
  for (const auto& [d, a] : samples) {
    sum += d * a;
    below += a;
    if (!p95Found && below >= 0.95 * area) {
      result.p95 = d;
      p95Found = true;
    }
  }
  result.mean = sum / area;
  result.max = samples.back().first;
  return result;
}

}  // namespace

SurfaceDistance surfaceDistance(const TriMesh& from, const TriMesh& to) {
  std::vector<Triangle> triangles;
  triangles.reserve(from.n_faces());
  for (auto f : from.faces()) {
    if (from.status(f).deleted()) continue;
    Triangle t;
    int i = 0;
    for (auto v : from.fv_range(f))
      t[i++] = toGlm(from.point(v));
    triangles.push_back(t);
  }
  return distanceOf(triangles, to);
}

SurfaceDistance surfaceDistance(const sg::Geometry& from, const TriMesh& to) {
  std::vector<Triangle> triangles;
  const std::size_t n = from.vertices.size();
  for (const auto& set : from.primitives) {
    sg::forEachTriangle(set, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      if (a < n && b < n && c < n) {
        triangles.push_back({glm::dvec3(from.vertices[a]), glm::dvec3(from.vertices[b]),
                             glm::dvec3(from.vertices[c])});
      }
    });
  }
  return distanceOf(triangles, to);
}

double enclosedVolumeMm3(const TriMesh& mesh, const TriMesh::Point& centre) {
  double volume = 0.0;
  for (auto f : mesh.faces()) {
    if (mesh.status(f).deleted()) continue;
    auto h = mesh.halfedge_handle(f);
    const TriMesh::Point a = mesh.point(mesh.from_vertex_handle(h)) - centre;
    const TriMesh::Point b = mesh.point(mesh.to_vertex_handle(h)) - centre;
    const TriMesh::Point c =
        mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h))) - centre;
    volume += OpenMesh::dot(a, OpenMesh::cross(b, c));
  }
  return volume / 6.0;
}

double enclosedVolumeMl(const TriMesh& mesh) {
  if (mesh.n_vertices() == 0) return 0.0;
  return enclosedVolumeMm3(mesh, mesh.point(*mesh.vertices_begin())) / 1000.0;
}

}  // namespace hes::pipeline
