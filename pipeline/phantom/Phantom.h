#pragma once

#include <cstdint>
#include <filesystem>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

#include "pipeline/volume/Volume.h"
#include "sg/core/ref_ptr.h"
#include "sg/io/Diagnostic.h"

namespace hes::pipeline {

// A synthetic abdominal T2-weighted MR case: the bundled default input of the pipeline.
struct PhantomOptions {
  std::uint32_t seed = 1;
  glm::ivec3 dims{192, 192, 40};
  glm::dvec3 spacing{1.5, 1.5, 6.0};  // mm
  double noiseSigma = 12.0;           // Rician noise, in intensity units
  double biasStrength = 0.15;         // peak relative amplitude of the multiplicative bias field
};

struct Phantom {
  sg::ref_ptr<ImageVolume> image;  // whole numbers in the uint16 range, as the DICOM stores them
  sg::ref_ptr<LabelVolume> truth;  // the liver, the vessels inside it included, 0/1
  std::vector<glm::ivec3> seeds;   // three voxels inside the liver, well apart, inside the window
  // The 2nd and 98th percentile of the image inside the true liver (linear interpolation between
  // order statistics, as numpy's default), rounded to 0.1 as the shared cases' case.json hold.
  double lower = 0.0;
  double upper = 0.0;
  std::uint32_t seed = 0;
};

// Deterministic for given options: the same options give the same voxels on any platform (own
// PRNG and normal sampler). Dims are clamped to at least 16 x 16 x 4. The anatomy is laid out
// for the default 288 x 288 x 240 mm field of view; on much coarser or smaller grids fewer than
// three seeds may be found.
Phantom generatePhantom(const PhantomOptions& options = {});

// Writes OUTDIR/dicom/IM0001.dcm... (an MR Image Storage series, one file per slice, UIDs
// derived from the seed), OUTDIR/liver_mask.mha and OUTDIR/case.json with the keys of the shared
// cases. Two calls with the same phantom write byte-identical files. Slices of an earlier
// phantom in OUTDIR/dicom are replaced; any other file there is an error. nullopt on success.
std::optional<sg::Diagnostic> writePhantomCase(const Phantom& phantom,
                                               const std::filesystem::path& outDir);

}  // namespace hes::pipeline
