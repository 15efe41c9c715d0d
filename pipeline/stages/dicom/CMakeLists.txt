# DICOM series reader (issue 3, item 2): a library that the dicom stage wraps. DCMTK reads the
# headers (and decodes compressed pixel data); see ../shared/ENVIRONMENT.md for why not
# OpenImageIO.
find_package(DCMTK REQUIRED CONFIG)
add_library(hes_stage_dicom_objects STATIC DicomSeriesReader.cpp DicomFolderScan.cpp
                                           DicomSliceHeader.cpp DicomSliceStack.cpp
                                           DicomPixelDecoder.cpp DicomToolkit.cpp)
set_target_properties(hes_stage_dicom_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(hes_stage_dicom_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Only the DCMTK parts used: DCMTK::DCMTK would pull in the network and TLS libraries too.
# The headers live in /usr/include, a system folder, so their warnings stay quiet.
target_link_libraries(hes_stage_dicom_objects PUBLIC pipeline
                      PRIVATE DCMTK::dcmdata DCMTK::dcmjpeg DCMTK::dcmjpls DCMTK::oflog)

# The dicom stage plugin, loaded by name through sg::Registry.
hes_add_plugin(dicom_stage SOURCES DicomStage.cpp LIBRARIES hes_stage_dicom_objects)
