// Times 25 rounds of the smooth stage's algorithm on the real liver meshes: the CHAOS MR mask
// (about 85,000 triangles) and the ircadb CT mask read through the dicom stage's reader (about
// 390,000), both by marching cubes of the binary mask as the pipeline's surface stage makes them.
// Prints `key: value` lines. Usage: smooth_bench [repetitions [chaos|ct [default]]]; "default"
// times only the default options.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "DicomSeriesReader.h"
#include "MeshSmoothing.h"
#include "SurfaceExtraction.h"
#include "pipeline/io/MetaImage.h"

namespace hp = hes::pipeline;
namespace fs = std::filesystem;

namespace {

sg::ref_ptr<hp::LabelVolume> readChaos(const fs::path& file) {
  auto read = hp::readLabelVolume(file);
  if (auto* d = std::get_if<sg::Diagnostic>(&read)) {
    std::printf("chaos_error: %s\n", d->format().c_str());
    return nullptr;
  }
  return std::get<sg::ref_ptr<hp::LabelVolume>>(read);
}

sg::ref_ptr<hp::LabelVolume> readIrcadb(const fs::path& folder) {
  auto read = hp::readDicomSeries(folder);
  if (!read.ok()) {
    std::printf("ct_error: %s\n", read.error ? read.error->format().c_str() : "no volume");
    return nullptr;
  }
  auto mask = hp::LabelVolume::create(read.volume->geometry, std::uint8_t(0));
  for (std::size_t i = 0; i < mask->voxels.size(); ++i)
    mask->voxels[i] = read.volume->voxels[i] > 0.0f ? 1 : 0;
  return mask;
}

void bench(const char* key, const hp::LabelVolume& mask, const hp::SmoothingOptions& options,
           int repetitions) {
  auto extracted = hp::extractSurface(mask, {});
  if (auto* d = std::get_if<sg::Diagnostic>(&extracted)) {
    std::printf("%s_error: %s\n", key, d->format().c_str());
    return;
  }
  const auto& original = std::get<sg::ref_ptr<hp::SurfaceMesh>>(extracted)->mesh;
  std::vector<double> ms, cpu;
  hp::SmoothingReport report;
  std::size_t violations = 0;
  for (int r = 0; r < repetitions; ++r) {
    hp::TriMesh mesh = original;
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpuStart = std::clock();
    auto result = hp::MeshSmoothing(options).run(mesh);
    const std::clock_t cpuStop = std::clock();
    const auto stop = std::chrono::steady_clock::now();
    if (auto* d = std::get_if<sg::Diagnostic>(&result)) {
      std::printf("%s_error: %s\n", key, d->format().c_str());
      return;
    }
    report = std::get<hp::SmoothingReport>(result);
    violations = hp::smooth::DelaunayFlips::countViolations(mesh);
    ms.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
    cpu.push_back(1000.0 * double(cpuStop - cpuStart) / CLOCKS_PER_SEC);
  }
  std::sort(ms.begin(), ms.end());
  std::sort(cpu.begin(), cpu.end());
  std::printf("%s_triangles: %zu\n", key, original.n_faces());
  std::printf("%s_rounds: %d\n", key, report.rounds);
  std::printf("%s_ms_min: %.1f\n", key, ms.front());
  std::printf("%s_ms_median: %.1f\n", key, ms[ms.size() / 2]);
  // Both threads' time: on a machine shared with other work the wall time says less.
  std::printf("%s_cpu_ms_min: %.1f\n", key, cpu.front());
  std::printf("%s_flips: %zu\n", key, report.flips);
  // Edges still not Delaunay at the end: flips the guards refused (or flips turned off).
  std::printf("%s_non_delaunay_edges_after: %zu\n", key, violations);
  std::printf("%s_volume_before_ml: %.2f\n", key, report.volumeBeforeMl());
  std::printf("%s_volume_after_ml: %.2f\n", key, report.volumeAfterMl());
  std::printf("%s_volume_change_percent: %.2f\n", key, report.volumeChangePercent());
  std::printf("%s_min_angle_deg: %.2f -> %.2f\n", key, report.before.minAngleDeg,
              report.after.minAngleDeg);
  std::printf("%s_mean_min_angle_deg: %.2f -> %.2f\n", key, report.before.meanMinAngleDeg,
              report.after.meanMinAngleDeg);
}

void benchAll(const std::string& name, const hp::LabelVolume& mask, int repetitions,
              bool defaultOnly) {
  hp::SmoothingOptions laplacian;
  bench((name + "_laplacian").c_str(), mask, laplacian, repetitions);
  if (defaultOnly) return;
  hp::SmoothingOptions cotangent;
  cotangent.weights = hp::smooth::LaplacianWeights::Cotangent;
  bench((name + "_cotangent").c_str(), mask, cotangent, repetitions);
  hp::SmoothingOptions taubin;
  taubin.method = hp::SmoothingMethod::Taubin;
  bench((name + "_taubin").c_str(), mask, taubin, repetitions);
  hp::SmoothingOptions noFlips;
  noFlips.delaunayFlips = false;
  bench((name + "_noflips").c_str(), mask, noFlips, repetitions);
  hp::SmoothingOptions full;
  full.relaxation = 1.0;
  bench((name + "_relaxation1").c_str(), mask, full, repetitions);
}

}  // namespace

int main(int argc, char** argv) {
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const char* shared = std::getenv("HES_SHARED_DATA");
  const fs::path data = shared ? fs::path(shared) : fs::path(HES_BENCH_SHARED_DATA);
  const std::string only = argc > 2 ? argv[2] : "";
  const bool defaultOnly = argc > 3 && std::string(argv[3]) == "default";
  if (only.empty() || only == "chaos") {
    if (const auto chaos = readChaos(data / "chaos-mr-t2spir-1/liver_mask.mha"))
      benchAll("chaos", *chaos, repetitions, defaultOnly);
  }
  if (only.empty() || only == "ct") {
    if (const auto ct = readIrcadb(data / "ircadb-ct-1.17/liver_mask_dicom"))
      benchAll("ct", *ct, repetitions, defaultOnly);
  }
  return 0;
}
