wvc_add_test(NAME test_command_line LABEL unit SOURCES test_command_line.cxx
  LIBS wvc_cli GTest::gtest_main)
