// The renderer's texture cache uploads an image again when its revision moves on (Image::dirty),
// into the same GL texture, and not otherwise: what lets the seed-picking view repaint its
// slices in place.

#include <gtest/gtest.h>

#include "GlTestContext.h"
#include "sg/nodes/Geometry.h"

namespace {

class TextureRevisionTest : public hes_test::GlTestContext {};

void fill(sg::Image& image, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      std::uint8_t* p = image.pixel<std::uint8_t>(x, y);
      p[0] = r;
      p[1] = g;
      p[2] = b;
      p[3] = 255;
    }
}

TEST_F(TextureRevisionTest, ADirtyImageIsUploadedAgainAndACleanOneIsNot) {
  makeTarget(64, 64);
  auto image = sg::Image::create(4, 4, 4, sg::PixelType::UInt8);
  fill(*image, 255, 0, 0);
  auto quad = sg::Geometry::create();
  quad->vertices = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  quad->texCoords.push_back({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  quad->primitives.push_back(
      sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, {0, 1, 2, 0, 2, 3}));
  sg::StateSet& state = quad->getOrCreateStateSet();
  state.program.name = "slice";
  state.program.shaders = {{sg::ShaderStage::Vertex, "slice.vert", {}},
                           {sg::ShaderStage::Fragment, "slice.frag", {}}};
  sg::Texture texture;
  texture.image = image;
  texture.magFilter = sg::Filter::Nearest;
  state.textures[0] = texture;

  auto frame = [&] {
    hes::render::Renderer::clear({0, 0, 64, 64}, glm::vec4(0, 0, 0, 1));
    renderer->beginFrame(*quad);
    renderer->drawView(glm::dmat4(1.0), glm::dmat4(1.0), {0, 0, 64, 64});
    renderer->endFrame();
    renderer->finish();
    auto read = target->readImage();
    const std::uint8_t* p = read->pixel<std::uint8_t>(32, 32);
    return glm::ivec3(p[0], p[1], p[2]);
  };
  EXPECT_EQ(frame(), glm::ivec3(255, 0, 0));
  EXPECT_EQ(renderer->textureUploads(), 1u);
  for (auto& w : renderer->takeWarnings())
    ADD_FAILURE() << w;

  // Changed without dirty(): the cached texture stays.
  fill(*image, 0, 0, 255);
  EXPECT_EQ(frame(), glm::ivec3(255, 0, 0));
  EXPECT_EQ(renderer->textureUploads(), 1u);

  image->dirty();
  EXPECT_EQ(frame(), glm::ivec3(0, 0, 255));
  EXPECT_EQ(renderer->textureUploads(), 2u);
  EXPECT_EQ(renderer->cachedTextures(), 1u);
  EXPECT_EQ(frame(), glm::ivec3(0, 0, 255));
  EXPECT_EQ(renderer->textureUploads(), 2u);  // once per revision
}

}  // namespace
