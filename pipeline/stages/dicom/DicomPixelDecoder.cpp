#include "DicomPixelDecoder.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dccodec.h>
#include <dcmtk/dcmdata/dcdatset.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcelem.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcxfer.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>

#include "DicomToolkit.h"

namespace hes::pipeline::dicom {

namespace {

constexpr std::uint32_t kUndefinedLength = 0xFFFFFFFFu;

inline std::uint16_t swapped(std::uint16_t v) {
  return __builtin_bswap16(v);
}
inline std::uint32_t swapped(std::uint32_t v) {
  return __builtin_bswap32(v);
}
inline std::uint8_t swapped(std::uint8_t v) {
  return v;
}

template <class U, bool Swap>
void decodeTyped(const unsigned char* bytes, std::size_t count, const SampleFormat& f, double slope,
                 double intercept, float* out) {
  const unsigned shift = unsigned(f.highBit + 1 - f.bitsStored);
  const unsigned bits = unsigned(f.bitsStored);
  const std::uint64_t mask = bits >= 64 ? ~0ull : (std::uint64_t(1) << bits) - 1;
  const std::uint64_t signBit = std::uint64_t(1) << (bits - 1);
  const bool full = shift == 0 && bits == sizeof(U) * 8;
  for (std::size_t i = 0; i < count; ++i) {
    U raw;
    std::memcpy(&raw, bytes + i * sizeof(U), sizeof(U));
    if constexpr (Swap) raw = swapped(raw);
    std::int64_t v;
    if (full) {
      v = f.isSigned ? std::int64_t(std::make_signed_t<U>(raw)) : std::int64_t(raw);
    } else {
      // Bits outside [HighBit - BitsStored + 1, HighBit] may hold overlays: mask them off.
      const std::uint64_t stored = (std::uint64_t(raw) >> shift) & mask;
      v = (f.isSigned && (stored & signBit)) ? std::int64_t(stored) - std::int64_t(mask) - 1
                                             : std::int64_t(stored);
    }
    out[i] = float(double(v) * slope + intercept);
  }
}

template <class U>
void decodeOrdered(const unsigned char* bytes, std::size_t count, const SampleFormat& f,
                   double slope, double intercept, float* out) {
  const bool swap = f.bigEndian != (std::endian::native == std::endian::big);
  if (swap) {
    decodeTyped<U, true>(bytes, count, f, slope, intercept, out);
  } else {
    decodeTyped<U, false>(bytes, count, f, slope, intercept, out);
  }
}

SampleFormat formatOf(const DicomSliceHeader& h, bool bigEndian) {
  return SampleFormat{h.bitsAllocated, h.bitsStored, h.highBit, h.pixelRepresentation == 1,
                      bigEndian};
}

std::size_t sliceBytes(const DicomSliceHeader& h) {
  return std::size_t(h.rows) * std::size_t(h.columns) * std::size_t(h.bitsAllocated / 8);
}

// Native pixel data must hold a whole slice, and the file must hold all of it.
std::optional<std::string> checkNativeLength(const DicomSliceHeader& h) {
  const std::size_t need = sliceBytes(h);
  if (h.pixelLength == kUndefinedLength || h.pixelLength < need) {
    return "PixelData holds " + std::to_string(h.pixelLength) + " bytes; " +
           std::to_string(h.columns) + " x " + std::to_string(h.rows) + " samples of " +
           std::to_string(h.bitsAllocated) + " bits need " + std::to_string(need);
  }
  const std::uintmax_t available =
      h.fileSize > std::uintmax_t(h.pixelOffset) ? h.fileSize - std::uintmax_t(h.pixelOffset) : 0;
  if (available < need) {
    return "truncated: the pixel data needs " + std::to_string(need) + " bytes from byte " +
           std::to_string(h.pixelOffset) + " but the file ends " + std::to_string(available) +
           " bytes after it";
  }
  return std::nullopt;
}

std::optional<std::string> readNative(const DicomSliceHeader& h, float* out,
                                      std::vector<unsigned char>& scratch) {
  const std::size_t need = sliceBytes(h);
  scratch.resize(need);
  std::ifstream in(h.path, std::ios::binary);
  in.seekg(h.pixelOffset);
  in.read(reinterpret_cast<char*>(scratch.data()), std::streamsize(need));
  if (std::size_t(in.gcount()) != need) return std::string("the pixel data cannot be read");
  decodeSamples(scratch.data(), std::size_t(h.rows) * std::size_t(h.columns),
                formatOf(h, h.bigEndian), h.slope, h.intercept, out);
  return std::nullopt;
}

// Compressed or deflated data: DCMTK loads the whole file and decodes it to native little endian.
std::optional<std::string> readThroughToolkit(const DicomSliceHeader& h, float* out) {
  DcmFileFormat file;
  const OFCondition loaded = file.loadFile(h.path.c_str());
  if (loaded.bad()) return std::string("cannot be read (") + loaded.text() + ")";
  DcmDataset& ds = *file.getDataset();
  const E_TransferSyntax xfer = ds.getOriginalXfer();
  if (DcmXfer(xfer).isEncapsulated()) {
    const OFCondition decoded = ds.chooseRepresentation(EXS_LittleEndianExplicit, nullptr);
    if (decoded.bad() || !ds.canWriteXfer(EXS_LittleEndianExplicit)) {
      return "the " + h.transferSyntaxName + " pixel data cannot be decoded (" +
             std::string(decoded.text()) + ")";
    }
  }
  DcmElement* element = nullptr;
  if (ds.findAndGetElement(DCM_PixelData, element).bad() || element == nullptr) {
    return std::string("no pixel data after decoding");
  }
  const unsigned char* bytes = nullptr;
  Uint8* bytes8 = nullptr;
  Uint16* words = nullptr;
  if (element->getVR() == EVR_OB && element->getUint8Array(bytes8).good()) {
    bytes = bytes8;
  } else if (element->getUint16Array(words).good()) {
    bytes = reinterpret_cast<const unsigned char*>(words);  // host order words
  }
  const std::size_t need = sliceBytes(h);
  if (bytes == nullptr || element->getLength() < need) {
    return "the decoded pixel data holds " + std::to_string(element->getLength()) +
           " bytes where " + std::to_string(need) + " are needed";
  }
  decodeSamples(bytes, std::size_t(h.rows) * std::size_t(h.columns),
                formatOf(h, std::endian::native == std::endian::big), h.slope, h.intercept, out);
  return std::nullopt;
}

}  // namespace

void decodeSamples(const unsigned char* bytes, std::size_t count, const SampleFormat& f,
                   double slope, double intercept, float* out) {
  switch (f.bitsAllocated) {
    case 8:
      decodeOrdered<std::uint8_t>(bytes, count, f, slope, intercept, out);
      break;
    case 16:
      decodeOrdered<std::uint16_t>(bytes, count, f, slope, intercept, out);
      break;
    case 32:
      decodeOrdered<std::uint32_t>(bytes, count, f, slope, intercept, out);
      break;
    default:
      break;
  }
}

std::optional<std::string> checkSliceReadable(const DicomSliceHeader& h) {
  if (h.rows <= 0 || h.columns <= 0) {
    return "has no image size (Rows " + std::to_string(h.rows) + ", Columns " +
           std::to_string(h.columns) + ")";
  }
  if (h.frames != 1) {
    return "holds " + std::to_string(h.frames) +
           " frames (NumberOfFrames); only single-frame slices are read";
  }
  if (h.samplesPerPixel != 1 || (!h.photometric.empty() && h.photometric != "MONOCHROME1" &&
                                 h.photometric != "MONOCHROME2")) {
    return "is not a grayscale image (PhotometricInterpretation " + h.photometric + ", " +
           std::to_string(h.samplesPerPixel) + " samples per pixel)";
  }
  if (h.bitsAllocated != 8 && h.bitsAllocated != 16 && h.bitsAllocated != 32) {
    return "has BitsAllocated " + std::to_string(h.bitsAllocated) + "; only 8, 16 and 32 are read";
  }
  if (h.bitsStored < 1 || h.bitsStored > h.bitsAllocated || h.highBit >= h.bitsAllocated ||
      h.highBit + 1 < h.bitsStored) {
    return "has inconsistent BitsStored " + std::to_string(h.bitsStored) + " and HighBit " +
           std::to_string(h.highBit) + " for BitsAllocated " + std::to_string(h.bitsAllocated);
  }
  if (h.nativePixels) return checkNativeLength(h);
  initDicomToolkit();  // the decoders must be registered before asking for them
  const DcmXfer xfer(h.transferSyntaxUid.c_str());
  if (xfer.getXfer() == EXS_Unknown || xfer.isReferenced() ||
      (xfer.isEncapsulated() &&
       !DcmCodecList::canChangeCoding(xfer.getXfer(), EXS_LittleEndianExplicit))) {
    return "uses the transfer syntax " + h.transferSyntaxName + " (" + h.transferSyntaxUid +
           "), which this DCMTK build has no decoder for";
  }
  return std::nullopt;
}

std::optional<std::string> readSlicePixels(const DicomSliceHeader& h, float* out,
                                           std::vector<unsigned char>& scratch) {
  if (auto why = checkSliceReadable(h)) return why;
  return h.nativePixels ? readNative(h, out, scratch) : readThroughToolkit(h, out);
}

}  // namespace hes::pipeline::dicom
