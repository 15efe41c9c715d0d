// Image tests of the renderer: measured properties of offscreen frames (Mesa llvmpipe through
// EGL surfaceless), never golden pixels. HES_TEST_IMAGE_DIR=/some/folder keeps the frames.

#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>
#include <vector>

#include "ImageMeasures.h"
#include "OffscreenFixture.h"
#include "TestShapes.h"
#include "sg/nodes/Group.h"
#include "sg/nodes/Switch.h"
#include "sg/nodes/Transform.h"
#include "sg/visitors/ComputeBoundsVisitor.h"

namespace {

using hes_test::ImageMeasures;
const glm::ivec3 kBlack(0, 0, 0);

class RendererImage : public hes_test::OffscreenFixture {};

// The share of a square frame a sphere of `radius` at the origin covers from `camera`.
double projectedSphereShare(double radius, const hes::render::ViewCamera& camera) {
  const double distance = glm::length(camera.eye());
  const double angular = std::asin(radius / distance);
  const double ndc = std::tan(angular) / std::tan(glm::radians(camera.fovyDegrees) * 0.5);
  return std::numbers::pi * ndc * ndc / 4.0;
}

TEST_F(RendererImage, LitSphereCoversItsProjectedBound) {
  auto sphere = hes_test::makeSphere(1.0, 96, 48);
  const auto camera = homeCamera(*sphere);
  auto image = render(*sphere, camera);
  keep(*image, "lit_sphere");
  const ImageMeasures m = ImageMeasures::of(*image, kBlack);
  const double expected = projectedSphereShare(1.0, camera);
  EXPECT_NEAR(m.coverage, expected, 0.05 * expected);
  EXPECT_NEAR(m.centroid.x, kSize / 2.0, 1.0);
  EXPECT_NEAR(m.centroid.y, kSize / 2.0, 1.0);
  // Lit by a headlight: bright in the middle, dark at the rim.
  const auto* middle = image->pixel<std::uint8_t>(kSize / 2, kSize / 2);
  EXPECT_GT(middle[0], 230);
  EXPECT_GT(m.luminanceStdDev, 20.0);
  EXPECT_EQ(renderer->lastFrame().triangles, 96u * 48u * 2u);
}

TEST_F(RendererImage, TextureShowsAsColourVarianceInsideTheModel) {
  auto plain = hes_test::makeSquare(1.0);
  auto textured = hes_test::makeSquare(1.0);
  textured->getOrCreateStateSet().textures[0].image = hes_test::makeChecker(64, 8);
  const auto camera = homeCamera(*plain);
  auto plainImage = render(*plain, camera);
  auto texturedImage = render(*textured, camera);
  keep(*texturedImage, "textured_square");
  const ImageMeasures p = ImageMeasures::of(*plainImage, kBlack);
  // Black checker cells are background-coloured, so measure against another colour.
  const ImageMeasures t = ImageMeasures::of(*texturedImage, glm::ivec3(1000));
  EXPECT_GT(p.coverage, 0.2);
  EXPECT_LT(p.luminanceStdDev, 5.0) << "a flat square facing the headlight is uniform";
  EXPECT_GT(t.luminanceStdDev, 60.0) << "the checkerboard must show";
}

TEST_F(RendererImage, TextureTopRowShowsAtTheTop) {
  // Red on the picture's top half, green on its bottom: t = 0 is the bottom, as in OSG.
  auto image = sg::Image::create(4, 4, 3, sg::PixelType::UInt8);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      image->pixel<std::uint8_t>(x, y)[y < 2 ? 0 : 1] = 255;
  auto square = hes_test::makeSquare(1.0);
  sg::Texture& texture = square->getOrCreateStateSet().textures[0];
  texture.image = image;
  texture.minFilter = texture.magFilter = sg::Filter::Nearest;
  auto frame = render(*square, homeCamera(*square));
  const auto* top = frame->pixel<std::uint8_t>(kSize / 2, kSize / 2 - kSize / 6);
  const auto* bottom = frame->pixel<std::uint8_t>(kSize / 2, kSize / 2 + kSize / 6);
  EXPECT_GT(top[0], 200);
  EXPECT_LT(top[1], 20);
  EXPECT_GT(bottom[1], 200);
  EXPECT_LT(bottom[0], 20);
}

TEST_F(RendererImage, GeometryWithoutNormalsIsStillShaded) {
  auto sphere = hes_test::makeSphere(1.0);
  sphere->normals.clear();
  sphere->dirty();
  auto image = render(*sphere, homeCamera(*sphere));
  keep(*image, "sphere_without_normals");
  const ImageMeasures m = ImageMeasures::of(*image, kBlack);
  EXPECT_GT(m.coverage, 0.2);
  EXPECT_GT(m.luminanceStdDev, 20.0) << "face normals from derivatives light it";
}

TEST_F(RendererImage, SwitchedOffChildAndMaskedNodeAreHidden) {
  auto sw = sg::Switch::create();
  sw->addChild(hes_test::makeSphere(1.0), true);
  const auto camera = homeCamera(*sw);
  EXPECT_GT(ImageMeasures::of(*render(*sw, camera), kBlack).coverage, 0.1);
  sw->setAllChildren(false);
  EXPECT_EQ(ImageMeasures::of(*render(*sw, camera), kBlack).coverage, 0.0);
  sw->setAllChildren(true);
  sw->nodeMask = 0;
  EXPECT_EQ(ImageMeasures::of(*render(*sw, camera), kBlack).coverage, 0.0);
}

TEST_F(RendererImage, TransformMovesTheModelTheWayItShould) {
  auto transform = sg::Transform::create();
  transform->addChild(hes_test::makeSphere(0.5));
  auto root = sg::Group::create();
  root->addChild(transform);
  // A camera that frames a larger region, fixed while the model moves.
  auto frame = hes_test::makeSphere(2.0);
  const auto camera = homeCamera(*frame);
  const ImageMeasures still = ImageMeasures::of(*render(*root, camera), kBlack);
  transform->matrix = glm::translate(glm::dmat4(1.0), glm::dvec3(1.0, 0.0, 0.0));
  auto rightImage = render(*root, camera);
  keep(*rightImage, "moved_right");
  const ImageMeasures right = ImageMeasures::of(*rightImage, kBlack);
  transform->matrix = glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.0, 1.0));
  const ImageMeasures up = ImageMeasures::of(*render(*root, camera), kBlack);

  // The home view looks along +y with +z up, so +x is to the right and +z is up the image.
  const double distance = glm::length(camera.eye());
  const double pixelsPerUnit =
      kSize / 2.0 / (distance * std::tan(glm::radians(camera.fovyDegrees) * 0.5));
  EXPECT_NEAR(right.centroid.x - still.centroid.x, pixelsPerUnit, 0.1 * pixelsPerUnit);
  EXPECT_NEAR(right.centroid.y, still.centroid.y, 1.0);
  EXPECT_NEAR(still.centroid.y - up.centroid.y, pixelsPerUnit, 0.1 * pixelsPerUnit);
  EXPECT_NEAR(up.coverage, still.coverage, 0.1 * still.coverage);
}

