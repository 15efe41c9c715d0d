// The paper's shader (shaders/cook_torrance.*, equations 15 to 22) measured on offscreen frames:
// highlights that come and go with RenderSettings::specular, a normal map that changes the image
// (and a flat one that does not), a colour texture that shows, and the pipeline's own liver.
// HES_TEST_IMAGE_DIR=/some/folder keeps the frames.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "ImageMeasures.h"
#include "OffscreenFixture.h"
#include "TestShapes.h"
#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"
#include "render/EglSurfacelessContext.h"
#include "sg/io/Registry.h"

namespace {

namespace fs = std::filesystem;

double luminance(const std::uint8_t* p) {
  return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

// Pixels that are not the background (within 8 levels per channel).
std::vector<bool> modelMask(const sg::Image& image, glm::ivec3 background) {
  std::vector<bool> mask(std::size_t(image.width) * image.height, false);
  for (std::size_t i = 0; i < mask.size(); ++i) {
    const std::uint8_t* p = image.data.data() + i * 3;
    const glm::ivec3 d = glm::abs(glm::ivec3(p[0], p[1], p[2]) - background);
    mask[i] = d.x > 8 || d.y > 8 || d.z > 8;
  }
  return mask;
}

// Luminance of the model's pixels, sorted.
std::vector<double> sortedLuminance(const sg::Image& image, const std::vector<bool>& mask) {
  std::vector<double> out;
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) out.push_back(luminance(image.data.data() + i * 3));
  std::sort(out.begin(), out.end());
  return out;
}

double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  return sorted[std::min(sorted.size() - 1, std::size_t(q * double(sorted.size())))];
}

double spread(const std::vector<double>& values) {
  double sum = 0, sum2 = 0;
  for (double v : values)
    sum += v, sum2 += v * v;
  const double n = std::max<double>(1.0, double(values.size()));
  return std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)));
}

// Mean absolute channel difference over the masked pixels.
double meanDifference(const sg::Image& a, const sg::Image& b, const std::vector<bool>& mask) {
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) continue;
    for (std::size_t c = 0; c < 3; ++c)
      sum += std::abs(int(a.data[i * 3 + c]) - int(b.data[i * 3 + c]));
    ++count;
  }
  return count ? sum / (3.0 * double(count)) : 0.0;
}

sg::ref_ptr<sg::Image> solidImage(int size, glm::ivec3 colour) {
  auto image = sg::Image::create(size, size, 3, sg::PixelType::UInt8);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      for (int c = 0; c < 3; ++c)
        image->pixel<std::uint8_t>(x, y)[c] = std::uint8_t(colour[c]);
  return image;
}

// A tangent-space normal map of round bumps, cells x cells of them, encoded n * 0.5 + 0.5.
sg::ref_ptr<sg::Image> bumpyNormalMap(int size, int cells) {
  auto image = sg::Image::create(size, size, 3, sg::PixelType::UInt8);
  const double w = 2.0 * std::numbers::pi * cells / size;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      // Height sin(w x) sin(w y): the normal is (-dh/dx, -dh/dy, 1), normalised.
      const glm::dvec3 n = glm::normalize(
          glm::dvec3(-std::cos(w * x) * std::sin(w * y), -std::sin(w * x) * std::cos(w * y), 1.0));
      for (int c = 0; c < 3; ++c)
        image->pixel<std::uint8_t>(x, y)[c] = std::uint8_t(std::lround((n[c] * 0.5 + 0.5) * 255));
    }
  }
  return image;
}

// makeSphere's (u, v) = (phi / 2 pi, theta / pi): the tangent is d/dphi, w the sign that makes
// cross(N, T) * w point along +v (d/dtheta), as the pipeline's scene stage writes them.
void addSphereTangents(sg::Geometry& sphere) {
  sphere.tangents.clear();
  for (const glm::vec3& p : sphere.vertices) {
    const glm::dvec3 n = glm::normalize(glm::dvec3(p));
    const double theta = std::acos(std::clamp(n.z, -1.0, 1.0));
    const double phi = std::atan2(n.y, n.x);
    const glm::dvec3 t(-std::sin(phi), std::cos(phi), 0.0);
    const glm::dvec3 dv(std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi),
                        -std::sin(theta));
    const float w = glm::dot(glm::cross(n, t), dv) < 0.0 ? -1.0f : 1.0f;
    sphere.tangents.emplace_back(glm::vec3(t), w);
  }
  sphere.dirty();
}

