# Test-only companions of examples/plugins/, built against the installed HES by
# run-package-test.sh: a plugin with the wrong ABI version, which the loader must refuse, and
# hes-device-check, which opens a device through the registry as hes-view does and runs a servo
# loop on it (hes-haptics has no option to pick the device its bench uses).
cmake_minimum_required(VERSION 3.25)
project(hes_package_checks LANGUAGES CXX)

find_package(HES REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic -Werror)

# A plugin that claims another ABI version, as one built against some other HES would. Built by
# hand, not through this HES's hes_add_plugin(), because such a plugin would not have been.
add_library(hesplugin_wrongabi MODULE WrongAbiPlugin.cpp)
target_link_libraries(hesplugin_wrongabi PRIVATE HES::sg)
set_target_properties(hesplugin_wrongabi PROPERTIES PREFIX "")

add_executable(hes-device-check DeviceCheck.cpp)
target_link_libraries(hes-device-check PRIVATE HES::sg)