TEST_F(RendererImage, DirtiedGeometryIsUploadedAgain) {
  auto sphere = hes_test::makeSphere(1.0);
  const auto camera = homeCamera(*sphere);
  auto before = render(*sphere, camera);
  const auto uploads = renderer->geometryUploads();
  for (glm::vec3& v : sphere->vertices)
    v *= 0.5f;
  auto unchanged = render(*sphere, camera);
  EXPECT_EQ(hes_test::differentFraction(*before, *unchanged), 0.0)
      << "without dirty() the cached buffers are drawn";
  sphere->dirty();
  auto after = render(*sphere, camera);
  keep(*after, "dirtied_sphere");
  EXPECT_EQ(renderer->geometryUploads(), uploads + 1);
  const double ratio =
      ImageMeasures::of(*after, kBlack).coverage / ImageMeasures::of(*before, kBlack).coverage;
  EXPECT_NEAR(ratio, 0.25, 0.03);
}

TEST_F(RendererImage, StateSetWithoutProgramUsesTheDefaultProgram) {
  auto bare = hes_test::makeSphere(1.0);
  auto withState = hes_test::makeSphere(1.0);
  withState->getOrCreateStateSet().setUniform("roughness", 0.5f);
  const auto camera = homeCamera(*bare);
  auto a = render(*bare, camera);
  auto b = render(*withState, camera);
  EXPECT_GT(ImageMeasures::of(*b, kBlack).coverage, 0.1);
  EXPECT_LT(hes_test::differentFraction(*a, *b), 0.001);
  EXPECT_TRUE(renderer->takeWarnings().empty());
}

