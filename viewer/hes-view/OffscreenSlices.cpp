#include "OffscreenSlices.h"

#include <chrono>
#include <thread>

#include "OffscreenGl.h"
#include "render/TextOverlay.h"

namespace hes {

int runOffscreenSlices(sg::Registry& registry, const OffscreenSlicesRequest& request,
                       std::ostream& out, std::ostream& err) {
  std::unique_ptr<ClinicFlow> flow = ClinicFlow::open(registry, request.clinic, err);
  if (!flow) return 1;
  if (!request.output.empty()) {
    std::unique_ptr<OffscreenGl> gl = OffscreenGl::create(request.size, err);
    if (!gl) return 1;
    auto text = render::TextOverlay::create(std::max(14, request.size.height / 40));
    if (auto* why = std::get_if<std::string>(&text)) {
      err << "hes-view: no on-screen text: " << *why << "\n";
      return 1;
    }
    seeds::SeedPickingView& view = flow->view();
    view.resize(request.size.width, request.size.height);
    view.draw(*gl->renderer, *std::get<std::unique_ptr<render::TextOverlay>>(text),
              request.size.width, request.size.height, 0.0);
    sg::WriteResult written = registry.writeImage(*gl->target->readImage(), request.output);
    if (!written.ok()) {
      err << "hes-view: " << written.message() << "\n";
      return 1;
    }
    out << "slices: " << request.output << "\n";
  }
  if (!request.run) return 0;
  std::string why;
  if (!flow->start(why)) {
    err << "hes-view: " << why << "\n";
    return 1;
  }
  std::string last;
  while (flow->job().running()) {
    const std::string label = flow->job().progress().label();
    if (label != last) err << "hes-view: " << (last = label) << "\n";
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::optional<liver::LiverJobResult> result = flow->job().takeResult();
  if (!result || result->error) {
    err << "hes-view: " << (result && result->error ? result->error->format() : "no result")
        << "\n";
    return 1;
  }
  out << "clinic_model: " << result->sceneFile.string() << "\n"
      << "clinic_mask: " << result->maskFile.string() << "\n"
      << "clinic_case: " << result->caseFile.string() << "\n";
  return 0;
}

}  // namespace hes
