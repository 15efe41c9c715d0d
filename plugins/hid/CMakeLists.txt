# The `hid` haptic device plugin, over hidapi's hidraw back end. Skipped (with a message) where
# hidapi is not installed, so the rest of the tree still builds.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(HIDAPI QUIET IMPORTED_TARGET hidapi-hidraw)
endif()
if(NOT HIDAPI_FOUND)
  message(STATUS "hid plugin: skipped, pkg-config hidapi-hidraw not found (libhidapi-dev)")
  return()
endif()
hes_add_plugin(hid SOURCES
  HidHapticDevice.cpp
  HidUri.cpp
  HidDeviceTable.cpp
  HidapiTransport.cpp
  EmulatedTransport.cpp
  RawArmProtocol.cpp
  RawArmDriver.cpp
  ArmKinematics.cpp
  PidProtocol.cpp
  PidDriver.cpp
  LIBRARIES PkgConfig::HIDAPI)
