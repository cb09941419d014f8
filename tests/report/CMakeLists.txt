# tests/report: wvc-report as a user runs it (label app): the PDF checked with poppler-utils
# (pdfinfo, pdfimages, pdftotext), the DICOM Secondary Capture files with dicom3tools'
# dciodvfy and read back with vtk-dicom; from a DICOM-sourced study and from a NIfTI one.
if(NOT TARGET wvc-report OR NOT TARGET wvc-findings)
  return()
endif()
wvc_add_test(NAME test_wvc_report LABEL app SOURCES test_wvc_report.cxx
  LIBS wvc_findings wvc_study VTK::DICOM nlohmann_json::nlohmann_json GTest::gtest_main
  TIMEOUT 180)
set_tests_properties(test_wvc_report PROPERTIES FIXTURES_REQUIRED "small_study;dicom_study")
add_dependencies(test_wvc_report wvc-report wvc-findings)
