find_package(GTest REQUIRED)
include(GoogleTest)

# Where the real scans live: ../shared/data beside the checkout (CI has it there too).
get_filename_component(HES_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)
# Test binaries know these folders (compiled into hes_test_support); HES_SHARED_DATA,
# HES_SOURCE_DIR and HES_BIN_DIR in the environment override them.

# hes_add_test(NAME SOURCES <files> [LIBRARIES <targets>])
function(hes_add_test NAME)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${NAME} ${ARG_SOURCES})
  target_link_libraries(${NAME} PRIVATE sg GTest::gtest GTest::gtest_main hes_test_support
                                        ${ARG_LIBRARIES})
  gtest_discover_tests(${NAME} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(support)
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  get_filename_component(leaf ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT leaf STREQUAL "support")
    add_subdirectory(${dir})
  endif()
endforeach()
