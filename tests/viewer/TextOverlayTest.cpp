// The text overlay (statistics, help, kiosk messages) drawn over offscreen frames: where its
// pixels go, what it measures, the colour it is given, a font that is not there, and that the
// renderer's frames are the same with or without it. HES_TEST_IMAGE_DIR=/some/folder keeps the
// frames; HES_OVERLAY_SCENE=scene.osgt draws the sample panel over that scene instead of the
// public liver surface.

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "ImageMeasures.h"
#include "OffscreenFixture.h"
#include "TestShapes.h"
#include "hes_test/TestEnvironment.h"
#include "render/StatisticsLines.h"
#include "render/TextOverlay.h"
#include "sg/io/Registry.h"
#include "sg/nodes/Group.h"
#include "sg/visitors/ComputeBoundsVisitor.h"

namespace {

using hes::render::PanelStyle;
using hes::render::ScreenBox;
using hes::render::TextOverlay;

constexpr int kPixelSize = 16;

class TextOverlayTest : public hes_test::OffscreenFixture {
 protected:
  void SetUp() override {
    OffscreenFixture::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    auto made = TextOverlay::create(kPixelSize);
    ASSERT_TRUE(std::holds_alternative<std::unique_ptr<TextOverlay>>(made))
        << std::get<std::string>(made);
    overlay = std::move(std::get<0>(made));
  }
  void TearDown() override {
    overlay.reset();
    OffscreenFixture::TearDown();
  }

  // A frame of the renderer (of `scene`, or of nothing: the clear colour) with the overlay's
  // batch, filled by `add`, drawn over it.
  template <typename Add>
  sg::ref_ptr<sg::Image> renderWithOverlay(const sg::Node& scene,
                                           const hes::render::ViewCamera& camera, Add&& add) {
    target->bind();
    renderer->render(scene, camera, glm::ivec4(0, 0, kSize, kSize));
    overlay->begin({kSize, kSize});
    add(*overlay);
    overlay->draw();
    renderer->finish();
    return target->readImage();
  }

  static hes::render::ViewCamera plainCamera(glm::vec4 clear) {
    hes::render::ViewCamera camera;
    camera.clearColor = clear;
    return camera;
  }

