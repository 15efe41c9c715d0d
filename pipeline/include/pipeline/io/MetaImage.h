#pragma once

#include <filesystem>
#include <optional>
#include <string_view>
#include <variant>

#include "pipeline/io/MetaImageHeader.h"
#include "pipeline/volume/Volume.h"
#include "sg/core/ref_ptr.h"
#include "sg/io/Diagnostic.h"

namespace hes::pipeline {

// ITK MetaImage (.mha: header and voxels in one file; .mhd: header with the voxels in a file
// beside it), geometry included, as ITK, ITK-SNAP and 3D Slicer read and write it. Any scalar
// element type is read; zlib-compressed data is read when libpipeline was built with zlib.

// Any element type, converted to float.
std::variant<sg::ref_ptr<ImageVolume>, sg::Diagnostic> readImageVolume(
    const std::filesystem::path& path);
// A mask: every non-zero voxel becomes 1. Floating-point data is accepted only when every value
// is a whole non-negative number (a mask saved as float), so an intensity image is not taken for
// a mask by mistake.
std::variant<sg::ref_ptr<LabelVolume>, sg::Diagnostic> readLabelVolume(
    const std::filesystem::path& path);

// The same reads from the bytes of a .mha or .mhd already in memory (a fuzzer's input, a
// download): `path` is the name errors give, and a relative ElementDataFile is looked up beside
// it, as if the bytes had been read from `path`.
std::variant<sg::ref_ptr<ImageVolume>, sg::Diagnostic> readImageVolumeFromMemory(
    std::string_view bytes, const std::filesystem::path& path);
std::variant<sg::ref_ptr<LabelVolume>, sg::Diagnostic> readLabelVolumeFromMemory(
    std::string_view bytes, const std::filesystem::path& path);

// Writes MET_FLOAT (image) or MET_UCHAR (mask), uncompressed; ".mha" gives one file, ".mhd" a
// header and NAME.raw beside it. Everything is written to temporary siblings and renamed at the
// end, so a failed write leaves no file behind. nullopt on success.
std::optional<sg::Diagnostic> writeMetaImage(const ImageVolume& volume,
                                             const std::filesystem::path& path);
std::optional<sg::Diagnostic> writeMetaImage(const LabelVolume& volume,
                                             const std::filesystem::path& path);

}  // namespace hes::pipeline
