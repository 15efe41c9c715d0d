// hes-view --stereo: every mode writes its image and names itself, the options are checked, and
// quad-buffer, which an offscreen framebuffer cannot show, says so and draws the chosen fallback
// (or fails when the fallback is none).

#include <gtest/gtest.h>

#include <cstring>
#include <sstream>

#include "ImageMeasures.h"
#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"
#include "render/EglSurfacelessContext.h"
#include "sg/io/Registry.h"

namespace {

namespace fs = std::filesystem;
const glm::ivec3 kBackground(51, 51, 102);  // osgviewer's, as hes-view clears

std::string hesView() {
  return (hes_test::binDir() / "hes-view").string();
}

std::string sample() {
  return (hes_test::sourceDir() / "data/sample/organ.ply").string();
}

bool haveEgl(std::string& why) {
  auto context = hes::render::EglSurfacelessContext::create();
  if (auto* reason = std::get_if<std::string>(&context)) {
    why = *reason;
    return false;
  }
  return true;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

sg::ref_ptr<sg::Image> crop(const sg::Image& image, int x, int y, int w, int h) {
  auto out = sg::Image::create(w, h, 3, sg::PixelType::UInt8);
  for (int row = 0; row < h; ++row)
    std::memcpy(out->data.data() + std::size_t(row) * out->rowBytes(),
                image.data.data() + std::size_t(y + row) * image.rowBytes() + std::size_t(x) * 3,
                std::size_t(w) * 3);
  return out;
}

struct Rendered {
  hes_test::CommandResult result;
  sg::ref_ptr<sg::Image> image;
};

Rendered renderWith(const hes_test::TempDir& dir, const std::string& name,
                    std::vector<std::string> extra) {
  const fs::path output = dir / (name + ".png");
  std::vector<std::string> args{sample(), "--offscreen", "320x240",      "--frames",
                                "2",      "--output",    output.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  Rendered r{hes_test::run(hesView(), args), nullptr};
  if (fs::exists(output)) {
    sg::Registry registry;
    sg::ImageResult image = registry.readImage(output);
    if (image.ok()) r.image = image.object();
  }
  return r;
}

TEST(HesViewStereo, EveryModeWritesItsImageAndNamesItself) {
  std::string why;
  if (!haveEgl(why)) GTEST_SKIP() << "no EGL surfaceless context: " << why;
  hes_test::TempDir dir;
  for (const char* mode :
       {"mono", "anaglyph", "side-by-side", "over-under", "interlaced", "quad-buffer"}) {
    SCOPED_TRACE(mode);
    const Rendered r = renderWith(dir, mode, {"--stereo", mode});
    ASSERT_EQ(r.result.exitCode, 0) << r.result.err;
    ASSERT_TRUE(r.image) << "no image written";
    EXPECT_EQ(r.image->width, 320);
    EXPECT_EQ(r.image->height, 240);
    const std::string expected =
        std::string("stereo: ") + (std::strcmp(mode, "quad-buffer") == 0 ? "anaglyph" : mode);
    EXPECT_NE(r.result.out.find(expected + "\n"), std::string::npos) << r.result.out;
    const auto all = lines(r.result.out);
    ASSERT_GE(all.size(), 2u);
    EXPECT_EQ(all[all.size() - 2].rfind("frame_ms_mean: ", 0), 0u) << all[all.size() - 2];
    EXPECT_EQ(all.back().rfind("frame_ms_median: ", 0), 0u) << all.back();
    const auto m = hes_test::ImageMeasures::of(*r.image, kBackground);
    EXPECT_GT(m.coverage, 0.03);
  }
}

TEST(HesViewStereo, SplitModesShowTheModelInBothHalves) {
  std::string why;
  if (!haveEgl(why)) GTEST_SKIP() << "no EGL surfaceless context: " << why;
  hes_test::TempDir dir;
  const Rendered side = renderWith(dir, "side", {"--stereo", "side-by-side"});
  ASSERT_TRUE(side.image) << side.result.err;
  const auto left = hes_test::ImageMeasures::of(*crop(*side.image, 0, 0, 160, 240), kBackground);
  const auto right = hes_test::ImageMeasures::of(*crop(*side.image, 160, 0, 160, 240), kBackground);
  EXPECT_GT(left.coverage, 0.05);
  EXPECT_GT(right.coverage, 0.05);
  EXPECT_NEAR(left.centroid.y, right.centroid.y, 1.0);
  EXPECT_NEAR(left.coverage, right.coverage, 0.2 * left.coverage);

  EXPECT_NE(side.result.out.find("split_aspect: frame\n"), std::string::npos) << "OSG's default";
  const Rendered own = renderWith(dir, "own", {"--stereo", "side-by-side", "--split-eye-aspect"});
  ASSERT_TRUE(own.image) << own.result.err;
  EXPECT_NE(own.result.out.find("split_aspect: eye\n"), std::string::npos);
  EXPECT_GT(hes_test::differentFraction(*own.image, *side.image), 0.02);

  const Rendered over = renderWith(dir, "over", {"--stereo", "over-under"});
  ASSERT_TRUE(over.image) << over.result.err;
  const auto top = hes_test::ImageMeasures::of(*crop(*over.image, 0, 0, 320, 120), kBackground);
  const auto bottom =
      hes_test::ImageMeasures::of(*crop(*over.image, 0, 120, 320, 120), kBackground);
  EXPECT_GT(top.coverage, 0.03);
  EXPECT_GT(bottom.coverage, 0.03);
  EXPECT_NEAR(top.centroid.y, bottom.centroid.y, 1.0);
}

TEST(HesViewStereo, TheEyeSeparationAndSwapChangeTheImage) {
  std::string why;
  if (!haveEgl(why)) GTEST_SKIP() << "no EGL surfaceless context: " << why;
  hes_test::TempDir dir;
  const Rendered normal = renderWith(dir, "normal", {"--stereo", "anaglyph"});
  const Rendered none = renderWith(dir, "none", {"--stereo", "anaglyph", "--eye-separation", "0"});
  const Rendered wide = renderWith(
      dir, "wide", {"--stereo", "anaglyph", "--eye-separation", "0.2", "--screen-distance", "0.6"});
  const Rendered swapped = renderWith(dir, "swapped", {"--stereo", "anaglyph", "--swap-eyes"});
  for (const Rendered* r : {&normal, &none, &wide, &swapped})
    ASSERT_TRUE(r->image) << r->result.err;
  EXPECT_NE(wide.result.out.find("eye_separation: 0.2"), std::string::npos) << wide.result.out;
  EXPECT_NE(wide.result.out.find("screen_distance: 0.6"), std::string::npos);
  EXPECT_NE(swapped.result.out.find("swap_eyes: yes"), std::string::npos);
  const double d0 = hes_test::differentFraction(*normal.image, *none.image);
  const double d1 = hes_test::differentFraction(*wide.image, *none.image);
  EXPECT_GT(d0, 0.0005) << "the eyes differ";
  EXPECT_GT(d1, d0) << "wider apart, more parallax";
  EXPECT_GT(hes_test::differentFraction(*normal.image, *swapped.image), 0.0005);
}

TEST(HesViewStereo, QuadBufferOffscreenSaysSoAndDrawsTheChosenFallbackOrFails) {
  std::string why;
  if (!haveEgl(why)) GTEST_SKIP() << "no EGL surfaceless context: " << why;
  hes_test::TempDir dir;
  const Rendered fallback =
      renderWith(dir, "qb", {"--stereo", "quad-buffer", "--quad-buffer-fallback", "side-by-side"});
  ASSERT_EQ(fallback.result.exitCode, 0) << fallback.result.err;
  EXPECT_NE(fallback.result.err.find("no quad-buffer"), std::string::npos) << fallback.result.err;
  EXPECT_NE(fallback.result.err.find("side-by-side"), std::string::npos) << fallback.result.err;
  EXPECT_NE(fallback.result.out.find("stereo: side-by-side\n"), std::string::npos);
  EXPECT_NE(fallback.result.out.find("stereo_requested: quad-buffer\n"), std::string::npos);
  const Rendered side = renderWith(dir, "side", {"--stereo", "side-by-side"});
  ASSERT_TRUE(fallback.image && side.image);
  EXPECT_EQ(hes_test::differentFraction(*fallback.image, *side.image, 0), 0.0);

  const Rendered fails =
      renderWith(dir, "fails", {"--stereo", "quad-buffer", "--quad-buffer-fallback", "none"});
  EXPECT_EQ(fails.result.exitCode, 1);
  EXPECT_NE(fails.result.err.find("quad-buffer"), std::string::npos) << fails.result.err;
  EXPECT_FALSE(fails.image) << "no image when there is nothing to show";
}

TEST(HesViewStereo, RefusesUnknownModesAndOutOfRangeDistances) {
  hes_test::TempDir dir;
  const std::string output = (dir / "x.png").string();
  const std::vector<std::vector<std::string>> bad{
      {"--stereo", "3d"},
      {"--stereo", "Anaglyph"},
      {"--stereo", "anaglyph", "--quad-buffer-fallback", "quad-buffer"},
      {"--stereo", "quad-buffer", "--quad-buffer-fallback", "sideways"},
      {"--stereo", "anaglyph", "--screen-distance", "0"},
      {"--stereo", "anaglyph", "--eye-separation", "nan"},
      {"--stereo", "anaglyph", "--eye-separation", "5"},
  };
  for (const auto& extra : bad) {
    std::vector<std::string> args{sample(), "--offscreen", "64x64", "--output", output};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = hes_test::run(hesView(), args);
    EXPECT_NE(r.exitCode, 0) << extra[1] << " " << extra.back();
    EXPECT_FALSE(r.err.empty());
    EXPECT_FALSE(fs::exists(output));
  }
}

}  // namespace
