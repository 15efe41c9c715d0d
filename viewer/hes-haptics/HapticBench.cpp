#include "HapticBench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <random>
#include <thread>
#include <vector>

#include "PokeScript.h"
#include "sg/haptics/HapticScene.h"
#include "sg/haptics/ScriptedDevice.h"
#include "sg/haptics/ServoLoop.h"
#include "sg/io/Registry.h"
#include "sg/nodes/Node.h"
#include "sg/nodes/TissuePresets.h"

namespace hes::haptics {

namespace {

using namespace sg::haptics;

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, std::size_t(std::ceil(q * double(v.size())) - 1));
  return v[i];
}

// The sim device from its plugin where the registry finds one, else libsg's own.
sg::ref_ptr<ScriptedDevice> simDevice(std::string& source) {
  sg::Registry& registry = sg::Registry::instance();
  if (const sg::PluginRecord* record = registry.findPlugin(HES_PLUGIN_DEVICE, "sim")) {
    sg::ref_ptr<sg::Object> made(record->create ? record->create() : nullptr);
    if (auto* device = dynamic_cast<ScriptedDevice*>(made.get())) {
      source = "sim plugin (" + record->path.string() + ")";
      return sg::ref_ptr<ScriptedDevice>(device);
    }
  }
  source = "sim (built in; no sim plugin found)";
  return ScriptedDevice::create();
}

struct SpeedFigures {
  double bvhUs = 0.0, bruteUs = 0.0;
  bool agree = true;
};

// Closest-point queries near the surface, timed through the BVH and by a scan of every triangle.
SpeedFigures measureBvh(const HapticScene& scene, double unitsPerM) {
  const auto& triangles = scene.triangles();
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, triangles.size() - 1);
  std::uniform_real_distribution<double> offset(-0.005 * unitsPerM, 0.005 * unitsPerM);
  std::vector<glm::dvec3> points(4000);
  for (auto& p : points) {
    const auto& t = triangles[pick(rng)];
    const glm::dvec3 n = glm::normalize(glm::cross(t.b - t.a, t.c - t.a));
    p = (t.a + t.b + t.c) / 3.0 + n * offset(rng);
  }
  const double radius = std::numeric_limits<double>::infinity();
  SpeedFigures f;
  using clock = std::chrono::steady_clock;
  double sink = 0.0;
  auto t0 = clock::now();
  for (int rep = 0; rep < 5; ++rep)
    for (const auto& p : points)
      sink += scene.bvh().closestPoint(p, radius).distance;
  auto t1 = clock::now();
  f.bvhUs =
      std::chrono::duration<double, std::micro>(t1 - t0).count() / (5.0 * double(points.size()));
  const std::size_t bruteCount = std::min<std::size_t>(points.size(), 300);
  t0 = clock::now();
  for (std::size_t i = 0; i < bruteCount; ++i)
    sink += scene.bvh().closestPointBruteForce(points[i], radius).distance;
  t1 = clock::now();
  f.bruteUs = std::chrono::duration<double, std::micro>(t1 - t0).count() / double(bruteCount);
  for (std::size_t i = 0; i < bruteCount; ++i) {
    const double a = scene.bvh().closestPoint(points[i], radius).distance;
    const double b = scene.bvh().closestPointBruteForce(points[i], radius).distance;
    if (std::abs(a - b) > 1e-9 * (1.0 + b)) f.agree = false;
  }
  if (sink == -1.0) f.agree = false;  // keeps the loops from being optimised away
  return f;
}

}  // namespace

