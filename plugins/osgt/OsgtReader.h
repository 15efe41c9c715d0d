#pragma once

#include <string>
#include <string_view>

#include "sg/io/Options.h"
#include "sg/io/ReadResult.h"

namespace hes::osgt {

// Reads the .osgt subset HES shares with OpenSceneGraph 3.6 from text held in memory.
// `fileName` names the file in diagnostics and is where relative image names are looked up.
// Unknown classes are skipped with a warning; malformed input gives a failure whose diagnostic
// carries file, line and column. Never throws.
//
// Options: "osgt.loadImages" (default true) loads the pixels of referenced images through
// sg::Registry::instance(); false keeps only their file names.
sg::NodeResult readOsgt(std::string_view text, const std::string& fileName,
                        const sg::Options& options);

}  // namespace hes::osgt
