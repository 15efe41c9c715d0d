#include "ThresholdLevelSet.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

#include "DistanceTransform.h"
#include "GaussianSmoothing.h"
#include "MaskOps.h"
#include "ParallelFor.h"

namespace hes::pipeline {
namespace {

using levelset::parallelFor;
using Mask = VoxelBuffer<std::uint8_t>;

std::string seedText(glm::ivec3 s) {
  std::ostringstream out;
  out << "seed (" << s.x << ", " << s.y << ", " << s.z << ")";
  return out.str();
}

// A box of the volume the work is confined to, with its own linear indexing.
struct Region {
  glm::ivec3 begin{0}, dims{0};
  std::size_t count() const { return std::size_t(dims.x) * std::size_t(dims.y) * dims.z; }
  std::size_t index(int i, int j, int k) const {
    return (std::size_t(k) * std::size_t(dims.y) + std::size_t(j)) * std::size_t(dims.x) +
           std::size_t(i);
  }
};

template <class T>
VoxelBuffer<T> crop(const VoxelBuffer<T>& full, const VolumeGeometry& g, const Region& r) {
  VoxelBuffer<T> out(r.count());
  for (int k = 0; k < r.dims.z; ++k)
    for (int j = 0; j < r.dims.y; ++j) {
      const T* src = &full[g.index(r.begin.x, r.begin.y + j, r.begin.z + k)];
      std::copy(src, src + r.dims.x, &out[r.index(0, j, k)]);
    }
  return out;
}

// Signed distance in mm, negative inside: voxel centres on either side of the boundary sit at
// plus and minus half a (smallest) voxel, so the zero level lies between them.
VoxelBuffer<float> signedDistance(const Mask& inside, glm::ivec3 dims, glm::dvec3 spacing,
                                  int threads) {
  VoxelBuffer<float> toOutside = levelset::squaredDistanceTo(inside, dims, spacing, 0, threads);
  VoxelBuffer<float> toInside = levelset::squaredDistanceTo(inside, dims, spacing, 1, threads);
  float half = float(0.5 * std::min({spacing.x, spacing.y, spacing.z}));
  constexpr float kFar = 1e4f;
  VoxelBuffer<float> phi(inside.size());
  parallelFor(phi.size(), threads, [&](std::size_t b, std::size_t e) {
    for (std::size_t p = b; p < e; ++p) {
      float d = inside[p] ? std::sqrt(toOutside[p]) : std::sqrt(toInside[p]);
      d = std::min(std::isfinite(d) ? d - half : kFar, kFar);
      phi[p] = inside[p] ? -d : d;
    }
  });
  return phi;
}

// The level set evolution on a region: phi_t = -a g |grad phi|_upwind + b kappa |grad phi|.
class NarrowBandEvolution {
 public:
  NarrowBandEvolution(VoxelBuffer<float> speed, glm::ivec3 dims, glm::dvec3 spacing,
                      const LevelSetParameters& p)
      : speed_(std::move(speed)), dims_(dims), h_(spacing), p_(p) {
    bandWidth_ = bandWidth(h_);
    dt_ = timeStep(h_, p_);
  }

  // Wide enough that the one-sided and central differences never reach past the band.
  static double bandWidth(glm::dvec3 h) {
    return 2.0 * std::max({h.x, h.y, h.z}) + std::min({h.x, h.y, h.z});
  }
  // The explicit scheme's stability limits: CFL for propagation, diffusion for curvature.
  static double timeStep(glm::dvec3 h, const LevelSetParameters& p) {
    double inv2 = 1.0 / (h.x * h.x) + 1.0 / (h.y * h.y) + 1.0 / (h.z * h.z);
    double inv1 = 1.0 / h.x + 1.0 / h.y + 1.0 / h.z;
    double dt = 1e9;
    if (p.curvatureWeight > 0) dt = std::min(dt, 0.9 / (2.0 * p.curvatureWeight * inv2));
    if (p.propagationWeight > 0) dt = std::min(dt, 0.9 / (p.propagationWeight * inv1));
    return dt;
  }
  // How far (mm) the front can move in maxIterations steps, at most.
  static double reach(glm::dvec3 h, const LevelSetParameters& p) {
    double hmin = std::min({h.x, h.y, h.z});
    return p.maxIterations * timeStep(h, p) *
           (p.propagationWeight + 2.0 * p.curvatureWeight / hmin);
  }

