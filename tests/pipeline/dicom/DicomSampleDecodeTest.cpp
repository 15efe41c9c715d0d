#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "DicomPixelDecoder.h"

namespace hd = hes::pipeline::dicom;

namespace {

std::vector<float> decode(const std::vector<unsigned char>& bytes, std::size_t count,
                          const hd::SampleFormat& f, double slope = 1, double intercept = 0) {
  std::vector<float> out(count, -999.0f);
  hd::decodeSamples(bytes.data(), count, f, slope, intercept, out.data());
  return out;
}

TEST(DicomSampleDecode, SignedSixteenBitWithRescale) {
  // -1024 and 1023 little endian, then slope 2 and intercept -1.
  const std::vector<unsigned char> b = {0x00, 0xFC, 0xFF, 0x03};
  EXPECT_EQ(decode(b, 2, {16, 16, 15, true, false}), (std::vector<float>{-1024, 1023}));
  EXPECT_EQ(decode(b, 2, {16, 16, 15, false, false}), (std::vector<float>{64512, 1023}));
  EXPECT_EQ(decode(b, 2, {16, 16, 15, true, false}, 2.0, -1.0), (std::vector<float>{-2049, 2045}));
}

TEST(DicomSampleDecode, BigEndianWords) {
  const std::vector<unsigned char> b = {0xFC, 0x00, 0x03, 0xFF};
  EXPECT_EQ(decode(b, 2, {16, 16, 15, true, true}), (std::vector<float>{-1024, 1023}));
}

TEST(DicomSampleDecode, TwelveStoredBitsIgnoreTheOverlayBits) {
  // 0xF800: the top four bits are overlay; the 12 stored bits hold 0x800 = -2048 signed.
  const std::vector<unsigned char> b = {0x00, 0xF8, 0xFF, 0xF7};
  EXPECT_EQ(decode(b, 2, {16, 12, 11, true, false}), (std::vector<float>{-2048, 2047}));
  EXPECT_EQ(decode(b, 2, {16, 12, 11, false, false}), (std::vector<float>{2048, 2047}));
  // HighBit 15 with 12 stored bits: the value sits in the top bits.
  const std::vector<unsigned char> c = {0x10, 0x00};
  EXPECT_EQ(decode(c, 1, {16, 12, 15, false, false}), (std::vector<float>{1}));
}

TEST(DicomSampleDecode, EightAndThirtyTwoBits) {
  EXPECT_EQ(decode({0, 255, 128}, 3, {8, 8, 7, false, false}), (std::vector<float>{0, 255, 128}));
  EXPECT_EQ(decode({0xFF}, 1, {8, 8, 7, true, false}), (std::vector<float>{-1}));
  EXPECT_EQ(decode({0xFE, 0xFF, 0xFF, 0xFF}, 1, {32, 32, 31, true, false}),
            (std::vector<float>{-2}));
}

}  // namespace
