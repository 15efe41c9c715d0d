#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "render/EglSurfacelessContext.h"
#include "render/FramebufferTarget.h"
#include "render/Renderer.h"
#include "render/ViewCamera.h"
#include "sg/nodes/Node.h"

namespace hes_test {

// One EGL surfaceless context for the whole test binary (made on first use), a framebuffer and a
// fresh renderer per test. Tests skip, saying why, when there is no EGL.
class OffscreenFixture : public ::testing::Test {
 protected:
  static constexpr int kSize = 256;

  void SetUp() override;
  void TearDown() override;

  // Renders `scene` from `camera` (black background) and reads the frame back.
  sg::ref_ptr<sg::Image> render(const sg::Node& scene, const hes::render::ViewCamera& camera);
  // The home view of `scene` on a square frame, black background.
  static hes::render::ViewCamera homeCamera(const sg::Node& scene);
  // Writes the image to $HES_TEST_IMAGE_DIR/name.png when that is set (for looking at them).
  static void keep(const sg::Image& image, const std::string& name);

  std::unique_ptr<hes::render::FramebufferTarget> target;
  std::unique_ptr<hes::render::Renderer> renderer;
};

}  // namespace hes_test