TEST_F(RendererImage, MissingShaderFallsBackToTheDefaultWithAWarning) {
  auto sphere = hes_test::makeSphere(1.0);
  sg::StateSet& state = sphere->getOrCreateStateSet();
  state.program.name = "absent";
  state.program.shaders = {{sg::ShaderStage::Vertex, "no_such_shader.vert", ""},
                           {sg::ShaderStage::Fragment, "no_such_shader.frag", ""}};
  const auto camera = homeCamera(*sphere);
  EXPECT_GT(ImageMeasures::of(*render(*sphere, camera), kBlack).coverage, 0.1);
  const auto warnings = renderer->takeWarnings();
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("no_such_shader.vert"), std::string::npos) << warnings[0];
  render(*sphere, camera);
  EXPECT_TRUE(renderer->takeWarnings().empty()) << "reported once";
}

constexpr const char* kTintVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 hes_ModelViewProjectionMatrix;
void main() { gl_Position = hes_ModelViewProjectionMatrix * vec4(position, 1.0); }
)";
constexpr const char* kTintFragment = R"(#version 330 core
uniform vec4 tint;
out vec4 fragColor;
void main() { fragColor = tint; }
)";

sg::Program tintProgram(const std::string& name) {
  sg::Program program;
  program.name = name;
  program.shaders = {{sg::ShaderStage::Vertex, "", kTintVertex},
                     {sg::ShaderStage::Fragment, "", std::string(kTintFragment) + "// " + name}};
  return program;
}

TEST_F(RendererImage, UniformsComeFromTheNearestStateSet) {
  auto root = sg::Group::create();
  root->getOrCreateStateSet().program = tintProgram("tint");
  root->getOrCreateStateSet().setUniform("tint", glm::vec4(1, 0, 0, 1));
  auto left = sg::Transform::create();
  left->matrix = glm::translate(glm::dmat4(1.0), glm::dvec3(-1.5, 0, 0));
  left->addChild(hes_test::makeSphere(1.0));
  auto right = sg::Transform::create();
  right->matrix = glm::translate(glm::dmat4(1.0), glm::dvec3(1.5, 0, 0));
  right->getOrCreateStateSet().setUniform("tint", glm::vec4(0, 1, 0, 1));
  right->addChild(hes_test::makeSphere(1.0));
  root->addChild(left);
  root->addChild(right);
  auto image = render(*root, homeCamera(*root));
  keep(*image, "tinted_pair");
  const auto* l = image->pixel<std::uint8_t>(kSize / 2 - kSize / 6, kSize / 2);
  const auto* r = image->pixel<std::uint8_t>(kSize / 2 + kSize / 6, kSize / 2);
  EXPECT_EQ(glm::ivec3(l[0], l[1], l[2]), glm::ivec3(255, 0, 0));
  EXPECT_EQ(glm::ivec3(r[0], r[1], r[2]), glm::ivec3(0, 255, 0));
  EXPECT_TRUE(renderer->takeWarnings().empty());
}

TEST_F(RendererImage, DrawsAreSortedByProgram) {
  auto root = sg::Group::create();
  for (int i = 0; i < 6; ++i) {
    auto t = sg::Transform::create();
    t->matrix = glm::translate(glm::dmat4(1.0), glm::dvec3(2.5 * i, 0, 0));
    t->getOrCreateStateSet().program = tintProgram(i % 2 ? "odd" : "even");
    t->getOrCreateStateSet().setUniform("tint", glm::vec4(1, 1, 1, 1));
    t->addChild(hes_test::makeSphere(1.0));
    root->addChild(t);
  }
  renderer->settings.shading = hes::render::Shading::Forward;
  render(*root, homeCamera(*root));
  EXPECT_EQ(renderer->lastFrame().drawItems, 6u);
  EXPECT_EQ(renderer->lastFrame().programChanges, 2u);
  EXPECT_EQ(renderer->cachedPrograms(), 2u);
  // Deferred, each program is bound once to capture and its resolve program once to shade.
  renderer->settings.shading = hes::render::Shading::Deferred;
  render(*root, homeCamera(*root));
  EXPECT_EQ(renderer->lastFrame().deferredItems, 6u);
  EXPECT_EQ(renderer->lastFrame().programChanges, 4u);
}

