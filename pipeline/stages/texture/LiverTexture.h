#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <variant>

#include "LobulePoints.h"
#include "SmoothField.h"
#include "pipeline/texture/TextureSet.h"
#include "pipeline/texture/TextureTile.h"
#include "sg/core/ref_ptr.h"
#include "sg/io/Diagnostic.h"

namespace hes::pipeline::texture {

struct LiverTextureOptions {
  static constexpr int kMaxWidth = 8192;  // 8192 x 14189 RGB: about 350 MB per image
  static constexpr double kMinLobules = 1.0;
  static constexpr double kMaxLobules = 50.0;
  int width = 1024;  // the height is TextureTile::heightFor(width)
  std::uint64_t seed = 1;
  // Lobules along a tile edge: the coarse mesh's triangles are 15-25 mm across and hepatic
  // lobules 1.5-2.5 mm, so about ten.
  double lobulesPerEdge = 10.0;
  int threads = 2;
};

// One texel of the pattern: sRGB colour in [0, 1] and the height the normal map derives from,
// in tile units.
struct TextureSample {
  glm::vec3 color{0.0f};
  float height = 0.0f;
};

// A procedural liver surface (hepatic lobules after Neyret): a Voronoi pattern of lobules with
// darker, pinker borders (portal tracts, with triads at the lobule corners), a dark central vein
// near each centre, radial sinusoid streaks, low-frequency colour variation and fine grain; and
// a height field from the same pattern (grooves at the borders, a slight dome per lobule) for a
// tangent-space normal map. Every term is evaluated on the point folded into the fundamental
// domain of the tile group, so the images honour TextureTile: seamless across every coarse edge
// and repeating exactly over texture coordinates [0, 1)^2.
class LiverTexture {
 public:
  // Why these options cannot make a texture (the message names the parameter); nullopt if
  // they can.
  static std::optional<sg::Diagnostic> validate(const LiverTextureOptions& options);

  explicit LiverTexture(const LiverTextureOptions& options);  // options must be valid

  TextureSample sampleTile(glm::dvec2 tile) const;
  TextureSample sampleUv(glm::dvec2 uv) const { return sampleTile(TextureTile::toTileSpace(uv)); }

  // The colour texture (RGB8, "liver_texture.png") and the normal map (RGB8, n * 0.5 + 0.5,
  // x = +u, y = +v, z out of the surface; "liver_normal.png"), width x heightFor(width).
  sg::ref_ptr<TextureSet> makeImages() const;

  const LiverTextureOptions& options() const { return options_; }
  const LobulePoints& lobules() const { return lobules_; }
  int width() const { return options_.width; }
  int height() const { return TextureTile::heightFor(options_.width); }

 private:
  TextureSample evaluate(glm::dvec2 q) const;  // q in the fundamental domain

  LiverTextureOptions options_;
  LobulePoints lobules_;
  SmoothField brightness_;
  SmoothField hue_;
  std::uint32_t grainSeed_;
};

// Validates the options, then makes the images.
std::variant<sg::ref_ptr<TextureSet>, sg::Diagnostic> generateLiverTexture(
    const LiverTextureOptions& options);

}  // namespace hes::pipeline::texture
