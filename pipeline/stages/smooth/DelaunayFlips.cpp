#include "DelaunayFlips.h"

#include <cmath>
#include <numbers>

#include "ParallelRange.h"

namespace hes::pipeline::smooth {
namespace {

using Point = TriMesh::Point;

// cot(alpha) + cot(beta) below this is a violation: the angle sum exceeds pi by more than about
// 1e-9 radians for well-shaped triangles.
constexpr double kTolerance = 1e-9;

// Below this many edges the first scan runs on one thread.
constexpr std::size_t kEdgesForThreads = 60000;

// The quad around an edge: p -> q is the edge's first half-edge, a the vertex opposite it in that
// half-edge's triangle (p, q, a), b the one opposite in the other triangle (q, p, b).
struct Quad {
  Point p, q, a, b;
};

Quad quadOf(const Point* points, const EdgeQuad& e) {
  return {points[e.p], points[e.q], points[e.a], points[e.b]};
}

Quad quadOf(const TriMesh& mesh, OpenMesh::EdgeHandle edge) {
  const auto h0 = mesh.halfedge_handle(edge, 0);
  const auto h1 = mesh.halfedge_handle(edge, 1);
  return {mesh.point(mesh.from_vertex_handle(h0)), mesh.point(mesh.to_vertex_handle(h0)),
          mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h0))),
          mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h1)))};
}

// alpha + beta > pi  <=>  cot(alpha) + cot(beta) < 0, with cot = (u.v) / |u x v| and
// |u x v| = sqrt(|u|^2 |v|^2 - (u.v)^2). Two right or acute angles never violate, which settles
// most edges without a square root.
bool quadViolates(const Quad& s) {
  const Point u1 = s.p - s.a, v1 = s.q - s.a;
  const Point u2 = s.p - s.b, v2 = s.q - s.b;
  const double d1 = OpenMesh::dot(u1, v1);
  const double d2 = OpenMesh::dot(u2, v2);
  if (d1 >= 0.0 && d2 >= 0.0) return false;
  const double c1 =
      std::sqrt(std::max(OpenMesh::dot(u1, u1) * OpenMesh::dot(v1, v1) - d1 * d1, 0.0));
  const double c2 =
      std::sqrt(std::max(OpenMesh::dot(u2, u2) * OpenMesh::dot(v2, v2) - d2 * d2, 0.0));
  // cot(alpha) + cot(beta) < -tol, multiplied by c1 c2 >= 0 (a zero-area triangle with an angle
  // of pi still counts as a violation through the d terms).
  return d1 * c2 + d2 * c1 < -kTolerance * c1 * c2;
}

}  // namespace

bool DelaunayFlips::violates(const TriMesh& mesh, OpenMesh::EdgeHandle edge) {
  if (mesh.is_boundary(edge)) return false;
  return quadViolates(quadOf(mesh, edge));
}

std::size_t DelaunayFlips::countViolations(const TriMesh& mesh) {
  std::size_t count = 0;
  for (auto e : mesh.edges()) {
    if (violates(mesh, e)) ++count;
  }
  return count;
}

bool DelaunayFlips::flipAllowed(const TriMesh& mesh, OpenMesh::EdgeHandle edge,
                                const EdgeQuad& quad) const {
  if (!mesh.is_flip_ok(edge)) return false;
  const Quad s = quadOf(mesh.points(), quad);
  // The new triangles (b, q, a) and (a, p, b) against the old pair (p, q, a) and (q, p, b).
  const Point n1 = OpenMesh::cross(s.q - s.b, s.a - s.b);
  const Point n2 = OpenMesh::cross(s.p - s.a, s.b - s.a);
  const Point old = OpenMesh::cross(s.q - s.p, s.a - s.p) + OpenMesh::cross(s.p - s.q, s.b - s.q);
  const double l1 = n1.norm(), l2 = n2.norm(), lOld = old.norm();
  if (!(lOld > 0.0) || l1 <= 1e-9 * lOld || l2 <= 1e-9 * lOld) return false;
  if (OpenMesh::dot(n1, old) <= 0.0 || OpenMesh::dot(n2, old) <= 0.0) return false;
  const double cosCap = std::cos(options_.maxDihedralDeg * std::numbers::pi / 180.0);
  return OpenMesh::dot(n1, n2) >= cosCap * l1 * l2;
}

std::size_t DelaunayFlips::run(TriMesh& mesh) {
  EdgeQuads edges;
  edges.build(mesh);
  return run(mesh, edges);
}

std::size_t DelaunayFlips::run(TriMesh& mesh, EdgeQuads& edges) {
  auto& quads = edges.quads;
  const std::size_t count = quads.size();
  queued_.assign(count, 0);
  const Point* points = mesh.points();
  // The first pass reads every edge and changes nothing: two threads, each listing its half.
  current_.clear();
  next_.clear();
  std::vector<std::uint32_t>* lists[2] = {&current_, &next_};
  parallelRange(count, kEdgesForThreads, [&](std::size_t begin, std::size_t end) {
    auto& list = *lists[begin == 0 ? 0 : 1];
    for (std::size_t e = begin; e < end; ++e) {
      const EdgeQuad& q = quads[e];
      if (q.a == EdgeQuads::kNone || q.b == EdgeQuads::kNone) continue;
      if (quadViolates(quadOf(points, q))) list.push_back(std::uint32_t(e));
    }
  });
  current_.insert(current_.end(), next_.begin(), next_.end());
  for (const std::uint32_t e : current_)
    queued_[e] = 1;
  std::size_t flips = 0;
  passes_ = 0;
  while (!current_.empty() && passes_ < options_.maxPasses) {
    ++passes_;
    next_.clear();
    for (const std::uint32_t e : current_) {
      queued_[e] = 0;
      const EdgeQuad& q = quads[e];
      if (q.a == EdgeQuads::kNone || q.b == EdgeQuads::kNone) continue;
      const OpenMesh::EdgeHandle eh{int(e)};
      if (!quadViolates(quadOf(points, q)) || !flipAllowed(mesh, eh, q)) continue;
      // The quad's four sides change their opposite vertex, and may stop being Delaunay.
      const auto h0 = mesh.halfedge_handle(eh, 0);
      const auto h1 = mesh.halfedge_handle(eh, 1);
      const OpenMesh::HalfedgeHandle sides[4] = {
          mesh.next_halfedge_handle(h0), mesh.prev_halfedge_handle(h0),
          mesh.next_halfedge_handle(h1), mesh.prev_halfedge_handle(h1)};
      mesh.flip(eh);
      ++flips;
      edges.update(mesh, eh);
      for (const auto side : sides) {
        const auto sideEdge = mesh.edge_handle(side);
        edges.update(mesh, sideEdge);
        const auto se = std::uint32_t(sideEdge.idx());
        if (!queued_[se]) {
          queued_[se] = 1;
          next_.push_back(se);
        }
      }
    }
    current_.swap(next_);
  }
  for (const std::uint32_t e : current_)
    queued_[e] = 0;
  return flips;
}

}  // namespace hes::pipeline::smooth
