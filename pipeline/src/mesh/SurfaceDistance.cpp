#include "pipeline/mesh/SurfaceDistance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/glm.hpp>
#include <limits>
#include <vector>

namespace hes::pipeline {

namespace {

using Triangle = std::array<glm::dvec3, 3>;

glm::dvec3 toGlm(const TriMesh::Point& p) {
  return {p[0], p[1], p[2]};
}

// The point of triangle abc nearest to p (Ericson, Real-Time Collision Detection, 5.1.5).
glm::dvec3 closestOnTriangle(const glm::dvec3& p, const Triangle& t) {
  const glm::dvec3 &a = t[0], &b = t[1], &c = t[2];
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  }
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// Triangles binned by their bounds into cubic cells; a query searches shells of cells outward
// until no unsearched cell can hold anything nearer.
class TriangleGrid {
 public:
  explicit TriangleGrid(const TriMesh& mesh) {
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    double edges = 0.0;
    for (auto f : mesh.faces()) {
      if (mesh.status(f).deleted()) continue;
      Triangle t;
      int i = 0;
      for (auto v : mesh.fv_range(f))
        t[i++] = toGlm(mesh.point(v));
      for (const auto& p : t) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
      edges += glm::length(t[1] - t[0]);
      triangles_.push_back(t);
    }
    if (triangles_.empty()) return;
    cell_ = std::max(2.0 * edges / double(triangles_.size()), 1e-6);
    lo_ = lo;
    dims_ = glm::ivec3(glm::floor((hi - lo) / cell_)) + 1;
    cells_.resize(std::size_t(dims_.x) * dims_.y * dims_.z);
    for (std::uint32_t n = 0; n < triangles_.size(); ++n) {
      const auto& t = triangles_[n];
      const glm::ivec3 a = cellOf(glm::min(glm::min(t[0], t[1]), t[2]));
      const glm::ivec3 b = cellOf(glm::max(glm::max(t[0], t[1]), t[2]));
      for (int z = a.z; z <= b.z; ++z)
        for (int y = a.y; y <= b.y; ++y)
          for (int x = a.x; x <= b.x; ++x)
            cells_[index({x, y, z})].push_back(n);
    }
  }

  bool empty() const { return triangles_.empty(); }

  double distance(const glm::dvec3& p) const {
    const glm::ivec3 c = cellOf(p);
    double best = std::numeric_limits<double>::max();
    const int reach = std::max({dims_.x, dims_.y, dims_.z});
    for (int r = 0; r <= reach + 1; ++r) {
      // Everything in shell r or beyond lies at least (r - 1) cells away.
      if (r > 0 && double(r - 1) * cell_ > best) break;
      for (int z = c.z - r; z <= c.z + r; ++z) {
        for (int y = c.y - r; y <= c.y + r; ++y) {
          for (int x = c.x - r; x <= c.x + r; ++x) {
            if (std::max({std::abs(x - c.x), std::abs(y - c.y), std::abs(z - c.z)}) != r) continue;
            if (x < 0 || y < 0 || z < 0 || x >= dims_.x || y >= dims_.y || z >= dims_.z) continue;
            for (std::uint32_t n : cells_[index({x, y, z})])
              best = std::min(best, glm::length(p - closestOnTriangle(p, triangles_[n])));
          }
        }
      }
    }
    return best;
  }

 private:
  glm::ivec3 cellOf(const glm::dvec3& p) const {
    return glm::clamp(glm::ivec3(glm::floor((p - lo_) / cell_)), glm::ivec3(0), dims_ - 1);
  }
  std::size_t index(const glm::ivec3& c) const {
    return (std::size_t(c.z) * dims_.y + c.y) * dims_.x + c.x;
  }

  std::vector<Triangle> triangles_;
  std::vector<std::vector<std::uint32_t>> cells_;
  glm::dvec3 lo_{0.0};
  glm::ivec3 dims_{1};
  double cell_ = 1.0;
};

}  // namespace

namespace {

SurfaceDistance distanceOf(const std::vector<Triangle>& from, const TriMesh& to) {
  SurfaceDistance result;
  const TriangleGrid grid(to);
  if (grid.empty()) return result;
  std::vector<std::pair<double, double>> samples;  // distance, area
  samples.reserve(from.size());
  double area = 0.0;
  for (const auto& t : from) {
    const double a = 0.5 * glm::length(glm::cross(t[1] - t[0], t[2] - t[0]));
    samples.emplace_back(grid.distance((t[0] + t[1] + t[2]) / 3.0), a);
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

double enclosedVolumeMl(const TriMesh& mesh) {
  double volume = 0.0;
  for (auto f : mesh.faces()) {
    if (mesh.status(f).deleted()) continue;
    Triangle t;
    int i = 0;
    for (auto v : mesh.fv_range(f))
      t[i++] = toGlm(mesh.point(v));
    volume += glm::dot(t[0], glm::cross(t[1], t[2])) / 6.0;
  }
  return volume / 1000.0;
}

}  // namespace hes::pipeline
