# Plugins for the registry tests, built into their own folders (never the real plugin folder).
set(test_plugin_dir ${CMAKE_CURRENT_BINARY_DIR}/testplugins)
foreach(plugin GoodPlugin WrongAbiPlugin NotAPlugin)
  string(TOLOWER ${plugin} lower)
  add_library(hesplugin_${lower} MODULE testplugins/${plugin}.cpp)
  target_link_libraries(hesplugin_${lower} PRIVATE sg)
  set_target_properties(hesplugin_${lower} PROPERTIES PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY ${test_plugin_dir}/${lower})
endforeach()

# The good plugin gets a manifest, as hes_add_plugin() gives every real plugin.
add_custom_command(TARGET hesplugin_goodplugin POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
          $<TARGET_FILE:hes-plugin-manifest> $<TARGET_FILE:hesplugin_goodplugin>
  VERBATIM)
add_dependencies(hesplugin_goodplugin hes-plugin-manifest)

file(GLOB sg_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
hes_add_test(scenegraph_tests SOURCES ${sg_test_sources})
target_compile_definitions(scenegraph_tests PRIVATE HES_TEST_PLUGIN_DIR="${test_plugin_dir}")
add_dependencies(scenegraph_tests hesplugin_goodplugin hesplugin_wrongabiplugin
                 hesplugin_notaplugin)
