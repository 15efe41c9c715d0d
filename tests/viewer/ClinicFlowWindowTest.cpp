// The clinic flow in a window on a private Xvfb server, driven by --script as a person would
// drive it: scroll the axial pane to each seed's slice, click the seed's voxel (its pixel from
// the same SliceLayout the view draws with), set the window by keys, press Enter, wait for the
// run, see the model. The mask the run writes must be the command line's for the same seeds and
// window, voxel for voxel, on the phantom, on a shared case (CHAOS MR) and on a scan held out of
// every tuning (IRCADb CT).

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "XvfbServer.h"
#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"
#include "liver/CaseFile.h"
#include "pipeline/io/MetaImage.h"
#include "pipeline/stage/Runner.h"
#include "seeds/SliceLayout.h"
#include "sg/io/Registry.h"
#include "sg/state/Image.h"

namespace {

namespace fs = std::filesystem;
using hes::seeds::SliceAxis;

constexpr int kWidth = 1280, kHeight = 720;  // hes-view's default window, Xvfb's screen

struct Case {
  fs::path series;
  std::vector<glm::ivec3> seeds;
  double lower = 0, upper = 0;
  hes::pipeline::VolumeGeometry geometry;
};

struct SilentProgress : hes::pipeline::ProgressSink {
  void progress(double) override {}
};

// The case's choice and the series' geometry, read as hes-view reads the series.
std::optional<Case> loadCase(const fs::path& dir, std::string& why) {
  auto file = hes::pipeline::readCaseFile(dir);
  if (auto* error = std::get_if<sg::Diagnostic>(&file)) {
    why = error->format();
    return std::nullopt;
  }
  const auto& c = std::get<hes::pipeline::CaseFile>(file);
  sg::Registry registry;
  auto stage = hes::pipeline::loadStage(registry, "dicom");
  if (auto* error = std::get_if<sg::Diagnostic>(&stage)) {
    why = error->format();
    return std::nullopt;
  }
  auto& dicom = *std::get<sg::ref_ptr<hes::pipeline::Stage>>(stage);
  auto values = dicom.resolve({{"folder", c.series.string()}});
  SilentProgress silent;
  auto result = dicom.run({}, std::get<hes::pipeline::ParameterValues>(values), silent);
  if (!result.ok()) {
    why = result.error ? result.error->format() : "no volume";
    return std::nullopt;
  }
  const auto& volume = dynamic_cast<const hes::pipeline::ImageVolume&>(*result.output);
  return Case{c.series, c.seeds, c.lower, c.upper, volume.geometry};
}

std::string seedText(const glm::ivec3& s) {
  return std::to_string(s.x) + "," + std::to_string(s.y) + "," + std::to_string(s.z);
}

// Script lines that scroll the axial pane from slice `k` to each seed's and click the seed: the
// view moves the other slices through a placed seed, and the axial one stays where it is.
std::string clickSeeds(const Case& c, double& t) {
  hes::seeds::SliceLayout layout(c.geometry, c.geometry.dims / 2, kWidth, kHeight);
  std::ostringstream script;
  int k = c.geometry.dims.z / 2;
  const auto centre = layout.paneRect(SliceAxis::Axial);
  script << t << " move " << centre.topLeft.x + centre.size.x / 2 << " "
         << centre.topLeft.y + centre.size.y / 2 << "\n";
  for (const glm::ivec3& seed : c.seeds) {
    t += 0.1;
    for (; k != seed.z; k += seed.z > k ? 1 : -1)
      script << t << " scroll 0 " << (seed.z > k ? 1 : -1) << "\n";
    const glm::dvec2 at = layout.pixelOf(SliceAxis::Axial, seed);
    t += 0.1;
    script << t << " press left " << at.x << " " << at.y << "\n";
    script << t << " release left " << at.x << " " << at.y << "\n";
  }
  return script.str();
}

std::vector<std::uint8_t> maskVoxels(const fs::path& file) {
  auto read = hes::pipeline::readLabelVolume(file);
  if (auto* error = std::get_if<sg::Diagnostic>(&read)) {
    ADD_FAILURE() << error->format();
    return {};
  }
  const auto& mask = *std::get<sg::ref_ptr<hes::pipeline::LabelVolume>>(read);
  return std::vector<std::uint8_t>(mask.voxels.begin(), mask.voxels.end());
}

// The synthetic phantom case, written into the folder once.
fs::path phantomIn(const hes_test::TempDir& dir) {
  const fs::path folder = dir / "phantom";
  if (!fs::exists(folder / "case.json")) {
    auto made =
        hes_test::run((hes_test::binDir() / "hes-pipeline").string(), {"phantom", folder.string()});
    EXPECT_EQ(made.exitCode, 0) << made.err;
  }
  return folder;
}

nlohmann::json readJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in, nullptr, false);
}

