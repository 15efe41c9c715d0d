#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "render/FramebufferTarget.h"
#include "render/Renderer.h"
#include "render/TextOverlay.h"
#include "sg/state/Image.h"

namespace hes_test {

// One EGL surfaceless context for the binary (made on first use); per test a framebuffer, a
// renderer and a text overlay. Tests skip, saying why, where there is no EGL.
class GlTestContext : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  void makeTarget(int width, int height);
  // Writes the frame to $HES_TEST_IMAGE_DIR/name.png, or /tmp/name.png; returns the path.
  static std::string keep(const sg::Image& image, const std::string& name);

  std::unique_ptr<hes::render::FramebufferTarget> target;
  std::unique_ptr<hes::render::Renderer> renderer;
  std::unique_ptr<hes::render::TextOverlay> text;
};

}  // namespace hes_test
