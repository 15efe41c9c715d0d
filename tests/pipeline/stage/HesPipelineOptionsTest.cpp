// hes-pipeline's user-facing options: phantom, --case, --truth, --keep, --input and the bundled
// phantom preset, run as a user runs them.
#include <gtest/gtest.h>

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

nlohmann::json readJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

std::string quoted(const fs::path& path) {
  return "'" + path.string() + "'";
}

// The phantom with its default seed, written once for the tests that segment it (about 1 s).
const fs::path& phantomCase() {
  static hes_test::TempDir dir;
  static const fs::path folder = [] {
    const fs::path out = dir / "phantom";
    auto made = pipeline({"phantom", out.string()});
    EXPECT_EQ(made.exitCode, 0) << made.err;
    return out;
  }();
  return folder;
}

// A bright ellipsoid (semi-axes 18, 14, 15 mm) in a dark 48x40x20 grid of 1x1x2 mm.
fs::path writeBlob(const hes_test::TempDir& dir) {
  hp::VolumeGeometry g;
  g.dims = {48, 40, 20};
  g.spacing = {1.0, 1.0, 2.0};
  g.origin = {5.0, -3.0, 11.0};
  auto image = hp::ImageVolume::create(g, 10.0f);
  for (int k = 0; k < 20; ++k)
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 48; ++i) {
        const glm::dvec3 d((i - 24) / 18.0, (j - 20) / 14.0, (k - 10) * 2.0 / 15.0);
        if (glm::dot(d, d) < 1.0) image->at(i, j, k) = 200.0f;
      }
  const fs::path file = dir / "blob.mha";
  EXPECT_FALSE(hp::writeMetaImage(*image, file));
  return file;
}

std::vector<std::string> segmentBlob(const fs::path& volume, const fs::path& out) {
  return {"segment",  "--volume", volume.string(), "--seed",  "24,20,10", "--seed",
          "20,20,10", "--seed",   "28,20,10",      "--lower", "100",      "--upper",
          "300",      "--out",    out.string(),    "--quiet"};
}

}  // namespace

TEST(HesPipelineOptions, PhantomWritesACaseAndRefusesAFolderInUse) {
  hes_test::TempDir dir;
  const fs::path out = dir / "ph";
  auto made = pipeline({"phantom", out.string(), "--seed", "7"});
  ASSERT_EQ(made.exitCode, 0) << made.err;
  EXPECT_NE(made.out.find("window ["), std::string::npos) << made.out;
  EXPECT_TRUE(fs::is_regular_file(out / "liver_mask.mha"));
  EXPECT_TRUE(fs::is_regular_file(out / "dicom" / "IM0001.dcm"));
  const auto info = readJson(out / "case.json");
  EXPECT_EQ(info["phantom_seed"].get<int>(), 7);
  EXPECT_EQ(info["seeds_ijk"].size(), 3u);

  auto again = pipeline({"phantom", out.string()});
  EXPECT_NE(again.exitCode, 0);
  EXPECT_NE(again.err.find("not empty"), std::string::npos) << again.err;
  EXPECT_EQ(readJson(out / "case.json")["phantom_seed"].get<int>(), 7);  // left alone

  hes_test::writeText(dir / "file", "x");
  auto onFile = pipeline({"phantom", (dir / "file").string()});
  EXPECT_NE(onFile.exitCode, 0);
  EXPECT_NE(onFile.err.find("not a folder"), std::string::npos) << onFile.err;

  auto badSeed = pipeline({"phantom", (dir / "other").string(), "--seed", "many"});
  EXPECT_NE(badSeed.exitCode, 0);
  EXPECT_FALSE(fs::exists(dir / "other"));

  fs::create_directory(dir / "empty");
  EXPECT_EQ(pipeline({"phantom", (dir / "empty").string()}).exitCode, 0);
}

