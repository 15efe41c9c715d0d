#include "TileSymmetry.h"

#include <algorithm>
#include <cmath>

namespace hes::pipeline {
namespace {
constexpr double kSqrt3 = 1.7320508075688772;
}

glm::dvec2 TileSymmetry::fold(const glm::dvec2& tile) {
  // Lattice of tile corners: basis (1, 0) and (1/2, sqrt3/2). Move to the rhombus, then to the
  // nearest lattice point's Voronoi hexagon, then fold the hexagon by its D6 mirrors.
  double j = tile.y * (2.0 / kSqrt3);
  double i = tile.x - 0.5 * j;
  i -= std::floor(i);
  j -= std::floor(j);
  glm::dvec2 p(i + 0.5 * j, j * (kSqrt3 / 2.0));
  const glm::dvec2 corners[4] = {{0.0, 0.0}, {1.0, 0.0}, {0.5, kSqrt3 / 2.0}, {1.5, kSqrt3 / 2.0}};
  glm::dvec2 best = p;
  double bestD = 1e300;
  for (const auto& c : corners) {
    glm::dvec2 q = p - c;
    double d = glm::dot(q, q);
    if (d < bestD) {
      bestD = d;
      best = q;
    }
  }
  // D6 around the corner: mirrors every 30 degrees; fold the angle into [0, 30].
  double r = std::sqrt(bestD);
  if (r == 0.0) return {0.0, 0.0};
  constexpr double kSixty = 3.14159265358979323846 / 3.0;
  double angle = std::atan2(best.y, best.x);
  angle = std::fmod(angle, kSixty);
  if (angle < 0.0) angle += kSixty;
  if (angle > kSixty / 2.0) angle = kSixty - angle;
  return {r * std::cos(angle), r * std::sin(angle)};
}

double TileSymmetry::segmentMismatch(const glm::dvec2& a0, const glm::dvec2& a1,
                                     const glm::dvec2& b0, const glm::dvec2& b1, int samples) {
  for (const auto& p : {a0, a1, b0, b1})
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return HUGE_VAL;
  double worst = 0.0;
  for (int k = 0; k <= samples + 1; ++k) {
    double s = double(k) / double(samples + 1);
    glm::dvec2 fa = fold(a0 + s * (a1 - a0));
    glm::dvec2 fb = fold(b0 + s * (b1 - b0));
    worst = std::max(worst, glm::length(fa - fb));
  }
  return worst;
}

}  // namespace hes::pipeline
