// pipeline_peer_bench [CASE_DIR | phantom]... [--itk-max-iterations N]
//                     [--itk-rms R] [--itk-stopping-value MM] [--surface-runs N]
//
// HES's threshold level set against ITK's, and HES's surface extraction against VTK's flying
// edges, in one process on the same inputs (issue 3, "Peers"). Prints figures and whether the
// targets are met; asserts nothing about speed. Exit 1 when a case cannot be read or a side
// fails, 2 on bad arguments.
#include <itkMultiThreaderBase.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "PeerBench.h"
#include "Phantom.h"
#include "VtkFlyingEdges.h"
#include "hes_test/TestEnvironment.h"

namespace fs = std::filesystem;
using hes_peers::PeerFigures;

namespace {

constexpr const char* kUsage =
    "usage: pipeline_peer_bench [CASE_DIR | phantom]... [--itk-max-iterations N] "
    "[--itk-rms R] [--itk-stopping-value MM] [--surface-runs N]\n"
    "  default cases: SHARED/chaos-mr-t2spir-1, SHARED/ircadb-ct-1.17 and a generated phantom\n";

bool parsePositive(const char* text, int& value) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v <= 0 || v > 1000000) return false;
  value = int(v);
  return true;
}

bool parseNonNegative(const char* text, double& value) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v) || v < 0.0) return false;
  value = v;
  return true;
}

// The bundled default case, written by the code hes-make-phantom runs.
bool writePhantom(const fs::path& dir) {
  const auto phantom = hes::pipeline::generatePhantom();
  if (auto error = hes::pipeline::writePhantomCase(phantom, dir)) {
    std::fprintf(stderr, "pipeline_peer_bench: phantom: %s\n", error->format().c_str());
    return false;
  }
  return true;
}

void printTables(const std::vector<PeerFigures>& all, const hes_peers::PeerBenchOptions& o) {
  char marching[64] = "over the whole image";
  if (o.itk.stoppingValue > 0)
    std::snprintf(marching, sizeof marching, "stopped at %g mm", o.itk.stoppingValue);
  std::printf(
      "\nThreshold level set, default HES parameters. ITK: initial distance %g mm, curvature %g, "
      "propagation %g, RMS %g, at most %d iterations, fast marching %s\n(its example's values: "
      "5 mm, 1, 1, 0.02, 1200, the whole image).\n"
      "ITK ms = fast marching (FM ms) + level set. ratio = ITK ms / HES ms.\n",
      o.itk.initialDistance, o.itk.curvatureScaling, o.itk.propagationScaling, o.itk.maxRmsError,
      o.itk.maxIterations, marching);
  std::printf("%-20s %9s %8s %10s %8s %8s %9s %9s %8s\n", "case", "HES ms", "HES Dice", "ITK ms",
              "ITK Dice", "ratio", "FM ms", "ITK iter", "ITK RMS");
  for (const auto& f : all) {
    std::printf("%-20s %9.0f %8.4f %10.0f %8.4f %8.1f %9.0f %9d %8.4f%s\n", f.name.c_str(), f.hesMs,
                f.hesDice, f.itkMs, f.itkDice, f.hesMs > 0 ? f.itkMs / f.hesMs : 0.0,
                f.itkFastMarchingMs, f.itkIterations, f.itkRms,
                f.itkIterations >= o.itk.maxIterations ? " (cap)" : "");
  }
  std::printf(
      "\nSurface of the truth mask, binary, iso 0.5, no smoothing; median of %d runs. "
      "ratio = VTK ms / HES ms.\n",
      o.surfaceRuns);
  std::printf("%-20s %9s %9s %8s %12s %12s\n", "case", "HES ms", "VTK ms", "ratio", "HES tris",
              "VTK tris");
  for (const auto& f : all) {
    std::printf("%-20s %9.1f %9.1f %8.2f %12zu %12zu\n", f.name.c_str(), f.hesSurfaceMs,
                f.vtkSurfaceMs, f.hesSurfaceMs > 0 ? f.vtkSurfaceMs / f.hesSurfaceMs : 0.0,
                f.hesTriangles, f.vtkTriangles);
  }
}

