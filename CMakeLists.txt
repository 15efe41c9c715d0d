cmake_minimum_required(VERSION 3.25)
project(HES VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Haptic Elasticity Simulator: liver models from MRI, stereo viewing, haptics")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_VISIBILITY_PRESET default)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(HES_BUILD_TESTS "Build the tests and benchmarks" ON)
option(HES_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HES_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(HesCompilerFlags)

# One layout for the build tree and the install tree, so that executables and plugins find each
# other the same way in both: bin/, lib/, lib/hes/plugins/.
set(HES_PLUGIN_SUBDIR "${CMAKE_INSTALL_LIBDIR}/hes/plugins")
set(HES_PLUGIN_SUBDIR_FROM_LIB "hes/plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(HES_BUILD_PLUGIN_DIR ${CMAKE_BINARY_DIR}/${HES_PLUGIN_SUBDIR})
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_BUILD_WITH_INSTALL_RPATH ON)

find_package(glm REQUIRED)
find_package(Threads REQUIRED)

include(HesPlugin)

add_subdirectory(scenegraph)
add_subdirectory(plugins)
add_subdirectory(pipeline)
add_subdirectory(viewer)
add_subdirectory(data)

if(HES_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The CMake package, so that plugin authors can find_package(HES) and build against the install.
include(CMakePackageConfigHelpers)
install(EXPORT HESTargets NAMESPACE HES:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/HES)
configure_package_config_file(cmake/HESConfig.cmake.in ${CMAKE_BINARY_DIR}/HESConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/HES
                              PATH_VARS HES_PLUGIN_SUBDIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/HESConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
# The plugin folder exists even in an install without plugins (HESConfig checks for it).
install(DIRECTORY DESTINATION ${HES_PLUGIN_SUBDIR})
install(FILES ${CMAKE_BINARY_DIR}/HESConfig.cmake ${CMAKE_BINARY_DIR}/HESConfigVersion.cmake
              cmake/HesPlugin.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/HES)
