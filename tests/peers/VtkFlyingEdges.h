#pragma once

// VTK's vtkFlyingEdges3D on a HES mask, for the surface peer benchmark.

#include <cstddef>
#include <string>

#include "pipeline/volume/Volume.h"

namespace hes_peers {

struct VtkSurfaceResult {
  double ms = 0.0;  // the filter's Update alone, not the copy into vtkImageData
  std::size_t triangles = 0;
  std::size_t points = 0;
};

// The mask (0/1) as vtkImageData with its spacing and origin (VTK 9.1's filters ignore a
// direction matrix, so the grid stays axis-aligned), contoured at `isoValue` without normals,
// gradients or scalars, which HES's extractSurface does not compute either.
// "VTK 9.1.0, SMP backend Sequential, 1 threads": what runs vtkFlyingEdges3D's passes
// (VtkThreading.cpp).
std::string vtkThreading();

VtkSurfaceResult runVtkFlyingEdges(const hes::pipeline::LabelVolume& mask, double isoValue);

}  // namespace hes_peers
