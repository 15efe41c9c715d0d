#pragma once

#include <array>
#include <cstddef>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "pipeline/volume/VolumeGeometry.h"
#include "sg/io/Diagnostic.h"

namespace hes::pipeline::dicom {

// Where one slice lies, as its header says (DICOM PS3.3 C.7.6.2).
struct SlicePlacement {
  std::string name;                    // for messages: the file, relative to the series folder
  std::optional<glm::dvec3> position;  // ImagePositionPatient
  std::optional<std::array<glm::dvec3, 2>> orientation;  // row (i) and column (j) cosines
  std::optional<glm::dvec2> pixelSpacing;  // as stored: (between rows, between columns)
  std::optional<double> sliceThickness;
};

// The slices in patient order along the normal and the grid they make. geometry.dims.x and .y
// are left for the caller (they come from Rows and Columns).
struct SliceStack {
  VolumeGeometry geometry;
  std::vector<std::size_t> order;  // indices into the placements, k = 0 first
  std::vector<sg::Diagnostic> warnings;
};

// Sorts by position projected on the normal (row cosine x column cosine), takes the slice
// spacing from the positions (never SpacingBetweenSlices), and refuses duplicate positions,
// gaps, irregular steps and mixed orientations or pixel spacings. `folder` names the series in
// diagnostics.
std::variant<SliceStack, sg::Diagnostic> stackSlices(const std::string& folder,
                                                     const std::vector<SlicePlacement>& slices);

}  // namespace hes::pipeline::dicom
