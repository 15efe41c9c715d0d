#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <random>
#include <sstream>

#include "MetaImageTestSupport.h"
#include "hes_test/TestEnvironment.h"

#ifdef HES_HAVE_ZLIB
#include <zlib.h>
#endif

using namespace hes::pipeline;
using namespace metaimage_test;

namespace {

VolumeGeometry obliqueGrid() {
  VolumeGeometry g;
  g.dims = {7, 5, 3};
  g.spacing = {0.7431640625, 0.81, 1.6000000238418579};
  g.origin = {-172.1, 13.337, -1234.5678901234};
  // A rotation about an oblique axis: no entry is 0 or 1, rows and columns differ.
  g.direction = glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.4, glm::normalize(glm::dvec3(1, 2, 3))));
  return g;
}

template <class V>
void fill(V& v) {
  std::mt19937 rng(7);
  for (auto& x : v.voxels) {
    if constexpr (std::is_same_v<typename V::value_type, float>)
      x = std::uniform_real_distribution<float>(-1000.f, 3000.f)(rng);
    else
      x = std::uint8_t(rng() % 2);
  }
}

std::string lineOf(const std::string& text, const std::string& key) {
  const auto at = text.find(key + " = ");
  if (at == std::string::npos) return {};
  return text.substr(at + key.size() + 3, text.find('\n', at) - at - key.size() - 3);
}

template <class V, class Read>
void roundTrip(const std::string& fileName, Read read) {
  hes_test::TempDir dir;
  auto v = V::create(obliqueGrid());
  fill(*v);
  const auto path = dir / fileName;
  auto error = writeMetaImage(*v, path);
  ASSERT_FALSE(error) << error->format();
  auto back = valueOr(read(path));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->geometry.dims, v->geometry.dims);
  // Exact: the text holds the shortest decimal that reads back as the same double.
  EXPECT_EQ(back->geometry.spacing, v->geometry.spacing);
  EXPECT_EQ(back->geometry.origin, v->geometry.origin);
  EXPECT_EQ(back->geometry.direction, v->geometry.direction);
  EXPECT_EQ(asVector(back->voxels), asVector(v->voxels));
  // Nothing but the result (and its .raw) is left in the folder.
  std::size_t files = 0;
  for ([[maybe_unused]] auto& e : std::filesystem::directory_iterator(dir.path()))
    ++files;
  EXPECT_EQ(files, path.extension() == ".mhd" ? 2u : 1u);
}

}  // namespace

TEST(MetaImageWrite, ImageRoundTripMha) {
  roundTrip<ImageVolume>("image.mha", readImageVolume);
}
TEST(MetaImageWrite, ImageRoundTripMhd) {
  roundTrip<ImageVolume>("image.mhd", readImageVolume);
}
TEST(MetaImageWrite, LabelRoundTripMha) {
  roundTrip<LabelVolume>("mask.mha", readLabelVolume);
}
TEST(MetaImageWrite, LabelRoundTripMhd) {
  roundTrip<LabelVolume>("mask.mhd", readLabelVolume);
}