  std::unique_ptr<TextOverlay> overlay;
  sg::ref_ptr<sg::Group> empty = sg::Group::create();
};

const std::uint8_t* at(const sg::Image& image, int x, int y) {
  return image.data.data() + std::size_t(y) * image.rowBytes() + std::size_t(x) * 3;
}

bool samePixel(const sg::Image& a, const sg::Image& b, int x, int y) {
  const std::uint8_t* p = at(a, x, y);
  const std::uint8_t* q = at(b, x, y);
  return p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
}

bool inside(const ScreenBox& box, int x, int y) {
  return x >= box.topLeft.x && y >= box.topLeft.y && x < box.topLeft.x + box.size.x &&
         y < box.topLeft.y + box.size.y;
}

struct Changes {
  int inside = 0;
  int outside = 0;
};

Changes changesAround(const sg::Image& before, const sg::Image& after, const ScreenBox& box) {
  Changes c;
  for (int y = 0; y < before.height; ++y)
    for (int x = 0; x < before.width; ++x)
      if (!samePixel(before, after, x, y)) ++(inside(box, x, y) ? c.inside : c.outside);
  return c;
}

TEST_F(TextOverlayTest, TextChangesPixelsInsideItsMeasuredBoxAndNoneOutside) {
  const std::string text = "Frame 16.7 ms|gjpqy_[]\n{Triangles} 12,000 @#$%&";
  const glm::vec2 topLeft(20.0f, 30.0f);
  const auto camera = plainCamera({0.2f, 0.2f, 0.4f, 1.0f});
  auto before = renderWithOverlay(*empty, camera, [](TextOverlay&) {});
  auto after = renderWithOverlay(*empty, camera, [&](TextOverlay& o) {
    o.addText(topLeft, text, glm::vec4(1.0f));
    EXPECT_GT(o.pendingQuads(), 30u);
  });
  keep(*after, "overlay_text_box");
  const ScreenBox box{topLeft, overlay->measure(text)};
  const Changes c = changesAround(*before, *after, box);
  EXPECT_EQ(c.outside, 0) << "every pixel the text changes lies in its measured box";
  // Glyphs cover a good part of a line of text, not a speck.
  EXPECT_GT(c.inside, int(0.12 * box.size.x * box.size.y));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(TextOverlayTest, LongerStringsMeasureWiderAndMoreLinesTaller) {
  const glm::vec2 one = overlay->measure("fps");
  const glm::vec2 longer = overlay->measure("fps 60.0");
  EXPECT_GT(longer.x, one.x);
  EXPECT_EQ(longer.y, one.y);
  EXPECT_GE(one.y, float(kPixelSize)) << "a line holds the font's ascent and descent";
  EXPECT_LT(one.y, 2.0f * kPixelSize);
  EXPECT_EQ(one.y, overlay->lineHeight());
  // A monospaced font: width grows by the same advance per character.
  EXPECT_FLOAT_EQ(overlay->measure("abcdef").x, 2.0f * overlay->measure("abc").x);

  const glm::vec2 two = overlay->measure("fps\n60.0 ms");
  EXPECT_FLOAT_EQ(two.y, 2.0f * one.y);
  EXPECT_FLOAT_EQ(two.x, overlay->measure("60.0 ms").x) << "as wide as the widest line";
  EXPECT_EQ(overlay->measure("").x, 0.0f);
}

TEST_F(TextOverlayTest, CharactersOutsidePrintableAsciiShowAsOneQuestionMarkEach) {
  EXPECT_EQ(overlay->measure("Leber \xc3\xa9"), overlay->measure("Leber ?")) << "UTF-8 é";
  EXPECT_EQ(overlay->measure("\x01"), overlay->measure("?"));
  EXPECT_EQ(overlay->measure("a\tb").x, overlay->measure("a   b").x) << "tab stops of 4";
  EXPECT_EQ(overlay->measure("ab\r"), overlay->measure("ab"));
}

TEST_F(TextOverlayTest, ColourIsHonouredAndGlyphStemsAreFullyCovered) {
  const auto camera = plainCamera({0, 0, 0, 1});
  for (const glm::vec4 colour : {glm::vec4(1, 0, 0, 1), glm::vec4(0, 1, 0, 1),
                                 glm::vec4(0, 0, 1, 1), glm::vec4(1, 1, 0, 0.5f)}) {
    auto image = renderWithOverlay(*empty, camera, [&](TextOverlay& o) {
      o.addText({10, 10}, "HHHH EEEE ----", colour);
    });
    glm::ivec3 brightest(0);
    int lit = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const glm::ivec3 p(at(*image, x, y)[0], at(*image, x, y)[1], at(*image, x, y)[2]);
        if (p == glm::ivec3(0)) continue;
        ++lit;
        if (p.x + p.y + p.z > brightest.x + brightest.y + brightest.z) brightest = p;
      }
    ASSERT_GT(lit, 50);
    // The bars of H, E and - cover whole pixels (hinting snaps them to the pixel grid, and the
    // atlas is sampled texel for pixel): the brightest pixel is the colour itself.
    const glm::ivec3 expected = glm::ivec3(glm::round(glm::vec3(colour) * colour.a * 255.0f));
    EXPECT_LE(glm::abs(brightest.x - expected.x), 2) << "red of " << colour.r;
    EXPECT_LE(glm::abs(brightest.y - expected.y), 2) << "green of " << colour.g;
    EXPECT_LE(glm::abs(brightest.z - expected.z), 2) << "blue of " << colour.b;
  }
}

TEST_F(TextOverlayTest, AMissingFontFileIsAClearError) {
  auto missing = TextOverlay::create(kPixelSize, "/no/such/folder/Font.ttf");
  ASSERT_TRUE(std::holds_alternative<std::string>(missing));
  EXPECT_NE(std::get<std::string>(missing).find("'/no/such/folder/Font.ttf'"), std::string::npos)
      << std::get<std::string>(missing);
  EXPECT_NE(std::get<std::string>(missing).find("no such file"), std::string::npos);

  hes_test::TempDir dir;
  const auto garbage = dir.path() / "not-a-font.ttf";
  hes_test::writeText(garbage, "this is not a TrueType font\n");
  auto notAFont = TextOverlay::create(kPixelSize, garbage.string());
  ASSERT_TRUE(std::holds_alternative<std::string>(notAFont));
  EXPECT_NE(std::get<std::string>(notAFont).find(garbage.string()), std::string::npos);
  EXPECT_NE(std::get<std::string>(notAFont).find("does not load"), std::string::npos)
      << std::get<std::string>(notAFont);

  auto folder = TextOverlay::create(kPixelSize, dir.path().string());
  ASSERT_TRUE(std::holds_alternative<std::string>(folder));
  EXPECT_NE(std::get<std::string>(folder).find("not a file"), std::string::npos);

  auto tiny = TextOverlay::create(0);
  ASSERT_TRUE(std::holds_alternative<std::string>(tiny));
  EXPECT_NE(std::get<std::string>(tiny).find("pixel size of 0"), std::string::npos);
}

TEST_F(TextOverlayTest, HesFontChoosesTheFontAndAnArgumentOverridesIt) {
  const char* old = std::getenv("HES_FONT");
  const std::string saved = old ? old : "";
  ::setenv("HES_FONT", "/no/such/font-from-env.ttf", 1);
  auto fromEnv = TextOverlay::create(kPixelSize);
  auto fromArgument = TextOverlay::create(kPixelSize, TextOverlay::kDefaultFontFile);
  if (old)
    ::setenv("HES_FONT", saved.c_str(), 1);
  else
    ::unsetenv("HES_FONT");
  ASSERT_TRUE(std::holds_alternative<std::string>(fromEnv));
  EXPECT_NE(std::get<std::string>(fromEnv).find("font-from-env.ttf"), std::string::npos);
  ASSERT_TRUE(std::holds_alternative<std::unique_ptr<TextOverlay>>(fromArgument));
  EXPECT_EQ(std::get<0>(fromArgument)->fontFile(), TextOverlay::kDefaultFontFile);
}

TEST_F(TextOverlayTest, APanelOverTheModelLeavesEveryModelPixelOutsideItsBox) {
  auto sphere = hes_test::makeSphere(1.0, 96, 48);
  const auto camera = homeCamera(*sphere);
  auto model = render(*sphere, camera);
  ScreenBox box;
  auto withPanel = renderWithOverlay(*sphere, camera, [&](TextOverlay& o) {
    box = o.addPanel({4, 4}, hes::render::statisticsLines(renderer->lastFrame(), 16.7));
  });
  keep(*withPanel, "overlay_panel_sphere");
  EXPECT_EQ(box.size, overlay->panelSize(hes::render::statisticsLines({}, 16.7)));
  // The panel reaches into the sphere's disc, so that the test sees text over the model.
  ASSERT_GT(box.topLeft.y + box.size.y, kSize * 0.3f);
  const Changes c = changesAround(*model, *withPanel, box);
  EXPECT_EQ(c.outside, 0);
  // A translucent background darkens the whole box wherever it is not black already.
  int darkened = 0, lit = 0;
  for (int y = int(box.topLeft.y); y < int(box.topLeft.y + box.size.y); ++y)
    for (int x = int(box.topLeft.x); x < int(box.topLeft.x + box.size.x); ++x)
      if (at(*model, x, y)[0] > 40) {
        ++lit;
        if (at(*withPanel, x, y)[0] < at(*model, x, y)[0]) ++darkened;
      }
  ASSERT_GT(lit, 100) << "some of the box lies over the lit sphere";
  EXPECT_GT(darkened, lit / 2);
}

TEST_F(TextOverlayTest, TheRenderersNextFrameIsTheSameAfterTheOverlayDrew) {
  // A textured model, so that the renderer's texture, sampler and program bindings matter too.
  auto square = hes_test::makeSquare(1.0);
  square->getOrCreateStateSet().textures[0].image = hes_test::makeChecker(64, 8);
  const auto camera = homeCamera(*square);
  auto first = render(*square, camera);
  for (bool wireframe : {false, true}) {
    renderer->settings.wireframe = wireframe;
    auto reference = render(*square, camera);
    renderWithOverlay(*square, camera, [](TextOverlay& o) {
      o.addPanel({0, 0}, {"Haptic device unplugged", "?: help"});
    });
    auto next = render(*square, camera);
    EXPECT_EQ(hes_test::differentFraction(*reference, *next, 0), 0.0) << "wireframe " << wireframe;
  }
  EXPECT_GT(hes_test::differentFraction(*first, *render(*square, camera), 0), 0.0)
      << "wireframe stays on: the frames above compare different renderings";
}

TEST_F(TextOverlayTest, DrawPutsBackTheGlStateItChanges) {
  GLuint texture = 0, vertexArray = 0, buffer = 0, sampler = 0;
  glGenTextures(1, &texture);
  glGenVertexArrays(1, &vertexArray);
  glGenBuffers(1, &buffer);
  glGenSamplers(1, &sampler);
  target->bind();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture);
  glBindSampler(0, sampler);
  glActiveTexture(GL_TEXTURE3);
  glBindVertexArray(vertexArray);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_ONE, GL_ZERO, GL_DST_ALPHA, GL_ONE);
  glBlendEquationSeparate(GL_FUNC_SUBTRACT, GL_MAX);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE);
  glViewport(7, 8, 90, 100);

  overlay->begin({kSize, kSize});
  overlay->addPanel({10, 10}, {"Could not load liver.osgt; showing the last model"});
  overlay->draw();
  EXPECT_EQ(overlay->pendingQuads(), 0u) << "draw() empties the batch";

  auto integer = [](GLenum what) {
    GLint v = 0;
    glGetIntegerv(what, &v);
    return v;
  };
  EXPECT_EQ(integer(GL_ACTIVE_TEXTURE), GL_TEXTURE3);
  glActiveTexture(GL_TEXTURE0);
  EXPECT_EQ(GLuint(integer(GL_TEXTURE_BINDING_2D)), texture);
  EXPECT_EQ(GLuint(integer(GL_SAMPLER_BINDING)), sampler);
  EXPECT_EQ(GLuint(integer(GL_VERTEX_ARRAY_BINDING)), vertexArray);
  EXPECT_EQ(GLuint(integer(GL_ARRAY_BUFFER_BINDING)), buffer);
  EXPECT_EQ(integer(GL_CURRENT_PROGRAM), 0);
  EXPECT_TRUE(glIsEnabled(GL_DEPTH_TEST));
  EXPECT_TRUE(glIsEnabled(GL_CULL_FACE));
  EXPECT_TRUE(glIsEnabled(GL_BLEND));
  EXPECT_EQ(integer(GL_BLEND_SRC_RGB), GL_ONE);
  EXPECT_EQ(integer(GL_BLEND_DST_RGB), GL_ZERO);
  EXPECT_EQ(integer(GL_BLEND_SRC_ALPHA), GL_DST_ALPHA);
  EXPECT_EQ(integer(GL_BLEND_DST_ALPHA), GL_ONE);
  EXPECT_EQ(integer(GL_BLEND_EQUATION_RGB), GL_FUNC_SUBTRACT);
  EXPECT_EQ(integer(GL_BLEND_EQUATION_ALPHA), GL_MAX);
  GLint mode[2] = {0, 0};
  glGetIntegerv(GL_POLYGON_MODE, mode);
  EXPECT_EQ(mode[0], GL_LINE);
  GLboolean mask[4] = {};
  glGetBooleanv(GL_COLOR_WRITEMASK, mask);
  EXPECT_TRUE(mask[0] && !mask[1] && !mask[2] && mask[3]);
  GLint viewport[4] = {};
  glGetIntegerv(GL_VIEWPORT, viewport);
  EXPECT_EQ(viewport[0], 7);
  EXPECT_EQ(viewport[3], 100);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));

  // Back to what the renderer expects of a fresh context.
  glBindSampler(0, 0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glBlendFuncSeparate(GL_ONE, GL_ZERO, GL_ONE, GL_ZERO);
  glBlendEquationSeparate(GL_FUNC_ADD, GL_FUNC_ADD);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDeleteSamplers(1, &sampler);
  glDeleteBuffers(1, &buffer);
  glDeleteVertexArrays(1, &vertexArray);
  glDeleteTextures(1, &texture);
}

