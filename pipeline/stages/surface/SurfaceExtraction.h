#pragma once

#include <variant>

#include "pipeline/mesh/SurfaceMesh.h"
#include "pipeline/volume/Volume.h"
#include "sg/core/ref_ptr.h"
#include "sg/io/Diagnostic.h"

namespace hes::pipeline {

// For true area and volume, smooth by about one voxel (sigma = the mean spacing) and follow the
// 0.47 level: spheres and tori of 5 to 20 voxels then come within 1.2% of their analytic area and
// volume (tests/pipeline/surface). Unsmoothed, a binary mask's terraces overstate the area by 8%.
struct SurfaceOptions {
  // Gaussian smoothing of the mask before extraction, in millimetres; 0 extracts the binary mask
  // as it is (every vertex at the iso fraction of its voxel edge, a terraced surface).
  double smoothingSigmaMm = 0.0;
  // The level of the (smoothed) mask, 0 outside and 1 inside, that the surface follows; in (0, 1).
  double isoValue = 0.5;
};

// The surface of the mask's non-zero voxels by marching cubes, in patient millimetres (through the
// mask's VolumeGeometry): closed even where the mask touches the grid's border, a 2-manifold
// (every edge between exactly two triangles), triangles facing outward. An empty mask, a bad
// grid or options out of range give a Diagnostic.
std::variant<sg::ref_ptr<SurfaceMesh>, sg::Diagnostic> extractSurface(
    const LabelVolume& mask, const SurfaceOptions& options);

}  // namespace hes::pipeline
