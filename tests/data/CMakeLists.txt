hes_add_test(data_tests SOURCES BundledDataTest.cpp)
add_dependencies(data_tests hes-make-sample-mesh)
