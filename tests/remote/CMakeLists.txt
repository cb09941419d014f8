# tests/remote: protocol, drag positions, server library (label remote).
wvc_add_test(NAME test_protocol LABEL remote SOURCES test_protocol.cxx
  LIBS wvc_protocol GTest::gtest_main TIMEOUT 60)
wvc_add_test(NAME test_drag_positions LABEL remote SOURCES test_drag_positions.cxx
  LIBS wvc_protocol GTest::gtest_main TIMEOUT 30)
