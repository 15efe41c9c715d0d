#include "DecimateTestMeshes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <vector>

#include "SurfaceExtraction.h"
#include "TestShapes.h"
#include "pipeline/io/MetaImage.h"

namespace hes_test {

namespace hp = hes::pipeline;
using Point = hp::TriMesh::Point;

sg::ref_ptr<hp::SurfaceMesh> marchingCubesShape(
    glm::ivec3 dims, double spacing, const std::function<bool(const glm::dvec3& mm)>& inside) {
  hp::VolumeGeometry g;
  g.dims = dims;
  g.spacing = glm::dvec3(spacing);
  g.origin = {-40.0, 12.5, 300.0};  // patient coordinates far from zero, as in real scans
  hp::SurfaceOptions options;
  options.smoothingSigmaMm = spacing;
  options.isoValue = 0.47;
  auto result = hp::extractSurface(*voxelise(g, inside), options);
  if (auto* mesh = std::get_if<sg::ref_ptr<hp::SurfaceMesh>>(&result)) return *mesh;
  return nullptr;
}

sg::ref_ptr<hp::SurfaceMesh> marchingCubesOfMask(const std::filesystem::path& file,
                                                 double sigmaMm) {
  if (!std::filesystem::exists(file)) return nullptr;
  auto mask = hp::readLabelVolume(file);
  if (!std::holds_alternative<sg::ref_ptr<hp::LabelVolume>>(mask)) return nullptr;
  hp::SurfaceOptions options;
  options.smoothingSigmaMm = sigmaMm;
  auto result = hp::extractSurface(*std::get<sg::ref_ptr<hp::LabelVolume>>(mask), options);
  if (auto* mesh = std::get_if<sg::ref_ptr<hp::SurfaceMesh>>(&result)) return *mesh;
  return nullptr;
}

namespace {

struct Triangle {
  Point a, b, c;
};

Triangle triangle(const hp::TriMesh& mesh, hp::TriMesh::FaceHandle f) {
  auto h = mesh.halfedge_handle(f);
  return {mesh.point(mesh.from_vertex_handle(h)), mesh.point(mesh.to_vertex_handle(h)),
          mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)))};
}

