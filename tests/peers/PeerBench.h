#pragma once

// One case of the peer benchmark: HES against ITK (threshold level set) and VTK (surface), in
// one process on the same inputs.

#include <cstddef>
#include <string>

#include "ItkThresholdLevelSet.h"
#include "SharedCase.h"

namespace hes_peers {

struct PeerBenchOptions {
  ItkLevelSetOptions itk;
  int surfaceRuns = 3;  // the surface figures are medians of this many runs
};

struct PeerFigures {
  std::string name;
  std::string error;  // a failure of either side; the figures of that side are then zero
  double hesMs = 0.0, hesDice = 0.0;
  int hesIterations = 0;
  double itkMs = 0.0, itkDice = 0.0;  // fast marching + level set
  double itkFastMarchingMs = 0.0;
  int itkIterations = 0;
  double itkRms = 0.0;
  double hesSurfaceMs = 0.0, vtkSurfaceMs = 0.0;
  std::size_t hesTriangles = 0, vtkTriangles = 0;
};

PeerFigures benchCase(const std::string& name, const hes_test_levelset::SharedCase& c,
                      const PeerBenchOptions& options);

}  // namespace hes_peers
