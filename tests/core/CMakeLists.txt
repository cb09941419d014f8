wvc_add_test(NAME test_core LABEL unit SOURCES test_core.cxx LIBS wvc_core GTest::gtest_main)
