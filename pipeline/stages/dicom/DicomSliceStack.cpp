#include "DicomSliceStack.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace hes::pipeline::dicom {

namespace {

// Two positions closer than this along the normal are the same slice.
constexpr double kDuplicateMm = 1e-3;
// A step this many times the median means slices are missing.
constexpr double kGapFactor = 1.5;
// Steps further than this fraction from the median are refused; smaller unevenness (scanners
// round positions) gets a warning from kWarnFraction on.
constexpr double kIrregularFraction = 0.1;
constexpr double kWarnFraction = 0.02;
// Unit vectors and orthogonality of ImageOrientationPatient, and agreement between slices.
constexpr double kOrientationTolerance = 1e-2;
constexpr double kSameOrientation = 1e-3;

std::string mm(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string vec(const glm::dvec3& v) {
  return mm(v.x) + "\\" + mm(v.y) + "\\" + mm(v.z);
}

// Position along the normal, with the file it came from: "12.5 mm (image_7)".
std::string at(double d, const std::string& name) {
  return mm(d) + " mm (" + name + ")";
}

}  // namespace

std::variant<SliceStack, sg::Diagnostic> stackSlices(const std::string& folder,
                                                     const std::vector<SlicePlacement>& slices) {
  auto fail = [&folder](std::string message) { return sg::Diagnostic::inFile(folder, message); };
  auto warn = [&folder](std::string message) { return sg::Diagnostic::inFile(folder, message); };
  if (slices.empty()) return fail("no slices");
  SliceStack out;
  const std::size_t n = slices.size();
  const SlicePlacement& first = slices.front();

  glm::dvec3 row(1, 0, 0), col(0, 1, 0);
  if (first.orientation) {
    row = (*first.orientation)[0];
    col = (*first.orientation)[1];
    const double lr = glm::length(row), lc = glm::length(col);
    if (std::abs(lr - 1) > kOrientationTolerance || std::abs(lc - 1) > kOrientationTolerance ||
        std::abs(glm::dot(row, col)) > kOrientationTolerance) {
      return fail("ImageOrientationPatient of " + first.name + " (" + vec(row) + "\\" + vec(col) +
                  ") is not two orthogonal unit vectors");
    }
    row /= lr;
    col /= lc;
  } else if (n > 1) {
    return fail(first.name + " has no ImageOrientationPatient: the slices cannot be ordered");
  } else {
    out.warnings.push_back(warn("no ImageOrientationPatient: an axial slice is assumed"));
  }
  const glm::dvec3 normal = glm::normalize(glm::cross(row, col));

  for (std::size_t i = 1; i < n; ++i) {
    const auto& o = slices[i].orientation;
    if (!o) return fail(slices[i].name + " has no ImageOrientationPatient");
    const glm::dvec3 r = (*o)[0] / std::max(glm::length((*o)[0]), 1e-12);
    const glm::dvec3 c = (*o)[1] / std::max(glm::length((*o)[1]), 1e-12);
    if (glm::length(r - row) > kSameOrientation || glm::length(c - col) > kSameOrientation) {
      return fail("mixed orientations: " + first.name + " has ImageOrientationPatient " + vec(row) +
                  "\\" + vec(col) + ", " + slices[i].name + " has " + vec(r) + "\\" + vec(c));
    }
  }

  // PixelSpacing is (row spacing, column spacing): the step between rows runs along j.
  glm::dvec2 pixel(1.0);
  if (first.pixelSpacing) {
    pixel = *first.pixelSpacing;
    if (!(pixel.x > 0) || !(pixel.y > 0)) {
      return fail("PixelSpacing of " + first.name + " (" + mm(pixel.x) + "\\" + mm(pixel.y) +
                  ") is not positive");
    }
  } else {
    out.warnings.push_back(warn("no PixelSpacing in " + first.name + ": 1 mm is assumed"));
  }
  for (std::size_t i = 1; i < n; ++i) {
    const glm::dvec2 p = slices[i].pixelSpacing.value_or(glm::dvec2(1.0));
    if (std::abs(p.x - pixel.x) > 1e-4 * pixel.x || std::abs(p.y - pixel.y) > 1e-4 * pixel.y) {
      return fail("mixed pixel spacings: " + first.name + " has PixelSpacing " + mm(pixel.x) +
                  "\\" + mm(pixel.y) + ", " + slices[i].name + " has " + mm(p.x) + "\\" + mm(p.y));
    }
  }

  VolumeGeometry& g = out.geometry;
  g.dims.z = int(n);
  g.direction = glm::dmat3(row, col, normal);
  g.spacing = glm::dvec3(pixel.y, pixel.x, 1.0);

  if (n == 1) {
    out.order = {0};
    if (first.position) {
      g.origin = *first.position;
    } else {
      out.warnings.push_back(warn("no ImagePositionPatient: the slice is placed at the origin"));
    }
    g.spacing.z = first.sliceThickness.value_or(1.0);
    return out;
  }

  std::vector<double> along(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!slices[i].position) {
      return fail(slices[i].name + " has no ImagePositionPatient: the slices cannot be ordered");
    }
    along[i] = glm::dot(*slices[i].position, normal);
  }
  out.order.resize(n);
  std::iota(out.order.begin(), out.order.end(), std::size_t(0));
  std::stable_sort(out.order.begin(), out.order.end(), [&](std::size_t a, std::size_t b) {
    return along[a] < along[b] || (along[a] == along[b] && slices[a].name < slices[b].name);
  });
  auto d = [&](std::size_t k) { return along[out.order[k]]; };
  auto name = [&](std::size_t k) -> const std::string& { return slices[out.order[k]].name; };

