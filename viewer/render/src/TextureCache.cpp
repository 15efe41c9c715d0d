#include "TextureCache.h"

#include <cstring>
#include <utility>

namespace hes::render {
namespace {

GLint glWrap(sg::Wrap wrap) {
  switch (wrap) {
    case sg::Wrap::ClampToEdge:
      return GL_CLAMP_TO_EDGE;
    case sg::Wrap::ClampToBorder:
      return GL_CLAMP_TO_BORDER;
    case sg::Wrap::MirroredRepeat:
      return GL_MIRRORED_REPEAT;
    default:
      return GL_REPEAT;
  }
}

GLint glFilter(sg::Filter filter) {
  switch (filter) {
    case sg::Filter::Nearest:
      return GL_NEAREST;
    case sg::Filter::NearestMipmapNearest:
      return GL_NEAREST_MIPMAP_NEAREST;
    case sg::Filter::LinearMipmapNearest:
      return GL_LINEAR_MIPMAP_NEAREST;
    case sg::Filter::NearestMipmapLinear:
      return GL_NEAREST_MIPMAP_LINEAR;
    case sg::Filter::LinearMipmapLinear:
      return GL_LINEAR_MIPMAP_LINEAR;
    default:
      return GL_LINEAR;
  }
}

}  // namespace

TextureCache::~TextureCache() {
  for (auto& [key, entry] : textures_)
    glDeleteTextures(1, &entry.id);
  for (auto& [key, id] : samplers_)
    glDeleteSamplers(1, &id);
}

GLuint TextureCache::texture(const sg::Texture& texture, std::uint64_t frame) {
  if (!texture.image) return 0;
  const sg::Image& image = *texture.image;
  auto [it, inserted] = textures_.try_emplace(&image);
  GlTexture& entry = it->second;
  if (inserted) {
    entry.image = sg::ref_ptr<const sg::Image>(&image);
    entry.id = upload(image);
    entry.revision = image.revision();
  } else if (entry.revision != image.revision()) {
    entry.id = upload(image, entry.id);
    entry.revision = image.revision();
  }
  entry.lastFrame = frame;
  return entry.id;
}

GLuint TextureCache::sampler(const sg::Texture& texture) {
  const std::uint32_t key = std::uint32_t(texture.wrapS) | std::uint32_t(texture.wrapT) << 4 |
                            std::uint32_t(texture.wrapR) << 8 |
                            std::uint32_t(texture.minFilter) << 12 |
                            std::uint32_t(texture.magFilter) << 16;
  auto [it, inserted] = samplers_.try_emplace(key, 0);
  if (inserted) {
    glGenSamplers(1, &it->second);
    const GLuint s = it->second;
    glSamplerParameteri(s, GL_TEXTURE_WRAP_S, glWrap(texture.wrapS));
    glSamplerParameteri(s, GL_TEXTURE_WRAP_T, glWrap(texture.wrapT));
    glSamplerParameteri(s, GL_TEXTURE_WRAP_R, glWrap(texture.wrapR));
    glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, glFilter(texture.minFilter));
    // Magnification knows only nearest and linear.
    glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER,
                        texture.magFilter == sg::Filter::Nearest ? GL_NEAREST : GL_LINEAR);
  }
  return it->second;
}

void TextureCache::sweep(std::uint64_t frame, std::uint64_t maxIdleFrames) {
  for (auto it = textures_.begin(); it != textures_.end();) {
    if (it->second.image->referenceCount() == 1 || frame - it->second.lastFrame > maxIdleFrames) {
      glDeleteTextures(1, &it->second.id);
      it = textures_.erase(it);
    } else {
      ++it;
    }
  }
}

GLuint TextureCache::upload(const sg::Image& image, GLuint id) {
  const std::size_t expected = image.rowBytes() * std::size_t(image.height > 0 ? image.height : 0);
  if (image.empty() || image.width <= 0 || image.height <= 0 || image.channels < 1 ||
      image.channels > 4 || image.data.size() < expected) {
    warnings_.push_back("texture image '" + image.fileName + "' has no usable pixels");
    if (id != 0) glDeleteTextures(1, &id);
    return 0;
  }
  ++uploads_;
  static constexpr GLenum kFormats[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
  static constexpr GLint kByte[] = {GL_R8, GL_RG8, GL_RGB8, GL_RGBA8};
  static constexpr GLint kShort[] = {GL_R16, GL_RG16, GL_RGB16, GL_RGBA16};
  static constexpr GLint kFloat[] = {GL_R32F, GL_RG32F, GL_RGB32F, GL_RGBA32F};
  const int c = image.channels - 1;
  GLenum type = GL_UNSIGNED_BYTE;
  GLint internal = kByte[c];
  if (image.pixelType == sg::PixelType::UInt16) {
    type = GL_UNSIGNED_SHORT;
    internal = kShort[c];
  } else if (image.pixelType == sg::PixelType::Float32) {
    type = GL_FLOAT;
    internal = kFloat[c];
  }
  if (id == 0) glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const std::size_t row = image.rowBytes();
  std::vector<std::uint8_t> flipped(row * std::size_t(image.height));
  for (int y = 0; y < image.height; ++y) {
    std::memcpy(flipped.data() + std::size_t(image.height - 1 - y) * row,
                image.data.data() + std::size_t(y) * row, row);
  }
  glTexImage2D(GL_TEXTURE_2D, 0, internal, image.width, image.height, 0, kFormats[c], type,
               flipped.data());
  // Always: another state set may sample the same image with a mipmapped filter.
  glGenerateMipmap(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, 0);
  return id;
}

}  // namespace hes::render
