#include "LiverMeshes.h"

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include "EdgeCollapseDecimation.h"
#include "SurfaceExtraction.h"
#include "TriangleRelaxation.h"
#include "pipeline/io/MetaImage.h"

namespace hes_test {
namespace {

hes::pipeline::TriMesh decimated(const hes::pipeline::TriMesh& source, std::size_t faces) {
  hes::pipeline::TriMesh mesh = source;
  OpenMesh::Decimater::DecimaterT<hes::pipeline::TriMesh> decimater(mesh);
  // Quadric: shortest-edge-first from the raw marching-cubes mesh leaves a coarser fit (1.4 mm
  // mean distance against 0.6 mm) and worse triangles here.
  OpenMesh::Decimater::ModQuadricT<hes::pipeline::TriMesh>::Handle quadric;
  decimater.add(quadric);
  decimater.initialize();
  decimater.decimate_to_faces(0, faces);
  mesh.garbage_collection();
  return mesh;
}

// As the pipeline's decimate stage: edge-length decimation, relaxed when `rounds` > 0 (the LPM:
// each of its triangles carries an equilateral texture tile).
std::optional<hes::pipeline::TriMesh> stageDecimated(const hes::pipeline::TriMesh& source,
                                                     std::size_t faces, int rounds) {
  hes::pipeline::TriMesh mesh = source;
  hes::pipeline::DecimationOptions options;
  options.targetTriangles = faces;
  if (!std::holds_alternative<hes::pipeline::DecimationReport>(
          hes::pipeline::EdgeCollapseDecimation(options).run(mesh)))
    return std::nullopt;
  if (rounds == 0) return mesh;
  hes::pipeline::RelaxationOptions relax;
  relax.rounds = rounds;
  if (!std::holds_alternative<hes::pipeline::RelaxationReport>(
          hes::pipeline::TriangleRelaxation(relax).run(mesh, source)))
    return std::nullopt;
  return mesh;
}

}  // namespace

std::optional<std::pair<hes::pipeline::TriMesh, hes::pipeline::TriMesh>> liverMeshes(
    const std::filesystem::path& mask, std::size_t fine, std::size_t coarse, LpmPath path) {
  if (!std::filesystem::exists(mask)) return std::nullopt;
  auto read = hes::pipeline::readLabelVolume(mask);
  if (!std::holds_alternative<sg::ref_ptr<hes::pipeline::LabelVolume>>(read)) return std::nullopt;
  const auto& volume = *std::get<sg::ref_ptr<hes::pipeline::LabelVolume>>(read);
  hes::pipeline::SurfaceOptions options;
  const auto& s = volume.geometry.spacing;
  options.smoothingSigmaMm = (s.x + s.y + s.z) / 3.0;
  options.isoValue = 0.47;
  auto surface = hes::pipeline::extractSurface(volume, options);
  if (!std::holds_alternative<sg::ref_ptr<hes::pipeline::SurfaceMesh>>(surface))
    return std::nullopt;
  const auto& full = std::get<sg::ref_ptr<hes::pipeline::SurfaceMesh>>(surface)->mesh;
  if (path == LpmPath::Quadric) {
    hes::pipeline::TriMesh hpm = decimated(full, fine);
    hes::pipeline::TriMesh lpm = decimated(hpm, coarse);
    return std::make_pair(std::move(hpm), std::move(lpm));
  }
  // As pipeline/presets/paper.json's decimate_hpm and decimate_lpm (relax 8).
  auto hpm = stageDecimated(full, fine + fine % 2, 0);
  auto lpm = stageDecimated(full, coarse + coarse % 2, 8);
  if (!hpm || !lpm) return std::nullopt;
  return std::make_pair(std::move(*hpm), std::move(*lpm));
}

}  // namespace hes_test
