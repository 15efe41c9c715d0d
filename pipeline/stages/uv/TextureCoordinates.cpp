#include "TextureCoordinates.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>

#include "LowPolyTriangles.h"
#include "TileFrames.h"
#include "TriangleGrid.h"
#include "pipeline/texture/TextureTile.h"

namespace hes::pipeline {
namespace {

const char* kWhere = "uv";

struct FinePoints {
  std::vector<glm::dvec3> points;
  std::vector<glm::uvec3> faces;
  bool finite = true;
};

FinePoints flatten(const TriMesh& hpm) {
  FinePoints fine;
  fine.points.reserve(hpm.n_vertices());
  for (auto v : hpm.vertices()) {
    const auto& p = hpm.point(v);
    fine.points.emplace_back(p[0], p[1], p[2]);
    fine.finite = fine.finite && std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
  }
  fine.faces.reserve(hpm.n_faces());
  for (auto f : hpm.faces()) {
    glm::uvec3 t(0u);
    int k = 0;
    for (auto v : hpm.fv_range(f))
      if (k < 3) t[k++] = std::uint32_t(v.idx());
    fine.faces.push_back(t);
  }
  return fine;
}

// Distance from p to the coarse mesh, through the grid with a growing radius.
double distanceToCoarse(const LowPolyTriangles& lpm, TriangleGrid& grid, const glm::dvec3& p) {
  double best = 1e300;
  for (double r = lpm.meanEdge;; r *= 2.0) {
    grid.forEachNear(p, r, [&](std::uint32_t t) { best = std::min(best, lpm.distance(t, p)); });
    if (best <= r || r > grid.reachFrom(p)) return best;
  }
}

struct Choice {
  std::int32_t triangle = -1;
  double offset = 0.0;
  bool inside = false;
  bool widened = false;
};

// The coarse triangle a ray from p hits: the nearest inside hit along the normals, unless a
// triangle is much nearer (p lies in the gap over a convex coarse edge, where no ray hits
// inside: the triangle nearest to p then, whose hit lies just past its edge).
Choice chooseTriangle(const LowPolyTriangles& lpm, TriangleGrid& grid, const glm::dvec3& p,
                      double offset) {
  Choice choice;
  double bestHeight = 1e300, nearestDistance = 1e300, nearestInside = -1e300;
  std::int32_t insideTriangle = -1, nearestTriangle = -1;
  double insideOffset = offset, nearestOffset = offset;
  for (double r = offset;; r *= 2.0) {
    double off = std::max(offset, r);
    grid.forEachNear(p, r, [&](std::uint32_t t) {
      if (!lpm.usable[t]) return;
      RayHit hit = lpm.cast(t, p, off);
      if (!hit.ok || hit.t <= 0.0) return;
      double in = hit.inside();
      double height = std::abs(hit.t - off);
      if (in >= -1e-12 && height < bestHeight) {
        bestHeight = height;
        insideTriangle = std::int32_t(t);
        insideOffset = off;
      }
      // The distance is the height over the plane for an inside hit, never less outside.
      if (height > nearestDistance) return;
      double d = in >= 0.0 ? height : lpm.distance(t, p);
      if (d < nearestDistance || (d == nearestDistance && in > nearestInside)) {
        nearestDistance = d;
        nearestInside = in;
        nearestTriangle = std::int32_t(t);
        nearestOffset = off;
      }
    });
    // Every triangle within r was seen: the nearest one is final once it lies within r.
    if (nearestTriangle >= 0 && nearestDistance <= r) break;
    if (r > grid.reachFrom(p)) break;
    choice.widened = true;
  }
  if (insideTriangle >= 0 && bestHeight <= 2.0 * nearestDistance + 1e-9 * lpm.meanEdge) {
    choice.triangle = insideTriangle;
    choice.offset = insideOffset;
    choice.inside = true;
  } else {
    choice.triangle = nearestTriangle;
    choice.offset = nearestOffset;
    choice.inside = nearestInside >= -1e-12;
  }
  return choice;
}

// A fine triangle standing nearly on edge to its coarse triangle projects onto a sliver of the
// tile: a texel or two smeared across it, a solid colour. Such a face gets an undistorted copy of
// its own instead, turned about its centroid into the coarse triangle's plane and projected there;
// its edges become seams, which are less visible than the smear. True when it did that.
bool flattenCollapsedFace(const LowPolyTriangles& lpm, std::uint32_t t,
                          const std::array<glm::dvec3, 3>& p, glm::dvec2* uv) {
  // Below this fraction of its undistorted area the face shows a smear (a stretch of about 50).
  constexpr double kCollapsed = 0.02;
  const glm::uvec3& c = lpm.triangles[t];
  const double coarseArea = 0.5 * glm::length(glm::cross(lpm.points[c.y] - lpm.points[c.x],
                                                         lpm.points[c.z] - lpm.points[c.x]));
  const glm::dvec3 cross = glm::cross(p[1] - p[0], p[2] - p[0]);
  const double fineArea = 0.5 * glm::length(cross);
  const auto area2d = [](const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& d) {
    return 0.5 * std::abs((b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x));
  };
  const auto& tile = TextureTile::kCornersUv;
  const double expected = fineArea * area2d(tile[0], tile[1], tile[2]) / coarseArea;
  const double actual = area2d(uv[0], uv[1], uv[2]);
  if (!(coarseArea > 0.0) || !(fineArea > 0.0) || !std::isfinite(actual) ||
      actual >= kCollapsed * expected) {
    return false;
  }
  // Rodrigues' rotation taking the face's normal onto the coarse one, about the centroid.
  const glm::dvec3 from = cross / (2.0 * fineArea), to = lpm.normals[t];
  glm::dvec3 axis = glm::cross(from, to);
  const double sine = glm::length(axis), cosine = glm::dot(from, to);
  if (sine > 1e-12) {
    axis /= sine;
  } else {
    // Parallel already, or facing the other way: any axis in the face's plane turns it over.
    axis = glm::normalize(p[1] - p[0]);
  }
  const glm::dvec3 centroid = (p[0] + p[1] + p[2]) / 3.0;
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3 v = p[k] - centroid;
    const glm::dvec3 turned =
        sine > 1e-12 || cosine < 0.0
            ? v * cosine + glm::cross(axis, v) * sine + axis * glm::dot(axis, v) * (1.0 - cosine)
            : v;
    const RayHit hit = lpm.cast(t, centroid + turned, 0.0);
    if (!hit.ok) return false;
    uv[k] = LowPolyTriangles::uvOf(hit);
  }
  return true;
}

// Whether `cancelled` says stop, asked at every 4096th item of a loop.
bool stopAt(std::size_t item, const std::function<bool()>& cancelled) {
  return item % 4096 == 0 && cancelled && cancelled();
}

// False when cancelled.
bool raysMethod(const LowPolyTriangles& lpm, TriangleGrid& grid, const FinePoints& fine,
                double offset, bool unfold, const std::function<bool()>& cancelled,
                std::vector<glm::dvec2>& cornerUv, UvReport& report) {
  // Each vertex's own texel: tile-space point on the coarse triangle its ray hits.
  std::vector<std::int32_t> vertexTriangle;
  std::vector<glm::dvec2> vertexTile;
  std::optional<TileFrames> frames;
  if (unfold) {
    frames.emplace(lpm);
    vertexTriangle.assign(fine.points.size(), -1);
    vertexTile.assign(fine.points.size(), glm::dvec2(0.0));
    for (std::size_t v = 0; v < fine.points.size(); ++v) {
      if (stopAt(v, cancelled)) return false;
      Choice choice = chooseTriangle(lpm, grid, fine.points[v], offset);
      if (choice.triangle < 0) continue;
      RayHit hit = lpm.cast(std::uint32_t(choice.triangle), fine.points[v], choice.offset);
      if (!hit.ok) continue;
      vertexTriangle[v] = choice.triangle;
      vertexTile[v] = TextureTile::toTileSpace(LowPolyTriangles::uvOf(hit));
    }
  }
  report.faceTriangle.assign(fine.faces.size(), -1);
  for (std::size_t f = 0; f < fine.faces.size(); ++f) {
    if (stopAt(f, cancelled)) return false;
    const glm::uvec3& c = fine.faces[f];
    glm::dvec3 centroid = (fine.points[c.x] + fine.points[c.y] + fine.points[c.z]) / 3.0;
    Choice choice = chooseTriangle(lpm, grid, centroid, offset);
    report.widenedSearches += choice.widened;
    report.outsideHits += !choice.inside;
    report.faceTriangle[f] = choice.triangle;
    for (int k = 0; k < 3; ++k) {
      glm::dvec2 uv(std::nan(""));
      if (choice.triangle >= 0) {
        std::int32_t own = unfold ? vertexTriangle[c[k]] : -1;
        std::optional<TileIsometry> carry;
        if (own >= 0)
          carry = frames->map(std::uint32_t(own), std::uint32_t(choice.triangle),
                              {vertexTriangle[c.x], vertexTriangle[c.y], vertexTriangle[c.z]});
        if (carry) {
          uv = TextureTile::toUv((*carry)(vertexTile[c[k]]));
        } else {
          // Too far apart to relate the tiles (or unfolding off): the face's own ray.
          RayHit hit = lpm.cast(std::uint32_t(choice.triangle), fine.points[c[k]], choice.offset);
          if (hit.ok) uv = LowPolyTriangles::uvOf(hit);
          report.projectedCorners += unfold;
        }
      }
      cornerUv[3 * f + std::size_t(k)] = uv;
    }
    if (choice.triangle >= 0 &&
        flattenCollapsedFace(lpm, std::uint32_t(choice.triangle),
                             {fine.points[c.x], fine.points[c.y], fine.points[c.z]},
                             cornerUv.data() + 3 * f)) {
      ++report.flattenedFaces;
    }
  }
  return true;
}

// False when cancelled.
bool paperMethod(const LowPolyTriangles& lpm, const FinePoints& fine, double offset,
                 const std::function<bool()>& cancelled, std::vector<glm::dvec2>& cornerUv,
                 UvReport& report) {
  std::vector<glm::dvec2> vertexUv(fine.points.size(), glm::dvec2(std::nan("")));
  std::vector<std::int32_t> vertexTriangle(fine.points.size(), -1);
  for (std::size_t v = 0; v < fine.points.size(); ++v) {
    if (stopAt(v, cancelled)) return false;
    const glm::dvec3& p = fine.points[v];
    // The paper: the Euclidean distance to every coarse vertex, the closest one's triangles.
    std::size_t closest = 0;
    double closestD = 1e300;
    for (std::size_t w = 0; w < lpm.points.size(); ++w) {
      glm::dvec3 d = lpm.points[w] - p;
      double dd = glm::dot(d, d);
      if (dd < closestD) {
        closestD = dd;
        closest = w;
      }
    }
    RayHit best;
    double bestInside = -1e300;
    std::int32_t bestTriangle = -1;
    for (std::uint32_t k = lpm.vertexStart[closest]; k < lpm.vertexStart[closest + 1]; ++k) {
      std::uint32_t t = lpm.vertexTriangles[k];
      if (!lpm.usable[t]) continue;
      RayHit hit = lpm.cast(t, p, offset);
      if (hit.ok && hit.inside() > bestInside) {
        bestInside = hit.inside();
        best = hit;
        bestTriangle = std::int32_t(t);
      }
    }
    if (bestTriangle < 0) continue;
    report.outsideHits += bestInside < -1e-12;
    vertexTriangle[v] = bestTriangle;
    vertexUv[v] = LowPolyTriangles::uvOf(best);
  }
  report.faceTriangle.assign(fine.faces.size(), -1);
  for (std::size_t f = 0; f < fine.faces.size(); ++f) {
    const glm::uvec3& c = fine.faces[f];
    for (int k = 0; k < 3; ++k)
      cornerUv[3 * f + std::size_t(k)] = vertexUv[c[k]];
    std::int32_t t = vertexTriangle[c.x];
    if (t == vertexTriangle[c.y] && t == vertexTriangle[c.z]) report.faceTriangle[f] = t;
  }
  // Kept for the edge count below: an edge crosses when its endpoints took different triangles.
  report.lpmEdgeCrossings = 0;
  for (std::size_t f = 0; f < fine.faces.size(); ++f) {
    const glm::uvec3& c = fine.faces[f];
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = c[k], b = c[(k + 1) % 3];
      // Each interior edge is seen from its two faces; count it from one (a < b).
      if (a < b && vertexTriangle[a] != vertexTriangle[b]) ++report.lpmEdgeCrossings;
    }
  }
  return true;
}

}  // namespace

