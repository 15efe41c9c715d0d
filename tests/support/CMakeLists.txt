add_library(hes_test_support STATIC TestEnvironment.cpp Command.cpp SceneCompare.cpp)
target_include_directories(hes_test_support PUBLIC include)
target_link_libraries(hes_test_support PUBLIC sg GTest::gtest)
# Defaults for running a test binary by hand; ctest sets the same through the environment.
target_compile_definitions(hes_test_support PRIVATE
  HES_DEFAULT_SHARED_DATA="${HES_SHARED_DATA}"
  HES_DEFAULT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HES_DEFAULT_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
