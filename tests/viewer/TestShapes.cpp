#include "TestShapes.h"

#include <cmath>
#include <numbers>

namespace hes_test {

sg::ref_ptr<sg::Geometry> makeSphere(double radius, int slices, int stacks) {
  auto g = sg::Geometry::create();
  g->name = "sphere";
  g->texCoords.resize(1);
  for (int j = 0; j <= stacks; ++j) {
    const double theta = std::numbers::pi * j / stacks;
    for (int i = 0; i <= slices; ++i) {
      const double phi = 2.0 * std::numbers::pi * i / slices;
      const glm::dvec3 n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                         std::cos(theta));
      g->vertices.emplace_back(n * radius);
      g->normals.emplace_back(n);
      g->texCoords[0].emplace_back(float(i) / slices, float(j) / stacks);
    }
  }
  std::vector<std::uint32_t> indices;
  const auto at = [slices](int i, int j) { return std::uint32_t(j * (slices + 1) + i); };
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      indices.insert(indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      indices.insert(indices.end(), {at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  }
  g->primitives.push_back(sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, indices));
  g->dirty();
  return g;
}

sg::ref_ptr<sg::Geometry> makeSquare(double half) {
  auto g = sg::Geometry::create();
  g->name = "square";
  const float h = float(half);
  g->vertices = {{-h, 0, -h}, {h, 0, -h}, {h, 0, h}, {-h, 0, h}};
  g->normals.assign(4, glm::vec3(0, -1, 0));
  g->texCoords = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  // Quads: not in OpenGL 3.3 core, so this also checks the split into triangles.
  g->primitives.push_back(sg::PrimitiveSet::arrays(sg::PrimitiveMode::Quads, 0, 4));
  g->dirty();
  return g;
}

sg::ref_ptr<sg::Image> makeChecker(int size, int cells) {
  auto image = sg::Image::create(size, size, 3, sg::PixelType::UInt8);
  const int cell = size / cells;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const std::uint8_t v = ((x / cell + y / cell) % 2) ? 255 : 0;
      auto* p = image->pixel<std::uint8_t>(x, y);
      p[0] = p[1] = p[2] = v;
    }
  }
  return image;
}

}  // namespace hes_test