  std::size_t duplicates = 0, firstDuplicate = 0;
  std::vector<double> steps(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    steps[k] = d(k + 1) - d(k);
    if (steps[k] < kDuplicateMm && duplicates++ == 0) firstDuplicate = k;
  }
  if (duplicates > 0) {
    const std::size_t k = firstDuplicate;
    std::string message = "duplicate slice positions: " + name(k) + " and " + name(k + 1) +
                          " both lie at " + mm(d(k)) + " mm along the slice normal";
    if (duplicates > 1) {
      message += " (" + std::to_string(duplicates) +
                 " duplicates in all: several echoes, phases or copies in one series?)";
    }
    return fail(message);
  }

  // The lower median: with two steps, one of them doubled by a missing slice, it is the regular
  // one.
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + (sorted.size() - 1) / 2, sorted.end());
  const double median = sorted[(sorted.size() - 1) / 2];

  std::size_t gaps = 0, irregular = 0, firstGap = 0, firstIrregular = 0;
  double worst = 0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double deviation = std::abs(steps[k] - median);
    if (steps[k] > kGapFactor * median) {
      if (gaps++ == 0) firstGap = k;
    } else if (deviation > kIrregularFraction * median) {
      if (irregular++ == 0) firstIrregular = k;
    }
    worst = std::max(worst, deviation);
  }
  if (gaps > 0) {
    const std::size_t k = firstGap;
    const long missing = std::lround(steps[k] / median) - 1;
    std::string message = "missing slices: no slice between " + at(d(k), name(k)) + " and " +
                          at(d(k + 1), name(k + 1)) + " along the slice normal, a step of " +
                          mm(steps[k]) + " mm where the series spacing is " + mm(median) +
                          " mm (about " + std::to_string(std::max(missing, 1L)) +
                          " slice(s) missing)";
    if (gaps > 1) message += "; " + std::to_string(gaps - 1) + " more gap(s)";
    return fail(message);
  }
  if (irregular > 0) {
    const std::size_t k = firstIrregular;
    return fail("irregular slice spacing: the step from " + at(d(k), name(k)) + " to " +
                at(d(k + 1), name(k + 1)) + " along the slice normal is " + mm(steps[k]) +
                " mm where the median step is " + mm(median) + " mm");
  }
  if (worst > kWarnFraction * median) {
    out.warnings.push_back(warn("slice steps vary by up to " + mm(worst) + " mm around " +
                                mm(median) + " mm; the volume uses their mean"));
  }
  // The mean step over the whole stack puts the last slice where its own header says, which
  // the median of positions rounded by the scanner would not.
  g.spacing.z = (d(n - 1) - d(0)) / double(n - 1);
  g.origin = *slices[out.order[0]].position;

  double shift = 0;
  for (std::size_t k = 1; k < n; ++k) {
    const glm::dvec3 offset = *slices[out.order[k]].position - g.origin;
    shift = std::max(shift, glm::length(offset - glm::dot(offset, normal) * normal));
  }
  if (shift > 0.5 * std::min(g.spacing.x, g.spacing.y)) {
    out.warnings.push_back(
        warn("the slices are shifted in-plane by up to " + mm(shift) +
             " mm against the slice normal (a gantry tilt?); the volume's grid ignores it"));
  }
  return out;
}

}  // namespace hes::pipeline::dicom
