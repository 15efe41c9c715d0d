file(GLOB osgt_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
hes_add_test(osgt_tests
  SOURCES ${osgt_test_sources} OsgtTestScene.cpp OsgtTestText.cpp
  LIBRARIES hes_osgt_objects)
target_include_directories(osgt_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The hes-conv tests run the real command with the real plugin folder.
add_dependencies(osgt_tests hes-conv hesplugin_osgt hesplugin_png)
