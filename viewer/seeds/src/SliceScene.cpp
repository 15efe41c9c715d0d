#include "seeds/SliceScene.h"

#include <algorithm>
#include <cmath>

namespace hes::seeds {

glm::vec4 seedColour(std::size_t n) {
  static constexpr glm::vec4 kColours[] = {
      {1.0f, 0.95f, 0.1f, 1.0f}, {0.1f, 0.9f, 1.0f, 1.0f}, {1.0f, 0.3f, 1.0f, 1.0f}};
  return kColours[n % 3];
}

SliceScene::SliceScene(const pipeline::VolumeGeometry& geometry)
    : geometry_(geometry), root_(sg::Group::create()) {
  root_->name = "seed picking slices";
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 corner((c & 1) ? geometry.dims.x - 0.5 : -0.5,
                            (c & 2) ? geometry.dims.y - 0.5 : -0.5,
                            (c & 4) ? geometry.dims.z - 0.5 : -0.5);
    bound_.expandBy(geometry.indexToPhysical(corner));
  }
  for (SliceAxis axis : kSliceAxes) {
    const int a = int(axis);
    orientations_[a] = SliceOrientation::of(geometry, axis);
    const SliceOrientation& o = orientations_[a];
    images_[a] =
        sg::Image::create(std::max(o.size.x, 1), std::max(o.size.y, 1), 4, sg::PixelType::UInt8);
    images_[a]->fileName = std::string(sliceAxisName(axis)) + " slice";
    auto quad = sg::Geometry::create();
    quad->name = std::string(sliceAxisName(axis)) + " slice";
    // Corners in display order: top-left, bottom-left, bottom-right, top-right; t = 1 is the
    // image's top row (the renderer flips rows on upload).
    quad->texCoords.push_back({{0.0f, 1.0f}, {0.0f, 0.0f}, {1.0f, 0.0f}, {1.0f, 1.0f}});
    quad->primitives.push_back(
        sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, {0, 1, 2, 0, 2, 3}));
    sg::StateSet& state = quad->getOrCreateStateSet();
    state.program.name = "slice";
    state.program.shaders = {{sg::ShaderStage::Vertex, "slice.vert", {}},
                             {sg::ShaderStage::Fragment, "slice.frag", {}}};
    sg::Texture texture;
    texture.image = images_[a];
    texture.wrapS = texture.wrapT = texture.wrapR = sg::Wrap::ClampToEdge;
    texture.minFilter = sg::Filter::LinearMipmapLinear;
    texture.magFilter = sg::Filter::Nearest;  // voxels stay voxels when magnified
    state.textures[0] = texture;
    quads_[a] = quad;
    root_->addChild(quad);
    place(axis, geometry.dims[o.normal] / 2);
  }
}

void SliceScene::place(SliceAxis axis, int slice) {
  const SliceOrientation& o = orientations_[int(axis)];
  sg::Geometry& quad = *quads_[int(axis)];
  const double right = double(o.size.x) - 0.5;
  const double bottom = double(o.size.y) - 0.5;
  const glm::dvec2 corners[] = {{-0.5, -0.5}, {-0.5, bottom}, {right, bottom}, {right, -0.5}};
  quad.vertices.clear();
  for (const glm::dvec2& c : corners)
    quad.vertices.push_back(glm::vec3(geometry_.indexToPhysical(o.indexAt(c.x, c.y, slice))));
  quad.dirty();
}

void SliceScene::paint(const pipeline::ImageVolume& volume, SliceAxis axis, int slice,
                       const SlicePaint& p) {
  const SliceOrientation& o = orientations_[int(axis)];
  sg::Image& image = *images_[int(axis)];
  const double window = p.window > 0.0 ? p.window : 1.0;
  const double black = p.level - 0.5 * window;
  const glm::vec3 tint(p.tintColour);
  const float alpha = std::clamp(p.tintColour.a, 0.0f, 1.0f);
  const bool onVolume = slice >= 0 && slice < volume.geometry.dims[o.normal];
  for (int v = 0; v < o.size.y; ++v) {
    std::uint8_t* row = image.pixel<std::uint8_t>(0, v);
    for (int u = 0; u < o.size.x; ++u) {
      std::uint8_t* px = row + 4 * u;
      if (!onVolume) {
        px[0] = px[1] = px[2] = 0;
        px[3] = 255;
        continue;
      }
      const glm::ivec3 ijk = o.voxelAt(u, v, slice);
      const float value = volume.at(ijk.x, ijk.y, ijk.z);
      const double grey =
          std::isfinite(value) ? std::clamp((value - black) / window, 0.0, 1.0) : 0.0;
      glm::vec3 colour(static_cast<float>(grey));
      if (p.tint && value >= p.lower && value <= p.upper)
        colour = colour * (1.0f - alpha) + tint * alpha;
      for (int c = 0; c < 3; ++c)
        px[c] = std::uint8_t(std::lround(std::clamp(colour[c], 0.0f, 1.0f) * 255.0f));
      px[3] = 255;
    }
  }
  for (std::size_t n = 0; n < p.seeds.size(); ++n) {
    const glm::ivec3& s = p.seeds[n];
    if (s[o.normal] != slice || !volume.geometry.contains(s)) continue;
    const glm::ivec2 d = o.displayOf(s);
    std::uint8_t* px = image.pixel<std::uint8_t>(d.x, d.y);
    const glm::vec4 colour = seedColour(n);
    for (int c = 0; c < 3; ++c)
      px[c] = std::uint8_t(std::lround(colour[c] * 255.0f));
  }
  image.dirty();
}

}  // namespace hes::seeds
