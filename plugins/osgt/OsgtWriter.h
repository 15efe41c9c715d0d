#pragma once

#include <filesystem>
#include <string>
#include <variant>

#include "sg/io/Diagnostic.h"
#include "sg/io/Options.h"
#include "sg/io/ReadResult.h"
#include "sg/nodes/Node.h"

namespace hes::osgt {

// Writes a scene as .osgt that OpenSceneGraph 3.6 reads without a warning. Groups, transforms
// (osg::MatrixTransform), switches, cameras, geometry and state sets map onto their osg classes;
// an sg::HapticNode becomes an osg::Group whose user data carries the HES class and the tissue
// material, so that OpenSceneGraph keeps it and the geometry under it. Shared nodes, state sets
// and images are written once and referenced by UniqueID after that.
//
// Options: "osgt.writeImages" (default false) also saves every texture image that has pixels
// and a file name beside the file, through sg::Registry::instance(); otherwise images are only
// referenced by name.
sg::WriteResult writeOsgt(const sg::Node& node, const std::filesystem::path& file,
                          const sg::Options& options);

// The text writeOsgt() puts in the file, or why the scene cannot be written. Saves no images.
std::variant<std::string, sg::Diagnostic> formatOsgt(const sg::Node& node,
                                                     const sg::Options& options);

}  // namespace hes::osgt
