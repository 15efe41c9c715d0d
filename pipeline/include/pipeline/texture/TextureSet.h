#pragma once

#include "sg/core/Inherit.h"
#include "sg/core/Object.h"
#include "sg/core/ref_ptr.h"
#include "sg/state/Image.h"

namespace hes::pipeline {

// What the texture stage hands on: the liver's colour texture and its tangent-space normal map,
// made for the tiles the uv stage lays out (see the README's "Texture coordinates").
class TextureSet : public sg::Inherit<sg::Object, TextureSet> {
 public:
  sg::ref_ptr<sg::Image> color;
  sg::ref_ptr<sg::Image> normalMap;
};

}  // namespace hes::pipeline
