#include "IcoSphere.h"

#include <array>
#include <cmath>
#include <map>
#include <random>
#include <utility>
#include <vector>

namespace hes_test {

hes::pipeline::TriMesh icoSphere(int subdivisions, double radius, double noise, std::uint32_t seed,
                                 const glm::dmat3& rot, const glm::dvec3& centre) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<glm::dvec3> points = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                    {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                    {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : points)
    p = glm::normalize(p);
  std::vector<std::array<int, 3>> faces = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> midpoints;
    auto mid = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      points.push_back(glm::normalize(points[std::size_t(a)] + points[std::size_t(b)]));
      int index = int(points.size()) - 1;
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<std::array<int, 3>> next;
    next.reserve(faces.size() * 4);
    for (const auto& f : faces) {
      int ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    faces = std::move(next);
  }
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  hes::pipeline::TriMesh mesh;
  std::vector<hes::pipeline::TriMesh::VertexHandle> handles;
  for (const auto& p : points) {
    glm::dvec3 q = centre + rot * (p * radius * (1.0 + noise * unit(random)));
    handles.push_back(mesh.add_vertex({q.x, q.y, q.z}));
  }
  for (const auto& f : faces)
    mesh.add_face(handles[std::size_t(f[0])], handles[std::size_t(f[1])],
                  handles[std::size_t(f[2])]);
  return mesh;
}

glm::dmat3 rotation(const glm::dvec3& axis, double angle) {
  glm::dvec3 a = glm::normalize(axis);
  double c = std::cos(angle), s = std::sin(angle);
  glm::dmat3 k(glm::dvec3(0, a.z, -a.y), glm::dvec3(-a.z, 0, a.x), glm::dvec3(a.y, -a.x, 0));
  return glm::dmat3(1.0) * c + (1.0 - c) * glm::outerProduct(a, a) + s * k;
}

}  // namespace hes_test
