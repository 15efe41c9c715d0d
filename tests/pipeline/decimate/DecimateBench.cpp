// Times EdgeCollapseDecimation on real liver surfaces against OpenMesh's own Decimater
// (DecimaterT with ModQuadricT and ModNormalFlippingT) on the same input. Prints `key: value`.
// Inputs: marching cubes of the CHAOS MR liver mask (about 85,000 triangles) and, when the
// shared data has it, of the ircadb CT liver mask (about 390,000).
// Usage: decimate_bench [repetitions] [chaos|ircadb|both] [hes-only]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "DecimateTestMeshes.h"
#include "DicomSeriesReader.h"
#include "EdgeCollapseDecimation.h"
#include "SurfaceExtraction.h"

#ifdef HES_HAVE_OPENMESH_TOOLS
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#endif

namespace hp = hes::pipeline;
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The ircadb mask is a DICOM series of 0/255.
sg::ref_ptr<hp::SurfaceMesh> ircadbSurface(const fs::path& folder) {
  if (!fs::exists(folder)) return nullptr;
  auto read = hp::readDicomSeries(folder);
  if (!read.ok()) return nullptr;
  auto mask = hp::LabelVolume::create(read.volume->geometry, std::uint8_t(0));
  for (std::size_t i = 0; i < mask->voxels.size(); ++i)
    mask->voxels[i] = read.volume->voxels[i] > 0.5f ? 1 : 0;
  auto result = hp::extractSurface(*mask, {});
  if (auto* mesh = std::get_if<sg::ref_ptr<hp::SurfaceMesh>>(&result)) return *mesh;
  return nullptr;
}

// Median ms of HES's decimator; prints the result's figures once.
double benchHes(const std::string& key, const hp::TriMesh& input, hp::DecimationMethod method,
                std::size_t target, int repetitions) {
  std::vector<double> ms;
  hp::DecimationReport report;
  for (int r = 0; r < repetitions; ++r) {
    hp::TriMesh mesh = input;
    hp::DecimationOptions options;
    options.method = method;
    options.targetTriangles = target;
    const auto start = Clock::now();
    auto result = hp::EdgeCollapseDecimation(options).run(mesh);
    ms.push_back(msSince(start));
    if (auto* d = std::get_if<sg::Diagnostic>(&result)) {
      std::printf("%s_error: %s\n", key.c_str(), d->format().c_str());
      return -1.0;
    }
    report = std::get<hp::DecimationReport>(result);
  }
  std::printf("%s_ms: %.1f\n", key.c_str(), median(ms));
  std::printf("%s_triangles: %zu\n", key.c_str(), report.trianglesOut);
  std::printf("%s_rejected_collapses: %zu\n", key.c_str(), report.rejectedCollapses);
  std::printf("%s_volume_change_percent: %.3f\n", key.c_str(), report.volumeChangePercent());
  return median(ms);
}

#ifdef HES_HAVE_OPENMESH_TOOLS
double benchOpenMesh(const std::string& key, const hp::TriMesh& input, std::size_t target,
                     int repetitions) {
  using Decimater = OpenMesh::Decimater::DecimaterT<hp::TriMesh>;
  std::vector<double> ms;
  std::size_t faces = 0;
  for (int r = 0; r < repetitions; ++r) {
    hp::TriMesh mesh = input;
    const auto start = Clock::now();
    {
      // The normal-flipping module works on face normals; computing them is part of its cost.
      mesh.request_face_normals();
      mesh.update_face_normals();
      Decimater decimater(mesh);
      OpenMesh::Decimater::ModQuadricT<hp::TriMesh>::Handle quadric;
      OpenMesh::Decimater::ModNormalFlippingT<hp::TriMesh>::Handle flipping;
      decimater.add(quadric);
      decimater.add(flipping);
      decimater.module(quadric).unset_max_err();
      decimater.initialize();
      decimater.decimate_to_faces(0, target);
    }
    mesh.garbage_collection();
    ms.push_back(msSince(start));
    faces = mesh.n_faces();
  }
  std::printf("%s_ms: %.1f\n", key.c_str(), median(ms));
  std::printf("%s_triangles: %zu\n", key.c_str(), faces);
  return median(ms);
}
#endif

void benchCase(const std::string& name, const hp::TriMesh& input, int repetitions,
               bool withOpenMesh) {
  std::printf("%s_input_triangles: %zu\n", name.c_str(), input.n_faces());
  double hesQuadric12k = -1.0;
  for (std::size_t target : {std::size_t(12000), std::size_t(750)}) {
    for (auto method : {hp::DecimationMethod::EdgeLength, hp::DecimationMethod::Quadric}) {
      std::string key = name + "_" + hp::toString(method) + "_" + std::to_string(target);
      std::replace(key.begin(), key.end(), '-', '_');
      const double ms = benchHes(key, input, method, target, repetitions);
      if (method == hp::DecimationMethod::Quadric && target == 12000) hesQuadric12k = ms;
    }
  }
  if (!withOpenMesh) return;
#ifdef HES_HAVE_OPENMESH_TOOLS
  const double om = benchOpenMesh(name + "_openmesh_decimater_12000", input, 12000, repetitions);
  if (om > 0 && hesQuadric12k > 0)
    std::printf("%s_quadric_12000_hes_over_openmesh: %.2f\n", name.c_str(), hesQuadric12k / om);
#else
  std::printf("%s_openmesh_decimater: not built (OpenMeshTools not found)\n", name.c_str());
#endif
}

}  // namespace

int main(int argc, char** argv) {
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const fs::path data =
      std::getenv("HES_SHARED_DATA") ? std::getenv("HES_SHARED_DATA") : HES_BENCH_SHARED_DATA;
  const std::string only = argc > 2 ? argv[2] : "both";
  const bool withOpenMesh = !(argc > 3 && std::string(argv[3]) == "hes-only");
  std::printf("repetitions: %d\n", repetitions);
  if (only != "ircadb") {
    if (auto chaos = hes_test::marchingCubesOfMask(data / "chaos-mr-t2spir-1/liver_mask.mha", 0.0))
      benchCase("chaos", chaos->mesh, repetitions, withOpenMesh);
    else
      std::printf("chaos: skipped (no %s)\n", (data / "chaos-mr-t2spir-1").c_str());
  }
  if (only != "chaos") {
    if (auto ct = ircadbSurface(data / "ircadb-ct-1.17/liver_mask_dicom"))
      benchCase("ircadb", ct->mesh, std::max(1, repetitions / 2), withOpenMesh);
    else
      std::printf("ircadb: skipped (no %s)\n", (data / "ircadb-ct-1.17").c_str());
  }
  return 0;
}
