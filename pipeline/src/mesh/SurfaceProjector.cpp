#include "pipeline/mesh/SurfaceProjector.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hes::pipeline {

namespace {

using Point = TriMesh::Point;

// The closest point to p on triangle abc (Ericson, Real-Time Collision Detection, 5.1.5).
Point closestOnTriangle(const Point& p, const Point& a, const Point& b, const Point& c) {
  const Point ab = b - a, ac = c - a, ap = p - a;
  const double d1 = OpenMesh::dot(ab, ap), d2 = OpenMesh::dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Point bp = p - b;
  const double d3 = OpenMesh::dot(ab, bp), d4 = OpenMesh::dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + ab * (d1 / (d1 - d3));
  const Point cp = p - c;
  const double d5 = OpenMesh::dot(ab, cp), d6 = OpenMesh::dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// Cells per grid at most: a huge surface gets larger cells rather than a huge index.
constexpr double kMaxCells = 4.0e6;

}  // namespace

SurfaceProjector::SurfaceProjector(const TriMesh& surface) {
  points_.reserve(surface.n_vertices());
  std::vector<int> index(surface.n_vertices(), -1);
  for (auto v : surface.vertices()) {
    index[v.idx()] = int(points_.size());
    points_.push_back(surface.point(v));
  }
  triangles_.reserve(3 * surface.n_faces());
  Point lo(std::numeric_limits<double>::max()), hi(std::numeric_limits<double>::lowest());
  double edgeSum = 0.0;
  for (auto f : surface.faces()) {
    auto h = surface.halfedge_handle(f);
    const int a = index[surface.from_vertex_handle(h).idx()];
    const int b = index[surface.to_vertex_handle(h).idx()];
    const int c = index[surface.to_vertex_handle(surface.next_halfedge_handle(h)).idx()];
    if (a < 0 || b < 0 || c < 0) continue;
    const Point &pa = points_[a], &pb = points_[b], &pc = points_[c];
    if (!(OpenMesh::cross(pb - pa, pc - pa).sqrnorm() > 0.0)) continue;  // no plane, no normal
    triangles_.insert(triangles_.end(), {std::uint32_t(a), std::uint32_t(b), std::uint32_t(c)});
    for (const Point* q : {&pa, &pb, &pc}) {
      lo.minimize(*q);
      hi.maximize(*q);
    }
    edgeSum += (pb - pa).norm() + (pc - pb).norm() + (pa - pc).norm();
  }
  const std::size_t count = triangles_.size() / 3;
  if (count == 0) return;
  const Point extent = hi - lo;
  cellSize_ = std::max(2.0 * edgeSum / double(3 * count), 1e-9);
  const double volume =
      (extent[0] / cellSize_ + 1.0) * (extent[1] / cellSize_ + 1.0) * (extent[2] / cellSize_ + 1.0);
  if (volume > kMaxCells) cellSize_ *= std::cbrt(volume / kMaxCells);
  origin_ = lo;
  for (int k = 0; k < 3; ++k)
    dims_[k] = std::max(1, int(std::floor(extent[k] / cellSize_)) + 1);
  const std::size_t cells = std::size_t(dims_[0]) * dims_[1] * dims_[2];

  // Two passes over each triangle's bounds: count per cell, then fill (no per-cell vectors).
  auto forCells = [&](std::size_t t, auto&& visit) {
    const Point &pa = points_[triangles_[3 * t]], &pb = points_[triangles_[3 * t + 1]],
                &pc = points_[triangles_[3 * t + 2]];
    Point tlo = pa, thi = pa;
    tlo.minimize(pb);
    tlo.minimize(pc);
    thi.maximize(pb);
    thi.maximize(pc);
    int l[3], u[3];
    cellOf(tlo, l);
    cellOf(thi, u);
    for (int z = l[2]; z <= u[2]; ++z)
      for (int y = l[1]; y <= u[1]; ++y)
        for (int x = l[0]; x <= u[0]; ++x)
          visit((std::size_t(z) * dims_[1] + std::size_t(y)) * dims_[0] + std::size_t(x));
  };
  cellStart_.assign(cells + 1, 0);
  for (std::size_t t = 0; t < count; ++t)
    forCells(t, [&](std::size_t cell) { ++cellStart_[cell + 1]; });
  for (std::size_t i = 0; i < cells; ++i)
    cellStart_[i + 1] += cellStart_[i];
  cellTriangles_.resize(cellStart_[cells]);
  std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t t = 0; t < count; ++t)
    forCells(t, [&](std::size_t cell) { cellTriangles_[fill[cell]++] = std::uint32_t(t); });
  seen_.assign(count, 0);
}

void SurfaceProjector::cellOf(const Point& p, int cell[3]) const {
  for (int k = 0; k < 3; ++k) {
    const double c = std::floor((p[k] - origin_[k]) / cellSize_);
    cell[k] = int(std::clamp(c, 0.0, double(dims_[k] - 1)));
  }
}

SurfaceProjector::Hit SurfaceProjector::closest(const Point& p) {
  Hit best;
  best.point = p;
  best.distance = std::numeric_limits<double>::infinity();
  if (triangles_.empty()) return best;
  std::uint32_t bestTriangle = 0;
  double best2 = std::numeric_limits<double>::infinity();
  // Every triangle within `radius` of p has bounds meeting the cube of that half-side, so once
  // the best found lies within the radius it is the closest.
  const double reach = cellSize_ * (dims_[0] + dims_[1] + dims_[2] + 3);
  for (double radius = 0.25 * cellSize_;; radius *= 2.0) {
    if (++stamp_ == 0) {  // wrapped: forget every old stamp
      std::fill(seen_.begin(), seen_.end(), 0);
      stamp_ = 1;
    }
    int l[3], u[3];
    cellOf(p - Point(radius), l);
    cellOf(p + Point(radius), u);
    for (int z = l[2]; z <= u[2]; ++z)
      for (int y = l[1]; y <= u[1]; ++y)
        for (int x = l[0]; x <= u[0]; ++x) {
          const std::size_t cell =
              (std::size_t(z) * dims_[1] + std::size_t(y)) * dims_[0] + std::size_t(x);
          for (std::uint32_t k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k) {
            const std::uint32_t t = cellTriangles_[k];
            if (seen_[t] == stamp_) continue;
            seen_[t] = stamp_;
            const Point q =
                closestOnTriangle(p, points_[triangles_[3 * t]], points_[triangles_[3 * t + 1]],
                                  points_[triangles_[3 * t + 2]]);
            const double d2 = (q - p).sqrnorm();
            if (d2 < best2) {
              best2 = d2;
              best.point = q;
              bestTriangle = t;
            }
          }
        }
    if (best2 <= radius * radius || radius > reach) break;
  }
  const Point &a = points_[triangles_[3 * bestTriangle]],
              &b = points_[triangles_[3 * bestTriangle + 1]],
              &c = points_[triangles_[3 * bestTriangle + 2]];
  best.normal = OpenMesh::cross(b - a, c - a).normalized();
  best.distance = std::sqrt(best2);
  return best;
}

}  // namespace hes::pipeline
