# tests/remote: protocol, drag positions, server library (label remote).
wvc_add_test(NAME test_protocol LABEL remote SOURCES test_protocol.cxx
  LIBS wvc_protocol GTest::gtest_main TIMEOUT 60)
wvc_add_test(NAME test_drag_positions LABEL remote SOURCES test_drag_positions.cxx
  LIBS wvc_protocol GTest::gtest_main TIMEOUT 30)
wvc_add_test(NAME test_server_limits LABEL unit SOURCES test_server_limits.cxx
  LIBS wvc_server GTest::gtest_main TIMEOUT 30)

# Server library tests: the real StreamServer on 127.0.0.1, port 0, with a FrameSource
# double (ServerTestSupport) and a raw protocol client.
add_library(wvc_server_test_support STATIC ServerTestSupport.cxx server_test_main.cxx)
target_link_libraries(wvc_server_test_support PUBLIC wvc_server wvc_codecs Qt5::Network
  GTest::gtest)
wvc_add_test(NAME test_server_session LABEL remote SOURCES test_server_session.cxx
  LIBS wvc_server_test_support TIMEOUT 120)
wvc_add_test(NAME test_server_hostile LABEL remote
  SOURCES test_server_hostile.cxx HostilePeers.cxx ServerProcess.cxx
  LIBS wvc_server_test_support TIMEOUT 120)
wvc_add_test(NAME test_server_reading LABEL remote SOURCES test_server_reading.cxx
  LIBS wvc_server_test_support TIMEOUT 60)
wvc_add_test(NAME test_server_viewers LABEL remote SOURCES test_server_viewers.cxx
  LIBS wvc_server_test_support TIMEOUT 60)
target_include_directories(test_server_viewers PRIVATE ${CMAKE_SOURCE_DIR}/remote/server/src)

# End to end: the real wvc-server (real rendering) on the small phantom study prepared by
# the render tests' fixture small_study.
if(TARGET wvc-server)
  wvc_add_test(NAME test_server_e2e LABEL remote
    SOURCES test_server_e2e.cxx ServerProcess.cxx
    LIBS wvc_server_test_support TIMEOUT 240)
  set_tests_properties(test_server_e2e PROPERTIES FIXTURES_REQUIRED small_study)
  add_dependencies(test_server_e2e wvc-server)
endif()
if(TARGET wvc-server)
  # The real server under hostile clients (HostilePeers: raw sockets from 127.0.0.2 ...).
  wvc_add_test(NAME test_server_under_attack LABEL remote
    SOURCES test_server_under_attack.cxx HostilePeers.cxx ServerProcess.cxx
    LIBS wvc_server_test_support TIMEOUT 300)
  # It measures the good clients' frame rate with and without the attack: nothing else may
  # run beside it on the CI's two cores.
  set_tests_properties(test_server_under_attack PROPERTIES FIXTURES_REQUIRED small_study
    RUN_SERIAL TRUE)
  add_dependencies(test_server_under_attack wvc-server)
endif()
if(TARGET wvc-server)
  # Scale-out: two real servers behind a real HAProxy with docs/haproxy.cfg.
  wvc_add_test(NAME test_haproxy_scaleout LABEL remote
    SOURCES test_haproxy_scaleout.cxx ServerProcess.cxx
    LIBS wvc_client Qt5::Network GTest::gtest TIMEOUT 240)
  set_tests_properties(test_haproxy_scaleout PROPERTIES FIXTURES_REQUIRED small_study)
  add_dependencies(test_haproxy_scaleout wvc-server)
endif()
if(TARGET wvc-server AND TARGET wvc-client)
  # SIGTERM/SIGINT (graceful) and SIGKILL (the headless client's one line).
  wvc_add_test(NAME test_server_shutdown LABEL remote
    SOURCES test_server_shutdown.cxx ServerProcess.cxx
    LIBS wvc_server_test_support TIMEOUT 180)
  set_tests_properties(test_server_shutdown PROPERTIES FIXTURES_REQUIRED small_study)
  add_dependencies(test_server_shutdown wvc-server wvc-client)
  wvc_add_test(NAME test_server_client_e2e LABEL remote
    SOURCES test_server_client_e2e.cxx ServerProcess.cxx
    LIBS wvc_server_test_support nlohmann_json::nlohmann_json TIMEOUT 240)
  set_tests_properties(test_server_client_e2e PROPERTIES FIXTURES_REQUIRED small_study)
  add_dependencies(test_server_client_e2e wvc-server wvc-client)
endif()

# The browser viewer's port: the page over HTTP, both channels over WebSockets, its limits.
wvc_add_test(NAME test_server_web LABEL remote SOURCES test_server_web.cxx
  LIBS wvc_server_test_support Qt5::WebSockets TIMEOUT 120)
