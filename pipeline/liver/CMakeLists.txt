# hes_liver: the liver pipeline of `hes-pipeline liver` as a library (LiverJob.h), for the command
# and for the viewer, which runs it in a background thread. It also holds what the job needs from
# the command line's helpers: presets, case.json, output files, reference masks and comparisons.
find_package(nlohmann_json REQUIRED)
add_library(hes_liver STATIC src/LiverJob.cpp src/LiverPreset.cpp src/CaseFile.cpp
                             src/OutputFiles.cpp src/MaskComparison.cpp src/ReferenceMask.cpp
                             src/SegmentationSource.cpp src/TruthComparison.cpp)
add_library(HES::liver ALIAS hes_liver)
# The viewer's executables link it; a shared library of theirs might too.
set_target_properties(hes_liver PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(hes_liver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hes_liver PUBLIC pipeline sg nlohmann_json::nlohmann_json)
# The version goes into every run report; the source tree's presets are the last place searched.
target_compile_definitions(hes_liver PRIVATE HES_VERSION="${PROJECT_VERSION}"
                           HES_SOURCE_PRESETS="${PROJECT_SOURCE_DIR}/pipeline/presets")
