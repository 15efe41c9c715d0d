// The anatomy is a set of implicit shapes in patient coordinates (LPS, mm, origin at the centre
// of the field of view): each shape gives an approximate signed distance, negative inside.
#include <algorithm>
#include <array>
#include <cmath>

#include "Phantom.h"
#include "PhantomRandom.h"

namespace hes::pipeline {

namespace {

using glm::dvec3;

double ellipsoid(const dvec3& p, const dvec3& centre, const dvec3& radii) {
  const double r = std::min({radii.x, radii.y, radii.z});
  return (glm::length((p - centre) / radii) - 1.0) * r;
}

// Polynomial smooth minimum: blends two shapes over a band of width k (mm).
double smoothMin(double a, double b, double k) {
  const double h = std::clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
  return b + (a - b) * h - k * h * (1.0 - h);
}

double smoothMax(double a, double b, double k) {
  return -smoothMin(-a, -b, k);
}

double capsule(const dvec3& p, const dvec3& a, const dvec3& b, double radius) {
  const dvec3 ab = b - a;
  const double t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
  return glm::length(p - (a + t * ab)) - radius;
}

// A vertical (cranio-caudal) elliptic cylinder.
double cylinderZ(const dvec3& p, double cx, double cy, double rx, double ry) {
  const double r = std::min(rx, ry);
  return (std::hypot((p.x - cx) / rx, (p.y - cy) / ry) - 1.0) * r;
}

// x: patient left, y: posterior, z: superior (LPS). The liver lies on the patient's right.
double liverDistance(const dvec3& p) {
  const double right = ellipsoid(p, {-62, 8, -5}, {56, 70, 66});
  const double medial = ellipsoid(p, {-22, -12, 12}, {42, 48, 38});
  const double left = ellipsoid(p, {30, -30, 22}, {64, 30, 16});
  double d = smoothMin(smoothMin(right, medial, 18.0), left, 14.0);
  // The visceral underside: flat, facing down, forward and to the left.
  const dvec3 n = glm::normalize(dvec3(0.25, -0.35, -1.0));
  d = smoothMax(d, glm::dot(p - dvec3(-40, 0, -36), n), 6.0);
  // The domed top stays; the umbilical notch in front of the medial part is cut out.
  d = smoothMax(d, -ellipsoid(p, {-8, -58, -4}, {10, 22, 40}), 3.0);
  // The bare area behind is pressed flat by the inferior vena cava.
  d = smoothMax(d, -cylinderZ(p, -20, 48, 14, 14), 3.0);
  return d;
}

struct Vessel {
  dvec3 a, b;
  double radius;
};

// Portal and hepatic veins: dark tubes, most of each inside the liver.
const std::array<Vessel, 6> kVessels = {{
    {{-25, 15, -28}, {-60, 8, -8}, 6.0},
    {{-60, 8, -8}, {-88, 20, 5}, 4.0},
    {{-60, 8, -8}, {-70, -15, 20}, 3.5},
    {{-25, 15, -28}, {10, -20, 20}, 3.5},
    {{-22, 40, 30}, {-75, 10, 40}, 4.0},
    {{-22, 40, 30}, {-35, -25, 38}, 3.0},
}};

double vesselDistance(const dvec3& p) {
  double d = 1e9;
  for (const Vessel& v : kVessels)
    d = std::min(d, capsule(p, v.a, v.b, v.radius));
  return d;
}

// T2-weighted intensities of each tissue.
constexpr double kAir = 0.0;
constexpr double kFat = 650.0;
constexpr double kMuscle = 140.0;
constexpr double kSoftTissue = 190.0;
constexpr double kLiver = 300.0;
constexpr double kVessel = 110.0;
constexpr double kSpleen = 305.0;
constexpr double kKidney = 310.0;
constexpr double kStomach = 285.0;
constexpr double kBowel = 270.0;
constexpr double kBone = 90.0;
constexpr double kFlowVoid = 40.0;

// Everything but the liver, the first shape containing p wins.
double background(const dvec3& p) {
  const double body = cylinderZ(p, 0, 5, 135, 100);
  if (body > 0) return kAir;
  if (body > -14) return kFat;
  if (body > -22) return kMuscle;
  if (cylinderZ(p, 0, 68, 16, 16) < 0) return kBone;                   // vertebrae
  if (cylinderZ(p, 14, 48, 11, 11) < 0) return kFlowVoid;              // aorta
  if (cylinderZ(p, -20, 48, 12, 12) < 0) return kFlowVoid;             // IVC
  if (ellipsoid(p, {88, 30, 18}, {26, 44, 40}) < 0) return kSpleen;    // spleen
  if (ellipsoid(p, {-58, 52, -66}, {26, 22, 45}) < 0) return kKidney;  // right kidney
  if (ellipsoid(p, {62, 50, -62}, {24, 20, 42}) < 0) return kKidney;   // left kidney
  if (ellipsoid(p, {42, -18, -6}, {40, 30, 34}) < 0) return kStomach;  // stomach
  if (ellipsoid(p, {-34, -28, -80}, {42, 30, 22}) < 0) return kBowel;  // colon
  if (ellipsoid(p, {10, -35, -100}, {60, 35, 30}) < 0) return kBowel;  // small bowel
  if (p.y > 80 && std::abs(p.x) > 20) return kMuscle;                  // back muscles
  return kSoftTissue;
}

bool isViscus(double tissue) {
  return tissue == kSpleen || tissue == kKidney || tissue == kStomach || tissue == kBowel;
}

// Organs touch the liver across a plane of fat (the peritoneal reflections, Morison's pouch),
// a few millimetres thick: the only boundary the image shows between tissues of equal signal.
constexpr double kFatPlaneMm = 3.0;

// The noiseless signal at p: the liver (vessels inside it) blended into its surroundings over a
// millimetre, as partial volume does.
double tissueSignal(const dvec3& p) {
  const double d = liverDistance(p);
  double outside = background(p);
  if (d > -1.0 && d < kFatPlaneMm && isViscus(outside)) outside = kFat;
  double liver = kLiver;
  if (d < 2.0) {
    const double vw = std::clamp(0.5 - vesselDistance(p) / 1.5, 0.0, 1.0);
    liver = vw * kVessel + (1.0 - vw) * kLiver;
  }
  const double w = std::clamp(0.5 - d / 1.5, 0.0, 1.0);
  return w > 0.0 ? w * liver + (1.0 - w) * outside : outside;
}

// A slow multiplicative field: a second-order polynomial in the normalised coordinates, strongest
// from the patient's right to left as a surface coil's falloff.
double bias(const dvec3& u, double strength) {
  const double v =
      0.75 * u.x + 0.25 * u.y + 0.2 * u.z + 0.15 * u.x * u.y - 0.2 * u.y * u.y + 0.1 * u.x * u.z;
  return 1.0 + strength * std::clamp(v, -1.0, 1.0);
}

double percentile(std::vector<float> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double pos = p / 100.0 * double(values.size() - 1);
  const std::size_t lo = std::size_t(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (pos - double(lo)) * (values[hi] - values[lo]);
}

double roundTenth(double v) {
  return std::round(v * 10.0) / 10.0;
}

}  // namespace

Phantom generatePhantom(const PhantomOptions& options) {
  VolumeGeometry g;
  g.dims = glm::max(options.dims, glm::ivec3(16, 16, 4));
  g.spacing = options.spacing;
  g.origin = -0.5 * g.spacing * dvec3(g.dims - 1);
  Phantom out;
  out.seed = options.seed;
  out.image = ImageVolume::create(g);
  out.image->modality = "MR";
  out.truth = LabelVolume::create(g);
  std::vector<float> liverValues;
  std::vector<double> liverDist(g.voxelCount());
  phantom::PhantomRandom random(phantom::mix64(0x48455350ull ^ options.seed));
  const dvec3 half = 0.5 * g.spacing * dvec3(g.dims);
  for (int k = 0; k < g.dims.z; ++k) {
    for (int j = 0; j < g.dims.y; ++j) {
      for (int i = 0; i < g.dims.x; ++i) {
        const dvec3 p = g.indexToPhysical(dvec3(i, j, k));
        const double d = liverDistance(p);
        // A slice integrates the signal across its thickness: sampled at three depths.
        double signal = 0.0;
        for (double t : {-1.0 / 3.0, 0.0, 1.0 / 3.0})
          signal += tissueSignal(p + dvec3(g.direction[2]) * (t * g.spacing.z)) / 3.0;
        signal *= bias(p / half, options.biasStrength);
        // Rician: the magnitude of a complex signal with Gaussian noise in both channels.
        const double re = signal + options.noiseSigma * random.normal();
        const double im = options.noiseSigma * random.normal();
        const double value = std::clamp(std::round(std::hypot(re, im)), 0.0, 65535.0);
        const std::size_t index = g.index(i, j, k);
        out.image->voxels[index] = float(value);
        liverDist[index] = d;
        if (d < 0.0) {
          out.truth->voxels[index] = 1;
          liverValues.push_back(float(value));
        }
      }
    }
  }
  out.lower = roundTenth(percentile(liverValues, 2.0));
  out.upper = roundTenth(percentile(liverValues, 98.0));

  // Seeds: the voxel nearest each target, deep in the liver, off the vessels, inside the window.
  const std::array<dvec3, 3> targets = {dvec3(-80, 20, -20), dvec3(-35, -15, 10),
                                        dvec3(-65, -5, 35)};

  for (const dvec3& target : targets) {
    const glm::ivec3 c(glm::round(g.physicalToIndex(target)));
    glm::ivec3 best(-1);
    double bestDist = 1e18;
    const int reach = 12;
    for (int dk = -reach / 4; dk <= reach / 4; ++dk) {
      for (int dj = -reach; dj <= reach; ++dj) {
        for (int di = -reach; di <= reach; ++di) {
          const glm::ivec3 q = c + glm::ivec3(di, dj, dk);
          if (!g.contains(q)) continue;
          const std::size_t index = g.index(q.x, q.y, q.z);
          const dvec3 p = g.indexToPhysical(dvec3(q));
          const double v = out.image->voxels[index];
          if (liverDist[index] > -8.0 || vesselDistance(p) < 4.0) continue;
          if (v < out.lower || v > out.upper) continue;
          const double dist = glm::length(p - target);
          if (dist < bestDist) {
            bestDist = dist;
            best = q;
          }
        }
      }
    }
    if (best.x >= 0) out.seeds.push_back(best);
  }
  return out;
}

}  // namespace hes::pipeline
