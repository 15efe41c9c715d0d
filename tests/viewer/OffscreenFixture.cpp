#include "OffscreenFixture.h"

#include <cstdlib>
#include <filesystem>

#include "sg/io/Registry.h"
#include "sg/visitors/ComputeBoundsVisitor.h"

namespace hes_test {
namespace {

struct SharedContext {
  std::unique_ptr<hes::render::EglSurfacelessContext> context;
  std::string why;
};

SharedContext& sharedContext() {
  static SharedContext shared = [] {
    SharedContext s;
    auto made = hes::render::EglSurfacelessContext::create();
    if (auto* why = std::get_if<std::string>(&made))
      s.why = *why;
    else
      s.context = std::move(std::get<0>(made));
    return s;
  }();
  return shared;
}

}  // namespace

void OffscreenFixture::SetUp() {
  SharedContext& shared = sharedContext();
  if (!shared.context) GTEST_SKIP() << "no EGL surfaceless OpenGL context: " << shared.why;
  ASSERT_TRUE(shared.context->makeCurrent());
  auto made = hes::render::FramebufferTarget::create(kSize, kSize);
  ASSERT_TRUE(std::holds_alternative<std::unique_ptr<hes::render::FramebufferTarget>>(made))
      << std::get<std::string>(made);
  target = std::move(std::get<0>(made));
  auto r = hes::render::Renderer::create();
  ASSERT_TRUE(std::holds_alternative<std::unique_ptr<hes::render::Renderer>>(r))
      << std::get<std::string>(r);
  renderer = std::move(std::get<0>(r));
}

void OffscreenFixture::TearDown() {
  renderer.reset();
  target.reset();
}

sg::ref_ptr<sg::Image> OffscreenFixture::render(const sg::Node& scene,
                                                const hes::render::ViewCamera& camera) {
  target->bind();
  renderer->render(scene, camera, glm::ivec4(0, 0, kSize, kSize));
  renderer->finish();
  return target->readImage();
}

hes::render::ViewCamera OffscreenFixture::homeCamera(const sg::Node& scene) {
  hes::render::ViewCamera camera;
  camera.clearColor = glm::vec4(0, 0, 0, 1);
  camera.home(sg::computeBound(scene), 1.0);
  return camera;
}

void OffscreenFixture::keep(const sg::Image& image, const std::string& name) {
  const char* folder = std::getenv("HES_TEST_IMAGE_DIR");
  if (!folder || !*folder) return;
  std::filesystem::create_directories(folder);
  auto written =
      sg::Registry::instance().writeImage(image, std::filesystem::path(folder) / (name + ".png"));
  EXPECT_TRUE(written.ok()) << written.message();
}

}  // namespace hes_test
