#include "TriangleRelaxation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "pipeline/mesh/SurfaceDistance.h"
#include "pipeline/mesh/SurfaceProjector.h"

namespace hes::pipeline {

namespace {

using Point = TriMesh::Point;

constexpr const char* kFile = "decimate";
// A flip or a move may not make a triangle's smallest angle smaller than it was and below this
// (15 degrees): otherwise a few thin triangles that later rounds cannot mend stay behind (the
// CHAOS LPM's smallest angle fell from 17.9 to 5.2 degrees without it).
constexpr double kThinAngle = 15.0 * std::numbers::pi / 180.0;

double smallestAngle(const Point& a, const Point& b, const Point& c) {
  const auto angle = [](const Point& u, const Point& v) {
    return std::atan2(OpenMesh::cross(u, v).norm(), OpenMesh::dot(u, v));
  };
  return std::min({angle(b - a, c - a), angle(c - b, a - b), angle(a - c, b - c)});
}

// Whether `after` is a proper triangle normal within arccos(minCos) of `before`.
bool agrees(const Point& before, const Point& after, double minCos) {
  const double a2 = after.sqrnorm(), b2 = before.sqrnorm();
  if (!(a2 > 1e-12 * b2) || !(b2 > 0.0)) return false;
  return OpenMesh::dot(before, after) >= minCos * std::sqrt(a2 * b2);
}

class Relaxation {
 public:
  Relaxation(TriMesh& mesh, const TriMesh& surface, const RelaxationOptions& options)
      : mesh_(mesh), options_(options), projector_(surface) {}

  void run(RelaxationReport& report) {
    for (auto v : mesh_.vertices())
      moveTo(v, projector_.closest(mesh_.point(v)).point, report);
    for (int round = 0; round < options_.rounds; ++round) {
      flipTowardValenceSix(report);
      relax(report);
    }
    for (auto v : mesh_.vertices())
      report.maxDistance =
          std::max(report.maxDistance, projector_.closest(mesh_.point(v)).distance);
  }

 private:
  Point corner(OpenMesh::HalfedgeHandle h) const { return mesh_.point(mesh_.to_vertex_handle(h)); }

  // One pass over the edges: a flip is taken when it lowers the four vertices' summed squared
  // deviation from valence 6 without making a thin triangle (kThinAngle), or when it widens a
  // thin triangle's smallest angle by half (the only cure for a sliver decimation left); either
  // way keeping every valence at least 3 and both new triangles facing as the old pair did.
  void flipTowardValenceSix(RelaxationReport& report) {
    for (auto e : mesh_.edges()) {
      if (!mesh_.is_flip_ok(e)) continue;
      const auto h = mesh_.halfedge_handle(e, 0), o = mesh_.halfedge_handle(e, 1);
      const auto va = mesh_.to_vertex_handle(o), vb = mesh_.to_vertex_handle(h);
      const auto vc = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(h));
      const auto vd = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(o));
      const int a = int(mesh_.valence(va)), b = int(mesh_.valence(vb));
      const int c = int(mesh_.valence(vc)), d = int(mesh_.valence(vd));
      if (a <= 3 || b <= 3) continue;
      const auto dev = [](int x) { return (x - 6) * (x - 6); };
      const int before = dev(a) + dev(b) + dev(c) + dev(d);
      const int after = dev(a - 1) + dev(b - 1) + dev(c + 1) + dev(d + 1);
      const Point &pa = mesh_.point(va), &pb = mesh_.point(vb), &pc = mesh_.point(vc),
                  &pd = mesh_.point(vd);
      // Old triangles a-b-c and b-a-d; new ones a-d-c and d-b-c.
      const Point oldNormal = OpenMesh::cross(pb - pa, pc - pa) + OpenMesh::cross(pa - pb, pd - pb);
      const Point n1 = OpenMesh::cross(pd - pa, pc - pa), n2 = OpenMesh::cross(pb - pd, pc - pd);
      if (!agrees(oldNormal, n1, options_.minNormalCosine) ||
          !agrees(oldNormal, n2, options_.minNormalCosine))
        continue;
      const double oldMin = std::min(smallestAngle(pa, pb, pc), smallestAngle(pb, pa, pd));
      const double newMin = std::min(smallestAngle(pa, pd, pc), smallestAngle(pd, pb, pc));
      const bool evens = after < before && newMin >= std::min(oldMin, kThinAngle);
      const bool widens = oldMin < kThinAngle && newMin > 1.5 * oldMin;
      if (!evens && !widens) continue;
      mesh_.flip(e);
      ++report.flips;
    }
  }

