#include <gtest/gtest.h>

#include "DicomSeriesReader.h"
#include "DicomTestSupport.h"
#include "hes_test/TestEnvironment.h"

namespace hp = hes::pipeline;
using namespace dicom_test;

namespace {

const fs::path& chaos() {
  static const fs::path p = caseDir("chaos-mr-t2spir-1") / "dicom";
  return p;
}

// Reads and checks that nothing said names the patient; returns the error message.
std::string errorOf(const fs::path& folder, const hp::DicomReadOptions& options = {}) {
  const auto r = hp::readDicomSeries(folder, options);
  expectNoPatientData(messages(r));
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.volume);
  return r.error ? r.error->format() : std::string();
}

TEST(DicomBadInput, MissingSliceIsAGapNamingItsNeighbours) {
  hes_test::TempDir dir;
  copyFiles(chaos(), dir.path());
  fs::remove(dir / "IM0019.dcm");
  const std::string e = errorOf(dir.path());
  EXPECT_TRUE(contains(e, "missing slices")) << e;
  EXPECT_TRUE(contains(e, "IM0018.dcm")) << e;
  EXPECT_TRUE(contains(e, "IM0020.dcm")) << e;
  EXPECT_TRUE(contains(e, "a step of 15.4 mm where the series spacing is 7.7 mm")) << e;
}

TEST(DicomBadInput, TwoSeriesNeedAChoice) {
  hes_test::TempDir dir;
  copyFiles(caseDir("ircadb-ct-1.17") / "dicom", dir / "ct");
  copyFiles(caseDir("ircadb-ct-1.17") / "liver_mask_dicom", dir / "seg");
  const auto list = hp::listDicomSeries(dir.path());
  ASSERT_EQ(list.series.size(), 2u);
  const std::string e = errorOf(dir.path());
  EXPECT_TRUE(contains(e, "2 series")) << e;
  for (const auto& s : list.series) {
    EXPECT_TRUE(contains(e, s.uid + ": 119 slice(s) of 512 x 512, CT")) << e;
  }
  const auto picked = hp::readDicomSeries(dir.path(), {list.series[1].uid});
  expectNoPatientData(messages(picked));
  ASSERT_TRUE(picked.ok()) << picked.error->format();
  EXPECT_EQ(picked.seriesUid, list.series[1].uid);
  EXPECT_EQ(picked.volume->geometry.dims, glm::ivec3(512, 512, 119));
  const std::string unknown = errorOf(dir.path(), {"1.2.3.4"});
  EXPECT_TRUE(contains(unknown, "no series with SeriesInstanceUID 1.2.3.4")) << unknown;
  EXPECT_TRUE(contains(unknown, list.series[0].uid)) << unknown;
}

TEST(DicomBadInput, NonDicomFolderSaysSoAndWarns) {
  hes_test::TempDir dir;
  hes_test::writeText(dir / "a.txt", "not an image\n");
  hes_test::writeText(dir / "b.txt", std::string(4000, 'x'));
  hes_test::writeText(dir / "c.txt", std::string("\x08\x00\x05\x00garbage", 12));
  const auto r = hp::readDicomSeries(dir.path());
  expectNoPatientData(messages(r));
  ASSERT_TRUE(r.error);
  EXPECT_TRUE(contains(r.error->message, "no DICOM files")) << r.error->message;
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_TRUE(contains(r.warnings[0].message, "skipped 3 file(s) that are not DICOM"))
      << r.warnings[0].message;
  EXPECT_TRUE(contains(r.warnings[0].message, "a.txt")) << r.warnings[0].message;
}

TEST(DicomBadInput, StrayFilesBesideASeriesOnlyWarn) {
  hes_test::TempDir dir;
  copyFiles(chaos(), dir / "series");
  hes_test::writeText(dir / "series" / "README.txt", "notes\n");
  const auto r = hp::readDicomSeries(dir.path());
  ASSERT_TRUE(r.ok()) << r.error->format();
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_TRUE(contains(r.warnings[0].message, "README.txt")) << r.warnings[0].message;
  EXPECT_EQ(r.volume->geometry.dims.z, 37);
}

TEST(DicomBadInput, TruncatedSliceIsAnErrorNamingTheFile) {
  hes_test::TempDir dir;
  copyFiles(chaos(), dir.path());
  const fs::path cut = dir / "IM0010.dcm";
  fs::resize_file(cut, fs::file_size(cut) / 2);
  const std::string e = errorOf(dir.path());
  EXPECT_TRUE(contains(e, "IM0010.dcm")) << e;
  EXPECT_TRUE(contains(e, "truncated")) << e;
}

TEST(DicomBadInput, FileCutInsideItsHeaderIsAnError) {
  hes_test::TempDir dir;
  copyFiles(chaos(), dir.path());
  fs::resize_file(dir / "IM0003.dcm", 400);
  const std::string e = errorOf(dir.path());
  EXPECT_TRUE(contains(e, "IM0003.dcm")) << e;
  EXPECT_TRUE(contains(e, "header cannot be read")) << e;
}

TEST(DicomBadInput, DuplicatePositionIsAnError) {
  hes_test::TempDir dir;
  copyFiles(chaos(), dir.path());
  fs::copy_file(dir / "IM0005.dcm", dir / "IM0005_copy.dcm");
  const std::string e = errorOf(dir.path());
  EXPECT_TRUE(contains(e, "duplicate slice positions")) << e;
  EXPECT_TRUE(contains(e, "IM0005.dcm")) << e;
  EXPECT_TRUE(contains(e, "IM0005_copy.dcm")) << e;
}

TEST(DicomBadInput, EmptyMissingAndFileInsteadOfFolder) {
  hes_test::TempDir dir;
  EXPECT_TRUE(contains(errorOf(dir.path()), "no DICOM files"));
  EXPECT_TRUE(contains(errorOf(dir / "absent"), "no such folder"));
  const std::string e = errorOf(chaos() / "IM0001.dcm");
  EXPECT_TRUE(contains(e, "not a folder")) << e;
  const auto list = hp::listDicomSeries(dir / "absent");
  ASSERT_TRUE(list.error);
  EXPECT_TRUE(list.series.empty());
}

TEST(DicomBadInput, SingleFileSeriesIsOneSlice) {
  hes_test::TempDir dir;
  fs::copy_file(chaos() / "IM0001.dcm", dir / "only.dcm");
  const auto r = hp::readDicomSeries(dir.path());
  ASSERT_TRUE(r.ok()) << r.error->format();
  EXPECT_EQ(r.volume->geometry.dims, glm::ivec3(256, 256, 1));
  EXPECT_NEAR(r.volume->geometry.spacing.z, 7.7, 1e-9);  // SliceThickness
  EXPECT_NEAR(r.volume->geometry.origin.z, 200.1078, 1e-9);
}

}  // namespace