TEST(HesPipelineOptions, SegmentsThePhantomCaseWithDiceAndKeepsEveryStage) {
  hes_test::TempDir dir;
  auto result =
      pipeline({"segment", "--case", phantomCase().string(), "--out", (dir / "mask.mha").string(),
                "--mesh", (dir / "liver.stl").string(), "--report", (dir / "r.json").string(),
                "--keep", (dir / "keep").string(), "--quiet"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.out.find("Dice 0.9"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("liver_mask.mha"), std::string::npos) << result.out;

  const auto report = readJson(dir / "r.json");
  EXPECT_GE(report["dice"].get<double>(), 0.95);  // the issue's target on the phantom
  EXPECT_LE(report["dice"].get<double>(), 1.0);
  const auto info = readJson(phantomCase() / "case.json");
  const double truthMl = info["liver_ml"].get<double>();
  EXPECT_NEAR(report["truth_volume_ml"].get<double>(), truthMl, 0.06);
  EXPECT_NEAR(report["volume_ml"].get<double>(), truthMl, 0.1 * truthMl);
  ASSERT_EQ(report["stages"].size(), 3u);
  EXPECT_EQ(report["stages"][0]["name"], "dicom");
  std::string seeds;  // as case.json holds them
  for (const auto& seed : info["seeds_ijk"]) {
    seeds += (seeds.empty() ? "" : ";") + std::to_string(seed[0].get<int>()) + "," +
             std::to_string(seed[1].get<int>()) + "," + std::to_string(seed[2].get<int>());
  }
  EXPECT_EQ(report["stages"][1]["parameters"]["seeds"], seeds);

  // --keep: every stage's output, readable by the MetaImage and STL readers.
  auto image = hp::readImageVolume(dir / "keep" / "01-dicom.mha");
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<hp::ImageVolume>>(image));
  auto kept = hp::readLabelVolume(dir / "keep" / "02-levelset.mha");
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<hp::LabelVolume>>(kept));
  auto mask = hp::readLabelVolume(dir / "mask.mha");
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<hp::LabelVolume>>(mask));
  EXPECT_EQ(std::get<sg::ref_ptr<hp::LabelVolume>>(kept)->voxels,
            std::get<sg::ref_ptr<hp::LabelVolume>>(mask)->voxels);
  EXPECT_TRUE(std::get<sg::ref_ptr<hp::ImageVolume>>(image)->geometry.sameGrid(
      std::get<sg::ref_ptr<hp::LabelVolume>>(mask)->geometry, 1e-6));
  EXPECT_EQ(fs::file_size(dir / "keep" / "03-surface.stl"), fs::file_size(dir / "liver.stl"));
}

