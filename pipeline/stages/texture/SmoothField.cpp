#include "SmoothField.h"

#include <algorithm>
#include <cmath>

#include "TextureRandom.h"
#include "TileSymmetry.h"

namespace hes::pipeline::texture {

SmoothField::SmoothField(double radius, int count, std::uint64_t seed) {
  using TS = TileSymmetry;
  TextureRandom rng(seed);
  struct Bump {
    glm::dvec2 centre;
    double weight;
  };
  std::vector<Bump> bumps;
  const glm::dvec2 boxMax(0.5, TS::kSqrt3 / 6.0);
  const int reach = int(std::ceil(radius)) + 2;
  for (int k = 0; k < count; ++k) {
    glm::dvec2 p;
    do {
      p = {rng.uniform(0.0, boxMax.x), rng.uniform(0.0, boxMax.y)};
    } while (!TS::inDomain(p, 0.0));
    const double weight = rng.uniform(-1.0, 1.0);
    // Coincident images (a point near a mirror) simply add: the sum stays symmetric.
    for (const glm::dmat2& r : TS::pointGroup())
      for (int i = -reach; i <= reach; ++i)
        for (int j = -reach; j <= reach; ++j) {
          const glm::dvec2 c = r * p + double(i) * TS::kLatticeA + double(j) * TS::kLatticeB;
          const glm::dvec2 d = c - glm::clamp(c, glm::dvec2(0.0), boxMax);
          if (glm::length(d) < radius) bumps.push_back({c, weight});
        }
  }
  nx_ = 65;
  ny_ = 39;
  dx_ = boxMax.x / (nx_ - 1);
  dy_ = boxMax.y / (ny_ - 1);
  grid_.assign(std::size_t(nx_ * ny_), 0.0f);
  float peak = 1e-6f;
  for (int y = 0; y < ny_; ++y)
    for (int x = 0; x < nx_; ++x) {
      const glm::dvec2 q(x * dx_, y * dy_);
      double sum = 0.0;
      for (const Bump& b : bumps) {
        const double t = glm::dot(q - b.centre, q - b.centre) / (radius * radius);
        if (t < 1.0) sum += b.weight * (1.0 - t) * (1.0 - t) * (1.0 - t);
      }
      grid_[std::size_t(y * nx_ + x)] = float(sum);
      peak = std::max(peak, float(std::abs(sum)));
    }
  for (float& v : grid_)
    v /= peak;
}

float SmoothField::at(glm::dvec2 q) const {
  const double fx = std::clamp(q.x / dx_, 0.0, double(nx_ - 1) - 1e-9);
  const double fy = std::clamp(q.y / dy_, 0.0, double(ny_ - 1) - 1e-9);
  const int x = int(fx), y = int(fy);
  const float tx = float(fx - x), ty = float(fy - y);
  const float* row = &grid_[std::size_t(y * nx_ + x)];
  const float a = row[0] + (row[1] - row[0]) * tx;
  const float b = row[nx_] + (row[nx_ + 1] - row[nx_]) * tx;
  return a + (b - a) * ty;
}

}  // namespace hes::pipeline::texture
