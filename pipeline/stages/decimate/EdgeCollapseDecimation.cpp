#include "EdgeCollapseDecimation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "CollapseQueue.h"
#include "Quadric.h"
#include "pipeline/mesh/SurfaceDistance.h"

namespace hes::pipeline {

const char* toString(DecimationMethod method) {
  return method == DecimationMethod::Quadric ? "quadric" : "edge-length";
}

std::optional<DecimationMethod> parseDecimationMethod(const std::string& text) {
  if (text == "edge-length") return DecimationMethod::EdgeLength;
  if (text == "quadric") return DecimationMethod::Quadric;
  return std::nullopt;
}

namespace {

using Point = TriMesh::Point;

constexpr const char* kFile = "decimate";
// A triangle may make at most arccos(0.3), about 73 degrees, with the input's mean normal over
// the regions its corners stand for (squared: compared without a square root).
constexpr double kRegionCos2 = 0.3 * 0.3;

sg::Diagnostic error(const std::string& message) {
  return sg::Diagnostic::inFile(kFile, message);
}

std::optional<sg::Diagnostic> checkInput(const TriMesh& mesh, std::size_t target) {
  const std::size_t faces = mesh.n_faces();
  if (faces == 0) return error("the surface has no triangles");
  if (mesh.n_edges() >= std::numeric_limits<std::uint32_t>::max())
    return error("the surface has too many edges");
  std::size_t boundary = 0;
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) ++boundary;
  }
  if (boundary)
    return error("needs a closed surface, but " + std::to_string(boundary) +
                 " edges have a triangle on one side only");
  for (auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      return error("vertex " + std::to_string(v.idx()) + " has a non-finite coordinate");
    if (!mesh.is_manifold(v))
      return error("needs a manifold surface, but vertex " + std::to_string(v.idx()) +
                   " joins separate sheets");
  }
  const std::string asked = "cannot decimate to " + std::to_string(target) + " triangles: ";
  if (target % 2 != 0)
    return error(asked + "each collapse removes two triangles of a closed surface, so the " +
                 "count must be even");
  if (target < 4) return error(asked + "a closed surface has at least 4");
  if (target > faces)
    return error(asked + "the surface has only " + std::to_string(faces) +
                 " and decimation never adds any");
  return std::nullopt;
}

// One decimation: the mesh, its quadrics (flat, by vertex index) and the queue of edges.
class Decimation {
 public:
  Decimation(TriMesh& mesh, const DecimationOptions& options)
      : mesh_(mesh),
        options_(options),
        queue_(mesh.n_edges()),
        parked_(mesh.n_edges(), 0),
        quadric_(options.method == DecimationMethod::Quadric) {
    // The bounding box's centre: quadrics in coordinates about it keep their plane offsets small.
    Point lo(std::numeric_limits<double>::max()), hi(std::numeric_limits<double>::lowest());
    for (auto v : mesh_.vertices()) {
      lo.minimize(mesh_.point(v));
      hi.maximize(mesh_.point(v));
    }
    centre_ = 0.5 * (lo + hi);
    buildRegionNormals();
    if (quadric_) buildQuadrics();
  }

  Point centre() const { return centre_; }

  std::optional<sg::Diagnostic> run(DecimationReport& report) {
    for (auto e : mesh_.edges())
      queue_.pushUnordered(std::uint32_t(e.idx()), candidate(e).cost);
    queue_.heapify();

    std::size_t faces = mesh_.n_faces();
    const std::size_t target = options_.targetTriangles;
    const std::size_t needed = (faces - target) / 2;
    const std::size_t progressEvery = std::max<std::size_t>(1, needed / 32);
    std::uint32_t edge = 0;
    double cost = 0.0;
    while (faces > target) {
      if (!queue_.pop(edge, cost)) {
        report.trianglesOut = faces;
        return error("cannot reach " + std::to_string(target) + " triangles: at " +
                     std::to_string(faces) +
                     " no collapse is legal any more (each would change the surface's topology, "
                     "fold a triangle over or make one degenerate)");
      }
      const OpenMesh::EdgeHandle eh{int(edge)};
      if (mesh_.status(eh).deleted()) continue;  // merged away by an earlier collapse
      const Point p = candidate(eh).position;
      // On a closed surface the link condition holds both ways or neither.
      const auto h = mesh_.halfedge_handle(eh, 0);
      if (!keepsFaces(h, p) || !mesh_.is_collapse_ok(h)) {
        parked_[edge] = 1;
        ++report.rejectedCollapses;
        continue;
      }
      collapse(h, p);
      faces -= 2;
      ++report.collapses;
      if (report.collapses % progressEvery == 0) {
        if (options_.progress) options_.progress(double(report.collapses) / double(needed));
        if (options_.cancelled && options_.cancelled()) {
          report.trianglesOut = faces;
          return error("cancelled");
        }
      }
    }
    report.trianglesOut = faces;
    return std::nullopt;
  }

