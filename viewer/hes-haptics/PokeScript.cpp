#include "PokeScript.h"

#include <algorithm>
#include <limits>

namespace hes::haptics {

namespace {

using sg::haptics::HapticScene;
using sg::haptics::ScriptedDevice;

struct Site {
  glm::dvec3 surface{0.0};
  glm::dvec3 outward{0.0};
  glm::dvec3 start{0.0};  // surface + approach * outward
};

bool clear(const HapticScene& scene, const glm::dvec3& a, const glm::dvec3& b) {
  return !scene.bvh().firstHit(a, b).hit;
}

// The free-space path from one site's start to another's, empty if none was found.
std::vector<glm::dvec3> transit(const HapticScene& scene, const Site& from, const Site& to,
                                double lift) {
  if (clear(scene, from.start, to.start)) return {to.start};
  const glm::dvec3 a = from.start + from.outward * lift, b = to.start + to.outward * lift;
  if (clear(scene, from.start, a) && clear(scene, a, b) && clear(scene, b, to.start))
    return {a, b, to.start};
  return {};
}

}  // namespace

PokePlan planPokes(const HapticScene& scene, const sg::haptics::ServoLoop& loop,
                   const PokeSettings& s) {
  PokePlan plan;
  const auto& triangles = scene.triangles();
  if (triangles.empty()) return plan;
  const double unitsPerM = 1.0 / loop.config().metresPerSceneUnit;
  const double approach = s.approachM * unitsPerM;
  const double probe = 0.5e-3 * unitsPerM;

  std::vector<Site> sites;
  const std::size_t stride = std::max<std::size_t>(1, triangles.size() / std::size_t(s.sites));
  for (std::size_t i = stride / 2; i < triangles.size() && int(sites.size()) < s.sites;
       i += stride) {
    const auto& t = triangles[i];
    Site site;
    site.surface = (t.a + t.b + t.c) / 3.0;
    site.outward = glm::normalize(glm::cross(t.b - t.a, t.c - t.a));
    if (scene.contains(site.surface + site.outward * probe)) site.outward = -site.outward;
    if (scene.contains(site.surface + site.outward * probe)) continue;  // a thin sliver
    site.start = site.surface + site.outward * approach;
    if (!clear(scene, site.surface + site.outward * (probe * 0.1), site.start)) continue;
    sites.push_back(site);
  }
  if (sites.empty()) return plan;

  // Greedy nearest-neighbour tour over the sites reachable through free space.
  std::vector<int> order{0};
  std::vector<std::vector<glm::dvec3>> legs{{}};
  std::vector<bool> used(sites.size(), false);
  used[0] = true;
  const double lift = 3.0 * approach;
  for (;;) {
    const Site& here = sites[order.back()];
    int best = -1;
    double bestDistance = std::numeric_limits<double>::infinity();
    std::vector<glm::dvec3> bestLeg;
    for (std::size_t j = 0; j < sites.size(); ++j) {
      if (used[j]) continue;
      const double d = glm::length(sites[j].start - here.start);
      if (d >= bestDistance) continue;
      auto leg = transit(scene, here, sites[j], lift);
      if (leg.empty()) continue;
      best = int(j);
      bestDistance = d;
      bestLeg = std::move(leg);
    }
    if (best < 0) break;
    used[std::size_t(best)] = true;
    order.push_back(best);
    legs.push_back(std::move(bestLeg));
  }
  plan.sites = int(order.size());

  auto device = [&](const glm::dvec3& p) { return loop.sceneToDevice(p); };
  const double toDevice = loop.config().metresPerSceneUnit / loop.config().workspaceScale;
  auto poke = [&](const Site& site) {
    ScriptedDevice::appendPoke(plan.script, device(site.surface), site.outward, approach * toDevice,
                               s.depthM / loop.config().workspaceScale, s.speedMPerS, s.holdS);
    ++plan.pokes;
  };
  plan.script.push_back({0.0, device(sites[order[0]].start)});
  // Forth along the tour, then back along it, until the time is filled.
  bool forward = true;
  while (plan.script.back().timeS < s.seconds) {
    const std::size_t n = order.size();
    for (std::size_t k = 0; k < n && plan.script.back().timeS < s.seconds; ++k) {
      const std::size_t i = forward ? k : n - 1 - k;
      if (k > 0) {
        if (forward) {
          for (const auto& p : legs[i])
            ScriptedDevice::appendMove(plan.script, device(p), s.transitMPerS);
        } else {
          // Back along the leg that led to i + 1: its waypoints reversed, then i's start.
          const auto& leg = legs[i + 1];
          for (std::size_t w = leg.size(); w-- > 1;)
            ScriptedDevice::appendMove(plan.script, device(leg[w - 1]), s.transitMPerS);
          ScriptedDevice::appendMove(plan.script, device(sites[order[i]].start), s.transitMPerS);
        }
      }
      poke(sites[order[i]]);
    }
    forward = !forward;
    if (n == 1 && plan.pokes > 100000) break;
  }
  return plan;
}

}  // namespace hes::haptics