class ClinicFlowWindow : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = hes_test::XvfbServer::start(why_).release(); }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }
  void SetUp() override {
    if (!server_) GTEST_SKIP() << "no X server for window tests: " << why_;
  }

  hes_test::CommandResult view(const std::string& script, std::vector<std::string> args) {
    const fs::path scriptFile = dir_ / ("script" + std::to_string(runs_++) + ".txt");
    hes_test::writeText(scriptFile, script);
    args.insert(args.end(), {"--script", scriptFile.string(), "--samples", "0", "--no-vsync"});
    return hes_test::run(bin("hes-view"), args,
                         {server_->environment(), "ASAN_OPTIONS=detect_leaks=0"});
  }
  static std::string bin(const std::string& name) { return (hes_test::binDir() / name).string(); }
  fs::path phantom() { return phantomIn(dir_); }
  // The command line's mask for the same seeds and window.
  std::vector<std::uint8_t> commandLineMask(const Case& c, double lower, double upper) {
    std::vector<std::string> args = {"segment", "--dicom", c.series.string()};
    for (const auto& seed : c.seeds)
      args.insert(args.end(), {"--seed", seedText(seed)});
    const fs::path out = dir_ / ("cli" + std::to_string(runs_++) + ".mha");
    std::ostringstream lo, hi;
    lo.precision(17);
    hi.precision(17);
    lo << lower;
    hi << upper;
    args.insert(args.end(), {"--lower", lo.str(), "--upper", hi.str(), "--out", out.string()});
    auto segmented = hes_test::run(bin("hes-pipeline"), args);
    EXPECT_EQ(segmented.exitCode, 0) << segmented.err;
    return maskVoxels(out);
  }

  void clickedSeedsGiveTheCommandLinesMask(const fs::path& caseDir) {
    std::string why;
    auto c = loadCase(caseDir, why);
    ASSERT_TRUE(c) << why;
    ASSERT_EQ(c->seeds.size(), 3u);
    double t = 0.5;
    std::string script = clickSeeds(*c, t);
    const fs::path out = dir_ / "flow";
    script += std::to_string(t + 0.3) + " screenshot " + (dir_ / "slices.png").string() + "\n";
    script += std::to_string(t + 0.5) + " key enter\n";
    script += std::to_string(t + 0.6) + " await\n";
    script += std::to_string(t + 1.0) + " screenshot " + (dir_ / "model.png").string() + "\n";
    script += std::to_string(t + 1.1) + " quit\n";
    std::ostringstream lo, hi;
    lo.precision(17);
    hi.precision(17);
    lo << c->lower;
    hi << c->upper;
    auto ran = view(script, {"--dicom", c->series.string(), "--lower", lo.str(), "--upper",
                             hi.str(), "--out", out.string(), "--haptic", "sim"});
    ASSERT_EQ(ran.exitCode, 0) << ran.err;
    EXPECT_NE(ran.out.find("clinic_run: done"), std::string::npos) << ran.out << ran.err;
    ASSERT_TRUE(fs::exists(out / "liver.osgt")) << ran.out << ran.err;
    // The model is shown with the device, not the slices, after the run.
    EXPECT_NE(ran.out.find("haptics: sim"), std::string::npos) << ran.out;
    EXPECT_TRUE(fs::exists(dir_ / "slices.png"));
    EXPECT_TRUE(fs::exists(dir_ / "model.png"));

    // The choice is saved beside the result, as the clicks made it.
    const nlohmann::json choice = readJson(out / "case.json");
    ASSERT_TRUE(choice.is_object()) << hes_test::readText(out / "case.json");
    ASSERT_EQ(choice["seeds_ijk"].size(), 3u);
    for (std::size_t n = 0; n < 3; ++n) {
      const auto& s = choice["seeds_ijk"][n];
      EXPECT_EQ(glm::ivec3(int(s[0]), int(s[1]), int(s[2])), c->seeds[n]) << n;
    }
    const std::vector<std::uint8_t> clicked = maskVoxels(out / "liver_mask.mha");
    const std::vector<std::uint8_t> cli = commandLineMask(*c, c->lower, c->upper);
    ASSERT_EQ(clicked.size(), cli.size());
    ASSERT_FALSE(clicked.empty());
    std::size_t inside = 0, differ = 0;
    for (std::size_t v = 0; v < cli.size(); ++v) {
      inside += cli[v] != 0;
      differ += (cli[v] != 0) != (clicked[v] != 0);
    }
    EXPECT_GT(inside, 1000u);
    EXPECT_EQ(differ, 0u);
  }

  static hes_test::XvfbServer* server_;
  static std::string why_;
  hes_test::TempDir dir_;
  int runs_ = 0;
};