std::variant<UvReport, sg::Diagnostic> computeTextureCoordinates(TriMesh& hpm, const TriMesh& lpm,
                                                                 const UvOptions& options) {
  auto start = std::chrono::steady_clock::now();
  if (hpm.n_faces() == 0)
    return sg::Diagnostic::inFile(kWhere, "the fine mesh (HPM) has no triangles");
  if (lpm.n_faces() == 0)
    return sg::Diagnostic::inFile(kWhere, "the coarse mesh (LPM) has no triangles");
  if (!(options.offsetMm >= 0.0) || !std::isfinite(options.offsetMm))
    return sg::Diagnostic::inFile(kWhere, "offset_mm must be a finite number >= 0");
  FinePoints fine = flatten(hpm);
  LowPolyTriangles coarse(lpm);
  if (!fine.finite || !coarse.finite)
    return sg::Diagnostic::inFile(kWhere, std::string("the ") + (fine.finite ? "LPM" : "HPM") +
                                              " has non-finite vertex coordinates");
  if (std::none_of(coarse.usable.begin(), coarse.usable.end(), [](bool u) { return u; }))
    return sg::Diagnostic::inFile(kWhere, "every LPM triangle has zero area");
  TriangleGrid grid(coarse.points, coarse.triangles, coarse.meanEdge);

  UvReport report;
  // The mean distance of a sample of fine vertices to the coarse mesh: the scale of the offset,
  // and the check that the two meshes are one surface.
  std::size_t stride = std::max<std::size_t>(1, fine.points.size() / 2000);
  double sum = 0.0;
  std::size_t samples = 0;
  for (std::size_t v = 0; v < fine.points.size(); v += stride, ++samples)
    sum += distanceToCoarse(coarse, grid, fine.points[v]);
  report.meanDistanceMm = samples ? sum / double(samples) : 0.0;
  if (report.meanDistanceMm > coarse.meanEdge)
    return sg::Diagnostic::inFile(
        kWhere, "the LPM lies " + std::to_string(report.meanDistanceMm) +
                    " mm from the HPM on average, more than its mean edge length (" +
                    std::to_string(coarse.meanEdge) +
                    " mm): it is not a decimation of the same surface");
  report.offsetMm = options.offsetMm > 0.0
                        ? options.offsetMm
                        : std::max(3.0 * report.meanDistanceMm, 1e-3 * coarse.meanEdge);

  std::vector<glm::dvec2> cornerUv(3 * fine.faces.size());
  if (options.method == UvMethod::Rays) {
    if (!raysMethod(coarse, grid, fine, report.offsetMm, options.unfoldCorners, options.cancelled,
                    cornerUv, report)) {
      return sg::Diagnostic::inFile(kWhere, "cancelled");
    }
    for (auto e : hpm.edges()) {
      if (hpm.is_boundary(e)) continue;
      auto f0 = hpm.face_handle(hpm.halfedge_handle(e, 0));
      auto f1 = hpm.face_handle(hpm.halfedge_handle(e, 1));
      report.lpmEdgeCrossings +=
          report.faceTriangle[std::size_t(f0.idx())] != report.faceTriangle[std::size_t(f1.idx())];
    }
  } else {
    if (!paperMethod(coarse, fine, report.offsetMm, options.cancelled, cornerUv, report)) {
      return sg::Diagnostic::inFile(kWhere, "cancelled");
    }
  }

  hpm.request_halfedge_texcoords2D();
  hpm.request_vertex_texcoords2D();
  std::vector<bool> vertexSet(fine.points.size(), false), vertexSplit(fine.points.size(), false);
  for (auto f : hpm.faces()) {
    std::size_t k = 0;
    for (auto h : hpm.fh_range(f)) {
      if (k >= 3) break;
      glm::dvec2 uv = cornerUv[3 * std::size_t(f.idx()) + k++];
      TriMesh::TexCoord2D tc(float(uv.x), float(uv.y));
      hpm.set_texcoord2D(h, tc);
      auto v = hpm.to_vertex_handle(h);
      std::size_t vi = std::size_t(v.idx());
      if (!vertexSet[vi]) {
        hpm.set_texcoord2D(v, tc);
        vertexSet[vi] = true;
      } else if (hpm.texcoord2D(v) != tc) {
        vertexSplit[vi] = true;
      }
    }
  }
  report.splitVertices = std::size_t(std::count(vertexSplit.begin(), vertexSplit.end(), true));
  report.ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace hes::pipeline
