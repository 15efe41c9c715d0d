file(GLOB interop_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
hes_add_test(interop_tests SOURCES ${interop_sources})

# OpenSceneGraph's own SmoothingVisitor at any crease angle, where its development files are
# installed (libopenscenegraph-dev); the tests that need it skip without it.
find_package(OpenSceneGraph 3.6 QUIET COMPONENTS osgDB osgUtil)
if(OpenSceneGraph_FOUND)
  add_executable(osg-smooth-oracle oracle/OsgSmoothOracle.cpp)
  target_include_directories(osg-smooth-oracle SYSTEM PRIVATE ${OPENSCENEGRAPH_INCLUDE_DIRS})
  target_link_libraries(osg-smooth-oracle PRIVATE ${OPENSCENEGRAPH_LIBRARIES})
  set_target_properties(osg-smooth-oracle PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                     ${CMAKE_CURRENT_BINARY_DIR})
  add_dependencies(interop_tests osg-smooth-oracle)
  target_compile_definitions(interop_tests PRIVATE
                             HES_OSG_SMOOTH_ORACLE="$<TARGET_FILE:osg-smooth-oracle>")
endif()