  // False when p.cancelled() stopped it (`inside` is then left as it was).
  bool run(Mask& inside, LevelSetReport& report) {
    int threads = std::max(1, p_.threads);
    for (int it = 0; it < p_.maxIterations;) {
      if (p_.cancelled && p_.cancelled()) return false;
      phi_ = signedDistance(inside, dims_, h_, threads);
      buildBand();
      double rms = 0.0;
      for (int sub = 0; sub < p_.reinitInterval && it < p_.maxIterations; ++sub, ++it) {
        rms = step(threads);
        report.iterations = it + 1;
        if (p_.progress) p_.progress(0.4 + 0.5 * double(it + 1) / double(p_.maxIterations));
        if (p_.cancelled && p_.cancelled()) return false;
        report.lastRmsChange = rms;
        if (rms < p_.maxRmsChange) break;
      }
      for (std::size_t q = 0; q < inside.size(); ++q)
        inside[q] = phi_[q] < 0.0f ? 1 : 0;
      if (rms < p_.maxRmsChange) break;
    }
    return true;
  }

 private:
  void buildBand() {
    band_.clear();
    float w = float(bandWidth_);
    for (int k = 1; k + 1 < dims_.z; ++k)
      for (int j = 1; j + 1 < dims_.y; ++j)
        for (int i = 1; i + 1 < dims_.x; ++i) {
          std::size_t q = index(i, j, k);
          if (std::abs(phi_[q]) < w) band_.push_back(std::uint32_t(q));
        }
    update_.assign(band_.size(), 0.0f);
  }

  std::size_t index(int i, int j, int k) const {
    return (std::size_t(k) * std::size_t(dims_.y) + std::size_t(j)) * std::size_t(dims_.x) +
           std::size_t(i);
  }

  // One explicit step over the band; returns the RMS change (mm) near the front.
  double step(int threads) {
    const std::size_t sx = 1, sy = std::size_t(dims_.x), sz = sy * std::size_t(dims_.y);
    const float ix = float(1.0 / h_.x), iy = float(1.0 / h_.y), iz = float(1.0 / h_.z);
    const float a = float(p_.propagationWeight), b = float(p_.curvatureWeight);
    const float front = float(std::max({h_.x, h_.y, h_.z}));
    const float dt = float(dt_);
    const float* f = phi_.data();
    std::atomic<double> sumSq{0.0};
    std::atomic<std::size_t> nearFront{0};
    parallelFor(band_.size(), threads, [&](std::size_t begin, std::size_t end) {
      double localSq = 0.0;
      std::size_t localN = 0;
      for (std::size_t n = begin; n < end; ++n) {
        std::size_t q = band_[n];
        float c = f[q];
        float xm = (c - f[q - sx]) * ix, xp = (f[q + sx] - c) * ix;
        float ym = (c - f[q - sy]) * iy, yp = (f[q + sy] - c) * iy;
        float zm = (c - f[q - sz]) * iz, zp = (f[q + sz] - c) * iz;
        float g = speed_[q] * a;
        float up;
        if (g > 0) {
          up = std::max(xm, 0.f) * std::max(xm, 0.f) + std::min(xp, 0.f) * std::min(xp, 0.f) +
               std::max(ym, 0.f) * std::max(ym, 0.f) + std::min(yp, 0.f) * std::min(yp, 0.f) +
               std::max(zm, 0.f) * std::max(zm, 0.f) + std::min(zp, 0.f) * std::min(zp, 0.f);
        } else {
          up = std::min(xm, 0.f) * std::min(xm, 0.f) + std::max(xp, 0.f) * std::max(xp, 0.f) +
               std::min(ym, 0.f) * std::min(ym, 0.f) + std::max(yp, 0.f) * std::max(yp, 0.f) +
               std::min(zm, 0.f) * std::min(zm, 0.f) + std::max(zp, 0.f) * std::max(zp, 0.f);
        }
        float change = -g * std::sqrt(up);
        if (b > 0) {
          float px = 0.5f * (xm + xp), py = 0.5f * (ym + yp), pz = 0.5f * (zm + zp);
          float pxx = (xp - xm) * ix, pyy = (yp - ym) * iy, pzz = (zp - zm) * iz;
          float pxy =
              (f[q + sx + sy] - f[q + sx - sy] - f[q - sx + sy] + f[q - sx - sy]) * 0.25f * ix * iy;
          float pxz =
              (f[q + sx + sz] - f[q + sx - sz] - f[q - sx + sz] + f[q - sx - sz]) * 0.25f * ix * iz;
          float pyz =
              (f[q + sy + sz] - f[q + sy - sz] - f[q - sy + sz] + f[q - sy - sz]) * 0.25f * iy * iz;
          float g2 = px * px + py * py + pz * pz;
          float num = pxx * (py * py + pz * pz) + pyy * (px * px + pz * pz) +
                      pzz * (px * px + py * py) -
                      2.f * (px * py * pxy + px * pz * pxz + py * pz * pyz);
          change += b * num / (g2 + 1e-6f);
        }
        update_[n] = dt * change;
        if (std::abs(c) < front) {
          localSq += double(update_[n]) * update_[n];
          ++localN;
        }
      }
      sumSq += localSq;
      nearFront += localN;
    });
    float limit = float(bandWidth_);
    for (std::size_t n = 0; n < band_.size(); ++n) {
      float& v = phi_[band_[n]];
      v = std::clamp(v + update_[n], -limit, limit);
    }
    return nearFront ? std::sqrt(sumSq / double(nearFront.load())) : 0.0;
  }

