#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "pipeline/volume/VolumeGeometry.h"
#include "sg/io/Diagnostic.h"

namespace hes::pipeline {

// The scalar element types of ITK's MetaIO that a volume can be read from.
enum class MetaElementType { UChar, Char, UShort, Short, UInt, Int, Float, Double };

std::size_t elementSize(MetaElementType type);
std::string_view elementTypeName(MetaElementType type);  // "MET_FLOAT"
bool isFloatingPoint(MetaElementType type);

// What the text header of a MetaImage says: the geometry (2D images become one slice) and where
// and how the voxels are stored.
struct MetaImageHeader {
  int nDims = 3;
  VolumeGeometry geometry;
  MetaElementType elementType = MetaElementType::UChar;
  bool byteOrderMSB = false;
  bool compressed = false;
  std::optional<std::uint64_t> compressedDataSize;
  // Bytes to skip at the start of an external data file; -1: the data is the file's tail.
  std::int64_t headerSize = 0;
  // "LOCAL" (voxels follow the header in the same file) or a path relative to the header.
  std::string dataFile;
  std::uint32_t dataFileLine = 0;
  // Offset of the first data byte after the header text (meaningful for LOCAL).
  std::size_t dataOffset = 0;
  // "CT", "MR", "NM" or "US" from Modality = MET_MOD_..; empty when absent or unknown.
  std::string modality;

  bool local() const { return dataFile == "LOCAL"; }
};

// Parses the header at the start of `text` up to and including the ElementDataFile line (the
// last key; what follows is data). Errors name `fileName` and the line. Never throws.
std::variant<MetaImageHeader, sg::Diagnostic> parseMetaImageHeader(std::string_view text,
                                                                   const std::string& fileName);

}  // namespace hes::pipeline
