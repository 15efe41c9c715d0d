#pragma once

#include <vector>

#include "sg/haptics/HapticScene.h"
#include "sg/haptics/ScriptedDevice.h"
#include "sg/haptics/ServoLoop.h"

namespace hes::haptics {

struct PokeSettings {
  int sites = 48;             // poke sites spread over the surface
  double approachM = 0.010;   // start this far out along the outward normal
  double depthM = 0.004;      // and push this deep
  double speedMPerS = 0.1;    // hand speed in and out
  double transitMPerS = 0.5;  // between sites, in free space
  double holdS = 0.05;
  double seconds = 10.0;  // the script is repeated (forth and back) to fill this
};

struct PokePlan {
  std::vector<sg::haptics::Waypoint> script;  // device metres
  int sites = 0;                              // distinct sites used
  int pokes = 0;                              // pokes in the whole script
};

// Pokes over the surface: sites at triangles spread through the BVH's spatial order, each
// approached from outside along its outward normal (the side ray parity says is outside), with
// transits between sites that cross nothing (straight, or lifted out along both normals).
PokePlan planPokes(const sg::haptics::HapticScene& scene, const sg::haptics::ServoLoop& loop,
                   const PokeSettings& settings);

}  // namespace hes::haptics
