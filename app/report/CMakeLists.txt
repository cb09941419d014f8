# wvc-report: the reading's report (PDF) and its DICOM Secondary Capture export.
if(NOT TARGET wvc_report)
  return()
endif()
add_executable(wvc-report main.cxx ReportOptions.cxx)
target_link_libraries(wvc-report PRIVATE wvc_report wvc_findings wvc_rendering wvc_study
  wvc_core wvc_cli Qt5::Gui)
