#include "DicomSliceHeader.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdatset.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcistrmf.h>
#include <dcmtk/dcmdata/dcxfer.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>

#include "DicomToolkit.h"

namespace hes::pipeline::dicom {

namespace {

namespace fs = std::filesystem;

enum class Value { absent, ok, bad };

std::string trimmed(const OFString& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\0'))
    ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\0'))
    --e;
  return std::string(s.c_str() + b, e - b);
}

std::string text(DcmDataset& ds, const DcmTagKey& key) {
  OFString s;
  if (ds.findAndGetOFStringArray(key, s).bad()) return {};
  return trimmed(s);
}

// A decimal string (DS) with exactly `n` finite values separated by backslashes.
Value numbers(DcmDataset& ds, const DcmTagKey& key, std::size_t n, double* out) {
  if (!ds.tagExistsWithValue(key)) return Value::absent;
  OFString s;
  if (ds.findAndGetOFStringArray(key, s).bad()) return Value::bad;
  const char* p = s.c_str();
  const char* end = p + s.size();
  while (end > p && (end[-1] == ' ' || end[-1] == '\0'))
    --end;  // padding to an even length
  for (std::size_t i = 0; i < n; ++i) {
    while (p < end && *p == ' ')
      ++p;
    if (p < end && *p == '+') ++p;  // DS allows a leading plus; from_chars does not
    const auto [next, ec] = std::from_chars(p, end, out[i]);
    if (ec != std::errc() || !std::isfinite(out[i])) return Value::bad;
    p = next;
    while (p < end && *p == ' ')
      ++p;
    if (i + 1 < n) {
      if (p == end || *p != '\\') return Value::bad;
      ++p;
    }
  }
  return p == end ? Value::ok : Value::bad;
}

int unsignedShort(DcmDataset& ds, const DcmTagKey& key, int fallback) {
  Uint16 v = 0;
  return ds.findAndGetUint16(key, v).good() ? int(v) : fallback;
}

bool readBytesAt(const fs::path& path, std::int64_t offset, unsigned char* out, std::size_t n) {
  if (offset < 0) return false;
  std::ifstream in(path, std::ios::binary);
  in.seekg(offset);
  in.read(reinterpret_cast<char*>(out), std::streamsize(n));
  return std::size_t(in.gcount()) == n;
}

// A data set without the 128-byte preamble still starts with a group 0002 or 0008 tag; this
// keeps DCMTK from parsing every text file in a folder as an implicit-VR data set.
bool looksLikeBareDataset(const unsigned char* b) {
  return (b[1] == 0x00 && (b[0] == 0x02 || b[0] == 0x08)) ||
         (b[0] == 0x00 && (b[1] == 0x02 || b[1] == 0x08));
}

// DCMTK stopped right after the tag and length of (7FE0,0010): find the value's length in the
// bytes before the stream position, the one place a file offset for the pixel data is known.
bool locatePixelData(const fs::path& path, std::int64_t end, const DcmXfer& xfer,
                     std::uint32_t& length) {
  unsigned char b[12];
  if (end < 12 || !readBytesAt(path, end - 12, b, sizeof b)) return false;
  const bool big = xfer.isBigEndian();
  auto u16 = [big](const unsigned char* p) {
    return big ? unsigned(p[0]) << 8 | p[1] : unsigned(p[1]) << 8 | p[0];
  };
  auto u32 = [big](const unsigned char* p) {
    return big ? std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 |
                     p[3]
               : std::uint32_t(p[3]) << 24 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[1]) << 8 |
                     p[0];
  };
  auto isPixelTag = [&](const unsigned char* p) {
    return u16(p) == 0x7FE0 && u16(p + 2) == 0x0010;
  };
  if (xfer.isImplicitVR()) {
    if (!isPixelTag(b + 4)) return false;
    length = u32(b + 8);
    return true;
  }
  if (isPixelTag(b) && b[6] == 0 && b[7] == 0) {  // OB, OW, UN: two reserved bytes, long length
    length = u32(b + 8);
    return true;
  }
  if (isPixelTag(b + 4)) {  // a non-standard VR with a two-byte length
    length = u16(b + 10);
    return true;
  }
  return false;
}

}  // namespace

