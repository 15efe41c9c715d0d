#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace hes::pipeline::texture {

// One lobule centre of the fundamental domain, with what makes its lobule its own. All of its
// images under the tiling's group share these.
struct LobuleSite {
  glm::dvec2 site{0.0};
  // Where the central vein sits, relative to the site in the site's own frame; fixed by the
  // site's stabiliser, so a lobule that straddles a mirror shows one vein, not two halves.
  glm::dvec2 veinOffset{0.0};
  int stabilizer = 1;  // group elements that fix the site: 1, 2 (mirror), 4, 6 or 12
  float tint = 0.0f;   // brightness, in [-1, 1]
  float hue = 0.0f;    // red against brown, in [-1, 1]
  float streakPhase = 0.0f;
  std::uint32_t hash = 0;
};

// An image of a site near the fundamental domain: where it is and the linear part of the group
// element that put it there (local coordinates are frame^T * (p - centre)).
struct LobuleImage {
  glm::dvec2 centre{0.0};
  glm::dmat2 frame{1.0};
  std::uint32_t site = 0;
};

// The Voronoi point set of the hepatic lobules (after Neyret): a Poisson-disc set of sites in
// the fundamental domain of p6m, with sites on the mirrors too (so that lobules straddle the
// tile edges instead of every tile edge being a lobule border), mapped by the group. The images
// near the domain are binned so that a point of the domain finds its nearest centre and the
// borders near it among a few candidates.
class LobulePoints {
 public:
  // spacing: the mean distance between neighbouring lobule centres, in tile units.
  LobulePoints(double spacing, std::uint64_t seed);

  double spacing() const { return spacing_; }
  const std::vector<LobuleSite>& sites() const { return sites_; }
  const std::vector<LobuleImage>& images() const { return images_; }
  // Distinct lobule centres in the repeating rectangle 1 x sqrt(3) (four tiles).
  double lobulesPerPeriod() const;
  // Images that can be the nearest centre of q (a point of the fundamental domain) or have a
  // border with it within borderRange().
  std::span<const std::uint32_t> candidates(glm::dvec2 q) const;
  double borderRange() const { return 0.32 * spacing_; }

 private:
  void placeSites(std::uint64_t seed);
  void makeImages();
  void makeBins();

  double spacing_;
  std::vector<LobuleSite> sites_;
  std::vector<LobuleImage> images_;
  int binsX_ = 1, binsY_ = 1;
  double binW_ = 1.0, binH_ = 1.0;
  std::vector<std::uint32_t> binStart_;
  std::vector<std::uint32_t> binItems_;
};

}  // namespace hes::pipeline::texture
