#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace hes::pipeline::texture {

// Low-frequency variation with the tiling's symmetry: a sum of smooth bumps of random weights
// centred on the group images of random points, so it is symmetric (and smooth across the
// mirrors) by construction. Held on a grid over the fundamental domain and read bilinearly.
class SmoothField {
 public:
  // radius: the bumps' radius in tile units; count: random points in the fundamental domain.
  SmoothField(double radius, int count, std::uint64_t seed);
  // q in the fundamental domain; the values span about [-1, 1].
  float at(glm::dvec2 q) const;

 private:
  int nx_, ny_;
  double dx_, dy_;
  std::vector<float> grid_;
};

}  // namespace hes::pipeline::texture
