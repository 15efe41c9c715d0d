file(GLOB_RECURSE sg_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sg SHARED ${sg_sources})
add_library(HES::sg ALIAS sg)
target_include_directories(sg PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sg PUBLIC glm::glm Threads::Threads PRIVATE ${CMAKE_DL_LIBS})
# The public headers need C++20; exported, so out-of-tree plugins get it from HES::sg.
target_compile_features(sg PUBLIC cxx_std_20)
target_compile_definitions(sg PRIVATE
  HES_BUILD_PLUGIN_DIR="${HES_BUILD_PLUGIN_DIR}"
  HES_PLUGIN_SUBDIR="${HES_PLUGIN_SUBDIR_FROM_LIB}")
set_target_properties(sg PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                    EXPORT_NAME sg)
install(TARGETS sg EXPORT HESTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/sg DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# Writes each plugin's manifest at build time (see sg/io/PluginManifest.h).
add_executable(hes-plugin-manifest tools/PluginManifestTool.cpp)
target_link_libraries(hes-plugin-manifest PRIVATE sg)
install(TARGETS hes-plugin-manifest EXPORT HESTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
