// hes-pipeline as a user runs it: exit codes, messages, the files it writes and those it must not.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"
#include "pipeline/io/MetaImage.h"

namespace fs = std::filesystem;
namespace hp = hes::pipeline;

namespace {

hes_test::CommandResult pipeline(const std::vector<std::string>& args) {
  return hes_test::run((hes_test::binDir() / "hes-pipeline").string(), args);
}

// A bright ellipsoid (semi-axes 24, 18, 15 mm) in a dark 48x40x20 grid of 1x1x2 mm, off origin.
hp::VolumeGeometry ellipsoidGrid() {
  hp::VolumeGeometry g;
  g.dims = {48, 40, 20};
  g.spacing = {1.0, 1.0, 2.0};
  g.origin = {-10.0, 5.0, 30.0};
  return g;
}

fs::path writeEllipsoid(const hes_test::TempDir& dir) {
  auto image = hp::ImageVolume::create(ellipsoidGrid(), 10.0f);
  for (int k = 0; k < 20; ++k)
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 48; ++i) {
        const glm::dvec3 d((i - 24) / 18.0, (j - 20) / 14.0, (k - 10) * 2.0 / 15.0);
        if (glm::dot(d, d) < 1.0) image->at(i, j, k) = 200.0f;
      }
  const fs::path file = dir / "ellipsoid.mha";
  EXPECT_FALSE(hp::writeMetaImage(*image, file));
  return file;
}

std::size_t insideCount(const hp::LabelVolume& mask) {
  std::size_t n = 0;
  for (auto v : mask.voxels)
    n += v != 0;
  return n;
}

nlohmann::json readJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

const std::vector<std::string> kSeeds{"--seed",   "24,20,10", "--seed",
                                      "20,20,10", "--seed",   "28,20,10"};

std::vector<std::string> segmentArgs(const fs::path& volume, const fs::path& out) {
  std::vector<std::string> args{"segment", "--volume", volume.string()};
  args.insert(args.end(), kSeeds.begin(), kSeeds.end());
  args.insert(args.end(), {"--lower", "100", "--upper", "300", "--out", out.string(), "--quiet"});
  return args;
}

}  // namespace