DicomFileScan scanDicomFile(const fs::path& path) {
  initDicomToolkit();
  DicomFileScan scan;
  DicomSliceHeader& h = scan.header;
  h.path = path;
  std::error_code ec;
  h.fileSize = fs::file_size(path, ec);
  if (ec) {
    scan.kind = DicomFileKind::broken;
    scan.reason = "cannot read the file: " + ec.message();
    return scan;
  }
  unsigned char start[132] = {};
  if (h.fileSize < 8 || !readBytesAt(path, 0, start, std::min<std::size_t>(132, h.fileSize))) {
    return scan;  // notDicom
  }
  const bool magic = h.fileSize >= 132 && std::memcmp(start + 128, "DICM", 4) == 0;
  if (!magic && !looksLikeBareDataset(start)) return scan;

  DcmFileFormat file;
  DcmInputFileStream stream(path.c_str());
  if (stream.status().bad()) {
    scan.kind = DicomFileKind::broken;
    scan.reason = std::string("cannot open the file: ") + stream.status().text();
    return scan;
  }
  file.transferInit();
  const OFCondition read =
      file.readUntilTag(stream, EXS_Unknown, EGL_noChange, DCM_MaxReadLength, DCM_PixelData);
  file.transferEnd();
  const std::int64_t streamPos = std::int64_t(stream.tell());
  DcmDataset& ds = *file.getDataset();
  if (read.bad()) {
    if (!magic) return scan;  // bytes that only looked like a data set
    scan.kind = DicomFileKind::broken;
    scan.reason = std::string("the DICOM header cannot be read (") + read.text() + ")";
    return scan;
  }
  h.seriesUid = text(ds, DCM_SeriesInstanceUID);
  if (!magic && (h.seriesUid.empty() || !ds.tagExists(DCM_Rows))) return scan;

  const DcmXfer xfer(ds.getOriginalXfer());
  h.transferSyntaxUid = xfer.getXferID();
  h.transferSyntaxName = xfer.getXferName();
  const bool deflated = xfer.getStreamCompression() != ESC_none;
  bool hasPixels = false;
  if (!deflated) {
    hasPixels = locatePixelData(path, streamPos, xfer, h.pixelLength);
    if (hasPixels) h.pixelOffset = streamPos;
  } else {
    // Offsets inside an inflated stream are not file offsets; DCMTK reads these pixels itself.
    hasPixels = ds.tagExists(DCM_Rows) && ds.tagExists(DCM_Columns);
  }
  if (!hasPixels) {
    scan.kind = DicomFileKind::notImage;
    return scan;
  }
  h.nativePixels = !deflated && xfer.isNotEncapsulated() && !xfer.isReferenced();
  h.bigEndian = xfer.isBigEndian();

  h.modality = text(ds, DCM_Modality);
  h.seriesDescription = text(ds, DCM_SeriesDescription);
  h.rows = unsignedShort(ds, DCM_Rows, 0);
  h.columns = unsignedShort(ds, DCM_Columns, 0);
  h.bitsAllocated = unsignedShort(ds, DCM_BitsAllocated, 0);
  h.bitsStored = unsignedShort(ds, DCM_BitsStored, h.bitsAllocated);
  h.highBit = unsignedShort(ds, DCM_HighBit, h.bitsStored - 1);
  h.pixelRepresentation = unsignedShort(ds, DCM_PixelRepresentation, 0);
  h.samplesPerPixel = unsignedShort(ds, DCM_SamplesPerPixel, 1);
  h.photometric = text(ds, DCM_PhotometricInterpretation);
  Sint32 frames = 1;
  if (ds.tagExistsWithValue(DCM_NumberOfFrames) &&
      ds.findAndGetSint32(DCM_NumberOfFrames, frames).bad()) {
    frames = -1;
  }
  h.frames = frames;

  auto malformed = [&scan](const char* what) {
    scan.kind = DicomFileKind::broken;
    scan.reason = std::string(what) + " is malformed";
    return scan;
  };
  double v[6];
  switch (numbers(ds, DCM_ImagePositionPatient, 3, v)) {
    case Value::ok:
      h.position = glm::dvec3(v[0], v[1], v[2]);
      break;
    case Value::bad:
      return malformed("ImagePositionPatient");
    case Value::absent:
      break;
  }
  switch (numbers(ds, DCM_ImageOrientationPatient, 6, v)) {
    case Value::ok:
      h.orientation = {glm::dvec3(v[0], v[1], v[2]), glm::dvec3(v[3], v[4], v[5])};
      break;
    case Value::bad:
      return malformed("ImageOrientationPatient");
    case Value::absent:
      break;
  }
  switch (numbers(ds, DCM_PixelSpacing, 2, v)) {
    case Value::ok:
      h.pixelSpacing = glm::dvec2(v[0], v[1]);
      break;
    case Value::bad:
      return malformed("PixelSpacing");
    case Value::absent:
      break;
  }
  if (numbers(ds, DCM_SliceThickness, 1, v) == Value::ok && v[0] > 0) h.sliceThickness = v[0];
  switch (numbers(ds, DCM_RescaleSlope, 1, v)) {
    case Value::ok:
      h.slope = v[0];
      break;
    case Value::bad:
      return malformed("RescaleSlope");
    case Value::absent:
      break;
  }
  switch (numbers(ds, DCM_RescaleIntercept, 1, v)) {
    case Value::ok:
      h.intercept = v[0];
      break;
    case Value::bad:
      return malformed("RescaleIntercept");
    case Value::absent:
      break;
  }
  scan.kind = DicomFileKind::slice;
  return scan;
}

}  // namespace hes::pipeline::dicom
