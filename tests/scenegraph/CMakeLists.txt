file(GLOB sg_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
hes_add_test(scenegraph_tests SOURCES ${sg_test_sources})
