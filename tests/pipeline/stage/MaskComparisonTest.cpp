// Dice and volumes of hes-pipeline's --truth, and the case.json reader of --case.
#include <gtest/gtest.h>

#include "CaseFile.h"
#include "MaskComparison.h"
#include "hes_test/TestEnvironment.h"

namespace fs = std::filesystem;
namespace hp = hes::pipeline;

namespace {

sg::ref_ptr<hp::LabelVolume> cube(int from, int to) {
  hp::VolumeGeometry g;
  g.dims = {10, 10, 10};
  g.spacing = {1.0, 2.0, 0.5};
  auto mask = hp::LabelVolume::create(g, std::uint8_t(0));
  for (int k = from; k < to; ++k)
    for (int j = from; j < to; ++j)
      for (int i = from; i < to; ++i)
        mask->at(i, j, k) = 1;
  return mask;
}

}  // namespace

TEST(MaskComparison, DiceAndVolumes) {
  auto a = cube(2, 6);  // 64 voxels of 1 mm^3
  auto self = std::get<hp::MaskComparison>(hp::compareMasks(*a, *a, "a"));
  EXPECT_EQ(self.dice, 1.0);
  EXPECT_DOUBLE_EQ(self.volumeMl, 0.064);
  EXPECT_DOUBLE_EQ(self.truthVolumeMl, 0.064);

  auto b = cube(3, 7);  // overlap 3^3 = 27
  auto shifted = std::get<hp::MaskComparison>(hp::compareMasks(*a, *b, "b"));
  EXPECT_DOUBLE_EQ(shifted.dice, 2.0 * 27.0 / 128.0);

  auto disjoint = std::get<hp::MaskComparison>(hp::compareMasks(*cube(0, 2), *cube(5, 8), "c"));
  EXPECT_EQ(disjoint.dice, 0.0);
  auto empty = std::get<hp::MaskComparison>(hp::compareMasks(*cube(0, 0), *cube(0, 0), "e"));
  EXPECT_EQ(empty.dice, 1.0);

  auto other = cube(2, 6);
  other->geometry.origin.x += 5.0;
  auto refused = hp::compareMasks(*a, *other, "truth.mha");
  ASSERT_TRUE(std::holds_alternative<sg::Diagnostic>(refused));
  EXPECT_NE(std::get<sg::Diagnostic>(refused).format().find("truth.mha"), std::string::npos);
}

TEST(CaseFile, ReadsTheSharedCases) {
  const fs::path chaos = hes_test::sharedData() / "chaos-mr-t2spir-1";
  const fs::path ircadb = hes_test::sharedData() / "ircadb-ct-1.17";
  if (!fs::exists(chaos / "case.json") || !fs::exists(ircadb / "case.json")) {
    GTEST_SKIP() << "no shared data";
  }
  auto read = hp::readCaseFile(chaos);
  ASSERT_TRUE(std::holds_alternative<hp::CaseFile>(read))
      << std::get<sg::Diagnostic>(read).format();
  const auto& c = std::get<hp::CaseFile>(read);
  EXPECT_EQ(c.series, chaos / "dicom/");
  ASSERT_EQ(c.seeds.size(), 3u);
  EXPECT_EQ(c.seeds[0], glm::ivec3(30, 119, 18));
  EXPECT_EQ(c.lower, 176.0);
  EXPECT_EQ(c.upper, 593.2);
  EXPECT_EQ(c.groundTruth, chaos / "liver_mask.mha");  // the note after the path is dropped

  auto ct = hp::readCaseFile(ircadb);
  ASSERT_TRUE(std::holds_alternative<hp::CaseFile>(ct));
  EXPECT_EQ(std::get<hp::CaseFile>(ct).groundTruth, ircadb / "liver_mask_dicom/");
}

TEST(CaseFile, RefusesBadCases) {
  hes_test::TempDir dir;
  const auto message = [&](const std::string& text) {
    hes_test::writeText(dir / "case.json", text);
    auto read = hp::readCaseFile(dir.path());
    return std::holds_alternative<sg::Diagnostic>(read) ? std::get<sg::Diagnostic>(read).format()
                                                        : std::string("accepted");
  };
  const std::string seeds = R"("seeds_ijk": [[1,2,3],[4,5,6],[7,8,9]])";
  EXPECT_NE(message("[1, 2]").find("object"), std::string::npos);
  EXPECT_NE(message(R"({"lower": 1, "upper": 2, )" + seeds + "}").find("series"),
            std::string::npos);
  EXPECT_NE(message(R"({"series": "d", "lower": "a", "upper": 2, )" + seeds + "}").find("lower"),
            std::string::npos);
  EXPECT_NE(
      message(
          R"({"series": "d", "lower": 1, "upper": 2, "seeds_ijk": [[1,2,3.5],[4,5,6],[7,8,9]]})")
          .find("seeds_ijk"),
      std::string::npos);
  EXPECT_NE(
      message(
          R"({"series": "d", "lower": 1, "upper": 2, "seeds_ijk": [[1,2,3],[4,5,6],[7,8,99999999999]]})")
          .find("out of range"),
      std::string::npos);
  EXPECT_NE(message("{\"series\": \"d\",").find("case.json"), std::string::npos);
  EXPECT_EQ(message(R"({"series": "d", "lower": 1, "upper": 2, )" + seeds + "}"), "accepted");
  EXPECT_NE(hp::readCaseFile(dir / "nowhere").index(), 0u);
}
