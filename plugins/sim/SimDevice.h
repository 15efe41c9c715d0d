#pragma once

#include "sg/haptics/ScriptedDevice.h"

namespace hes::sim {

// The `sim` device plugin: libsg's ScriptedDevice (scripted trajectories, or a tip position set
// from outside, as hes-view's mouse does), found by the registry under the device scheme "sim".
class SimDevice : public sg::haptics::ScriptedDevice {};

}  // namespace hes::sim
