#pragma once

#include <string>
#include <string_view>

#include "sg/io/ReadResult.h"

namespace hes::stl {

// Reads ASCII STL: one or more `solid NAME ... endsolid` blocks of
// `facet normal nx ny nz / outer loop / vertex x y z (three or more) / endloop / endfacet`.
// Keywords are matched without regard to case (some exporters shout). A loop of more than three
// vertices is split into a fan; a facet without `normal` gets the triangle's own.
sg::NodeResult readStlAscii(std::string_view text, const std::string& fileName, bool weld);

}  // namespace hes::stl