// The state set the pipeline's scene stage writes, with Table 1's uniforms.
void useCookTorrance(sg::Geometry& geometry, sg::ref_ptr<sg::Image> colour,
                     sg::ref_ptr<sg::Image> normals) {
  sg::StateSet& state = geometry.getOrCreateStateSet();
  state.program.name = "cook_torrance";
  state.program.shaders = {{sg::ShaderStage::Vertex, "cook_torrance.vert", ""},
                           {sg::ShaderStage::Fragment, "cook_torrance.frag", ""}};
  state.textures[0].image = std::move(colour);
  state.textures[1].image = std::move(normals);
  state.setUniform("colorMap", 0);
  state.setUniform("normalMap", 1);
  state.setUniform("fresnel", 0.09f);
  state.setUniform("roughness", 0.03f);
  state.setUniform("diffuseFraction", 0.25f);
  state.setUniform("ambient", glm::vec3(0.08f));
}

sg::ref_ptr<sg::Geometry> cookTorranceSphere(sg::ref_ptr<sg::Image> colour,
                                             sg::ref_ptr<sg::Image> normals) {
  auto sphere = hes_test::makeSphere(1.0, 96, 48);
  addSphereTangents(*sphere);
  useCookTorrance(*sphere, std::move(colour), std::move(normals));
  return sphere;
}

using hes_test::ImageMeasures;
const glm::ivec3 kBlack(0, 0, 0);
const glm::ivec3 kFlatNormal(128, 128, 255);

class CookTorranceImage : public hes_test::OffscreenFixture {
 protected:
  sg::ref_ptr<sg::Image> draw(const sg::Geometry& scene, bool specular, bool normalMap) {
    renderer->settings.specular = specular;
    renderer->settings.normalMap = normalMap;
    auto image = render(scene, homeCamera(scene));
    const auto warnings = renderer->takeWarnings();
    EXPECT_TRUE(warnings.empty()) << warnings.front();  // e.g. the program fell back
    return image;
  }
};

TEST_F(CookTorranceImage, HighlightsShowWithTheSpecularTermAndVanishWithout) {
  auto sphere = cookTorranceSphere(solidImage(4, glm::ivec3(255)), solidImage(4, kFlatNormal));
  auto on = draw(*sphere, true, true);
  auto off = draw(*sphere, false, true);
  keep(*on, "cook_torrance_sphere_specular");
  keep(*off, "cook_torrance_sphere_no_specular");
  const auto mask = modelMask(*off, kBlack);
  const auto litOn = sortedLuminance(*on, mask);
  const auto litOff = sortedLuminance(*off, mask);
  ASSERT_GT(litOn.size(), 10000u);
  const double median = quantile(litOn, 0.5);
  RecordProperty("median_on", std::to_string(median));
  RecordProperty("p995_on", std::to_string(quantile(litOn, 0.995)));
  RecordProperty("median_off", std::to_string(quantile(litOff, 0.5)));
  RecordProperty("max_off", std::to_string(quantile(litOff, 1.0)));
  // A few small, sharp, saturated highlights well above the diffuse level...
  EXPECT_GT(quantile(litOn, 0.995), median + 40.0) << "median " << median;
  EXPECT_GE(litOn.back(), 250.0);
  const auto highlight = std::count_if(litOn.begin(), litOn.end(),
                                       [&](double l) { return l > quantile(litOff, 1.0) + 10.0; });
  EXPECT_GT(highlight, 20) << "pixels above the brightest diffuse one";
  EXPECT_LT(double(highlight), 0.05 * double(litOn.size())) << "m = 0.03 is a sharp lobe";
  // ...and without the specular term the brightest pixel is near the diffuse level.
  EXPECT_LT(quantile(litOff, 1.0), quantile(litOff, 0.5) + 25.0);
  EXPECT_LT(quantile(litOff, 1.0), litOn.back() - 20.0);
  // The diffuse part is the same in both: the median pixel hardly moves.
  EXPECT_NEAR(quantile(litOff, 0.5), median, 3.0);
}

