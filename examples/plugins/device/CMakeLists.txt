# Example haptic device plugin: `circle`, a device whose tip goes round a circle in the device's
# x-y plane and that feels nothing (forces are taken and dropped). It shows the whole device
# interface with no hardware: open a URI, read the tip at 1 kHz, take forces, enumerate.
#
#   circle                      radius 20 mm, one turn in 2 s
#   circle:RADIUS_MM:PERIOD_S   e.g. circle:30:4
#
# Build it against an installed HES (PREFIX is where `cmake --install` put it) and use it:
#   cmake -S . -B build -G Ninja -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build
#   HES_PLUGIN_PATH=$PWD/build hes-haptics devices           # circle (...): 1 device
#   HES_PLUGIN_PATH=$PWD/build hes-view liver.osgt --haptic circle:30:4
# tests/package/run-package-test.sh (ctest -R package_install) builds it, lists it and drives it
# through the registry and a servo loop (tests/package/checks/DeviceCheck.cpp).
cmake_minimum_required(VERSION 3.25)
project(hes_circle_device LANGUAGES CXX)

find_package(HES REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic -Werror)

# The device interface (sg/haptics/HapticDevice.h) is in libsg: no other library is needed.
hes_add_plugin(circle SOURCES CircleDevice.cpp)
