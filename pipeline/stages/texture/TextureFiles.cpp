#include "TextureFiles.h"

#include <cmath>
#include <system_error>

#include "pipeline/texture/TextureTile.h"

namespace hes::pipeline::texture {

std::variant<LoadedImage, sg::Diagnostic> loadUserTexture(sg::Registry& registry,
                                                          const std::filesystem::path& file,
                                                          const std::string& what,
                                                          const std::string& fileName) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    return sg::Diagnostic::inFile(file.string(),
                                  "the " + what + " file does not exist or is not a file");
  sg::ImageResult read = registry.readImage(file);
  if (!read.ok() || !read.object() || read.object()->empty()) {
    std::string why = read.ok() ? "no pixels" : read.error().message;
    return sg::Diagnostic::inFile(file.string(), "cannot read the " + what + ": " + why);
  }
  LoadedImage loaded;
  loaded.image = read.object();
  loaded.warnings = read.warnings;
  const sg::Image& image = *loaded.image;
  if (what == "normal map" && image.channels < 3)
    return sg::Diagnostic::inFile(
        file.string(),
        "the normal map has " + std::to_string(image.channels) + " channels; it needs RGB");
  const int expected = TextureTile::heightFor(image.width);
  if (std::abs(image.height - expected) > std::max(1, expected / 100))
    loaded.warnings.push_back(sg::Diagnostic::inFile(
        file.string(), "the " + what + " is " + std::to_string(image.width) + "x" +
                           std::to_string(image.height) + "; the tiles want " +
                           std::to_string(image.width) + "x" + std::to_string(expected) +
                           " (height = sqrt(3) * width), so its texels will be stretched"));
  loaded.image->fileName = fileName;
  return loaded;
}

std::optional<sg::Diagnostic> writeTextureSet(sg::Registry& registry, const TextureSet& set,
                                              const std::filesystem::path& folder) {
  for (const sg::Image* image : {set.color.get(), set.normalMap.get()}) {
    if (!image) return sg::Diagnostic::inFile(folder.string(), "the texture set lacks an image");
    sg::WriteResult w = registry.writeImage(*image, folder / image->fileName);
    if (!w.ok()) return w.error();
  }
  return std::nullopt;
}

}  // namespace hes::pipeline::texture