TEST_F(CookTorranceImage, TheNormalMapChangesTheImageAndAFlatOneDoesNot) {
  auto white = solidImage(4, glm::ivec3(255));
  auto bumpy = cookTorranceSphere(white, bumpyNormalMap(128, 8));
  auto flat = cookTorranceSphere(white, solidImage(4, kFlatNormal));
  auto bumpyImage = draw(*bumpy, true, true);
  auto flatImage = draw(*flat, true, true);
  auto flatOff = draw(*flat, true, false);
  auto bumpyOff = draw(*bumpy, true, false);
  keep(*bumpyImage, "cook_torrance_sphere_bumpy");
  keep(*flatImage, "cook_torrance_sphere_flat_normal_map");
  const auto mask = modelMask(*flatImage, kBlack);
  const double bumpsChange = meanDifference(*bumpyImage, *flatImage, mask);
  RecordProperty("bumpy_vs_flat", std::to_string(bumpsChange));
  EXPECT_GT(bumpsChange, 4.0);
  EXPECT_LT(meanDifference(*flatImage, *flatOff, mask), 0.5) << "(128,128,255) is the normal";
  EXPECT_LT(meanDifference(*bumpyOff, *flatOff, mask), 0.5) << "normal map off: it is unused";
  // (Their diffuse spread hardly changes: the eight lights' sum of n.l is nearly the same for any
  // normal, which is what the cube of lights is for.)
}

// Bumps finer than a pixel (Toksvig's filtering in the shader): the mipmapped normal map's
// shortened average widens the highlight into a duller, broader one, rather than leaving the
// sharp lobe of the averaged (flat) normal, or one-pixel glints.
TEST_F(CookTorranceImage, BumpsFinerThanAPixelWidenTheHighlight) {
  auto white = solidImage(4, glm::ivec3(255));
  // 1024 texels around the sphere's 2 pi, 256 bumps: 4 texels a bump, some 8 bumps a pixel.
  auto fine = cookTorranceSphere(white, bumpyNormalMap(1024, 256));
  auto flat = cookTorranceSphere(white, solidImage(4, kFlatNormal));
  auto fineImage = draw(*fine, true, true);
  auto flatImage = draw(*flat, true, true);
  auto flatDiffuse = draw(*flat, false, true);
  keep(*fineImage, "cook_torrance_sphere_fine_bumps");
  const auto mask = modelMask(*flatDiffuse, kBlack);
  const double diffuseMax = quantile(sortedLuminance(*flatDiffuse, mask), 1.0);
  auto highlightArea = [&](const sg::Image& image) {
    const auto lit = sortedLuminance(image, mask);
    return double(
        std::count_if(lit.begin(), lit.end(), [&](double l) { return l > diffuseMax + 10.0; }));
  };
  const double fineArea = highlightArea(*fineImage), flatArea = highlightArea(*flatImage);
  RecordProperty("fine_highlight_pixels", std::to_string(fineArea));
  RecordProperty("flat_highlight_pixels", std::to_string(flatArea));
  EXPECT_GT(fineArea, 2.0 * flatArea);
}

