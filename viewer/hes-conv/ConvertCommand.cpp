#include "ConvertCommand.h"

#include <cmath>
#include <numbers>

#include "sg/nodes/Node.h"
#include "sg/state/Image.h"
#include "sg/visitors/SmoothingVisitor.h"
#include "sg/visitors/StatisticsVisitor.h"

namespace hes {

namespace {
void printWarnings(const std::vector<sg::Diagnostic>& warnings, std::ostream& err) {
  for (const auto& w : warnings)
    err << "warning: " << w.format() << '\n';
}
}  // namespace

int convert(sg::Registry& registry, const ConvertRequest& request, std::ostream& out,
            std::ostream& err) {
  sg::NodeResult read = registry.readNode(request.input, request.options);
  printWarnings(read.warnings, err);
  if (read.status() == sg::ReadStatus::NotHandled) {
    // Not a scene format: perhaps an image, which converts image to image.
    sg::ImageResult image = registry.readImage(request.input, request.options);
    printWarnings(image.warnings, err);
    if (image.ok()) {
      sg::WriteResult written =
          registry.writeImage(*image.object(), request.output, request.options);
      printWarnings(written.warnings, err);
      if (!written.ok()) {
        err << "hes-conv: cannot write " << written.message() << '\n';
        return 1;
      }
      out << "Wrote " << request.output << ": image " << image.object()->width << "x"
          << image.object()->height << ", " << image.object()->channels << " channels\n";
      return 0;
    }
    if (image.status() != sg::ReadStatus::NotHandled) {
      err << "hes-conv: cannot read " << image.message() << '\n';
      return 1;
    }
  }
  if (!read.ok()) {
    err << "hes-conv: cannot read " << read.message() << '\n';
    return 1;
  }
  sg::ref_ptr<sg::Node> scene = read.object();
  if (request.smoothDegrees) {
    // 180 must be exactly pi: only then does smoothing weld by position, as osgconv --smooth.
    const double degrees = *request.smoothDegrees;
    sg::SmoothingVisitor smoother(degrees == 180.0 ? std::numbers::pi
                                                   : degrees * std::numbers::pi / 180.0);
    scene->accept(smoother);
  }
  sg::WriteResult written = registry.writeNode(*scene, request.output, request.options);
  printWarnings(written.warnings, err);
  if (!written.ok()) {
    err << "hes-conv: cannot write " << written.message() << '\n';
    return 1;
  }
  out << "Wrote " << request.output << ": " << sg::collectStatistics(*scene).summary();
  if (request.smoothDegrees)
    out << ", normals smoothed at " << *request.smoothDegrees << " degrees";
  out << '\n';
  return 0;
}

}  // namespace hes