 private:
  struct Candidate {
    double cost;
    Point position;
  };

  void buildQuadrics() {
    quadrics_.assign(mesh_.n_vertices(), Quadric{});
    double totalArea = 0.0;
    for (auto f : mesh_.faces()) {
      auto h = mesh_.halfedge_handle(f);
      const auto va = mesh_.from_vertex_handle(h);
      const auto vb = mesh_.to_vertex_handle(h);
      const auto vc = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(h));
      const Point a = mesh_.point(va) - centre_;
      const Point n2 =
          OpenMesh::cross(mesh_.point(vb) - mesh_.point(va), mesh_.point(vc) - mesh_.point(va));
      const double twiceArea = n2.norm();
      if (!(twiceArea > 0.0)) continue;  // a degenerate triangle has no plane
      const Point n = n2 / twiceArea;
      // Weighted by area, so that the tiny slivers marching cubes makes count for little.
      const Quadric q = Quadric::plane(n, -OpenMesh::dot(n, a), 0.5 * twiceArea);
      quadrics_[va.idx()] += q;
      quadrics_[vb.idx()] += q;
      quadrics_[vc.idx()] += q;
      totalArea += 0.5 * twiceArea;
    }
    // Where every plane agrees (a flat patch) all errors are zero; a slight preference for the
    // shorter edge then keeps the triangles there even instead of collapsing in index order.
    tieBreak_ = 1e-6 * totalArea / double(std::max<std::size_t>(1, mesh_.n_faces()));
  }

  // Each vertex stands for a region of the input; its normal is the sum of the input's triangle
  // normals there, weighted by area. It does not drift as collapses go on, so it catches a
  // triangle folded over by several collapses that each turned it less than the limit.
  void buildRegionNormals() {
    regionNormal_.assign(mesh_.n_vertices(), Point(0.0));
    for (auto f : mesh_.faces()) {
      auto h = mesh_.halfedge_handle(f);
      const auto va = mesh_.from_vertex_handle(h);
      const auto vb = mesh_.to_vertex_handle(h);
      const auto vc = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(h));
      const Point n =
          OpenMesh::cross(mesh_.point(vb) - mesh_.point(va), mesh_.point(vc) - mesh_.point(va));
      regionNormal_[va.idx()] += n;
      regionNormal_[vb.idx()] += n;
      regionNormal_[vc.idx()] += n;
    }
  }

  Candidate candidate(OpenMesh::EdgeHandle e) const {
    auto h = mesh_.halfedge_handle(e, 0);
    const Point& p0 = mesh_.point(mesh_.from_vertex_handle(h));
    const Point& p1 = mesh_.point(mesh_.to_vertex_handle(h));
    const Point mid = 0.5 * (p0 + p1);
    const double length2 = (p1 - p0).sqrnorm();
    if (!quadric_) return {length2, mid};

    const Quadric q =
        quadrics_[mesh_.from_vertex_handle(h).idx()] + quadrics_[mesh_.to_vertex_handle(h).idx()];
    const double tie = tieBreak_ * length2;
    // The minimiser when the system is well-conditioned and the point stays near the edge (a
    // nearly singular system can put it far off, where its low error means nothing).
    if (auto x = q.minimiser()) {
      const Point world = *x + centre_;
      if ((world - mid).sqrnorm() <= 4.0 * length2) return {q.error(*x) + tie, world};
    }
    Candidate best{q.error(mid - centre_) + tie, mid};
    for (const Point* end : {&p0, &p1}) {
      const double err = q.error(*end - centre_) + tie;
      if (err < best.cost) best = {err, *end};
    }
    return best;
  }

  // Whether moving the edge's two vertices to p keeps every triangle that remains non-degenerate
  // and turns none of their normals further than the options allow.
  bool keepsFaces(OpenMesh::HalfedgeHandle h, const Point& p) const {
    const auto v0 = mesh_.from_vertex_handle(h);
    const auto v1 = mesh_.to_vertex_handle(h);
    const double minCos = options_.minNormalCosine;
    const Point merged = regionNormal_[v0.idx()] + regionNormal_[v1.idx()];
    for (auto [v, other] : {std::pair{v0, v1}, std::pair{v1, v0}}) {
      const Point& pv = mesh_.point(v);
      for (auto oh : mesh_.voh_range(v)) {
        const auto va = mesh_.to_vertex_handle(oh);
        const auto vb = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(oh));
        if (va == other || vb == other) continue;  // one of the two triangles the collapse removes
        const Point& pa = mesh_.point(va);
        const Point& pb = mesh_.point(vb);
        const Point ea = pa - p, eb = pb - p;
        const Point after = OpenMesh::cross(ea, eb);
        const double after2 = after.sqrnorm();
        // Degenerate: the angle at p within 1e-6 of 0 or 180 degrees.
        if (!(after2 > 1e-12 * ea.sqrnorm() * eb.sqrnorm())) return false;
        // Against the input it stands for: the regions of its three corners.
        const Point region = merged + regionNormal_[va.idx()] + regionNormal_[vb.idx()];
        const double d = OpenMesh::dot(after, region);
        if (!(d > 0.0 && d * d > kRegionCos2 * after2 * region.sqrnorm())) return false;
        const Point before = OpenMesh::cross(pa - pv, pb - pv);
        const double before2 = before.sqrnorm();
        if (before2 > 0.0 && OpenMesh::dot(before, after) < minCos * std::sqrt(before2 * after2))
          return false;
      }
    }
    return true;
  }

  void collapse(OpenMesh::HalfedgeHandle h, const Point& p) {
    const auto v0 = mesh_.from_vertex_handle(h);
    const auto v1 = mesh_.to_vertex_handle(h);
    if (quadric_) quadrics_[v1.idx()] += quadrics_[v0.idx()];
    regionNormal_[v1.idx()] += regionNormal_[v0.idx()];
    mesh_.collapse(h);  // removes v0, the edge and its two triangles
    mesh_.set_point(v1, p);
    // The edges at v1 changed length and quadric; re-cost them.
    for (auto oh : mesh_.voh_range(v1))
      requeue(mesh_.edge_handle(oh));
    // An edge one ring out keeps its cost, but its triangles around v1's neighbours changed, so
    // a collapse refused there may be legal now.
    for (auto w : mesh_.vv_range(v1)) {
      for (auto oh : mesh_.voh_range(w)) {
        const auto e = mesh_.edge_handle(oh);
        if (parked_[e.idx()]) requeue(e);
      }
    }
  }

  void requeue(OpenMesh::EdgeHandle e) {
    parked_[e.idx()] = 0;
    queue_.push(std::uint32_t(e.idx()), candidate(e).cost);
  }

  TriMesh& mesh_;
  const DecimationOptions& options_;
  CollapseQueue queue_;
  std::vector<std::uint8_t> parked_;  // by edge: refused and waiting for its neighbourhood
  std::vector<Quadric> quadrics_;     // by vertex, in coordinates about centre_
  std::vector<Point> regionNormal_;   // by vertex: see buildRegionNormals
  bool quadric_;
  double tieBreak_ = 0.0;
  Point centre_;
};

