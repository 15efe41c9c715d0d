#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "OsgtTextWriter.h"
#include "sg/core/Object.h"
#include "sg/io/Diagnostic.h"
#include "sg/state/Image.h"

namespace hes::osgt {

// Something in the scene that an .osgt file cannot say (a NaN coordinate, a cycle); caught by
// writeOsgt() and returned as a failed WriteResult.
class OsgtWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The attribute index HES stores tangents at (osgUtil::TangentSpaceGenerator's usual place).
inline constexpr std::uint32_t kTangentAttribute = 6;

// What the parts of the writer share: the text, the UniqueIDs given to shared objects so that a
// second use is written as a reference, and the images to save beside the file.
struct OsgtWriteState {
  OsgtTextWriter out;
  std::unordered_map<const sg::Object*, std::uint32_t> ids;
  std::vector<const sg::Image*> images;
  std::vector<sg::Diagnostic> warnings;
  bool writeImages = false;

  // The id of an object written before, or 0.
  std::uint32_t idOf(const sg::Object* object) const {
    auto it = ids.find(object);
    return it == ids.end() ? 0 : it->second;
  }
  std::uint32_t assignId(const sg::Object* object) {
    const std::uint32_t id = out.nextId();
    if (object) ids[object] = id;
    return id;
  }
};

}  // namespace hes::osgt
