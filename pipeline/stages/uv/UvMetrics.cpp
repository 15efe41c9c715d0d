#include "UvMetrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "TileSymmetry.h"
#include "pipeline/texture/TextureTile.h"

namespace hes::pipeline {
namespace {

glm::dvec3 toGlm(const TriMesh::Point& p) {
  return {p[0], p[1], p[2]};
}

glm::dvec2 tileOf(const TriMesh& mesh, TriMesh::HalfedgeHandle h) {
  const auto& t = mesh.texcoord2D(h);
  return TextureTile::toTileSpace(glm::dvec2(t[0], t[1]));
}

double percentile(std::vector<double>& values, double q) {
  if (values.empty()) return 0.0;
  std::size_t k = std::min(values.size() - 1, std::size_t(q * double(values.size() - 1) + 0.5));
  std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(k), values.end());
  return values[k];
}

}  // namespace

double triangleStretch(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                       const glm::dvec2& t0, const glm::dvec2& t1, const glm::dvec2& t2) {
  glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
  double l1 = glm::length(e1);
  glm::dvec3 n = glm::cross(e1, e2);
  double area2 = glm::length(n);
  if (!(l1 > 0.0) || !(area2 > 1e-12 * l1 * l1)) return 0.0;
  glm::dvec3 x = e1 / l1, y = glm::cross(n / area2, x);
  // Q maps the 2D frame of the plane to the edges; J = T Q^-1 maps the plane to tile space.
  glm::dmat2 q(glm::dvec2(l1, 0.0), glm::dvec2(glm::dot(e2, x), glm::dot(e2, y)));
  glm::dmat2 t(t1 - t0, t2 - t0);
  glm::dmat2 j = t * glm::inverse(q);
  // Singular values of a 2x2 matrix in closed form.
  double e = 0.5 * (j[0][0] + j[1][1]), f = 0.5 * (j[0][0] - j[1][1]);
  double g = 0.5 * (j[0][1] + j[1][0]), h = 0.5 * (j[0][1] - j[1][0]);
  double qq = std::hypot(e, h), rr = std::hypot(f, g);
  double smax = qq + rr, smin = std::abs(qq - rr);
  if (!(smin > 1e-12 * smax)) return std::numeric_limits<double>::infinity();
  return smax / smin;
}

UvMetrics measureUv(const TriMesh& mesh, const UvMetricsOptions& options) {
  UvMetrics m;
  m.triangles = mesh.n_faces();
  if (!mesh.has_halfedge_texcoords2D()) {
    m.missing = m.degenerate = m.triangles;
    return m;
  }
  const double tileArea = 0.25 * TextureTile::kSqrt3;
  std::vector<double> stretch;
  stretch.reserve(mesh.n_faces());
  for (auto f : mesh.faces()) {
    glm::dvec3 p[3];
    glm::dvec2 t[3];
    int k = 0;
    for (auto h : mesh.fh_range(f)) {
      if (k >= 3) break;
      p[k] = toGlm(mesh.point(mesh.to_vertex_handle(h)));
      t[k++] = tileOf(mesh, h);
    }
    bool finite = true;
    for (const auto& uv : t)
      finite = finite && std::isfinite(uv.x) && std::isfinite(uv.y);
    if (!finite) {
      ++m.missing;
      ++m.degenerate;
      continue;
    }
    double area = 0.5 * std::abs((t[1].x - t[0].x) * (t[2].y - t[0].y) -
                                 (t[1].y - t[0].y) * (t[2].x - t[0].x));
    if (area < options.degenerateAreaFraction * tileArea) {
      ++m.degenerate;
      continue;
    }
    double s = triangleStretch(p[0], p[1], p[2], t[0], t[1], t[2]);
    if (s > 0.0) stretch.push_back(s);
  }
  if (!stretch.empty()) {
    m.stretchMax = *std::max_element(stretch.begin(), stretch.end());
    m.stretchP95 = percentile(stretch, 0.95);
    m.stretchMedian = percentile(stretch, 0.5);
  }
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    auto h0 = mesh.halfedge_handle(e, 0), h1 = mesh.halfedge_handle(e, 1);
    // h0 runs u -> v in its face, h1 v -> u in the other; a halfedge carries its head's UV.
    glm::dvec2 v0 = tileOf(mesh, h0), u0 = tileOf(mesh, mesh.prev_halfedge_handle(h0));
    glm::dvec2 u1 = tileOf(mesh, h1), v1 = tileOf(mesh, mesh.prev_halfedge_handle(h1));
    if (u0 == u1 && v0 == v1) continue;
    ++m.splitEdges;
    double mismatch = TileSymmetry::segmentMismatch(u0, v0, u1, v1);
    if (!(mismatch <= options.seamTolerance)) ++m.seamDiscontinuities;
    if (std::isfinite(mismatch)) m.seamMismatchMax = std::max(m.seamMismatchMax, mismatch);
  }
  return m;
}

}  // namespace hes::pipeline