TEST_F(RendererImage, GlObjectsOfRemovedNodesAreFreed) {
  auto root = sg::Group::create();
  auto first = hes_test::makeSphere(1.0);
  first->getOrCreateStateSet().textures[0].image = hes_test::makeChecker(16, 2);
  root->addChild(first);
  root->addChild(hes_test::makeSphere(0.5));
  const auto camera = homeCamera(*root);
  render(*root, camera);
  EXPECT_EQ(renderer->cachedGeometries(), 2u);
  EXPECT_EQ(renderer->cachedTextures(), 1u);
  root->removeChild(first.get());
  first = nullptr;
  render(*root, camera);
  EXPECT_EQ(renderer->cachedGeometries(), 1u);
  EXPECT_EQ(renderer->cachedTextures(), 0u);
  // One that is kept elsewhere goes after the idle limit.
  auto kept = root->children[0];
  root->children.clear();
  renderer->settings.maxIdleFrames = 2;
  for (int i = 0; i < 2; ++i)
    render(*root, camera);
  EXPECT_EQ(renderer->cachedGeometries(), 1u);
  render(*root, camera);
  EXPECT_EQ(renderer->cachedGeometries(), 0u);
}

TEST_F(RendererImage, OverallColourAndWireframe) {
  // Coarse, so that the wires leave most of the disc open.
  auto sphere = hes_test::makeSphere(1.0, 16, 8);
  sphere->colors = {glm::vec4(1, 0, 0, 1)};
  sphere->colorBinding = sg::Binding::Overall;
  sphere->dirty();
  const auto camera = homeCamera(*sphere);
  const ImageMeasures filled = ImageMeasures::of(*render(*sphere, camera), kBlack);
  EXPECT_GT(filled.meanColor.r, 100.0);
  EXPECT_LT(filled.meanColor.g, 1.0);
  EXPECT_LT(filled.meanColor.b, 1.0);
  renderer->settings.wireframe = true;
  auto wire = render(*sphere, camera);
  keep(*wire, "wireframe_sphere");
  EXPECT_LT(ImageMeasures::of(*wire, kBlack).coverage, 0.6 * filled.coverage);
  EXPECT_GT(ImageMeasures::of(*wire, kBlack).coverage, 0.05 * filled.coverage);
}

TEST_F(RendererImage, FaceCullingFollowsTheNearestStateSet) {
  // The square faces the home view: its front is what the camera sees.
  auto square = hes_test::makeSquare(1.0);
  const auto camera = homeCamera(*square);
  const auto coverage = [&](const sg::Node& scene) {
    return ImageMeasures::of(*render(scene, camera), kBlack).coverage;
  };
  const double shown = coverage(*square);
  ASSERT_GT(shown, 0.2);
  square->getOrCreateStateSet().faceCulling = sg::FaceCulling::Back;
  EXPECT_NEAR(coverage(*square), shown, 1e-9);
  square->getOrCreateStateSet().faceCulling = sg::FaceCulling::Front;
  EXPECT_EQ(coverage(*square), 0.0);
  square->getOrCreateStateSet().faceCulling = sg::FaceCulling::FrontAndBack;
  EXPECT_EQ(coverage(*square), 0.0);

  // Unset inherits the parent's; a child's own setting wins; nothing leaks to a sibling.
  square->getOrCreateStateSet().faceCulling.reset();
  auto parent = sg::Group::create();
  parent->getOrCreateStateSet().faceCulling = sg::FaceCulling::Front;
  parent->addChild(square);
  EXPECT_EQ(coverage(*parent), 0.0);
  square->getOrCreateStateSet().faceCulling = sg::FaceCulling::Off;
  EXPECT_NEAR(coverage(*parent), shown, 1e-9);
  square->getOrCreateStateSet().faceCulling.reset();
  auto root = sg::Group::create();
  root->addChild(parent);
  root->addChild(hes_test::makeSquare(1.0));
  EXPECT_NEAR(coverage(*root), shown, 1e-9);
}

