#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <glm/glm.hpp>
#include <optional>
#include <string>

namespace hes::pipeline::dicom {

// What one DICOM file says about itself, read up to (not including) its pixel data. Only the
// tags a volume needs: nothing that identifies the patient is ever read.
struct DicomSliceHeader {
  std::filesystem::path path;
  std::uintmax_t fileSize = 0;

  std::string seriesUid;
  std::string modality;
  std::string seriesDescription;

  int rows = 0;
  int columns = 0;
  int bitsAllocated = 0;
  int bitsStored = 0;
  int highBit = 0;
  int pixelRepresentation = 0;  // 1: two's complement
  int samplesPerPixel = 1;
  long frames = 1;
  std::string photometric;

  std::optional<glm::dvec3> position;                    // ImagePositionPatient
  std::optional<std::array<glm::dvec3, 2>> orientation;  // row and column direction cosines
  std::optional<glm::dvec2> pixelSpacing;  // as stored: (between rows, between columns)
  std::optional<double> sliceThickness;
  double slope = 1.0;
  double intercept = 0.0;

  std::string transferSyntaxUid;
  std::string transferSyntaxName;
  // Where the pixel data's value starts in the file and how long it says it is; -1 where the
  // file offset is unknown (deflated data sets), and length 0xFFFFFFFF for encapsulated data.
  std::int64_t pixelOffset = -1;
  std::uint32_t pixelLength = 0;
  // Native (uncompressed) little or big endian: pixel bytes are read straight from the file.
  bool nativePixels = false;
  bool bigEndian = false;
};

enum class DicomFileKind {
  slice,     // a DICOM image: header filled in
  notDicom,  // not a DICOM file at all (skipped with a warning)
  notImage,  // DICOM but without pixel data (DICOMDIR, structured report, ...)
  broken,    // claims to be DICOM but cannot be read: `reason` says why
};

struct DicomFileScan {
  DicomFileKind kind = DicomFileKind::notDicom;
  DicomSliceHeader header;
  std::string reason;
};

// Reads the header of one file. Never throws; never reads the pixel data.
DicomFileScan scanDicomFile(const std::filesystem::path& path);

}  // namespace hes::pipeline::dicom
