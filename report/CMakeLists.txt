# wvc_report: the reading's report (PDF with QPdfWriter) and its DICOM Secondary Capture
# export (vtk-dicom), from a study, its findings and its reading.
if(NOT TARGET wvc_rendering)
  return()
endif()
file(GLOB WVC_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cxx)
if(NOT WVC_REPORT_SOURCES)
  return()
endif()
add_library(wvc_report STATIC ${WVC_REPORT_SOURCES})
target_include_directories(wvc_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(wvc_report PUBLIC wvc_rendering wvc_findings wvc_study wvc_core
  PRIVATE Qt5::Gui VTK::DICOM nlohmann_json::nlohmann_json)