hes_test::XvfbServer* ClinicFlowWindow::server_ = nullptr;
std::string ClinicFlowWindow::why_;

TEST_F(ClinicFlowWindow, ClickedSeedsGiveTheCommandLinesMaskOnThePhantom) {
  clickedSeedsGiveTheCommandLinesMask(phantom());
}

TEST_F(ClinicFlowWindow, ClickedSeedsGiveTheCommandLinesMaskOnASharedMrCase) {
  clickedSeedsGiveTheCommandLinesMask(hes_test::sharedData() / "chaos-mr-t2spir-1");
}

TEST_F(ClinicFlowWindow, ClickedSeedsGiveTheCommandLinesMaskOnAHeldOutCtScan) {
  clickedSeedsGiveTheCommandLinesMask(hes_test::sharedData() / "ircadb-ct-1.17");
}

// Keys move the window before the run; Esc cancels a run (nothing written, the slices stay), and
// Enter runs again on the same choice.
TEST_F(ClinicFlowWindow, KeysSetTheWindowAndEscCancelsTheRun) {
  std::string why;
  auto c = loadCase(phantom(), why);
  ASSERT_TRUE(c) << why;
  double t = 0.5;
  std::string script = clickSeeds(*c, t);
  const fs::path out = dir_ / "flow";
  std::ostringstream s;
  s << t + 0.1 << " key right\n" << t + 0.1 << " key right\n" << t + 0.1 << " key up\n";
  s << t + 0.3 << " key enter\n" << t + 0.3 << " key escape\n" << t + 0.3 << " await\n";
  s << t + 0.5 << " screenshot " << (dir_ / "cancelled.png").string() << "\n";
  s << t + 0.6 << " key enter\n" << t + 0.7 << " await\n" << t + 0.9 << " quit\n";
  script += s.str();
  std::ostringstream lo, hi;
  lo.precision(17);
  hi.precision(17);
  lo << c->lower;
  hi << c->upper;
  auto ran = view(script, {"--dicom", c->series.string(), "--lower", lo.str(), "--upper", hi.str(),
                           "--out", out.string()});
  ASSERT_EQ(ran.exitCode, 0) << ran.err;
  const auto cancelled = ran.out.find("clinic_run: cancelled");
  const auto done = ran.out.find("clinic_run: done");
  ASSERT_NE(cancelled, std::string::npos) << ran.out;
  ASSERT_NE(done, std::string::npos) << ran.out;
  EXPECT_LT(cancelled, done);
  // The model comes with the simulated device when none is named.
  EXPECT_NE(ran.out.find("haptics: sim"), std::string::npos) << ran.out;
  const nlohmann::json choice = readJson(out / "case.json");
  ASSERT_TRUE(choice.is_object());
  const double lower = choice["lower"], upper = choice["upper"];
  // Two steps up for the lower end, one for the upper: steps of a hundredth of the range.
  EXPECT_GT(lower, c->lower);
  EXPECT_GT(upper, c->upper);
  EXPECT_NEAR((lower - c->lower) / (upper - c->upper), 2.0, 1e-6);
  const std::vector<std::uint8_t> clicked = maskVoxels(out / "liver_mask.mha");
  const std::vector<std::uint8_t> cli = commandLineMask(*c, lower, upper);
  ASSERT_EQ(clicked, cli);
}

