#pragma once

#include <memory>
#include <ostream>
#include <string>

#include "render/ViewCamera.h"
#include "sg/haptics/HapticDevice.h"
#include "sg/haptics/HapticScene.h"
#include "sg/haptics/ScriptedDevice.h"
#include "sg/haptics/ServoLoop.h"
#include "sg/io/Registry.h"
#include "sg/nodes/Node.h"
#include "sg/nodes/TissueMaterial.h"

namespace hes {

// hes-view's haptics: a device plugin found by the scheme of its URI ("sim", "hid:VID:PID"), the
// 1 kHz servo loop on the scene's haptic nodes, and what the window needs back each frame (the
// newest tick). With the sim device the mouse moves the tip in the view plane through the
// model's centre and the wheel pushes it in along the view.
class HapticSession {
 public:
  // Opens `uri` and readies the loop on `scene` (start() runs it); null with the reason on `err`.
  static std::unique_ptr<HapticSession> open(sg::Registry& registry, const std::string& uri,
                                             const sg::Node& scene, std::ostream& err);
  ~HapticSession();
  // Starts the servo thread; place the sim device's tip first (moveSimulatedTip), so that its
  // first position is outside the organ.
  bool start(std::ostream& err);
  HapticSession(const HapticSession&) = delete;
  HapticSession& operator=(const HapticSession&) = delete;

  // A new scene (another file loaded) or a new material (a health key) for the loop.
  void setScene(const sg::Node& scene);
  void setMaterial(const sg::TissueMaterial& material);

  // Drains the telemetry; the newest tick stays in latest().
  void update();
  const sg::haptics::TickRecord& latest() const { return latest_; }
  bool hasTick() const { return hasTick_; }
  // Over the session: ticks seen, the largest force and how many ticks were in contact.
  std::uint64_t ticksSeen() const { return ticksSeen_; }
  double maxForceN() const { return maxForceN_; }
  std::uint64_t contactTicks() const { return contactTicks_; }
  std::uint64_t loopTicks() const { return loop_->ticks(); }
  bool connected() const { return device_->connected(); }
  bool simulated() const { return sim_ != nullptr; }
  double tipRadius() const;  // scene units
  const std::string& uri() const { return uri_; }
  const std::string& schedulingReport() const { return loop_->schedulingReport(); }

  // The sim device's tip under the cursor (window pixels, y down): hovering a tip's diameter
  // above the surface the view ray meets there (on the plane facing the camera through `pivot`,
  // which the window puts in front of the model, where the ray meets none), plus what the wheel
  // pushed it in along the ray.
  void moveSimulatedTip(const render::ViewCamera& camera, const glm::dvec2& cursor,
                        const glm::ivec2& windowSize, const glm::dvec3& pivot);
  void pushSimulatedTip(double steps);

 private:
  HapticSession() = default;
  void moveTip();

  std::string uri_;
  sg::ref_ptr<sg::haptics::HapticDevice> device_;
  sg::haptics::ScriptedDevice* sim_ = nullptr;
  std::unique_ptr<sg::haptics::ServoLoop> loop_;
  sg::haptics::TickRecord latest_;
  bool hasTick_ = false;
  std::uint64_t ticksSeen_ = 0;
  std::uint64_t contactTicks_ = 0;
  double maxForceN_ = 0.0;
  sg::TissueMaterial material_;
  bool materialSet_ = false;
  std::unique_ptr<sg::haptics::HapticScene> picking_;  // the loop's geometry, for the mouse
  glm::dvec3 planePoint_{0.0};
  glm::dvec3 viewDirection_{0.0, 1.0, 0.0};
  double push_ = 0.0;
  double pushStep_ = 1.0;
};

}  // namespace hes
