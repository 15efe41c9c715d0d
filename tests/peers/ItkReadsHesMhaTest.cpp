// Issue 3, "Checked by: .mha output opened by ITK": MetaImages HES writes open in ITK 5.2's
// itk::ImageFileReader with the same grid and voxels, and MetaImages ITK writes (compressed or
// not) open in HES the same way.
#include <gtest/gtest.h>
#include <itkImageFileReader.h>
#include <itkImageFileWriter.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <variant>

#include "ItkVolume.h"
#include "hes_test/TestEnvironment.h"
#include "pipeline/io/MetaImage.h"

namespace {

using namespace hes::pipeline;
using hes_peers::ItkFloatImage;
using hes_peers::ItkLabelImage;

constexpr double kTolerance = 1e-6;

// Anisotropic, off the origin, and rotated about an oblique axis, so that any transposed or
// dropped geometry key shows.
VolumeGeometry obliqueGrid() {
  VolumeGeometry g;
  g.dims = {7, 5, 4};
  g.spacing = {0.75, 1.25, 3.5};
  g.origin = {-120.5, 33.25, 871.0};
  g.direction =
      glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.4, glm::normalize(glm::dvec3(1.0, 2.0, 3.0))));
  return g;
}

sg::ref_ptr<ImageVolume> makeImage() {
  auto v = ImageVolume::create(obliqueGrid());
  for (std::size_t q = 0; q < v->voxels.size(); ++q)
    v->voxels[q] = -1024.5f + 37.25f * float(q) - 0.125f * float(q % 7);
  return v;
}

sg::ref_ptr<LabelVolume> makeMask() {
  auto v = LabelVolume::create(obliqueGrid());
  for (std::size_t q = 0; q < v->voxels.size(); ++q)
    v->voxels[q] = (q * 7919) % 5 < 2;
  return v;
}

void expectSameGeometry(const VolumeGeometry& a, const VolumeGeometry& b) {
  EXPECT_EQ(a.dims, b.dims);
  for (int r = 0; r < 3; ++r) {
    EXPECT_NEAR(a.spacing[r], b.spacing[r], kTolerance) << "axis " << r;
    EXPECT_NEAR(a.origin[r], b.origin[r], kTolerance) << "axis " << r;
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(a.direction[c][r], b.direction[c][r], kTolerance) << "row " << r << " col " << c;
  }
}

template <class ItkImage>
typename ItkImage::Pointer itkRead(const std::filesystem::path& path) {
  hes_peers::registerMetaImageIO();
  auto reader = itk::ImageFileReader<ItkImage>::New();
  reader->SetFileName(path.string());
  try {
    reader->Update();
  } catch (const itk::ExceptionObject& e) {
    ADD_FAILURE() << path << ": ITK cannot read it: " << e.GetDescription();
    return nullptr;
  }
  return reader->GetOutput();
}

template <class ItkImage>
void itkWrite(const ItkImage& image, const std::filesystem::path& path, bool compress) {
  hes_peers::registerMetaImageIO();
  auto writer = itk::ImageFileWriter<ItkImage>::New();
  writer->SetInput(&image);
  writer->SetFileName(path.string());
  writer->SetUseCompression(compress);
  writer->Update();
}

template <class T, class ItkImage>
void expectSameVolume(const Volume<T>& hes, const ItkImage& itk) {
  expectSameGeometry(hes_peers::geometryOf(itk), hes.geometry);
  ASSERT_EQ(itk.GetLargestPossibleRegion().GetNumberOfPixels(), hes.voxels.size());
  const auto* voxels = itk.GetBufferPointer();
  for (std::size_t q = 0; q < hes.voxels.size(); ++q)
    ASSERT_EQ(voxels[q], hes.voxels[q]) << "voxel " << q;
}

class ItkReadsHesMha : public ::testing::TestWithParam<std::string> {
 protected:
  hes_test::TempDir dir;
};

TEST_P(ItkReadsHesMha, Image) {
  const auto path = dir / ("image" + GetParam());
  const auto image = makeImage();
  ASSERT_FALSE(writeMetaImage(*image, path).has_value());
  const auto itk = itkRead<ItkFloatImage>(path);
  ASSERT_TRUE(itk);
  expectSameVolume(*image, *itk);
}

