# The radiologist's corrections: corrections.json, the undo history, applying them to a
# prepared phantom study and the study folder's region files.
if(NOT TARGET wvc_corrections OR NOT TARGET wvc_phantom)
  return()
endif()
wvc_add_test(NAME test_corrections LABEL unit TIMEOUT 180
  SOURCES test_corrections.cxx
  LIBS wvc_corrections wvc_phantom wvc_study GTest::gtest_main)