int runBench(const BenchRequest& request, std::ostream& out, std::ostream& err) {
  if (!(request.seconds > 0.0) || request.seconds > 3600.0) {
    err << "hes-haptics: --seconds must be in (0, 3600]\n";
    return 2;
  }
  sg::NodeResult read = sg::Registry::instance().readNode(request.model);
  if (!read.ok() || !read.object()) {
    err << "hes-haptics: cannot read '" << request.model << "': " << read.message() << "\n";
    return 1;
  }
  HapticScene scene = HapticScene::fromNode(*read.object());
  if (scene.hapticNodeCount() == 0) {
    err << "hes-haptics: '" << request.model
        << "' has no HapticNode: nothing in it can be touched (the pipeline's scene stage "
           "writes one around the liver)\n";
    return 1;
  }
  if (scene.empty()) {
    err << "hes-haptics: the HapticNode in '" << request.model << "' holds no triangles\n";
    return 1;
  }
  sg::TissueMaterial material = scene.materials().front();
  if (request.preset) {
    auto preset = sg::findTissuePreset(*request.preset);
    if (!preset) {
      err << "hes-haptics: no preset '" << *request.preset << "' (F0, F2, F3, F4, F4+)\n";
      return 2;
    }
    material.youngsModulusKPa = preset->youngsModulusKPa;
  }
  if (request.stiffnessKPa) {
    if (!(*request.stiffnessKPa > 0.0 && *request.stiffnessKPa < 1e6)) {
      err << "hes-haptics: --stiffness-kpa must be positive (kPa)\n";
      return 2;
    }
    material.youngsModulusKPa = *request.stiffnessKPa;
  }
  if (request.preset || request.stiffnessKPa) scene = scene.withMaterial(material);

  std::string deviceSource;
  sg::ref_ptr<ScriptedDevice> device = simDevice(deviceSource);
  std::string error;
  if (!device->open("sim", error)) {
    err << "hes-haptics: " << error << "\n";
    return 1;
  }
  ServoConfig config;
  config.sceneOrigin = (scene.boundMin() + scene.boundMax()) * 0.5;
  config.tipRadiusM = request.tipRadiusM;
  config.telemetryCapacity = 65536;
  ServoLoop loop(device, config);

  PokeSettings settings;
  settings.seconds = request.seconds;
  PokePlan plan = planPokes(scene, loop, settings);
  if (plan.script.size() < 2) {
    err << "hes-haptics: found no site on '" << request.model << "' to poke from outside\n";
    return 1;
  }
  const SpeedFigures speed = measureBvh(scene, 1.0 / config.metresPerSceneUnit);
  const std::size_t triangleCount = scene.triangles().size();

  loop.setScene(std::make_unique<HapticScene>(std::move(scene)));
  device->setScript(plan.script);
  if (!loop.start(error)) {
    err << "hes-haptics: " << error << "\n";
    return 1;
  }
  std::vector<TickRecord> records;
  records.reserve(std::size_t(request.seconds * config.rateHz * 1.1) + 1024);
  const auto begin = std::chrono::steady_clock::now();
  const auto end = begin + std::chrono::duration<double>(request.seconds);
  TickRecord r;
  while (std::chrono::steady_clock::now() < end) {
    while (loop.telemetry().pop(r))
      records.push_back(r);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  loop.stop();
  while (loop.telemetry().pop(r))
    records.push_back(r);

  std::vector<double> compute, period;
  double maxForce = 0.0;
  std::size_t contact = 0, overruns = 0, stale = 0, clamped = 0;
  for (std::size_t i = 0; i < records.size(); ++i) {
    compute.push_back(double(records[i].computeNs) * 1e-3);
    if (i > 0) period.push_back(double(records[i].periodNs) * 1e-3);
    maxForce = std::max(maxForce, records[i].forceMagnitudeN);
    contact += records[i].contact;
    overruns += records[i].safety == SafetyReason::Overrun;
    stale += records[i].safety == SafetyReason::Stale;
    clamped += records[i].safety == SafetyReason::Clamped;
  }
  double mean = 0.0;
  for (double p : period)
    mean += p;
  mean = period.empty() ? 0.0 : mean / double(period.size());

  out << std::fixed << std::setprecision(2);
  out << "model: " << request.model << "\n";
  out << "triangles: " << triangleCount << "\n";
  out << "youngs_modulus_kpa: " << material.youngsModulusKPa << "\n";
  out << "tip_radius_mm: " << request.tipRadiusM * 1000.0 << "\n";
  out << "device: " << deviceSource << "\n";
  out << "poke_sites: " << plan.sites << "\n";
  out << "pokes: " << plan.pokes << "\n";
  out << "ticks: " << records.size() << "\n";
  out << "contact_ticks: " << contact << "\n";
  out << "tick_p50_us: " << percentile(compute, 0.50) << "\n";
  out << "tick_p99_us: " << percentile(compute, 0.99) << "\n";
  out << "tick_max_us: " << percentile(compute, 1.0) << "\n";
  out << "period_mean_us: " << mean << "\n";
  out << "period_p99_us: " << percentile(period, 0.99) << "\n";
  out << "period_p999_us: " << percentile(period, 0.999) << "\n";
  out << "period_max_us: " << percentile(period, 1.0) << "\n";
  out << "overrun_ticks: " << overruns << "\n";
  out << "stale_ticks: " << stale << "\n";
  out << "clamped_ticks: " << clamped << "\n";
  out << "telemetry_dropped: " << loop.telemetry().dropped() << "\n";
  out << "bvh_query_us: " << std::setprecision(3) << speed.bvhUs << "\n";
  out << "brute_query_us: " << std::setprecision(1) << speed.bruteUs << "\n";
  out << "bvh_speedup: " << std::setprecision(0) << speed.bruteUs / speed.bvhUs << "\n";
  out << "bvh_agrees: " << (speed.agree ? "yes" : "NO") << "\n";
  out << "max_force_n: " << std::setprecision(3) << maxForce << "\n";
  out << "scheduling: " << loop.schedulingReport() << "\n";
  out << "realtime: "
      << (loop.realtime() ? "yes (" + loop.schedulingReport() + ")"
                          : "no (" + loop.schedulingReport() +
                                "; a shared machine: the periods are reported, not promised)")
      << "\n";
  return speed.agree ? 0 : 1;
}

}  // namespace hes::haptics
