#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "sg/io/Options.h"
#include "sg/io/ReadResult.h"
#include "sg/nodes/Node.h"  // complete, so that callers can destroy the NodeResult

namespace hes::stl {

// Parses an STL file held in memory, ASCII or binary (see StlReader.cpp for how the two are told
// apart). Never throws; errors name `fileName` with a line and column (ASCII) or a byte offset
// (binary). Options: "stl.weld" (bool) welds corners by exact position into an indexed mesh.
sg::NodeResult readStl(std::string_view bytes, const std::string& fileName,
                       const sg::Options& options);

// Writes every triangle under `node` (transforms applied, every primitive mode) as binary STL, or
// as ASCII with the option "stl.ascii" (one solid per geometry). Facet normals are computed from
// the triangles.
sg::WriteResult writeStl(const sg::Node& node, const std::filesystem::path& file,
                         const sg::Options& options);

}  // namespace hes::stl
