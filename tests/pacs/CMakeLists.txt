# PACS tests: label `pacs` (against a real Orthanc that each test program starts on
# 127.0.0.1 and stops) and `unit` (parsing, labels, the cache's bookkeeping).
if(NOT TARGET wvc_pacs)
  return()
endif()
add_library(wvc_pacs_test_support STATIC PacsTestSupport.cxx)
target_include_directories(wvc_pacs_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wvc_pacs_test_support PUBLIC wvc_local_orthanc wvc_prepare_test_support
  PRIVATE DCMTK::dcmdata)

wvc_add_test(NAME test_pacs_orthanc LABEL pacs SOURCES test_pacs_orthanc.cxx
  LIBS wvc_pacs_test_support wvc_pacs nlohmann_json::nlohmann_json GTest::gtest_main
  TIMEOUT 240)
foreach(program wvc-pacs wvc-phantom wvc-prepare)
  if(TARGET ${program})
    add_dependencies(test_pacs_orthanc ${program})
  endif()
endforeach()

wvc_add_test(NAME test_pacs_parsing LABEL unit SOURCES test_pacs_parsing.cxx
  LIBS wvc_pacs wvc_prepare_test_support GTest::gtest_main TIMEOUT 60)
set_tests_properties(test_pacs_parsing PROPERTIES LABELS "unit;pacs")

if(TARGET wvc_widgets_workstation)
  wvc_add_test(NAME test_pacs_workstation LABEL pacs SOURCES test_pacs_workstation.cxx
    LIBS wvc_pacs_test_support wvc_widgets_workstation Qt5::Test TIMEOUT 240)
  add_dependencies(test_pacs_workstation wvc-phantom)
endif()
