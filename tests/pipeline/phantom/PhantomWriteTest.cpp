#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>

#include "DicomSeriesReader.h"
#include "Phantom.h"
#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"
#include "pipeline/io/MetaImage.h"

namespace {

namespace fs = std::filesystem;
using namespace hes::pipeline;

std::map<std::string, std::string> allFiles(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    std::ifstream in(e.path(), std::ios::binary);
    out[fs::relative(e.path(), root).string()] =
        std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return out;
}

class PhantomWrite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    phantom_ = new Phantom(generatePhantom(PhantomOptions{}));
    dir_ = new hes_test::TempDir();
    error_ = writePhantomCase(*phantom_, dir_->path());
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete phantom_;
  }
  static Phantom* phantom_;
  static hes_test::TempDir* dir_;
  static std::optional<sg::Diagnostic> error_;
};

Phantom* PhantomWrite::phantom_ = nullptr;
hes_test::TempDir* PhantomWrite::dir_ = nullptr;
std::optional<sg::Diagnostic> PhantomWrite::error_;

TEST_F(PhantomWrite, WritesTheCaseFiles) {
  ASSERT_FALSE(error_) << error_->format();
  EXPECT_TRUE(fs::is_regular_file(dir_->path() / "case.json"));
  EXPECT_TRUE(fs::is_regular_file(dir_->path() / "liver_mask.mha"));
  EXPECT_TRUE(fs::is_regular_file(dir_->path() / "dicom" / "IM0001.dcm"));
  EXPECT_TRUE(fs::is_regular_file(dir_->path() / "dicom" / "IM0040.dcm"));
  EXPECT_FALSE(fs::exists(dir_->path() / "dicom" / "IM0041.dcm"));
}

TEST_F(PhantomWrite, TwoRunsAreByteIdentical) {
  ASSERT_FALSE(error_);
  hes_test::TempDir again;
  ASSERT_FALSE(writePhantomCase(generatePhantom(PhantomOptions{}), again.path()));
  const auto a = allFiles(dir_->path()), b = allFiles(again.path());
  ASSERT_EQ(a.size(), 42u);
  EXPECT_TRUE(a == b);

  // Another seed: other noise and other UIDs.
  PhantomOptions other;
  other.seed = 99;
  hes_test::TempDir third;
  ASSERT_FALSE(writePhantomCase(generatePhantom(other), third.path()));
  const auto c = allFiles(third.path());
  EXPECT_NE(a.at("dicom/IM0001.dcm"), c.at("dicom/IM0001.dcm"));
  EXPECT_EQ(a.at("liver_mask.mha"), c.at("liver_mask.mha"));
}

TEST_F(PhantomWrite, DicomSeriesReadsBackAsThePhantom) {
  ASSERT_FALSE(error_);
  const DicomReadResult r = readDicomSeries(dir_->path() / "dicom");
  ASSERT_TRUE(r.ok()) << r.error->format();
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(r.modality, "MR");
  EXPECT_EQ(r.seriesUid.rfind("2.25.", 0), 0u);
  EXPECT_LE(r.seriesUid.size(), 64u);
  const VolumeGeometry& g = r.volume->geometry;
  const VolumeGeometry& want = phantom_->image->geometry;
  EXPECT_EQ(g.dims, want.dims);
  EXPECT_TRUE(g.sameGrid(want, 1e-6)) << g.origin.x << " " << g.origin.y << " " << g.origin.z;
  EXPECT_TRUE(r.volume->voxels == phantom_->image->voxels);
}

TEST_F(PhantomWrite, MaskReadsBackOnTheSameGrid) {
  ASSERT_FALSE(error_);
  auto read = readLabelVolume(dir_->path() / "liver_mask.mha");
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<LabelVolume>>(read));
  const auto& mask = std::get<sg::ref_ptr<LabelVolume>>(read);
  EXPECT_TRUE(mask->geometry.sameGrid(phantom_->image->geometry, 1e-6));
  EXPECT_TRUE(mask->voxels == phantom_->truth->voxels);
}

