hes_add_test(metaimage_tests SOURCES MetaImageReadTest.cpp MetaImageWriteTest.cpp
             MetaImageBadInputTest.cpp LIBRARIES pipeline)
# The tests make compressed files themselves.
find_package(ZLIB REQUIRED)
target_link_libraries(metaimage_tests PRIVATE ZLIB::ZLIB)
target_compile_definitions(metaimage_tests PRIVATE HES_HAVE_ZLIB)
# The mask's grid is checked against the DICOM series it belongs to, read with DCMTK.
find_package(DCMTK REQUIRED)
target_link_libraries(metaimage_tests PRIVATE DCMTK::dcmdata)
target_compile_definitions(metaimage_tests PRIVATE HES_TEST_HAVE_DCMTK)
