# tests/client: wvc_client's RemoteSession and the scripted wvc-client against the real
# StreamServer on 127.0.0.1 (with the server tests' FrameSource double).
wvc_add_test(NAME test_client_session LABEL remote TIMEOUT 120
  SOURCES test_remote_session.cxx test_headless_client.cxx test_display_queue.cxx
    test_reconnect.cxx
  LIBS wvc_client wvc_server_test_support Qt5::Gui)
if(TARGET wvc-client)
  add_dependencies(test_client_session wvc-client)
endif()
