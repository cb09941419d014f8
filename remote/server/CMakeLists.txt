# wvc_server: sessions, the two channels on one port, the command thread, the shared render
# worker (round-robin, backpressure), series + rollback, intermediate frames, token and TLS,
# and the browser viewer's port (HTTP + WebSockets, the page embedded from resources/web).
# Qt Core + Network + WebSockets; frames come only through wvc::FrameSource, so no VTK here.
add_library(wvc_server STATIC
  src/AuthFailureThrottle.cxx
  src/ConnectionAdmission.cxx
  src/ChannelListener.cxx
  src/ClientSession.cxx
  src/CommandPlanner.cxx
  src/CommandProcessor.cxx
  src/Connection.cxx
  src/FrameEncoder.cxx
  src/RenderScheduler.cxx
  src/RenderWorker.cxx
  src/StreamServer.cxx
  src/StreamServerCore.cxx
  src/StreamServerSessions.cxx
  src/ViewerTraffic.cxx
  src/HttpExchange.cxx
  src/HttpRequestHead.cxx
  src/TcpChannelSocket.cxx
  src/WebChannelSocket.cxx
  src/WebEndpoint.cxx
  src/WebFiles.cxx
  ${CMAKE_SOURCE_DIR}/resources/web/web.qrc)
set_target_properties(wvc_server PROPERTIES AUTORCC ON)
target_include_directories(wvc_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(wvc_server PUBLIC wvc_protocol wvc_core Qt5::Core Qt5::Network
  PRIVATE wvc_codecs Qt5::WebSockets)
target_compile_features(wvc_server PUBLIC cxx_std_17)
