// Smoothing and decimation against the ITK filters the paper used, on the same mesh in the same
// run: HES's smooth stage against SmoothingQuadEdgeMeshFilter (25 rounds, uniform weights,
// relaxation 0.5, Delaunay-conforming flips after every round), HES's edge-length decimation
// against SquaredEdgeLengthDecimationQuadEdgeMeshFilter (to 12,000 triangles).
//
//   mesh_peer_bench [MASK.mha] [--runs N] [--rounds N] [--no-itk-smoothing]
//     (default: the CHAOS expert mask's surface, 25 rounds; ITK's Delaunay-conforming filter is
//     so slow on 84,000 triangles that fewer rounds are the practical way to time it)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "EdgeCollapseDecimation.h"
#include "ItkMeshPeers.h"
#include "MeshSmoothing.h"
#include "SurfaceExtraction.h"
#include "pipeline/io/MetaImage.h"
#include "pipeline/mesh/SurfaceDistance.h"

namespace hp = hes::pipeline;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

int main(int argc, char** argv) {
  std::string maskFile = std::string(HES_PEER_SHARED_DATA) + "/chaos-mr-t2spir-1/liver_mask.mha";
  int runs = 3;
  int rounds = 25;
  bool itkSmoothing = true;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--runs" && i + 1 < argc) {
      runs = std::max(1, std::atoi(argv[++i]));
    } else if (arg == "--no-itk-smoothing") {
      itkSmoothing = false;  // for timing the decimations alone
    } else if (arg == "--rounds" && i + 1 < argc) {
      rounds = std::max(1, std::atoi(argv[++i]));
    } else {
      maskFile = arg;
    }
  }
  auto read = hp::readLabelVolume(maskFile);
  if (auto* error = std::get_if<sg::Diagnostic>(&read)) {
    std::fprintf(stderr, "mesh_peer_bench: %s\n", error->format().c_str());
    return 1;
  }
  auto extracted = hp::extractSurface(*std::get<sg::ref_ptr<hp::LabelVolume>>(read), {});
  if (auto* error = std::get_if<sg::Diagnostic>(&extracted)) {
    std::fprintf(stderr, "mesh_peer_bench: %s\n", error->format().c_str());
    return 1;
  }
  const hp::TriMesh input = std::get<sg::ref_ptr<hp::SurfaceMesh>>(extracted)->mesh;
  std::printf("input: %s, marching cubes: %zu triangles, %.1f ml\n", maskFile.c_str(),
              std::size_t(input.n_faces()), hp::enclosedVolumeMl(input));
  std::fflush(stdout);

  hp::SmoothingOptions smoothing;  // uniform, relaxation 0.5, flips
  smoothing.rounds = rounds;
  std::vector<double> hesSmooth, itkSmooth;
  double hesSmoothMl = 0, itkSmoothMl = 0;
  hp::TriMesh smoothed;
  for (int r = 0; r < runs; ++r) {
    hp::TriMesh mesh = input;
    const auto start = std::chrono::steady_clock::now();
    auto done = hp::MeshSmoothing(smoothing).run(mesh);
    hesSmooth.push_back(msSince(start));
    if (auto* error = std::get_if<sg::Diagnostic>(&done)) {
      std::fprintf(stderr, "HES smoothing: %s\n", error->format().c_str());
      return 1;
    }
    hesSmoothMl = hp::enclosedVolumeMl(mesh);
    smoothed = mesh;
    if (!itkSmoothing) continue;
    const auto itk =
        hes_peers::runItkSmoothing(input, unsigned(smoothing.rounds), smoothing.relaxation, true);
    if (!itk.error.empty()) {
      std::fprintf(stderr, "ITK smoothing: %s\n", itk.error.c_str());
      return 1;
    }
    itkSmooth.push_back(itk.ms);
    itkSmoothMl = itk.volumeMl;
  }

  hp::DecimationOptions decimation;  // edge-length, 12,000
  std::vector<double> hesDecimate, itkDecimate;
  std::size_t hesFaces = 0, itkFaces = 0;
  for (int r = 0; r < runs; ++r) {
    hp::TriMesh mesh = smoothed;
    const auto start = std::chrono::steady_clock::now();
    auto done = hp::EdgeCollapseDecimation(decimation).run(mesh);
    hesDecimate.push_back(msSince(start));
    if (auto* error = std::get_if<sg::Diagnostic>(&done)) {
      std::fprintf(stderr, "HES decimation: %s\n", error->format().c_str());
      return 1;
    }
    hesFaces = std::get<hp::DecimationReport>(done).trianglesOut;
    const auto itk = hes_peers::runItkSquaredEdgeDecimation(smoothed, decimation.targetTriangles);
    if (!itk.error.empty()) {
      std::fprintf(stderr, "ITK decimation: %s\n", itk.error.c_str());
      return 1;
    }
    itkDecimate.push_back(itk.ms);
    itkFaces = itk.faces;
  }

  const double smoothRatio = median(itkSmooth) / median(hesSmooth);
  const double decimateRatio = median(itkDecimate) / median(hesDecimate);
  std::printf("\nMedian of %d runs, ms; ratio = ITK / HES.\n", runs);
  std::printf("%-44s %10s %10s %8s\n", "step", "HES ms", "ITK ms", "ratio");
  std::printf("%-44s %10.1f %10.1f %8.1f   volume HES %.1f ml, ITK %.1f ml\n",
              ("smoothing, " + std::to_string(rounds) + " rounds with Delaunay flips").c_str(),
              median(hesSmooth), median(itkSmooth), smoothRatio, hesSmoothMl, itkSmoothMl);
  std::printf("%-44s %10.1f %10.1f %8.1f   triangles HES %zu, ITK %zu\n",
              "squared-edge-length decimation to 12,000", median(hesDecimate), median(itkDecimate),
              decimateRatio, hesFaces, itkFaces);
  std::printf("target: smoothing >= 10x faster than ITK: %s; decimation >= 10x faster: %s\n",
              smoothRatio >= 10 ? "met" : "NOT met", decimateRatio >= 10 ? "met" : "NOT met");
  return 0;
}
