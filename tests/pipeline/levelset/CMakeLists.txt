find_package(nlohmann_json REQUIRED)
# The real cases are read with HES's own DICOM and MetaImage readers.
hes_add_test(levelset_tests SOURCES ThresholdLevelSetTest.cpp RealCasesTest.cpp NeckSplitTest.cpp
                                     SharedCase.cpp
             LIBRARIES hes_stage_levelset_objects hes_stage_dicom_objects
                       nlohmann_json::nlohmann_json)