TEST(MetaImageWrite, HeaderIsWhatItkWrites) {
  hes_test::TempDir dir;
  auto v = ImageVolume::create(obliqueGrid());
  ASSERT_FALSE(writeMetaImage(*v, dir / "a.mhd"));
  const std::string text = hes_test::readText(dir / "a.mhd");
  const char* order[] = {"ObjectType",
                         "NDims",
                         "BinaryData",
                         "BinaryDataByteOrderMSB",
                         "CompressedData",
                         "TransformMatrix",
                         "Offset",
                         "CenterOfRotation",
                         "AnatomicalOrientation",
                         "ElementSpacing",
                         "DimSize",
                         "ElementType",
                         "ElementDataFile"};
  std::size_t last = 0;
  for (const char* key : order) {
    const auto at = text.find(std::string("\n") + key + " = ");
    const auto pos = std::string_view(key) == "ObjectType" ? text.find("ObjectType = ") : at;
    ASSERT_NE(pos, std::string::npos) << key;
    EXPECT_GE(pos, last) << key;
    last = pos;
  }
  EXPECT_EQ(lineOf(text, "ElementType"), "MET_FLOAT");
  EXPECT_EQ(lineOf(text, "ElementDataFile"), "a.raw");
  EXPECT_EQ(lineOf(text, "DimSize"), "7 5 3");
  // The first three numbers are the i axis's direction (itk::MetaImageIO's order).
  const glm::dmat3 d = obliqueGrid().direction;
  std::istringstream numbers(lineOf(text, "TransformMatrix"));
  double first = 0, second = 0;
  numbers >> first >> second;
  EXPECT_EQ(first, d[0][0]);
  EXPECT_EQ(second, d[0][1]);
  EXPECT_NE(d[0][1], d[1][0]);
  EXPECT_EQ(std::filesystem::file_size(dir / "a.raw"), 7u * 5u * 3u * 4u);

  // Identity is "RAI" for ITK, as in the CHAOS mask that ITK wrote.
  auto mask = LabelVolume::create(VolumeGeometry{{2, 2, 2}});
  ASSERT_FALSE(writeMetaImage(*mask, dir / "m.mha"));
  const std::string m = hes_test::readText(dir / "m.mha");
  EXPECT_EQ(lineOf(m, "AnatomicalOrientation"), "RAI");
  EXPECT_EQ(lineOf(m, "ElementType"), "MET_UCHAR");
  EXPECT_EQ(lineOf(m, "ElementDataFile"), "LOCAL");
  EXPECT_EQ(m.size(), m.find("LOCAL\n") + 6 + 8);
}

// The modality travels as ITK's Modality key, so a CT volume stays CT through a .mha.
TEST(MetaImageWrite, ModalityRoundTrip) {
  hes_test::TempDir dir;
  for (const char* modality : {"CT", "MR"}) {
    auto v = ImageVolume::create(obliqueGrid());
    v->modality = modality;
    const auto path = dir / (std::string(modality) + ".mha");
    ASSERT_FALSE(writeMetaImage(*v, path));
    EXPECT_EQ(lineOf(hes_test::readText(path), "Modality"), std::string("MET_MOD_") + modality);
    auto back = readImageVolume(path);
    ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<ImageVolume>>(back));
    EXPECT_EQ(std::get<sg::ref_ptr<ImageVolume>>(back)->modality, modality);
  }
  // Unknown modalities are neither written nor invented on reading.
  auto v = ImageVolume::create(obliqueGrid());
  v->modality = "XA";
  ASSERT_FALSE(writeMetaImage(*v, dir / "x.mha"));
  EXPECT_EQ(hes_test::readText(dir / "x.mha").find("Modality"), std::string::npos);
  auto back = readImageVolume(dir / "x.mha");
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<ImageVolume>>(back));
  EXPECT_EQ(std::get<sg::ref_ptr<ImageVolume>>(back)->modality, "");
}

