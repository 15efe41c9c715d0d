# libhes_render: the OpenGL 3.3 core renderer over the scene graph. It draws into whatever context
# is current (an EGL surfaceless one here, a GLFW window later); the offscreen target is one class.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
# Glyphs of the text overlay (TextOverlay).
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)

file(GLOB render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hes_render SHARED ${render_sources})
add_library(HES::render ALIAS hes_render)
target_include_directories(hes_render PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# GL stays out of the public headers, so epoxy is private and users need no GL loader.
target_link_libraries(hes_render PUBLIC sg PRIVATE PkgConfig::EPOXY PkgConfig::FREETYPE
                                                  ${CMAKE_DL_LIBS})

# Shaders are found, in this order, in HES_SHADER_PATH, beside the installed library
# (../share/hes/shaders) and in the source tree (so that an edited shader needs no rebuild).
set(HES_SHADER_SUBDIR "${CMAKE_INSTALL_DATADIR}/hes/shaders")
file(RELATIVE_PATH shader_dir_from_lib "/prefix/${CMAKE_INSTALL_LIBDIR}" "/prefix/${HES_SHADER_SUBDIR}")
target_compile_definitions(hes_render PRIVATE
  HES_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
  HES_SHADER_DIR_FROM_LIB="${shader_dir_from_lib}")
set_target_properties(hes_render PROPERTIES VERSION ${PROJECT_VERSION}
                                            SOVERSION ${PROJECT_VERSION_MAJOR} EXPORT_NAME render)
install(TARGETS hes_render EXPORT HESTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/render DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaders/ DESTINATION ${HES_SHADER_SUBDIR}
        FILES_MATCHING PATTERN "*.vert" PATTERN "*.frag" PATTERN "*.geom" PATTERN "*.glsl")
