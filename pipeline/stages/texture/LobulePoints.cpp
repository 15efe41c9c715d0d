#include "LobulePoints.h"

#include <algorithm>
#include <cmath>

#include "TextureRandom.h"
#include "TileSymmetry.h"

namespace hes::pipeline::texture {
namespace {

using TS = TileSymmetry;
constexpr double kSame = 1e-9;  // images closer than this are one point (a site on a mirror)
const glm::dvec2 kBoxMax(0.5, TS::kSqrt3 / 6.0);

double distanceToBox(glm::dvec2 p) {
  const glm::dvec2 c = glm::clamp(p, glm::dvec2(0.0), kBoxMax);
  return glm::length(p - c);
}

// Calls f(centre, linear) for every image R p + t with a lattice translation |i|, |j| <= reach.
template <class F>
void forEachImage(glm::dvec2 p, int reach, F&& f) {
  for (const glm::dmat2& r : TS::pointGroup()) {
    const glm::dvec2 rp = r * p;
    for (int i = -reach; i <= reach; ++i)
      for (int j = -reach; j <= reach; ++j)
        f(rp + double(i) * TS::kLatticeA + double(j) * TS::kLatticeB, r);
  }
}

glm::dvec2 randomInDomain(TextureRandom& rng) {
  for (;;) {
    const glm::dvec2 p(rng.uniform(0.0, kBoxMax.x), rng.uniform(0.0, kBoxMax.y));
    if (TS::inDomain(p, 0.0)) return p;
  }
}

// A candidate site: mostly anywhere in the domain, often on one of its three mirrors (weighted
// by length), now and then on one of its corners.
glm::dvec2 proposeSite(TextureRandom& rng) {
  const double u = rng.uniform();
  if (u < 0.03) {
    const glm::dvec2 corners[3] = {TS::kCorner, TS::kMidpoint, TS::kCentroid};
    return corners[std::min(2, int(rng.uniform() * 3.0))];
  }
  if (u < 0.40) {
    const double lengths[3] = {0.5, TS::kSqrt3 / 6.0, 1.0 / TS::kSqrt3};
    double pick = rng.uniform() * (lengths[0] + lengths[1] + lengths[2]);
    const double t = rng.uniform();
    if (pick < lengths[0]) return glm::mix(TS::kCorner, TS::kMidpoint, t);
    pick -= lengths[0];
    if (pick < lengths[1]) return glm::mix(TS::kMidpoint, TS::kCentroid, t);
    return glm::mix(TS::kCorner, TS::kCentroid, t);
  }
  return randomInDomain(rng);
}

}  // namespace

LobulePoints::LobulePoints(double spacing, std::uint64_t seed) : spacing_(spacing) {
  placeSites(seed);
  makeImages();
  makeBins();
}

void LobulePoints::placeSites(std::uint64_t seed) {
  TextureRandom rng(seed);
  // Dart throwing to near saturation: a radius of 0.8 spacing leaves neighbours about one
  // spacing apart on average.
  const double radius = 0.8 * spacing_;
  const int reach = int(std::ceil(radius)) + 1;
  std::vector<glm::dvec2> near;  // images of accepted sites within radius of the domain's box
  std::vector<glm::dvec2> own;
  int failures = 0;
  for (int attempt = 0; attempt < 400000 && failures < 3000; ++attempt) {
    const glm::dvec2 p = proposeSite(rng);
    bool ok = true;
    for (const glm::dvec2& q : near)
      if (glm::distance(p, q) < radius) {
        ok = false;
        break;
      }
    own.clear();
    if (ok)
      forEachImage(p, reach, [&](glm::dvec2 c, const glm::dmat2&) {
        const double d = glm::distance(c, p);
        if (d > kSame && d < radius) ok = false;
        if (distanceToBox(c) < radius) own.push_back(c);
      });
    if (!ok) {
      ++failures;
      continue;
    }
    failures = 0;
    near.insert(near.end(), own.begin(), own.end());
    LobuleSite s;
    s.site = p;
    sites_.push_back(s);
  }
  for (LobuleSite& s : sites_) {
    // The vein offset averaged over the stabiliser is fixed by it: on a mirror it lies along
    // the mirror, at a point of higher symmetry it vanishes.
    const double angle = rng.uniform(0.0, 2.0 * std::acos(-1.0));
    const glm::dvec2 offset =
        rng.uniform(0.03, 0.14) * spacing_ * glm::dvec2(std::cos(angle), std::sin(angle));
    glm::dvec2 sum(0.0);
    int count = 0;
    forEachImage(s.site, 1, [&](glm::dvec2 c, const glm::dmat2& r) {
      if (glm::distance(c, s.site) <= kSame) {
        sum += r * offset;
        ++count;
      }
    });
    s.stabilizer = count;
    s.veinOffset = sum / double(count);
    s.tint = float(rng.uniform(-1.0, 1.0));
    s.hue = float(rng.uniform(-1.0, 1.0));
    s.streakPhase = float(rng.uniform());
    s.hash = std::uint32_t(rng.next() >> 32);
  }
}

void LobulePoints::makeImages() {
  const double margin = 3.0 * spacing_;
  const int reach = int(std::ceil(margin)) + 2;
  for (std::uint32_t k = 0; k < sites_.size(); ++k) {
    const std::size_t first = images_.size();
    forEachImage(sites_[k].site, reach, [&](glm::dvec2 c, const glm::dmat2& r) {
      if (distanceToBox(c) > margin) return;
      for (std::size_t m = first; m < images_.size(); ++m)
        if (glm::distance(images_[m].centre, c) <= kSame) return;
      images_.push_back({c, r, k});
    });
  }
}

void LobulePoints::makeBins() {
  binsX_ = std::clamp(int(std::ceil(kBoxMax.x / (spacing_ / 4.0))), 1, 128);
  binsY_ = std::clamp(int(std::ceil(kBoxMax.y / (spacing_ / 4.0))), 1, 74);
  binW_ = kBoxMax.x / binsX_;
  binH_ = kBoxMax.y / binsY_;
  const double halfDiagonal = 0.5 * std::hypot(binW_, binH_);
  binStart_.assign(std::size_t(binsX_ * binsY_) + 1, 0);
  std::vector<std::pair<double, std::uint32_t>> pick;
  for (int by = 0; by < binsY_; ++by)
    for (int bx = 0; bx < binsX_; ++bx) {
      const glm::dvec2 b((bx + 0.5) * binW_, (by + 0.5) * binH_);
      double nearest = 1e300;
      for (const LobuleImage& im : images_)
        nearest = std::min(nearest, glm::distance(im.centre, b));
      // Anywhere in the bin the nearest centre is within nearest + halfDiagonal; a border
      // within borderRange() needs a centre within that plus twice the range.
      const double reachB = nearest + 2.0 * halfDiagonal + 2.0 * borderRange();
      pick.clear();
      for (std::uint32_t m = 0; m < images_.size(); ++m) {
        const double d = glm::distance(images_[m].centre, b);
        if (d <= reachB) pick.push_back({d, m});
      }
      std::sort(pick.begin(), pick.end());
      for (const auto& pm : pick)
        binItems_.push_back(pm.second);
      binStart_[std::size_t(by * binsX_ + bx) + 1] = std::uint32_t(binItems_.size());
    }
}

std::span<const std::uint32_t> LobulePoints::candidates(glm::dvec2 q) const {
  const int bx = std::clamp(int(q.x / binW_), 0, binsX_ - 1);
  const int by = std::clamp(int(q.y / binH_), 0, binsY_ - 1);
  const std::size_t b = std::size_t(by * binsX_ + bx);
  return {binItems_.data() + binStart_[b], binItems_.data() + binStart_[b + 1]};
}

double LobulePoints::lobulesPerPeriod() const {
  double n = 0.0;
  for (const LobuleSite& s : sites_)
    n += 24.0 / s.stabilizer;
  return n;
}

}  // namespace hes::pipeline::texture
