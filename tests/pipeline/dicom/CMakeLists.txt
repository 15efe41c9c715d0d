find_package(DCMTK REQUIRED CONFIG)
find_package(nlohmann_json REQUIRED)
hes_add_test(dicom_tests
  SOURCES DicomSliceStackTest.cpp DicomSampleDecodeTest.cpp DicomSeriesReadTest.cpp
          DicomBadInputTest.cpp DicomEncodingTest.cpp DicomTestSupport.cpp
  LIBRARIES hes_stage_dicom_objects nlohmann_json::nlohmann_json DCMTK::dcmdata DCMTK::dcmjpeg
            DCMTK::oflog)
