# hes_add_plugin(NAME SOURCES <files> [LIBRARIES <targets>])
#
# Builds the plugin `hesplugin_<NAME>` as a loadable module into the plugin folder. In tree it
# also makes an object library `hes_<NAME>_objects`, so tests and fuzzers can call the plugin's
# code directly. Out of tree (after find_package(HES)) the same call builds against HES::sg.
# After linking, hes-plugin-manifest writes `hesplugin_<NAME>.manifest` beside the library, so
# the registry knows the plugin without loading it until a file needs it.
function(hes_add_plugin NAME)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  if(TARGET sg)
    set(sg_target sg)
  else()
    set(sg_target HES::sg)
  endif()
  set(target hesplugin_${NAME})
  if(TARGET sg)
    add_library(hes_${NAME}_objects OBJECT ${ARG_SOURCES})
    target_link_libraries(hes_${NAME}_objects PUBLIC ${sg_target} ${ARG_LIBRARIES})
    target_include_directories(hes_${NAME}_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    add_library(${target} MODULE $<TARGET_OBJECTS:hes_${NAME}_objects>)
    target_link_libraries(${target} PRIVATE hes_${NAME}_objects)
    set_target_properties(${target} PROPERTIES
      PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${HES_BUILD_PLUGIN_DIR}
      INSTALL_RPATH "$ORIGIN/../..")
    install(TARGETS ${target} LIBRARY DESTINATION ${HES_PLUGIN_SUBDIR})
  else()
    add_library(${target} MODULE ${ARG_SOURCES})
    target_link_libraries(${target} PRIVATE ${sg_target} ${ARG_LIBRARIES})
    set_target_properties(${target} PROPERTIES PREFIX "")
  endif()
  if(TARGET hes-plugin-manifest)
    set(manifest_tool hes-plugin-manifest)
    add_dependencies(${target} hes-plugin-manifest)
  else()
    set(manifest_tool HES::hes-plugin-manifest)
  endif()
  # Leak checking is off for the tool: it loads the plugin's libraries and exits at once.
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
            $<TARGET_FILE:${manifest_tool}> $<TARGET_FILE:${target}>
    VERBATIM)
  if(TARGET sg)
    install(FILES $<TARGET_FILE_DIR:${target}>/${target}.manifest
            DESTINATION ${HES_PLUGIN_SUBDIR})
  endif()
endfunction()
