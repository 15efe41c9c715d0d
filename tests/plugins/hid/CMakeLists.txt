# The hid plugin exists only where hidapi is installed.
if(NOT TARGET hes_hid_objects)
  return()
endif()
hes_add_test(hid_tests
  SOURCES ArmKinematicsTest.cpp RawArmTest.cpp PidTest.cpp HidDeviceTest.cpp RealDeviceTest.cpp
          EmulatedFirmware.cpp
  LIBRARIES hes_hid_objects)
# The registry test loads the built plugin.
add_dependencies(hid_tests hesplugin_hid)
