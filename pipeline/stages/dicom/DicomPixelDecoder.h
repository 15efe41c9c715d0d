#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "DicomSliceHeader.h"

namespace hes::pipeline::dicom {

// How one slice stores its samples (DICOM PS3.5 section 8: BitsAllocated, BitsStored, HighBit,
// PixelRepresentation).
struct SampleFormat {
  int bitsAllocated = 16;
  int bitsStored = 16;
  int highBit = 15;
  bool isSigned = false;
  bool bigEndian = false;
};

// Converts `count` stored samples to rescaled values (slope * stored + intercept). `bytes` holds
// count * bitsAllocated / 8 bytes; the format must have passed checkSliceReadable.
void decodeSamples(const unsigned char* bytes, std::size_t count, const SampleFormat& format,
                   double slope, double intercept, float* out);

// Why the slice cannot be read as one grayscale image (colour, multi-frame, bit depth, a
// compression without a decoder, pixel data cut short), or nothing. Cheap: reads no pixels.
std::optional<std::string> checkSliceReadable(const DicomSliceHeader& header);

// Reads one slice's rows x columns values into `out`, rescaled. `scratch` is reused between
// slices. Returns why it failed (truncated pixel data, a decoder error), or nothing.
std::optional<std::string> readSlicePixels(const DicomSliceHeader& header, float* out,
                                           std::vector<unsigned char>& scratch);

}  // namespace hes::pipeline::dicom
