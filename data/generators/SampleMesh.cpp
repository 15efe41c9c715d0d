// Writes the bundled sample mesh: a liver-like solid (an icosphere bent into the shape of a
// liver: a large right lobe tapering into a thin left lobe, a flattened visceral underside and
// a notch) as ASCII PLY without normals, so that the quick start has something to smooth. It is
// a stand-in until the phantom series of the pipeline exists. Deterministic to the byte.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>
#include <vector>

namespace {

using Vec3 = std::array<double, 3>;

Vec3 normalised(const Vec3& v) {
  const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / l, v[1] / l, v[2] / l};
}

struct Icosphere {
  std::vector<Vec3> vertices;
  std::vector<std::array<unsigned, 3>> triangles;
};

Icosphere makeIcosphere(int subdivisions) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  Icosphere s;
  for (const Vec3& v : std::vector<Vec3>{{-1, t, 0},
                                         {1, t, 0},
                                         {-1, -t, 0},
                                         {1, -t, 0},
                                         {0, -1, t},
                                         {0, 1, t},
                                         {0, -1, -t},
                                         {0, 1, -t},
                                         {t, 0, -1},
                                         {t, 0, 1},
                                         {-t, 0, -1},
                                         {-t, 0, 1}})
    s.vertices.push_back(normalised(v));
  s.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<unsigned, unsigned>, unsigned> midpoints;
    auto midpoint = [&](unsigned a, unsigned b) {
      const auto key = std::minmax(a, b);
      auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      const Vec3& p = s.vertices[a];
      const Vec3& q = s.vertices[b];
      s.vertices.push_back(normalised({p[0] + q[0], p[1] + q[1], p[2] + q[2]}));
      const unsigned index = unsigned(s.vertices.size() - 1);
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<std::array<unsigned, 3>> next;
    for (const auto& tri : s.triangles) {
      const unsigned ab = midpoint(tri[0], tri[1]);
      const unsigned bc = midpoint(tri[1], tri[2]);
      const unsigned ca = midpoint(tri[2], tri[0]);
      next.push_back({tri[0], ab, ca});
      next.push_back({tri[1], bc, ab});
      next.push_back({tri[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    s.triangles = std::move(next);
  }
  return s;
}

// Millimetres, in the proportions of an adult liver (about 200 x 160 x 150 mm).
Vec3 liverShape(const Vec3& u) {
  const double along = (u[0] + 1.0) / 2.0;  // 0 at the right lobe, 1 at the tip of the left
  const double taper = 1.0 - 0.72 * std::pow(along, 1.6);
  double x = 100.0 * u[0];
  double y = 80.0 * u[1] * taper;
  double z = 75.0 * u[2] * taper;
  if (u[2] < 0.0) z *= 0.55;                                    // flat visceral surface
  z -= 18.0 * u[1] * u[1] * taper;                              // domed diaphragmatic surface
  z -= 12.0 * std::exp(-std::pow((u[0] - 0.05) / 0.12, 2.0)) *  // the umbilical notch
       std::max(0.0, u[1]);
  y += 10.0 * std::sin(3.0 * u[0]) * taper;
  z += 45.0 * along * along;  // the left lobe rises toward the spleen
  return {x, y, z};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.ply\n", argv[0]);
    return 2;
  }
  const Icosphere sphere = makeIcosphere(4);
  std::FILE* out = std::fopen(argv[1], "wb");
  if (!out) {
    std::perror(argv[1]);
    return 1;
  }
  std::fprintf(out,
               "ply\nformat ascii 1.0\ncomment HES sample organ, made by data/generators/"
               "SampleMesh.cpp\nelement vertex %zu\nproperty float x\nproperty float y\n"
               "property float z\nelement face %zu\nproperty list uchar int vertex_indices\n"
               "end_header\n",
               sphere.vertices.size(), sphere.triangles.size());
  for (const Vec3& u : sphere.vertices) {
    const Vec3 p = liverShape(u);
    std::fprintf(out, "%.3f %.3f %.3f\n", p[0], p[1], p[2]);
  }
  for (const auto& t : sphere.triangles)
    std::fprintf(out, "3 %u %u %u\n", t[0], t[1], t[2]);
  const bool ok = std::fclose(out) == 0;
  return ok ? 0 : 1;
}