// The haptic tip's dent (RenderSettings::indentation): pressed into the sphere's point nearest
// the camera, it changes the image around that point, only there, and a depth of 0 is no dent.
TEST_F(CookTorranceImage, TheHapticTipsDentShowsWhereItPresses) {
  auto sphere =
      cookTorranceSphere(solidImage(4, glm::ivec3(230, 120, 100)), solidImage(4, kFlatNormal));
  const auto camera = homeCamera(*sphere);  // looks along +y at the centre
  auto plain = render(*sphere, camera);
  hes::render::Indentation& dent = renderer->settings.indentation;
  dent.center = glm::dvec3(0.0, -1.0, 0.0);
  dent.direction = glm::dvec3(0.0, 1.0, 0.0);
  dent.tipRadius = 0.5;
  dent.depth = 0.0;
  auto none = render(*sphere, camera);
  dent.depth = 0.3;  // contact radius sqrt(0.5 * 0.3) = 0.39 of the sphere's radius, ~28 pixels
  auto dented = render(*sphere, camera);
  dent.depth = 0.0;
  keep(*dented, "cook_torrance_sphere_dent");
  EXPECT_EQ(hes_test::differentFraction(*plain, *none, 0), 0.0);
  auto differentIn = [&](int x0, int y0, int size) {
    int different = 0;
    for (int y = y0; y < y0 + size; ++y)
      for (int x = x0; x < x0 + size; ++x)
        for (int c = 0; c < 3; ++c)
          if (std::abs(int(plain->pixel<std::uint8_t>(x, y)[c]) -
                       int(dented->pixel<std::uint8_t>(x, y)[c])) > 2) {
            ++different;
            break;
          }
    return double(different) / (size * size);
  };
  const int middle = kSize / 2;
  // (The eight lights' diffuse sum hardly depends on the normal, so the dent shows mostly as a
  // faint ring; the highlights and the tip drawn over it do the rest in the viewer.)
  const double atTip = differentIn(middle - 20, middle - 20, 40);
  const double aside = differentIn(middle - 62, middle - 62, 16);  // 0.75 radii up and left
  RecordProperty("changed_at_tip", std::to_string(atTip));
  RecordProperty("changed_aside", std::to_string(aside));
  EXPECT_GT(atTip, 0.3);
  EXPECT_LT(aside, atTip / 5.0) << "the dent is local: " << atTip << " at the tip, " << aside
                                << " aside";
}

TEST_F(CookTorranceImage, TheColourTextureShows) {
  auto checker = cookTorranceSphere(hes_test::makeChecker(64, 8), solidImage(4, kFlatNormal));
  auto white = cookTorranceSphere(solidImage(4, glm::ivec3(255)), solidImage(4, kFlatNormal));
  // Without highlights, so that only the texture can make the difference.
  auto checkerImage = draw(*checker, false, true);
  auto whiteImage = draw(*white, false, true);
  keep(*checkerImage, "cook_torrance_sphere_checker");
  const auto mask = modelMask(*whiteImage, kBlack);
  const double checkerSpread = spread(sortedLuminance(*checkerImage, mask));
  const double whiteSpread = spread(sortedLuminance(*whiteImage, mask));
  RecordProperty("checker_spread", std::to_string(checkerSpread));
  RecordProperty("white_spread", std::to_string(whiteSpread));
  EXPECT_GT(checkerSpread, 60.0);
  EXPECT_GT(checkerSpread, 4.0 * whiteSpread);
}

