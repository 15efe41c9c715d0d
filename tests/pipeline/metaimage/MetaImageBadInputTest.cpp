#include <gtest/gtest.h>

#include <random>

#include "MetaImageTestSupport.h"
#include "hes_test/TestEnvironment.h"

using namespace hes::pipeline;
using namespace metaimage_test;

namespace {

class MetaImageBadInput : public ::testing::Test {
 protected:
  // Writes `bytes` as bad.mha and returns the reader's error, which must name the file.
  std::string error(const std::string& bytes) {
    writeBytes(dir_ / "bad.mha", bytes);
    std::string e = errorOf(readImageVolume(dir_ / "bad.mha"));
    EXPECT_NE(e.find("bad.mha"), std::string::npos) << e;
    return e;
  }
  std::string replaced(std::string text, const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
    return text;
  }
  hes_test::TempDir dir_;
  const std::string good_ = header("4 3 2", "MET_UCHAR");
  const std::string data_ = std::string(24, '\1');
};

#define EXPECT_CONTAINS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

}  // namespace

TEST_F(MetaImageBadInput, GoodFileReads) {
  writeBytes(dir_ / "good.mha", good_ + data_);
  EXPECT_TRUE(valueOr(readImageVolume(dir_ / "good.mha")));
}

TEST_F(MetaImageBadInput, TruncatedDataGivesByteOffset) {
  const std::string e = error(good_ + data_.substr(0, 20));
  EXPECT_CONTAINS(e, "truncated");
  EXPECT_CONTAINS(e, "byte " + std::to_string(good_.size() + 20));
  EXPECT_CONTAINS(error(good_), "truncated");
}

TEST_F(MetaImageBadInput, DimSizeFarLargerThanTheFile) {
  // Must be refused from the sizes alone, before anything that big is allocated.
  EXPECT_CONTAINS(error(replaced(good_, "4 3 2", "2000000000 2000000000 2000000000") + data_),
                  "impossibly large");
  EXPECT_CONTAINS(error(replaced(good_, "4 3 2", "100000 100000 1000") + data_), "truncated");
}

TEST_F(MetaImageBadInput, Garbage) {
  std::string binary(300, '\0');
  for (std::size_t i = 0; i < binary.size(); ++i)
    binary[i] = char(i * 7 + 3);
  EXPECT_CONTAINS(error(binary), ":1:");
  EXPECT_CONTAINS(error("hello world\n"), "bad.mha:1:1: expected 'Key = Value'");
  EXPECT_CONTAINS(error(""), "empty file");
  EXPECT_CONTAINS(error("NDims = 3\nDimSize = 1 1 1\n"), "missing key ElementDataFile");
  EXPECT_CONTAINS(error("NDims = 3\nNDims = 3\n"), "bad.mha:2:1: key NDims given twice");
}

TEST_F(MetaImageBadInput, MissingKeysNameTheLineWhereTheHeaderEnds) {
  EXPECT_CONTAINS(error(replaced(good_, "DimSize = 4 3 2\n", "") + data_),
                  "bad.mha:10:1: missing key DimSize");
  EXPECT_CONTAINS(error(replaced(good_, "ElementType = MET_UCHAR\n", "") + data_),
                  "missing key ElementType");
  EXPECT_CONTAINS(error(replaced(good_, "NDims = 3\n", "") + data_), "missing key NDims");
}

TEST_F(MetaImageBadInput, BadNumbers) {
  EXPECT_CONTAINS(error(replaced(good_, "ElementSpacing = 1 1 1", "ElementSpacing = 1 nan 1")),
                  "bad.mha:8:18: ElementSpacing: 'nan' is not a finite number");
  EXPECT_CONTAINS(error(replaced(good_, "ElementSpacing = 1 1 1", "ElementSpacing = 1 0 1")),
                  "ElementSpacing must be positive");
  EXPECT_CONTAINS(error(replaced(good_, "ElementSpacing = 1 1 1", "ElementSpacing = 1 1")),
                  "ElementSpacing needs 3 numbers, found 2");
  EXPECT_CONTAINS(error(replaced(good_, "Offset = 0 0 0", "Offset = 0 x 0")),
                  "bad.mha:7:10: Offset: 'x' is not a number");
  EXPECT_CONTAINS(error(replaced(good_, "4 3 2", "4 0 2")), "bad.mha:9:11: DimSize: 0 is not");
  EXPECT_CONTAINS(error(replaced(good_, "4 3 2", "4 -3 2")), "DimSize: -3 is not");
  EXPECT_CONTAINS(error(replaced(good_, "4 3 2", "4 3.5 2")), "not a whole number");
  EXPECT_CONTAINS(error(replaced(good_, "1 0 0 0 1 0 0 0 1", "1 0 0 1 0 0 0 0 1")),
                  "TransformMatrix is singular");
  EXPECT_CONTAINS(error(replaced(good_, "1 0 0 0 1 0 0 0 1", "1 0 0 0 1 0 0 0 inf")),
                  "not a finite number");
}

