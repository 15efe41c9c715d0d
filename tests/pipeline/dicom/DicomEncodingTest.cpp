#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcpixseq.h>
#include <dcmtk/dcmdata/dcpxitem.h>
#include <dcmtk/dcmdata/dcrleerg.h>
#include <dcmtk/dcmdata/dctk.h>
#include <dcmtk/dcmjpeg/djencode.h>
#include <gtest/gtest.h>

#include <functional>

#include "DicomSeriesReader.h"
#include "DicomTestSupport.h"
#include "hes_test/TestEnvironment.h"

namespace hp = hes::pipeline;
using namespace dicom_test;

namespace {

using Edit = std::function<void(DcmDataset&)>;

// Writes a copy of `from` as `to` in another encoding, after an optional edit.
void rewrite(const fs::path& from, const fs::path& to, E_TransferSyntax xfer, const Edit& edit = {},
             E_FileWriteMode mode = EWM_fileformat) {
  static const bool registered = [] {
    DcmRLEEncoderRegistration::registerCodecs();
    DJEncoderRegistration::registerCodecs();
    return true;
  }();
  (void)registered;
  DcmFileFormat file;
  ASSERT_TRUE(file.loadFile(from.c_str()).good());
  DcmDataset& ds = *file.getDataset();
  ASSERT_TRUE(ds.loadAllDataIntoMemory().good());
  if (edit) edit(ds);
  if (DcmXfer(xfer).isEncapsulated()) {
    ASSERT_TRUE(ds.chooseRepresentation(xfer, nullptr).good());
    ASSERT_TRUE(ds.canWriteXfer(xfer));
  }
  const OFCondition saved =
      file.saveFile(to.c_str(), xfer, EET_ExplicitLength, EGL_recalcGL, EPD_noChange, 0, 0, mode);
  ASSERT_TRUE(saved.good()) << saved.text();
}

// Four consecutive slices of a real series, rewritten; the reader must give the same volume.
void expectSameVolume(const fs::path& series, const std::vector<std::string>& names,
                      E_TransferSyntax xfer, E_FileWriteMode mode = EWM_fileformat) {
  hes_test::TempDir plain, coded;
  for (const auto& n : names) {
    fs::copy_file(series / n, plain / n);
    rewrite(series / n, coded / n, xfer, {}, mode);
  }
  const auto a = hp::readDicomSeries(plain.path());
  const auto b = hp::readDicomSeries(coded.path());
  ASSERT_TRUE(a.ok()) << a.error->format();
  ASSERT_TRUE(b.ok()) << b.error->format();
  EXPECT_TRUE(a.volume->geometry.sameGrid(b.volume->geometry, 1e-9));
  EXPECT_EQ(a.volume->voxels, b.volume->voxels) << DcmXfer(xfer).getXferName();
}

const std::vector<std::string> kCt = {"image_40", "image_41", "image_42", "image_43"};
const std::vector<std::string> kMr = {"IM0010.dcm", "IM0011.dcm", "IM0012.dcm", "IM0013.dcm"};

fs::path ct() {
  return caseDir("ircadb-ct-1.17") / "dicom";
}
fs::path mr() {
  return caseDir("chaos-mr-t2spir-1") / "dicom";
}

TEST(DicomEncoding, CompressedSlicesDecodeToTheSameValues) {
  expectSameVolume(ct(), kCt, EXS_RLELossless);
  expectSameVolume(ct(), kCt, EXS_JPEGProcess14SV1);
  expectSameVolume(mr(), kMr, EXS_RLELossless);
  expectSameVolume(caseDir("ircadb-ct-1.17") / "liver_mask_dicom", kCt, EXS_RLELossless);
}

TEST(DicomEncoding, NativeEncodingsReadAlike) {
  expectSameVolume(ct(), kCt, EXS_BigEndianExplicit);
  expectSameVolume(ct(), kCt, EXS_LittleEndianImplicit);
  expectSameVolume(mr(), kMr, EXS_DeflatedLittleEndianExplicit);
  // A bare data set without preamble and meta header.
  expectSameVolume(mr(), kMr, EXS_LittleEndianImplicit, EWM_dataset);
}

// The series with one slice edited; returns the read's error.
std::string errorWithEditedSlice(const Edit& edit,
                                 E_TransferSyntax xfer = EXS_LittleEndianExplicit) {
  hes_test::TempDir dir;
  for (const auto& n : kMr)
    fs::copy_file(mr() / n, dir / n);
  rewrite(mr() / kMr[1], dir / kMr[1], xfer, edit);
  const auto r = hp::readDicomSeries(dir.path());
  expectNoPatientData(messages(r));
  EXPECT_FALSE(r.ok());
  return r.error ? r.error->format() : std::string();
}

TEST(DicomEncoding, UndecodableTransferSyntaxIsNamed) {
  hes_test::TempDir dir;
  DcmFileFormat file;
  ASSERT_TRUE(file.loadFile((mr() / kMr[0]).c_str()).good());
  auto* sequence = new DcmPixelSequence(DcmTag(DCM_PixelData, EVR_OB));
  sequence->insert(new DcmPixelItem(DcmTag(DCM_Item, EVR_OB)));  // empty offset table
  auto* fragment = new DcmPixelItem(DcmTag(DCM_Item, EVR_OB));
  const Uint8 junk[64] = {0xFF, 0x4F, 0xFF, 0x51};
  fragment->putUint8Array(junk, sizeof junk);
  sequence->insert(fragment);
  auto* pixels = new DcmPixelData(DCM_PixelData);
  pixels->putOriginalRepresentation(EXS_JPEG2000LosslessOnly, nullptr, sequence);
  ASSERT_TRUE(file.getDataset()->insert(pixels, true).good());
  ASSERT_TRUE(file.saveFile((dir / "j2k.dcm").c_str(), EXS_JPEG2000LosslessOnly).good());
  const auto r = hp::readDicomSeries(dir.path());
  ASSERT_TRUE(r.error);
  const std::string e = r.error->format();
  EXPECT_TRUE(contains(e, "j2k.dcm")) << e;
  EXPECT_TRUE(contains(e, "JPEG 2000")) << e;
  EXPECT_TRUE(contains(e, "1.2.840.10008.1.2.4.90")) << e;
}

TEST(DicomEncoding, MixedSizesAreRefused) {
  const std::string e = errorWithEditedSlice([](DcmDataset& ds) {
    ds.putAndInsertUint16(DCM_Rows, 128);
    ds.putAndInsertUint16(DCM_Columns, 128);
    std::vector<Uint16> pixels(128 * 128, 7);
    ds.putAndInsertUint16Array(DCM_PixelData, pixels.data(), pixels.size());
  });
  EXPECT_TRUE(contains(e, "mixed image sizes")) << e;
  EXPECT_TRUE(contains(e, "128 x 128")) << e;
}

TEST(DicomEncoding, HostileHeadersAreRefusedBeforeReading) {
  auto e = errorWithEditedSlice(
      [](DcmDataset& ds) { ds.putAndInsertString(DCM_ImagePositionPatient, "nan\\0\\0"); });
  EXPECT_TRUE(contains(e, "ImagePositionPatient is malformed")) << e;
  e = errorWithEditedSlice([](DcmDataset& ds) {
    ds.putAndInsertUint16(DCM_Rows, 65535);
    ds.putAndInsertUint16(DCM_Columns, 65535);
  });
  EXPECT_TRUE(contains(e, "PixelData holds 131072 bytes")) << e;
  e = errorWithEditedSlice([](DcmDataset& ds) { ds.putAndInsertString(DCM_NumberOfFrames, "2"); });
  EXPECT_TRUE(contains(e, "frames")) << e;
  e = errorWithEditedSlice([](DcmDataset& ds) {
    ds.putAndInsertString(DCM_PhotometricInterpretation, "RGB");
    ds.putAndInsertUint16(DCM_SamplesPerPixel, 3);
  });
  EXPECT_TRUE(contains(e, "not a grayscale image")) << e;
  e = errorWithEditedSlice([](DcmDataset& ds) {
    ds.putAndInsertString(DCM_ImageOrientationPatient, "0\\1\\0\\1\\0\\0");
  });
  EXPECT_TRUE(contains(e, "mixed orientations")) << e;
  e = errorWithEditedSlice([](DcmDataset& ds) {
    OFString z;
    ds.findAndGetOFString(DCM_ImagePositionPatient, z, 2);
    const double moved = std::stod(z.c_str()) + 2.0;
    OFString x, y;
    ds.findAndGetOFString(DCM_ImagePositionPatient, x, 0);
    ds.findAndGetOFString(DCM_ImagePositionPatient, y, 1);
    ds.putAndInsertString(
        DCM_ImagePositionPatient,
        (std::string(x.c_str()) + "\\" + y.c_str() + "\\" + std::to_string(moved)).c_str());
  });
  EXPECT_TRUE(contains(e, "irregular slice spacing")) << e;
}

TEST(DicomEncoding, PerSliceRescaleIsApplied) {
  hes_test::TempDir dir;
  for (const auto& n : kMr)
    fs::copy_file(mr() / n, dir / n);
  rewrite(mr() / kMr[2], dir / kMr[2], EXS_LittleEndianExplicit, [](DcmDataset& ds) {
    ds.putAndInsertString(DCM_RescaleSlope, "0.5");
    ds.putAndInsertString(DCM_RescaleIntercept, "-10");
  });
  const auto r = hp::readDicomSeries(dir.path());
  ASSERT_TRUE(r.ok()) << r.error->format();
  const auto ref = referencePixels(mr() / kMr[2]);
  // Files IM0010..13 run downwards, so IM0012 is k = 1.
  const std::size_t plane = ref.size();
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < plane; ++i) {
    wrong += r.volume->voxels[plane + i] != float(ref[i] * 0.5 - 10.0);
  }
  EXPECT_EQ(wrong, 0u);
}

}  // namespace
