#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "pipeline/texture/TextureSet.h"
#include "sg/core/ref_ptr.h"
#include "sg/io/Diagnostic.h"
#include "sg/io/Registry.h"

namespace hes::pipeline::texture {

struct LoadedImage {
  sg::ref_ptr<sg::Image> image;
  std::vector<sg::Diagnostic> warnings;
};

// A user's own texture image (what = "colour texture" or "normal map", for messages), read
// through the registry's image reader. A missing or unreadable file is an error naming it; an
// aspect other than TextureTile's (height = heightFor(width)) is a warning only, since a user's
// texture need not repeat the way the generated one does. fileName is set to `fileName`, the
// name a scene writer puts beside the scene.
std::variant<LoadedImage, sg::Diagnostic> loadUserTexture(sg::Registry& registry,
                                                          const std::filesystem::path& file,
                                                          const std::string& what,
                                                          const std::string& fileName);

// Writes the set's images into `folder` under their fileName (liver_texture.png and
// liver_normal.png) through the registry's image writer.
std::optional<sg::Diagnostic> writeTextureSet(sg::Registry& registry, const TextureSet& set,
                                              const std::filesystem::path& folder);

}  // namespace hes::pipeline::texture