TEST_F(MetaImageBadInput, UnsupportedContent) {
  EXPECT_CONTAINS(error(replaced(good_, "MET_UCHAR", "MET_FLOAT_MATRIX") + data_),
                  "bad.mha:10:15: unknown or unsupported ElementType 'MET_FLOAT_MATRIX'");
  EXPECT_CONTAINS(error(replaced(good_, "NDims = 3", "NDims = 4") + data_), "NDims must be 2 or 3");
  EXPECT_CONTAINS(error(replaced(good_, "ObjectType = Image", "ObjectType = Tube") + data_),
                  "is not an Image");
  EXPECT_CONTAINS(error(replaced(good_, "BinaryData = True", "BinaryData = False") + data_),
                  "ASCII data");
  EXPECT_CONTAINS(error(replaced(good_, "BinaryData = True", "BinaryData = Maybe") + data_),
                  "must be True or False");
  EXPECT_CONTAINS(error(replaced(good_, "DimSize", "ElementNumberOfChannels = 3\nDimSize")),
                  "ElementNumberOfChannels 3 is not supported");
  EXPECT_CONTAINS(error(replaced(good_, "= LOCAL", "= LIST")), "lists of slice files");
}

TEST_F(MetaImageBadInput, MissingOrShortRawFile) {
  EXPECT_CONTAINS(error(replaced(good_, "LOCAL", "gone.raw")), "bad.mha:11:1: the data file");
  writeBytes(dir_ / "short.raw", "abc");
  writeBytes(dir_ / "bad.mha", replaced(good_, "LOCAL", "short.raw"));
  const std::string e = errorOf(readImageVolume(dir_ / "bad.mha"));
  EXPECT_CONTAINS(e, "short.raw: byte 3: truncated");
}

TEST_F(MetaImageBadInput, UnreadablePath) {
  EXPECT_CONTAINS(errorOf(readImageVolume(dir_ / "nowhere.mha")), "nowhere.mha: does not exist");
  EXPECT_CONTAINS(errorOf(readLabelVolume(dir_.path())), "is a folder");
}

TEST_F(MetaImageBadInput, FloatImageIsNoMask) {
  writeBytes(dir_ / "f.mha", header("2 1 1", "MET_FLOAT") + bytesOf<float>({0.f, 2.f}));
  auto mask = valueOr(readLabelVolume(dir_ / "f.mha"));
  ASSERT_TRUE(mask);
  EXPECT_EQ(asVector(mask->voxels), (std::vector<std::uint8_t>{0, 1}));
  const std::string h = header("2 1 1", "MET_FLOAT");
  for (float bad : {0.5f, -1.f, std::numeric_limits<float>::quiet_NaN()}) {
    writeBytes(dir_ / "f.mha", h + bytesOf<float>({0.f, bad}));
    const std::string e = errorOf(readLabelVolume(dir_ / "f.mha"));
    EXPECT_CONTAINS(e, "f.mha: byte " + std::to_string(h.size() + 4) + ": is not a mask");
  }
  writeBytes(dir_ / "d.mha", header("1 1 1", "MET_DOUBLE") + bytesOf<double>({1e300}));
  EXPECT_TRUE(valueOr(readLabelVolume(dir_ / "d.mha")));
}

TEST_F(MetaImageBadInput, RandomDamageNeverCrashes) {
  // A fuzzer in miniature (run under ASan/UBSan in CI): every damaged file gives a volume or an
  // error naming the file, never a crash or an unbounded allocation.
  const std::string original = replaced(good_, "CompressedData = False", "CompressedData = True");
  std::mt19937 rng(11);
  int errors = 0;
  for (int round = 0; round < 3000; ++round) {
    std::string bytes = (round % 2 ? original : good_) + data_;
    const int edits = 1 + int(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % bytes.size();
      switch (rng() % 4) {
        case 0:
          bytes[at] = char(rng());
          break;
        case 1:
          bytes.erase(at, 1 + rng() % 8);
          break;
        case 2:
          bytes.insert(at, 1, "0123456789 -.=\n9e99"[rng() % 19]);
          break;
        default:
          bytes.resize(at);
          break;
      }
      if (bytes.empty()) bytes = "x";
    }
    writeBytes(dir_ / "bad.mha", bytes);
    auto r = readLabelVolume(dir_ / "bad.mha");
    if (auto* d = std::get_if<sg::Diagnostic>(&r)) {
      ++errors;
      EXPECT_NE(d->format().find("bad.mha"), std::string::npos) << d->format();
      EXPECT_FALSE(d->message.empty());
    } else {
      const auto& v = std::get<sg::ref_ptr<LabelVolume>>(r);
      ASSERT_TRUE(v);
      EXPECT_EQ(v->voxels.size(), v->geometry.voxelCount());
    }
  }
  EXPECT_GT(errors, 1000);
}