TEST_P(ItkReadsHesMha, Mask) {
  const auto path = dir / ("mask" + GetParam());
  const auto mask = makeMask();
  ASSERT_FALSE(writeMetaImage(*mask, path).has_value());
  const auto itk = itkRead<ItkLabelImage>(path);
  ASSERT_TRUE(itk);
  expectSameVolume(*mask, *itk);
}

INSTANTIATE_TEST_SUITE_P(Formats, ItkReadsHesMha, ::testing::Values(".mha", ".mhd"),
                         [](const auto& p) { return p.param.substr(1); });

class HesReadsItkMha : public ::testing::TestWithParam<bool> {
 protected:
  hes_test::TempDir dir;
};

TEST_P(HesReadsItkMha, Image) {
  const auto image = makeImage();
  const auto path = dir / "image.mha";
  itkWrite(*hes_peers::toItk(*image), path, GetParam());
  auto read = readImageVolume(path);
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<ImageVolume>>(read))
      << std::get<sg::Diagnostic>(read).format();
  const auto& back = *std::get<sg::ref_ptr<ImageVolume>>(read);
  expectSameGeometry(back.geometry, image->geometry);
  EXPECT_EQ(back.voxels, image->voxels);
}

TEST_P(HesReadsItkMha, Mask) {
  const auto mask = makeMask();
  const auto path = dir / "mask.mha";
  itkWrite(*hes_peers::toItk(*mask), path, GetParam());
  auto read = readLabelVolume(path);
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<LabelVolume>>(read))
      << std::get<sg::Diagnostic>(read).format();
  const auto& back = *std::get<sg::ref_ptr<LabelVolume>>(read);
  expectSameGeometry(back.geometry, mask->geometry);
  EXPECT_EQ(back.voxels, mask->voxels);
}

// CT as scanners store it: signed 16-bit, read by HES as float with the same values.
TEST_P(HesReadsItkMha, SignedShortImage) {
  using ShortImage = itk::Image<short, 3>;
  const auto reference = makeImage();
  auto image = ShortImage::New();
  {
    const auto floats = hes_peers::toItk(*reference);
    image->CopyInformation(floats);
    image->SetRegions(floats->GetLargestPossibleRegion());
    image->Allocate();
  }
  for (std::size_t q = 0; q < reference->voxels.size(); ++q)
    image->GetBufferPointer()[q] = short(std::lround(reference->voxels[q]));
  const auto path = dir / "short.mha";
  itkWrite(*image, path, GetParam());
  auto read = readImageVolume(path);
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<ImageVolume>>(read))
      << std::get<sg::Diagnostic>(read).format();
  const auto& back = *std::get<sg::ref_ptr<ImageVolume>>(read);
  expectSameGeometry(back.geometry, reference->geometry);
  ASSERT_EQ(back.voxels.size(), reference->voxels.size());
  for (std::size_t q = 0; q < back.voxels.size(); ++q)
    ASSERT_EQ(back.voxels[q], float(image->GetBufferPointer()[q])) << "voxel " << q;
}

INSTANTIATE_TEST_SUITE_P(Compression, HesReadsItkMha, ::testing::Bool(),
                         [](const auto& p) { return p.param ? "Compressed" : "Raw"; });

// The real expert mask of the shared MRI case, read by both.
TEST(ItkAndHesReadTheSameMask, ChaosLiverMask) {
  const auto path = hes_test::sharedData() / "chaos-mr-t2spir-1" / "liver_mask.mha";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found";
  auto read = readLabelVolume(path);
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<LabelVolume>>(read))
      << std::get<sg::Diagnostic>(read).format();
  const auto itk = itkRead<ItkLabelImage>(path);
  ASSERT_TRUE(itk);
  const auto& hes = *std::get<sg::ref_ptr<LabelVolume>>(read);
  expectSameGeometry(hes_peers::geometryOf(*itk), hes.geometry);
  ASSERT_EQ(itk->GetLargestPossibleRegion().GetNumberOfPixels(), hes.voxels.size());
  for (std::size_t q = 0; q < hes.voxels.size(); ++q)
    ASSERT_EQ(itk->GetBufferPointer()[q] != 0, hes.voxels[q] != 0) << "voxel " << q;
}

}  // namespace
