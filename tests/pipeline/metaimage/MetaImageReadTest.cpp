#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "hes_test/TestEnvironment.h"
#include "pipeline/io/MetaImage.h"

#ifdef HES_TEST_HAVE_DCMTK
#include <dcmtk/dcmdata/dctk.h>
#endif

using namespace hes::pipeline;

namespace {

const std::filesystem::path kCase = "chaos-mr-t2spir-1";

template <class T>
T get(std::variant<T, sg::Diagnostic>&& r) {
  if (auto* e = std::get_if<sg::Diagnostic>(&r)) ADD_FAILURE() << e->format();
  return std::holds_alternative<T>(r) ? std::get<T>(r) : T{};
}

#ifdef HES_TEST_HAVE_DCMTK
// The series' grid from its geometry tags: the first slice along the normal is the origin.
VolumeGeometry dicomGrid(const std::filesystem::path& folder) {
  VolumeGeometry g;
  std::vector<glm::dvec3> positions;
  glm::dvec3 row{}, col{};
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    DcmFileFormat file;
    if (file.loadFile(entry.path().c_str()).bad()) continue;
    DcmDataset* ds = file.getDataset();
    glm::dvec3 p;
    double iop[6], ps[2];
    Uint16 rows = 0, cols = 0;
    for (unsigned i = 0; i < 3; ++i)
      ds->findAndGetFloat64(DCM_ImagePositionPatient, p[int(i)], i);
    for (unsigned i = 0; i < 6; ++i)
      ds->findAndGetFloat64(DCM_ImageOrientationPatient, iop[i], i);
    for (unsigned i = 0; i < 2; ++i)
      ds->findAndGetFloat64(DCM_PixelSpacing, ps[i], i);
    ds->findAndGetUint16(DCM_Rows, rows);
    ds->findAndGetUint16(DCM_Columns, cols);
    row = {iop[0], iop[1], iop[2]};
    col = {iop[3], iop[4], iop[5]};
    // PixelSpacing is (row spacing, column spacing): j first.
    g.spacing = {ps[1], ps[0], 0.0};
    g.dims = {cols, rows, 0};
    positions.push_back(p);
  }
  const glm::dvec3 normal = glm::cross(row, col);
  std::sort(positions.begin(), positions.end(),
            [&](auto& a, auto& b) { return glm::dot(a, normal) < glm::dot(b, normal); });
  g.dims.z = int(positions.size());
  g.spacing.z = glm::dot(positions.back() - positions.front(), normal) / (positions.size() - 1);
  g.origin = positions.front();
  g.direction = glm::dmat3(row, col, normal);
  return g;
}
#endif

}  // namespace

TEST(MetaImageRead, RealLiverMask) {
  const auto dir = hes_test::sharedData() / kCase;
  auto mask = get(readLabelVolume(dir / "liver_mask.mha"));
  ASSERT_TRUE(mask);
  const VolumeGeometry& g = mask->geometry;
  EXPECT_EQ(g.dims, glm::ivec3(256, 256, 37));
  EXPECT_DOUBLE_EQ(g.spacing.x, 1.25);
  EXPECT_DOUBLE_EQ(g.spacing.y, 1.25);
  EXPECT_DOUBLE_EQ(g.spacing.z, 7.7);
  EXPECT_DOUBLE_EQ(g.origin.x, -192.653687);
  EXPECT_DOUBLE_EQ(g.origin.y, -118.088715);
  EXPECT_DOUBLE_EQ(g.origin.z, -77.092163);
  EXPECT_EQ(g.direction, glm::dmat3(1.0));

  std::ifstream in(dir / "case.json");
  const auto info = nlohmann::json::parse(in);
  const auto liver = std::count(mask->voxels.begin(), mask->voxels.end(), std::uint8_t(1));
  EXPECT_EQ(liver, info["liver_voxels"].get<long>());
  EXPECT_EQ(liver + std::count(mask->voxels.begin(), mask->voxels.end(), std::uint8_t(0)),
            std::ptrdiff_t(mask->voxels.size()));
  EXPECT_EQ(g.dims.x, info["dims"][0].get<int>());
  EXPECT_EQ(g.dims.z, info["dims"][2].get<int>());
  EXPECT_NEAR(g.spacing.z, info["spacing_mm"][2].get<double>(), 1e-6);

  // As an image the same file gives the same 0/1 values.
  auto image = get(readImageVolume(dir / "liver_mask.mha"));
  ASSERT_TRUE(image);
  EXPECT_TRUE(image->geometry.sameGrid(g, 0.0));
  EXPECT_EQ(std::count(image->voxels.begin(), image->voxels.end(), 1.0f), liver);
}

#ifdef HES_TEST_HAVE_DCMTK
TEST(MetaImageRead, LiverMaskHasTheGridOfItsDicomSeries) {
  const auto dir = hes_test::sharedData() / kCase;
  auto mask = get(readLabelVolume(dir / "liver_mask.mha"));
  ASSERT_TRUE(mask);
  const VolumeGeometry dicom = dicomGrid(dir / "dicom");
  EXPECT_EQ(dicom.dims, mask->geometry.dims);
  EXPECT_TRUE(mask->geometry.sameGrid(dicom, 1e-3))
      << "dicom origin " << dicom.origin.x << " " << dicom.origin.y << " " << dicom.origin.z
      << " spacing " << dicom.spacing.z;
}
#endif
