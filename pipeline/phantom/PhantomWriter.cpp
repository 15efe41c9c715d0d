#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dctk.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "Phantom.h"
#include "PhantomRandom.h"
#include "pipeline/io/MetaImage.h"

namespace hes::pipeline {

namespace {

namespace fs = std::filesystem;

// A UID under the 2.25 root (a UUID as a decimal number, ISO/IEC 9834-8): 128 bits hashed from
// the seed and what the UID names, so every run with one seed writes the same UIDs.
std::string uidFor(std::uint32_t seed, std::uint64_t what) {
  const std::uint64_t hi = phantom::mix64((std::uint64_t(seed) << 32) ^ what ^ 0x5048414eull);
  const std::uint64_t lo = phantom::mix64(hi ^ what);
  std::array<std::uint32_t, 4> limbs = {std::uint32_t(hi >> 32), std::uint32_t(hi),
                                        std::uint32_t(lo >> 32), std::uint32_t(lo)};
  std::string digits;
  for (;;) {
    bool zero = true;
    std::uint64_t rest = 0;
    for (auto& limb : limbs) {
      const std::uint64_t cur = (rest << 32) | limb;
      limb = std::uint32_t(cur / 10);
      rest = cur % 10;
      zero = zero && limb == 0;
    }
    digits.insert(digits.begin(), char('0' + rest));
    if (zero) break;
  }
  return "2.25." + digits;
}

// Decimal String values: at most 16 characters.
std::string ds(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  std::string s = text;
  if (s.size() > 16) {
    std::snprintf(text, sizeof text, "%.6g", v);
    s = text;
  }
  return s;
}

std::string ds3(const glm::dvec3& v) {
  return ds(v.x) + "\\" + ds(v.y) + "\\" + ds(v.z);
}

std::optional<std::string> writeSlice(const Phantom& phantom, int k, const fs::path& file) {
  const VolumeGeometry& g = phantom.image->geometry;
  DcmFileFormat format;
  DcmDataset& d = *format.getDataset();
  const std::uint32_t seed = phantom.seed;
  bool ok = true;
  auto put = [&d, &ok](const DcmTagKey& key, const std::string& value) {
    ok = ok && d.putAndInsertString(key, value.c_str()).good();
  };
  auto put16 = [&d, &ok](const DcmTagKey& key, unsigned value) {
    ok = ok && d.putAndInsertUint16(key, Uint16(value)).good();
  };
  put(DCM_SpecificCharacterSet, "ISO_IR 100");
  put(DCM_ImageType, "DERIVED\\SECONDARY");
  put(DCM_SOPClassUID, UID_MRImageStorage);
  put(DCM_SOPInstanceUID, uidFor(seed, 0x1000000ull + std::uint64_t(k)));
  put(DCM_StudyDate, "20260101");
  put(DCM_SeriesDate, "20260101");
  put(DCM_StudyTime, "120000");
  put(DCM_SeriesTime, "120000");
  put(DCM_Modality, "MR");
  put(DCM_Manufacturer, "HES");
  put(DCM_SeriesDescription, "HES phantom T2");
  put(DCM_PatientName, "HES^Phantom");
  put(DCM_PatientID, "PHANTOM");
  put(DCM_PatientSex, "O");
  put(DCM_ScanningSequence, "SE");
  put(DCM_SequenceVariant, "NONE");
  put(DCM_MRAcquisitionType, "2D");
  put(DCM_SliceThickness, ds(g.spacing.z));
  put(DCM_SpacingBetweenSlices, ds(g.spacing.z));
  put(DCM_StudyInstanceUID, uidFor(seed, 1));
  put(DCM_SeriesInstanceUID, uidFor(seed, 2));
  put(DCM_FrameOfReferenceUID, uidFor(seed, 3));
  put(DCM_StudyID, "1");
  put(DCM_SeriesNumber, "1");
  put(DCM_InstanceNumber, std::to_string(k + 1));
  put(DCM_ImagePositionPatient, ds3(g.indexToPhysical(glm::dvec3(0, 0, k))));
  const glm::dvec3 row = g.direction[0], column = g.direction[1];
  put(DCM_ImageOrientationPatient, ds3(row) + "\\" + ds3(column));
  put(DCM_SliceLocation, ds(g.indexToPhysical(glm::dvec3(0, 0, k)).z));
  put16(DCM_SamplesPerPixel, 1);
  put(DCM_PhotometricInterpretation, "MONOCHROME2");
  put16(DCM_Rows, unsigned(g.dims.y));
  put16(DCM_Columns, unsigned(g.dims.x));
  // PixelSpacing is the row spacing (between rows, along j) first.
  put(DCM_PixelSpacing, ds(g.spacing.y) + "\\" + ds(g.spacing.x));
  put16(DCM_BitsAllocated, 16);
  put16(DCM_BitsStored, 16);
  put16(DCM_HighBit, 15);
  put16(DCM_PixelRepresentation, 0);
  put(DCM_RescaleIntercept, "0");
  put(DCM_RescaleSlope, "1");
  put(DCM_RescaleType, "US");
  if (!ok) return "could not build the DICOM header";
  const std::size_t plane = std::size_t(g.dims.x) * std::size_t(g.dims.y);
  std::vector<Uint16> pixels(plane);
  const float* src = phantom.image->voxels.data() + std::size_t(k) * plane;
  for (std::size_t n = 0; n < plane; ++n)
    pixels[n] = Uint16(std::clamp(src[n], 0.0f, 65535.0f));
  if (d.putAndInsertUint16Array(DCM_PixelData, pixels.data(), static_cast<unsigned long>(plane))
          .bad()) {
    return "could not store the pixel data";
  }
  const OFCondition status = format.saveFile(file.c_str(), EXS_LittleEndianExplicit);
  if (status.bad()) return std::string("could not write the file: ") + status.text();
  return std::nullopt;
}

bool isSliceName(const std::string& name) {
  if (name.size() != 10 || name.compare(0, 2, "IM") != 0 || name.compare(6, 4, ".dcm") != 0) {
    return false;
  }
  return std::all_of(name.begin() + 2, name.begin() + 6,
                     [](char c) { return c >= '0' && c <= '9'; });
}

nlohmann::json caseJson(const Phantom& phantom) {
  const VolumeGeometry& g = phantom.image->geometry;
  std::size_t liver = 0;
  for (auto v : phantom.truth->voxels)
    liver += v != 0 ? 1 : 0;
  nlohmann::json seeds = nlohmann::json::array();
  for (const auto& s : phantom.seeds)
    seeds.push_back({s.x, s.y, s.z});
  const double ml = double(liver) * g.spacing.x * g.spacing.y * g.spacing.z / 1000.0;
  return {
      {"modality", "MR"},
      {"sequence", "T2 (synthetic phantom)"},
      {"phantom_seed", phantom.seed},
      {"dims", {g.dims.x, g.dims.y, g.dims.z}},
      {"spacing_mm", {g.spacing.x, g.spacing.y, g.spacing.z}},
      {"lower", phantom.lower},
      {"upper", phantom.upper},
      {"seeds_ijk", seeds},
      {"liver_voxels", liver},
      {"liver_ml", std::round(ml * 10.0) / 10.0},
      {"ground_truth", "liver_mask.mha (MetaImage, uint8 0/1, same grid as the series)"},
      {"series", "dicom/"},
      {"seeds_note",
       "voxel indices [column i, row j, slice k], k counted along the slice normal from the "
       "first slice in patient order"},
  };
}

std::optional<sg::Diagnostic> writeCase(const Phantom& phantom, const fs::path& outDir) {
  if (!phantom.image || !phantom.truth) {
    return sg::Diagnostic::inFile(outDir.string(), "no phantom to write");
  }
  std::error_code ec;
  const fs::path dicomDir = outDir / "dicom";
  fs::create_directories(dicomDir, ec);
  if (ec) return sg::Diagnostic::inFile(dicomDir.string(), "cannot create: " + ec.message());
  // Slices of an earlier phantom go (a smaller grid leaves none behind); anything else there
  // would mix into the series, so it is an error.
  for (const auto& e : fs::directory_iterator(dicomDir)) {
    if (!isSliceName(e.path().filename().string())) {
      return sg::Diagnostic::inFile(e.path().string(),
                                    "the phantom's DICOM folder holds a file it did not write");
    }
  }
  for (const auto& e : fs::directory_iterator(dicomDir)) {
    fs::remove(e.path(), ec);
    if (ec) return sg::Diagnostic::inFile(e.path().string(), "cannot remove: " + ec.message());
  }
  for (int k = 0; k < phantom.image->geometry.dims.z; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "IM%04d.dcm", k + 1);
    if (auto why = writeSlice(phantom, k, dicomDir / name)) {
      return sg::Diagnostic::inFile((dicomDir / name).string(), *why);
    }
  }
  if (auto error = writeMetaImage(*phantom.truth, outDir / "liver_mask.mha")) return error;
  const fs::path jsonPath = outDir / "case.json";
  std::ofstream json(jsonPath, std::ios::binary | std::ios::trunc);
  json << caseJson(phantom).dump(2) << "\n";
  json.close();
  if (!json) return sg::Diagnostic::inFile(jsonPath.string(), "could not write the file");
  return std::nullopt;
}

}  // namespace

std::optional<sg::Diagnostic> writePhantomCase(const Phantom& phantom, const fs::path& outDir) {
  try {
    return writeCase(phantom, outDir);
  } catch (const std::exception& e) {
    return sg::Diagnostic::inFile(outDir.string(),
                                  std::string("cannot write the phantom: ") + e.what());
  }
}

}  // namespace hes::pipeline
