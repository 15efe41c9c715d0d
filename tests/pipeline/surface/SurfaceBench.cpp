// Times extractSurface on liver-sized masks: a synthetic lobed ellipsoid on the ircadb CT grid
// (512x512x119, 0.743x0.743x1.6 mm, about 1.9 million voxels) and, when the shared data is there,
// the real CHAOS MR liver mask (256x256x37) and the ircadb CT liver mask's raw pixels.
// Usage: surface_bench [repetitions] [only]: `only` keeps the masks whose name holds it (for a
// profiler run on one of them).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "SurfaceExtraction.h"
#include "TestShapes.h"

namespace hp = hes::pipeline;
namespace fs = std::filesystem;

namespace {

sg::ref_ptr<hp::LabelVolume> syntheticLiver() {
  hp::VolumeGeometry g;
  g.dims = {512, 512, 119};
  g.spacing = {0.743, 0.743, 1.6};
  const glm::dvec3 c = g.indexToPhysical({230.0, 250.0, 60.0});
  return hes_test::voxelise(g, [&](const glm::dvec3& p) {
    const glm::dvec3 d = (p - c) / glm::dvec3(105.0, 80.0, 58.0);
    // A lobed ellipsoid: bumps make the surface as busy as a liver's.
    const double bumps = 1.0 + 0.08 * std::sin(5.0 * d.x) * std::cos(4.0 * d.y + d.z);
    return glm::dot(d, d) <= bumps * bumps;
  });
}

// The CHAOS mask is an uncompressed MetaImage with the pixels after the header.
sg::ref_ptr<hp::LabelVolume> readChaos(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return nullptr;
  hp::VolumeGeometry g;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string key, eq;
    words >> key >> eq;
    if (key == "DimSize") words >> g.dims.x >> g.dims.y >> g.dims.z;
    if (key == "ElementSpacing") words >> g.spacing.x >> g.spacing.y >> g.spacing.z;
    if (key == "Offset") words >> g.origin.x >> g.origin.y >> g.origin.z;
    if (key == "ElementDataFile") break;
  }
  auto mask = hp::LabelVolume::create(g, std::uint8_t(0));
  in.read(reinterpret_cast<char*>(mask->voxels.data()), std::streamsize(mask->voxels.size()));
  return in ? mask : nullptr;
}

// Not a DICOM reader: the ircadb mask files are 8-bit and end with their 512x512 pixels, which is
// all a timing needs (slice order is the files' numbering).
sg::ref_ptr<hp::LabelVolume> readIrcadbPixels(const fs::path& folder) {
  hp::VolumeGeometry g;
  g.dims = {512, 512, 119};
  g.spacing = {0.743, 0.743, 1.6};
  auto mask = hp::LabelVolume::create(g, std::uint8_t(0));
  const std::size_t slice = 512 * 512;
  for (int k = 0; k < g.dims.z; ++k) {
    std::ifstream in(folder / ("image_" + std::to_string(k)), std::ios::binary | std::ios::ate);
    if (!in || std::size_t(in.tellg()) < slice) return nullptr;
    in.seekg(-std::streamoff(slice), std::ios::end);
    in.read(reinterpret_cast<char*>(mask->voxels.data() + k * slice), std::streamsize(slice));
    if (!in) return nullptr;
  }
  return mask;
}

std::string only;

void bench(const char* name, const hp::LabelVolume& mask, double sigmaMm, int repetitions) {
  if (!only.empty() && std::string(name).find(only) == std::string::npos) return;
  const auto voxels =
      std::count_if(mask.voxels.begin(), mask.voxels.end(), [](std::uint8_t v) { return v != 0; });
  hp::SurfaceOptions options;
  options.smoothingSigmaMm = sigmaMm;
  std::vector<double> ms;
  std::size_t triangles = 0;
  long euler = 0;
  double area = 0.0;
  for (int r = 0; r < repetitions; ++r) {
    const auto start = std::chrono::steady_clock::now();
    auto result = hp::extractSurface(mask, options);
    const auto stop = std::chrono::steady_clock::now();
    ms.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
    if (auto* d = std::get_if<sg::Diagnostic>(&result)) {
      std::printf("%s: %s\n", name, d->format().c_str());
      return;
    }
    const auto& mesh = std::get<sg::ref_ptr<hp::SurfaceMesh>>(result)->mesh;
    triangles = mesh.n_faces();
    area = hes_test::measure(mesh).area;
    euler = long(mesh.n_vertices()) - long(mesh.n_edges()) + long(mesh.n_faces());
  }
  // The first run pays for fresh pages (about 15 us each on the 2-core VM); later runs reuse
  // the heap that the previous mesh gave back.
  const double first = ms.front();
  std::sort(ms.begin(), ms.end());
  const auto& d = mask.geometry.dims;
  std::printf(
      "%-22s %dx%dx%d, %8ld voxels, sigma %.2f mm: %7zu triangles, %8.0f mm2, "
      "euler %3ld, first %6.1f ms, min %6.1f ms, median %6.1f ms\n",
      name, d.x, d.y, d.z, long(voxels), sigmaMm, triangles, area, euler, first, ms.front(),
      ms[ms.size() / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  if (argc > 2) only = argv[2];
  const char* shared = std::getenv("HES_SHARED_DATA");
  const fs::path data = shared ? fs::path(shared) : fs::path(HES_BENCH_SHARED_DATA);
  if (only.empty() || std::string("synthetic CT liver").find(only) != std::string::npos) {
    const auto liver = syntheticLiver();
    for (const double sigma : {0.0, 0.75, 1.5})
      bench("synthetic CT liver", *liver, sigma, repetitions);
  }
  if (const auto chaos = readChaos(data / "chaos-mr-t2spir-1/liver_mask.mha")) {
    for (const double sigma : {0.0, 1.25})
      bench("CHAOS MR liver mask", *chaos, sigma, repetitions);
  }
  if (const auto ircadb = readIrcadbPixels(data / "ircadb-ct-1.17/liver_mask_dicom")) {
    for (const double sigma : {0.0, 0.75, 1.5}) {
      bench("ircadb CT liver mask", *ircadb, sigma, repetitions);
    }
  }
  return 0;
}
