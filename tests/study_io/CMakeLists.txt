# Reading CT scans (wvc::readCtVolume): real DICOM edge cases, real series and NIfTI from
# ../shared/data, synthetic files of every format, refusals, and the slice-stack resampler.
wvc_add_test(NAME test_study_io_dicom LABEL unit TIMEOUT 120
  SOURCES test_dicom_edge.cxx test_dicom_series.cxx
  LIBS wvc_study GTest::gtest_main)
wvc_add_test(NAME test_study_io_files LABEL unit TIMEOUT 60
  SOURCES test_volume_files.cxx test_volume_refusals.cxx test_slice_resampler.cxx
  LIBS wvc_study VTK::IOImage VTK::IOXML GTest::gtest_main)
# The resampler test drives the private SliceStack/SeriesGeometry classes directly.
target_include_directories(test_study_io_files PRIVATE ${CMAKE_SOURCE_DIR}/study/src)