// Ericson's closest point on a triangle (Real-Time Collision Detection, 5.1.5).
Point closestOnTriangle(const Point& p, const Triangle& t) {
  const Point ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
  const double d1 = OpenMesh::dot(ab, ap), d2 = OpenMesh::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return t.a;
  const Point bp = p - t.b;
  const double d3 = OpenMesh::dot(ab, bp), d4 = OpenMesh::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return t.b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return t.a + ab * (d1 / (d1 - d3));
  const Point cp = p - t.c;
  const double d5 = OpenMesh::dot(ab, cp), d6 = OpenMesh::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return t.c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return t.a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return t.b + (t.c - t.b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return t.a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace

namespace {

// The input's triangles hashed by centroid into cells a few triangles wide.
class TriangleGrid {
 public:
  explicit TriangleGrid(const hp::TriMesh& mesh) {
    double area = 0.0;
    lo_ = Point(std::numeric_limits<double>::max());
    for (auto f : mesh.faces()) {
      triangles_.push_back(triangle(mesh, f));
      const Triangle& t = triangles_.back();
      normals_.push_back(OpenMesh::cross(t.b - t.a, t.c - t.a));  // twice the area
      area += 0.5 * normals_.back().norm();
      lo_.minimize(t.a);
    }
    cell_ = std::max(1e-9, 3.0 * std::sqrt(area / double(triangles_.size())));
    for (std::size_t i = 0; i < triangles_.size(); ++i) {
      const Triangle& t = triangles_[i];
      cells_[key((t.a + t.b + t.c) / 3.0, 0, 0, 0)].push_back(i);
    }
  }

  // The unit normal of the triangle nearest to p.
  Point nearestNormal(const Point& p) const {
    double best = std::numeric_limits<double>::max();
    std::size_t nearest = 0;
    // Shells of cells outward until one holds a triangle, then one shell more: a nearer
    // triangle's centroid can lie a cell further out than the first one found.
    for (int r = 0, extra = -1; r < 256 && extra < 1; ++r) {
      forShell(p, r, [&](std::size_t i) {
        const double d = (closestOnTriangle(p, triangles_[i]) - p).sqrnorm();
        if (d < best) best = d, nearest = i;
      });
      if (best < std::numeric_limits<double>::max()) ++extra;
    }
    return normals_[nearest].normalized();
  }

  // The area-weighted mean normal of the triangles with centroids within `radius` of p.
  Point meanNormal(const Point& p, double radius) const {
    Point sum(0.0);
    for (int r = 0; r <= int(std::ceil(radius / cell_)); ++r) {
      forShell(p, r, [&](std::size_t i) {
        const Triangle& t = triangles_[i];
        if (((t.a + t.b + t.c) / 3.0 - p).sqrnorm() <= radius * radius) sum += normals_[i];
      });
    }
    return sum.sqrnorm() > 0.0 ? sum.normalized() : sum;
  }

 private:
  long key(const Point& p, int dx, int dy, int dz) const {
    const auto i = long(std::floor((p[0] - lo_[0]) / cell_)) + dx;
    const auto j = long(std::floor((p[1] - lo_[1]) / cell_)) + dy;
    const auto k = long(std::floor((p[2] - lo_[2]) / cell_)) + dz;
    return (i * 73856093L) ^ (j * 19349663L) ^ (k * 83492791L);
  }
  template <class F>
  void forShell(const Point& p, int r, F&& visit) const {
    for (int dx = -r; dx <= r; ++dx)
      for (int dy = -r; dy <= r; ++dy)
        for (int dz = -r; dz <= r; ++dz) {
          if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != r) continue;
          auto it = cells_.find(key(p, dx, dy, dz));
          if (it == cells_.end()) continue;
          for (std::size_t i : it->second)
            visit(i);
        }
  }

  std::vector<Triangle> triangles_;
  std::vector<Point> normals_;
  std::unordered_map<long, std::vector<std::size_t>> cells_;
  Point lo_;
  double cell_ = 1.0;
};

template <class Reference>
std::size_t countFlipped(const hp::TriMesh& output, double minCosine, Reference&& reference) {
  std::size_t flipped = 0;
  for (auto f : output.faces()) {
    const Triangle t = triangle(output, f);
    const Point c = (t.a + t.b + t.c) / 3.0;
    const Point n = OpenMesh::cross(t.b - t.a, t.c - t.a).normalized();
    if (OpenMesh::dot(n, reference(c)) < minCosine) ++flipped;
  }
  return flipped;
}

}  // namespace

std::size_t flippedAgainstNearestInput(const hp::TriMesh& input, const hp::TriMesh& output,
                                       double minCosine) {
  const TriangleGrid grid(input);
  return countFlipped(output, minCosine, [&](const Point& c) { return grid.nearestNormal(c); });
}

std::size_t flippedAgainstInputNearby(const hp::TriMesh& input, const hp::TriMesh& output,
                                      double radiusMm) {
  const TriangleGrid grid(input);
  return countFlipped(output, 0.0, [&](const Point& c) { return grid.meanNormal(c, radiusMm); });
}

double meanDistanceToSurface(const hp::TriMesh& points, const hp::TriMesh& surface) {
  std::vector<Triangle> triangles;
  for (auto f : surface.faces())
    triangles.push_back(triangle(surface, f));
  double sum = 0.0;
  for (auto v : points.vertices()) {
    const Point& p = points.point(v);
    double best = std::numeric_limits<double>::max();
    for (const auto& t : triangles)
      best = std::min(best, (closestOnTriangle(p, t) - p).sqrnorm());
    sum += std::sqrt(best);
  }
  return points.n_vertices() ? sum / double(points.n_vertices()) : 0.0;
}

}  // namespace hes_test
