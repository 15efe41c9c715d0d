#pragma once

#include <epoxy/gl.h>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "sg/core/ref_ptr.h"
#include "sg/state/Texture.h"

namespace hes::render {

struct GlTexture {
  sg::ref_ptr<const sg::Image> image;  // held so that its address cannot be reused
  GLuint id = 0;
  std::uint64_t lastFrame = 0;
  std::uint64_t revision = 0;  // the image's revision at the last upload
};

// GL textures per image and GL sampler objects per wrap/filter combination, so that two textures
// sharing an image with different sampling share the pixels. Rows are flipped on upload: an
// sg::Image starts at the top, and t = 0 is the bottom of the picture, as in OpenSceneGraph.
// Entries go as in GeometryCache. An image whose revision() moved on since its upload is uploaded
// again into the same GL name (a slice view repaints its images in place).
class TextureCache {
 public:
  TextureCache() = default;
  ~TextureCache();
  TextureCache(const TextureCache&) = delete;
  TextureCache& operator=(const TextureCache&) = delete;

  // 0 when the texture has no pixels (reported once per image).
  GLuint texture(const sg::Texture& texture, std::uint64_t frame);
  GLuint sampler(const sg::Texture& texture);
  void sweep(std::uint64_t frame, std::uint64_t maxIdleFrames);

  std::size_t size() const { return textures_.size(); }
  std::uint64_t uploads() const { return uploads_; }
  std::vector<std::string> takeWarnings() { return std::exchange(warnings_, {}); }

 private:
  // Into `id` when non-zero, else into a new name; 0 when the image has no usable pixels.
  GLuint upload(const sg::Image& image, GLuint id = 0);

  std::unordered_map<const sg::Image*, GlTexture> textures_;
  std::unordered_map<std::uint32_t, GLuint> samplers_;
  std::uint64_t uploads_ = 0;
  std::vector<std::string> warnings_;
};

}  // namespace hes::render
