// hes-conv: converts between any format a plugin reads and any a plugin writes, as osgconv.

#include <CLI/CLI.hpp>
#include <iostream>

#include "ConvertCommand.h"
#include "FormatList.h"

int main(int argc, char** argv) {
  CLI::App app{"Convert scene and image files between the formats HES plugins handle.", "hes-conv"};
  hes::ConvertRequest request;
  bool listFormats = false;
  std::vector<std::string> pluginOptions;
  app.add_option("input", request.input, "file to read");
  app.add_option("output", request.output, "file to write; its extension picks the format");
  auto* smooth = app.add_option("--smooth",
                                "recompute vertex normals as OpenSceneGraph's "
                                "SmoothingVisitor, splitting vertices at edges "
                                "sharper than DEGREES (default 180: no split)")
                     ->expected(0, 1)
                     ->type_name("[DEGREES]");
  app.add_flag("--formats", listFormats,
               "list the plugins, what they read and write, and where "
               "they were loaded from");
  app.add_option("-O,--option", pluginOptions, "NAME=VALUE passed to the reader and writer")
      ->type_name("NAME=VALUE");
  CLI11_PARSE(app, argc, argv);

  sg::Registry& registry = sg::Registry::instance();
  if (listFormats) {
    hes::printFormats(registry, std::cout);
    return 0;
  }
  if (request.input.empty() || request.output.empty()) {
    std::cerr << "hes-conv: need an input and an output file\n" << app.help();
    return 2;
  }
  if (smooth->count() > 0) {
    double degrees = 180.0;
    if (!smooth->results().empty() && !smooth->results().front().empty()) {
      try {
        degrees = std::stod(smooth->results().front());
      } catch (...) {
        std::cerr << "hes-conv: --smooth takes an angle in degrees, not '"
                  << smooth->results().front() << "'\n";
        return 2;
      }
    }
    if (!(degrees > 0.0 && degrees <= 180.0)) {
      std::cerr << "hes-conv: --smooth angle must be in (0, 180] degrees\n";
      return 2;
    }
    request.smoothDegrees = degrees;
  }
  for (const auto& o : pluginOptions) {
    const auto eq = o.find('=');
    if (eq == std::string::npos)
      request.options.set(o, "");
    else
      request.options.set(o.substr(0, eq), o.substr(eq + 1));
  }
  return hes::convert(registry, request, std::cout, std::cerr);
}
