find_package(nlohmann_json REQUIRED)
hes_add_test(phantom_tests SOURCES PhantomShapeTest.cpp PhantomWriteTest.cpp
             LIBRARIES hes_phantom hes_stage_dicom_objects nlohmann_json::nlohmann_json)
add_dependencies(phantom_tests hes-make-phantom)
