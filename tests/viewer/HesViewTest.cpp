// hes-view as a command: offscreen frames, the timing lines, the image it writes, bad arguments,
// and the pipeline's own liver when the pipeline and the shared data are at hand.

#include <gtest/gtest.h>

#include <sstream>

#include "ImageMeasures.h"
#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"
#include "render/EglSurfacelessContext.h"
#include "sg/io/Registry.h"

namespace {

namespace fs = std::filesystem;

std::string hesView() {
  return (hes_test::binDir() / "hes-view").string();
}

// The last `n` non-empty lines of a text.
std::vector<std::string> lastLines(const std::string& text, std::size_t n) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  if (lines.size() > n) lines.erase(lines.begin(), lines.end() - std::ptrdiff_t(n));
  return lines;
}

double valueAfter(const std::string& line, const std::string& key) {
  if (line.rfind(key, 0) != 0) return -1.0;
  return std::stod(line.substr(key.size()));
}

bool haveEgl(std::string& why) {
  auto context = hes::render::EglSurfacelessContext::create();
  if (auto* reason = std::get_if<std::string>(&context)) {
    why = *reason;
    return false;
  }
  return true;
}

TEST(HesView, RendersOffscreenAndPrintsFrameTimesLast) {
  std::string why;
  if (!haveEgl(why)) GTEST_SKIP() << "no EGL surfaceless context: " << why;
  hes_test::TempDir dir;
  const fs::path output = dir / "organ.png";
  const auto result = hes_test::run(
      hesView(), {(hes_test::sourceDir() / "data/sample/organ.ply").string(), "--offscreen",
                  "320x240", "--frames", "4", "--output", output.string()});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto lines = lastLines(result.out, 2);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_GT(valueAfter(lines[0], "frame_ms_mean: "), 0.0) << lines[0];
  EXPECT_GT(valueAfter(lines[1], "frame_ms_median: "), 0.0) << lines[1];
  EXPECT_NE(result.out.find("frames: 4"), std::string::npos) << result.out;

  sg::Registry registry;
  sg::ImageResult image = registry.readImage(output);
  ASSERT_TRUE(image.ok()) << image.message();
  EXPECT_EQ(image.object()->width, 320);
  EXPECT_EQ(image.object()->height, 240);
  const auto m = hes_test::ImageMeasures::of(*image.object(), glm::ivec3(51, 51, 102));
  EXPECT_GT(m.coverage, 0.05) << "the organ shows on osgviewer's background";
  EXPECT_LT(m.coverage, 0.6);
}

TEST(HesView, RefusesABadSizeAndAMissingFile) {
  hes_test::TempDir dir;
  const fs::path output = dir / "x.png";
  const std::string sample = (hes_test::sourceDir() / "data/sample/organ.ply").string();
  for (const char* size : {"12", "0x10", "10x", "x10", "20000x10", "10x10x"}) {
    const auto r =
        hes_test::run(hesView(), {sample, "--offscreen", size, "--output", output.string()});
    EXPECT_EQ(r.exitCode, 2) << size;
    EXPECT_NE(r.err.find("WIDTHxHEIGHT"), std::string::npos) << r.err;
  }
  const std::string missing = (dir / "absent.ply").string();
  const auto r =
      hes_test::run(hesView(), {missing, "--offscreen", "32x32", "--output", output.string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("absent.ply"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(output));
}

TEST(HesView, ShowsThePipelinesTexturedLiver) {
  std::string why;
  if (!haveEgl(why)) GTEST_SKIP() << "no EGL surfaceless context: " << why;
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
  const fs::path output = dir / "liver.png";
  const auto shown =
      hes_test::run(hesView(), {(dir / "liver" / "liver.osgt").string(), "--offscreen", "640x360",
                                "--frames", "3", "--output", output.string()});
  ASSERT_EQ(shown.exitCode, 0) << shown.err;
  EXPECT_NE(shown.out.find("triangles: 12000"), std::string::npos) << shown.out;
  sg::Registry registry;
  sg::ImageResult image = registry.readImage(output);
  ASSERT_TRUE(image.ok()) << image.message();
  const auto m = hes_test::ImageMeasures::of(*image.object(), glm::ivec3(51, 51, 102));
  EXPECT_GT(m.coverage, 0.08);
  EXPECT_LT(m.coverage, 0.6);
  // The texture (or, later, the paper's shader) varies inside the model.
  EXPECT_GT(m.luminanceStdDev, 5.0);
  EXPECT_GT(m.meanColor.r, m.meanColor.b) << "a liver is red";
}

}  // namespace
