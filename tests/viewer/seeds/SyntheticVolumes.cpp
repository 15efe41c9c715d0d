#include "SyntheticVolumes.h"

namespace hes_test {

sg::ref_ptr<hes::pipeline::ImageVolume> seedTestVolume(glm::ivec3 dims, glm::dvec3 spacing,
                                                       glm::dmat3 direction) {
  hes::pipeline::VolumeGeometry g;
  g.dims = dims;
  g.spacing = spacing;
  g.direction = direction;
  g.origin = glm::dvec3(-10.0, 20.0, 5.0);
  auto volume = hes::pipeline::ImageVolume::create(g, 10.0f);
  const glm::dvec3 centre = 0.5 * glm::dvec3(dims - 1);
  const glm::dvec3 radii = 0.4 * glm::dvec3(dims);
  for (int k = 0; k < dims.z; ++k)
    for (int j = 0; j < dims.y; ++j)
      for (int i = 0; i < dims.x; ++i) {
        const glm::dvec3 d = (glm::dvec3(i, j, k) - centre) / radii;
        const double r2 = glm::dot(d, d);
        if (r2 < 0.08)
          volume->at(i, j, k) = 400.0f;
        else if (r2 < 1.0)
          volume->at(i, j, k) = 200.0f + float((20 * i) / std::max(dims.x - 1, 1));
      }
  return volume;
}

}  // namespace hes_test