  // One Gauss-Seidel pass: each vertex toward the mean of its neighbours in its tangent plane
  // (its normal weighted by area), then onto the surface. The plain mean evens out edge lengths,
  // which is what an equilateral tile needs; the area-weighted centroid of the ring's triangles
  // evens out areas instead and left a p95 stretch of 1.70 against 1.60 on CHAOS.
  void relax(RelaxationReport& report) {
    for (auto v : mesh_.vertices()) {
      const Point p = mesh_.point(v);
      Point centroid(0.0), normal(0.0);
      int neighbours = 0;
      for (auto oh : mesh_.voh_range(v)) {
        const Point a = corner(oh), b = corner(mesh_.next_halfedge_handle(oh));
        normal += OpenMesh::cross(a - p, b - p);
        centroid += a;
        ++neighbours;
      }
      if (neighbours == 0 || !(normal.sqrnorm() > 0.0)) continue;
      normal.normalize();
      Point shift = centroid / double(neighbours) - p;
      shift -= OpenMesh::dot(shift, normal) * normal;
      const Point target = projector_.closest(p + options_.step * shift).point;
      moveTo(v, target, report);
    }
  }

  // Moves v to q unless a triangle at v would fold or degenerate.
  void moveTo(OpenMesh::VertexHandle v, const Point& q, RelaxationReport& report) {
    const Point p = mesh_.point(v);
    double before = std::numbers::pi, after = std::numbers::pi;
    for (auto oh : mesh_.voh_range(v)) {
      const Point a = corner(oh), b = corner(mesh_.next_halfedge_handle(oh));
      if (!agrees(OpenMesh::cross(a - p, b - p), OpenMesh::cross(a - q, b - q),
                  options_.minNormalCosine)) {
        ++report.refusedMoves;
        return;
      }
      before = std::min(before, smallestAngle(p, a, b));
      after = std::min(after, smallestAngle(q, a, b));
    }
    if (after < std::min(before, kThinAngle)) {
      ++report.refusedMoves;
      return;
    }
    mesh_.set_point(v, q);
    ++report.moves;
  }

  TriMesh& mesh_;
  const RelaxationOptions& options_;
  SurfaceProjector projector_;
};

}  // namespace

double smallestAngleDegrees(const TriMesh& mesh) {
  double smallest = std::numbers::pi;
  for (auto f : mesh.faces()) {
    auto h = mesh.halfedge_handle(f);
    smallest = std::min(
        smallest,
        smallestAngle(mesh.point(mesh.from_vertex_handle(h)), mesh.point(mesh.to_vertex_handle(h)),
                      mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)))));
  }
  return smallest * 180.0 / std::numbers::pi;
}

std::variant<RelaxationReport, sg::Diagnostic> TriangleRelaxation::run(
    TriMesh& mesh, const TriMesh& surface) const {
  if (options_.rounds < 0)
    return sg::Diagnostic::inFile(kFile, "relaxation rounds must not be negative");
  if (!(options_.step > 0.0 && options_.step <= 1.0))
    return sg::Diagnostic::inFile(kFile, "the relaxation step must lie in (0, 1]");
  if (!(options_.minNormalCosine >= -1.0 && options_.minNormalCosine <= 1.0))
    return sg::Diagnostic::inFile(kFile, "the normal test's cosine must lie in [-1, 1]");
  if (surface.n_faces() == 0)
    return sg::Diagnostic::inFile(kFile, "the surface to relax onto has no triangles");
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e))
      return sg::Diagnostic::inFile(kFile, "relaxation needs a closed surface");
  }
  RelaxationReport report;
  report.minAngleBefore = smallestAngleDegrees(mesh);
  // About a point of the mesh: patient coordinates far from the origin cost no precision.
  const Point centre = mesh.n_vertices() ? mesh.point(*mesh.vertices_begin()) : Point(0.0);
  report.volumeBefore = enclosedVolumeMm3(mesh, centre);
  if (options_.rounds > 0) {
    Relaxation relaxation(mesh, surface, options_);
    relaxation.run(report);
  }
  report.minAngleAfter = smallestAngleDegrees(mesh);
  report.volumeAfter = enclosedVolumeMm3(mesh, centre);
  if (mesh.has_vertex_normals()) {
    mesh.request_face_normals();
    mesh.update_normals();
    mesh.release_face_normals();
  } else if (mesh.has_face_normals()) {
    mesh.update_face_normals();
  }
  return report;
}

}  // namespace hes::pipeline
