#include "PeerBench.h"

#include <algorithm>
#include <chrono>
#include <variant>
#include <vector>

#include "SurfaceExtraction.h"
#include "ThresholdLevelSet.h"
#include "VtkFlyingEdges.h"

using namespace hes::pipeline;

namespace hes_peers {

namespace {

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void appendError(PeerFigures& f, const std::string& message) {
  f.error += (f.error.empty() ? "" : "; ") + message;
}

void benchLevelSets(const hes_test_levelset::SharedCase& c, const PeerBenchOptions& options,
                    PeerFigures& f) {
  LevelSetReport report;
  const auto start = std::chrono::steady_clock::now();
  auto hes = segmentThresholdLevelSet(*c.image, c.parameters, &report);
  f.hesMs = msSince(start);
  if (auto* d = std::get_if<sg::Diagnostic>(&hes)) {
    appendError(f, "HES level set: " + d->format());
  } else {
    f.hesDice = hes_test_levelset::dice(*std::get<sg::ref_ptr<LabelVolume>>(hes), *c.truth);
    f.hesIterations = report.iterations;
  }

  const ItkLevelSetResult itk = runItkThresholdLevelSet(
      *c.image, c.parameters.seeds, c.parameters.lower, c.parameters.upper, options.itk);
  if (!itk.mask) {
    appendError(f, "ITK level set: " + itk.error);
    return;
  }
  f.itkFastMarchingMs = itk.fastMarchingMs;
  f.itkMs = itk.fastMarchingMs + itk.levelSetMs;
  f.itkDice = hes_test_levelset::dice(*itk.mask, *c.truth);
  f.itkIterations = itk.iterations;
  f.itkRms = itk.rmsChange;
}

// Both on the truth mask, binary, at the 0.5 level: the same surface up to vertex order.
void benchSurfaces(const hes_test_levelset::SharedCase& c, const PeerBenchOptions& options,
                   PeerFigures& f) {
  SurfaceOptions surface;
  surface.smoothingSigmaMm = 0.0;
  surface.isoValue = 0.5;
  std::vector<double> hesMs, vtkMs;
  for (int run = 0; run < std::max(1, options.surfaceRuns); ++run) {
    const auto start = std::chrono::steady_clock::now();
    auto mesh = extractSurface(*c.truth, surface);
    hesMs.push_back(msSince(start));
    if (auto* d = std::get_if<sg::Diagnostic>(&mesh)) {
      appendError(f, "HES surface: " + d->format());
      return;
    }
    f.hesTriangles = std::get<sg::ref_ptr<SurfaceMesh>>(mesh)->mesh.n_faces();

    const VtkSurfaceResult vtk = runVtkFlyingEdges(*c.truth, surface.isoValue);
    vtkMs.push_back(vtk.ms);
    f.vtkTriangles = vtk.triangles;
  }
  f.hesSurfaceMs = median(hesMs);
  f.vtkSurfaceMs = median(vtkMs);
}

}  // namespace

PeerFigures benchCase(const std::string& name, const hes_test_levelset::SharedCase& c,
                      const PeerBenchOptions& options) {
  PeerFigures f;
  f.name = name;
  benchLevelSets(c, options, f);
  benchSurfaces(c, options, f);
  return f;
}

}  // namespace hes_peers
