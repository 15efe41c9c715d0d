// hes-texture OUTDIR [WIDTH [SEED [LOBULES]]]: writes liver_texture.png and liver_normal.png, to
// look at the generated pattern without running a pipeline.
#include <chrono>
#include <cstdio>
#include <string>

#include "LiverTexture.h"
#include "TextureFiles.h"
#include "pipeline/stage/Parameters.h"

int main(int argc, char** argv) {
  namespace tx = hes::pipeline::texture;
  if (argc < 2 || argc > 5) {
    std::fprintf(stderr, "usage: hes-texture OUTDIR [WIDTH [SEED [LOBULES]]]\n");
    return 2;
  }
  tx::LiverTextureOptions options;
  auto width = argc > 2 ? hes::pipeline::parseInt(argv[2]) : options.width;
  auto seed = argc > 3 ? hes::pipeline::parseInt(argv[3]) : 1;
  auto lobules = argc > 4 ? hes::pipeline::parseDouble(argv[4]) : options.lobulesPerEdge;
  if (!width || !seed || !lobules) {
    std::fprintf(stderr, "hes-texture: WIDTH, SEED and LOBULES must be numbers\n");
    return 2;
  }
  options.width = *width;
  options.seed = std::uint64_t(std::int64_t(*seed));
  options.lobulesPerEdge = *lobules;
  if (auto error = tx::LiverTexture::validate(options)) {
    std::fprintf(stderr, "hes-texture: %s\n", error->format().c_str());
    return 1;
  }
  const auto start = std::chrono::steady_clock::now();
  tx::LiverTexture texture(options);
  auto set = texture.makeImages();
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf("%dx%d, %.0f lobules, in %.1f ms\n", set->color->width, set->color->height,
              texture.lobules().lobulesPerPeriod(), ms);
  if (auto error = tx::writeTextureSet(sg::Registry::instance(), *set, argv[1])) {
    std::fprintf(stderr, "hes-texture: %s\n", error->format().c_str());
    return 1;
  }
  return 0;
}