void refreshNormals(TriMesh& mesh) {
  if (mesh.has_vertex_normals()) {
    mesh.request_face_normals();  // vertex normals are averaged from them; reference-counted
    mesh.update_normals();
    mesh.release_face_normals();
  } else if (mesh.has_face_normals()) {
    mesh.update_face_normals();
  }
}

}  // namespace

std::variant<DecimationReport, sg::Diagnostic> EdgeCollapseDecimation::run(TriMesh& mesh) const {
  if (!(options_.minNormalCosine >= -1.0 && options_.minNormalCosine <= 1.0))
    return error("the normal test's cosine must lie in [-1, 1]");
  // Elements deleted and not yet collected would count as triangles and edges.
  for (auto f : mesh.all_faces()) {
    if (mesh.status(f).deleted()) {
      mesh.garbage_collection();
      break;
    }
  }
  if (auto problem = checkInput(mesh, options_.targetTriangles)) return *problem;

  DecimationReport report;
  report.trianglesIn = mesh.n_faces();
  std::optional<sg::Diagnostic> failed;
  {
    Decimation decimation(mesh, options_);
    report.volumeIn = enclosedVolumeMm3(mesh, decimation.centre());
    failed = decimation.run(report);
    mesh.garbage_collection();
    report.volumeOut = enclosedVolumeMm3(mesh, decimation.centre());
  }
  refreshNormals(mesh);
  if (failed) return *failed;  // not done: no 1.0 (a cancelled run's bar stays where it stopped)
  if (options_.progress) options_.progress(1.0);
  return report;
}

}  // namespace hes::pipeline