void printTargets(const std::vector<PeerFigures>& all) {
  // No case run meets nothing.
  std::string levelSetMisses = all.empty() ? " (no case)" : "";
  std::string surfaceMisses = levelSetMisses;
  for (const auto& f : all) {
    const bool ok = f.error.empty();
    if (!ok || f.itkMs < 10.0 * f.hesMs || f.hesDice < f.itkDice) levelSetMisses += " " + f.name;
    if (!ok || f.hesSurfaceMs > f.vtkSurfaceMs) surfaceMisses += " " + f.name;
  }
  std::printf("\ntarget: HES level set >= 10x faster than ITK at equal or better Dice: %s\n",
              levelSetMisses.empty() ? "met" : "NOT met");
  if (!levelSetMisses.empty()) std::printf("  missed on:%s\n", levelSetMisses.c_str());
  std::printf("target: HES surface no slower than VTK's flying edges: %s\n",
              surfaceMisses.empty() ? "met" : "NOT met");
  if (!surfaceMisses.empty()) std::printf("  missed on:%s\n", surfaceMisses.c_str());
  // A run that stops at once compares HES with ITK's initial front, not with its segmentation.
  for (const auto& f : all) {
    if (f.error.empty() && f.itkIterations <= 1) {
      std::printf(
          "note: on %s ITK stopped after %d iteration (RMS change %.4f): its Dice is the "
          "initial front's; try --itk-rms\n",
          f.name.c_str(), f.itkIterations, f.itkRms);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  hes_peers::PeerBenchOptions options;
  std::vector<std::string> cases;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--itk-max-iterations" && a + 1 < argc) {
      if (!parsePositive(argv[++a], options.itk.maxIterations)) {
        std::fprintf(stderr, "pipeline_peer_bench: --itk-max-iterations wants a positive number\n");
        return 2;
      }
    } else if (arg == "--itk-stopping-value" && a + 1 < argc) {
      if (!parseNonNegative(argv[++a], options.itk.stoppingValue)) {
        std::fprintf(stderr, "pipeline_peer_bench: --itk-stopping-value wants a distance in mm\n");
        return 2;
      }
    } else if (arg == "--itk-rms" && a + 1 < argc) {
      if (!parseNonNegative(argv[++a], options.itk.maxRmsError)) {
        std::fprintf(stderr, "pipeline_peer_bench: --itk-rms wants a number >= 0\n");
        return 2;
      }
    } else if (arg == "--surface-runs" && a + 1 < argc) {
      if (!parsePositive(argv[++a], options.surfaceRuns)) {
        std::fprintf(stderr, "pipeline_peer_bench: --surface-runs wants a positive number\n");
        return 2;
      }
    } else if (!arg.empty() && arg[0] != '-') {
      cases.push_back(arg);
    } else {
      std::fputs(kUsage, stderr);
      return 2;
    }
  }
  if (cases.empty()) {
    cases = {(hes_test::sharedData() / "chaos-mr-t2spir-1").string(),
             (hes_test::sharedData() / "ircadb-ct-1.17").string(), "phantom"};
  }
  std::printf("ITK %s threads: %u; HES level set threads: %d\n", ITK_VERSION_STRING,
              itk::MultiThreaderBase::GetGlobalDefaultNumberOfThreads(),
              hes::pipeline::LevelSetParameters{}.threads);
  std::printf("%s\n", hes_peers::vtkThreading().c_str());

  hes_test::TempDir temp;
  std::vector<PeerFigures> all;
  bool failed = false;
  for (const auto& name : cases) {
    fs::path dir = name;
    if (name == "phantom") {
      dir = temp / "phantom";
      if (!writePhantom(dir)) return 1;
    }
    std::string error;
    auto c = hes_test_levelset::loadSharedCase(dir, error);
    if (!c) {
      std::fprintf(stderr, "pipeline_peer_bench: %s: %s\n", dir.string().c_str(), error.c_str());
      failed = true;
      continue;
    }
    const std::string label =
        dir.filename().empty() ? dir.parent_path().filename().string() : dir.filename().string();
    std::printf("%s: %d x %d x %d, window [%g, %g] ...\n", label.c_str(), c->image->geometry.dims.x,
                c->image->geometry.dims.y, c->image->geometry.dims.z, c->parameters.lower,
                c->parameters.upper);
    std::fflush(stdout);
    all.push_back(hes_peers::benchCase(label, *c, options));
    if (!all.back().error.empty()) {
      std::fprintf(stderr, "pipeline_peer_bench: %s: %s\n", label.c_str(),
                   all.back().error.c_str());
      failed = true;
    }
  }
  printTables(all, options);
  printTargets(all);
  return failed ? 1 : 0;
}
