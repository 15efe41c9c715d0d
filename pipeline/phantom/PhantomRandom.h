#pragma once

#include <cmath>
#include <cstdint>

namespace hes::pipeline::phantom {

// splitmix64: small, fast and the same everywhere (std's distributions are not).
class PhantomRandom {
 public:
  explicit PhantomRandom(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // In (0, 1): never 0, so log() below is finite.
  double uniform() { return (double(next() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }
  // Box-Muller, both values used.
  double normal() {
    if (haveSpare_) {
      haveSpare_ = false;
      return spare_;
    }
    const double r = std::sqrt(-2.0 * std::log(uniform()));
    const double a = 6.283185307179586 * uniform();
    spare_ = r * std::sin(a);
    haveSpare_ = true;
    return r * std::cos(a);
  }

 private:
  std::uint64_t state_;
  double spare_ = 0.0;
  bool haveSpare_ = false;
};

inline std::uint64_t mix64(std::uint64_t x) {
  return PhantomRandom(x).next();
}

}  // namespace hes::pipeline::phantom
