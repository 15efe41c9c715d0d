#include "HapticSession.h"

#include <algorithm>

#include "sg/haptics/HapticScene.h"
#include "sg/io/Plugin.h"

namespace hes {

std::unique_ptr<HapticSession> HapticSession::open(sg::Registry& registry, const std::string& uri,
                                                   const sg::Node& scene, std::ostream& err) {
  const std::string scheme = uri.substr(0, uri.find(':'));
  const sg::PluginRecord* record = registry.findPlugin(HES_PLUGIN_DEVICE, scheme);
  // Each device plugin's factory makes a new device object: one per open device.
  sg::ref_ptr<sg::Object> made(record && record->create ? record->create() : nullptr);
  auto* device = dynamic_cast<sg::haptics::HapticDevice*>(made.get());
  if (!device) {
    err << "hes-view: no haptic device plugin handles '" << scheme << "' (hes-view --list-devices"
        << " shows what is there)\n";
    return nullptr;
  }
  std::string why;
  if (!device->open(uri, why)) {
    err << "hes-view: cannot open the haptic device " << uri << ": " << why << "\n";
    return nullptr;
  }
  std::unique_ptr<HapticSession> session(new HapticSession());
  session->uri_ = uri;
  session->device_ = sg::ref_ptr<sg::haptics::HapticDevice>(device);
  session->sim_ = dynamic_cast<sg::haptics::ScriptedDevice*>(device);
  auto built =
      std::make_unique<sg::haptics::HapticScene>(sg::haptics::HapticScene::fromNode(scene));
  if (built->empty()) err << "hes-view: warning: the scene has no HapticNode: nothing to touch\n";
  sg::haptics::ServoConfig config;
  // The device's workspace centre sits at the middle of the haptic geometry.
  config.sceneOrigin = (built->boundMin() + built->boundMax()) * 0.5;
  session->loop_ = std::make_unique<sg::haptics::ServoLoop>(session->device_, config);
  session->picking_ = std::make_unique<sg::haptics::HapticScene>(*built);
  session->loop_->setScene(std::move(built));
  // A wheel step pushes the tip a tenth of its radius (0.5 mm for the default 5 mm tip).
  session->pushStep_ = 0.1 * session->tipRadius();
  return session;
}

bool HapticSession::start(std::ostream& err) {
  std::string why;
  if (loop_->start(why)) return true;
  err << "hes-view: the haptic loop did not start: " << why << "\n";
  return false;
}

HapticSession::~HapticSession() {
  if (loop_) loop_->stop();
  if (device_) device_->close();
}

double HapticSession::tipRadius() const {
  return loop_->config().tipRadiusM / loop_->config().metresPerSceneUnit;
}

void HapticSession::setScene(const sg::Node& scene) {
  auto built =
      std::make_unique<sg::haptics::HapticScene>(sg::haptics::HapticScene::fromNode(scene));
  picking_ = std::make_unique<sg::haptics::HapticScene>(*built);
  loop_->setScene(std::move(built));
}

void HapticSession::setMaterial(const sg::TissueMaterial& material) {
  material_ = material;
  materialSet_ = true;
  loop_->setMaterial(material);
}

void HapticSession::update() {
  sg::haptics::TickRecord record;
  while (loop_->telemetry().pop(record)) {
    latest_ = record;
    hasTick_ = true;
    ++ticksSeen_;
    if (record.contact) ++contactTicks_;
    maxForceN_ = std::max(maxForceN_, record.forceMagnitudeN);
  }
}

void HapticSession::moveSimulatedTip(const render::ViewCamera& camera, const glm::dvec2& cursor,
                                     const glm::ivec2& windowSize, const glm::dvec3& pivot) {
  if (!sim_ || windowSize.x <= 0 || windowSize.y <= 0) return;
  // The ray under the cursor, met with the plane through the pivot facing the camera.
  const double aspect = double(windowSize.x) / windowSize.y;
  const glm::dmat4 inverse = glm::inverse(camera.projectionMatrix(aspect) * camera.viewMatrix);
  const glm::dvec2 ndc(2.0 * cursor.x / windowSize.x - 1.0, 1.0 - 2.0 * cursor.y / windowSize.y);
  glm::dvec4 nearPoint = inverse * glm::dvec4(ndc, -1.0, 1.0);
  glm::dvec4 farPoint = inverse * glm::dvec4(ndc, 1.0, 1.0);
  const glm::dvec3 a = glm::dvec3(nearPoint) / nearPoint.w;
  const glm::dvec3 b = glm::dvec3(farPoint) / farPoint.w;
  const glm::dvec3 ray = b - a;
  viewDirection_ = glm::normalize(ray);
  const sg::haptics::SegmentHit hit =
      picking_ ? picking_->bvh().firstHit(a, b) : sg::haptics::SegmentHit{};
  if (hit.hit) {
    planePoint_ = a + ray * hit.t - viewDirection_ * (2.0 * tipRadius());
  } else {
    const glm::dvec3 facing = glm::normalize(pivot - camera.eye());
    const double along = glm::dot(ray, facing);
    if (std::abs(along) < 1e-12) return;
    planePoint_ = a + ray * (glm::dot(pivot - a, facing) / along);
  }
  moveTip();
}

void HapticSession::pushSimulatedTip(double steps) {
  if (!sim_) return;
  push_ += steps * pushStep_;
  moveTip();
}

void HapticSession::moveTip() {
  sim_->setTargetPosition(loop_->sceneToDevice(planePoint_ + viewDirection_ * push_));
}

}  // namespace hes