TEST_F(MetaImageBadInput, DataFileThatIsTheHeaderItself) {
  // Would read the header's own text as voxels; ITK writes LOCAL for one-file images.
  const std::string h = replaced(header("4 4 4", "MET_UCHAR"), "LOCAL", "bad.mha");
  EXPECT_CONTAINS(error(h + std::string(64, '\0')), "bad.mha:11:1: ElementDataFile names this");
  EXPECT_CONTAINS(error(replaced(h, "= bad.mha", "= ./bad.mha")), "names this header file itself");
}

TEST_F(MetaImageBadInput, DataFileThatIsNoRegularFile) {
  // /dev/zero has no size to check DimSize against and never ends; a FIFO blocks on open.
  if (!std::filesystem::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero";
  EXPECT_CONTAINS(error(replaced(good_, "LOCAL", "/dev/zero")),
                  "the data file /dev/zero is not a regular file");
  std::filesystem::create_directory(dir_ / "folder.raw");
  writeBytes(dir_ / "f.mhd", replaced(good_, "LOCAL", "folder.raw"));
  EXPECT_CONTAINS(errorOf(readImageVolume(dir_ / "f.mhd")), "folder.raw: is a folder");
}

TEST_F(MetaImageBadInput, FromMemoryReadsLikeTheFile) {
  // The in-memory entry (the fuzzer's) gives the same volume and the same errors as the file.
  writeBytes(dir_ / "v.raw", data_);
  const std::string mhd = replaced(good_, "LOCAL", "v.raw");
  auto fromMemory = valueOr(readImageVolumeFromMemory(mhd, dir_ / "v.mhd"));
  ASSERT_TRUE(fromMemory);
  EXPECT_EQ(fromMemory->geometry.dims, glm::ivec3(4, 3, 2));
  EXPECT_EQ(asVector(fromMemory->voxels), std::vector<float>(24, 1.0f));
  auto mask = valueOr(readLabelVolumeFromMemory(good_ + data_, dir_ / "m.mha"));
  ASSERT_TRUE(mask);
  EXPECT_EQ(asVector(mask->voxels), std::vector<std::uint8_t>(24, 1));
  const std::string cut = good_ + data_.substr(0, 20);
  writeBytes(dir_ / "cut.mha", cut);
  EXPECT_EQ(errorOf(readImageVolumeFromMemory(cut, dir_ / "cut.mha")),
            errorOf(readImageVolume(dir_ / "cut.mha")));
  EXPECT_CONTAINS(errorOf(readLabelVolumeFromMemory(mhd, dir_ / "elsewhere" / "v.mhd")),
                  "v.mhd:11:1: the data file");
}

TEST_F(MetaImageBadInput, HostileSizesInTheHeader) {
  const std::string z = replaced(good_, "CompressedData = False", "CompressedData = True");
  const auto withSize = [&](const std::string& line) {
    return replaced(z, "ElementType", line + "\nElementType") + "x\x9c";
  };
  EXPECT_CONTAINS(error(withSize("CompressedDataSize = 99999999999")),
                  "truncated data: CompressedDataSize is 99999999999 bytes");
  EXPECT_CONTAINS(error(withSize("CompressedDataSize = -1")), "is not a byte count");
  EXPECT_CONTAINS(error(withSize("CompressedDataSize = 99999999999999999999999")),
                  "is not a byte count");
  // Far more voxels than a few compressed bytes can give: refused before allocating them.
  EXPECT_CONTAINS(error(replaced(withSize("CompressedDataSize = 2"), "4 3 2", "1000 1000 1000")),
                  "compressed bytes can hold");
  writeBytes(dir_ / "v.raw", data_);
  const std::string mhd = replaced(good_, "LOCAL", "v.raw");
  EXPECT_CONTAINS(error(replaced(mhd, "ElementType", "HeaderSize = -2\nElementType")),
                  "HeaderSize '-2' is not a byte count");
  // An error in the data file names that file.
  writeBytes(dir_ / "h.mhd", replaced(mhd, "ElementType", "HeaderSize = 9000000000\nElementType"));
  EXPECT_CONTAINS(errorOf(readImageVolume(dir_ / "h.mhd")), "v.raw: byte 24: truncated data");
  EXPECT_CONTAINS(
      error(replaced(good_, "DimSize", "ElementNumberOfChannels = 4294967297\nDimSize")),
      "ElementNumberOfChannels 4294967297 is not supported");
  EXPECT_CONTAINS(error(replaced(good_, "4 3 2", "4 3 99999999999")), "is not a valid size");
}
