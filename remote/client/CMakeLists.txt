# wvc_client: the viewer side of the remote protocol, shared by the handheld GUI and the
# scripted `wvc-client --headless`: two channels (optionally TLS), frame decoding on a worker
# thread, a paced display queue, series/pause/drag commands and statistics.
# Qt Core + Network only: no VTK, no Qt Widgets/Gui.
file(GLOB WVC_CLIENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/include/wvc/client/*.h)
add_library(wvc_client STATIC ${WVC_CLIENT_SOURCES})
set_target_properties(wvc_client PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_include_directories(wvc_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(wvc_client PUBLIC wvc_protocol wvc_codecs wvc_core Qt5::Core Qt5::Network
  PRIVATE nlohmann_json::nlohmann_json)
