# wvc_widgets_workstation: the radiologist's desktop: views linked to one navigation state,
# background preparation, snapshot export, serving handheld viewers in-process.
# Uses rendering, study, server, pacs (File > Open from PACS, Send to PACS), the handheld
# overlay painter, Qt Widgets and VTK's Qt widget.
file(GLOB WVC_WORKSTATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/include/wvc/workstation/*.h)
add_library(wvc_widgets_workstation STATIC ${WVC_WORKSTATION_SOURCES})
set_target_properties(wvc_widgets_workstation PROPERTIES AUTOMOC ON)
target_include_directories(wvc_widgets_workstation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wvc_widgets_workstation PUBLIC wvc_rendering wvc_report wvc_findings
  wvc_study wvc_server wvc_widgets_handheld wvc_pacs wvc_corrections VTK::GUISupportQt
  Qt5::Widgets Qt5::Concurrent)
vtk_module_autoinit(TARGETS wvc_widgets_workstation MODULES VTK::GUISupportQt)
