# Bundled defaults are made by the project's own code; the committed copies are checked against
# a fresh run of their generators by the tests.
add_executable(hes-make-sample-mesh generators/SampleMesh.cpp)
install(DIRECTORY sample DESTINATION ${CMAKE_INSTALL_DATADIR}/hes)
# The udev rule for HID haptic devices (hidraw), for the administrator to copy into
# /etc/udev/rules.d/: installing HES as a user must not change the system's device rules.
install(FILES udev/70-hes-haptics.rules DESTINATION ${CMAKE_INSTALL_DATADIR}/hes/udev)
