# The haptics core (libsg's sg::haptics), the sim device plugin and the hes-haptics command.
# HES_HAPTICS_LONG=1 in the environment runs the long modes (a million random proxy steps).
file(GLOB haptics_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
hes_add_test(haptics_tests
  SOURCES ${haptics_test_sources} HapticTestShapes.cpp AllocationCounter.cpp)
target_include_directories(haptics_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
foreach(dependency hes-haptics hesplugin_sim hesplugin_osgt hesplugin_ply)
  if(TARGET ${dependency})
    add_dependencies(haptics_tests ${dependency})
  endif()
endforeach()