TEST(HesPipelineOptions, TruthOfAMaskAgainstItselfIsOneAndAgainstAShiftedCopyLess) {
  hes_test::TempDir dir;
  const auto blob = writeBlob(dir);
  ASSERT_EQ(pipeline(segmentBlob(blob, dir / "first.mha")).exitCode, 0);
  auto first = hp::readLabelVolume(dir / "first.mha");
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<hp::LabelVolume>>(first));
  const auto& m = *std::get<sg::ref_ptr<hp::LabelVolume>>(first);

  auto self = segmentBlob(blob, dir / "second.mha");
  self.insert(self.end(),
              {"--truth", (dir / "first.mha").string(), "--report", (dir / "r.json").string()});
  auto same = pipeline(self);
  ASSERT_EQ(same.exitCode, 0) << same.err;
  EXPECT_NE(same.out.find("Dice 1.0000"), std::string::npos) << same.out;
  EXPECT_EQ(readJson(dir / "r.json")["dice"].get<double>(), 1.0);

  // The same mask two voxels along i: the overlap loses two columns of each side.
  auto shifted = hp::LabelVolume::create(m.geometry, std::uint8_t(0));
  std::size_t inside = 0, kept = 0;
  for (int k = 0; k < m.geometry.dims.z; ++k)
    for (int j = 0; j < m.geometry.dims.y; ++j)
      for (int i = 0; i < m.geometry.dims.x; ++i) {
        inside += m.at(i, j, k) != 0;
        if (i + 2 < m.geometry.dims.x && m.at(i, j, k)) {
          shifted->at(i + 2, j, k) = 1;
          kept += m.at(i + 2, j, k) != 0;
        }
      }
  ASSERT_GT(inside, 20u);  // any real mask will do: this tests the comparison
  ASSERT_FALSE(hp::writeMetaImage(*shifted, dir / "shifted.mha"));
  auto other = segmentBlob(blob, dir / "third.mha");
  other.insert(other.end(),
               {"--truth", (dir / "shifted.mha").string(), "--report", (dir / "r.json").string()});
  auto less = pipeline(other);
  ASSERT_EQ(less.exitCode, 0) << less.err;
  const auto report = readJson(dir / "r.json");
  EXPECT_NEAR(report["dice"].get<double>(), double(kept) / double(inside), 1e-9);
  EXPECT_LT(report["dice"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(report["volume_ml"].get<double>(), double(inside) * 2.0 / 1000.0);
  EXPECT_DOUBLE_EQ(report["truth_volume_ml"].get<double>(), double(inside) * 2.0 / 1000.0);
}

TEST(HesPipelineOptions, TruthMayBeADicomSeriesOfAMask) {
  // IRCADb's truth is a DICOM series; any series on the grid stands in for one here: the
  // phantom's own image, non-zero nearly everywhere, so the liver covers a small part of it.
  hes_test::TempDir dir;
  auto result = pipeline({"segment", "--case", phantomCase().string(), "--truth",
                          (phantomCase() / "dicom").string(), "--out", (dir / "m.mha").string(),
                          "--report", (dir / "r.json").string(), "--quiet"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto report = readJson(dir / "r.json");
  EXPECT_GT(report["dice"].get<double>(), 0.0);
  EXPECT_LT(report["dice"].get<double>(), 0.5);
  EXPECT_GT(report["truth_volume_ml"].get<double>(), 2.0 * report["volume_ml"].get<double>());
}

TEST(HesPipelineOptions, BadTruthAndCaseAreRefusedBeforeAnythingIsWritten) {
  hes_test::TempDir dir;
  const auto blob = writeBlob(dir);
  const auto out = dir / "mask.mha";

  auto missing = segmentBlob(blob, out);
  missing.insert(missing.end(), {"--truth", (dir / "nothing.mha").string()});
  auto noTruth = pipeline(missing);
  EXPECT_NE(noTruth.exitCode, 0);
  EXPECT_NE(noTruth.err.find("nothing.mha"), std::string::npos) << noTruth.err;

  // A mask on another grid: a voxelwise Dice would mean nothing.
  hp::VolumeGeometry g;
  g.dims = {8, 8, 8};
  ASSERT_FALSE(hp::writeMetaImage(*hp::LabelVolume::create(g, std::uint8_t(1)), dir / "small.mha"));
  auto otherGrid = segmentBlob(blob, out);
  otherGrid.insert(otherGrid.end(), {"--truth", (dir / "small.mha").string()});
  auto grid = pipeline(otherGrid);
  EXPECT_NE(grid.exitCode, 0);
  EXPECT_NE(grid.err.find("small.mha"), std::string::npos) << grid.err;
  EXPECT_NE(grid.err.find("grid"), std::string::npos) << grid.err;

  auto noCase = pipeline({"segment", "--case", dir.path().string(), "--out", out.string()});
  EXPECT_NE(noCase.exitCode, 0);
  EXPECT_NE(noCase.err.find("case.json"), std::string::npos) << noCase.err;

  fs::create_directory(dir / "bad");
  hes_test::writeText(dir / "bad" / "case.json",
                      R"({"series": "dicom/", "lower": 1, "upper": 2, "seeds_ijk": [[1, 2]]})");
  auto badCase = pipeline({"segment", "--case", (dir / "bad").string(), "--out", out.string()});
  EXPECT_NE(badCase.exitCode, 0);
  EXPECT_NE(badCase.err.find("seeds_ijk"), std::string::npos) << badCase.err;

  hes_test::writeText(dir / "bad" / "case.json", "{\"series\": ");
  auto syntax = pipeline({"segment", "--case", (dir / "bad").string(), "--out", out.string()});
  EXPECT_NE(syntax.exitCode, 0);
  EXPECT_NE(syntax.err.find("case.json"), std::string::npos) << syntax.err;

  auto noWindow = pipeline({"segment", "--volume", blob.string(), "--seed", "1,1,1", "--seed",
                            "2,2,2", "--seed", "3,3,3", "--out", out.string()});
  EXPECT_NE(noWindow.exitCode, 0);
  EXPECT_NE(noWindow.err.find("--lower"), std::string::npos) << noWindow.err;

  EXPECT_FALSE(fs::exists(out));
}

TEST(HesPipelineOptions, KeepSavesTheStagesThatRanWhenALaterOneFails) {
  hes_test::TempDir dir;
  const auto blob = writeBlob(dir);
  auto args = segmentBlob(blob, dir / "mask.mha");
  args[4] = "99,1,1";  // outside the grid: the level set fails after the volume was read
  args.insert(args.end(), {"--keep", (dir / "keep").string()});
  auto result = pipeline(args);
  EXPECT_NE(result.exitCode, 0);
  EXPECT_TRUE(fs::is_regular_file(dir / "keep" / "01-volume.mha"));
  EXPECT_FALSE(fs::exists(dir / "keep" / "02-levelset.mha"));
  EXPECT_FALSE(fs::exists(dir / "mask.mha"));

  hes_test::writeText(dir / "file", "x");
  auto badKeep = segmentBlob(blob, dir / "mask.mha");
  badKeep.insert(badKeep.end(), {"--keep", (dir / "file").string()});
  auto refused = pipeline(badKeep);
  EXPECT_NE(refused.exitCode, 0);
  EXPECT_NE(refused.err.find("--keep"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(dir / "mask.mha"));
}

TEST(HesPipelineOptions, ThePhantomPresetMatchesThePhantomAndRunsOnAnotherFolder) {
  const fs::path preset = hes_test::sourceDir() / "pipeline" / "presets" / "phantom.json";
  ASSERT_TRUE(fs::is_regular_file(preset)) << preset;
  // The preset's seeds and window are the default phantom's, so the two cannot drift apart.
  const auto info = readJson(phantomCase() / "case.json");
  const auto chain = readJson(preset)["stages"];
  ASSERT_EQ(chain.size(), 3u);
  EXPECT_EQ(chain[1]["parameters"]["seeds"], info["seeds_ijk"]);
  EXPECT_EQ(chain[1]["parameters"]["lower"].get<double>(), info["lower"].get<double>());
  EXPECT_EQ(chain[1]["parameters"]["upper"].get<double>(), info["upper"].get<double>());

  // Relative paths in a preset are relative to the current folder: run it from a fresh one.
  hes_test::TempDir dir;
  const std::string command = "cd " + quoted(dir.path()) + " && exec " +
                              quoted(hes_test::binDir() / "hes-pipeline") + " run " +
                              quoted(preset) + " --input " + quoted(phantomCase() / "dicom") +
                              " --keep kept --report out/r.json --quiet";
  auto result = hes_test::run("/bin/sh", {"-c", command});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_GT(fs::file_size(dir / "out" / "liver.stl"), 84u + 50u * 1000u);
  auto mask = hp::readLabelVolume(dir / "out" / "liver_mask.mha");
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<hp::LabelVolume>>(mask));
  auto truth = hp::readLabelVolume(phantomCase() / "liver_mask.mha");
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<hp::LabelVolume>>(truth));
  const auto& a = std::get<sg::ref_ptr<hp::LabelVolume>>(mask)->voxels;
  const auto& b = std::get<sg::ref_ptr<hp::LabelVolume>>(truth)->voxels;
  ASSERT_EQ(a.size(), b.size());
  std::size_t both = 0, sum = 0;
  for (std::size_t n = 0; n < a.size(); ++n) {
    both += a[n] && b[n];
    sum += (a[n] != 0) + (b[n] != 0);
  }
  EXPECT_GE(2.0 * double(both) / double(sum), 0.95);
  for (const char* kept : {"01-dicom.mha", "02-levelset.mha", "03-surface.stl"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / "kept" / kept)) << kept;
  }
  EXPECT_EQ(readJson(dir / "out" / "r.json")["stages"].size(), 3u);
}

TEST(HesPipelineOptions, InputNeedsAFirstStageThatReadsAFile) {
  hes_test::TempDir dir;
  hes_test::writeText(dir / "p.json", R"({"stages":[{"stage":"surface"}]})");
  auto result = pipeline({"run", (dir / "p.json").string(), "--input", "x", "--quiet"});
  EXPECT_NE(result.exitCode, 0);
  EXPECT_NE(result.err.find("reads no folder or file"), std::string::npos) << result.err;

  // --input replaces the volume stage's file: the message names the file given, not the preset's.
  hes_test::writeText(dir / "v.json",
                      R"({"stages":[{"stage":"volume","parameters":{"file":"a.mha"}}]})");
  auto replaced = pipeline(
      {"run", (dir / "v.json").string(), "--input", (dir / "given.mha").string(), "--quiet"});
  EXPECT_NE(replaced.exitCode, 0);
  EXPECT_NE(replaced.err.find("given.mha"), std::string::npos) << replaced.err;
}