// hes-view's --no-specular and --no-normal-map reach the shader: a cook_torrance sphere with a
// bumpy normal map, written as .osgt beside its textures, rendered three ways.
// Deferred shading (Renderer.h, Shading) gives the forward picture: the paper's program with a
// colour texture, a bumpy normal map, its highlights and the haptic tip's dent, in mono and in
// each stereo layout; llvmpipe's interpolation and ours round alike almost everywhere.
TEST_F(CookTorranceImage, DeferredShadingGivesTheForwardPicture) {
  auto sphere = cookTorranceSphere(hes_test::makeChecker(64, 8), bumpyNormalMap(256, 12));
  const auto camera = homeCamera(*sphere);
  const auto both = [&](const char* what) {
    renderer->settings.shading = hes::render::Shading::Forward;
    auto forward = render(*sphere, camera);
    EXPECT_EQ(renderer->lastFrame().deferredItems, 0u) << what;
    renderer->settings.shading = hes::render::Shading::Deferred;
    auto deferred = render(*sphere, camera);
    EXPECT_EQ(renderer->lastFrame().deferredItems, 1u) << what;
    keep(*deferred, std::string("deferred_") + what);
    EXPECT_GT(ImageMeasures::of(*deferred, kBlack).coverage, 0.1) << what;
    // The bumps' one-pixel glints move with the last bit of a normal, and the textures' level
    // of detail comes from neighbouring pixels' coordinates rather than the triangle's plane:
    // a level or two here and there, few pixels more than 8.
    EXPECT_LT(hes_test::differentFraction(*forward, *deferred, 8), 0.02) << what;
    EXPECT_LT(meanDifference(*forward, *deferred, modelMask(*forward, kBlack)), 2.5) << what;
    RecordProperty(std::string("different_") + what,
                   std::to_string(hes_test::differentFraction(*forward, *deferred, 8)));
    EXPECT_TRUE(renderer->takeWarnings().empty()) << what;
  };
  both("sphere");
  hes::render::Indentation& dent = renderer->settings.indentation;
  dent.center = glm::dvec3(0.0, -1.0, 0.0);
  dent.direction = glm::dvec3(0.0, 1.0, 0.0);
  dent.tipRadius = 0.5;
  dent.depth = 0.3;
  both("dent");
  dent.depth = 0.0;
  renderer->settings.specular = false;
  both("no_specular");
}

TEST(CookTorranceHesView, NoSpecularAndNoNormalMapOptionsChangeTheFrame) {
  auto context = hes::render::EglSurfacelessContext::create();
  if (auto* why = std::get_if<std::string>(&context))
    GTEST_SKIP() << "no EGL surfaceless context: " << *why;
  hes_test::TempDir dir;
  sg::Registry registry;
  auto colour = solidImage(4, glm::ivec3(230, 120, 100));
  auto normals = bumpyNormalMap(128, 8);
  colour->fileName = "colour.png";
  normals->fileName = "bumps.png";
  for (const auto& image : {colour, normals}) {
    auto written = registry.writeImage(*image, dir / image->fileName);
    ASSERT_TRUE(written.ok()) << written.message();
  }
  auto sphere = cookTorranceSphere(colour, normals);
  auto written = registry.writeNode(*sphere, dir / "sphere.osgt");
  ASSERT_TRUE(written.ok()) << written.message();

  const std::string view = (hes_test::binDir() / "hes-view").string();
  std::vector<sg::ref_ptr<sg::Image>> frames;
  for (const char* option : {"", "--no-specular", "--no-normal-map"}) {
    const std::string output = (dir / (std::string("frame") + option + ".png")).string();
    std::vector<std::string> args = {(dir / "sphere.osgt").string(), "--offscreen", "200x200",
                                     "--output", output};
    if (*option) args.push_back(option);
    // Under AddressSanitizer, LeakSanitizer's exit-time tracer crashes in this hes-view run
    // ("Tracer caught signal 11", inside Mesa's teardown); its leaks are checked in-process by
    // the renderer's own image tests. Harmless in a build without sanitizers.
    const auto shown = hes_test::run(view, args, {"ASAN_OPTIONS=detect_leaks=0:abort_on_error=1"});
    ASSERT_EQ(shown.exitCode, 0) << shown.err;
    EXPECT_EQ(shown.err.find("warning"), std::string::npos) << shown.err;
    sg::ImageResult image = registry.readImage(output);
    ASSERT_TRUE(image.ok()) << image.message();
    frames.push_back(image.object());
  }
  const auto mask = modelMask(*frames[1], glm::ivec3(51, 51, 102));
  const auto full = sortedLuminance(*frames[0], mask);
  const auto noSpecular = sortedLuminance(*frames[1], mask);
  ASSERT_GT(full.size(), 5000u);
  EXPECT_GT(quantile(full, 0.995), quantile(noSpecular, 1.0) + 30.0);
  EXPECT_GT(meanDifference(*frames[0], *frames[2], mask), 3.0) << "the bumps are gone";
}