TEST_F(RendererImage, BackFaceCullingLeavesAClosedSurfaceAsItWas) {
  auto sphere = hes_test::makeSphere(1.0);
  const auto camera = homeCamera(*sphere);
  auto both = render(*sphere, camera);
  sphere->getOrCreateStateSet().faceCulling = sg::FaceCulling::Back;
  auto front = render(*sphere, camera);
  EXPECT_LT(hes_test::differentFraction(*both, *front), 0.001);
  // Culling the front shows the inside instead, in the same outline (two-sided lighting shades
  // the inner far half as the outer near one, so the pixels need not differ).
  sphere->getOrCreateStateSet().faceCulling = sg::FaceCulling::Front;
  EXPECT_NEAR(ImageMeasures::of(*render(*sphere, camera), kBlack).coverage,
              ImageMeasures::of(*both, kBlack).coverage, 0.01);
}

// Deferred shading takes the big triangle meshes and leaves the rest to a forward pass after
// it, which their depth hides as it should.
TEST_F(RendererImage, DeferredMeshesHideForwardOnesBehindThemAndNotInFront) {
  renderer->settings.shading = hes::render::Shading::Deferred;
  auto big = hes_test::makeSphere(1.0, 96, 48);  // 9,216 triangles: deferred
  const auto camera = homeCamera(*big);
  auto alone = render(*big, camera);
  ASSERT_EQ(renderer->lastFrame().deferredItems, 1u);
  const auto withSmall = [&](double y) {
    auto root = sg::Group::create();
    root->addChild(big);
    auto moved = sg::Transform::create();
    moved->matrix = glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, y, 0.0));
    auto small = hes_test::makeSphere(0.3, 12, 6);  // 144 triangles: forward
    small->colors = {glm::vec4(1, 0, 0, 1)};
    small->colorBinding = sg::Binding::Overall;
    small->dirty();
    moved->addChild(small);
    root->addChild(moved);
    auto image = render(*root, camera);
    EXPECT_EQ(renderer->lastFrame().deferredItems, 1u);
    EXPECT_EQ(renderer->lastFrame().drawItems, 2u);
    return image;
  };
  // The home view looks along +y: y = +1.5 is behind the big sphere, y = -1.5 in front of it.
  EXPECT_EQ(hes_test::differentFraction(*alone, *withSmall(1.5), 0), 0.0);
  auto front = withSmall(-1.5);
  keep(*front, "deferred_with_forward_in_front");
  EXPECT_GT(hes_test::differentFraction(*alone, *front, 8), 0.02);
  EXPECT_GT(ImageMeasures::of(*front, kBlack).meanColor.r,
            1.05 * ImageMeasures::of(*front, kBlack).meanColor.g);
}