TEST(HesPipelineCommand, StagesListsStagesAndParameters) {
  auto result = pipeline({"stages"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  for (const char* word : {"dicom", "levelset", "surface", "curvature_weight", "iso_value",
                           "required", "ImageVolume -> LabelVolume"}) {
    EXPECT_NE(result.out.find(word), std::string::npos) << word << "\n" << result.out;
  }
}

TEST(HesPipelineCommand, SegmentsASyntheticVolumeAndReports) {
  hes_test::TempDir dir;
  const auto volume = writeEllipsoid(dir);
  auto args = segmentArgs(volume, dir / "mask.mha");
  args.insert(args.end(),
              {"--report", (dir / "r.json").string(), "--mesh", (dir / "e.stl").string()});
  auto result = pipeline(args);
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_TRUE(result.err.empty()) << result.err;  // --quiet
  auto mask = hp::readLabelVolume(dir / "mask.mha");
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<hp::LabelVolume>>(mask));
  const auto& m = *std::get<sg::ref_ptr<hp::LabelVolume>>(mask);
  EXPECT_TRUE(m.geometry.sameGrid(ellipsoidGrid(), 1e-6));
  // The ellipsoid holds 4/3 pi 18*14*7.5 voxels, about 7900; the level set should find most.
  EXPECT_GT(insideCount(m), 6500u);
  EXPECT_LT(insideCount(m), 9500u);
  EXPECT_EQ(m.at(24, 20, 10), 1);
  EXPECT_EQ(m.at(2, 2, 2), 0);

  const auto report = readJson(dir / "r.json");
  EXPECT_GT(report["total_ms"].get<double>(), 0.0);
  ASSERT_TRUE(report["stages"].is_array());
  // --volume reads through the volume stage, as --dicom through the dicom stage.
  ASSERT_EQ(report["stages"].size(), 3u);
  EXPECT_EQ(report["stages"][0]["name"], "volume");
  EXPECT_EQ(report["stages"][0]["parameters"]["file"], volume.string());
  EXPECT_EQ(report["stages"][1]["name"], "levelset");
  EXPECT_EQ(report["stages"][2]["name"], "surface");
  EXPECT_GE(report["stages"][1]["ms"].get<double>(), 0.0);
  EXPECT_EQ(report["stages"][1]["counts"]["voxels"].get<double>(), double(insideCount(m)));
  EXPECT_EQ(report["stages"][1]["parameters"]["seeds"], "24,20,10;20,20,10;28,20,10");
  EXPECT_NEAR(report["volume_ml"].get<double>(), double(insideCount(m)) * 2.0 / 1000.0, 1e-9);
  EXPECT_FALSE(report.contains("dice"));  // no --truth
  EXPECT_EQ(report["input_hash"].get<std::string>().size(), 16u);
  EXPECT_TRUE(report["versions"].contains("hes"));
  EXPECT_GT(fs::file_size(dir / "e.stl"), 84u + 50u * 100u);
}

TEST(HesPipelineCommand, SeedsInMillimetres) {
  hes_test::TempDir dir;
  const auto volume = writeEllipsoid(dir);
  // Voxel (24, 20, 10) is at (-10 + 24, 5 + 20, 30 + 20) mm.
  auto result = pipeline({"segment", "--volume", volume.string(), "--seed-mm", "14,25,50",
                          "--seed-mm", "10,25,50", "--seed-mm", "18,25,50", "--lower", "100",
                          "--upper", "300", "--out", (dir / "mask.mha").string(), "--quiet"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  auto mask = hp::readLabelVolume(dir / "mask.mha");
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<hp::LabelVolume>>(mask));
  EXPECT_GT(insideCount(*std::get<sg::ref_ptr<hp::LabelVolume>>(mask)), 6500u);
}

TEST(HesPipelineCommand, RunsAPreset) {
  hes_test::TempDir dir;
  const auto volume = writeEllipsoid(dir);
  // The preset starts from nothing, so a levelset first is a type error, named before running.
  hes_test::writeText(dir / "bad.json", R"({"stages":[{"stage":"levelset"}]})");
  auto bad = pipeline({"run", (dir / "bad.json").string(), "--quiet"});
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_NE(bad.err.find("'levelset' needs an input of type ImageVolume"), std::string::npos)
      << bad.err;

  hes_test::writeText(dir / "syntax.json", "{\"stages\": [");
  auto syntax = pipeline({"run", (dir / "syntax.json").string()});
  EXPECT_NE(syntax.exitCode, 0);
  EXPECT_NE(syntax.err.find("syntax.json"), std::string::npos) << syntax.err;
}

TEST(HesPipelineCommand, RunsTheChaosPresetAndSavesEachOutput) {
  const fs::path series = hes_test::sharedData() / "chaos-mr-t2spir-1" / "dicom";
  if (!fs::is_directory(series)) GTEST_SKIP() << "no shared data at " << series;
  hes_test::TempDir dir;
  const nlohmann::json preset = {
      {"stages",
       {{{"stage", "dicom"}, {"parameters", {{"folder", series.string()}}}},
        {{"stage", "levelset"},
         {"parameters",
          {{"lower", 176.0},
           {"upper", 593.2},
           {"seeds", {{30, 119, 18}, {32, 120, 23}, {40, 123, 28}}},
           {"fill_holes", true}}},
         {"save", (dir / "mask.mha").string()}},
        {{"stage", "surface"},
         {"parameters", {{"smoothing_sigma_mm", 1.25}}},
         {"save", (dir / "liver.stl").string()}}}}};
  hes_test::writeText(dir / "preset.json", preset.dump());
  auto result = pipeline(
      {"run", (dir / "preset.json").string(), "--report", (dir / "r.json").string(), "--quiet"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_TRUE(fs::exists(dir / "mask.mha"));
  EXPECT_GT(fs::file_size(dir / "liver.stl"), 84u + 50u * 1000u);
  const auto report = readJson(dir / "r.json");
  ASSERT_EQ(report["stages"].size(), 3u);
  EXPECT_EQ(report["stages"][1]["parameters"]["seeds"], "30,119,18;32,120,23;40,123,28");
  EXPECT_EQ(report["stages"][2]["parameters"]["smoothing_sigma_mm"], "1.25");
}

TEST(HesPipelineCommand, SegmentsTheChaosSeriesIntoMaskAndMesh) {
  const fs::path caseDir = hes_test::sharedData() / "chaos-mr-t2spir-1";
  if (!fs::exists(caseDir / "case.json")) GTEST_SKIP() << "no shared data at " << caseDir;
  const auto info = readJson(caseDir / "case.json");
  hes_test::TempDir dir;
  std::vector<std::string> args{"segment", "--dicom",
                                (caseDir / info["series"].get<std::string>()).string()};
  for (const auto& s : info["seeds_ijk"]) {
    args.push_back("--seed");
    args.push_back(std::to_string(s[0].get<int>()) + "," + std::to_string(s[1].get<int>()) + "," +
                   std::to_string(s[2].get<int>()));
  }
  char window[64];
  std::snprintf(window, sizeof window, "%.17g", info["lower"].get<double>());
  args.insert(args.end(), {"--lower", window});
  std::snprintf(window, sizeof window, "%.17g", info["upper"].get<double>());
  args.insert(args.end(), {"--upper", window, "--out", (dir / "mask.mha").string(), "--mesh",
                           (dir / "liver.stl").string(), "--report", (dir / "r.json").string()});
  auto result = pipeline(args);
  ASSERT_EQ(result.exitCode, 0) << result.err;
  // stderr is a pipe here: one line per stage, no bar.
  EXPECT_NE(result.err.find("3/3 surface done"), std::string::npos) << result.err;
  EXPECT_EQ(result.err.find('\r'), std::string::npos);

  auto mask = hp::readLabelVolume(dir / "mask.mha");
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<hp::LabelVolume>>(mask));
  const auto& m = *std::get<sg::ref_ptr<hp::LabelVolume>>(mask);
  EXPECT_EQ(m.geometry.dims, glm::ivec3(info["dims"][0].get<int>(), info["dims"][1].get<int>(),
                                        info["dims"][2].get<int>()));
  auto truth = hp::readLabelVolume(caseDir / "liver_mask.mha");
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<hp::LabelVolume>>(truth));
  EXPECT_TRUE(m.geometry.sameGrid(std::get<sg::ref_ptr<hp::LabelVolume>>(truth)->geometry, 1e-3));
  EXPECT_GT(insideCount(m), 1000u);

  // Binary STL: 80-byte header, triangle count, 50 bytes per triangle.
  std::ifstream stl(dir / "liver.stl", std::ios::binary);
  char header[84] = {};
  ASSERT_TRUE(stl.read(header, 84));
  std::uint32_t triangles = 0;
  std::memcpy(&triangles, header + 80, 4);
  EXPECT_GT(triangles, 1000u);
  EXPECT_EQ(fs::file_size(dir / "liver.stl"), 84u + 50u * triangles);
  const auto report = readJson(dir / "r.json");
  EXPECT_EQ(report["stages"][0]["name"], "dicom");
  EXPECT_EQ(report["stages"][2]["counts"]["triangles"].get<double>(), double(triangles));
}

TEST(HesPipelineCommand, BadArgumentsExitNonZeroWithAMessageAndNoOutput) {
  hes_test::TempDir dir;
  const auto volume = writeEllipsoid(dir);
  const auto out = dir / "mask.mha";

  auto twoSeeds = pipeline({"segment", "--volume", volume.string(), "--seed", "1,2,3", "--seed",
                            "4,5,6", "--lower", "1", "--upper", "2", "--out", out.string()});
  EXPECT_NE(twoSeeds.exitCode, 0);
  EXPECT_NE(twoSeeds.err.find("three seeds"), std::string::npos) << twoSeeds.err;

  auto args = segmentArgs(volume, out);
  args[std::find(args.begin(), args.end(), "--lower") - args.begin() + 1] = "300";
  auto window = pipeline(args);
  EXPECT_NE(window.exitCode, 0);
  EXPECT_NE(window.err.find("--lower"), std::string::npos) << window.err;

  auto missing =
      pipeline({"segment", "--dicom", (dir / "nowhere").string(), "--seed", "1,2,3", "--seed",
                "1,2,3", "--seed", "1,2,3", "--lower", "1", "--upper", "2", "--out", out.string()});
  EXPECT_NE(missing.exitCode, 0);
  EXPECT_NE(missing.err.find("nowhere"), std::string::npos) << missing.err;

  auto badSeed = segmentArgs(volume, out);
  badSeed[4] = "24,20";
  auto seed = pipeline(badSeed);
  EXPECT_NE(seed.exitCode, 0);
  EXPECT_NE(seed.err.find("24,20"), std::string::npos) << seed.err;

  // A seed outside the grid fails inside the level set, after the volume was read.
  auto outside = segmentArgs(volume, out);
  outside[4] = "99,20,10";
  auto far = pipeline(outside);
  EXPECT_NE(far.exitCode, 0);
  EXPECT_FALSE(far.err.empty());

  auto badMesh = segmentArgs(volume, out);
  badMesh.insert(badMesh.end(), {"--mesh", (dir / "liver.xyz").string()});
  auto mesh = pipeline(badMesh);
  EXPECT_NE(mesh.exitCode, 0);
  EXPECT_NE(mesh.err.find("liver.xyz"), std::string::npos) << mesh.err;

  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir / "liver.xyz"));
}
