#include "TileSymmetry.h"

#include <cmath>

namespace hes::pipeline::texture {

glm::dvec2 TileSymmetry::fold(glm::dvec2 p) {
  // Into the hexagon around the nearest lattice point (the Voronoi cell of the lattice).
  const double b = p.y / kLatticeB.y;
  const double a = p.x - 0.5 * b;
  const double a0 = std::floor(a), b0 = std::floor(b);
  glm::dvec2 best = p;
  double bestD = 1e300;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      const glm::dvec2 q = p - (a0 + i) * kLatticeA - (b0 + j) * kLatticeB;
      const double d = glm::dot(q, q);
      if (d < bestD) {
        bestD = d;
        best = q;
      }
    }
  // Mirrors of the hexagon: the axes, then the lines at 60 and 30 degrees, leave the wedge
  // between 0 and 30 degrees, which is the fundamental domain inside the hexagon.
  glm::dvec2 q(std::abs(best.x), std::abs(best.y));
  const glm::dvec2 n60(-kSqrt3 / 2.0, 0.5);
  double s = glm::dot(q, n60);
  if (s > 0.0) q -= 2.0 * s * n60;
  const glm::dvec2 n30(-0.5, kSqrt3 / 2.0);
  s = glm::dot(q, n30);
  if (s > 0.0) q -= 2.0 * s * n30;
  q.y = std::max(q.y, 0.0);
  q.x = std::min(q.x, 0.5);
  return q;
}

const std::array<glm::dmat2, 12>& TileSymmetry::pointGroup() {
  static const std::array<glm::dmat2, 12> group = [] {
    std::array<glm::dmat2, 12> g{};
    const double pi = std::acos(-1.0);
    for (int k = 0; k < 6; ++k) {
      const double a = k * pi / 3.0;
      g[std::size_t(k)] = glm::dmat2(std::cos(a), std::sin(a), -std::sin(a), std::cos(a));
      const double m = 2.0 * (k * pi / 6.0);  // reflection across the line at k * 30 degrees
      g[std::size_t(6 + k)] = glm::dmat2(std::cos(m), std::sin(m), std::sin(m), -std::cos(m));
    }
    return g;
  }();
  return group;
}

bool TileSymmetry::inDomain(glm::dvec2 p, double eps) {
  return p.y >= -eps && p.x <= 0.5 + eps && p.y <= p.x / kSqrt3 + eps;
}

}  // namespace hes::pipeline::texture