TEST_F(PhantomWrite, CaseJsonHasTheSharedCasesKeys) {
  ASSERT_FALSE(error_);
  std::ifstream in(dir_->path() / "case.json");
  const auto j = nlohmann::json::parse(in);
  const Phantom& p = *phantom_;
  EXPECT_EQ(j.at("series"), "dicom/");
  EXPECT_EQ(j.at("modality"), "MR");
  EXPECT_EQ(j.at("dims"), nlohmann::json({192, 192, 40}));
  EXPECT_EQ(j.at("spacing_mm"), nlohmann::json({1.5, 1.5, 6.0}));
  EXPECT_EQ(j.at("lower").get<double>(), p.lower);
  EXPECT_EQ(j.at("upper").get<double>(), p.upper);
  EXPECT_EQ(j.at("liver_voxels").get<long>(),
            long(std::count(p.truth->voxels.begin(), p.truth->voxels.end(), 1)));
  EXPECT_EQ(j.at("ground_truth").get<std::string>().rfind("liver_mask.mha", 0), 0u);
  ASSERT_EQ(j.at("seeds_ijk").size(), 3u);
  for (std::size_t s = 0; s < 3; ++s) {
    EXPECT_EQ(j["seeds_ijk"][s], nlohmann::json({p.seeds[s].x, p.seeds[s].y, p.seeds[s].z}));
  }
}

TEST(PhantomWriteErrors, UnwritableFolderIsAnErrorNamingIt) {
  hes_test::TempDir dir;
  hes_test::writeText(dir / "file", "not a folder");
  PhantomOptions small;
  small.dims = {16, 16, 4};
  auto error = writePhantomCase(generatePhantom(small), dir / "file" / "case");
  ASSERT_TRUE(error);
  EXPECT_NE(error->format().find("file"), std::string::npos) << error->format();
  EXPECT_TRUE(writePhantomCase(Phantom{}, dir / "empty").has_value());
}

TEST(PhantomWriteErrors, RewritingReplacesAnEarlierPhantomButNotForeignFiles) {
  hes_test::TempDir dir;
  PhantomOptions big, small;
  big.dims = {16, 16, 8};
  small.dims = {16, 16, 4};
  ASSERT_FALSE(writePhantomCase(generatePhantom(big), dir.path()));
  ASSERT_FALSE(writePhantomCase(generatePhantom(small), dir.path()));
  EXPECT_EQ(allFiles(dir.path() / "dicom").size(), 4u);
  const DicomReadResult r = readDicomSeries(dir.path() / "dicom");
  ASSERT_TRUE(r.ok()) << r.error->format();
  EXPECT_EQ(r.volume->geometry.dims, glm::ivec3(16, 16, 4));

  hes_test::writeText(dir / "dicom" / "other.dcm", "someone else's");
  auto error = writePhantomCase(generatePhantom(small), dir.path());
  ASSERT_TRUE(error);
  EXPECT_NE(error->format().find("other.dcm"), std::string::npos) << error->format();
  EXPECT_TRUE(fs::exists(dir / "dicom" / "other.dcm"));
}

TEST(MakePhantomCommand, WritesACaseAndRejectsBadArguments) {
  const std::string program = (hes_test::binDir() / "hes-make-phantom").string();
  hes_test::TempDir dir;
  const auto ok = hes_test::run(program, {(dir / "case").string(), "--seed", "5"});
  ASSERT_EQ(ok.exitCode, 0) << ok.err;
  std::ifstream in(dir / "case" / "case.json");
  EXPECT_EQ(nlohmann::json::parse(in).at("phantom_seed").get<int>(), 5);
  // Another process writes the same bytes: nothing depends on the time or the process.
  ASSERT_EQ(hes_test::run(program, {(dir / "again").string(), "--seed", "5"}).exitCode, 0);
  EXPECT_TRUE(allFiles(dir / "case") == allFiles(dir / "again"));

  EXPECT_EQ(hes_test::run(program, {}).exitCode, 2);
  EXPECT_EQ(hes_test::run(program, {(dir / "x").string(), "--seed", "many"}).exitCode, 2);
  EXPECT_EQ(hes_test::run(program, {(dir / "y").string(), "--seed", "4294967296"}).exitCode, 2);
  EXPECT_FALSE(fs::exists(dir / "x"));
  hes_test::writeText(dir / "file", "");
  const auto bad = hes_test::run(program, {(dir / "file" / "case").string()});
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.err.find("file"), std::string::npos) << bad.err;
}

}  // namespace
