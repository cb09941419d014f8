# wvc-server: serves a prepared study (StudyFolder) rendered by StudyFrameSource to remote
# clients over the wvc protocol (docs/PROTOCOL.md).
add_executable(wvc-server main.cxx ServerOptions.cxx)
target_link_libraries(wvc-server PRIVATE wvc_server wvc_rendering wvc_study wvc_core wvc_cli
  Qt5::Core)
