#include "LiverTexture.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "TextureRandom.h"
#include "TileSymmetry.h"

namespace hes::pipeline::texture {
namespace {

constexpr float kTwoPi = 6.28318530718f;

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// Value noise on the integer lattice, smooth between.
float valueNoise(double x, double y, std::uint32_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = std::int32_t(fx), iy = std::int32_t(fy);
  float tx = float(x - fx), ty = float(y - fy);
  tx = tx * tx * (3.0f - 2.0f * tx);
  ty = ty * ty * (3.0f - 2.0f * ty);
  const float a = latticeHash(ix, iy, seed), b = latticeHash(ix + 1, iy, seed);
  const float c = latticeHash(ix, iy + 1, seed), d = latticeHash(ix + 1, iy + 1, seed);
  return (a + (b - a) * tx) + ((c + (d - c) * tx) - (a + (b - a) * tx)) * ty;
}

glm::vec3 mix(glm::vec3 a, glm::vec3 b, float t) {
  return a + (b - a) * t;
}

std::uint8_t toByte(float v) {
  return std::uint8_t(int(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f));
}

template <class F>
void parallelRows(int rows, int threads, F&& body) {
  const int n = std::clamp(threads, 1, 16);
  std::vector<std::thread> workers;
  for (int t = 1; t < n; ++t)
    workers.emplace_back([&, t] {
      for (int r = t; r < rows; r += n)
        body(r);
    });
  for (int r = 0; r < rows; r += n)
    body(r);
  for (auto& w : workers)
    w.join();
}

}  // namespace

std::optional<sg::Diagnostic> LiverTexture::validate(const LiverTextureOptions& o) {
  if (o.width <= 0 || o.width > LiverTextureOptions::kMaxWidth)
    return sg::Diagnostic::inFile("texture", "width " + std::to_string(o.width) +
                                                 " is out of range: it must be 1 to " +
                                                 std::to_string(LiverTextureOptions::kMaxWidth));
  if (!(o.lobulesPerEdge >= LiverTextureOptions::kMinLobules &&
        o.lobulesPerEdge <= LiverTextureOptions::kMaxLobules))
    return sg::Diagnostic::inFile("texture", "lobules " + std::to_string(o.lobulesPerEdge) +
                                                 " is out of range: lobules along a tile edge "
                                                 "must be 1 to 50");
  return std::nullopt;
}

LiverTexture::LiverTexture(const LiverTextureOptions& options)
    : options_(options),
      lobules_(1.0 / options.lobulesPerEdge, options.seed),
      brightness_(0.28, 3, options.seed ^ 0x51ed270b27a1f3c5ull),
      hue_(0.22, 3, options.seed ^ 0x2545f4914f6cdd1dull),
      grainSeed_(std::uint32_t(TextureRandom(options.seed ^ 0x9e3779b9ull).next() >> 32)) {}

TextureSample LiverTexture::sampleTile(glm::dvec2 tile) const {
  // A non-finite point has no place in the tiling; the corner stands in for it.
  if (!std::isfinite(tile.x) || !std::isfinite(tile.y)) tile = glm::dvec2(0.0);
  return evaluate(TileSymmetry::fold(tile));
}

TextureSample LiverTexture::evaluate(glm::dvec2 q) const {
  const auto& images = lobules_.images();
  const auto candidates = lobules_.candidates(q);
  std::uint32_t nearest = candidates[0];
  double d1Sq = 1e300;
  for (std::uint32_t m : candidates) {
    const glm::dvec2 e = q - images[m].centre;
    const double dSq = glm::dot(e, e);
    if (dSq < d1Sq) {
      d1Sq = dSq;
      nearest = m;
    }
  }
  const LobuleImage& own = images[nearest];
  // Distances to the two nearest borders (bisectors with the other centres): the first is the
  // septum, both small together is a lobule corner, where the portal triads sit.
  double b1 = 1e300, b2 = 1e300;
  for (std::uint32_t m : candidates) {
    if (m == nearest) continue;
    const glm::dvec2 e = images[m].centre - own.centre;
    const double len = glm::length(e);
    const glm::dvec2 f = q - images[m].centre;
    const double b = (glm::dot(f, f) - d1Sq) / (2.0 * len);
    if (b < b1) {
      b2 = b1;
      b1 = b;
    } else if (b < b2) {
      b2 = b;
    }
  }
  const LobuleSite& site = lobules_.sites()[own.site];
  const float d = float(lobules_.spacing());
  const glm::dvec2 local = glm::transpose(own.frame) * (q - own.centre) - site.veinOffset;
  const float rv = float(glm::length(local));
  const float border = float(std::min(b1, 1e3));
  const float corner = float(std::min(b2, 1e3));

  const float septum = 1.0f - smoothstep(0.0f, 0.07f * d, border);
  const float periportal = 1.0f - smoothstep(0.0f, 0.28f * d, border);
  const float triad = std::exp(-(border * border + corner * corner) / (0.12f * d * 0.12f * d));
  const float veinRadius = d * (0.045f + 0.03f * latticeHash(1, 2, site.hash));
  const float vein = 1.0f - smoothstep(0.55f * veinRadius, 1.25f * veinRadius, rv);

  // Sinusoids: thin cords radiating from the central vein, each of its own strength, broken
  // along their length, gently wavy, fading out at the vein and towards the septum.
  const int cords = 34 + int(site.hash % 11u);
  const float angle = float(std::atan2(local.y, local.x));
  const float wobble = 0.22f * std::sin(rv / d * 8.0f + site.streakPhase * kTwoPi);
  const float a = (angle / kTwoPi + site.streakPhase) * float(cords) + wobble;
  const float fa = a - std::floor(a);
  const int cord = (int(std::floor(a + 0.5f)) % cords + cords) % cords;
  const float strength = 0.3f + 0.7f * latticeHash(cord, 0, site.hash);
  const float broken = smoothstep(0.3f, 0.65f, valueNoise(rv / d * 16.0, cord, site.hash));
  const float line = 1.0f - smoothstep(0.0f, 0.34f, std::min(fa, 1.0f - fa));
  const float reach = smoothstep(0.06f * d, 0.16f * d, rv) * (1.0f - 0.7f * periportal);
  const float streak = line * strength * broken * reach;

  const float low = brightness_.at(q);
  const float tone = hue_.at(q);
  const double grainScale = 380.0;
  const float grain =
      valueNoise(q.x * grainScale, q.y * grainScale, grainSeed_) +
      0.5f * valueNoise(q.x * grainScale * 2.3, q.y * grainScale * 2.3, grainSeed_ + 1u) - 0.75f;
  const double mottleScale = 7.0 / d;
  const float mottle = valueNoise(q.x * mottleScale, q.y * mottleScale, grainSeed_ + 2u) - 0.5f;

  glm::vec3 c(0.47f, 0.19f, 0.14f);
  c *= 1.0f + 0.06f * site.tint;
  c += glm::vec3(0.02f, -0.004f, -0.01f) * site.hue;
  c *= 1.0f + 0.07f * low;
  c += glm::vec3(0.025f, 0.0f, -0.01f) * tone;
  c *= 1.0f + 0.08f * mottle;
  c *= 0.86f + 0.14f * smoothstep(0.0f, 0.42f * d, rv);  // centrilobular congestion
  c *= 1.0f + 0.05f * periportal;
  c *= 1.0f - 0.14f * streak;
  c = mix(c, glm::vec3(0.43f, 0.18f, 0.165f) * (1.0f + 0.08f * low), 0.75f * septum);
  c = mix(c, glm::vec3(0.50f, 0.25f, 0.25f), 0.5f * triad);
  c = mix(c, glm::vec3(0.26f, 0.06f, 0.065f), 0.75f * vein);
  c *= 1.0f + 0.06f * grain;

  TextureSample s;
  s.color = c;
  // The dome follows a soft minimum of the two nearest borders, so that it has no crease
  // along the lines where they are equally near.
  const float k = 0.06f * d;
  const float gap = (corner - border) / k;
  const float soft = gap < 8.0f ? border - k * std::log1p(std::exp(-gap)) : border;
  s.height =
      d * (0.035f * smoothstep(-0.02f * d, 0.45f * d, soft) - 0.022f * septum - 0.01f * triad -
           0.016f * vein - 0.003f * streak + 0.004f * mottle + 0.002f * grain);
  return s;
}

sg::ref_ptr<TextureSet> LiverTexture::makeImages() const {
  const int w = width(), h = height();
  auto color = sg::Image::create(w, h, 3, sg::PixelType::UInt8);
  auto normal = sg::Image::create(w, h, 3, sg::PixelType::UInt8);
  color->fileName = "liver_texture.png";
  normal->fileName = "liver_normal.png";
  std::vector<float> heights(std::size_t(w) * std::size_t(h));
  // Texel centres; row 0 is the top, where v is nearly 1.
  parallelRows(h, options_.threads, [&](int r) {
    const double y = (double(h - r) - 0.5) / h * TextureTile::kSqrt3;
    std::uint8_t* out = color->pixel<std::uint8_t>(0, r);
    float* hr = &heights[std::size_t(r) * std::size_t(w)];
    for (int x = 0; x < w; ++x) {
      const TextureSample s = sampleTile({(x + 0.5) / w, y});
      out[3 * x] = toByte(s.color.r);
      out[3 * x + 1] = toByte(s.color.g);
      out[3 * x + 2] = toByte(s.color.b);
      hr[x] = s.height;
    }
  });
  // Central differences on the periodic height field, in tile units (a texel is 1/w wide and
  // sqrt(3)/h tall); the row above has the larger v.
  const float sx = float(w) / 2.0f;
  const float sy = float(h / TextureTile::kSqrt3) / 2.0f;
  parallelRows(h, options_.threads, [&](int r) {
    const float* up = &heights[std::size_t((r + h - 1) % h) * std::size_t(w)];
    const float* down = &heights[std::size_t((r + 1) % h) * std::size_t(w)];
    const float* mid = &heights[std::size_t(r) * std::size_t(w)];
    std::uint8_t* out = normal->pixel<std::uint8_t>(0, r);
    for (int x = 0; x < w; ++x) {
      const float hx = (mid[(x + 1) % w] - mid[(x + w - 1) % w]) * sx;
      const float hy = (up[x] - down[x]) * sy;
      const glm::vec3 n = glm::normalize(glm::vec3(-hx, -hy, 1.0f));
      out[3 * x] = toByte(n.x * 0.5f + 0.5f);
      out[3 * x + 1] = toByte(n.y * 0.5f + 0.5f);
      out[3 * x + 2] = toByte(n.z * 0.5f + 0.5f);
    }
  });
  auto set = TextureSet::create();
  set->color = color;
  set->normalMap = normal;
  return set;
}

std::variant<sg::ref_ptr<TextureSet>, sg::Diagnostic> generateLiverTexture(
    const LiverTextureOptions& options) {
  if (auto error = LiverTexture::validate(options)) return *error;
  return LiverTexture(options).makeImages();
}

}  // namespace hes::pipeline::texture