  VoxelBuffer<float> speed_;
  glm::ivec3 dims_;
  glm::dvec3 h_;
  const LevelSetParameters& p_;
  double bandWidth_ = 0.0, dt_ = 0.0;
  VoxelBuffer<float> phi_, update_;
  std::vector<std::uint32_t> band_;
};

constexpr double kMinSpreadFraction = 0.05;  // of the window's width
constexpr double kNoiseHoleMm3 = 100.0;      // a noise pit, not a vessel or a neighbour

struct Statistics {
  double median = 0.0, spread = 0.0;
};

// Median and 1.4826 x the median absolute deviation (the standard deviation, for a normal
// distribution) of the image over a mask; robust to the few neighbour voxels a core may hold.
std::optional<Statistics> robustStatistics(const VoxelBuffer<float>& image, const Mask& mask) {
  VoxelBuffer<float> values;
  for (std::size_t q = 0; q < mask.size(); ++q)
    if (mask[q]) values.push_back(image[q]);
  if (values.size() < 64) return std::nullopt;
  const auto mid = values.begin() + std::ptrdiff_t(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  Statistics s;
  s.median = *mid;
  for (float& v : values)
    v = std::abs(v - float(s.median));
  std::nth_element(values.begin(), mid, values.end());
  s.spread = 1.4826 * double(*mid);
  return s;
}

// Hounsfield units are calibrated: a CT window is taken as given (the liver's dark lesions and
// fissures lie inside it on purpose). MR signal has no absolute scale and a coil's bias: an MR
// window is an estimate, generous on the dark side where bowel, vessels and the hilum lie.
// Without a modality, an image reaching below -500 is taken to be in Hounsfield units.
bool refinesWindow(const ImageVolume& image, const LevelSetParameters& p) {
  if (p.refineWindow != WindowRefinement::Auto) return p.refineWindow == WindowRefinement::On;
  if (p.lowerSpreads <= 0) return false;
  if (image.modality == "CT") return false;
  if (!image.modality.empty()) return true;
  return *std::min_element(image.voxels.begin(), image.voxels.end()) >= -500.0f;
}

double msSince(std::chrono::steady_clock::time_point& t) {
  auto now = std::chrono::steady_clock::now();
  double ms = std::chrono::duration<double, std::milli>(now - t).count();
  t = now;
  return ms;
}

std::optional<sg::Diagnostic> validate(const ImageVolume& image, const LevelSetParameters& p) {
  const char* file = "levelset";
  if (image.voxels.size() != image.geometry.voxelCount() || image.voxels.empty())
    return sg::Diagnostic::inFile(file, "the image is empty or its voxels do not match its dims");
  if (image.voxels.size() >= (std::size_t(1) << 32))
    return sg::Diagnostic::inFile(file, "the image has 2^32 voxels or more; crop it first");
  if (!(p.lower < p.upper))
    return sg::Diagnostic::inFile(file, "lower threshold must be below upper threshold");
  if (p.seeds.empty()) return sg::Diagnostic::inFile(file, "no seed given");
  for (const auto& s : p.seeds)
    if (!image.geometry.contains(s)) {
      const auto& d = image.geometry.dims;
      std::ostringstream out;
      out << seedText(s) << " lies outside the volume (" << d.x << " x " << d.y << " x " << d.z
          << " voxels)";
      return sg::Diagnostic::inFile(file, out.str());
    }
  if (p.maxIterations < 0 || p.reinitInterval < 1 || p.propagationWeight < 0 ||
      p.curvatureWeight < 0 || p.openingRadiusMm < 0 || p.initialRadiusMm < 0 || p.lowerSpreads < 0)
    return sg::Diagnostic::inFile(file, "negative weight, radius or iteration count");
  if (!(p.neckRatio >= 0.0 && p.neckRatio < 1.0))
    return sg::Diagnostic::inFile(file, "neck ratio must lie in [0, 1)");
  return std::nullopt;
}

}  // namespace

std::variant<sg::ref_ptr<LabelVolume>, sg::Diagnostic> segmentThresholdLevelSet(
    const ImageVolume& image, const LevelSetParameters& p, LevelSetReport* reportOut) {
  if (auto error = validate(image, p)) return *error;
  LevelSetReport report;
  const VolumeGeometry& geo = image.geometry;
  const glm::ivec3 dims = geo.dims;
  const glm::dvec3 h = geo.spacing;
  const int threads = std::max(1, p.threads);
  auto clock = std::chrono::steady_clock::now();

  VoxelBuffer<float> smooth =
      levelset::gaussianSmooth(image.voxels, dims, h, p.smoothingSigmaMm, threads);
  report.smoothingMs = msSince(clock);
  if (p.progress) p.progress(0.15);
  const auto cancelled = [&p] { return p.cancelled && p.cancelled(); };
  const sg::Diagnostic stopped = sg::Diagnostic::inFile("levelset", "cancelled");
  if (cancelled()) return stopped;
  std::size_t seedsInWindow = 0;
  for (const auto& s : p.seeds) {
    float v = smooth[geo.index(s.x, s.y, s.z)];
    if (v >= p.lower && v <= p.upper) {
      ++seedsInWindow;
    } else {
      std::ostringstream out;
      out << seedText(s) << " has intensity " << v << " (smoothed), outside [" << p.lower << ", "
          << p.upper << "]";
      report.warnings.push_back(out.str());
    }
  }
  if (seedsInWindow == 0)
    return sg::Diagnostic::inFile(
        "levelset", "every seed lies outside the intensity window: " + report.warnings.front());

  // The region inside the window connected to the seeds bounds the work.
  Mask grown(smooth.size());
  parallelFor(grown.size(), threads, [&](std::size_t b, std::size_t e) {
    for (std::size_t q = b; q < e; ++q)
      grown[q] = smooth[q] >= p.lower && smooth[q] <= p.upper ? 1 : 0;
  });
  levelset::keepComponentsWithSeeds(grown, dims, p.seeds);
  glm::ivec3 lo = dims, hi(-1);
  for (const auto& s : p.seeds) {
    lo = glm::min(lo, s);
    hi = glm::max(hi, s);
  }
  for (int k = 0; k < dims.z; ++k)
    for (int j = 0; j < dims.y; ++j) {
      const std::uint8_t* row = &grown[geo.index(0, j, k)];
      for (int i = 0; i < dims.x; ++i)
        if (row[i]) {
          lo = glm::min(lo, glm::ivec3(i, j, k));
          hi = glm::max(hi, glm::ivec3(i, j, k));
        }
    }
  double marginMm = p.initialRadiusMm + 2.0 * std::max({h.x, h.y, h.z}) + 2.0;
  glm::ivec3 margin = glm::ivec3(glm::ceil(glm::dvec3(marginMm) / h)) + 2;
  Region roi;
  roi.begin = glm::max(lo - margin, glm::ivec3(0));
  glm::ivec3 end = glm::min(hi + margin + 1, dims);
  roi.dims = end - roi.begin;

  Mask region = crop(grown, geo, roi);
  grown = Mask();
  VoxelBuffer<float> roiSmooth = crop(smooth, geo, roi);
  smooth = VoxelBuffer<float>();
  std::vector<glm::ivec3> roiSeeds;
  for (const auto& s : p.seeds)
    roiSeeds.push_back(s - roi.begin);

  // Opening by the radius: erode, keep the eroded parts near the seeds, dilate back inside the
  // grown region. Cuts the thin bridges through which a window-connected region leaks. Returns
  // the eroded core.
  const auto open = [&](Mask& mask) {
    if (p.openingRadiusMm <= 0) return mask;
    float r2 = float(p.openingRadiusMm * p.openingRadiusMm);
    VoxelBuffer<float> toOutside = levelset::squaredDistanceTo(mask, roi.dims, h, 0, threads);
    Mask core(mask.size());
    for (std::size_t q = 0; q < core.size(); ++q)
      core[q] = toOutside[q] > r2 ? 1 : 0;
    if (p.neckRatio > 0) levelset::splitAtNecks(core, toOutside, roi.dims, p.neckRatio);
    // A seed near the organ's edge is not in the core: start from the deepest voxel nearby.
    std::vector<glm::ivec3> coreSeeds;
    glm::ivec3 reach = glm::ivec3(glm::ceil(glm::dvec3(2.0 * p.openingRadiusMm) / h));
    for (const auto& s : roiSeeds) {
      float best = -1.0f;
      glm::ivec3 at = s;
      glm::ivec3 a = glm::max(s - reach, glm::ivec3(0)), b = glm::min(s + reach, roi.dims - 1);
      for (int k = a.z; k <= b.z; ++k)
        for (int j = a.y; j <= b.y; ++j)
          for (int i = a.x; i <= b.x; ++i) {
            float d = toOutside[roi.index(i, j, k)];
            if (core[roi.index(i, j, k)] && d > best) {
              best = d;
              at = {i, j, k};
            }
          }
      if (best > 0) coreSeeds.push_back(at);
    }
    levelset::keepComponentsWithSeeds(core, roi.dims, coreSeeds);
    VoxelBuffer<float> toCore = levelset::squaredDistanceTo(core, roi.dims, h, 1, threads);
    for (std::size_t q = 0; q < mask.size(); ++q)
      mask[q] = mask[q] && toCore[q] <= r2 * 1.0001f ? 1 : 0;
    return core;
  };
  // The organ's own statistics refine the lower threshold (see refinesWindow): voxels of the
  // window region darker than the core's median by lowerSpreads robust spreads leave it, and a
  // second opening cuts what still bridges to neighbours through them. The speed below keeps
  // the given window, so the evolution takes back the organ's own dark rim.
  bool opened = false;
  if (refinesWindow(image, p)) {
    Mask first = region;
    const Mask core = open(first);
    if (auto stats = robustStatistics(roiSmooth, core)) {
      // A noiseless image has no spread: the floor keeps the organ's own rim in the window.
      const double spread = std::max(stats->spread, kMinSpreadFraction * (p.upper - p.lower));
      report.organMedian = stats->median;
      report.organSpread = spread;
      report.refinedLower = std::max(p.lower, stats->median - p.lowerSpreads * spread);
      const float bound = float(report.refinedLower);
      for (std::size_t q = 0; q < region.size(); ++q)
        region[q] = region[q] && roiSmooth[q] >= bound ? 1 : 0;
      // Noise dips below the bound inside the organ; as holes they would erode the core away.
      // Only small ones: filling a large cavity can close a ring of neighbours onto the organ.
      levelset::fillSmallHoles(region, roi.dims,
                               std::size_t(std::ceil(kNoiseHoleMm3 / (h.x * h.y * h.z))));
    } else {
      region = std::move(first);
      opened = true;
    }
  }
  if (!opened) open(region);
  // Spheres around the seeds, so that every seed starts inside the front.
  std::vector<glm::ivec3> sphereVoxels;
  {
    glm::ivec3 reach = glm::ivec3(glm::floor(glm::dvec3(p.initialRadiusMm) / h));
    for (const auto& s : roiSeeds)
      for (int dk = -reach.z; dk <= reach.z; ++dk)
        for (int dj = -reach.y; dj <= reach.y; ++dj)
          for (int di = -reach.x; di <= reach.x; ++di) {
            glm::dvec3 mm = glm::dvec3(di, dj, dk) * h;
            glm::ivec3 v = s + glm::ivec3(di, dj, dk);
            if (glm::dot(mm, mm) > p.initialRadiusMm * p.initialRadiusMm ||
                glm::any(glm::lessThan(v, glm::ivec3(0))) ||
                glm::any(glm::greaterThanEqual(v, roi.dims)))
              continue;
            region[roi.index(v.x, v.y, v.z)] = 1;
            sphereVoxels.push_back(v);
          }
  }
  report.initialVoxels = levelset::keepComponentsWithSeeds(region, roi.dims, sphereVoxels);

  // The front moves a bounded distance: confine the evolution to the initial front's box.
  {
    glm::ivec3 a = roi.dims, b(-1);
    for (int k = 0; k < roi.dims.z; ++k)
      for (int j = 0; j < roi.dims.y; ++j)
        for (int i = 0; i < roi.dims.x; ++i)
          if (region[roi.index(i, j, k)]) {
            a = glm::min(a, glm::ivec3(i, j, k));
            b = glm::max(b, glm::ivec3(i, j, k));
          }
    double mm = NarrowBandEvolution::reach(h, p) + NarrowBandEvolution::bandWidth(h);
    glm::ivec3 pad = glm::ivec3(glm::ceil(glm::dvec3(mm) / h)) + 2;
    Region box;
    box.begin = glm::max(a - pad, glm::ivec3(0));
    box.dims = glm::min(b + pad + 1, roi.dims) - box.begin;
    VolumeGeometry roiGrid;
    roiGrid.dims = roi.dims;
    region = crop(region, roiGrid, box);
    roiSmooth = crop(roiSmooth, roiGrid, box);
    std::vector<glm::ivec3> kept;
    for (const auto& v : sphereVoxels) {
      glm::ivec3 w = v - box.begin;
      if (glm::all(glm::greaterThanEqual(w, glm::ivec3(0))) && glm::all(glm::lessThan(w, box.dims)))
        kept.push_back(w);
    }
    sphereVoxels = std::move(kept);
    roi.begin += box.begin;
    roi.dims = box.dims;
  }
  VoxelBuffer<float> speed(region.size());
  float ramp = float(std::max(1e-6, p.rampFraction * (p.upper - p.lower)));
  for (std::size_t q = 0; q < speed.size(); ++q) {
    float v = roiSmooth[q];
    speed[q] = std::clamp(std::min(v - float(p.lower), float(p.upper) - v) / ramp, -1.0f, 1.0f);
  }
  roiSmooth = VoxelBuffer<float>();
  report.initialFrontMs = msSince(clock);
  if (p.progress) p.progress(0.4);
  if (cancelled()) return stopped;
  NarrowBandEvolution evolution(std::move(speed), roi.dims, h, p);
  if (!evolution.run(region, report)) return stopped;

  report.evolutionMs = msSince(clock);
  if (p.progress) p.progress(0.9);
  levelset::keepComponentsWithSeeds(region, roi.dims, sphereVoxels);
  if (p.fillHoles) {
    levelset::fillHoles3d(region, roi.dims);
    levelset::fillHolesPerSlice(region, roi.dims);
  }
  auto out = LabelVolume::create(geo, std::uint8_t(0));
  std::size_t count = 0;
  for (int k = 0; k < roi.dims.z; ++k)
    for (int j = 0; j < roi.dims.y; ++j)
      for (int i = 0; i < roi.dims.x; ++i) {
        std::uint8_t v = region[roi.index(i, j, k)];
        out->at(roi.begin.x + i, roi.begin.y + j, roi.begin.z + k) = v;
        count += v;
      }
  report.finalVoxels = count;
  report.finishMs = msSince(clock);
  if (reportOut) *reportOut = std::move(report);
  return out;
}

}  // namespace hes::pipeline
