# Rendering tests: they run on Mesa llvmpipe through EGL surfaceless (no display, no GPU) and
# skip, saying why, where EGL is missing. They measure images; no golden pixels.
file(GLOB viewer_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The clinic flow's window tests place seeds through the seed view's own layout and compare the
# run's mask with hes-pipeline's.
hes_add_test(viewer_tests SOURCES ${viewer_test_sources} LIBRARIES hes_render hes_seeds hes_liver
             pipeline)
# hes-view, hes-pipeline, the plugins the tests read with and the stage plugins for the liver.
add_dependencies(viewer_tests hes-view hes-pipeline hesplugin_ply hesplugin_stl hesplugin_osgt
                 hesplugin_image hesplugin_png hesplugin_sim)

# The minimal hand-written GL program the issue's frame-time ratio is measured against.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
# TextOverlayTest reads GL state back to check what the overlay restores.
target_link_libraries(viewer_tests PRIVATE PkgConfig::EPOXY)
add_executable(hes-gl-baseline baseline/MinimalGlBaseline.cpp)
target_link_libraries(hes-gl-baseline PRIVATE hes_render sg PkgConfig::EPOXY)
# Side by side against mono, frame by frame in turn (the issue's stereo ratio).
add_executable(hes-stereo-bench baseline/StereoRatioBench.cpp)
target_link_libraries(hes-stereo-bench PRIVATE hes_render sg)

# hes-view's window-independent interaction (manipulator, kiosk): its own target, no GL.
add_subdirectory(interact)

# The seed-picking view (viewer/seeds).
add_subdirectory(seeds)
