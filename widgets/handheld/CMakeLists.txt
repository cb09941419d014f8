# wvc_widgets_handheld: the handheld viewer's widgets. Qt Widgets + the client library only;
# no VTK on this link line.
file(GLOB WVC_HANDHELD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/include/wvc/widgets/*.h)
add_library(wvc_widgets_handheld STATIC ${WVC_HANDHELD_SOURCES})
set_target_properties(wvc_widgets_handheld PROPERTIES AUTOMOC ON)
target_include_directories(wvc_widgets_handheld PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wvc_widgets_handheld PUBLIC wvc_core Qt5::Widgets Qt5::Gui)
if(TARGET wvc_client)
  target_link_libraries(wvc_widgets_handheld PUBLIC wvc_client)
endif()