TEST(MetaImageWrite, FailedWriteLeavesNothing) {
  hes_test::TempDir dir;
  auto v = ImageVolume::create(obliqueGrid());
  auto error = writeMetaImage(*v, dir / "missing-folder" / "x.mha");
  ASSERT_TRUE(error);
  EXPECT_NE(error->format().find("x.mha"), std::string::npos);
  // A volume whose voxels disagree with its dimensions is refused before anything is written.
  v->voxels.pop_back();
  error = writeMetaImage(*v, dir / "y.mhd");
  ASSERT_TRUE(error);
  EXPECT_NE(error->message.find("voxels"), std::string::npos);
  auto nan = ImageVolume::create(obliqueGrid());
  nan->geometry.spacing.y = std::nan("");
  EXPECT_TRUE(writeMetaImage(*nan, dir / "z.mha"));
  EXPECT_TRUE(writeMetaImage(*ImageVolume::create(obliqueGrid()), dir / "w.nii"));
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(MetaImageRead, BigEndianData) {
  hes_test::TempDir dir;
  const std::vector<std::int16_t> shorts{-1024, 0, 1, 300, 32767, -32768, 7, 8};
  std::string h = header("2 2 2", "MET_SHORT");
  h.replace(h.find("MSB = False"), 11, "MSB = True");
  writeBytes(dir / "s.mha", h + bytesOf(shorts, true));
  auto image = valueOr(readImageVolume(dir / "s.mha"));
  ASSERT_TRUE(image);
  for (std::size_t i = 0; i < shorts.size(); ++i)
    EXPECT_EQ(image->voxels[i], float(shorts[i]));

  const std::vector<float> floats{1.5f, -2.25f, 1e20f, 0.f};
  std::string hf = header("2 2 1", "MET_FLOAT", "", "f.raw");
  hf.replace(hf.find("MSB = False"), 11, "MSB = True");
  writeBytes(dir / "f.mhd", hf);
  writeBytes(dir / "f.raw", bytesOf(floats, true));
  image = valueOr(readImageVolume(dir / "f.mhd"));
  ASSERT_TRUE(image);
  EXPECT_EQ(asVector(image->voxels), floats);
}

TEST(MetaImageRead, EveryElementTypeAndMaskConversion) {
  hes_test::TempDir dir;
  auto check = [&](const std::string& type, const std::string& data, std::vector<float> values) {
    writeBytes(dir / "t.mha", header("3 1 1", type) + data);
    auto image = valueOr(readImageVolume(dir / "t.mha"));
    ASSERT_TRUE(image) << type;
    EXPECT_EQ(asVector(image->voxels), values) << type;
    auto mask = valueOr(readLabelVolume(dir / "t.mha"));
    ASSERT_TRUE(mask) << type;
    for (std::size_t i = 0; i < 3; ++i)
      EXPECT_EQ(mask->voxels[i], values[i] != 0 ? 1 : 0);
  };
  check("MET_UCHAR", bytesOf<std::uint8_t>({0, 255, 3}), {0, 255, 3});
  check("MET_CHAR", bytesOf<std::int8_t>({-3, 0, 9}), {-3, 0, 9});
  check("MET_USHORT", bytesOf<std::uint16_t>({65535, 0, 2}), {65535, 0, 2});
  check("MET_SHORT", bytesOf<std::int16_t>({0, -2, 2}), {0, -2, 2});
  check("MET_UINT", bytesOf<std::uint32_t>({70000, 0, 1}), {70000, 0, 1});
  check("MET_INT", bytesOf<std::int32_t>({-70000, 0, 1}), {-70000, 0, 1});
  check("MET_FLOAT", bytesOf<float>({0, 1, 255}), {0, 1, 255});
  check("MET_DOUBLE", bytesOf<double>({2, 0, 0}), {2, 0, 0});
}

TEST(MetaImageRead, TwoDimensionalImageIsOneSlice) {
  hes_test::TempDir dir;
  const std::string h =
      "NDims = 2\nDimSize = 3 2\nElementSpacing = 0.5 0.25\nOffset = 10 20\n"
      "TransformMatrix = 0 1 -1 0\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n";
  writeBytes(dir / "p.mha", h + std::string("\1\2\3\4\5\6"));
  auto image = valueOr(readImageVolume(dir / "p.mha"));
  ASSERT_TRUE(image);
  EXPECT_EQ(image->geometry.dims, glm::ivec3(3, 2, 1));
  EXPECT_EQ(image->geometry.spacing, glm::dvec3(0.5, 0.25, 1.0));
  EXPECT_EQ(image->geometry.origin, glm::dvec3(10, 20, 0));
  EXPECT_EQ(image->geometry.direction[0], glm::dvec3(0, 1, 0));
  EXPECT_EQ(image->geometry.direction[1], glm::dvec3(-1, 0, 0));
  EXPECT_EQ(image->geometry.direction[2], glm::dvec3(0, 0, 1));
  EXPECT_EQ(image->at(2, 1, 0), 6.0f);
}

TEST(MetaImageRead, HeaderSizeAndCrlf) {
  hes_test::TempDir dir;
  std::string h = header("2 1 1", "MET_UCHAR", "HeaderSize = 3\n", "d.raw");
  for (std::size_t at = h.find('\n'); at != std::string::npos; at = h.find('\n', at + 2))
    h.insert(at, "\r");
  writeBytes(dir / "d.mhd", h);
  writeBytes(dir / "d.raw", std::string("xyz\7\0", 5));
  auto mask = valueOr(readLabelVolume(dir / "d.mhd"));
  ASSERT_TRUE(mask);
  EXPECT_EQ(asVector(mask->voxels), (std::vector<std::uint8_t>{1, 0}));
  // HeaderSize -1: the data is the file's tail.
  writeBytes(dir / "e.mhd", header("2 1 1", "MET_UCHAR", "HeaderSize = -1\n", "d.raw"));
  auto image = valueOr(readImageVolume(dir / "e.mhd"));
  ASSERT_TRUE(image);
  EXPECT_EQ(asVector(image->voxels), (std::vector<float>{7, 0}));
}

#ifdef HES_HAVE_ZLIB
TEST(MetaImageRead, CompressedData) {
  hes_test::TempDir dir;
  std::vector<std::int16_t> values(40 * 30 * 20);
  for (std::size_t i = 0; i < values.size(); ++i)
    values[i] = std::int16_t((i * 37) % 2000 - 1000);
  const std::string raw = bytesOf(values);
  std::string packed(compressBound(uLong(raw.size())), '\0');
  uLongf packedSize = uLongf(packed.size());
  ASSERT_EQ(compress2(reinterpret_cast<Bytef*>(packed.data()), &packedSize,
                      reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size()), 6),
            Z_OK);
  packed.resize(packedSize);
  std::string h =
      header("40 30 20", "MET_SHORT", "CompressedDataSize = " + std::to_string(packedSize) + "\n");
  h.replace(h.find("CompressedData = False"), 22, "CompressedData = True");
  writeBytes(dir / "c.mha", h + packed);
  auto image = valueOr(readImageVolume(dir / "c.mha"));
  ASSERT_TRUE(image);
  for (std::size_t i = 0; i < values.size(); ++i)
    ASSERT_EQ(image->voxels[i], float(values[i]));

  // The same stream in a .zraw, without CompressedDataSize, as ITK writes .mhd.
  std::string hz = header("40 30 20", "MET_SHORT", "", "c.zraw");
  hz.replace(hz.find("CompressedData = False"), 22, "CompressedData = True");
  writeBytes(dir / "z.mhd", hz);
  writeBytes(dir / "c.zraw", packed);
  image = valueOr(readImageVolume(dir / "z.mhd"));
  ASSERT_TRUE(image);
  EXPECT_EQ(image->voxels.back(), float(values.back()));

  // Cut short, corrupted, or claiming far more voxels than it can hold: clear errors.
  writeBytes(dir / "t.mha", h + packed.substr(0, packed.size() / 2));
  EXPECT_NE(errorOf(readImageVolume(dir / "t.mha")).find("truncated"), std::string::npos);
  std::string hShort = header("40 30 20", "MET_SHORT");
  hShort.replace(hShort.find("CompressedData = False"), 22, "CompressedData = True");
  writeBytes(dir / "t2.mha", hShort + packed.substr(0, packed.size() / 2));
  EXPECT_NE(errorOf(readImageVolume(dir / "t2.mha")).find("truncated compressed"),
            std::string::npos);
  std::string bad = packed;
  for (std::size_t i = 10; i < 60; ++i)
    bad[i] = char(0xA5);
  writeBytes(dir / "b.mha", hShort + bad);
  EXPECT_NE(errorOf(readImageVolume(dir / "b.mha")).find("compressed data"), std::string::npos);
  std::string huge = header("100000 100000 1000", "MET_UCHAR");
  huge.replace(huge.find("CompressedData = False"), 22, "CompressedData = True");
  writeBytes(dir / "h.mha", huge + packed);
  EXPECT_NE(errorOf(readImageVolume(dir / "h.mha")).find("compressed bytes can hold"),
            std::string::npos);
}
#endif