// The sample people look at: statistics, help and a kiosk message over the liver at 1280x720.
TEST_F(TextOverlayTest, PanelsOverTheLiverAtWindowSize) {
  const char* chosen = std::getenv("HES_OVERLAY_SCENE");
  const std::filesystem::path file =
      chosen && *chosen ? std::filesystem::path(chosen)
                        : hes_test::sharedData() / "liver-surface-msml" / "LiverSurface.stl";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is not there";
  sg::Registry registry;
  sg::NodeResult read = registry.readNode(file);
  ASSERT_TRUE(read.ok()) << read.message();
  const sg::Node& scene = *read.object();
  const glm::ivec2 size(1280, 720);
  auto made = hes::render::FramebufferTarget::create(size.x, size.y);
  ASSERT_TRUE(std::holds_alternative<std::unique_ptr<hes::render::FramebufferTarget>>(made));
  auto& frame = *std::get<0>(made);
  hes::render::ViewCamera camera;  // osgviewer's blue background
  camera.home(sg::computeBound(scene), double(size.x) / size.y);
  auto big = TextOverlay::create(20);
  ASSERT_TRUE(std::holds_alternative<std::unique_ptr<TextOverlay>>(big));
  TextOverlay& text = *std::get<0>(big);

  frame.bind();
  renderer->render(scene, camera, glm::ivec4(0, 0, size.x, size.y));
  auto model = frame.readImage();
  const std::vector<std::string> help = {"Keys",
                                         "s      statistics",
                                         "w      wireframe",
                                         "f      fullscreen",
                                         "space  home view",
                                         "?      this help",
                                         "Esc    quit"};
  const std::string message = "Could not load liver-v2.osgt; showing the last model";
  text.begin(size);
  const ScreenBox stats =
      text.addPanel({10, 10}, hes::render::statisticsLines(renderer->lastFrame(), 16.4));
  const glm::vec2 helpSize = text.panelSize(help);
  const ScreenBox helpBox = text.addPanel({float(size.x) - helpSize.x - 10, 10}, help);
  const glm::vec2 messageSize = text.panelSize({message});
  PanelStyle warning;
  warning.text = glm::vec4(1.0f, 0.85f, 0.3f, 1.0f);
  const ScreenBox messageBox =
      text.addPanel({(float(size.x) - messageSize.x) / 2, float(size.y) - messageSize.y - 24},
                    {message}, warning);
  text.draw();
  auto image = frame.readImage();
  keep(*image, "overlay_liver");
  int outside = 0, changedInPanels = 0;
  for (int y = 0; y < size.y; ++y)
    for (int x = 0; x < size.x; ++x) {
      const bool inPanel = inside(stats, x, y) || inside(helpBox, x, y) || inside(messageBox, x, y);
      if (samePixel(*model, *image, x, y)) continue;
      ++(inPanel ? changedInPanels : outside);
    }
  EXPECT_EQ(outside, 0);
  EXPECT_GT(changedInPanels, int(0.9 * (stats.size.x * stats.size.y)));
  target->bind();
}

}  // namespace