TEST_F(ClinicFlowWindow, EnterWithoutThreeSeedsSaysWhatIsMissing) {
  const fs::path out = dir_ / "flow";
  auto ran = view("0.5 key enter\n1.0 quit\n",
                  {"--case", phantom().string(), "--seed", "1,1,1", "--out", out.string()});
  ASSERT_EQ(ran.exitCode, 0) << ran.err;
  EXPECT_EQ(ran.out.find("clinic_run: started"), std::string::npos) << ran.out;
  EXPECT_FALSE(fs::exists(out / "liver.osgt"));
}

}  // namespace

// Without a window: the seed view drawn to a picture, and the run made from the same choice.
class ClinicFlowOffscreen : public ::testing::Test {
 protected:
  static std::string bin(const std::string& name) { return (hes_test::binDir() / name).string(); }
  fs::path phantom() { return phantomIn(dir_); }
  hes_test::TempDir dir_;
};

TEST_F(ClinicFlowOffscreen, DrawsTheSeedViewAndRunsTheChoice) {
  const fs::path picture = dir_ / "seeds.png", out = dir_ / "flow";
  auto ran = hes_test::run(bin("hes-view"),
                           {"--case", phantom().string(), "--offscreen", "640x360", "--output",
                            picture.string(), "--run", "--out", out.string()});
  ASSERT_EQ(ran.exitCode, 0) << ran.err;
  EXPECT_NE(ran.out.find("slices: " + picture.string()), std::string::npos) << ran.out;
  sg::Registry registry;
  sg::ImageResult image = registry.readImage(picture);
  ASSERT_TRUE(image.ok()) << image.message();
  EXPECT_EQ(image.object()->width, 640);
  EXPECT_EQ(image.object()->height, 360);
  // The progress went to stderr, step by step, and the files are where the output says.
  EXPECT_NE(ran.err.find("levelset"), std::string::npos) << ran.err;
  EXPECT_NE(ran.out.find("clinic_mask: " + (out / "liver_mask.mha").string()), std::string::npos);
  std::string why;
  auto c = loadCase(phantom(), why);
  ASSERT_TRUE(c) << why;
  const nlohmann::json choice = readJson(out / "case.json");
  ASSERT_TRUE(choice.is_object());
  EXPECT_EQ(double(choice["lower"]), c->lower);
  EXPECT_EQ(double(choice["upper"]), c->upper);
  EXPECT_TRUE(fs::exists(out / "liver.osgt"));
}

TEST_F(ClinicFlowOffscreen, BadChoicesAreRefusedNamingWhat) {
  const std::string ph = phantom().string();
  const fs::path out = dir_ / "flow";
  struct Bad {
    std::vector<std::string> args;
    int exit;
    std::string says;
  };
  const std::vector<Bad> bad = {
      {{"--case", ph, "--seed", "1,2"}, 2, "--seed takes a voxel as i,j,k, not '1,2'"},
      {{"--case", ph, "--seed", "1,1,1", "--seed", "2,2,2", "--seed", "3,3,3", "--seed", "4,4,4"},
       2,
       "at most three --seed"},
      {{"--case", ph, "--seed", "1,1,900", "--offscreen", "64x64"}, 1, "1,1,900 lies outside"},
      {{"--case", ph, "--run"}, 2, "--run goes with --offscreen"},
      {{"--seed", "1,1,1", "x.osgt"}, 2, "go with --dicom, --volume or --case"},
      {{"--dicom", (dir_ / "missing").string(), "--offscreen", "64x64"}, 1, "missing"},
      {{"--case", ph, "x.osgt"}, 2, "give no model files"},
      // Two seeds: the run says what is missing, and nothing is written.
      {{"--case", ph, "--seed", "42,109,16", "--seed", "72,85,21", "--offscreen", "64x64", "--run",
        "--out", out.string()},
       1,
       "seed"},
  };
  for (const Bad& b : bad) {
    auto ran = hes_test::run(bin("hes-view"), b.args);
    EXPECT_EQ(ran.exitCode, b.exit) << b.args.back() << ": " << ran.err;
    EXPECT_NE(ran.err.find(b.says), std::string::npos) << ran.err;
  }
  EXPECT_FALSE(fs::exists(out / "liver.osgt"));
}
