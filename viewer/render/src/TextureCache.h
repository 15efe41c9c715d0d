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
};

// GL textures per image and GL sampler objects per wrap/filter combination, so that two textures
// sharing an image with different sampling share the pixels. Rows are flipped on upload: an
// sg::Image starts at the top, and t = 0 is the bottom of the picture, as in OpenSceneGraph.
// Entries go as in GeometryCache.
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
  GLuint upload(const sg::Image& image);

  std::unordered_map<const sg::Image*, GlTexture> textures_;
  std::unordered_map<std::uint32_t, GLuint> samplers_;
  std::uint64_t uploads_ = 0;
  std::vector<std::string> warnings_;
};

}  // namespace hes::render