// A framebuffer whose depth and stencil are a texture, not a renderbuffer: deferred shading
// cannot draw its triangles into that depth (DeferredPass.h), so it copies its own in.
class DepthTextureTarget {
 public:
  explicit DepthTextureTarget(int size) : size_(size) {
    glGenTextures(2, textures_);
    glBindTexture(GL_TEXTURE_2D, textures_[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glBindTexture(GL_TEXTURE_2D, textures_[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, size, size, 0, GL_DEPTH_STENCIL,
                 GL_UNSIGNED_INT_24_8, nullptr);
    glBindTexture(GL_TEXTURE_2D, 0);
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, textures_[0], 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D, textures_[1],
                           0);
    complete_ = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  }
  ~DepthTextureTarget() {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteTextures(2, textures_);
  }
  bool complete() const { return complete_; }
  sg::ref_ptr<sg::Image> render(hes::render::Renderer& renderer, const sg::Node& scene,
                                const hes::render::ViewCamera& camera) {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    renderer.render(scene, camera, glm::ivec4(0, 0, size_, size_));
    renderer.finish();
    auto image = sg::Image::create(size_, size_, 3, sg::PixelType::UInt8);
    std::vector<std::uint8_t> rows(image->data.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, size_, size_, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
    const std::size_t row = image->rowBytes();  // GL reads bottom-up, an sg::Image from the top
    for (int y = 0; y < size_; ++y)
      std::copy_n(rows.data() + std::size_t(size_ - 1 - y) * row, row,
                  image->data.data() + std::size_t(y) * row);
    return image;
  }

 private:
  int size_;
  GLuint framebuffer_ = 0;
  GLuint textures_[2] = {0, 0};
  bool complete_ = false;
};

// The stencil of the framebuffer bound, over a square of `size`, all 0.
bool stencilIsClear(int size) {
  std::vector<std::uint8_t> stencil(std::size_t(size) * std::size_t(size), 0xff);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, size, size, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil.data());
  return std::all_of(stencil.begin(), stencil.end(), [](std::uint8_t s) { return s == 0; });
}

// Both ways the triangles' depth reaches the target (drawn into it, or copied into a
// framebuffer whose depth is a texture) give the forward picture, hide the forward meshes
// behind the deferred one, and leave the stencil as they found it, 0.
TEST_F(RendererImage, DeferredShadingDrawsIntoTheTargetsDepthOrCopiesIt) {
  auto root = sg::Group::create();
  auto big = hes_test::makeSphere(1.0, 96, 48);  // deferred
  root->addChild(big);
  for (double y : {-1.5, 1.5}) {  // in front of the big sphere, and behind it
    auto moved = sg::Transform::create();
    moved->matrix = glm::translate(glm::dmat4(1.0), glm::dvec3(0.4, y, 0.0));
    auto small = hes_test::makeSphere(0.3, 12, 6);  // forward
    small->colors = {glm::vec4(1, 0, 0, 1)};
    small->colorBinding = sg::Binding::Overall;
    small->dirty();
    moved->addChild(small);
    root->addChild(moved);
  }
  const auto camera = homeCamera(*big);
  renderer->settings.shading = hes::render::Shading::Forward;
  auto forward = render(*root, camera);
  renderer->settings.shading = hes::render::Shading::Deferred;
  auto direct = render(*root, camera);
  EXPECT_EQ(renderer->lastFrame().deferredItems, 1u);
  EXPECT_TRUE(stencilIsClear(kSize));
  DepthTextureTarget textureTarget(kSize);
  ASSERT_TRUE(textureTarget.complete());
  auto copied = textureTarget.render(*renderer, *root, camera);
  EXPECT_EQ(renderer->lastFrame().deferredItems, 1u);
  EXPECT_TRUE(stencilIsClear(kSize));
  keep(*copied, "deferred_depth_copied");
  for (const auto* image : {direct.get(), copied.get()}) {
    EXPECT_LT(hes_test::differentFraction(*forward, *image, 8), 0.01);
    EXPECT_NEAR(ImageMeasures::of(*image, kBlack).coverage,
                ImageMeasures::of(*forward, kBlack).coverage, 0.002);
  }
  EXPECT_TRUE(renderer->takeWarnings().empty());
}

// Drawn into the target's depth, the triangles are tested against what the viewport already
// holds: a view drawn over an earlier one without a clear leaves the nearer earlier surface.
TEST_F(RendererImage, DeferredViewsRespectTheDepthTheyFind) {
  auto big = hes_test::makeSphere(1.0, 96, 48);
  auto near = sg::Transform::create();
  near->matrix = glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, -1.6, 0.0));
  auto small = hes_test::makeSphere(0.3, 12, 6);
  small->colors = {glm::vec4(1, 0, 0, 1)};
  small->colorBinding = sg::Binding::Overall;
  small->dirty();
  near->addChild(small);
  auto both = sg::Group::create();
  both->addChild(big);
  both->addChild(near);
  const auto camera = homeCamera(*big);
  const glm::ivec4 viewport(0, 0, kSize, kSize);
  const auto draw = [&](const sg::Node& scene) {
    renderer->beginFrame(scene);
    renderer->drawView(camera.viewMatrix, camera.projectionMatrix(1.0), viewport);
    renderer->endFrame();
  };
  renderer->settings.shading = hes::render::Shading::Forward;
  auto together = render(*both, camera);
  renderer->settings.shading = hes::render::Shading::Deferred;
  target->bind();
  hes::render::Renderer::clear(viewport, camera.clearColor);
  draw(*near);  // forward: too few triangles
  draw(*big);   // deferred, behind the small sphere where they overlap
  renderer->finish();
  auto layered = target->readImage();
  EXPECT_EQ(renderer->lastFrame().deferredItems, 1u);
  EXPECT_TRUE(stencilIsClear(kSize));
  EXPECT_LT(hes_test::differentFraction(*together, *layered, 8), 0.01);
}

