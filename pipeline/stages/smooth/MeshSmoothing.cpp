#include "MeshSmoothing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "VertexNeighbours.h"

namespace hes::pipeline {

namespace {

const char* const kWhere = "smooth";

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

// garbage_collection() rewrites every array; a fresh mesh has nothing to collect.
bool hasDeleted(const TriMesh& mesh) {
  for (std::size_t i = 0; i < mesh.n_faces(); ++i) {
    if (mesh.status(OpenMesh::FaceHandle{int(i)}).deleted()) return true;
  }
  for (std::size_t i = 0; i < mesh.n_edges(); ++i) {
    if (mesh.status(OpenMesh::EdgeHandle{int(i)}).deleted()) return true;
  }
  for (std::size_t i = 0; i < mesh.n_vertices(); ++i) {
    if (mesh.status(OpenMesh::VertexHandle{int(i)}).deleted()) return true;
  }
  return false;
}

}  // namespace

std::optional<sg::Diagnostic> MeshSmoothing::validate(const SmoothingOptions& o) {
  if (o.rounds < 0) {
    return sg::Diagnostic::inFile(kWhere,
                                  "rounds must be 0 or more, got " + std::to_string(o.rounds));
  }
  if (!std::isfinite(o.relaxation) || !(o.relaxation > 0.0) || o.relaxation > 1.0) {
    return sg::Diagnostic::inFile(kWhere,
                                  "relaxation must be in (0, 1], got " + number(o.relaxation));
  }
  if (o.method == SmoothingMethod::Taubin &&
      (!std::isfinite(o.taubinMu) || !(o.taubinMu < -o.relaxation) || o.taubinMu < -1.0)) {
    return sg::Diagnostic::inFile(kWhere, "taubin_mu must be in [-1, -relaxation) = [-1, " +
                                              number(-o.relaxation) + "), got " +
                                              number(o.taubinMu));
  }
  if (o.flips.maxPasses < 0 || !std::isfinite(o.flips.maxDihedralDeg) ||
      o.flips.maxDihedralDeg < 0.0 || o.flips.maxDihedralDeg > 180.0) {
    return sg::Diagnostic::inFile(kWhere,
                                  "flip passes must be >= 0 and the dihedral cap in "
                                  "[0, 180] degrees");
  }
  return std::nullopt;
}

std::variant<SmoothingReport, sg::Diagnostic> MeshSmoothing::run(
    TriMesh& mesh, const std::function<void(double)>& progress,
    const std::function<bool()>& cancelled) const {
  if (auto error = validate(options_)) return *error;
  if (hasDeleted(mesh)) mesh.garbage_collection();
  if (mesh.n_faces() == 0) return sg::Diagnostic::inFile(kWhere, "the mesh has no triangles");
  for (std::size_t v = 0; v < mesh.n_vertices(); ++v) {
    const auto& p = mesh.points()[v];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      return sg::Diagnostic::inFile(kWhere, "the mesh has a vertex with a non-finite coordinate");
    }
  }

  SmoothingReport report;
  report.before = measureQuality(mesh);
  smooth::EdgeQuads edges;
  edges.build(mesh);
  smooth::VertexNeighbours ring;
  ring.build(edges, mesh.n_vertices());
  smooth::DelaunayFlips flipper(options_.flips);
  std::vector<TriMesh::Point> scratch(mesh.n_vertices());
  // OpenMesh keeps the points in one vector; the steps read and write it as a flat array.
  TriMesh::Point* points = mesh.property(mesh.points_pph()).data_vector().data();

  for (int round = 0; round < options_.rounds; ++round) {
    smooth::laplacianStep(ring, edges, options_.weights, options_.relaxation, points,
                          scratch.data());
    if (options_.method == SmoothingMethod::Taubin) {
      smooth::laplacianStep(ring, edges, options_.weights, options_.taubinMu, scratch.data(),
                            points);
    } else {
      std::copy(scratch.begin(), scratch.end(), points);
    }
    if (options_.delaunayFlips) {
      const std::size_t flips = flipper.run(mesh, edges);
      report.flips += flips;
      if (flips) ring.build(edges, mesh.n_vertices());
    }
    report.rounds = round + 1;
    if (progress) progress(double(round + 1) / double(options_.rounds));
    if (cancelled && cancelled()) return sg::Diagnostic::inFile(kWhere, "cancelled");
  }

  // update_normals() needs face normals; without them vertex normals are summed by hand.
  if (mesh.has_face_normals()) {
    mesh.update_normals();
  } else if (mesh.has_vertex_normals()) {
    for (auto v : mesh.vertices()) {
      TriMesh::Normal n(0, 0, 0);
      mesh.calc_vertex_normal_correct(v, n);
      const double length = n.norm();
      mesh.set_normal(v, length > 0.0 ? n / length : n);
    }
  }
  report.after = measureQuality(mesh);
  return report;
}

}  // namespace hes::pipeline
