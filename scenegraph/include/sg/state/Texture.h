#pragma once

#include <cstdint>

#include "sg/core/ref_ptr.h"
#include "sg/state/Image.h"

namespace sg {

enum class Wrap : std::uint8_t { Repeat, ClampToEdge, ClampToBorder, MirroredRepeat };
enum class Filter : std::uint8_t {
  Nearest,
  Linear,
  NearestMipmapNearest,
  LinearMipmapNearest,
  NearestMipmapLinear,
  LinearMipmapLinear
};

// A 2D texture bound to one unit of a state set.
struct Texture {
  ref_ptr<Image> image;
  Wrap wrapS = Wrap::Repeat;
  Wrap wrapT = Wrap::Repeat;
  Wrap wrapR = Wrap::Repeat;
  Filter minFilter = Filter::LinearMipmapLinear;
  Filter magFilter = Filter::Linear;
};

}  // namespace sg
