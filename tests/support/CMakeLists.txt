add_library(hes_test_support STATIC TestEnvironment.cpp Command.cpp SceneCompare.cpp)
target_include_directories(hes_test_support PUBLIC include)
target_link_libraries(hes_test_support PUBLIC sg GTest::gtest)