TEST(CookTorranceLiver, ThePipelinesLiverShowsWithHighlights) {
  auto context = hes::render::EglSurfacelessContext::create();
  if (auto* why = std::get_if<std::string>(&context))
    GTEST_SKIP() << "no EGL surfaceless context: " << *why;
  const fs::path caseDir = hes_test::sharedData() / "chaos-mr-t2spir-1";
  const fs::path pipeline = hes_test::binDir() / "hes-pipeline";
  const fs::path stages = hes_test::binDir().parent_path() / "lib" / "hes" / "plugins";
  if (!fs::exists(caseDir)) GTEST_SKIP() << caseDir << " is not there";
  for (const char* stage :
       {"dicom", "levelset", "surface", "smooth", "decimate", "uv", "texture", "scene"}) {
    const fs::path plugin = stages / ("hesplugin_" + std::string(stage) + "_stage.so");
    if (!fs::exists(pipeline) || !fs::exists(plugin))
      GTEST_SKIP() << "hes-pipeline or " << plugin << " is not built";
  }
  hes_test::TempDir dir;
  const auto made = hes_test::run(
      pipeline.string(), {"liver", "--case", caseDir.string(), "--out", (dir / "liver").string()});
  ASSERT_EQ(made.exitCode, 0) << made.err;
  const std::string view = (hes_test::binDir() / "hes-view").string();
  const std::string scene = (dir / "liver" / "liver.osgt").string();
  const fs::path full = dir / "full.png", plain = dir / "plain.png";
  for (const auto& [output, extra] :
       {std::pair{full, std::string()}, std::pair{plain, std::string("--no-specular")}}) {
    std::vector<std::string> args = {scene, "--offscreen", "640x360", "--output", output.string()};
    if (!extra.empty()) args.push_back(extra);
    // Under AddressSanitizer, LeakSanitizer's exit-time tracer crashes in this hes-view run
    // ("Tracer caught signal 11", inside Mesa's teardown); its leaks are checked in-process by
    // the renderer's own image tests. Harmless in a build without sanitizers.
    const auto shown = hes_test::run(view, args, {"ASAN_OPTIONS=detect_leaks=0:abort_on_error=1"});
    ASSERT_EQ(shown.exitCode, 0) << shown.err;
    EXPECT_EQ(shown.err.find("warning"), std::string::npos) << shown.err;
  }
  sg::Registry registry;
  sg::ImageResult fullImage = registry.readImage(full), plainImage = registry.readImage(plain);
  ASSERT_TRUE(fullImage.ok()) << fullImage.message();
  ASSERT_TRUE(plainImage.ok()) << plainImage.message();
  const glm::ivec3 background(51, 51, 102);
  const auto m = hes_test::ImageMeasures::of(*fullImage.object(), background);
  EXPECT_GT(m.coverage, 0.08);
  EXPECT_LT(m.coverage, 0.6);
  EXPECT_NEAR(m.centroid.x, 320.0, 64.0) << "the home view centres the liver";
  EXPECT_NEAR(m.centroid.y, 180.0, 36.0);
  EXPECT_GT(m.meanColor.r, 1.3 * m.meanColor.b) << "a reddish-brown liver";
  const auto mask = modelMask(*plainImage.object(), background);
  const auto lit = sortedLuminance(*fullImage.object(), mask);
  const auto diffuse = sortedLuminance(*plainImage.object(), mask);
  RecordProperty("coverage", std::to_string(m.coverage));
  RecordProperty("median", std::to_string(quantile(lit, 0.5)));
  RecordProperty("p995", std::to_string(quantile(lit, 0.995)));
  RecordProperty("p995_no_specular", std::to_string(quantile(diffuse, 0.995)));
  EXPECT_GT(quantile(lit, 0.995), quantile(lit, 0.5) + 60.0) << "wet highlights";
  EXPECT_LT(quantile(diffuse, 0.995), quantile(lit, 0.995) - 40.0) << "gone without specular";
}

}  // namespace
