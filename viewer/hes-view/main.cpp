// hes-view: shows any scene file the registry reads, as osgviewer. This first version renders
// offscreen only (--offscreen WxH); windows come with GLFW.

#include <CLI/CLI.hpp>
#include <iostream>

#include "OffscreenCommand.h"

int main(int argc, char** argv) {
  CLI::App app{"View scene files that HES plugins read.", "hes-view"};
  hes::OffscreenRequest request;
  std::string size;
  app.add_option("files", request.files, "files to show together")->required();
  app.add_option("--offscreen", size, "render without a window into a WxH framebuffer")
      ->type_name("WxH");
  app.add_option("--frames", request.frames, "frames to render and time (offscreen)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--output", request.output,
                 "image file for the last frame; its extension picks the format");
  bool noSpecular = false, noNormalMap = false;
  app.add_flag("--no-specular", noSpecular,
               "drop the shader's specular term (hes_SpecularEnabled 0), for comparison");
  app.add_flag("--no-normal-map", noNormalMap,
               "shade with the mesh's normals, not the normal map (hes_NormalMapEnabled 0)");
  CLI11_PARSE(app, argc, argv);
  request.specular = !noSpecular;
  request.normalMap = !noNormalMap;

  if (size.empty()) {
    std::cerr << "hes-view: only --offscreen WxH is available in this version\n";
    return 2;
  }
  auto parsed = hes::ImageSize::parse(size);
  if (!parsed) {
    std::cerr << "hes-view: --offscreen takes WIDTHxHEIGHT (each 1 to 16384), not '" << size
              << "'\n";
    return 2;
  }
  request.size = *parsed;
  return hes::runOffscreen(sg::Registry::instance(), request, std::cout, std::cerr);
}
