#include <gtest/gtest.h>

#include "DicomSliceStack.h"

namespace hd = hes::pipeline::dicom;

namespace {

// Axial slices at the given z, named s<index>.
std::vector<hd::SlicePlacement> axial(const std::vector<double>& zs) {
  std::vector<hd::SlicePlacement> out;
  for (std::size_t i = 0; i < zs.size(); ++i) {
    hd::SlicePlacement p;
    p.name = "s" + std::to_string(i);
    p.position = glm::dvec3(-10.0, 20.0, zs[i]);
    p.orientation = std::array<glm::dvec3, 2>{glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)};
    p.pixelSpacing = glm::dvec2(0.5, 0.8);  // between rows 0.5, between columns 0.8
    out.push_back(p);
  }
  return out;
}

std::string errorOf(const std::variant<hd::SliceStack, sg::Diagnostic>& r) {
  const auto* d = std::get_if<sg::Diagnostic>(&r);
  return d ? d->message : std::string();
}

TEST(DicomSliceStack, SortsAlongTheNormalWhateverTheFileOrder) {
  const auto r = hd::stackSlices("series", axial({4.0, 2.0, 0.0, 6.0}));
  ASSERT_TRUE(std::holds_alternative<hd::SliceStack>(r)) << errorOf(r);
  const auto& s = std::get<hd::SliceStack>(r);
  EXPECT_EQ(s.order, (std::vector<std::size_t>{2, 1, 0, 3}));
  EXPECT_EQ(s.geometry.dims.z, 4);
  EXPECT_DOUBLE_EQ(s.geometry.origin.z, 0.0);
  EXPECT_DOUBLE_EQ(s.geometry.spacing.z, 2.0);
  // PixelSpacing is (row spacing, column spacing): i steps between columns.
  EXPECT_DOUBLE_EQ(s.geometry.spacing.x, 0.8);
  EXPECT_DOUBLE_EQ(s.geometry.spacing.y, 0.5);
  EXPECT_EQ(s.geometry.direction[2], glm::dvec3(0, 0, 1));
  EXPECT_TRUE(s.warnings.empty());
}

TEST(DicomSliceStack, ObliqueNormalIsTheCrossProduct) {
  auto slices = axial({0, 1, 2});
  const double c = std::cos(0.3), s = std::sin(0.3);
  const glm::dvec3 row(1, 0, 0), col(0, c, s), normal(0, -s, c);
  for (std::size_t i = 0; i < slices.size(); ++i) {
    slices[i].orientation = std::array<glm::dvec3, 2>{row, col};
    slices[i].position = glm::dvec3(5, 5, 5) + double(2 - i) * 3.0 * normal;  // reversed files
  }
  const auto r = hd::stackSlices("series", slices);
  ASSERT_TRUE(std::holds_alternative<hd::SliceStack>(r)) << errorOf(r);
  const auto& st = std::get<hd::SliceStack>(r);
  EXPECT_EQ(st.order, (std::vector<std::size_t>{2, 1, 0}));
  EXPECT_NEAR(st.geometry.spacing.z, 3.0, 1e-12);
  EXPECT_NEAR(glm::length(st.geometry.direction[2] - normal), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(st.geometry.direction[1] - col), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(st.geometry.origin - glm::dvec3(5, 5, 5)), 0.0, 1e-12);
}

