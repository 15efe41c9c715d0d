#include "GlTestContext.h"

#include <cstdlib>
#include <filesystem>

#include "render/EglSurfacelessContext.h"
#include "sg/io/Registry.h"

namespace hes_test {
namespace {

struct Shared {
  std::unique_ptr<hes::render::EglSurfacelessContext> context;
  std::string why;
};

Shared& shared() {
  static Shared s = [] {
    Shared made;
    auto context = hes::render::EglSurfacelessContext::create();
    if (auto* why = std::get_if<std::string>(&context))
      made.why = *why;
    else
      made.context = std::move(std::get<0>(context));
    return made;
  }();
  return s;
}

}  // namespace

void GlTestContext::SetUp() {
  if (!shared().context) GTEST_SKIP() << "no EGL surfaceless OpenGL context: " << shared().why;
  ASSERT_TRUE(shared().context->makeCurrent());
  auto r = hes::render::Renderer::create();
  ASSERT_TRUE(std::holds_alternative<std::unique_ptr<hes::render::Renderer>>(r))
      << std::get<std::string>(r);
  renderer = std::move(std::get<0>(r));
  auto t = hes::render::TextOverlay::create(13);
  ASSERT_TRUE(std::holds_alternative<std::unique_ptr<hes::render::TextOverlay>>(t))
      << std::get<std::string>(t);
  text = std::move(std::get<0>(t));
}

void GlTestContext::TearDown() {
  text.reset();
  renderer.reset();
  target.reset();
}

void GlTestContext::makeTarget(int width, int height) {
  auto made = hes::render::FramebufferTarget::create(width, height);
  ASSERT_TRUE(std::holds_alternative<std::unique_ptr<hes::render::FramebufferTarget>>(made))
      << std::get<std::string>(made);
  target = std::move(std::get<0>(made));
  target->bind();
}

std::string GlTestContext::keep(const sg::Image& image, const std::string& name) {
  const char* folder = std::getenv("HES_TEST_IMAGE_DIR");
  const std::filesystem::path dir = folder && *folder ? folder : "/tmp";
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / (name + ".png");
  auto written = sg::Registry::instance().writeImage(image, path);
  EXPECT_TRUE(written.ok()) << written.message();
  return path.string();
}

}  // namespace hes_test
