// hes-make-phantom OUTDIR [--seed N]: writes the bundled default case.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "Phantom.h"

int main(int argc, char** argv) {
  std::string outDir;
  hes::pipeline::PhantomOptions options;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--seed" && a + 1 < argc) {
      char* end = nullptr;
      const unsigned long seed = std::strtoul(argv[++a], &end, 10);
      if (end == argv[a] || *end != '\0' || seed > 0xFFFFFFFFul) {
        std::fprintf(stderr, "hes-make-phantom: --seed wants a number from 0 to 4294967295\n");
        return 2;
      }
      options.seed = std::uint32_t(seed);
    } else if (outDir.empty() && !arg.empty() && arg[0] != '-') {
      outDir = arg;
    } else {
      std::fprintf(stderr, "usage: hes-make-phantom OUTDIR [--seed N]\n");
      return 2;
    }
  }
  if (outDir.empty()) {
    std::fprintf(stderr, "usage: hes-make-phantom OUTDIR [--seed N]\n");
    return 2;
  }
  const auto phantom = hes::pipeline::generatePhantom(options);
  if (auto error = hes::pipeline::writePhantomCase(phantom, outDir)) {
    std::fprintf(stderr, "hes-make-phantom: %s\n", error->format().c_str());
    return 1;
  }
  std::printf("%s: %d x %d x %d, window [%g, %g]\n", outDir.c_str(), phantom.image->geometry.dims.x,
              phantom.image->geometry.dims.y, phantom.image->geometry.dims.z, phantom.lower,
              phantom.upper);
  return 0;
}
