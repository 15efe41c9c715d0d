#pragma once

#include <cstdint>

namespace hes::pipeline::texture {

// Small, fully specified random numbers (the standard distributions differ between libraries,
// and a texture must be the same for a seed everywhere).
class TextureRandom {
 public:
  explicit TextureRandom(std::uint64_t seed)
      : state_(seed * 0x9e3779b97f4a7c15ull + 0x632be59bd9b4e019ull) {}
  std::uint64_t next() {  // splitmix64
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::uint64_t state_;
};

// A hash of integer lattice coordinates to [0, 1), for value noise.
inline float latticeHash(std::int32_t x, std::int32_t y, std::uint32_t seed) {
  std::uint32_t h =
      std::uint32_t(x) * 0x8da6b343u ^ std::uint32_t(y) * 0xd8163841u ^ seed * 0xcb1ab31fu;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return float(h >> 8) * (1.0f / 16777216.0f);
}

}  // namespace hes::pipeline::texture