// A mesh drawn in several index ranges (primitive sets): each range's triangles are numbered
// from where the range starts in the index buffer, so the resolve finds each pixel's own.
TEST_F(RendererImage, DeferredShadingOfAMeshInSeveralPrimitiveSets) {
  auto whole = hes_test::makeSphere(1.0, 96, 48);
  auto split = hes_test::makeSphere(1.0, 96, 48);
  const std::vector<std::uint32_t> all = split->primitives[0].indices;
  const std::size_t cut = all.size() / 3 / 3 * 3;  // a third of the triangles, then the rest
  split->primitives = {sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles,
                                                  {all.begin(), all.begin() + long(cut)}),
                       sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles,
                                                  {all.begin() + long(cut), all.end()})};
  split->dirty();
  const auto camera = homeCamera(*whole);
  renderer->settings.shading = hes::render::Shading::Forward;
  auto forward = render(*whole, camera);
  renderer->settings.shading = hes::render::Shading::Deferred;
  auto deferred = render(*split, camera);
  EXPECT_EQ(renderer->lastFrame().deferredItems, 1u);
  EXPECT_GE(renderer->lastFrame().drawCalls, 2u);
  EXPECT_LT(hes_test::differentFraction(*forward, *deferred, 8), 0.01);
  EXPECT_NEAR(ImageMeasures::of(*deferred, kBlack).coverage,
              ImageMeasures::of(*forward, kBlack).coverage, 0.002);
}

TEST_F(RendererImage, WhatDeferredShadingLeavesToTheForwardPass) {
  auto big = hes_test::makeSphere(1.0, 96, 48);
  const auto camera = homeCamera(*big);
  EXPECT_TRUE(renderer->shadesDeferred()) << "Automatic picks deferred on llvmpipe";
  render(*big, camera);
  EXPECT_EQ(renderer->lastFrame().deferredItems, 1u);
  renderer->settings.wireframe = true;
  render(*big, camera);
  EXPECT_EQ(renderer->lastFrame().deferredItems, 0u) << "wireframe";
  renderer->settings.wireframe = false;
  renderer->settings.deferredMinTriangles = 10000;
  render(*big, camera);
  EXPECT_EQ(renderer->lastFrame().deferredItems, 0u) << "too few triangles";
  renderer->settings.deferredMinTriangles = 1000;
  auto strip = hes_test::makeSphere(1.0, 96, 48);
  strip->primitives = {sg::PrimitiveSet::arrays(sg::PrimitiveMode::Triangles, 0,
                                                std::uint32_t(strip->vertices.size() / 3 * 3))};
  strip->dirty();
  render(*strip, camera);
  EXPECT_EQ(renderer->lastFrame().deferredItems, 0u) << "not an indexed triangle list";
  renderer->settings.shading = hes::render::Shading::Forward;
  EXPECT_FALSE(renderer->shadesDeferred());
  render(*big, camera);
  EXPECT_EQ(renderer->lastFrame().deferredItems, 0u);
}

TEST_F(RendererImage, InconsistentGeometryIsReportedNotDrawn) {
  auto sphere = hes_test::makeSphere(1.0);
  sphere->primitives[0].indices.push_back(1000000);
  sphere->dirty();
  EXPECT_EQ(ImageMeasures::of(*render(*sphere, homeCamera(*sphere)), kBlack).coverage, 0.0);
  const auto warnings = renderer->takeWarnings();
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("sphere"), std::string::npos) << warnings[0];
}

}  // namespace
