# The format readers (issue 25): against files written by the formats' own libraries (MetaIO,
# NIfTI) and by pydicom (write_dicom_series.py, run with Debian's /usr/bin/python3).
# Compressed DICOM (JPEG lossless, JPEG 2000, JPEG-LS, RLE) is encoded in the test by GDCM's own
# encoders (dicom_transcode.cpp), from the uncompressed series pydicom wrote.
find_package(GDCM REQUIRED)
add_executable(formats_test formats_test.cpp dicom_transcode.cpp)
target_include_directories(formats_test SYSTEM PRIVATE ${LWV_NIFTI_INCLUDE_DIR} ${LWV_METAIO_INCLUDE_DIR} ${GDCM_INCLUDE_DIRS})
target_link_libraries(formats_test PRIVATE lwv_test_support nlohmann_json::nlohmann_json ${LWV_NIFTI_LIBRARY}
  ${LWV_ZNZ_LIBRARY} ${LWV_METAIO_LIBRARY} gdcmMSFF)
target_compile_definitions(formats_test PRIVATE LWV_FORMATS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(formats_test lwv)
gtest_discover_tests(formats_test PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