TEST(DicomSliceStack, GapNamesTheNeighboursAndTheMissingInterval) {
  const auto msg = errorOf(hd::stackSlices("series", axial({0, 1.6, 3.2, 6.4, 8.0})));
  EXPECT_NE(msg.find("missing slices"), std::string::npos) << msg;
  EXPECT_NE(msg.find("3.2 mm (s2)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("6.4 mm (s3)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("about 1 slice"), std::string::npos) << msg;
}

TEST(DicomSliceStack, TwoSlicesWithOneMissingIsAGap) {
  const auto msg = errorOf(hd::stackSlices("series", axial({0, 1.6, 4.8})));
  EXPECT_NE(msg.find("missing slices"), std::string::npos) << msg;
}

TEST(DicomSliceStack, IrregularStepIsRefused) {
  const auto msg = errorOf(hd::stackSlices("series", axial({0, 2, 4, 6.5, 8.5, 10.5})));
  EXPECT_NE(msg.find("irregular slice spacing"), std::string::npos) << msg;
}

TEST(DicomSliceStack, RoundedPositionsOnlyWarn) {
  const auto r = hd::stackSlices("series", axial({0, 7.0, 13.9, 20.9, 27.8, 34.8}));
  ASSERT_TRUE(std::holds_alternative<hd::SliceStack>(r)) << errorOf(r);
  const auto& s = std::get<hd::SliceStack>(r);
  EXPECT_NEAR(s.geometry.spacing.z, 34.8 / 5, 1e-12);
  EXPECT_EQ(s.warnings.size(), 0u);  // 0.1 mm in 7 is under the warning threshold
}

TEST(DicomSliceStack, DuplicatePositionsAreRefused) {
  const auto msg = errorOf(hd::stackSlices("series", axial({0, 2, 2, 4})));
  EXPECT_NE(msg.find("duplicate slice positions"), std::string::npos) << msg;
  EXPECT_NE(msg.find("s1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("s2"), std::string::npos) << msg;
}

TEST(DicomSliceStack, MixedOrientationOrSpacingIsRefused) {
  auto slices = axial({0, 1, 2});
  slices[1].orientation = std::array<glm::dvec3, 2>{glm::dvec3(0, 1, 0), glm::dvec3(1, 0, 0)};
  EXPECT_NE(errorOf(hd::stackSlices("series", slices)).find("mixed orientations"),
            std::string::npos);
  slices = axial({0, 1, 2});
  slices[2].pixelSpacing = glm::dvec2(0.5, 0.5);
  EXPECT_NE(errorOf(hd::stackSlices("series", slices)).find("mixed pixel spacings"),
            std::string::npos);
}

TEST(DicomSliceStack, NotOrthonormalOrientationIsRefused) {
  auto slices = axial({0, 1});
  for (auto& s : slices) {
    s.orientation = std::array<glm::dvec3, 2>{glm::dvec3(1, 0, 0), glm::dvec3(1, 1, 0)};
  }
  EXPECT_NE(errorOf(hd::stackSlices("series", slices)).find("not two orthogonal unit vectors"),
            std::string::npos);
}

TEST(DicomSliceStack, MissingPositionInASeriesIsRefused) {
  auto slices = axial({0, 1, 2});
  slices[1].position.reset();
  EXPECT_NE(errorOf(hd::stackSlices("series", slices)).find("s1 has no ImagePositionPatient"),
            std::string::npos);
}

TEST(DicomSliceStack, SingleSliceTakesTheThickness) {
  auto slices = axial({12.5});
  slices[0].sliceThickness = 3.0;
  auto r = hd::stackSlices("series", slices);
  ASSERT_TRUE(std::holds_alternative<hd::SliceStack>(r)) << errorOf(r);
  EXPECT_DOUBLE_EQ(std::get<hd::SliceStack>(r).geometry.spacing.z, 3.0);
  EXPECT_DOUBLE_EQ(std::get<hd::SliceStack>(r).geometry.origin.z, 12.5);
  slices[0].sliceThickness.reset();
  r = hd::stackSlices("series", slices);
  EXPECT_DOUBLE_EQ(std::get<hd::SliceStack>(r).geometry.spacing.z, 1.0);
}

TEST(DicomSliceStack, GantryTiltShiftWarns) {
  auto slices = axial({0, 1, 2, 3});
  for (std::size_t i = 0; i < slices.size(); ++i)
    slices[i].position->y += 0.5 * double(i);
  const auto r = hd::stackSlices("series", slices);
  ASSERT_TRUE(std::holds_alternative<hd::SliceStack>(r)) << errorOf(r);
  const auto& w = std::get<hd::SliceStack>(r).warnings;
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].message.find("shifted in-plane"), std::string::npos);
}

}  // namespace
