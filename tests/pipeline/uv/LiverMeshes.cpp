#include "LiverMeshes.h"

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include "SurfaceExtraction.h"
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

}  // namespace

std::optional<std::pair<hes::pipeline::TriMesh, hes::pipeline::TriMesh>> liverMeshes(
    const std::filesystem::path& mask, std::size_t fine, std::size_t coarse) {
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
  hes::pipeline::TriMesh hpm = decimated(full, fine);
  return std::make_pair(hpm, decimated(hpm, coarse));
}

}  // namespace hes_test
