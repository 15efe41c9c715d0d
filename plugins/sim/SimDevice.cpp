#include "SimDevice.h"

#include "sg/io/Plugin.h"

HES_PLUGIN(HES_PLUGIN_DEVICE, "sim", "sim",
           "Simulated 3-DOF haptic device (scripted trajectories, mouse-driven tip)",
           hes::sim::SimDevice)
