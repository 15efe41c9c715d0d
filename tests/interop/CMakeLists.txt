# Interoperability with the real OpenSceneGraph (osgconv): every *Test.cpp here is one part of
# one executable. Tests that need osgconv skip themselves where it is not installed.
file(GLOB interop_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
hes_add_test(interop_tests
  SOURCES ${interop_sources} ${CMAKE_SOURCE_DIR}/tests/plugins/osgt/OsgtTestScene.cpp
  LIBRARIES hes_osgt_objects)
target_include_directories(interop_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/plugins/osgt)
# The .osgt tests run hes-conv and load the plugins from the build tree.
add_dependencies(interop_tests hes-conv)
foreach(plugin osgt stl ply)
  if(TARGET hesplugin_${plugin})
    add_dependencies(interop_tests hesplugin_${plugin})
  endif()
endforeach()

# OpenSceneGraph's own SmoothingVisitor at any crease angle, where its development files are
# installed (libopenscenegraph-dev); the tests that need it skip without it.
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgDB osgUtil)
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
